"""Simulated novices for studying the instructor: the experts' motion model with novice traits.

The novices are synthetic, like the experts (:mod:`.cohort`): no trainee recorded these. Each novice style is a
frozen :class:`NoviceStyle` (an :class:`~.motion.ExpertStyle` plus a slow aim wander) built from one expert of
the cohort (or the cohort's mean hand) by the mapping of ``shared/reference/instructor-evidence.md`` §3 ("How to
express this as ExpertStyle traits", [E]), calibrated in two rounds (below):

| trait | novice = expert × | §3's factor [E] and the sources behind it |
|---|---|---|
| ``speed_mm_s`` | 0.5 | 0.7 (novices slower: GI Mentor 1.4-2.5× time, arthroscopy 1.6× [S]) |
| ``dwell_s`` | 2 | — (longer dwell between submovements) |
| ``corrective_probability`` | 2 (cap 0.8) | 2 (novices less smooth, endovascular [S]) |
| ``hesitation_probability`` | 2, + 0.15 (cap 0.6) | 2 (hesitation, the main source of novice time) |
| ``hesitation_s`` | 2 | 1.5 |
| ``aim_skill`` | −0.5 | −0.3 |
| ``comfort_force_n`` | 1.8 (backs off later) | 1.8, from Horeman 2010's peak force 1.8× [S] |
| ``tremor_rms_um`` | 1.3 | 1.3 |
| ``os_pause_s`` | 0 ("pushes through") or ×2 ("freezes") | the same |
| ``wander_rms_mm`` | 1.2 mm RMS at 0.2-1 Hz | — (novices lose the lumen's centre: lost view 4×, GI Mentor [S]) |

``NOVICE_STYLES`` are the four styles the instructor may be tuned on; ``HELD_OUT_STYLE`` is a fifth, built by the
same mapping from the cohort's mean expert, that is never run while anything is tuned (the study reports it in
its held-out novices, §4.6 "keep one novice style the designer never looked at"). The table below is frozen:
it was committed before the instructor's study was tuned, and calibration changed no trait after that.

Novice trials run with a 300 s limit (§3: "use 300 s"; the experts' is 120 s, the agent's 20 s).

**Calibration, measured.** The §3 mapping alone gave novices as quick as the experts (a 'pusher' trial: t_e 17 s
against the cohort's 22.9 s median, mean force 1.0×). Two rounds changed it (the constants below say which
factor and why): speed ×0.5, dwell ×2, hesitation ×2 + 0.15 and its length ×2, aim −0.5, and a slow 1.2 mm RMS
aim wander. Round 2 was then frozen and committed (before the instructor study was run), and measured with
``python -m hysteroguide.experts.novice --trials 1 --styles S --anatomy A --experts DEMOS`` (one trial per tuned
style, tuning seeds) on the **small-mesh anatomy** (500 tetrahedra; the default anatomy's cohort could not be
generated in the session's time on the shared machine) against a 5 × 2 expert cohort on that anatomy
(``hysteroguide demos generate --experts 5 --trials 2``). Novice-cohort median / expert-cohort median:

| metric | target (§3) | measured | |
|---|---|---|---|
| t_e | 1.4-2.5× (GI Mentor [S]; §3 2×, range 1.4-3×) | **3.28×** (83.6 s vs 25.5 s) | above the band |
| F_max | 1.8× ± 25 % (Horeman [S]) | **1.91×** (3.48 N vs 1.82 N) | met |
| mean force | 2.3× ± 25 % (Horeman [S]) | **1.56×** (1.05 N vs 0.67 N) | below the band |
| F_i | ~4× (§3 [D]) | 5.46× (95.0 vs 17.4 N·s) | — |

Per style (t_e, F_max, mean force): eager 28.7 s, 3.39 N, 0.83 N; pusher 68.7 s, 3.35 N, 1.12 N; shaky 98.5 s,
3.56 N, 1.15 N; freezer 154.6 s, 3.64 N, 0.98 N. Four trials: a rough calibration. The mean force is the hardest
to raise in this simulator: the tissue pushes back mostly where the canal bends, and a novice who presses harder
also backs off more often (which is where the extra time comes from). ``NOVICE_RATIOS_MEASURED`` holds these
figures; the instructor study's no-cue arm measures them again on its held-out novices.

:class:`NovicePolicy` adds to the expert hand the few handles a cue-following model needs (lower the push
set-point, end a wait, halt and withdraw, slow down, pause, scale the aim noise); a novice that is never cued
is :class:`~.motion.ExpertPolicy` with its style plus the wander (drawn after the expert model's own draws).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from .._io import cache_dir, write_json
from ..anatomy import AnatomyParams
from ..envs.cervical_passage import CervicalPassageEnv
from ..envs.config import EnvConfig
from ..trajectory import Trajectory
from .cohort import EXPERTS, expert_by_name
from .motion import ExpertPolicy, ExpertStyle, band_limited_noise, min_jerk

NOVICE_TRIAL_LIMIT_S = 300.0  # §3: "Novice trials need a longer limit than the experts' 120 s; use 300 s" [E]

# --- the mapping: §3's [E] factors, then calibrated (see the docstring) ------------------------------------------
SPEED_FACTOR = 0.5  # §3: ×0.7; with ×0.7 a 'pusher' trial took 17 s, below the cohort's 22.9 s median [E, calibrated]
DWELL_FACTOR = 2.0  # not in §3: novices dwell longer between submovements [E, calibrated]
CORRECTIVE_FACTOR, CORRECTIVE_CAP = 2.0, 0.8  # §3 [E]
HESITATION_P_FACTOR, HESITATION_P_ADD, HESITATION_P_CAP = 2.0, 0.15, 0.6  # §3: ×2; +0.15 calibrated [E]
HESITATION_S_FACTOR = 2.0  # §3: ×1.5 [E, calibrated]
AIM_SKILL_DROP = 0.5  # §3: −0.3; with −0.3 the mean force was 1.1× the experts' (target 2.3×) [E, calibrated]
COMFORT_FORCE_FACTOR = 1.8  # §3 [E], from Horeman 2010's peak-force ratio 1.8× [S]
TREMOR_FACTOR = 1.3  # §3 [E]
OS_PAUSE_FREEZE_FACTOR = 2.0  # §3: 0 ("pushes through") or doubled ("freezes") [E]
WANDER_RMS_MM = 1.2  # not in §3: a slow aim error of the tip (0.2-1 Hz) — novices lose the lumen's centre
# ("lost view of lumen" 4× in GI Mentor, §3 [S]); 1.2 mm RMS, half the lumen radius: with 0.6 mm the mean force
# was 1.1× the experts' (target 2.3×) [E, calibrated]
WANDER_BAND_HZ = (0.2, 1.0)  # [E]


@dataclass(frozen=True)
class NoviceStyle(ExpertStyle):
    """An :class:`~.motion.ExpertStyle` plus the novice's slow aim error."""

    wander_rms_mm: float = 0.0  # RMS of the slow (0.2-1 Hz) wander of the tip's target, per axis


def novice_from_expert(expert: ExpertStyle, name: str, os_pause: str, rationale: str) -> NoviceStyle:
    """The mapping of one expert's traits to a novice's; ``os_pause`` "push" (0 s) or "freeze" (doubled)."""
    if os_pause not in ("push", "freeze"):
        raise ValueError(f"os_pause={os_pause!r} must be 'push' or 'freeze'")
    traits = asdict(expert)
    traits.update(
        name=name, rationale=rationale,
        speed_mm_s=expert.speed_mm_s * SPEED_FACTOR,
        dwell_s=expert.dwell_s * DWELL_FACTOR,
        corrective_probability=min(CORRECTIVE_CAP, expert.corrective_probability * CORRECTIVE_FACTOR),
        hesitation_probability=min(HESITATION_P_CAP,
                                   expert.hesitation_probability * HESITATION_P_FACTOR + HESITATION_P_ADD),
        hesitation_s=expert.hesitation_s * HESITATION_S_FACTOR,
        aim_skill=max(0.0, expert.aim_skill - AIM_SKILL_DROP),
        comfort_force_n=expert.comfort_force_n * COMFORT_FORCE_FACTOR,
        tremor_rms_um=expert.tremor_rms_um * TREMOR_FACTOR,
        os_pause_s=0.0 if os_pause == "push" else expert.os_pause_s * OS_PAUSE_FREEZE_FACTOR,
        wander_rms_mm=WANDER_RMS_MM,
    )
    return NoviceStyle(**traits)


# The novices were frozen on the experts' hands as they were at that commit. The experts' aim was recalibrated
# afterwards for the viscoelastic tissue (issue 12: aim_skill 0.3 lower each, so that the cohort's F_i stays within
# ±25 % of the paper's); the novices keep the aim they were built from, so that the frozen table stays what it was.
FROZEN_EXPERT_AIM_SKILL = {"steady": 0.6, "brisk": 0.7, "cautious": 0.8, "hesitant": 0.5, "tremulous": 0.55}


def frozen_expert(name: str) -> ExpertStyle:
    """The cohort's expert ``name`` with the aim skill the novice table was frozen on."""
    return replace(expert_by_name(name), aim_skill=FROZEN_EXPERT_AIM_SKILL[name])


def _mean_expert() -> ExpertStyle:
    """The cohort's mean hand (every numeric trait averaged over the five experts, as frozen)."""
    frozen = [frozen_expert(e.name) for e in EXPERTS]
    numeric = {k: float(np.mean([getattr(e, k) for e in frozen])) for k in (
        "speed_mm_s", "submovement_mm", "corrective_probability", "dwell_s", "os_pause_s", "hesitation_probability",
        "hesitation_s", "comfort_force_n", "aim_skill", "tremor_rms_um", "tremor_hz", "isthmus_speed_factor",
        "speed_variability")}
    return ExpertStyle(name="mean", rationale="the cohort's mean expert", **numeric)


# --- the frozen style table ---------------------------------------------------------------------------------------
NOVICE_STYLES: tuple[NoviceStyle, ...] = (
    novice_from_expert(frozen_expert("steady"), "pusher", "push",
                       "A trainee with a textbook model in mind who does not yet feel the os: steady's hand through "
                       "the §3 mapping, pushing through the internal os without a pause."),
    novice_from_expert(frozen_expert("brisk"), "eager", "push",
                       "Confident too early: brisk's long submovements at novice speed, late back-off, no pause."),
    novice_from_expert(frozen_expert("cautious"), "freezer", "freeze",
                       "Anxious: cautious's short steps with doubled hesitation and a frozen, doubled os pause."),
    novice_from_expert(frozen_expert("tremulous"), "shaky", "freeze",
                       "A tremulous beginner: the largest tremor (1.3 × 190 µm RMS), poor aim, a long os pause."),
)
HELD_OUT_STYLE: NoviceStyle = novice_from_expert(
    _mean_expert(), "average", "push",
    "Held out: the cohort's mean expert through the §3 mapping, pushing through the os. Never run while the "
    "instructor or the cue-following model is tuned.")
ALL_NOVICE_STYLES: tuple[NoviceStyle, ...] = (*NOVICE_STYLES, HELD_OUT_STYLE)

# measured by `python -m hysteroguide.experts.novice` on the small-mesh anatomy (see the module docstring)
NOVICE_RATIOS_MEASURED: dict[str, float] | None = {"execution_time_s": 3.281, "max_force_N": 1.913,
                                                   "mean_force_N": 1.563, "integral_force_Ns": 5.459}


def novice_by_name(name: str) -> NoviceStyle:
    for s in ALL_NOVICE_STYLES:
        if s.name == name:
            return s
    raise KeyError(f"unknown novice style {name!r}; the styles are: {', '.join(s.name for s in ALL_NOVICE_STYLES)}")


def novice_config(base: EnvConfig | None = None) -> EnvConfig:
    """The env settings of a novice trial: the default ones with the 300 s limit."""
    return replace(base or EnvConfig(), max_episode_time_s=NOVICE_TRIAL_LIMIT_S)


def novice_seed(seed: int, index: int) -> int:
    """Reset seed of novice ``index`` of a study seeded ``seed`` (the novice's hand and the env start)."""
    return int(np.random.SeedSequence([seed, 0x0A1CE, index]).generate_state(1)[0])


class NovicePolicy(ExpertPolicy):
    """The expert hand with a novice's style, plus the handles a cue-following model acts through.

    Every handle takes the current trial time (``t_s``, the policy's own clock: steps × dt) and changes only the
    novice's plan (its set-point, waits, target arc length, speed, noise); the motor output stays that of
    :class:`~.motion.ExpertPolicy`.
    """

    def __init__(self, anatomy, style: ExpertStyle, config: EnvConfig | None = None,
                 max_trial_s: float = NOVICE_TRIAL_LIMIT_S) -> None:
        super().__init__(anatomy, style, config or novice_config(), max_trial_s=max_trial_s)

    def reset(self, rng: np.random.Generator) -> None:
        super().reset(rng)
        wander = float(getattr(self.style, "wander_rms_mm", 0.0))
        if wander > 0:  # drawn after the expert model's own draws: an expert style's trial is unchanged
            self.drift = self.drift + band_limited_noise(rng, len(self.drift), 1.0 / self.dt, WANDER_BAND_HZ,
                                                         wander * 1e-3)
        self._noise = (self.tremor.copy(), self.drift.copy())
        self.noise_gain = 1.0

    @property
    def time_s(self) -> float:
        """The time of the next action (the policy's clock)."""
        return self.k * self.dt

    @property
    def set_point_n(self) -> float:
        """The felt force at which this novice backs off (the push set-point)."""
        return float(self.comfort)

    @property
    def waiting(self) -> bool:
        """Between submovements (a dwell, a hesitation, the os pause or a back-off pause)."""
        return self.segment is None and self.wait_until > self.time_s and self.s_plan < self._s_end - 1e-6

    def _s_now(self) -> float:
        if self.segment is None:
            return self.s_plan
        s0, s1, t0, dur = self.segment
        return s0 + (s1 - s0) * min_jerk((self.time_s - t0) / dur)

    def lower_set_point(self, toward_n: float, gain: float) -> None:
        """Move the push set-point a fraction ``gain`` of the way down to ``toward_n`` (never up)."""
        if self.comfort > toward_n:
            self.comfort = self.comfort - gain * (self.comfort - toward_n)

    def raise_set_point(self, by_n: float) -> None:
        """Raise the push set-point by ``by_n`` (>= 0): a lowered push relaxing back."""
        self.comfort = self.comfort + max(float(by_n), 0.0)

    def resume(self) -> None:
        """End the current wait now: the next submovement starts at the next step."""
        if self.waiting:
            if not self.os_paused and abs(self.s_plan - self._s_os) < 1e-6:
                self.os_paused = True
            self.wait_until = self.time_s

    def halt_and_withdraw(self, withdraw_m: float, halt_s: float) -> None:
        """Stop the current submovement, pull the plan back by ``withdraw_m`` and wait ``halt_s``."""
        t = self.time_s
        self.s_plan = max(self._s_now() - withdraw_m, 0.0)
        self.segment = (self.s_plan, self.s_plan, t, 0.3)  # as the expert's own back-off (motion.py)
        self.wait_until = t + 0.3 + halt_s

    def pause(self, pause_s: float) -> None:
        """Stop where the plan is now and wait ``pause_s``."""
        t = self.time_s
        self.s_plan = self._s_now()
        self.segment = None
        self.wait_until = max(self.wait_until, t + pause_s)
        if abs(self.s_plan - self._s_os) < 1.5e-3:
            self.os_paused = True

    def slow_down(self, factor: float) -> None:
        """Scale the speed of the coming submovements by ``factor`` (the expert model's floor of 0.5 kept)."""
        self.speed_factor = max(0.5, self.speed_factor * factor)

    def absorb_shift(self, ds_m: float, world_shift_m: np.ndarray) -> None:
        """Accept a displacement made outside the novice's own plan (e.g. following a cue): its plan moves by
        ``ds_m`` of arc length and its idea of the commanded tip by ``world_shift_m``, so it neither undoes nor
        repeats it."""
        if self.segment is not None:
            s0, s1, t0, dur = self.segment
            self.segment = (max(s0 + ds_m, 0.0), min(max(s1 + ds_m, 0.0), self._s_end), t0, dur)
        self.s_plan = min(max(self.s_plan + ds_m, 0.0), self._s_end)
        if self.cmd is not None:
            self.cmd = self.cmd + np.concatenate([np.asarray(world_shift_m, dtype=float), [0.0, 0.0]])

    def set_noise_gain(self, gain: float) -> None:
        """Scale the aim noise (tremor and drift) of the coming steps."""
        if gain != self.noise_gain:
            self.noise_gain = gain
            self.tremor, self.drift = self._noise[0] * gain, self._noise[1] * gain


def run_novice_trial(env: CervicalPassageEnv, style: ExpertStyle | str, seed: int, *,
                     controller: Callable[[NovicePolicy], Callable[[np.ndarray, dict], np.ndarray]] | None = None
                     ) -> Trajectory:
    """One novice trial on ``env`` (build it with ``config=novice_config()``), reset with ``seed``; the novice's
    hand is seeded from ``seed`` too. ``controller(novice)`` may wrap the novice (e.g. a cue follower): it returns
    the ``(obs, info) -> action`` used instead of the bare novice. The trajectory's metadata names the style."""
    st = novice_by_name(style) if isinstance(style, str) else style
    novice = NovicePolicy(env.anatomy, st, env.config, max_trial_s=env.config.max_episode_time_s)
    novice.reset(np.random.default_rng(seed))
    act = controller(novice) if controller is not None else (lambda obs, info: novice(obs))
    obs, info = env.reset(seed=seed)
    while True:
        obs, _, terminated, truncated, info = env.step(act(obs, info))
        if terminated or truncated:
            break
    traj = env.trajectory if env.trajectory is not None else env.current_trajectory()
    traj.metadata.update({"novice": st.name, "novice_seed": seed, "held_out_style": st.name == HELD_OUT_STYLE.name,
                          "trial_limit_s": env.config.max_episode_time_s})
    return traj


def mean_force_n(traj: Trajectory) -> float:
    """Mean |F| over the attempt's physics samples (N): F_i divided by its duration (Horeman's "mean force")."""
    f = np.linalg.norm(traj.force_n, axis=1)
    return float(f.mean()) if len(f) else math.nan


# --- calibration against the expert cohort ------------------------------------------------------------------------
CALIBRATION_METRICS = ("execution_time_s", "max_force_N", "mean_force_N", "integral_force_Ns")


def calibration_seed(style_index: int, trial: int) -> int:
    """Reset seeds of the calibration trials: from the tuning range of the study (index = 4 × trial + style), so
    they never coincide with a held-out novice."""
    return novice_seed(0, len(NOVICE_STYLES) * trial + style_index)


def trial_row(traj: Trajectory) -> dict[str, float | str | bool]:
    """The calibration metrics of one trial (t_e NaN when it failed)."""
    duration = float(traj.time_s[-1] - traj.time_s[0])
    f = np.linalg.norm(traj.force_n, axis=1)
    return {"style": str(traj.metadata.get("novice", "?")), "outcome": traj.outcome, "success": traj.success,
            "execution_time_s": duration if traj.success else math.nan, "max_force_N": float(f.max()),
            "mean_force_N": mean_force_n(traj), "integral_force_Ns": float(np.sum(f) * traj.dt)}


def novice_ratios(novice_rows: list[dict], expert_rows: list[dict]) -> dict[str, float]:
    """Novice-cohort median / expert-cohort median of each calibration metric (t_e over successful trials)."""
    out = {}
    for k in CALIBRATION_METRICS:
        a = np.array([r[k] for r in novice_rows], dtype=float)
        b = np.array([r[k] for r in expert_rows], dtype=float)
        a, b = a[np.isfinite(a)], b[np.isfinite(b)]
        out[k] = float(np.median(a) / np.median(b)) if len(a) and len(b) else math.nan
    return out


def novice_trials_dir(anatomy: AnatomyParams) -> Path:
    """The cache folder of :func:`cached_novice_trials` for this anatomy (keyed as the expert cohort is)."""
    import hashlib
    import json

    from .generate import default_demos_root

    styles = hashlib.sha256(json.dumps([asdict(st) for st in NOVICE_STYLES], sort_keys=True).encode()).hexdigest()
    return cache_dir() / "novices" / (default_demos_root(anatomy).name.replace("cohort-", "novices-") + "-"
                                      + styles[:8])


def cached_novice_trials(anatomy: AnatomyParams | None = None, trials_per_style: int = 2, *,
                         styles: tuple[str, ...] | None = None,
                         progress: Callable[[Trajectory], None] | None = None) -> list[Trajectory]:
    """``trials_per_style`` uncued trials of each *tuned* style (never the held-out one) on ``anatomy``, seeded
    by :func:`calibration_seed`; each trial is run once and cached as its own ``.npz`` (written atomically, so an
    interrupted run keeps the trials it finished). Order: trial-major, style-minor."""
    params = anatomy or AnatomyParams()
    folder = novice_trials_dir(params)
    env = None
    out = []
    for trial in range(trials_per_style):
        for i, style in enumerate(NOVICE_STYLES):
            if styles is not None and style.name not in styles:
                continue
            seed = calibration_seed(i, trial)
            path = folder / f"{style.name}-{trial:03d}-{seed}.npz"
            if path.is_file():
                traj = Trajectory.load(path)
            else:
                if env is None:
                    env = CervicalPassageEnv(params, config=novice_config())
                traj = run_novice_trial(env, style, seed)
                traj.save(path)
            out.append(traj)
            if progress is not None:
                progress(traj)
    return out


def _main(argv: list[str] | None = None) -> None:  # pragma: no cover - a measurement, run by hand
    import argparse
    import json

    from ..datasets import dataset_dir, load_demos
    from .generate import default_demos_root

    ap = argparse.ArgumentParser(description="Measure the novice/expert ratios on the default anatomy.")
    ap.add_argument("--trials", type=int, default=2, help="trials per tuned novice style")
    ap.add_argument("--out", default="novice-calibration.json", help="JSON file with every trial and the ratios")
    ap.add_argument("--styles", default="", help="comma-separated tuned styles to run (default: all four)")
    ap.add_argument("--anatomy", default=None, help="anatomy TOML file (default: the default anatomy)")
    ap.add_argument("--experts", default=None, help="expert dataset to compare with (default: the cached cohort)")
    args = ap.parse_args(argv)
    params = AnatomyParams.from_toml(args.anatomy) if args.anatomy else AnatomyParams()
    only = tuple(x for x in args.styles.split(",") if x) or None
    rows = [trial_row(t) for t in cached_novice_trials(
        params, args.trials, styles=only, progress=lambda t: print(json.dumps(trial_row(t)), flush=True))]
    root = Path(args.experts) if args.experts else default_demos_root(params)
    write_json(args.out, {"novices": rows})
    if not dataset_dir(root).is_dir():
        print(f"the default expert cohort is not cached ({root}); novice trials written to {args.out}")
        return
    experts = [trial_row(t) for t in load_demos(root).trajectories()]
    ratios = novice_ratios(rows, experts)
    write_json(args.out, {"ratios": ratios, "novices": rows, "experts": experts})
    print(json.dumps(ratios, indent=1))


if __name__ == "__main__":  # pragma: no cover
    _main()
