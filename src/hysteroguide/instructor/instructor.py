"""`Instructor`: live guidance from a trained agent and the expert cohort, one call per env step (30 Hz).

``Instructor.step(obs, info, action)`` is a function of the env state (the paper observation and ``info``), the
person's executed action and the attempt so far (kept inside the instructor, reset with :meth:`reset`). It
never drives: the person's action is what the env executes. It returns a frozen :class:`Guidance`:

- **force zone** green / amber / red / stop with hysteresis (:class:`~.cues.ForceZone`); green ends at the
  expert cohort's P90 of |F| at this canal depth (never above amber's 3 N);
- **direction cue**: the direction of the agent's deterministic action (translation part, never its speed:
  the agent moves at the action limit) in the endoscope frame, as an image-plane arrow plus advance / hold /
  withdraw, shown under bandwidth feedback (§4.2);
- at most one **message** with the rule that fired it (:class:`~.cues.MessageBoard`);
- the **per-step score** 0-100 (§4.4): for each step feature the person's percentile against the experts in
  the same depth bin; the exceedance above P90 scaled to [0, 1]; 100 (1 - the largest), averaged over 0.2 s,
  naming the feature that lowered it;
- with ``critic=`` a :class:`~.critic.CriticOpinion`, the **critic's opinion** (§4.4, secondary score): the
  advantage of the person's action under the agent's critic, its percentile z among the expert cohort's steps at
  this depth, and whether the out-of-distribution gate says "no opinion" (with the reason). ``show_critic`` is
  True only in the research view (``research_view=True``) or when the critic passed the five validation tests of
  §4.4 (``benchmarks/critic_validation.py``; the opinion reads that verdict from its results file, for this
  critic's weights only). Without a critic ``Guidance.critic`` is None and ``show_critic`` False.

Departures from ``shared/reference/instructor-evidence.md`` §4, and why:
- the direction cue uses the translation part of the action only; the pitch/yaw part changes where the scope
  points, which the image-plane arrow of the translation already shows while the tip is in the canal;
- the critic's opinion is a separate channel beside the expert-band score, never mixed into it: §2 lists why a
  critic is a poor trainee score by itself (extrapolation, the reward designer's values, privileged state);
- "slow down" reads the tip's progress along the canal over the last 0.2 s, and the force's rise over the same
  window (``reference.RULE_FEATURES``), where §4.2 says "tip speed ... while force is rising": the 3-D tip
  displacement between two policy steps also counts tremor and lateral corrections as speed (a test shakes the
  tip across the canal at 30 mm/s and the rule stays quiet).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..envs.cervical_passage import CM, axis_from_angles
from ..envs.config import EnvConfig
from ..metrics.motion import IDLE_SPEED_THRESHOLD_M_S
from ..physics import PHYSICS_DT_S
from .cohort import ExpertCohort
from .config import CUE_SETS, InstructorConfig
from .critic import CriticOpinion, CriticStep
from .cues import DirectionCue, DirectionFilter, ForceZone, Message, MessageBoard
from .reference import FEATURES, WindowRate, exceedances_of, step_features


def _since(since: float | None, holds: bool, t: float) -> float | None:
    """When a condition that holds now began (``t`` if it starts now), or None when it does not hold."""
    return (t if since is None else since) if holds else None


def _mean(values: list[float]) -> float:
    """np.mean of a short list, bit for bit: below 8 values numpy adds them in order from 0.0 (its pairwise sum
    starts with blocks of 8), which this loop does without numpy's per-call overhead (6 calls a policy step)."""
    if len(values) >= 8:
        return float(np.mean(values))
    total = 0.0
    for v in values:
        total += v
    return total / len(values)


def window_score(exceed: list[dict[str, float]], config: InstructorConfig) -> tuple[float, str, str | None]:
    """Score 0-100 of a window of steps' exceedances, its band, and the feature that lowered it most."""
    score = _mean([100.0 * (1.0 - max(e.values())) for e in exceed])
    band = "green" if score >= config.score_green_min else ("amber" if score >= config.score_amber_min else "red")
    mean_exceed = {k: _mean([e[k] for e in exceed]) for k in FEATURES}
    cause = max(mean_exceed, key=mean_exceed.get) if band != "green" else None
    return score, band, cause


@dataclass(frozen=True)
class Guidance:
    """The guidance of one step (see the module doc). ``critic`` is the critic's opinion (None without a critic);
    ``show_critic`` is True only in the research view or for a critic that passed the §4.4 validation; a gated
    opinion (``critic.gated``) is shown as "no opinion"."""

    time_s: float
    cues: str  # the cue set of this trial (see FadingSchedule): what the page should show
    force_n: float
    zone: str  # green / amber / red / stop
    green_max_n: float  # where green ends at this depth (the experts' P90)
    show_zone: bool
    direction: DirectionCue
    show_direction: bool
    message: Message | None  # the message on screen (None: none)
    message_new: bool  # it appeared at this step
    show_message: bool
    score: float  # 0-100, averaged over the score window
    score_band: str  # green / amber / red
    score_cause: str | None  # the feature that lowered the score most (None when in the green band)
    depth_mm: float
    features: dict[str, float] = field(default_factory=dict)
    percentiles: dict[str, float] = field(default_factory=dict)  # each feature's expert percentile, this step
    critic: CriticStep | None = None  # the critic's opinion (None: the instructor has no critic)
    show_critic: bool = False  # research view, or a critic that passed the §4.4 validation


class Instructor:
    """Guidance for one trainee attempt at a time; call :meth:`reset` at the start of every attempt."""

    def __init__(self, policy: Callable[[np.ndarray], np.ndarray], cohort: ExpertCohort,
                 config: InstructorConfig | None = None, env_config: EnvConfig | None = None, *,
                 critic: CriticOpinion | None = None, research_view: bool = False) -> None:
        self.policy = policy
        self.critic = critic
        self.research_view = research_view
        self.cohort = cohort
        self.reference = cohort.reference
        self.anatomy = cohort.anatomy
        self.config = config or InstructorConfig()
        self.env_config = env_config or EnvConfig()
        self.dt = PHYSICS_DT_S * self.env_config.frame_skip
        self._step_m = self.env_config.max_translation_mm_s * 1e-3 * self.dt
        self.internal_os_mm = self.anatomy.geometry.canal_length_m * 1e3
        self.zone = ForceZone(self.config)
        self.direction = DirectionFilter(self.config)
        self.board = MessageBoard(self.config)
        self.reset()

    def reset(self, cues: str = "all") -> None:
        if cues not in CUE_SETS:
            raise ValueError(f"cues={cues!r} must be one of {', '.join(CUE_SETS)}")
        self.cues = cues
        self.zone.reset()
        self.direction.reset()
        self.board.reset()
        n = max(1, round(self.config.score_window_s / self.dt))
        self._exceed: deque[dict[str, float]] = deque(maxlen=n)
        self._advance, self._force_rise = WindowRate(), WindowRate()
        self._fast_since: float | None = None
        self._prev_tip: np.ndarray | None = None
        self._prev_force: float | None = None
        self._prev_zone = "green"
        self._idle_since: float | None = None
        self._held_since: float | None = None  # since when the tip has made no progress along the canal
        self._paused_at_os = False
        self._told_pause = False

    # --- the rules ---------------------------------------------------------------------------------------------
    def _rules(self, t: float, f: dict[str, float], zone: str, cue: DirectionCue,
               failure: dict | None = None) -> list[tuple[str, str]]:
        c, ref = self.config, self.reference
        depth, fired = f["depth_mm"], []
        if failure:  # the tissue failed (env outcome false_passage / perforation): the one thing to say
            fired.append(("stop_withdraw", f"tissue failure: {failure.get('kind', '?').replace('_', ' ')} "
                                           f"({failure.get('criterion', '?')}, {failure.get('region', '?')})"))
        if zone == "stop":
            fired.append(("stop_withdraw", f"|F| = {f['force_n']:.1f} N >= {c.red_max_n:g} N (stop)"))
        elif zone == "red" and t - self.zone.entered_at >= c.stop_red_s - 1e-9:
            fired.append(("stop_withdraw", f"in red for {t - self.zone.entered_at:.1f} s >= {c.stop_red_s:g} s"))
        if zone == "red" and self._prev_zone not in ("red", "stop"):
            fired.append(("ease_off", f"|F| = {f['force_n']:.1f} N entered red (>= {c.amber_max_n:g} N)"))
        # "slow down": progress along the canal over the last 0.2 s (not the 3-D tip speed: see reference.py)
        advance = f["advance_mm_s"]
        p_fast = ref.quantile("advance_mm_s", depth, c.slow_speed_percentile)
        near_os = abs(depth - self.internal_os_mm) <= c.os_window_mm
        pressing = f["force_n"] >= c.slow_min_force_n
        slow_rule = None
        if advance > p_fast and f["force_rise_n_s"] > 0 and pressing:
            slow_rule = (f"advancing {advance:.1f} mm/s > experts' P{c.slow_speed_percentile:g} {p_fast:.1f} mm/s "
                         "here while the force rises")
        elif near_os and pressing:
            p_os = ref.quantile("advance_mm_s", depth, c.slow_os_percentile)
            if advance > p_os:
                slow_rule = (f"advancing {advance:.1f} mm/s > experts' P{c.slow_os_percentile:g} {p_os:.1f} mm/s "
                             "at the internal os")
        # bandwidth: said only once the condition has held for slow_dwell_s (as amber after its dwell)
        self._fast_since = _since(self._fast_since, slow_rule is not None, t)
        if slow_rule and t - self._fast_since >= c.slow_dwell_s - 1e-9:
            fired.append(("slow_down", f"{slow_rule}, for {t - self._fast_since:.1f} s"))
        idle_s = 0.0 if self._idle_since is None else t - self._idle_since
        # a pause at the os = no progress along the canal (|advance| < the idle speed) for pause_min_s: the 3-D
        # speed never fell below 1 mm/s for that long near the os in any of the 25 expert trials (tremor)
        held_s = 0.0 if self._held_since is None else t - self._held_since
        if depth >= self.internal_os_mm - c.os_window_mm and held_s >= c.pause_min_s - 1e-9:
            self._paused_at_os = True
        if (not self._paused_at_os and not self._told_pause
                and self.internal_os_mm - 1.0 <= depth <= self.internal_os_mm + 1.0):
            self._told_pause = True
            fired.append(("pause_os", f"reached the internal os (depth {depth:.1f} mm) without a pause of "
                                      f"{c.pause_min_s:g} s"))
        if self._idle_since is not None and zone == "green" and cue.axial == "advance":
            p_idle = ref.idle_quantile(depth, c.advance_idle_percentile)
            if idle_s > p_idle:
                fired.append(("advance", f"idle {idle_s:.1f} s > experts' P{c.advance_idle_percentile:g} "
                                         f"{p_idle:.1f} s here, force low, the agent would advance"))
        return fired

    # --- one step ------------------------------------------------------------------------------------------------
    def step(self, obs: np.ndarray, info: dict, action: np.ndarray) -> Guidance:
        c, ref = self.config, self.reference
        o = np.asarray(obs, dtype=np.float64).reshape(-1)
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(-1), -1.0, 1.0)
        if o.shape != (12,) or a.shape != (5,):
            raise ValueError(f"obs must have 12 values and action 5, got {o.shape} and {a.shape}")
        t = float(info.get("time_s", 0.0))
        tip = o[0:3] * CM
        axis = axis_from_angles(o[4], o[5])
        force = float(np.linalg.norm(o[9:12]))
        f = step_features(self.anatomy, tip, axis, force, self._prev_tip, self._prev_force, self.dt)
        self._prev_tip, self._prev_force = tip, force
        depth = f["depth_mm"]
        f["advance_mm_s"] = self._advance.update(t, depth)
        f["force_rise_n_s"] = self._force_rise.update(t, force)
        self._idle_since = _since(self._idle_since, f["speed_mm_s"] < IDLE_SPEED_THRESHOLD_M_S * 1e3, t)
        self._held_since = _since(self._held_since, abs(f["advance_mm_s"]) < IDLE_SPEED_THRESHOLD_M_S * 1e3, t)
        green_max = ref.quantile("force_n", depth, c.green_percentile)
        zone = self.zone.update(t, force, green_max)
        agent = np.asarray(self.policy(o.astype(np.float32)), dtype=np.float64).reshape(-1)
        cue = self.direction.update(t, self.dt, agent[:3] * self._step_m, a[:3] * self._step_m, axis)
        message, new = self.board.offer(t, self._rules(t, f, zone, cue, info.get("failure")))
        self._prev_zone = zone
        # the expert-band score
        pct = {k: ref.percentile_of(k, depth, f[k]) for k in FEATURES}
        self._exceed.append(exceedances_of(pct, c.score_tail_percentile))  # ref.exceedances, from the same pct
        score, band, cause = window_score(list(self._exceed), c)
        shows = {"all": (True, True, True), "bandwidth": (True, True, True), "force_only": (True, False, False),
                 "none": (False, False, False)}[self.cues]
        show_dir = shows[1] and (cue.shown or (self.cues == "all" and float(np.linalg.norm(agent[:3])) > 1e-6))
        opinion = None if self.critic is None else self.critic.step(o, a, depth)
        show_critic = opinion is not None and (self.research_view or self.critic.validated)
        return Guidance(t, self.cues, force, zone, self.zone.thresholds(green_max)[0], shows[0], cue, show_dir,
                        message, new, shows[2] and message is not None, score, band, cause, depth, f, pct,
                        opinion, show_critic)
