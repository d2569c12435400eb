"""A simulated haptic device: a hand that replays a motion through the bridge's protocol, and what it received.

``SimulatedDevice(mapping, motion).run(address, duration_s)`` sends a POSE every 1 ms (absolute deadlines) from
an ephemeral port on 127.0.0.1 and records every FORCE that comes back. The motions are the commanded pose of a
recorded trial (:func:`trajectory_motion`, e.g. an expert of the cohort: the hand a clinician moved) or the
scripted insertion (:func:`scripted_motion`). :meth:`DeviceRecord.stats` gives the figures of
``benchmarks/haptic.py``: force-packet rate, inter-packet jitter, pose-to-force latency (from the POSE time the
bridge echoes), force packets lost, and the physics' real-time factor seen from the device.
"""

from __future__ import annotations

import select
import socket
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..physics import ScopePose
from .mapping import DeviceMapping
from .protocol import FORCE_SIZE, ProtocolError, decode_force, encode_pose

Motion = Callable[[float], ScopePose]


def trajectory_motion(trajectory) -> Motion:
    """The commanded pose of a recorded :class:`~hysteroguide.trajectory.Trajectory`, linear in time (held after
    its end)."""
    t = np.asarray(trajectory.time_s, dtype=float)
    tips = np.asarray(trajectory.command_tip_m, dtype=float)
    axes = np.asarray(trajectory.command_axis, dtype=float)

    def pose(time_s: float) -> ScopePose:
        tip = np.array([np.interp(time_s, t, tips[:, k]) for k in range(3)])
        axis = np.array([np.interp(time_s, t, axes[:, k]) for k in range(3)])
        return ScopePose.make(tip, axis)

    return pose


def scripted_motion(anatomy, speed_m_s: float = 4e-3) -> Motion:
    """The scripted insertion of :mod:`hysteroguide.physics.insertion` (the path `hysteroguide simulate` drives)."""
    from ..physics import ScriptedInsertion

    return ScriptedInsertion(anatomy, speed_m_s).pose


@dataclass(frozen=True)
class DeviceRecord:
    """What the device sent and received (times: ``time.monotonic()``, s)."""

    sent_s: np.ndarray  # (n,)
    received_s: np.ndarray  # (m,)
    seq: np.ndarray  # (m,) the bridge's FORCE sequence numbers
    ack_seq: np.ndarray  # (m,)
    echo_s: np.ndarray  # (m,) the POSE time each FORCE acknowledges
    force_n: np.ndarray  # (m, 3) device frame
    flags: np.ndarray  # (m,)
    physics_time_s: np.ndarray  # (m,)
    malformed: int
    cpu_fraction: float = 0.0  # CPU time of the device loop over its wall time

    def stats(self, rate_hz: float = 1000.0) -> dict[str, float | int | None]:
        m = len(self.received_s)
        out: dict[str, float | int | None] = {"poses_sent": int(len(self.sent_s)), "forces_received": int(m),
                                              "malformed_received": int(self.malformed),
                                              "cpu_fraction": self.cpu_fraction}
        if m < 3:
            return {**out, "rate_hz": float(m), "jitter_p99_ms": None, "latency_p95_ms": None,
                    "dropped": None, "realtime_factor": None, "peak_force_N": None}
        span = float(self.received_s[-1] - self.received_s[0])
        gaps = np.diff(self.received_s)
        jitter = np.abs(gaps - 1.0 / rate_hz) * 1e3
        fresh = self.echo_s > 0
        latency = (self.received_s[fresh] - self.echo_s[fresh]) * 1e3
        seqs = np.unique(self.seq.astype(np.int64))
        lost = int(seqs[-1] - seqs[0] + 1 - len(seqs))
        running = np.flatnonzero(np.diff(self.physics_time_s) != 0)
        rtf = None
        if len(running) > 1:
            i0, i1 = running[0], running[-1] + 1
            rtf = float((self.physics_time_s[i1] - self.physics_time_s[i0])
                        / max(self.received_s[i1] - self.received_s[i0], 1e-9))
        return {**out, "rate_hz": float((m - 1) / span) if span > 0 else None,
                "jitter_p99_ms": float(np.percentile(jitter, 99)),
                "latency_p95_ms": float(np.percentile(latency, 95)) if len(latency) else None,
                "dropped": lost, "realtime_factor": rtf,
                "peak_force_N": float(np.linalg.norm(self.force_n, axis=1).max())}


HAND_STIFFNESS_N_M = 400.0  # a relaxed grasp yields to the rendered force: human hand/arm endpoint stiffness is
# of the order of 10^2-10^3 N/m (Hajian & Howe 1997; Mussa-Ivaldi, Hogan & Bizzi 1985) [S, order of magnitude]
HAND_TIME_CONSTANT_S = 0.02  # ...and it yields through its own dynamics, not within one 1 ms tick [E]: setting
# x = x_intended + F / k on every packet made a loop of gain k_coupling / k_hand = 5 one tick late, which
# oscillated to the clamp whenever the force was non-zero (93-95 % of packets clamped); a first-order lag of
# tau is stable for tau > 6 ticks / 3 (|1 - 6 dt/tau| < 1) and reaches the same equilibrium (the two springs in
# series)


class SimulatedDevice:
    """A hand replaying ``motion``; with ``hand_stiffness_n_m`` (default) the hand yields to the force it feels,
    towards ``x = x_intended + F / k`` with the time constant ``HAND_TIME_CONSTANT_S`` (a person pushing into a
    wall is pushed back; a rigid replay would ram on, which no hand does); ``None`` replays the motion rigidly."""

    def __init__(self, mapping: DeviceMapping, motion: Motion, *, rate_hz: float = 1000.0,
                 hand_stiffness_n_m: float | None = HAND_STIFFNESS_N_M) -> None:
        self.mapping = mapping
        self.motion = motion
        self.rate_hz = float(rate_hz)
        self.hand_stiffness_n_m = hand_stiffness_n_m

    def sample(self, duration_s: float) -> list[tuple]:
        """The handle pose (device frame) at every period of ``duration_s``."""
        n = int(duration_s * self.rate_hz) + 1
        return [self.mapping.to_device(self.motion(k / self.rate_hz)) for k in range(n)]

    def run(self, address: tuple[str, int], duration_s: float, *, listen_after_s: float = 0.0,
            stop_sending_after_s: float | None = None, poses: list[tuple] | None = None) -> DeviceRecord:
        """Send poses for ``duration_s`` (or until ``stop_sending_after_s``), listening ``listen_after_s``
        longer; ``poses`` is :meth:`sample`'s list when it was read in advance."""
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.bind(("127.0.0.1", 0))
        sock.setblocking(False)
        period = 1.0 / self.rate_hz
        if poses is None:  # read before the run, as a device reads its encoders: no cost in the loop
            poses = self.sample(duration_s)
        sent: list[float] = []
        rows: list[tuple] = []
        malformed = 0
        t0, cpu0 = time.monotonic(), time.process_time()
        stop_send = t0 + (duration_s if stop_sending_after_s is None else min(stop_sending_after_s, duration_s))
        t_end = t0 + duration_s + listen_after_s
        next_send, seq = t0, 0
        give = np.zeros(3)  # the hand's displacement by the force it feels (device frame)
        alpha = min(1.0, period / HAND_TIME_CONSTANT_S)  # per force packet (one a period)
        try:
            while True:
                now = time.monotonic()
                if now >= t_end:
                    break
                if now >= next_send and now < stop_send:
                    p, q = poses[min(int((now - t0) * self.rate_hz), len(poses) - 1)]
                    try:
                        sock.sendto(encode_pose(seq, now, p + give, q), address)
                    except OSError:
                        pass
                    sent.append(now)
                    seq += 1
                    next_send += period
                    if now - next_send > period:
                        next_send = now + period
                    continue
                wait = (next_send if now < stop_send else t_end) - now
                ready, _, _ = select.select([sock], [], [], max(min(wait, t_end - now), 0.0))
                if not ready:
                    continue
                while True:
                    try:
                        data = sock.recv(FORCE_SIZE + 64)
                    except (BlockingIOError, InterruptedError):
                        break
                    except OSError:
                        continue
                    t_rx = time.monotonic()
                    try:
                        f = decode_force(data)
                    except ProtocolError:
                        malformed += 1
                        continue
                    rows.append((t_rx, f.seq, f.ack_seq, f.t_device_s, *f.force_n, f.flags, f.physics_time_s))
                    if self.hand_stiffness_n_m:
                        give += alpha * (np.asarray(f.force_n) / self.hand_stiffness_n_m - give)
        finally:
            sock.close()
        cpu = (time.process_time() - cpu0) / max(time.monotonic() - t0, 1e-9)
        arr = np.array(rows, dtype=float).reshape(-1, 9)
        return DeviceRecord(np.array(sent), arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3], arr[:, 4:7],
                            arr[:, 7].astype(np.int64), arr[:, 8], malformed, cpu)
