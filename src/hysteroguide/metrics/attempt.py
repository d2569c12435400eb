"""`attempt_metrics(trajectory)`: every per-attempt metric of SPEC §6 in one frozen record.

Times are measured on the trajectory's own clock: the attempt runs from its first physics sample time_s[0] to
its last time_s[-1]. The paper defines the execution time t_e only as the "time to successfully finish the
exercise"; we measure it from the start of the attempt, i.e. with the scope still outside the external os,
and report the time from the first contact with the tissue beside it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from types import MappingProxyType

import numpy as np

from ..trajectory import FAILURE_OUTCOMES, Trajectory
from .force import force_magnitude, force_metrics
from .motion import idle_time_s, movement_smoothness, path_length_mm

# Our choice: 0.01 N is well below any force the paper reports (its agent's F_max ≈ 1.5 N) and above the
# solver's residual when the scope touches nothing; the first sample above it counts as the first contact.
CONTACT_FORCE_THRESHOLD_N = 0.01

METRIC_NAMES = (
    "max_force_N",
    "integral_force_Ns",
    "force_fft",
    "force_band_power",
    "execution_time_s",
    "time_from_first_contact_s",
    "path_length_mm",
    "smoothness",
    "idle_time_s",
    "n_steps",
)
"""The numeric metrics of `AttemptMetrics`, in report order (`success` is the one non-numeric field)."""

PAPER_METRICS = ("max_force_N", "integral_force_Ns", "force_fft", "execution_time_s")
"""The four metrics by which the seed paper compares its agent with the experts (F_max, F_i, F_FFT, t_e)."""

LOWER_IS_BETTER = MappingProxyType({name: True for name in PAPER_METRICS})
"""For each paper metric, whether a lower value is better: less force, less tremor, less time."""


@dataclass(frozen=True)
class AttemptMetrics:
    max_force_N: float  # F_max: max |F(t)| (N)
    integral_force_Ns: float  # F_i: ∫ |F(t)| dt (N·s)
    force_fft: float  # F_FFT: Σ |rfft(|F|)| over 1–13 Hz at 150 Hz (SPEC §6)
    force_band_power: float  # Welch PSD of |F| integrated over 1–13 Hz (N²)
    execution_time_s: float  # t_e: time_s[-1] − time_s[0] for a successful attempt, NaN otherwise (s)
    time_from_first_contact_s: float  # time_s[-1] − time of the first |F| > 0.01 N, NaN if never (s)
    success: bool
    tissue_failure: bool  # the attempt ended in a perforation or a false passage
    path_length_mm: float  # length of the tip's path (mm)
    smoothness: float  # SPARC of the tip speed (dimensionless, ≤ 0; more negative is less smooth)
    idle_time_s: float  # time with tip speed below 1 mm/s (s)
    n_steps: int  # physics samples in the attempt

    def as_dict(self) -> dict[str, float | bool | int]:
        return asdict(self)


def attempt_metrics(trajectory: Trajectory) -> AttemptMetrics:
    """All per-attempt metrics of `trajectory`; ValueError if it has fewer than 2 samples or bad arrays."""
    t = trajectory.time_s
    force = force_metrics(t, trajectory.force_n)
    _, magnitude = force_magnitude(t, trajectory.force_n)
    touching = np.flatnonzero(magnitude > CONTACT_FORCE_THRESHOLD_N)
    end = float(t[-1])
    return AttemptMetrics(
        **force._asdict(),
        execution_time_s=end - float(t[0]) if trajectory.success else float("nan"),
        time_from_first_contact_s=end - float(t[touching[0]]) if len(touching) else float("nan"),
        success=bool(trajectory.success),
        tissue_failure=trajectory.outcome in FAILURE_OUTCOMES,
        path_length_mm=path_length_mm(t, trajectory.tip_m),
        smoothness=movement_smoothness(t, trajectory.tip_m),
        idle_time_s=idle_time_s(t, trajectory.tip_m),
        n_steps=int(trajectory.n_steps),
    )
