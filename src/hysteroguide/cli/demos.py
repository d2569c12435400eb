"""``hysteroguide demos``: the expert demonstration datasets (generate the synthetic cohort, summarise one)."""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ._common import (
    AddressOpt,
    AnatomyOpt,
    OutOpt,
    SetOpt,
    build,
    check_address,
    console,
    fail,
    load_params,
    prepare_out,
    progress_bar,
    rollouts,
)

demos_app = typer.Typer(no_args_is_help=True, help="Expert demonstration datasets (the synthetic cohort).")


@demos_app.command("generate")
def demos_generate(
    out: OutOpt,
    experts: Annotated[int, typer.Option(help="How many of the five experts (1-5).")] = 5,
    trials: Annotated[int, typer.Option(help="Trials per expert.")] = 5,
    seed: Annotated[int, typer.Option(help="Cohort seed (trial-to-trial variability).")] = 0,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    workers: Annotated[int, typer.Option(help="Worker processes (0: one per core, at most 2); with --address at "
                                              "most this many Ray tasks at once (0: one per CPU of the instance)."
                                         )] = 0,
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the cohort summary here.")] = None,
    address: AddressOpt = None,
) -> None:
    """Run the synthetic expert cohort and write a Minari dataset plus every trial's Trajectory."""
    if not 1 <= experts <= 5:
        fail(f"--experts {experts} must be in [1, 5]")
    if not 1 <= trials <= 100:
        fail(f"--trials {trials} must be in [1, 100]")
    if workers < 0:
        fail(f"--workers {workers} must be >= 0")
    check_address(address)
    params = load_params(anatomy, set_)
    from ..datasets import DEFAULT_DATASET_ID, dataset_dir

    if dataset_dir(out, DEFAULT_DATASET_ID).exists():
        fail(f"--out {out}: already holds {DEFAULT_DATASET_ID}; choose a new folder (nothing was changed)")
    out = prepare_out(out)
    from ..experts.generate import generate_demos

    build(params)
    # without --address the cohort keeps its own process pool (--workers); with it the trials are Ray tasks
    with rollouts(address, workers) if address is not None else nullcontext() as mapper, progress_bar() as bar:
        task = bar.add_task("expert trials", total=experts * trials)

        def tick(episode) -> None:
            bar.update(task, advance=1, description=f"{episode.metadata['expert']} #{episode.metadata['trial']}: "
                                                    f"{episode.outcome}")

        report = generate_demos(out, n_experts=experts, n_trials=trials, seed=seed, anatomy=params,
                                workers=workers or None, progress=tick, mapper=mapper)
    _print_cohort(report)
    from .._io import write_json

    if json_path is not None:
        write_json(json_path, report)
    console.print(f"dataset {report['dataset_id']} ({report['n_episodes']} episodes) written under {out}/")


@demos_app.command("stats")
def demos_stats(
    root: Annotated[Path, typer.Argument(help="Folder given to 'demos generate --out'.")],
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the summary here.")] = None,
) -> None:
    """Per-expert and cohort metrics beside the paper's expert figures."""
    from ..datasets import DatasetError
    from ..experts.generate import demos_report

    try:
        report = demos_report(root)
    except DatasetError as exc:
        fail(str(exc))
    _print_cohort(report)
    if json_path is not None:
        from .._io import write_json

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
