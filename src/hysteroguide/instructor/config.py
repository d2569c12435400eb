"""Frozen configuration of the virtual instructor: force zones, cue and message timing, score, fading.

Every threshold carries its source; ``shared/reference/instructor-evidence.md`` §4 is the design they come from
(tags: [S] stated by a source, [D] derived, [E] our estimate).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields
from typing import Any


@dataclass(frozen=True)
class InstructorConfig:
    # --- force zones (instantaneous |F| on the scope, N), §4.3 ------------------------------------------------
    green_percentile: float = 90.0  # green up to the expert cohort's P90 of |F| at this canal depth [E]...
    green_min_n: float = 0.5  # ...but never below 0.5 N: at the os the experts barely touch (P90 ~0.01 N), and a
    # light touch there is no warning; 0.5 N is a third of the cohort's median F_max (1.46 N) [E]
    amber_max_n: float = 3.0  # amber up to 3 N: "target < 2-3 N for an expert-like passage" (clinical §4) [E]
    red_max_n: float = 5.0  # red 3-5 N (IUD insertion 1.5-6.5 N [S]); STOP at 5 N: "warn at about 5 N" [E]
    zone_release_fraction: float = 0.9  # leave a zone only below 90 % of its threshold... [E]
    zone_release_s: float = 0.3  # ...held for 0.3 s (hysteresis, §4.2) [E]
    amber_entry_s: float = 0.5  # amber only after |F| has stayed above green this long (bandwidth feedback for
    # force, which Smit 2017 preferred to constant feedback [S]; red and STOP come at once). Tuned on the tuning
    # novices (benchmarks/instructor_tuning.py, docs/instructor-tuning.json): at once (0), the light set off
    # 26 light episodes a trial and the force-only arm cost +56 % F_i / +74 % t_e; after 0.5 s, 5.5 and +5 % / +5 %,
    # and the full instructor went from -11 % / +4 % to -24 % / -25 %; after 1 s the light hardly shows (3) [E]
    # --- direction cue (bandwidth feedback), §4.2 -------------------------------------------------------------
    direction_angle_deg: float = 20.0  # shown when the trainee's motion is off the agent's by more than this... [E]
    direction_min_s: float = 0.3  # ...for longer than this (bandwidth feedback, Smit; Sigrist) [E]
    direction_lowpass_s: float = 0.15  # low-pass time constant of the agent's direction [E]
    hold_fraction: float = 0.3  # |axial| below this share of the agent's motion reads as "hold" [E]
    # --- messages, §4.2 "message discipline" ------------------------------------------------------------------
    message_interval_s: float = 2.0  # at most one new message per 2 s [E]
    message_max_repeats: int = 5  # the same message at most 5 times per trial [E]
    stop_red_s: float = 1.0  # "stop - withdraw" after 1 s in red (or at STOP) [E]
    # "slow down": progress along the canal over the last 0.2 s (reference.RULE_FEATURES; not the 3-D tip speed,
    # which counts tremor and lateral corrections) above the experts' P95 while |F| rises over that window... [E]
    slow_speed_percentile: float = 95.0
    slow_os_percentile: float = 90.0  # ...or above the expert P90 within 3 mm of the internal os [E]
    # ...and only while |F| is at least this (0: at any force). 0-2 N on the tuning novices moved F_i only
    # within the noise and left 3-5 messages a trial (docs/instructor-slow-floor.json), so it stays 0 [E]
    slow_min_force_n: float = 0.0
    # ...and only once that has held this long (bandwidth feedback, as amber_entry_s). Calibrated on the expert
    # cohort, never on novices: the shortest dwell at which the median expert trial hears no "slow down" (the
    # experts replayed through the instructor, benchmarks/instructor_expert_messages.py, docs/instructor-expert-
    # messages.json: 4.8 a trial at 0 s, 1.40 at 0.2, 0.96 at 0.3, 0.56 at 0.4 (median 0), 0.28 at 0.5) [E]
    slow_dwell_s: float = 0.4
    os_window_mm: float = 3.0  # "the internal os" = within 3 mm of it along the canal [E]
    pause_min_s: float = 0.3  # a pause at the os = idle for at least this long [E]
    advance_idle_percentile: float = 90.0  # "you can advance": idle longer than the experts' P90 spell here [E]
    # --- per-step score, §4.4 ---------------------------------------------------------------------------------
    depth_bin_mm: float = 2.0  # canal-depth bins of the expert reference [E]
    score_tail_percentile: float = 90.0  # exceedance counts above the experts' P90 of a feature [E]
    score_window_s: float = 0.2  # averaged over 0.2 s (ICEMS scores at 5 Hz) [S]
    score_green_min: float = 80.0  # score bands: green >= 80, amber 50-80, red < 50 [E]
    score_amber_min: float = 50.0

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0:
                raise ValueError(f"InstructorConfig.{f.name}={v!r} must be a finite number >= 0")
        if not self.amber_max_n < self.red_max_n:
            raise ValueError(f"InstructorConfig.amber_max_n={self.amber_max_n} must be below "
                             f"red_max_n={self.red_max_n}")
        for name in ("green_percentile", "slow_speed_percentile", "slow_os_percentile", "advance_idle_percentile",
                     "score_tail_percentile"):
            if not 0 < getattr(self, name) < 100:
                raise ValueError(f"InstructorConfig.{name}={getattr(self, name)} must be in (0, 100)")
        if not 0 < self.zone_release_fraction <= 1:
            raise ValueError(f"InstructorConfig.zone_release_fraction={self.zone_release_fraction} must be in (0, 1]")
        if self.depth_bin_mm <= 0:
            raise ValueError(f"InstructorConfig.depth_bin_mm={self.depth_bin_mm} must be > 0")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


CUE_SETS = ("all", "bandwidth", "force_only", "none")
"""What a trial shows: every cue; the force light always and arrow/messages only out of band; the force light
only; nothing (a probe trial)."""


@dataclass(frozen=True)
class FadingSchedule:
    """Which cues a trainee's n-th trial (1-based) shows, from the guidance hypothesis and faded-KR results
    (§4.2 "fading schedule"): trials 1-2 all cues, 3-4 bandwidth only, then the force light only; every
    ``probe_every``-th trial is a no-cue probe, the learning measure [E]."""

    stages: tuple[tuple[int, str], ...] = field(default=((1, "all"), (3, "bandwidth"), (5, "force_only")))
    probe_every: int = 3

    def __post_init__(self) -> None:
        if not self.stages or self.stages[0][0] != 1:
            raise ValueError("FadingSchedule.stages must start at trial 1")
        firsts = [s for s, _ in self.stages]
        if firsts != sorted(set(firsts)):
            raise ValueError(f"FadingSchedule.stages trial numbers {firsts} must increase")
        for _, cues in self.stages:
            if cues not in CUE_SETS:
                raise ValueError(f"FadingSchedule cue set {cues!r} must be one of {', '.join(CUE_SETS)}")
        if not isinstance(self.probe_every, int) or self.probe_every < 0:
            raise ValueError(f"FadingSchedule.probe_every={self.probe_every!r} must be an integer >= 0 (0: none)")

    def cues_for_trial(self, trial: int) -> str:
        if trial < 1:
            raise ValueError(f"trial={trial} must be >= 1")
        if self.probe_every and trial % self.probe_every == 0:
            return "none"
        return [cues for first, cues in self.stages if first <= trial][-1]
