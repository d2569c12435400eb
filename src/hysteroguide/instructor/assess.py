"""`assess(trajectory, cohort)`: the offline assessment of one attempt against the expert cohort (§4.5 of
``shared/reference/instructor-evidence.md``).

- **metrics**: the paper's four (F_max, F_i, F_FFT, t_e) plus path length, smoothness (SPARC) and idle time;
  each with its value, its percentile in the cohort's trials (on the "worse" scale: 100 = worse than every
  expert; SPARC is higher-is-better, so it is flipped) and a band: green up to the cohort's P75 (inside or
  better than its interquartile range), amber up to its worst trial, red beyond [E];
- **force zones**: seconds in green / amber / red / stop, replayed at 30 Hz with the instructor's own zone logic;
  the red-or-worse and stop spells (count, longest);
- **the step score** over time (the instructor's expert-band score) and the **three worst moments**: the
  lowest 1 s windows, at least 2 s apart, each with the feature that lowered it;
- **two tips**, rule-based, from the features with the largest exceedances;
- **expert-likeness**: the probability that the attempt is an expert's, from the logistic regression of
  :mod:`.likeness` trained on the cohort vs simulated novices, with its cross-validated accuracy
  (``expert_likeness_cv_accuracy``). ``assess`` uses the classifier passed in, else the one cached for this
  cohort (``hysteroguide instructor likeness`` builds it); without either, ``expert_likeness`` is ``None`` and
  ``notes`` says why.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..metrics import attempt_metrics
from ..trajectory import Trajectory
from .cohort import ExpertCohort, check_same_anatomy
from .config import InstructorConfig
from .cues import ZONES, ForceZone
from .instructor import window_score
from .likeness import LikenessClassifier, cached_likeness
from .reference import FEATURES, trajectory_features

ASSESSED_METRICS = ("max_force_N", "integral_force_Ns", "force_fft", "execution_time_s", "path_length_mm",
                    "smoothness", "idle_time_s")
HIGHER_IS_BETTER = frozenset({"smoothness"})
WORST_WINDOW_S = 1.0
WORST_SEPARATION_S = 2.0
TIPS = {
    "force_n": "Ease off as soon as the wall pushes back: let the force fall before you advance again.",
    "force_rate_n_s": "Advance in small steps: your force rose faster than the experts' - stop when you feel "
                      "resistance building.",
    "speed_mm_s": "Slow down where the canal narrows: the experts advance at a few mm/s and pause at the "
                  "internal os.",
    "offset_mm": "Keep the tip in the middle of the lumen: aim for the dark centre of the canal in the view.",
    "heading_deg": "Align the scope with the canal before pushing: re-aim the shaft along the canal's course.",
}


@dataclass(frozen=True)
class Assessment:
    success: bool
    outcome: str
    metrics: dict[str, dict[str, Any]]  # name -> value, percentile, band, cohort_median, cohort_iqr
    force_zones_s: dict[str, float]
    red_events: dict[str, float]  # count, longest_s (red or stop)
    stop_events: dict[str, float]
    worst_moments: list[dict[str, Any]]  # t_s, score, cause
    tips: list[str]
    expert_likeness: float | None
    expert_likeness_cv_accuracy: float | None = None
    series: dict[str, list[float]] = field(repr=False, default_factory=dict)  # t, force, zone, score, depth
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _band(value: float, x: np.ndarray, higher_better: bool) -> tuple[float, str]:
    if not np.isfinite(value) or len(x) == 0:
        return float("nan"), "n/a"
    v, xs = (-value, -x) if higher_better else (value, x)
    pct = 100.0 * float(np.mean(xs < v) + 0.5 * np.mean(xs == v))
    band = "green" if v <= np.percentile(xs, 75) else ("amber" if v <= xs.max() else "red")
    return pct, band


def _spells(mask: np.ndarray, dt: float) -> dict[str, float]:
    runs, n = [], 0
    for m in mask:
        if m:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    if n:
        runs.append(n)
    return {"count": len(runs), "longest_s": max(runs, default=0) * dt}


def assess(trajectory: Trajectory, cohort: ExpertCohort, config: InstructorConfig | None = None,
           frame_skip: int = 5, likeness: LikenessClassifier | None = None) -> Assessment:
    """The assessment of ``trajectory`` (any person's or policy's attempt) against ``cohort``; ``likeness``: the
    expert-likeness classifier (default: the one cached for ``cohort``, if any)."""
    c = config or InstructorConfig()
    if trajectory.n_steps < 2:
        raise ValueError("the trajectory has fewer than 2 samples: nothing to assess")
    check_same_anatomy(cohort, trajectory)
    ref = cohort.reference
    m = attempt_metrics(trajectory)
    metrics = {}
    for name in ASSESSED_METRICS:
        value = float(getattr(m, name))
        x = cohort.metric_values(name)
        pct, band = _band(value, x, name in HIGHER_IS_BETTER)
        metrics[name] = {"value": value, "percentile": pct, "band": band,
                         "cohort_median": float(np.median(x)) if len(x) else float("nan"),
                         "cohort_iqr": [float(np.percentile(x, 25)), float(np.percentile(x, 75))] if len(x) else []}
    f = trajectory_features(cohort.anatomy, trajectory, frame_skip)
    t = f["time_s"]
    dt = float(np.median(np.diff(t))) if len(t) > 1 else frame_skip / 150.0
    zone = ForceZone(c)
    zones, exceed, scores, causes = [], [], [], []
    window = max(1, round(c.score_window_s / dt))
    for i in range(len(t)):
        d = float(f["depth_mm"][i])
        zones.append(zone.update(float(t[i]), float(f["force_n"][i]), ref.quantile("force_n", d, c.green_percentile)))
        exceed.append(ref.exceedances(d, {k: float(f[k][i]) for k in FEATURES}, c.score_tail_percentile))
        s, _, cause = window_score(exceed[-window:], c)
        scores.append(s)
        causes.append(cause)
    zones_arr = np.array(zones)
    zone_s = {z: float(np.sum(zones_arr == z) * dt) for z in ZONES}
    # worst moments: the lowest 1 s windows of the score, at least 2 s apart
    w = max(1, round(WORST_WINDOW_S / dt))
    sc = np.array(scores)
    mean_w = np.convolve(sc, np.ones(w) / w, mode="valid") if len(sc) >= w else np.array([sc.mean()])
    worst, taken = [], []
    for i in np.argsort(mean_w, kind="stable"):
        centre = float(t[min(i + w // 2, len(t) - 1)])
        if mean_w[i] >= c.score_green_min or any(abs(centre - u) < WORST_SEPARATION_S for u in taken):
            continue
        seg = exceed[i:i + w]
        cause = max(FEATURES, key=lambda k: float(np.mean([e[k] for e in seg])))
        worst.append({"t_s": centre, "score": float(mean_w[i]), "cause": cause})
        taken.append(centre)
        if len(worst) == 3:
            break
    total = {k: float(np.sum([e[k] for e in exceed])) for k in FEATURES}
    ranked = [k for k in sorted(FEATURES, key=lambda k: -total[k]) if total[k] > 0][:2]
    tips = [TIPS[k] for k in ranked] or ["Expert-like throughout: keep the same pace and touch."]
    clf = likeness if likeness is not None else cached_likeness(cohort)
    if clf is not None:
        p_expert, cv = clf.probability(cohort.anatomy, trajectory), clf.cv_accuracy
        notes = [f"expert_likeness: {clf.describe()}"]
    else:
        p_expert, cv = None, None
        notes = ["expert_likeness needs the classifier of this cohort against simulated novices: build it with "
                 "'hysteroguide instructor likeness' (or pass one to assess())"]
    return Assessment(
        success=bool(trajectory.success), outcome=trajectory.outcome, metrics=metrics, force_zones_s=zone_s,
        red_events=_spells(np.isin(zones_arr, ("red", "stop")), dt), stop_events=_spells(zones_arr == "stop", dt),
        worst_moments=worst, tips=tips, expert_likeness=p_expert, expert_likeness_cv_accuracy=cv,
        series={"t_s": t.tolist(), "force_n": f["force_n"].tolist(), "zone": zones, "score": scores,
                "depth_mm": f["depth_mm"].tolist()},
        notes=notes)
