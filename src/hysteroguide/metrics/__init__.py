"""Pure metric functions of an attempt (SPEC §6): force, motion, the per-attempt record and cohort summaries.

They read only `Trajectory` arrays and know nothing of the environment or the physics.
"""

from .attempt import (
    CONTACT_FORCE_THRESHOLD_N,
    LOWER_IS_BETTER,
    METRIC_NAMES,
    PAPER_METRICS,
    AttemptMetrics,
    attempt_metrics,
)
from .cohort import MetricSummary, cohort_summary, paper_summary, summarise
from .force import FFT_BAND_HZ, FFT_SAMPLE_RATE_HZ, ForceMetrics, force_magnitude, force_metrics
from .motion import (
    IDLE_SPEED_THRESHOLD_M_S,
    idle_time_s,
    movement_smoothness,
    path_length_mm,
    sparc,
    tip_speed_m_s,
)

__all__ = [
    "CONTACT_FORCE_THRESHOLD_N",
    "FFT_BAND_HZ",
    "FFT_SAMPLE_RATE_HZ",
    "IDLE_SPEED_THRESHOLD_M_S",
    "LOWER_IS_BETTER",
    "METRIC_NAMES",
    "PAPER_METRICS",
    "AttemptMetrics",
    "ForceMetrics",
    "MetricSummary",
    "attempt_metrics",
    "cohort_summary",
    "force_magnitude",
    "force_metrics",
    "idle_time_s",
    "movement_smoothness",
    "paper_summary",
    "path_length_mm",
    "sparc",
    "summarise",
    "tip_speed_m_s",
]
