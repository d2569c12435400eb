"""Validation of the critic's opinion: the five tests of ``shared/reference/instructor-evidence.md`` §4.4.

    python benchmarks/critic_validation.py [--policy FILE] [--experts DEMOS] [--json FILE]
                                           [--trials-dir DIR] [--record-only | --no-record]
                                           [--novice-trials 2] [--expert-trials 1] [--injections 8] [--seed 7]

The critic (``--policy``: its ``policy.pt``; default: the cached default policy of
``hysteroguide.evaluation.defaults``) is read with :func:`hysteroguide.agents.load_critic`, its opinion
(:class:`hysteroguide.instructor.CriticOpinion`) built against the expert cohort (``--experts``; default: the cached
default cohort), and then scored on attempts it has never seen:

- **novices**: ``--novice-trials`` trials of each tuned novice style (``experts.novice.NOVICE_STYLES``; the held-out
  style is left to the instructor study), seeds ``novice_seed(seed, i)`` of this script's own ``--seed``;
- **experts**: ``--expert-trials`` fresh trials of each of the five cohort styles, cohort seed ``--seed`` (the
  demonstrations the critic and the reference were built from are cohort seed 0). These decide tests 1-3. As a
  secondary result (reported, deciding nothing) the same tests are computed with the cohort's own 25 trials in
  their place, each scored against the reference without it (leave one trial out; the critic was trained on them);
- **injected errors**: ``--injections`` expert attempts per error kind, each stopped 0.3 s after one error is
  injected at a random canal depth (4-20 mm): a *wall push* (full lateral translation, a random direction normal to
  the canal) or *aiming off axis* (full pitch and yaw increments, random signs, translation as the expert's).

The simulations do not depend on the critic: they are recorded once into ``--trials-dir`` (default:
``$HYSTEROGUIDE_CACHE/critic-validation/seed-S-<hash of the style tables>``) and reused, so ``--record-only``
can run before a policy exists;
``--no-record`` scores whatever has been recorded (the results file lists the attempts).

The five tests and their thresholds (§4.4, "Ship it to trainees only if it passes all of these tests [E]"):

1. trial-mean z ranks the 5 cohort styles and the novice cohort in the same order as trial F_i: Spearman ρ between
   the group means of trial-mean z and minus the group medians of F_i, ρ ≥ 0.7;
2. novice-vs-expert trial AUC of trial-mean z ≥ 0.85;
3. after partialling out tip speed, z still correlates with force and with deviation (offset from the centreline):
   step-level partial Spearman correlations, both negative with a 95 % bootstrap CI (resampling trials, as steps
   within a trial are not independent) below 0 [the CI rule is ours: §4.4 gives no number];
4. z drops within 0.2 s of an injected error in ≥ 90 % of cases: a drop is the lowest z in the 6 steps (0.2 s at
   30 Hz) from the error's onset at least 20 percentile points below the median z of the second before it [the
   20 points are ours, E]; a step with no opinion (gated) is no drop. The same rule applied to the 0.2 s before the
   onset (no error yet) gives the false-alarm rate, reported beside it;
5. the OOD gate fires on < 20 % of novice steps.

Trial means of z are over the steps with an opinion (what a trainee would see). Nothing here is tuned on these
results; ``--json`` writes them (``docs/critic-validation.json``), including ``passed`` (all five) and the critic's
weight fingerprint, which :class:`hysteroguide.instructor.CriticValidation` reads: the instructor shows the opinion
to trainees only when that file says every test passed for that very critic.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import platform
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from hysteroguide._io import cache_dir, savez, write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.envs.cervical_passage import CM, CervicalPassageEnv  # noqa: E402
from hysteroguide.experts.cohort import EXPERTS  # noqa: E402
from hysteroguide.experts.motion import ExpertPolicy  # noqa: E402
from hysteroguide.experts.novice import NOVICE_STYLES, novice_config, novice_seed, run_novice_trial  # noqa: E402
from hysteroguide.experts.trials import expert_config, run_trial, trial_seed  # noqa: E402
from hysteroguide.metrics import attempt_metrics  # noqa: E402
from hysteroguide.trajectory import Trajectory  # noqa: E402

STEP_S = 1.0 / 30.0  # one env step (frame_skip 5 at 150 Hz)
# --- the thresholds of §4.4 ------------------------------------------------------------------------------------
RANK_RHO_MIN = 0.7  # test 1: Spearman rho >= 0.7 (§4.4)
AUC_MIN = 0.85  # test 2: novice-vs-expert trial AUC >= 0.85 (§4.4; VOA reached 92 % with 4 metrics)
DETECT_WINDOW_S = 0.2  # test 4: z drops within 0.2 s of an injected error... (§4.4)
DETECT_RATE_MIN = 0.90  # ...in >= 90 % of cases (§4.4; Melbourne's feedback was timely 88.6 %)
GATE_RATE_MAX = 0.20  # test 5: the gate fires on < 20 % of novice steps (§4.4)
# --- our operational choices [E] -------------------------------------------------------------------------------
DROP_POINTS = 20.0  # test 4: a drop = at least 20 percentile points below the second before [E]
BASELINE_S = 1.0  # test 4: the baseline is the median z of the second before the onset [E]
INJECT_S = 0.3  # an injected error lasts 0.3 s (9 steps), then the attempt stops [E]
INJECT_DEPTH_MM = (4.0, 20.0)  # onset at a random canal depth in this range (inside the canal, before the os) [E]
BOOTSTRAP = 1000  # test 3: bootstrap resamples of trials [E]


# --- recording -------------------------------------------------------------------------------------------------
def _save(path: Path, obs: list, actions: list, traj: Trajectory, **extra) -> None:
    traj.save(path.with_suffix(".traj.npz"))
    savez(path, obs=np.asarray(obs, dtype=np.float32), actions=np.asarray(actions, dtype=np.float32),
          **{k: np.asarray(v) for k, v in extra.items()})


def record_novice(env: CervicalPassageEnv, style: str, seed: int, path: Path) -> None:
    obs_log, act_log = [], []

    def controller(novice):
        def act(obs, info):
            a = novice(obs)
            obs_log.append(np.asarray(obs, dtype=np.float32))
            act_log.append(np.asarray(a, dtype=np.float32))
            return a
        return act

    traj = run_novice_trial(env, style, seed, controller=controller)
    _save(path, obs_log, act_log, traj)


def record_expert(env: CervicalPassageEnv, expert_index: int, trial: int, seed: int, path: Path) -> None:
    ep = run_trial(env, expert_index, trial, seed)
    _save(path, ep.observations[:-1], ep.actions, ep.trajectory)


def record_injection(env: CervicalPassageEnv, case: int, kind: str, seed: int, path: Path) -> None:
    """An expert attempt with one error injected at a random depth; stops INJECT_S after the onset."""
    rng = np.random.default_rng([seed, case, 0 if kind == "wall_push" else 1])
    e = case % len(EXPERTS)
    expert = ExpertPolicy(env.anatomy, EXPERTS[e], env.config, max_trial_s=env.config.max_episode_time_s)
    s = trial_seed(seed + 1, e, case)
    expert.reset(np.random.default_rng(s))
    obs, _ = env.reset(seed=s)
    depth_at = rng.uniform(*INJECT_DEPTH_MM)
    signs = rng.choice([-1.0, 1.0], size=2)
    theta = rng.uniform(0, 2 * np.pi)
    n_inject = round(INJECT_S / STEP_S)
    obs_log, act_log, onset = [], [], None
    while True:
        a = np.asarray(expert(obs), dtype=np.float32)
        k = len(act_log)
        tip = np.asarray(obs[:3], dtype=float) * CM
        s_m, _ = env.anatomy.geometry.project(tip.reshape(1, 3))
        if onset is None and s_m[0] * 1e3 >= depth_at and k * STEP_S >= BASELINE_S + DETECT_WINDOW_S:
            onset = k
        if onset is not None:
            a = a.copy()
            if kind == "wall_push":  # full lateral translation normal to the canal, into the wall
                t = env.anatomy.geometry.tangent(s_m)[0]
                u = np.cross(t, [0.0, 0.0, 1.0])
                u /= np.linalg.norm(u)
                w = np.cross(t, u)
                a[:3] = np.cos(theta) * u + np.sin(theta) * w
            else:  # aiming off axis: full pitch and yaw increments
                a[3:5] = signs
        obs_log.append(np.asarray(obs, dtype=np.float32))
        act_log.append(a)
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc or (onset is not None and len(act_log) >= onset + n_inject):
            break
    traj = env.trajectory if env.trajectory is not None else env.current_trajectory()
    _save(path, obs_log, act_log, traj, onset=-1 if onset is None else onset, kind=kind, expert=EXPERTS[e].name)


def record_all(trials_dir: Path, args) -> None:
    trials_dir.mkdir(parents=True, exist_ok=True)
    params = AnatomyParams()
    jobs = []  # the short ones first
    for c in range(args.injections):
        for kind in ("wall_push", "off_axis"):
            jobs.append(("inject", f"inject-{kind}-{c}", (c, kind, args.seed)))
    for k in range(args.expert_trials):
        for e in range(len(EXPERTS)):
            jobs.append(("expert", f"expert-{EXPERTS[e].name}-{k}", (e, k, args.seed)))
    for k in range(args.novice_trials):
        for i, st in enumerate(NOVICE_STYLES):
            jobs.append(("novice", f"novice-{st.name}-{k}", (st.name, novice_seed(args.seed, i * 100 + k))))
    envs = {"novice": CervicalPassageEnv(params, config=novice_config()),
            "expert": CervicalPassageEnv(params, config=expert_config())}
    envs["inject"] = envs["expert"]
    fn = {"novice": record_novice, "expert": record_expert, "inject": record_injection}
    for kind, name, job_args in jobs:
        path = trials_dir / f"{name}.npz"
        if path.is_file():
            continue
        t0 = time.perf_counter()
        fn[kind](envs[kind], *job_args, path)
        print(f"recorded {name} in {time.perf_counter() - t0:.0f} s", flush=True)


def load_trials(trials_dir: Path, prefix: str) -> list[dict]:
    out = []
    for p in sorted(trials_dir.glob(f"{prefix}-*.npz")):
        if p.name.endswith(".traj.npz"):
            continue
        with np.load(p, allow_pickle=False) as d:
            rec = {k: d[k] for k in d.files}
        rec["name"] = p.stem
        rec["traj"] = Trajectory.load(p.with_suffix(".traj.npz"))
        out.append(rec)
    return out


# --- the tests -------------------------------------------------------------------------------------------------
def step_features(anatomy, obs: np.ndarray) -> dict[str, np.ndarray]:
    tip = obs[:, :3].astype(float) * CM
    _, dist = anatomy.geometry.project(tip)
    speed = np.linalg.norm(np.diff(tip, axis=0, prepend=tip[:1]), axis=1) / STEP_S
    return {"force_n": np.linalg.norm(obs[:, 9:12], axis=1).astype(float), "speed_mm_s": speed * 1e3,
            "offset_mm": dist * 1e3}


def partial_spearman(x: np.ndarray, y: np.ndarray, control: np.ndarray) -> float:
    """Spearman correlation of x and y after removing a linear fit on the control's ranks from both ranks."""
    rx, ry, rc = (stats.rankdata(v) for v in (x, y, control))
    design = np.column_stack([np.ones_like(rc), rc])

    def resid(r):
        return r - design @ np.linalg.lstsq(design, r, rcond=None)[0]

    ex, ey = resid(rx), resid(ry)
    return float(ex @ ey / np.sqrt((ex @ ex) * (ey @ ey)))


def cohort_loto(root: Path) -> list[dict]:
    """The cohort's own trials, named as the fresh ones (``expert-STYLE-cohortN``), with their episode ids."""
    from hysteroguide.datasets import load_demos

    out = []
    for ep in load_demos(root):
        out.append({"name": f"expert-{ep.metadata.get('expert')}-cohort{ep.id}", "obs": ep.observations[:-1],
                    "actions": ep.actions, "traj": ep.load_trajectory(), "episode": ep.id})
    return out


def score_trials(opinion, trials: list[dict], loto: bool = False) -> list[dict]:
    for tr in trials:
        b = opinion.evaluate(tr["obs"], tr["actions"], exclude_episode=tr["episode"] if loto else None)
        tr["batch"] = b
        tr["features"] = step_features(opinion.anatomy, tr["obs"])
        ok = ~b.gated
        tr["mean_z"] = float(b.z[ok].mean()) if ok.any() else float("nan")
        tr["mean_z_all"] = float(b.z.mean())
        tr["gate_rate"] = float(b.gated.mean())
        tr["F_i"] = float(attempt_metrics(tr["traj"]).integral_force_Ns)
        tr["outcome"] = tr["traj"].outcome
    return trials


def test_ranking(experts: list[dict], novices: list[dict]) -> dict:
    groups = {}
    for tr in experts:
        groups.setdefault(tr["name"].split("-")[1], []).append(tr)
    groups["novices"] = novices
    names = list(groups)
    mean_z = np.array([np.nanmean([t["mean_z"] for t in groups[g]]) for g in names])
    med_fi = np.array([np.median([t["F_i"] for t in groups[g]]) for g in names])
    rho = float(stats.spearmanr(mean_z, -med_fi).statistic)
    return {"passed": bool(rho >= RANK_RHO_MIN), "value": rho, "threshold": f">= {RANK_RHO_MIN}",
            "source": "instructor-evidence.md §4.4 test 1",
            "what": "Spearman rho of the groups' mean trial-mean z against minus their median trial F_i",
            "groups": {g: {"trials": len(groups[g]), "mean_z": float(z), "median_F_i_Ns": float(f)}
                       for g, z, f in zip(names, mean_z, med_fi, strict=True)}}


def test_auc(experts: list[dict], novices: list[dict]) -> dict:
    ze = np.array([t["mean_z"] for t in experts])
    zn = np.array([t["mean_z"] for t in novices])
    ze, zn = ze[np.isfinite(ze)], zn[np.isfinite(zn)]
    auc = float(stats.mannwhitneyu(ze, zn).statistic / (len(ze) * len(zn))) if len(ze) and len(zn) else float("nan")
    return {"passed": bool(auc >= AUC_MIN), "value": auc, "threshold": f">= {AUC_MIN}",
            "source": "instructor-evidence.md §4.4 test 2",
            "what": "AUC of trial-mean z, experts (positive) vs novices", "experts": len(ze), "novices": len(zn),
            "expert_trial_mean_z": [float(x) for x in ze], "novice_trial_mean_z": [float(x) for x in zn]}


def test_partial(trials: list[dict], seed: int) -> dict:
    per = []
    for tr in trials:
        ok = ~tr["batch"].gated
        f = tr["features"]
        per.append((tr["batch"].z[ok], f["force_n"][ok], f["offset_mm"][ok], f["speed_mm_s"][ok]))

    def both(idx):
        z, force, offset, speed = (np.concatenate([per[i][j] for i in idx]) for j in range(4))
        return partial_spearman(z, force, speed), partial_spearman(z, offset, speed)

    rho_f, rho_d = both(range(len(per)))
    rng = np.random.default_rng(seed)
    boot = np.array([both(rng.integers(0, len(per), len(per))) for _ in range(BOOTSTRAP)])
    ci_f = [float(x) for x in np.percentile(boot[:, 0], [2.5, 97.5])]
    ci_d = [float(x) for x in np.percentile(boot[:, 1], [2.5, 97.5])]
    passed = rho_f < 0 and rho_d < 0 and ci_f[1] < 0 and ci_d[1] < 0
    return {"passed": bool(passed), "value": {"force": rho_f, "deviation": rho_d},
            "ci95": {"force": ci_f, "deviation": ci_d},
            "threshold": "both partial correlations < 0 with the 95 % bootstrap CI (trials resampled) below 0",
            "source": "instructor-evidence.md §4.4 test 3 (the CI rule is ours [E])",
            "what": "step-level partial Spearman of z with |F| and with the offset from the centreline, tip speed "
                    "partialled out; novices and fresh experts, steps with an opinion",
            "steps": int(sum(len(p[0]) for p in per))}


def _drops(z: np.ndarray, gated: np.ndarray, start: int, n_window: int, n_base: int) -> tuple[bool, float]:
    base = z[max(0, start - n_base):start]
    win = np.where(gated[start:start + n_window], np.inf, z[start:start + n_window])
    if len(base) == 0 or len(win) == 0:
        return False, float("nan")
    drop = float(np.median(base) - win.min())
    return bool(drop >= DROP_POINTS), drop


def test_injections(injections: list[dict]) -> dict:
    n_win, n_base = round(DETECT_WINDOW_S / STEP_S), round(BASELINE_S / STEP_S)
    cases, misses = [], 0
    for tr in injections:
        onset = int(tr["onset"])
        if onset < 0:
            continue  # the attempt ended before the injection depth (reported in "not_injected")
        z, g = tr["batch"].z, tr["batch"].gated
        hit, drop = _drops(z, g, onset, n_win, n_base)
        alarm, before = _drops(z, g, onset - n_win, n_win, n_base)
        cases.append({"case": tr["name"], "kind": str(tr["kind"]), "expert": str(tr["expert"]),
                      "onset_s": onset * STEP_S, "depth_mm": float(tr["batch"].depth_mm[onset]),
                      "detected": hit, "drop_points": drop, "gated_in_window": int(g[onset:onset + n_win].sum()),
                      "false_alarm_before": alarm, "drop_before_points": before})
        misses += not hit
    n = len(cases)
    rate = (n - misses) / n if n else float("nan")
    by_kind = {k: float(np.mean([c["detected"] for c in cases if c["kind"] == k]))
               for k in ("wall_push", "off_axis") if any(c["kind"] == k for c in cases)}
    return {"passed": bool(n > 0 and rate >= DETECT_RATE_MIN), "value": rate, "threshold": f">= {DETECT_RATE_MIN}",
            "source": "instructor-evidence.md §4.4 test 4 (drop = 20 points below the median of the second "
                      "before, ours [E])",
            "cases": n, "not_injected": len(injections) - n, "by_kind": by_kind,
            "false_alarm_rate": float(np.mean([c["false_alarm_before"] for c in cases])) if cases else None,
            "detail": cases}


def test_gate(novices: list[dict], experts: list[dict]) -> dict:
    gated = np.concatenate([t["batch"].gated for t in novices])
    far = np.concatenate([t["batch"].far for t in novices])
    disagree = np.concatenate([t["batch"].disagree for t in novices])
    rate = float(gated.mean())
    return {"passed": bool(rate < GATE_RATE_MAX), "value": rate, "threshold": f"< {GATE_RATE_MAX}",
            "source": "instructor-evidence.md §4.4 test 5", "novice_steps": int(len(gated)),
            "distance_gate_rate": float(far.mean()), "disagreement_gate_rate": float(disagree.mean()),
            "fresh_expert_gate_rate": float(np.concatenate([t["batch"].gated for t in experts]).mean()),
            "per_style": {s.name: float(np.concatenate([t["batch"].gated for t in novices
                                                        if t["name"].split("-")[1] == s.name]).mean())
                          for s in NOVICE_STYLES if any(t["name"].split("-")[1] == s.name for t in novices)}}


def _provenance(policy: Path) -> dict | None:
    """The training run's ``provenance.json`` beside the policy (the default policy's cache writes one)."""
    import json

    p = policy.parent / "provenance.json"
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError):
        return None


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policy", type=Path, default=None)
    ap.add_argument("--experts", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--trials-dir", type=Path, default=None)
    ap.add_argument("--record-only", action="store_true")
    ap.add_argument("--no-record", action="store_true")
    # small by default: on the shared 2-core machine a novice trial took 1.5-25 min (the freezing styles are slow
    # and push long), a slow expert's 4 min
    ap.add_argument("--novice-trials", type=int, default=2)
    ap.add_argument("--expert-trials", type=int, default=1)
    ap.add_argument("--injections", type=int, default=8)
    ap.add_argument("--seed", type=int, default=7)
    args = ap.parse_args()
    t_start = time.perf_counter()
    # keyed by the style tables, the anatomy and the env settings (the tissue model among them) too: recordings of
    # other traits or another tissue are never reused
    styles = hashlib.sha256(repr((NOVICE_STYLES, EXPERTS, AnatomyParams(), expert_config(),
                                  novice_config())).encode()).hexdigest()[:12]
    trials_dir = args.trials_dir or cache_dir() / "critic-validation" / f"seed-{args.seed}-{styles}"
    if not args.no_record:
        record_all(trials_dir, args)
    if args.record_only:
        return
    import torch

    from hysteroguide.agents import load_critic
    from hysteroguide.experts.generate import default_demos_root
    from hysteroguide.instructor import CriticOpinion, ExpertCohort

    torch.set_num_threads(1)
    if args.policy is None:
        from hysteroguide.evaluation.defaults import default_policy_path

        args.policy = default_policy_path()
        if not args.policy.is_file():
            raise SystemExit(f"error: {args.policy}: no default policy yet (run "
                             f"hysteroguide.evaluation.defaults.default_policy() first, or pass --policy FILE)")
    experts_root = args.experts or default_demos_root(AnatomyParams())
    cohort = ExpertCohort.from_demos(experts_root)
    t0 = time.perf_counter()
    opinion = CriticOpinion.from_demos(load_critic(args.policy), cohort, experts_root)
    build_s = time.perf_counter() - t0
    novices = score_trials(opinion, load_trials(trials_dir, "novice"))
    fresh = score_trials(opinion, load_trials(trials_dir, "expert"))
    injections = score_trials(opinion, load_trials(trials_dir, "inject"))
    cohort_trials = score_trials(opinion, cohort_loto(experts_root), loto=True)
    secondary = {"1_ranking": test_ranking(cohort_trials, novices), "2_auc": test_auc(cohort_trials, novices),
                 "3_partial_correlation": test_partial(novices + cohort_trials, args.seed)}
    tests = {"1_ranking": test_ranking(fresh, novices), "2_auc": test_auc(fresh, novices),
             "3_partial_correlation": test_partial(novices + fresh, args.seed),
             "4_injected_errors": test_injections(injections), "5_gate_rate": test_gate(novices, fresh)}
    passed = all(t["passed"] for t in tests.values())
    result = {
        "passed": passed,
        "shown_to": "trainees and the research view" if passed else "the research view only",
        **opinion.summary(), "policy": str(args.policy), "policy_provenance": _provenance(args.policy),
        "experts": str(experts_root),
        "critic_fingerprint": opinion.critic.fingerprint(),
        "seed": args.seed, "trials": {"novices": len(novices), "fresh_experts": len(fresh),
                                      "injections": len(injections)},
        "attempts": {t["name"]: {"outcome": t["outcome"], "F_i_Ns": t["F_i"], "trial_mean_z": t["mean_z"],
                                 "gate_rate": t["gate_rate"], "steps": int(len(t["actions"]))}
                     for t in novices + fresh},
        "tests": tests,
        "secondary_with_cohort_trials": {"what": "tests 1-3 with the cohort's 25 trials (leave one trial out) as the "
                                                 "experts; reported only, they decide nothing",
                                         "tests": secondary},
        "build_s": build_s, "elapsed_s": time.perf_counter() - t_start,
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        "command": "python benchmarks/critic_validation.py " + " ".join(
            f"--{k.replace('_', '-')} {v}" for k, v in (("novice_trials", args.novice_trials),
                                                       ("expert_trials", args.expert_trials),
                                                       ("injections", args.injections), ("seed", args.seed),
                                                       ("policy", args.policy), ("experts", experts_root)))
                   + (" --no-record" if args.no_record else ""),
    }
    print(f"critic {opinion.critic.source}; gates {', '.join(opinion.gates)} "
          f"(distance > {opinion.distance_threshold:.2f}, |Q1-Q2| > {opinion.disagreement_threshold:.2f})")
    for name, t in tests.items():
        value = t["value"] if not isinstance(t["value"], dict) else ", ".join(f"{k} {v:.3f}"
                                                                               for k, v in t["value"].items())
        value = f"{value:.3f}" if isinstance(value, float) else value
        print(f"  {name:24s} {'PASS' if t['passed'] else 'FAIL'}  {value}  (threshold {t['threshold']})")
    print(f"all five: {'PASS' if passed else 'FAIL'} -> shown to {result['shown_to']}")
    if args.json:
        write_json(args.json, result)


if __name__ == "__main__":
    main()
