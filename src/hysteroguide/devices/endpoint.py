"""`DeviceEndpoint`: the haptic bridge's force loop for a physics that is stepped in *this* process.

:class:`~.bridge.HapticBridge` runs the force loop in the calling process and the FEM in a child. A caller that
already steps its own physics (the web trainer's env, in a trial thread) needs the roles the other way round:
the same :class:`~.bridge.ForceServer` (socket, :class:`~.loop.ForceLoop`, safety rules, counters) runs in a
child process of its own — a 1 kHz loop in a thread would wait behind the env's steps for the interpreter lock —
and this process

- reads the newest hand command, mapped and clipped by :mod:`.mapping` (:meth:`DeviceEndpoint.hand`);
- publishes a :class:`~.loop.Snapshot` after each physics step (:meth:`DeviceEndpoint.publish`, e.g. from
  :func:`~.physics_worker.sim_snapshot`), from which the loop renders the coupling force at 1 kHz;
- reads the loop's counters, which the child writes every ``STATS_EVERY_S`` (:meth:`DeviceEndpoint.stats`:
  poses and forces per second over the last second, the newest pose's age, drops).

The two processes share three seqlock slots (:class:`~.physics_worker.SharedSlot`): command, snapshot, stats.
Neither waits for the other. Without snapshots (no physics stepping) the loop renders zero force, flagged stale.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import queue
import threading
import time
from collections import deque
from dataclasses import fields
from typing import Any, NamedTuple

import numpy as np

from ..physics import ScopeParams, ScopePose
from .bridge import BridgeError, ForceServer, bind_udp, request_realtime, stop_process
from .loop import BridgeConfig, ForceLoop, LoopCounters, Snapshot
from .mapping import DeviceMapping
from .physics_worker import COMMAND_SIZE, SNAPSHOT_SIZE, SharedSlot, decode_command, encode_snapshot

STATS_EVERY_S = 0.05
_COUNTERS = tuple(f.name for f in fields(LoopCounters))
_STATS = (*_COUNTERS, "ticks", "overruns", "force_n", "flags", "written_s")
_RATE_WINDOW_S = 1.0


class HandCommand(NamedTuple):
    """The newest hand pose the device sent (world frame, clipped to the workspace), how old it is, and the
    connection it came in (+1 per (re)connection)."""

    pose: ScopePose | None  # None: no device, or it left (silent for BridgeConfig.client_timeout_s)
    age_s: float  # inf when pose is None
    engagement: int


class DeviceEndpoint:
    """A device's UDP endpoint (``host:port``, 127.0.0.1 by default) whose force loop runs in its own process."""

    def __init__(self, mapping: DeviceMapping, *, host: str = "127.0.0.1", port: int = 9100,
                 scope: ScopeParams | None = None, config: BridgeConfig | None = None,
                 realtime: bool = False) -> None:
        self.mapping = mapping
        self.host, self.port = host, int(port)
        self.realtime = bool(realtime)  # the force-loop process asks for the real-time FIFO scheduler
        self.realtime_refused: str | None = None  # why the OS refused it (after start), None if granted or unasked
        self.scope = scope or ScopeParams()
        self.config = config or BridgeConfig()
        self._ctx = mp.get_context("spawn")
        self._command = SharedSlot(COMMAND_SIZE, self._ctx)
        self._snapshot = SharedSlot(SNAPSHOT_SIZE, self._ctx)
        self._stats = SharedSlot(len(_STATS), self._ctx)
        self._stop = self._ctx.Event()
        self._status = self._ctx.Queue()
        self._proc = None
        self._lock = threading.Lock()
        self._history: deque = deque()

    # --- lifecycle --------------------------------------------------------------------------------------
    def start(self, timeout_s: float = 120.0) -> DeviceEndpoint:
        """Start the force-loop process and wait until its socket is bound (:class:`~.bridge.BridgeError` if it
        cannot be: the port in use, or the process failing)."""
        self._proc = self._ctx.Process(target=endpoint_main, name="hysteroguide-force-loop", daemon=True,
                                       args=(self.host, self.port, self.mapping, self.scope, self.config,
                                             self._command, self._snapshot, self._stats, self._stop,
                                             self._status, self.realtime))
        self._proc.start()
        t_end = time.monotonic() + timeout_s
        while True:
            try:
                kind, value = self._status.get(timeout=0.1)
            except queue.Empty:
                if not self._proc.is_alive():
                    code = self._proc.exitcode
                    self.close()
                    raise BridgeError(f"the force-loop process exited with code {code} before starting") from None
                if time.monotonic() > t_end:
                    self.close()
                    raise BridgeError(f"the force loop did not start within {timeout_s:g} s") from None
                continue
            if kind == "ready":
                self.port, self.realtime_refused = int(value[0]), value[1]
                return self
            self.close()
            raise BridgeError(str(value))

    def close(self) -> None:
        self._proc = stop_process(self._stop, self._proc)

    def __enter__(self) -> DeviceEndpoint:
        return self.start() if self._proc is None else self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def address(self) -> tuple[str, int]:
        return self.host, self.port

    @property
    def alive(self) -> bool:
        return self._proc is not None and self._proc.is_alive()

    # --- the physics' side ------------------------------------------------------------------------------
    def hand(self, now: float | None = None) -> HandCommand:
        """The newest hand command (written by the loop when a pose arrives, cleared when the client left)."""
        cmd = decode_command(self._command.read())
        if cmd is None or cmd[1] is None:
            return HandCommand(None, math.inf, cmd[0] if cmd is not None else 0)
        now = time.monotonic() if now is None else now
        return HandCommand(cmd[1], max(0.0, now - cmd[2]), cmd[0])

    def publish(self, snapshot: Snapshot) -> None:
        """The physics' newest state, for the loop to render from (call after every physics step)."""
        self._snapshot.write(encode_snapshot(snapshot))

    def stats(self, now: float | None = None) -> dict[str, Any]:
        """The loop's counters (as :class:`~.loop.LoopCounters` and the bridge's stats name them), ``poses_s``
        (valid poses accepted per second) and ``forces_s`` (FORCE datagrams sent per second) over the last
        second, ``pose_age_ms`` (None without a client) and whether the loop process is alive."""
        now = time.monotonic() if now is None else now
        v = self._stats.read()
        out: dict[str, Any] = {"address": f"{self.host}:{self.port}", "alive": self.alive}
        if v is None:
            return {**out, **dict.fromkeys(_COUNTERS, 0), "dropped": 0, "ticks": 0, "overruns": 0, "force_n": 0.0,
                    "flags": 0, "poses_s": 0.0, "forces_s": 0.0, "pose_age_ms": None}
        d = dict(zip(_STATS, v.tolist(), strict=True))
        for name in (*_COUNTERS, "ticks", "overruns", "flags"):
            d[name] = int(d[name])
        written = d.pop("written_s")
        with self._lock:
            h = self._history
            if not h or written > h[-1][0]:
                h.append((written, d["accepted"], d["sent"]))
            while len(h) > 2 and h[1][0] < now - _RATE_WINDOW_S:
                h.popleft()
            (t0, a0, s0), (t1, a1, s1) = h[0], h[-1]
        span = t1 - t0
        stale = now - written > 0.5  # the loop process has stopped writing: nothing is arriving or going out
        hand = self.hand(now)
        return {**out, **d, "dropped": sum(d[k] for k in ("malformed", "out_of_order", "foreign", "flood")),
                "poses_s": 0.0 if stale or span <= 0 else (a1 - a0) / span,
                "forces_s": 0.0 if stale or span <= 0 else (s1 - s0) / span,
                "pose_age_ms": 1e3 * hand.age_s if hand.pose is not None else None}


def endpoint_main(host: str, port: int, mapping: DeviceMapping, scope: ScopeParams, config: BridgeConfig,
                  command: SharedSlot, snapshot: SharedSlot, stats: SharedSlot, stop: Any, status: Any,
                  realtime: bool = False) -> None:
    """Entry point of the force-loop process (``multiprocessing`` target): bind, ask for the real-time scheduler
    if ``realtime`` (this process only: the caller's physics stays an ordinary one), say so (with the refusal's
    reason, if any), serve until ``stop``."""
    try:
        sock = bind_udp(host, port)
    except BridgeError as exc:
        status.put(("error", str(exc)))
        return
    try:
        loop = ForceLoop(mapping, scope, config)
        server = ForceServer(sock, loop, command, snapshot)

        def publish() -> None:
            c = loop.counters
            stats.write([*(getattr(c, n) for n in _COUNTERS), server.ticks, server.overruns,
                         float(np.linalg.norm(loop.last_force_n)), loop.last_flags, time.monotonic()])

        publish()
        refused = request_realtime() if realtime else None
        status.put(("ready", (sock.getsockname()[1], refused)))
        server.serve(None, should_stop=stop.is_set, check=publish, status_every_s=STATS_EVERY_S)
    except Exception as exc:  # noqa: BLE001 - said to the parent (which may have stopped waiting)
        status.put(("error", f"the force loop failed: {type(exc).__name__}: {exc}"))
    finally:
        sock.close()
