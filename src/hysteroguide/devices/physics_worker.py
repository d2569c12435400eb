"""The bridge's physics process: the FEM scene stepped in real time, its state shared without locks.

The force loop and the physics live in two processes (a Python thread would hold the 1 kHz loop behind the
FEM's step for several milliseconds at a time). They share two :class:`SharedSlot` seqlocks: the loop writes the
newest hand command (1 kHz), the physics writes a :class:`~.loop.Snapshot` after every step. Neither side ever
waits for the other: a reader that meets a write in progress reads again, a writer never blocks.

The physics follows the hand's pose at most ``BridgeConfig.max_command_speed_m_s`` and ``..._rotation_deg_s`` per
step of *simulated* time: a hand that moves faster than that, or a physics that runs slower than real time,
makes the scope lag, and the lag is felt as the coupling spring's pull (safe, passive), instead of large jumps
per step that each cost more contact work (measured: a command 5x faster than the simulated time slowed the
viscoelastic step from ~12 ms to ~60 ms, so a lagging physics fell further behind).

Pacing: steps are scheduled every ``dt`` of wall-clock time (150 Hz); a physics that falls more than 0.1 s behind
drops the backlog rather than racing to catch up, and the published physics time shows by how much it is behind
(the bridge's real-time factor).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from .loop import Snapshot

COMMAND_SIZE = 9  # engagement, valid, tip (3), axis (3), wall time
SNAPSHOT_SIZE = 20  # seq, wall, physics time, centre (3), velocity (3), axis (3), force (3), contacts, failed,
# unstable, the CPU time spent in steps so far, scene
_MAX_BACKLOG_S = 0.1
_IDLE_SLEEP_S = 0.002


class SharedSlot:
    """A seqlock over ``n`` float64 values in shared memory: one writer process, readers in any process."""

    def __init__(self, n: int, ctx: Any) -> None:
        self.n = n
        self._raw = ctx.RawArray("d", n + 1)
        self._view: np.ndarray | None = None

    def __getstate__(self) -> dict:
        return {"n": self.n, "_raw": self._raw}

    def __setstate__(self, state: dict) -> None:
        self.n, self._raw, self._view = state["n"], state["_raw"], None

    @property
    def _a(self) -> np.ndarray:
        if self._view is None:
            self._view = np.frombuffer(self._raw, dtype=np.float64)
        return self._view

    def write(self, values) -> None:
        a = self._a
        s = a[0]
        a[0] = s + 1.0  # odd: a write is in progress
        a[1:] = values
        a[0] = s + 2.0

    def read(self) -> np.ndarray | None:
        """The values of the last complete write (None before the first one)."""
        a = self._a
        for _ in range(1000):
            s = a[0]
            if s == 0.0:
                return None
            if int(s) % 2:
                continue
            v = a[1:].copy()
            if a[0] == s:
                return v
        return None


def encode_snapshot(s: Snapshot) -> np.ndarray:
    return np.concatenate([[s.seq, s.wall_time_s, s.physics_time_s], s.centre_m, s.velocity_m_s, s.axis,
                           s.tissue_force_n, [s.n_contacts, float(s.failed), float(s.unstable), s.step_cpu_s,
                                              s.scene]])


def decode_snapshot(v: np.ndarray | None) -> Snapshot | None:
    if v is None:
        return None
    return Snapshot(int(v[0]), float(v[1]), float(v[2]), v[3:6], v[6:9], v[9:12], v[12:15], int(v[15]),
                    bool(v[16]), bool(v[17]), float(v[18]), int(v[19]))


def sim_snapshot(sim, seq: int, *, unstable: bool = False, step_cpu_s: float = 0.0, scene: int = 0) -> Snapshot:
    """The state of a :class:`~hysteroguide.physics.fem_sim.FemTissueSim` the force loop renders from, stamped
    now (the bridge's physics process and the web trainer's env publish the same thing)."""
    body = sim.body
    return Snapshot(seq, time.monotonic(), sim.time_s, body.centre, body.v, body.axis, sim.last_force,
                    sim.last_contact.n_active if sim.last_contact is not None else 0, sim.failure is not None,
                    bool(unstable), step_cpu_s, scene)


def decode_command(v: np.ndarray | None):
    """``(engagement, hand pose or None, wall time it was written)`` of a command slot's values (None: never
    written)."""
    if v is None:
        return None
    from ..physics import ScopePose

    return int(v[0]), (ScopePose.make(v[2:5], v[5:8]) if v[1] != 0.0 else None), float(v[8])


def encode_command(engagement: int, pose, now: float) -> np.ndarray:
    if pose is None:
        return np.array([engagement, 0.0, 0, 0, 0, 1, 0, 0, now], dtype=float)
    return np.concatenate([[engagement, 1.0], pose.tip_position, pose.axis, [now]])


def physics_main(params, tissue: str, tissue_set: str, config, command: SharedSlot, snapshot: SharedSlot,
                 stop: Any, errors: Any) -> None:
    """Entry point of the physics process (``multiprocessing`` target); returns when ``stop`` is set."""
    try:
        _run(params, tissue, tissue_set, config, command, snapshot, stop)
    except Exception as exc:  # noqa: BLE001 - reported to the parent, which prints it in one line
        errors.put(f"{type(exc).__name__}: {exc}")


def rate_limited(current, target, max_step_m: float, max_turn_rad: float):
    """``current`` moved towards ``target`` by at most ``max_step_m`` (tip) and ``max_turn_rad`` (axis)."""
    from ..physics import ScopePose
    from ..physics.scope import rotate, rotation_between

    d = target.tip_position - current.tip_position
    n = float(np.linalg.norm(d))
    tip = target.tip_position if n <= max_step_m else current.tip_position + d * (max_step_m / n)
    turn = rotation_between(current.axis, target.axis)
    th = float(np.linalg.norm(turn))
    axis = target.axis if th <= max_turn_rad else rotate(current.axis, turn * (max_turn_rad / th))
    return ScopePose.make(tip, axis)


def _run(params, tissue: str, tissue_set: str, config, command: SharedSlot, snapshot: SharedSlot,
         stop: Any) -> None:
    from ..anatomy import build_anatomy
    from ..physics import ScopePose, SimulationUnstable
    from ..physics.fem_sim import FemTissueSim
    from ..physics.tissue import TissueModel
    from .mapping import DeviceMapping

    anatomy = build_anatomy(params)
    sim = FemTissueSim(anatomy, tissue=TissueModel.named(tissue, tissue_set))
    home = DeviceMapping.for_anatomy(anatomy).home_pose()
    approach, os_ = anatomy.geometry.approach_direction, anatomy.external_os
    seq, unstable, engagement, step_cpu = 0, False, 0, 0.0
    sim.reset(home)
    current = home
    max_step = config.max_command_speed_m_s * sim.dt
    max_turn = np.radians(config.max_command_rotation_deg_s) * sim.dt

    def publish() -> None:
        snapshot.write(encode_snapshot(sim_snapshot(sim, seq, unstable=unstable, step_cpu_s=step_cpu)))

    publish()
    next_step: float | None = None
    while not stop.is_set():
        cmd = command.read()
        if cmd is None or cmd[1] == 0.0:
            next_step = None  # no client: the scene waits (and says it is alive)
            publish()
            time.sleep(_IDLE_SLEEP_S)
            continue
        hand = ScopePose.make(cmd[2:5], cmd[5:8])
        if int(cmd[0]) != engagement:  # a new client: a fresh scene, the scope at the hand if that is outside
            engagement = int(cmd[0])
            outside = float((hand.tip_position - os_) @ approach) < -1e-3
            current = hand if outside else home
            sim.reset(current)
            unstable, next_step = False, None
        if unstable:
            publish()
            time.sleep(_IDLE_SLEEP_S)
            continue
        now = time.monotonic()
        if next_step is None or now - next_step > _MAX_BACKLOG_S:
            next_step = now
        elif next_step > now:
            time.sleep(next_step - now)
        cpu0 = time.process_time()
        current = rate_limited(current, hand, max_step, max_turn)
        try:
            sim.step(current)
        except SimulationUnstable:
            unstable = True
        step_cpu += time.process_time() - cpu0
        seq += 1
        publish()
        next_step += sim.dt
