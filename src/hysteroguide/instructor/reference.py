"""The expert reference the instructor measures a trainee against: per canal-depth bin, the expert cohort's
distributions of the five step features (§4.4 of ``shared/reference/instructor-evidence.md``).

Features of a step (at the policy rate, 30 Hz), computed the same way online (:func:`step_features`) and from a
recorded :class:`~hysteroguide.trajectory.Trajectory` (:func:`trajectory_features`):

| feature | unit | meaning |
|---|---|---|
| ``force_n`` | N | |F| of the tissue on the scope |
| ``force_rate_n_s`` | N/s | d|F|/dt (rising force is the upper tail) |
| ``speed_mm_s`` | mm/s | tip speed |
| ``offset_mm`` | mm | distance of the tip from the resting centreline |
| ``heading_deg`` | degrees | angle between the scope axis and the centreline tangent at the tip's depth |

``depth_mm`` is the tip's arc length along the centreline (0 at the external os). The reference keeps, for every
2 mm depth bin, each feature's sorted expert values (an empirical CDF), and the idle spells (tip slower than
1 mm/s, as in the metrics) that started in the bin.

Two more series, for the "slow down" rule only (:data:`RULE_FEATURES`; the score keeps the five above):

| series | unit | meaning |
|---|---|---|
| ``advance_mm_s`` | mm/s | progress along the canal: the rate of change of ``depth_mm`` over :data:`RULE_WINDOW_S` |
| ``force_rise_n_s`` | N/s | the rate of change of the force magnitude over the same window |

Why: pushing too fast *along the canal* is what the rule means to catch (instructor-evidence.md §4.2, "advance
slowly through the internal os"); the 3-D tip displacement between two policy steps also counts tremor and lateral
corrections as speed. Both series are computed by one :class:`WindowRate`, online and from a recording. (The
input was not why the rule fired its 5 allowed messages in every instructed attempt: replayed through the
instructor, the experts themselves heard "slow down" 4.8 times a trial, since 5 % of their own samples exceed
their P95; ``InstructorConfig.slow_dwell_s`` is the answer to that, ``benchmarks/instructor_expert_messages.py``.)
"""

from __future__ import annotations

import bisect
import functools
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy
from ..metrics.motion import IDLE_SPEED_THRESHOLD_M_S
from ..trajectory import Trajectory

FEATURES = ("force_n", "force_rate_n_s", "speed_mm_s", "offset_mm", "heading_deg")
RULE_FEATURES = ("advance_mm_s", "force_rise_n_s")
RULE_WINDOW_S = 0.2  # the rates of the "slow down" rule over 0.2 s (6 policy steps), as the score's window [E]
MIN_BIN_SAMPLES = 30  # a bin with fewer expert samples borrows its nearest neighbours' [E]


def _heading_deg(anatomy: Anatomy, s: np.ndarray, axis: np.ndarray) -> np.ndarray:
    t = anatomy.geometry.tangent(np.clip(s, 0.0, None))
    cos = np.clip(np.einsum("ij,ij->i", t, axis) / np.linalg.norm(axis, axis=1), -1.0, 1.0)
    return np.degrees(np.arccos(cos))


class WindowRate:
    """The rate of change of a series over the last ``window_s``: (newest - reference) / their time apart, the
    reference being the newest sample at least ``window_s`` older than the newest (the oldest while none is);
    0 until there are two samples."""

    def __init__(self, window_s: float = RULE_WINDOW_S) -> None:
        self.window_s = float(window_s)
        self.reset()

    def reset(self) -> None:
        self._t: deque[float] = deque()
        self._v: deque[float] = deque()

    def update(self, t: float, value: float) -> float:
        self._t.append(float(t))
        self._v.append(float(value))
        while len(self._t) > 2 and self._t[-1] - self._t[1] >= self.window_s - 1e-9:
            self._t.popleft()
            self._v.popleft()
        span = self._t[-1] - self._t[0]
        return (self._v[-1] - self._v[0]) / span if span > 0 else 0.0


def window_rates(t: np.ndarray, values: np.ndarray, window_s: float = RULE_WINDOW_S) -> np.ndarray:
    """:class:`WindowRate` over a whole series (what the instructor computed online at each sample)."""
    rate = WindowRate(window_s)
    return np.array([rate.update(ti, vi) for ti, vi in zip(t, values, strict=True)], dtype=float)


def trajectory_features(anatomy: Anatomy, traj: Trajectory, frame_skip: int = 5) -> dict[str, np.ndarray]:
    """The step features of a recorded attempt, sampled every ``frame_skip`` physics steps (the policy rate),
    with the rule series (:data:`RULE_FEATURES`)."""
    idx = np.arange(0, traj.n_steps, frame_skip)
    t = traj.time_s[idx]
    tip = traj.tip_m[idx]
    force = np.linalg.norm(traj.force_n[idx], axis=1)
    s, dist = anatomy.geometry.project(tip)
    dt = np.diff(t, prepend=t[0] - frame_skip * traj.dt if len(t) > 1 else t[0] - 1.0)
    dt = np.where(dt > 0, dt, np.nan)
    speed = np.linalg.norm(np.diff(tip, axis=0, prepend=tip[:1]), axis=1) / dt
    rate = np.diff(force, prepend=force[:1]) / dt
    return {"time_s": t, "depth_mm": s * 1e3, "force_n": force, "force_rate_n_s": np.nan_to_num(rate),
            "speed_mm_s": np.nan_to_num(speed) * 1e3, "offset_mm": dist * 1e3,
            "heading_deg": _heading_deg(anatomy, s, traj.axis[idx]),
            "advance_mm_s": window_rates(t, s * 1e3), "force_rise_n_s": window_rates(t, force)}


def step_features(anatomy: Anatomy, tip: np.ndarray, axis: np.ndarray, force_n: float, prev_tip: np.ndarray | None,
                  prev_force_n: float | None, dt: float) -> dict[str, float]:
    """The step features of one policy step, from the current and the previous tip and force."""
    s, dist = anatomy.geometry.project(np.asarray(tip, dtype=float).reshape(1, 3))
    speed = 0.0 if prev_tip is None else float(np.linalg.norm(tip - prev_tip)) / dt
    rate = 0.0 if prev_force_n is None else (force_n - prev_force_n) / dt
    heading = float(_heading_deg(anatomy, s, np.asarray(axis, dtype=float).reshape(1, 3))[0])
    return {"depth_mm": float(s[0]) * 1e3, "force_n": float(force_n), "force_rate_n_s": float(rate),
            "speed_mm_s": speed * 1e3, "offset_mm": float(dist[0]) * 1e3, "heading_deg": heading}


def idle_spells(t: np.ndarray, depth_mm: np.ndarray, speed_mm_s: np.ndarray) -> list[tuple[float, float]]:
    """(depth where it started, duration in s) of each spell slower than the metrics' idle threshold."""
    idle = speed_mm_s < IDLE_SPEED_THRESHOLD_M_S * 1e3
    spells, start = [], None
    for i, flag in enumerate(idle):
        if flag and start is None:
            start = i
        if (not flag or i == len(idle) - 1) and start is not None:
            end = i if not flag else i + 1
            if end - start >= 2:
                spells.append((float(depth_mm[start]), float(t[min(end, len(t) - 1)] - t[start])))
            start = None
    return spells


def exceedances_of(percentiles: dict[str, float], tail: float) -> dict[str, float]:
    """Per feature (:data:`FEATURES`), how far its expert percentile lies above ``tail``, scaled to [0, 1] (§4.4)."""
    return {k: max(0.0, percentiles[k] - tail) / (100.0 - tail) for k in FEATURES}


@dataclass(frozen=True)
class ExpertReference:
    """Per depth bin: the sorted expert values of each feature, and the experts' idle-spell durations."""

    bin_mm: float
    edges_mm: np.ndarray  # (B+1,) bin edges
    values: dict[str, list[np.ndarray]]  # feature -> per bin, sorted expert values
    idle_s: list[np.ndarray]  # per bin, sorted idle-spell durations (s)
    n_trials: int

    @classmethod
    def from_trajectories(cls, anatomy: Anatomy, trajectories: Sequence[Trajectory], *, bin_mm: float = 2.0,
                          frame_skip: int = 5) -> ExpertReference:
        if not trajectories:
            raise ValueError("the expert reference needs at least one expert trajectory")
        feats = [trajectory_features(anatomy, tr, frame_skip) for tr in trajectories]
        depth = np.concatenate([f["depth_mm"] for f in feats])
        lo = np.floor(min(depth.min(), 0.0) / bin_mm) * bin_mm
        hi = np.ceil(depth.max() / bin_mm) * bin_mm + bin_mm
        edges = np.arange(lo, hi + 0.5 * bin_mm, bin_mm)
        nb = len(edges) - 1
        which = np.clip(np.digitize(depth, edges) - 1, 0, nb - 1)
        values = {}
        for name in FEATURES + RULE_FEATURES:
            col = np.concatenate([f[name] for f in feats])
            values[name] = [np.sort(col[which == b]) for b in range(nb)]
        spells = [sp for f in feats for sp in idle_spells(f["time_s"], f["depth_mm"], f["speed_mm_s"])]
        idle = [[] for _ in range(nb)]
        for d, dur in spells:
            idle[int(np.clip(np.digitize(d, edges) - 1, 0, nb - 1))].append(dur)
        return cls(bin_mm, edges, values, [np.sort(np.asarray(v, dtype=float)) for v in idle], len(trajectories))

    def bin_of(self, depth_mm: float) -> int:
        # np.digitize(depth, edges) - 1, clipped to the bins (bisect_right is digitize on increasing edges, NaN
        # included: both put it past the last edge), without numpy's per-call overhead: ~12 calls a policy step
        return min(max(bisect.bisect_right(self._edges, depth_mm) - 1, 0), len(self._edges) - 2)

    @functools.cached_property
    def _edges(self) -> list[float]:
        return [float(e) for e in self.edges_mm]

    def _samples(self, series: list[np.ndarray], b: int, minimum: int) -> np.ndarray:
        """The bin's samples, widened symmetrically to neighbouring bins until there are ``minimum`` (sorted;
        computed once per series and bin: the instructor asks every step)."""
        key = (id(series), b, minimum)
        if key not in self._pooled:
            self._pooled[key] = self._pool(series, b, minimum)
        return self._pooled[key]

    @functools.cached_property
    def _pooled(self) -> dict[tuple[int, int, int], np.ndarray]:
        return {}

    @staticmethod
    def _pool(series: list[np.ndarray], b: int, minimum: int) -> np.ndarray:
        nb = len(series)
        for width in range(nb):
            lo, hi = max(0, b - width), min(nb, b + width + 1)
            pooled = np.concatenate(series[lo:hi])
            if len(pooled) >= minimum or (lo == 0 and hi == nb):
                return np.sort(pooled)
        return np.sort(np.concatenate(series))

    def percentile_of(self, feature: str, depth_mm: float, value: float) -> float:
        """Empirical CDF of the experts' ``feature`` at this depth, evaluated at ``value`` (0-100)."""
        x = self._samples(self.values[feature], self.bin_of(depth_mm), MIN_BIN_SAMPLES)
        if len(x) == 0:
            return 50.0
        return 100.0 * float(np.searchsorted(x, value, side="right")) / len(x)

    def quantile(self, feature: str, depth_mm: float, q: float) -> float:
        """The experts' q-th percentile of ``feature`` at this depth (computed once per feature, bin and q)."""
        key = (feature, self.bin_of(depth_mm), float(q))
        if key not in self._quantiles:
            x = self._samples(self.values[feature], key[1], MIN_BIN_SAMPLES)
            self._quantiles[key] = float(np.percentile(x, q)) if len(x) else float("nan")
        return self._quantiles[key]

    @functools.cached_property
    def _quantiles(self) -> dict[tuple[str, int, float], float]:
        return {}

    def exceedances(self, depth_mm: float, values: dict[str, float], tail: float) -> dict[str, float]:
        """Per feature, how far its expert percentile here lies above ``tail``, scaled to [0, 1] (§4.4)."""
        return exceedances_of({k: self.percentile_of(k, depth_mm, values[k]) for k in FEATURES}, tail)

    def idle_quantile(self, depth_mm: float, q: float) -> float:
        """The experts' q-th percentile of idle-spell duration starting at this depth (s)."""
        x = self._samples(self.idle_s, self.bin_of(depth_mm), 5)
        return float(np.percentile(x, q)) if len(x) else float("inf")
