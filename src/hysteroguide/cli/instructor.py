"""``hysteroguide instructor``: the virtual instructor's evaluation on simulated novices."""

from __future__ import annotations

import json
from contextlib import nullcontext
from pathlib import Path
from typing import Annotated

import typer

from ._common import AddressOpt, OutOpt, build, check_address, console, fail, load_cohort, progress_bar, rollouts

instructor_app = typer.Typer(no_args_is_help=True, help="The virtual instructor: its evaluation on simulated novices.")

MAX_NOVICES = 10_000


@instructor_app.command("evaluate")
def evaluate_cmd(
    out: OutOpt,
    novices: Annotated[int | None, typer.Option(help="Novices (each makes one attempt per arm); default: the "
                                                     "default study's.")] = None,
    seed: Annotated[int, typer.Option(help="Study seed (which novices).")] = 0,
    policy: Annotated[Path | None, typer.Option(help="The agent's policy file; default: the cached fast preset "
                                                     "(trained once if missing); 'centreline': the scripted "
                                                     "centreline follower as the agent (no training).")] = None,
    experts: Annotated[Path | None, typer.Option(help="Expert dataset ('demos generate --out'); default: the "
                                                      "cached default cohort.")] = None,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write results.json here.")] = None,
    tune: Annotated[bool, typer.Option("--tune", help="Run on the tuning seeds and styles instead of the held-out "
                                                      "ones (for development; not a result).")] = False,
    workers: Annotated[int, typer.Option(help="Worker processes (with --address: at most this many Ray tasks at "
                                                  "once).")] = 2,
    address: AddressOpt = None,
    input_: Annotated[str, typer.Option("--input", help="The novices' input device: gamepad (analogue) or "
                                                        "keyboard (bang-bang).")] = "gamepad",
    trial_limit_s: Annotated[float | None, typer.Option(help="Time limit of a novice attempt (s); default 300 s. "
                                                             "Shorter only for smoke runs.")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Go on with an interrupted study in --out (the same "
                                                          "options): the attempts in its attempts.jsonl are kept, "
                                                          "the rest run.")] = False,
    summarise_only: Annotated[bool, typer.Option("--summarise-only", help="With --resume: run nothing; the results "
                                                                          "of the attempts measured so far, the "
                                                                          "others listed as missing.")] = False,
) -> None:
    """Paired arms none / direction / force / full / sham / oracle on the same novices, the experts as reference:
    DIR/results.json and DIR/report.html."""
    from ..evaluation.instructor_study import DEFAULT_NOVICES, SCRIPTED_AGENT, StudyConfig, StudyError

    n = DEFAULT_NOVICES if novices is None else novices
    if not 1 <= n <= MAX_NOVICES:
        fail(f"--novices {novices} must be in [1, {MAX_NOVICES}]")
    if not 1 <= workers <= 64:
        fail(f"--workers {workers} must be in [1, 64]")
    if summarise_only and not resume:
        fail("--summarise-only: needs --resume (it summarises a study in --out)")
    if resume:
        if not (out / "study.json").is_file():
            fail(f"--resume: {out} holds no study.json (not a study started by this command)")
    elif out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder or --resume (nothing was changed)")
    if json_path is not None and json_path.exists() and json_path.is_dir():
        fail(f"--json {json_path}: is a folder")
    check_address(address)
    try:
        from ..evaluation.follower import FollowerConfig

        limit = {} if trial_limit_s is None else {"trial_limit_s": trial_limit_s}
        config = StudyConfig(n_novices=n, seed=seed, held_out=not tune, workers=workers,
                             follower=FollowerConfig(input=input_), **limit)
    except (StudyError, ValueError) as exc:
        fail(str(exc))
    from ..anatomy import AnatomyError, AnatomyParams
    from ..instructor import CohortError, ExpertCohort

    if experts is None:
        from ..experts.generate import default_demos, default_demos_root

        params = AnatomyParams()
        if not default_demos_root(params).exists():
            console.print("No --experts given: generating the default expert cohort once into the cache …")
            build(params)
            with progress_bar() as bar:
                task = bar.add_task("expert trials", total=25)
                experts = default_demos(params, progress=lambda ep: bar.update(task, advance=1))
        else:
            experts = default_demos_root(params)
    try:
        cohort = ExpertCohort.from_demos(experts)
    except (CohortError, AnatomyError) as exc:
        fail(f"--experts {experts}: {exc}")
    params = cohort.anatomy.params
    if policy is None:
        policy = _default_policy(params)
    if str(policy) != SCRIPTED_AGENT:
        _check_policy(policy, params)

    from .._io import json_default, write_json
    from ..evaluation.instructor_study import read_attempts, run_study, study_identity
    from ..provenance import differences, environment
    from ..report.instructor_study import write_study_report

    identity = json.loads(json.dumps(study_identity(config, policy, experts, params), default=json_default))
    done_rows: list[dict] = []
    if resume:
        started = json.loads((out / "study.json").read_text())
        differ = sorted(k for k in (set(identity) | set(started)) - {"environment"}
                        if identity.get(k) != started.get(k))
        if differ:
            fail(f"--resume: {out} was started with other {', '.join(differ)}; give the same options (nothing "
                 "was changed)")
        changed = differences(started.get("environment"), environment())
        if changed:  # allowed (a study may outlive a reinstall), but its attempts then mix two stacks: say so
            console.print(f"[yellow]warning:[/] {out} was started with another numerical stack or machine "
                          f"({'; '.join(changed)}); its attempts may differ in the last digits from this run's")
        if (out / "attempts.jsonl").is_file():
            done_rows = read_attempts(out / "attempts.jsonl", repair=True)
        console.print(f"resuming {out}: {len(done_rows)} attempts already measured")
    else:
        out.mkdir(parents=True, exist_ok=True)
        write_json(out / "study.json", {**identity, "environment": environment()})
    with rollouts(address, workers) if address is not None else nullcontext() as mapper, progress_bar() as bar:
        task = bar.add_task("novice attempts", total=n * len(config.arms))

        def on_attempt(done: int, total: int, row: dict) -> None:
            bar.update(task, completed=done, description=f"{row['style']} #{row['index']} {row['arm']}: "
                                                         f"{row['outcome']}")

        results = run_study(config, policy_path=str(policy), demos_root=experts, anatomy=params, progress=on_attempt,
                            attempts_log=out / "attempts.jsonl", mapper=mapper, done_rows=done_rows,
                            run_missing=not summarise_only)
    if resume:  # the runs that measured the attempts before this one keep their cost in results.json
        results["timings"]["earlier_runs"] = _earlier_runs(out / "results.json")
    write_json(out / "results.json", results)
    t = results["timings"]["total_s"]
    changed = {k: v for k, v in params.to_dict().items() if AnatomyParams().to_dict().get(k) != v}
    write_study_report(results, out, {"novices": n, "seed": seed, "held out": not tune,
                                      "anatomy": "default" + (f", except {changed}" if changed else ""),
                                      "trial limit": f"{config.trial_limit_s:g} s", "input": input_,
                                      "policy": str(policy),
                                      "experts": str(experts), "workers": results["timings"]["workers"],
                                      "wall time": f"{t / 60:.1f} min" + (
                                          f" (this run; {results['timings']['resumed_attempts']} attempts were "
                                          "measured before it" + "".join(
                                              f"; {r['measured_attempts']} in {r['total_s'] / 60:.1f} min on "
                                              f"{r['workers']} workers" for r in results["timings"]["earlier_runs"])
                                          + ")" if resume else "")})
    if json_path is not None:
        write_json(json_path, results)
    _print(results)
    console.print(f"wrote {out}/results.json and report.html ({t / 60:.1f} min)")


def _earlier_runs(path: Path) -> list[dict]:
    """The timings of every earlier run of a study that measured attempts (from its results.json; [] when there
    is none or it cannot be read): each ``total_s``, ``workers`` and ``measured_attempts``."""
    try:
        prev = json.loads(path.read_text())
        t = prev["timings"]
        runs = list(t.get("earlier_runs", []))
        measured = len(prev["attempts"]) - int(t["resumed_attempts"])
        if measured > 0:
            runs.append({"total_s": t["total_s"], "workers": t["workers"], "measured_attempts": measured})
        return runs
    except (OSError, ValueError, KeyError, TypeError):
        return []


def _default_policy(params):
    from ..evaluation.defaults import default_policy, default_policy_path

    path = default_policy_path(params)
    if path.is_file():
        return path
    console.print(f"No --policy given: training the fast preset once into {path.parent} …")
    build(params)
    with progress_bar() as bar:
        task = bar.add_task("training (fast preset)", total=None)

        def on(stage: str, info: dict) -> None:
            if stage == "episode":
                bar.update(task, total=info["total"], completed=info["episode"], description="training episodes")
            elif stage == "cohort":
                bar.update(task, description=f"expert cohort: {info['expert']} #{info['trial']}")

        return default_policy(params, progress=on)


def _check_policy(path: Path, params) -> None:
    from ..agents import PolicyError, load_policy
    from ..envs.cervical_passage import CervicalPassageEnv

    try:
        load_policy(path).check_env(CervicalPassageEnv(params))
    except PolicyError as exc:
        fail(str(exc))


def _print(results: dict) -> None:
    from rich.table import Table

    table = Table("arm", "success", "F_max (N)", "F_i (N·s)", "t_e (s)", "ΔF_i vs none", "Δt_e vs none",
                  title=f"{results['n_novices']} novices ({'held-out' if results['held_out'] else 'tuning'} seeds)")
    for arm, b in results["arms"].items():
        c = b.get("change_vs_none", {})

        def pct(k: str, c=c) -> str:
            v = c.get(k, {}).get("median_pct")
            return "" if v is None else f"{v:+.1f} %"

        table.add_row(arm, f"{100 * b['success_rate']:.0f} %", f"{b['median']['max_force_N']:.2f}",
                      f"{b['median']['integral_force_Ns']:.1f}", f"{b['median']['execution_time_s']:.1f}",
                      pct("integral_force_Ns"), pct("execution_time_s"))
    console.print(table)
    for name, g in results["goals"].items():
        if isinstance(g, dict):
            console.print(f"goal {name}: {'met' if g['met'] else 'missed'} "
                          f"({g.get('median_pct', g.get('full')):.3g})")


@instructor_app.command("likeness")
def likeness_cmd(
    experts: Annotated[Path | None, typer.Option(help="Expert dataset ('demos generate --out'); default: the "
                                                      "cached default cohort.")] = None,
    trials: Annotated[int, typer.Option(help="Uncued trials per tuned novice style.")] = 2,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the classifier here.")] = None,
) -> None:
    """Build (once) the expert-likeness classifier of a cohort against simulated novices; 'assess' then uses it."""
    if not 1 <= trials <= 50:
        fail(f"--trials {trials} must be in [1, 50]")
    experts, cohort = load_cohort(experts)
    from ..evaluation.defaults import default_likeness
    from ..experts.novice import NOVICE_STYLES
    from ..instructor.likeness import likeness_cache_path

    with progress_bar() as bar:
        task = bar.add_task("novice trials", total=trials * len(NOVICE_STYLES))
        clf = default_likeness(cohort, trials_per_style=trials,
                               progress=lambda t: bar.update(task, advance=1,
                                                             description=f"{t.metadata.get('novice')}: {t.outcome}"))
    console.print(clf.describe())
    console.print(f"cached in {likeness_cache_path(cohort)}")
    if json_path is not None:
        clf.save(json_path)
