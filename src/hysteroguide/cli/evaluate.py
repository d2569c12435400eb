"""``hysteroguide play`` and ``hysteroguide evaluate``: run a trained policy deterministically and report on it."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ..anatomy import AnatomyError, AnatomyParams
from ._common import (
    AddressOpt,
    AnatomyOpt,
    EpisodeWorkersOpt,
    OutOpt,
    SetOpt,
    check_address,
    console,
    fail,
    load_params,
    progress_bar,
    read_bank_split,
    rollouts,
)


def play(
    policy: Annotated[Path, typer.Option(help="A trained policy file (RUN_DIR/policy.pt).")],
    episodes: Annotated[int, typer.Option(help="Episodes to run.")] = 10,
    seed: Annotated[int, typer.Option(help="Evaluation seed (episode starts).")] = 0,
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the summary here.")] = None,
    video: Annotated[Path | None, typer.Option(help="Write the first episode's endoscope view beside its force "
                                                    "trace here (.gif, or .mp4 with ffmpeg).")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    workers: EpisodeWorkersOpt = 0,
    address: AddressOpt = None,
) -> None:
    """Run a trained policy deterministically; print its success rate and the paper's four metrics."""
    recorders = []
    if video is not None and (workers > 1 or address is not None):
        fail("--video records the first episode in this process: leave out --workers and --address")
    if video is not None:
        from ..envs.frames import EndoscopeRecorder
        from ..report.video import video_path_problem

        problem = video_path_problem(video)
        if problem is not None:
            fail(problem)

        def record_first_episode(env):
            _check_camera(env)
            recorders.append(EndoscopeRecorder(env, episodes=1))
            return recorders[-1]

    ev = _run_policy(policy, episodes, seed, anatomy, set_, wrap=record_first_episode if video else None,
                     workers=workers, address=address)
    if video is not None:
        from ..report.video import write_endoscope_video

        rec = recorders[0]
        write_endoscope_video(video, rec.frames, rec.times_s, ev.outcomes[0].trajectory)
        console.print(f"wrote the first episode's endoscope view ({len(rec.frames)} frames) to {video}")
    summary = ev.summary()
    _print_attempts(f"Policy {policy}: median ± SD over {episodes} episodes", summary)
    if json_path is not None:
        from .._io import write_json

        write_json(json_path, {"policy": str(policy), "seed": seed, **summary,
                               "episodes": ev.episodes_table()})


def evaluate(
    policy: Annotated[Path, typer.Option(help="A trained policy file (RUN_DIR/policy.pt).")],
    out: OutOpt,
    episodes: Annotated[int, typer.Option("--episodes", "--episodes-per-anatomy",
                                          help="Evaluation episodes (the paper: 50); with --anatomies, the starts "
                                               "on each anatomy.")] = 50,
    seed: Annotated[int, typer.Option(help="Evaluation seed (episode starts).")] = 0,
    experts: Annotated[Path | None, typer.Option(help="Expert dataset to compare with ('demos generate --out').")]
    = None,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the summary here.")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    workers: EpisodeWorkersOpt = 0,
    address: AddressOpt = None,
    split: Annotated[str | None, typer.Option("--anatomies", "--split",
                                              help="Evaluate on every anatomy of a built bank split (train, "
                                                   "validation or test), --episodes-per-anatomy starts each; per "
                                                   "stratum, into results.json. --set names the bank's mesh fields, "
                                                   "as when it was built.")]
    = None,
    bank_size: Annotated[int | None, typer.Option(hidden=True, help="The split's size when built with --size.")]
    = None,
) -> None:
    """Run a policy deterministically, keep every Trajectory, write per-episode and summary metrics."""
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    check_address(address)
    if split is not None:
        if anatomy is not None:
            fail("--anatomies evaluates on the bank's anatomies: it takes no --anatomy")
        return _evaluate_split(policy, out, split, episodes, seed, set_, bank_size, workers, address, json_path,
                               experts)
    expert_metrics = None
    if experts is not None:
        from ..datasets import DatasetError, load_demos
        from ..metrics import attempt_metrics

        try:
            expert_metrics = [attempt_metrics(t) for t in load_demos(experts).trajectories()]
        except DatasetError as exc:
            fail(str(exc))
    from ..evaluation import compare_cohorts

    ev = _run_policy(policy, episodes, seed, anatomy, set_, workers=workers, address=address)
    ev.save(out)
    from ..provenance import environment

    summary = {"policy": str(policy), "seed": seed, **ev.summary(), "environment": environment()}
    _print_attempts(f"Policy {policy}: median ± SD over {episodes} episodes", summary)
    if expert_metrics is not None:
        summary["comparison"] = compare_cohorts(ev.metrics, expert_metrics)
        c = summary["comparison"]
        console.print(f"better than the expert cohort on {c['wins']} of 4 metrics: "
                      + ", ".join(f"{k} → {v['better']} (p = {v['p_value']:.2g})" for k, v in c["comparison"].items()))
    from .._io import write_json

    write_json(out / "summary.json", summary)
    if json_path is not None:
        write_json(json_path, summary)
    console.print(f"wrote {episodes} trajectories, episodes.json and summary.json to {out}/")


def _evaluate_split(policy: Path, out: Path, split: str, episodes: int, seed: int, set_: list[str] | None,
                    bank_size: int | None, workers: int, address: str | None, json_path: Path | None,
                    experts: Path | None) -> None:
    """``evaluate --split``: every anatomy of the split, ``episodes`` starts each; summary.json per stratum (and,
    with ``--experts`` = a ``demos generate --split`` folder, the comparison per stratum)."""
    import torch

    from .._io import write_json
    from ..evaluation.bank import bank_results, evaluate_on_bank
    from ..experts.bank_cohort import is_bank_cohort
    from ..provenance import environment

    torch.set_num_threads(1)
    if not 1 <= episodes <= 10_000:
        fail(f"--episodes {episodes} must be in [1, 10000]")
    spec, built = read_bank_split("--anatomies", split, set_, bank_size)
    if experts is not None and not is_bank_cohort(experts):
        fail(f"--experts {experts}: no bank_cohort.json (with --anatomies, a 'demos generate --split {split} "
             f"--out DIR' folder)")
    pol, _ = _load_policy_env(policy, None)
    with rollouts(address, workers) as mapper, progress_bar() as bar:
        task = bar.add_task(f"{split} anatomies × {episodes} starts", total=episodes * len(built.entries))
        summary, evaluations = evaluate_on_bank(pol, dict(pol.env_settings), built.entries, episodes, seed=seed,
                                                progress=lambda d, t: bar.update(task, completed=d), mapper=mapper)
    comparison = None
    if experts is not None:
        from ..datasets import DatasetError
        from ..evaluation.bank import compare_on_bank

        try:
            comparison = compare_on_bank(built.entries, evaluations, experts)
        except (ValueError, DatasetError) as exc:
            fail(f"--experts {experts}: {exc}")
    for entry, ev in zip(built.entries, evaluations, strict=True):
        ev.save(out / f"anatomy_{entry.index:03d}")
    summary = {"policy": str(policy), "split": split, "bank": spec.tag, **summary, "environment": environment()}
    if comparison is not None:
        summary["comparison"] = comparison
        for name, c in comparison["per_stratum"].items():
            console.print(f"{name}: better than the experts on {c['wins']} of 4 metrics ("
                          + ", ".join(f"{k} → {v['better']}" for k, v in c["comparison"].items()) + ")")
        if comparison["left_out_impassable"]:
            console.print(f"left out (impassable for the experts): {comparison['left_out_impassable']}")
    write_json(out / "summary.json", summary)
    write_json(out / "results.json", {"policy": str(policy), "split": split, "bank": spec.tag,
                                      **bank_results(summary, comparison), "environment": summary["environment"]})
    if json_path is not None:
        write_json(json_path, summary)
    table = Table("stratum", "anatomies", "success", "F_max (N)", "t_e (s)", "F_i (N·s)", "F_FFT",
                  title=f"Policy {policy} on the {split} split, {episodes} starts each: median ± SD")
    for name, block in [*summary["per_stratum"].items(), ("all", {**summary["overall"],
                                                                   "n_anatomies": summary["n_anatomies"]})]:
        table.add_row(name, str(block["n_anatomies"]), f"{100 * block['success_rate']:.0f} %",
                      *(f"{block[k]['median']:.2f} ± {block[k]['sd']:.2f}" for k in
                        ("max_force_N", "execution_time_s", "integral_force_Ns", "force_fft")))
    console.print(table)
    console.print(f"wrote results.json (per stratum), summary.json (and per anatomy) and anatomy_NNN/ to {out}/")


def _load_policy_env(policy: Path, params: AnatomyParams | None):
    from ..agents import PolicyError, load_policy
    from ..envs.settings import env_from_settings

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


def _check_camera(env) -> None:
    """A one-line error (exit 2) before any episode runs when the endoscope camera cannot work here."""
    from ..render import RenderUnavailable

    try:
        env.unwrapped.endoscope_frame()
    except RenderUnavailable as exc:
        fail(f"--video: {exc}")


def _run_policy(policy: Path, episodes: int, seed: int, anatomy: Path | None, set_: list[str] | None, *,
                wrap=None, workers: int = 0, address: str | None = None):
    """Load ``policy`` (and its env, or the given anatomy) and run it deterministically with a progress bar;
    ``wrap(env)`` may wrap the env first (serial runs only). ``workers``/``address``: see ``--workers``."""
    import dataclasses

    import torch

    from ..evaluation import evaluate_policy

    torch.set_num_threads(1)
    if not 1 <= episodes <= 10_000:
        fail(f"--episodes {episodes} must be in [1, 10000]")
    if workers < 0:
        fail(f"--workers {workers} must be >= 0")
    check_address(address)
    params = load_params(anatomy, set_) if (anatomy is not None or set_) else None
    pol, env = _load_policy_env(policy, params)
    if wrap is not None:
        env = wrap(env)
    with rollouts(address, workers) as mapper, progress_bar() as bar:
        if mapper is not None:
            pol = dataclasses.replace(pol, critic=None)  # the actor is all an episode needs: less to ship per task
        task = bar.add_task("episodes", total=episodes)
        return evaluate_policy(pol, env, episodes, seed=seed, mapper=mapper,
                               progress=lambda i, o: bar.update(task, completed=i, description=o.outcome))


def _print_attempts(title: str, summary: dict) -> None:
    names = {"max_force_N": "F_max (N)", "execution_time_s": "t_e (s)", "integral_force_Ns": "F_i (N·s)",
             "force_fft": "F_FFT"}
    table = Table("episodes", "success", *names.values(), title=title)
    table.add_row(str(summary["n_trials"]), f"{100 * summary['success_rate']:.0f} %",
                  *(f"{summary[k]['median']:.2f} ± {summary[k]['sd']:.2f}" for k in names))
    console.print(table)
