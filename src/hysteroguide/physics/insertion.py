"""The scripted insertion: the tip follows the centreline while the shaft pivots at the external os.

This is what a hand does with a rigid scope (the os is the fulcrum once the tip is in the canal). It drives
``hysteroguide simulate``, the physics benchmark and the physics tests, on any :class:`TissueSim` backend.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy
from .types import ScopePose, SimulationUnstable, TissueSim

APPROACH_START_M = 6e-3  # the tip starts this far outside the external os [E]
APPROACH_DURATION_S = 1.0  # reaching the os and aligning with the canal [E]
INSERTION_SPEED_M_S = 4e-3  # hand-like advance; ~10 s for the canal and cavity entry [E]
OVERSHOOT_M = 3e-3  # the path continues past the last checkpoint [E]
SETTLE_S = 1.0  # extra time at the end of the path before giving up


@dataclass(frozen=True)
class ScriptedInsertion:
    """Commanded pose as a function of time for one anatomy."""

    anatomy: Anatomy
    speed_m_s: float = INSERTION_SPEED_M_S

    @property
    def path_end_m(self) -> float:
        return float(self.anatomy.checkpoint_arclength_m[-1] + OVERSHOOT_M)

    @property
    def duration_s(self) -> float:
        return APPROACH_DURATION_S + self.path_end_m / self.speed_m_s

    def initial_pose(self) -> ScopePose:
        a = self.anatomy.geometry.approach_direction
        return ScopePose.make(self.anatomy.external_os - APPROACH_START_M * a, a)

    def pose(self, t: float) -> ScopePose:
        geo = self.anatomy.geometry
        a = geo.approach_direction
        d0 = geo.tangent(np.zeros(1))[0]
        if t < APPROACH_DURATION_S:
            u = _min_jerk(t / APPROACH_DURATION_S)
            tip = self.anatomy.external_os - (1 - u) * APPROACH_START_M * a
            return ScopePose.make(tip, (1 - u) * a + u * d0)
        s = min((t - APPROACH_DURATION_S) * self.speed_m_s, self.path_end_m)
        tip = geo.point(np.array([s]))[0]
        chord = tip - self.anatomy.external_os
        # pivot at the os: the axis is the chord, blended in over the first 2 mm where it is ill-defined
        w = min(s / 2e-3, 1.0)
        axis = (1 - w) * d0 + w * chord / max(np.linalg.norm(chord), 1e-9)
        return ScopePose.make(tip, axis)


def _min_jerk(u: float) -> float:
    u = min(max(u, 0.0), 1.0)
    return u**3 * (10 - 15 * u + 6 * u * u)


@dataclass(frozen=True)
class InsertionRecord:
    """Per-step record of one scripted insertion (physics rate)."""

    time_s: np.ndarray
    command_tip_m: np.ndarray
    command_axis: np.ndarray
    tip_m: np.ndarray
    axis: np.ndarray
    force_n: np.ndarray
    max_penetration_m: np.ndarray
    n_contacts: np.ndarray
    reached_cavity: bool
    finite: bool
    wall_time_s: float  # the whole loop: the script's commands and the recording included
    step_time_s: float  # the sim's steps alone (the sum of their wall times)
    failure: dict | None = None  # the tissue-failure event, if the backend reported one (FEM)

    @property
    def steps(self) -> int:
        return len(self.time_s)

    @property
    def steps_per_second(self) -> float:
        """Physics steps per second of the sim's steps alone (the scripted path's own geometry, ~0.4 ms a step
        in Python, is not physics; before issue 16 this rate was of the whole loop)."""
        return self.steps / self.step_time_s if self.step_time_s > 0 else float("nan")

    def summary(self, anatomy: Anatomy, backend: str) -> dict[str, float | int | bool | str]:
        """The figures ``hysteroguide simulate`` reports (forces over every step of the record)."""
        mag = np.linalg.norm(self.force_n, axis=1) if self.steps else np.zeros(1)
        return {
            "backend": backend,
            "reached_cavity": bool(self.reached_cavity),
            "peak_force_N": float(mag.max()),
            "mean_force_N": float(mag.mean()),
            "max_penetration_mm": float(self.max_penetration_m.max() * 1e3) if self.steps else 0.0,
            "n_tetrahedra": anatomy.n_tetrahedra,
            "n_collision_triangles": anatomy.n_collision_triangles,
            "n_visual_faces": anatomy.n_visual_faces,
            "steps": self.steps,
            "simulated_time_s": float(self.time_s[-1]) if self.steps else 0.0,
            "wall_time_s": float(self.wall_time_s),
            "step_time_s": float(self.step_time_s),
            "steps_per_second": float(self.steps_per_second),
            "finite": bool(self.finite),
            "failure": self.failure["kind"] if self.failure else None,
        }

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: getattr(self, k) for k in ("time_s", "command_tip_m", "command_axis", "tip_m", "axis",
                                               "force_n", "max_penetration_m", "n_contacts")}


def tip_reached_cavity(anatomy: Anatomy, tip: np.ndarray) -> bool:
    """Success: the tip is inside the cavity and past the last checkpoint along the centreline."""
    p = np.asarray(tip, dtype=float).reshape(1, 3)
    if anatomy.geometry.cavity_level(p)[0] >= 1.0:  # cheap test first: not in the cavity
        return False
    s, _ = anatomy.geometry.project(p)
    return bool(s[0] >= anatomy.checkpoint_arclength_m[-1])


def run_insertion(
    sim: TissueSim,
    *,
    speed_m_s: float = INSERTION_SPEED_M_S,
    max_steps: int | None = None,
    stop_at_cavity: bool = True,
    progress: Callable[[int, int], None] | None = None,
) -> InsertionRecord:
    """Drive ``sim`` along the scripted insertion until the tip is in the cavity (or the path ends)."""
    script = ScriptedInsertion(sim.anatomy, speed_m_s)
    sim.reset(script.initial_pose())
    total = int(np.ceil((script.duration_s + SETTLE_S) / sim.dt))
    if max_steps is not None:
        total = min(total, max_steps)
    rows: dict[str, list] = {k: [] for k in ("t", "ct", "ca", "tip", "ax", "f", "pen", "nc")}
    reached, finite, failure = False, True, None
    start = time.perf_counter()
    stepping = 0.0
    for k in range(total):
        cmd = script.pose((k + 1) * sim.dt)
        t0 = time.perf_counter()
        try:
            res = sim.step(cmd)
        except SimulationUnstable:
            finite = False
            break
        finally:
            stepping += time.perf_counter() - t0
        rows["t"].append(res.time_s)
        rows["ct"].append(cmd.tip_position)
        rows["ca"].append(cmd.axis)
        rows["tip"].append(res.tip_position)
        rows["ax"].append(res.axis)
        rows["f"].append(res.force_n)
        rows["pen"].append(res.max_penetration_m)
        rows["nc"].append(res.n_contacts)
        if progress is not None:
            progress(k + 1, total)
        if res.failure is not None and failure is None:
            failure = res.failure.to_dict()
        if tip_reached_cavity(sim.anatomy, res.tip_position):
            reached = True
            if stop_at_cavity:
                break
    wall = time.perf_counter() - start

    def arr(key: str, shape: tuple[int, ...]) -> np.ndarray:
        return np.asarray(rows[key], dtype=float).reshape((-1, *shape))

    return InsertionRecord(
        time_s=arr("t", ()),
        command_tip_m=arr("ct", (3,)),
        command_axis=arr("ca", (3,)),
        tip_m=arr("tip", (3,)),
        axis=arr("ax", (3,)),
        force_n=arr("f", (3,)),
        max_penetration_m=arr("pen", ()),
        n_contacts=np.asarray(rows["nc"], dtype=np.int64),
        reached_cavity=reached,
        finite=finite,
        wall_time_s=wall,
        step_time_s=stepping,
        failure=failure,
    )
