"""Expert-likeness: the probability that an attempt came from the expert cohort rather than from a novice
(§4.5 item 6 of ``shared/reference/instructor-evidence.md``: "a classifier trained on cohort vs simulated
novices, with its cross-validated accuracy printed beside it"; the VOA reached 92 % with 4 metrics [S]).

A logistic regression (L2-penalised, fitted by L-BFGS in scipy; no new dependency) on ten trial features, each
standardised on the training set:

| feature | what |
|---|---|
| ``log_duration_s`` | log of the attempt's duration |
| ``max_force_N`` | F_max |
| ``mean_force_N`` | mean |F| over the attempt |
| ``log_integral_force_Ns`` | log F_i |
| ``force_rate_p90_N_s`` | P90 of d|F|/dt at 30 Hz |
| ``log_path_length_mm`` | log of the tip's path length |
| ``smoothness`` | SPARC of the tip speed |
| ``idle_fraction`` | idle time / duration |
| ``offset_mean_mm`` | mean distance of the tip from the centreline |
| ``heading_p90_deg`` | P90 of the angle between the scope and the canal |

This room does not know where the trials come from: :meth:`LikenessClassifier.fit` takes expert and novice
trajectories from its caller (``hysteroguide.evaluation.defaults.default_likeness`` builds the cached one from
the default cohort and the simulated novices). The cross-validated accuracy is that of stratified k-fold
(default 5) with the folds drawn from the generator passed in.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import minimize

from .._io import cache_dir, write_json
from ..anatomy import Anatomy
from ..metrics import attempt_metrics
from ..trajectory import Trajectory
from .reference import trajectory_features

LIKENESS_FEATURES = ("log_duration_s", "max_force_N", "mean_force_N", "log_integral_force_Ns", "force_rate_p90_N_s",
                     "log_path_length_mm", "smoothness", "idle_fraction", "offset_mean_mm", "heading_p90_deg")
LIKENESS_FORMAT = 1
DEFAULT_L2 = 1.0  # ridge penalty on the standardised weights (few trials: keep the model simple) [E]


def likeness_features(anatomy: Anatomy, traj: Trajectory, frame_skip: int = 5) -> np.ndarray:
    """The ten features of one attempt (see the module table)."""
    m = attempt_metrics(traj)
    f = trajectory_features(anatomy, traj, frame_skip)
    duration = max(float(traj.time_s[-1] - traj.time_s[0]), 1e-3)
    force = np.linalg.norm(traj.force_n, axis=1)
    return np.array([
        math.log(duration), m.max_force_N, float(force.mean()), math.log(max(m.integral_force_Ns, 1e-6)),
        float(np.percentile(f["force_rate_n_s"], 90)), math.log(max(m.path_length_mm, 1e-3)),
        float(m.smoothness) if np.isfinite(m.smoothness) else 0.0, m.idle_time_s / duration,
        float(np.mean(f["offset_mm"])), float(np.percentile(f["heading_deg"], 90)),
    ], dtype=float)


def _fit_logistic(x: np.ndarray, y: np.ndarray, l2: float) -> tuple[np.ndarray, float]:
    """Weights and bias minimising the mean log-loss + l2/(2n) |w|² (bias unpenalised)."""
    n, d = x.shape

    def loss(theta: np.ndarray) -> tuple[float, np.ndarray]:
        w, b = theta[:d], theta[d]
        z = x @ w + b
        # log(1 + e^z) - y z, stably
        val = np.logaddexp(0.0, z) - y * z
        p = 0.5 * (1.0 + np.tanh(0.5 * z))
        g = p - y
        total = float(val.sum() + 0.5 * l2 * w @ w) / n
        grad = np.concatenate([x.T @ g + l2 * w, [g.sum()]]) / n
        return total, grad

    res = minimize(loss, np.zeros(d + 1), jac=True, method="L-BFGS-B")
    return res.x[:d], float(res.x[d])


@dataclass(frozen=True)
class LikenessClassifier:
    feature_names: tuple[str, ...]
    mean: tuple[float, ...]
    scale: tuple[float, ...]
    weights: tuple[float, ...]
    bias: float
    cv_accuracy: float  # stratified k-fold accuracy on the training trials
    cv_folds: int
    n_experts: int
    n_novices: int
    l2: float
    cohort_key: str = ""  # the cohort it was trained against (see :func:`cohort_key`)

    @classmethod
    def fit(cls, anatomy: Anatomy, experts: Sequence[Trajectory], novices: Sequence[Trajectory],
            rng: np.random.Generator, *, folds: int = 5, l2: float = DEFAULT_L2,
            cohort_key: str = "") -> LikenessClassifier:
        if len(experts) < 2 or len(novices) < 2:
            raise ValueError(f"the likeness classifier needs at least 2 expert and 2 novice trials, got "
                             f"{len(experts)} and {len(novices)}")
        x = np.stack([likeness_features(anatomy, t) for t in (*experts, *novices)])
        y = np.concatenate([np.ones(len(experts)), np.zeros(len(novices))])
        return cls.fit_features(x, y, rng, folds=folds, l2=l2, cohort_key=cohort_key)

    @classmethod
    def fit_features(cls, x: np.ndarray, y: np.ndarray, rng: np.random.Generator, *, folds: int = 5,
                     l2: float = DEFAULT_L2, cohort_key: str = "") -> LikenessClassifier:
        """Fit on a feature matrix (rows: trials; ``y`` 1 = expert, 0 = novice) and cross-validate."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        k = int(min(folds, np.sum(y == 1), np.sum(y == 0)))
        fold = np.empty(len(y), dtype=int)
        for label in (0, 1):  # stratified: each class dealt round-robin over the folds in a random order
            idx = rng.permutation(np.flatnonzero(y == label))
            fold[idx] = np.arange(len(idx)) % k
        correct = 0
        for f in range(k):
            train, test = fold != f, fold == f
            mu, sd = _standardiser(x[train])
            w, b = _fit_logistic((x[train] - mu) / sd, y[train], l2)
            correct += int(np.sum(((((x[test] - mu) / sd) @ w + b) > 0) == (y[test] == 1)))
        mu, sd = _standardiser(x)
        w, b = _fit_logistic((x - mu) / sd, y, l2)
        return cls(LIKENESS_FEATURES, tuple(mu.tolist()), tuple(sd.tolist()), tuple(w.tolist()), b,
                   correct / len(y), k, int(np.sum(y == 1)), int(np.sum(y == 0)), l2, cohort_key)

    def probability_of_features(self, features: np.ndarray) -> float:
        z = (np.asarray(features, dtype=float) - np.asarray(self.mean)) / np.asarray(self.scale)
        return float(1.0 / (1.0 + math.exp(-float(z @ np.asarray(self.weights) + self.bias))))

    def probability(self, anatomy: Anatomy, traj: Trajectory) -> float:
        """P(expert | the attempt's features)."""
        return self.probability_of_features(likeness_features(anatomy, traj))

    def to_dict(self) -> dict[str, Any]:
        return {"format": LIKENESS_FORMAT, **asdict(self)}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> LikenessClassifier:
        if data.get("format") != LIKENESS_FORMAT:
            raise ValueError(f"likeness classifier format {data.get('format')!r}; this release reads "
                             f"{LIKENESS_FORMAT}")
        d = {k: v for k, v in data.items() if k != "format"}
        for k in ("feature_names", "mean", "scale", "weights"):
            d[k] = tuple(d[k])
        if d["feature_names"] != LIKENESS_FEATURES:
            raise ValueError("likeness classifier trained on other features")
        return cls(**d)

    def save(self, path: str | Path) -> Path:
        return write_json(path, self.to_dict())

    @classmethod
    def load(cls, path: str | Path) -> LikenessClassifier:
        return cls.from_dict(json.loads(Path(path).read_text()))

    def describe(self) -> str:
        return (f"logistic regression on {len(self.feature_names)} trial features, trained on {self.n_experts} "
                f"expert and {self.n_novices} simulated-novice trials; {self.cv_folds}-fold cross-validated "
                f"accuracy {100 * self.cv_accuracy:.0f} %")


def _standardiser(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    mu = x.mean(axis=0)
    sd = x.std(axis=0)
    return mu, np.where(sd > 1e-12, sd, 1.0)


def cohort_key(cohort) -> str:
    """A key of an :class:`~.cohort.ExpertCohort`: its anatomy and its trials' metrics (so another cohort, or the
    same cohort regenerated differently, gets its own classifier)."""
    payload = {"anatomy": cohort.anatomy.params.to_dict(),
               "trials": [[round(float(m.max_force_N), 9), round(float(m.integral_force_Ns), 9), int(m.n_steps)]
                          for m in cohort.metrics]}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:16]


def likeness_cache_path(cohort) -> Path:
    """Where the classifier trained against ``cohort`` is cached."""
    return cache_dir() / "likeness" / f"likeness-{cohort_key(cohort)}.json"


def cached_likeness(cohort) -> LikenessClassifier | None:
    """The cached classifier of ``cohort``, or ``None`` when none was built (or it is unreadable)."""
    path = likeness_cache_path(cohort)
    if not path.is_file():
        return None
    try:
        return LikenessClassifier.load(path)
    except (ValueError, KeyError, TypeError, OSError):
        return None
