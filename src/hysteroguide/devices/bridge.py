"""`HapticBridge`: a UDP socket on 127.0.0.1, the 1 kHz :class:`~.loop.ForceLoop` and the physics process;
`ForceServer`: the socket side of the force loop, shared with the web trainer's device endpoint (:mod:`.endpoint`).

::

    with HapticBridge(AnatomyParams(), port=9100) as bridge:   # meshes (cached), starts the physics
        bridge.serve(duration_s=60)                           # the force loop, until the time or Ctrl-C

The loop runs in the calling thread: it waits on the socket with ``select`` until the next tick's deadline
(absolute deadlines, so ticks do not drift), takes every datagram that arrived, and at the deadline writes the
hand command for the physics and sends one FORCE datagram to the client. A tick more than one period late is
counted as an overrun and the schedule restarts from now (no burst of catch-up packets). The physics runs in
its own process (:mod:`.physics_worker`). Only one client drives the scene at a time.

That loop is :class:`ForceServer` (a bound socket, a :class:`~.loop.ForceLoop`, the command slot it writes and
the snapshot slot it reads), whoever steps the physics: here a child process, in :mod:`.endpoint` the caller's
own (the web trainer's env), the force loop then running in the child.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import queue
import select
import socket
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..anatomy import AnatomyParams
from .loop import BridgeConfig, ForceLoop
from .mapping import DeviceMapping
from .physics_worker import COMMAND_SIZE, SNAPSHOT_SIZE, SharedSlot, decode_snapshot, encode_command, physics_main

_MAX_DATAGRAMS_PER_WAKE = 256  # bounded work per wake-up, whatever a sender does
_RECV_BYTES = 2048  # larger than any valid datagram: an oversized one arrives whole and is counted as malformed
_TICK_HISTORY = 1 << 17  # lateness of the last ~2 min of ticks, for the statistics


class BridgeError(RuntimeError):
    """The bridge could not start (port in use, physics failed to start); the message says why."""


def request_realtime(priority: int = 10) -> str | None:
    """Ask the OS to run the calling process's loop under the real-time FIFO scheduler (as a device's servo loop
    is run): a 1 kHz loop then preempts ordinary work instead of waiting for its time slice. Returns None on
    success, else why not (it needs CAP_SYS_NICE, e.g. root, or an rtprio limit in limits.conf)."""
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except (AttributeError, OSError) as exc:
        return f"real-time scheduling refused ({getattr(exc, 'strerror', None) or exc}); running as a normal process"
    return None


class ForceServer:
    """The force loop on a bound, non-blocking UDP socket: every datagram into ``loop``, the hand command out to
    the ``command`` slot when it changes, one FORCE per tick from the newest :class:`~.loop.Snapshot` in the
    ``snapshot`` slot."""

    def __init__(self, sock: socket.socket, loop: ForceLoop, command: SharedSlot, snapshot: SharedSlot) -> None:
        self.sock, self.loop = sock, loop
        self._command, self._snapshot = command, snapshot
        self._lateness = np.zeros(_TICK_HISTORY)
        self.ticks = 0
        self.overruns = 0
        self._first_snapshot: tuple[float, float] | None = None  # (wall, physics time) when a client engaged
        self._serve_wall_s = 0.0
        self._serve_cpu_s = 0.0
        self._written: tuple | None = None

    def serve(self, duration_s: float | None = None, *, on_status: Callable[[dict[str, Any]], None] | None = None,
              status_every_s: float = 1.0, should_stop: Callable[[], bool] | None = None,
              check: Callable[[], None] | None = None) -> dict[str, Any]:
        """Run the force loop until ``duration_s`` has passed, ``should_stop()`` says so or Ctrl-C; every
        ``status_every_s`` call ``check()`` (it may raise to stop) and ``on_status(stats)``; returns :meth:`stats`."""
        sock, loop = self.sock, self.loop
        period = 1.0 / loop.config.loop_rate_hz
        t0, cpu0 = time.monotonic(), time.process_time()
        t_end = math.inf if duration_s is None else t0 + duration_s
        next_tick, next_status = t0, t0 + status_every_s
        try:
            while True:
                now = time.monotonic()
                wait = next_tick - now
                if wait > 0:
                    ready, _, _ = select.select([sock], [], [], wait)
                    if ready:
                        self._drain(sock, loop)
                    continue
                if now >= t_end or (should_stop is not None and should_stop()):
                    break
                self._tick(now, next_tick, sock, loop)
                next_tick += period
                if now - next_tick > period:  # more than a period late: restart the schedule from now
                    self.overruns += 1
                    next_tick = now + period
                if (on_status is not None or check is not None) and now >= next_status:
                    next_status = now + status_every_s
                    if check is not None:
                        check()
                    if on_status is not None:
                        on_status(self.stats())
        except KeyboardInterrupt:
            pass
        finally:
            self._serve_wall_s += time.monotonic() - t0
            self._serve_cpu_s += time.process_time() - cpu0
        return self.stats()

    def _drain(self, sock: socket.socket, loop: ForceLoop) -> None:
        for _ in range(_MAX_DATAGRAMS_PER_WAKE):
            try:
                data, addr = sock.recvfrom(_RECV_BYTES)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:  # e.g. ICMP port unreachable reported on the next call: not the client's packet
                continue
            loop.on_datagram(data, addr, time.monotonic())

    def _tick(self, now: float, deadline: float, sock: socket.socket, loop: ForceLoop) -> None:
        snap = decode_snapshot(self._snapshot.read())
        command = loop.command(now)
        state = (loop.pose_version, command is None)
        if state != self._written:  # a new pose, or the client came or went: the physics' command changes
            self._command.write(encode_command(loop.engagement, command, now))
            self._written = state
        if command is not None and snap is not None and self._first_snapshot is None:
            self._first_snapshot = (snap.wall_time_s, snap.physics_time_s)
        out = loop.tick(now, snap)
        if out is not None:
            try:
                sock.sendto(*out)
            except OSError:  # a client that vanished must not stop the loop
                pass
        self._lateness[self.ticks % _TICK_HISTORY] = now - deadline
        self.ticks += 1

    def stats(self) -> dict[str, Any]:
        """Counters, tick lateness and the physics' real-time factor so far."""
        n = min(self.ticks, _TICK_HISTORY)
        late = self._lateness[:n] * 1e3
        snap = decode_snapshot(self._snapshot.read())
        rtf = None
        if snap is not None and self._first_snapshot is not None and snap.wall_time_s > self._first_snapshot[0]:
            rtf = (snap.physics_time_s - self._first_snapshot[1]) / (snap.wall_time_s - self._first_snapshot[0])
        host, port = self.sock.getsockname()[:2] if self.sock.fileno() >= 0 else ("-", 0)
        return {
            "address": f"{host}:{port}",
            "ticks": self.ticks,
            "overruns": self.overruns,
            "loop_cpu_fraction": self._serve_cpu_s / self._serve_wall_s if self._serve_wall_s > 0 else None,
            "tick_late_p99_ms": float(np.percentile(late, 99)) if n else None,
            "physics_steps": snap.seq if snap is not None else 0,
            "physics_step_cpu_ms": 1e3 * snap.step_cpu_s / snap.seq if snap is not None and snap.seq else None,
            "physics_time_s": snap.physics_time_s if snap is not None else 0.0,
            "realtime_factor": rtf,
            "force_n": float(np.linalg.norm(self.loop.last_force_n)),
            "flags": self.loop.last_flags,
            "client": f"{self.loop.client[0]}:{self.loop.client[1]}" if self.loop.client else None,
            **self.loop.counters.as_dict(),
        }


def stop_process(stop: Any, proc: Any) -> None:
    """Set ``stop`` and wait for ``proc`` (5 s, then terminate it); returns None, the process slot's new value."""
    stop.set()
    if proc is not None:
        proc.join(timeout=5.0)
        if proc.is_alive():
            proc.terminate()
            proc.join(timeout=2.0)
    return None


def bind_udp(host: str, port: int) -> socket.socket:
    """A non-blocking UDP socket bound to ``host:port``; :class:`BridgeError` naming the address if it cannot."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise BridgeError(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from None
    sock.setblocking(False)
    return sock


class HapticBridge:
    def __init__(self, params: AnatomyParams | None = None, *, host: str = "127.0.0.1", port: int = 9100,
                 tissue: str = "viscoelastic", tissue_set: str = "central", config: BridgeConfig | None = None,
                 anatomy=None) -> None:
        from ..anatomy import build_anatomy

        self.params = params or AnatomyParams()
        self.config = config or BridgeConfig()
        self.host, self.port = host, int(port)
        self.tissue, self.tissue_set = tissue, tissue_set
        self.anatomy = anatomy if anatomy is not None else build_anatomy(self.params)
        self.mapping = DeviceMapping.for_anatomy(self.anatomy, motion_scale=self.config.motion_scale,
                                                 workspace_radius_m=self.config.workspace_radius_m)
        self.loop = ForceLoop(self.mapping, config=self.config)
        self._ctx = mp.get_context("spawn")
        self._command = SharedSlot(COMMAND_SIZE, self._ctx)
        self._snapshot = SharedSlot(SNAPSHOT_SIZE, self._ctx)
        self._stop = self._ctx.Event()
        self._errors = self._ctx.Queue()
        self._proc = None
        self.sock: socket.socket | None = None
        self.server: ForceServer | None = None

    # --- lifecycle --------------------------------------------------------------------------------------
    def start(self, timeout_s: float = 300.0) -> HapticBridge:
        """Bind the socket, start the physics process and wait until it publishes its first state."""
        self.sock = bind_udp(self.host, self.port)
        self.port = self.sock.getsockname()[1]
        self.server = ForceServer(self.sock, self.loop, self._command, self._snapshot)
        self._proc = self._ctx.Process(target=physics_main, name="hysteroguide-physics", daemon=True,
                                       args=(self.params, self.tissue, self.tissue_set, self.config, self._command,
                                             self._snapshot, self._stop, self._errors))
        self._proc.start()
        t_end = time.monotonic() + timeout_s
        while self._snapshot.read() is None:
            self._raise_physics_error()
            if not self._proc.is_alive():
                code = self._proc.exitcode
                self.close()
                raise BridgeError(f"the physics process exited with code {code} before starting")
            if time.monotonic() > t_end:
                self.close()
                raise BridgeError(f"the physics did not start within {timeout_s:g} s")
            time.sleep(0.02)
        return self

    def _raise_physics_error(self) -> None:
        try:
            message = self._errors.get_nowait()
        except queue.Empty:
            return
        self.close()
        raise BridgeError(f"the physics process failed: {message}")

    def close(self) -> None:
        self._proc = stop_process(self._stop, self._proc)
        if self.sock is not None:
            self.sock.close()
            self.sock = None

    def __enter__(self) -> HapticBridge:
        return self.start() if self.sock is None else self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def address(self) -> tuple[str, int]:
        return self.host, self.port

    # --- the loop ---------------------------------------------------------------------------------------
    def serve(self, duration_s: float | None = None, *, on_status: Callable[[dict[str, Any]], None] | None = None,
              status_every_s: float = 1.0, should_stop: Callable[[], bool] | None = None) -> dict[str, Any]:
        """Run the force loop until ``duration_s`` has passed, ``should_stop()`` says so or Ctrl-C; returns
        :meth:`stats`."""
        if self.sock is None:
            self.start()
        return self.server.serve(duration_s, on_status=on_status, status_every_s=status_every_s,
                                 should_stop=should_stop, check=self._raise_physics_error)

    def stats(self) -> dict[str, Any]:
        """Counters, tick lateness and the physics' real-time factor so far."""
        if self.server is None:
            raise BridgeError("the bridge has not started")
        return {**self.server.stats(), "address": f"{self.host}:{self.port}"}
