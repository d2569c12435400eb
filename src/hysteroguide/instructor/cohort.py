"""`ExpertCohort`: what the instructor and the assessment compare a person with — the expert trials' metrics
and the per-depth reference of their step features, on one anatomy."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy, build_anatomy
from ..metrics import AttemptMetrics, attempt_metrics
from ..trajectory import Trajectory
from .reference import ExpertReference


class CohortError(ValueError):
    """The expert cohort is missing, empty, or from another anatomy."""


@dataclass(frozen=True)
class ExpertCohort:
    anatomy: Anatomy
    trajectories: tuple[Trajectory, ...]
    metrics: tuple[AttemptMetrics, ...]
    reference: ExpertReference

    @classmethod
    def from_trajectories(cls, anatomy: Anatomy, trajectories: Sequence[Trajectory], *,
                          bin_mm: float = 2.0) -> ExpertCohort:
        if not trajectories:
            raise CohortError("the expert cohort has no trials")
        for i, tr in enumerate(trajectories):
            _check_anatomy(anatomy, tr, f"expert trial {i}")
        return cls(anatomy, tuple(trajectories), tuple(attempt_metrics(t) for t in trajectories),
                   ExpertReference.from_trajectories(anatomy, trajectories, bin_mm=bin_mm))

    @classmethod
    def from_demos(cls, root, *, bin_mm: float = 2.0) -> ExpertCohort:
        """The cohort of a demonstration dataset folder (``hysteroguide demos generate --out ROOT``)."""
        from ..anatomy import AnatomyParams
        from ..datasets import DatasetError, load_demos

        try:
            demos = load_demos(root)
            trajectories = demos.trajectories()
        except DatasetError as exc:
            raise CohortError(str(exc)) from None
        if not trajectories:
            raise CohortError(f"{root}: the expert dataset has no trials")
        params = AnatomyParams.from_dict(trajectories[0].metadata.get("anatomy", {}), source=f"{root} anatomy")
        return cls.from_trajectories(build_anatomy(params), trajectories, bin_mm=bin_mm)

    def metric_values(self, name: str) -> np.ndarray:
        """The cohort's trial values of one metric (NaNs, e.g. t_e of a failed trial, dropped)."""
        x = np.array([getattr(m, name) for m in self.metrics], dtype=float)
        return x[np.isfinite(x)]


def _check_anatomy(anatomy: Anatomy, traj: Trajectory, what: str) -> None:
    recorded = traj.metadata.get("anatomy")
    if recorded is None:
        return  # a trajectory without metadata (e.g. built in code): the caller vouches for it
    from ..anatomy import AnatomyParams

    own = anatomy.params.to_dict()
    recorded = {**AnatomyParams().to_dict(), **recorded}  # fields added since the recording take their defaults
    diff = sorted(k for k in set(own) | set(recorded) if own.get(k) != recorded.get(k))
    if diff:
        raise CohortError(f"{what} is from another anatomy (differs in {', '.join(diff[:4])})")


def check_same_anatomy(cohort: ExpertCohort, traj: Trajectory, what: str = "the trajectory") -> None:
    """:class:`CohortError` if ``traj`` was recorded on another anatomy than the cohort's."""
    _check_anatomy(cohort.anatomy, traj, what)
