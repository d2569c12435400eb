"""The ``hysteroguide`` command: thin wrappers that parse options and call the rooms of the package.

Bad input (a parameter out of range, an unreadable file, a missing optional extra) prints one line on stderr
and exits with code 2 before anything is written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from . import __version__
from .anatomy import AnatomyError, AnatomyParams

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="hysteroguide: simulate, learn and teach the passage of the cervical canal in office hysteroscopy.",
)
console = Console()
err = Console(stderr=True)

AnatomyOpt = Annotated[
    Path | None, typer.Option("--anatomy", help="TOML file with an [anatomy] table (see examples/).")
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override one anatomy field, e.g. --set flexion_angle_deg=150 (repeatable)."),
]
OutOpt = Annotated[Path, typer.Option("--out", help="Output folder (created if missing).")]


def fail(message: str) -> NoReturn:
    err.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(2)


def load_params(anatomy: Path | None, overrides: list[str] | None) -> AnatomyParams:
    try:
        params = AnatomyParams.from_toml(anatomy) if anatomy is not None else AnatomyParams()
        changes: dict[str, float | int] = {}
        for item in overrides or []:
            key, sep, raw = item.partition("=")
            if not sep:
                raise AnatomyError(f"--set {item!r} must look like field=value")
            try:
                value: float | int = int(raw) if raw.strip().lstrip("-").isdigit() else float(raw)
            except ValueError:
                raise AnatomyError(f"--set {key}={raw!r}: value must be a number") from None
            changes[key.strip()] = value
        return params.replace(**changes) if changes else params
    except AnatomyError as exc:
        fail(str(exc))


def prepare_out(out: Path) -> Path:
    if out.exists() and not out.is_dir():
        fail(f"--out {out}: exists and is not a folder")
    out.mkdir(parents=True, exist_ok=True)
    return out


def _build(params: AnatomyParams):
    from .anatomy import build_anatomy

    with console.status("Meshing the anatomy with gmsh (cached after the first time)…"):
        try:
            return build_anatomy(params)
        except RuntimeError as exc:
            fail(f"meshing failed for these parameters: {exc}")


def _progress() -> Progress:
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                    TimeElapsedColumn(), TimeRemainingColumn(), console=console, transient=False)


@app.command()
def version() -> None:
    """Print the package version."""
    console.print(__version__)


@app.command("anatomy")
def anatomy_cmd(out: OutOpt, anatomy: AnatomyOpt = None, set_: SetOpt = None) -> None:
    """Mesh an anatomy and write its three models (.vtu/.msh/.stl), anatomy.json and preview.png."""
    params = load_params(anatomy, set_)
    out = prepare_out(out)
    anat = _build(params)
    from .anatomy.io import write_anatomy
    from .report.figures import anatomy_preview

    files = write_anatomy(anat, out)
    files.append(anatomy_preview(anat, out / "preview.png"))
    table = Table("model", "size", title="Anatomy")
    table.add_row("mechanical (tetrahedra)", str(anat.n_tetrahedra))
    table.add_row("collision (lumen triangles)", str(anat.n_collision_triangles))
    table.add_row("visual (faces)", str(anat.n_visual_faces))
    table.add_row("anchored nodes", str(int(anat.anchored.sum())))
    console.print(table)
    console.print(f"wrote {len(files)} files to {out}/")


@app.command()
def simulate(
    out: OutOpt,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    backend: Annotated[str, typer.Option(help="Tissue backend: fem (ours) or mujoco (reference).")] = "fem",
    speed_mm_s: Annotated[float, typer.Option(help="Insertion speed along the centreline (mm/s).")] = 4.0,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the summary JSON here.")] = None,
) -> None:
    """Scripted insertion along the centreline (pivoting at the external os) until the tip is in the cavity."""
    if backend not in ("fem", "mujoco"):
        fail(f"--backend {backend!r}: allowed values are fem, mujoco")
    if not 0.5 <= speed_mm_s <= 50.0:
        fail(f"--speed-mm-s {speed_mm_s:g} must be in [0.5, 50] mm/s")
    params = load_params(anatomy, set_)
    if json_path is not None and json_path.exists() and json_path.is_dir():
        fail(f"--json {json_path}: is a folder, expected a file path")
    sim_cls = _backend_class(backend)
    out = prepare_out(out)
    anat = _build(params)
    from ._io import savez, write_json
    from .physics import run_insertion
    from .report.figures import insertion_figure

    with console.status(f"Setting up the {backend} backend…"):
        sim = sim_cls(anat)
    with _progress() as bar:
        task = bar.add_task("physics steps", total=None)

        def tick(done: int, total: int) -> None:
            if done % 10 == 0 or done == total:
                bar.update(task, completed=done, total=total)

        record = run_insertion(sim, speed_m_s=speed_mm_s * 1e-3, progress=tick)
    summary = record.summary(anat, backend)
    savez(out / "record.npz", **record.arrays())
    insertion_figure(anat, record.time_s, record.force_n, record.tip_m, out / "force.png",
                     title=f"Scripted insertion ({backend}): peak {summary['peak_force_N']:.2f} N")
    write_json(out / "summary.json", summary)
    if json_path is not None:
        write_json(json_path, summary)
    table = Table("quantity", "value", title=f"Scripted insertion — {backend}")
    for key, value in summary.items():
        table.add_row(key, f"{value:.4g}" if isinstance(value, float) else str(value))
    console.print(table)
    console.print(f"wrote record.npz, force.png, summary.json to {out}/")
    if not record.finite:
        raise typer.Exit(1)


@app.command()
def metrics(
    trajectories: Annotated[list[Path], typer.Argument(help="Trajectory .npz files (one per attempt).")],
    json_path: Annotated[Path | None, typer.Option("--json", help="Write per-attempt and cohort metrics here.")]
    = None,
) -> None:
    """Per-attempt metrics (F_max, F_i, F_FFT, t_e, success, path, smoothness, idle) and the cohort summary."""
    from .metrics import METRIC_NAMES, attempt_metrics, cohort_summary
    from .trajectory import Trajectory, TrajectoryError

    rows = []
    for path in trajectories:
        try:
            rows.append((path, attempt_metrics(Trajectory.load(path))))
        except (TrajectoryError, ValueError) as exc:
            fail(str(exc))
    shown = {"max_force_N": "F_max N", "integral_force_Ns": "F_i N·s", "force_fft": "F_FFT",
             "execution_time_s": "t_e s", "path_length_mm": "path mm", "smoothness": "SPARC", "idle_time_s": "idle s"}
    table = Table("attempt", "ok", *shown.values(), title="Attempt metrics")
    for path, m in rows:
        d = m.as_dict()
        table.add_row(path.name, "yes" if m.success else "no", *(f"{d[k]:.4g}" for k in shown))
    console.print(table)
    summary = cohort_summary([m for _, m in rows])
    if len(rows) > 1:
        cohort = Table("metric", "median", "IQR", "mean", "SD", "n", title="Cohort")
        for name in (*METRIC_NAMES, "success_rate"):
            ms = summary[name]
            cohort.add_row(name, f"{ms.median:.4g}", f"{ms.iqr:.4g}", f"{ms.mean:.4g}", f"{ms.sd:.4g}", str(ms.n))
        console.print(cohort)
    if json_path is not None:
        from ._io import write_json

        write_json(json_path, {
            "attempts": [{"file": str(p), **m.as_dict()} for p, m in rows],
            "cohort": {k: v.as_dict() for k, v in summary.items()},
        })
        console.print(f"wrote {json_path}")


demos_app = typer.Typer(no_args_is_help=True, help="Expert demonstration datasets (the synthetic cohort).")
app.add_typer(demos_app, name="demos")


@demos_app.command("generate")
def demos_generate(
    out: OutOpt,
    experts: Annotated[int, typer.Option(help="How many of the five experts (1-5).")] = 5,
    trials: Annotated[int, typer.Option(help="Trials per expert.")] = 5,
    seed: Annotated[int, typer.Option(help="Cohort seed (trial-to-trial variability).")] = 0,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    workers: Annotated[int, typer.Option(help="Worker processes (0: one per core, at most 2).")] = 0,
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the cohort summary here.")] = None,
) -> None:
    """Run the synthetic expert cohort and write a Minari dataset plus every trial's Trajectory."""
    if not 1 <= experts <= 5:
        fail(f"--experts {experts} must be in [1, 5]")
    if not 1 <= trials <= 100:
        fail(f"--trials {trials} must be in [1, 100]")
    if workers < 0:
        fail(f"--workers {workers} must be >= 0")
    params = load_params(anatomy, set_)
    from .datasets import DEFAULT_DATASET_ID, dataset_dir

    if dataset_dir(out, DEFAULT_DATASET_ID).exists():
        fail(f"--out {out}: already holds {DEFAULT_DATASET_ID}; choose a new folder (nothing was changed)")
    out = prepare_out(out)
    from .experts.generate import generate_demos

    _build(params)
    with _progress() as bar:
        task = bar.add_task("expert trials", total=experts * trials)

        def tick(episode) -> None:
            bar.update(task, advance=1, description=f"{episode.metadata['expert']} #{episode.metadata['trial']}: "
                                                    f"{episode.outcome}")

        report = generate_demos(out, n_experts=experts, n_trials=trials, seed=seed, anatomy=params,
                                workers=workers or None, progress=tick)
    _print_cohort(report)
    from ._io import write_json

    if json_path is not None:
        write_json(json_path, report)
    console.print(f"dataset {report['dataset_id']} ({report['n_episodes']} episodes) written under {out}/")


@demos_app.command("stats")
def demos_stats(
    root: Annotated[Path, typer.Argument(help="Folder given to 'demos generate --out'.")],
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the summary here.")] = None,
) -> None:
    """Per-expert and cohort metrics beside the paper's expert figures."""
    from .datasets import DatasetError
    from .experts.generate import demos_report

    try:
        report = demos_report(root)
    except DatasetError as exc:
        fail(str(exc))
    _print_cohort(report)
    if json_path is not None:
        from ._io import write_json

        write_json(json_path, report)


def _print_cohort(report: dict) -> None:
    names = {"max_force_N": "F_max (N)", "execution_time_s": "t_e (s)", "integral_force_Ns": "F_i (N·s)",
             "force_fft": "F_FFT"}
    table = Table("who", "trials", "success", *names.values(), title="Expert cohort: median ± SD")
    paper = report["paper_experts"]
    table.add_row("paper's experts", "25", "100 %",
                  *(f"{paper[k]['median']:.2f} ± {paper[k]['sd']:.2f}" for k in names))
    rows = [("cohort", report["cohort"])] + [(e["expert"], e) for e in report["per_expert"]]
    for who, block in rows:
        table.add_row(who, str(block["n_trials"]), f"{100 * block['success_rate']:.0f} %",
                      *(f"{block[k]['median']:.2f} ± {block[k]['sd']:.2f}" for k in names))
    console.print(table)


# --- agents ---------------------------------------------------------------------------------------------------
def _demos_for(demos: Path | None, params: AnatomyParams):
    """Transitions of ``--demos DIR``, or of the default cohort (generated once into the cache, with progress)."""
    from .datasets import DatasetError, load_demos

    if demos is None:
        from .experts.generate import default_demos, default_demos_root

        root = default_demos_root(params)
        if not root.exists():
            console.print(f"No --demos given: generating the default expert cohort once into {root} …")
            _build(params)
            with _progress() as bar:
                task = bar.add_task("expert trials", total=25)
                root = default_demos(params, progress=lambda ep: bar.update(task, advance=1))
        demos = root
    try:
        return load_demos(demos).transitions(), demos
    except DatasetError as exc:
        fail(str(exc))


def _training_bar() -> Progress:
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                    TextColumn("{task.fields[stats]}"), TimeElapsedColumn(), TimeRemainingColumn(), console=console)


@app.command()
def train(
    out: OutOpt,
    preset: Annotated[str, typer.Option(help="Learning process: paper (the seed paper's) or fast (modern).")] = "fast",
    episodes: Annotated[int | None, typer.Option(help="Training episodes (default: the preset's).")] = None,
    seed: Annotated[int, typer.Option(help="Run seed (weights, exploration, episode starts).")] = 0,
    demos: Annotated[Path | None, typer.Option(help="Demo dataset folder ('demos generate --out'); default: the "
                                                    "synthetic cohort, generated once and cached.")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the run in --out from its checkpoint.")] = False,
    config: Annotated[Path | None, typer.Option(help="TOML file with [sac] and [schedule] tables.")] = None,
    option: Annotated[list[str] | None, typer.Option("--option", help="Override one setting, e.g. --option "
                                                    "schedule.eval_every=10 (repeatable).")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """Train a SAC agent on the cervical passage (pretraining on expert demos, then its own episodes)."""
    import torch

    from .agents import ConfigError, Trainer, TrainingError, config_from_toml, load_checkpoint
    from .agents import preset as get_preset
    from .agents.config import config_from_dict

    torch.set_num_threads(1)
    try:
        if resume:
            from .agents.trainer import CHECKPOINT_FILE

            try:
                cfg = config_from_dict(load_checkpoint(out / CHECKPOINT_FILE)["config"])
            except TrainingError as exc:
                fail(str(exc))
            if episodes is not None:
                cfg = cfg.replace(**{"schedule.episodes": episodes})
        else:
            cfg = config_from_toml(config) if config is not None else get_preset(preset)
            changes = {"schedule.seed": seed, **({"schedule.episodes": episodes} if episodes is not None else {})}
            for item in option or []:
                key, sep, raw = item.partition("=")
                if not sep:
                    raise ConfigError(f"--option {item!r} must look like section.field=value")
                changes[key.strip()] = _parse_value(raw)
            cfg = cfg.replace(**changes)
    except ConfigError as exc:
        fail(str(exc))
    params = load_params(anatomy, set_)
    if not resume and out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; pass --resume to continue that run or choose a new folder")
    transitions, demos_root = _demos_for(demos, params) if cfg.schedule.uses_demos else (None, None)
    _build(params)
    from .envs.cervical_passage import CervicalPassageEnv

    env = CervicalPassageEnv(params)
    s = cfg.schedule
    with _training_bar() as bar:
        pre = bar.add_task("pretraining on demos", total=s.pretrain_updates, stats="")
        task = bar.add_task("episodes", total=s.episodes, stats="")

        def on_episode(r: dict) -> None:
            ev = f"  eval {100 * r['eval/success_rate']:.0f} %" if "eval/success_rate" in r else ""
            bar.update(task, completed=r["episode"], stats=(
                f"return {r['rollout/return']:7.1f}  success(20) {100 * r['rollout/success_rate_20']:3.0f} %  "
                f"Fmax {r['rollout/max_force_N']:.2f} N  {r['rollout/outcome']}{ev}"))

        try:
            trainer = Trainer(cfg, out, env, demos=transitions, resume=resume,
                              on_episode=on_episode, on_pretrain=lambda i, n: bar.update(pre, completed=i))
        except TrainingError as exc:
            bar.stop()
            fail(str(exc))
        bar.update(task, completed=trainer.episode)
        if trainer.pretrained:
            bar.update(pre, completed=s.pretrain_updates)
        result = trainer.run()
    from .agents import read_metrics
    from .report.figures import reward_curve

    reward_curve(read_metrics(out), out / "reward_curve.png", title=f"SAC ({cfg.preset} preset): episode reward")
    if result.stopped_early:
        console.print(f"stopped after {result.episodes} episodes: {s.stop_after_perfect_evals} evaluations in a row "
                      f"succeeded on every start")
    console.print(f"{result.episodes} episodes, {result.env_steps} env steps, {result.updates} updates in "
                  f"{result.elapsed_s / 60:.1f} min; success over the last {min(20, result.episodes)} episodes "
                  f"{100 * result.success_rate_last:.0f} %")
    if demos_root is not None:
        console.print(f"demos: {demos_root}")
    console.print(f"wrote {out}/policy.pt, metrics.jsonl, reward_curve.png, tensorboard/, checkpoint.pt")


def _parse_value(raw: str):
    import tomllib

    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        return raw.strip()


def _load_policy_env(policy: Path, params: AnatomyParams | None):
    from .agents import PolicyError, load_policy
    from .envs.settings import env_from_settings

    try:
        pol = load_policy(policy)
        settings = dict(pol.env_settings)
        if params is not None:
            settings["anatomy"] = params.to_dict()
        env = env_from_settings(settings)
        pol.check_env(env)
    except (PolicyError, AnatomyError, TypeError, ValueError) as exc:
        fail(str(exc))
    return pol, env


def _run_policy(policy: Path, episodes: int, seed: int, anatomy: Path | None, set_: list[str] | None):
    """Load ``policy`` (and its env, or the given anatomy) and run it deterministically with a progress bar."""
    import torch

    from .evaluation import evaluate_policy

    torch.set_num_threads(1)
    if not 1 <= episodes <= 10_000:
        fail(f"--episodes {episodes} must be in [1, 10000]")
    params = load_params(anatomy, set_) if (anatomy is not None or set_) else None
    pol, env = _load_policy_env(policy, params)
    with _progress() as bar:
        task = bar.add_task("episodes", total=episodes)
        return evaluate_policy(pol, env, episodes, seed=seed,
                               progress=lambda i, o: bar.update(task, completed=i, description=o.outcome))


def _print_attempts(title: str, summary: dict) -> None:
    names = {"max_force_N": "F_max (N)", "execution_time_s": "t_e (s)", "integral_force_Ns": "F_i (N·s)",
             "force_fft": "F_FFT"}
    table = Table("episodes", "success", *names.values(), title=title)
    table.add_row(str(summary["n_trials"]), f"{100 * summary['success_rate']:.0f} %",
                  *(f"{summary[k]['median']:.2f} ± {summary[k]['sd']:.2f}" for k in names))
    console.print(table)


@app.command()
def play(
    policy: Annotated[Path, typer.Option(help="A trained policy file (RUN_DIR/policy.pt).")],
    episodes: Annotated[int, typer.Option(help="Episodes to run.")] = 10,
    seed: Annotated[int, typer.Option(help="Evaluation seed (episode starts).")] = 0,
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the summary here.")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """Run a trained policy deterministically; print its success rate and the paper's four metrics."""
    ev = _run_policy(policy, episodes, seed, anatomy, set_)
    summary = ev.summary()
    _print_attempts(f"Policy {policy}: median ± SD over {episodes} episodes", summary)
    if json_path is not None:
        from ._io import write_json

        write_json(json_path, {"policy": str(policy), "seed": seed, **summary,
                               "episodes": ev.episodes_table()})


@app.command()
def evaluate(
    policy: Annotated[Path, typer.Option(help="A trained policy file (RUN_DIR/policy.pt).")],
    out: OutOpt,
    episodes: Annotated[int, typer.Option(help="Evaluation episodes (the paper: 50).")] = 50,
    seed: Annotated[int, typer.Option(help="Evaluation seed (episode starts).")] = 0,
    experts: Annotated[Path | None, typer.Option(help="Expert dataset to compare with ('demos generate --out').")]
    = None,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the summary here.")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """Run a policy deterministically, keep every Trajectory, write per-episode and summary metrics."""
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    expert_metrics = None
    if experts is not None:
        from .datasets import DatasetError, load_demos
        from .metrics import attempt_metrics

        try:
            expert_metrics = [attempt_metrics(t) for t in load_demos(experts).trajectories()]
        except DatasetError as exc:
            fail(str(exc))
    from .evaluation import compare_cohorts

    ev = _run_policy(policy, episodes, seed, anatomy, set_)
    ev.save(out)
    summary = {"policy": str(policy), "seed": seed, **ev.summary()}
    _print_attempts(f"Policy {policy}: median ± SD over {episodes} episodes", summary)
    if expert_metrics is not None:
        summary["comparison"] = compare_cohorts(ev.metrics, expert_metrics)
        c = summary["comparison"]
        console.print(f"better than the expert cohort on {c['wins']} of 4 metrics: "
                      + ", ".join(f"{k} → {v['better']} (p = {v['p_value']:.2g})" for k, v in c["comparison"].items()))
    from ._io import write_json

    write_json(out / "summary.json", summary)
    if json_path is not None:
        write_json(json_path, summary)
    console.print(f"wrote {episodes} trajectories, episodes.json and summary.json to {out}/")


@app.command()
def reproduce(
    out: OutOpt,
    preset: Annotated[str, typer.Option(help="quick (fast agent, ~8 min), paper (the paper's 1000 episodes, "
                                             "hours) or tiny (a smoke test).")] = "quick",
    seed: Annotated[int, typer.Option(help="Training and evaluation seed.")] = 0,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """The whole study: expert cohort, training, evaluation, comparison, figures and report.html."""
    from .reproduce import REPRODUCE_PRESETS, ReproduceError
    from .reproduce import reproduce as run_pipeline

    if preset not in REPRODUCE_PRESETS:
        fail(f"--preset {preset!r}: allowed values are {', '.join(REPRODUCE_PRESETS)}")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    params = load_params(anatomy, set_)
    _build(params)
    console.print(f"[bold]Reproducing the paper[/] ({preset}: {REPRODUCE_PRESETS[preset].description}) into {out}/")
    with _training_bar() as bar:
        def stage(name: str, total: int | None):
            task = bar.add_task(name, total=total, stats="")
            return lambda done, text="": bar.update(task, completed=done, stats=text)

        try:
            results = run_pipeline(out, preset, anatomy=params, seed=seed, stage=stage)
        except ReproduceError as exc:
            bar.stop()
            fail(str(exc))
    names = {"max_force_N": "F_max (N)", "execution_time_s": "t_e (s)", "integral_force_Ns": "F_i (N·s)",
             "force_fft": "F_FFT"}
    table = Table("metric", "agent", "experts", "p", "better", "paper agent", "paper experts",
                  title="Agent vs expert cohort (median ± SD)")
    for k, label in names.items():
        a, e, c = results["agent"][k], results["experts"][k], results["comparison"][k]
        pa, pe = results["paper"]["agent"][k], results["paper"]["experts"][k]
        table.add_row(label, f"{a['median']:.2f} ± {a['sd']:.2f}", f"{e['median']:.2f} ± {e['sd']:.2f}",
                      f"{c['p_value']:.2g}", c["better"], f"{pa['median']:.2f} ± {pa['sd']:.2f}",
                      f"{pe['median']:.2f} ± {pe['sd']:.2f}")
    table.add_row("success", f"{100 * results['agent']['success_rate']:.0f} %",
                  f"{100 * results['experts']['success_rate']:.0f} %", "", "", "98 %", "100 %")
    console.print(table)
    console.print(f"agent better on {results['wins']} of 4 metrics (paper: 3 of 4); total "
                  f"{results['timings']['total_s'] / 60:.1f} min")
    console.print(f"[bold]Report:[/] {out / 'report.html'}  (results.json beside it)")


def _backend_class(backend: str):
    if backend == "fem":
        from .physics.fem_sim import FemTissueSim

        return FemTissueSim
    try:
        from .physics.mujoco_backend import MujocoTissueSim
    except ImportError:
        fail("--backend mujoco needs the optional extra: pip install 'hysteroguide[mujoco]'")
    return MujocoTissueSim


def main() -> None:  # pragma: no cover - console entry point
    app()


if __name__ == "__main__":  # pragma: no cover
    main()


__all__ = ["app", "fail", "load_params"]
