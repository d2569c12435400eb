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
    read_bank_split,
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
    split: Annotated[str | None, typer.Option(help="Run the cohort on every anatomy of a built bank split (a "
                                                   "dataset per anatomy, DIR/anatomy_NNN, and DIR/bank_cohort.json "
                                                   "with the experts' success per stratum). --set names the bank's "
                                                   "mesh fields, as when it was built.")] = None,
    bank_size: Annotated[int | None, typer.Option(hidden=True, help="The split's size when built with --size.")]
    = None,
) -> None:
    """Run the synthetic expert cohort and write a Minari dataset plus every trial's Trajectory."""
    if not 1 <= experts <= 5:
        fail(f"--experts {experts} must be in [1, 5]")
    if not 1 <= trials <= 100:
        fail(f"--trials {trials} must be in [1, 100]")
    if workers < 0:
        fail(f"--workers {workers} must be >= 0")
    check_address(address)
    if split is not None:
        if anatomy is not None:
            fail("--split runs on the bank's anatomies: it takes no --anatomy")
        return _generate_on_split(out, split, experts, trials, seed, set_, bank_size, workers, address, json_path)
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


def _generate_on_split(out: Path, split: str, experts: int, trials: int, seed: int, set_: list[str] | None,
                       bank_size: int | None, workers: int, address: str | None, json_path: Path | None) -> None:
    from .._io import write_json
    from ..experts.bank_cohort import REPORT_FILE, run_bank_cohort, write_bank_cohort

    spec, built = read_bank_split("--split", split, set_, bank_size)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    anatomies = [e.params for e in built.entries]
    labels = [{"index": e.index, "stratum": e.difficulty.stratum, "score": e.difficulty.score,
               "retroflexed": e.difficulty.retroflexed, "stenotic": e.difficulty.stenotic,
               "flexion_angle_deg": e.params.flexion_angle_deg} for e in built.entries]
    with rollouts(address, workers) if address is not None else nullcontext() as mapper, progress_bar() as bar:
        task = bar.add_task("expert trials", total=len(anatomies) * experts * trials)
        episodes = run_bank_cohort(anatomies, experts, trials, seed, workers=workers or None, mapper=mapper,
                                   progress=lambda a, ep: bar.update(task, advance=1, description=(
                                       f"anatomy {built.entries[a].index} {ep.metadata['expert']}: {ep.outcome}")))
    out = prepare_out(out)
    report = {"split": split, "bank": spec.tag, "experts": experts, "trials": trials, "seed": seed,
              **write_bank_cohort(out, labels, anatomies, episodes)}
    write_json(out / REPORT_FILE, report)
    if json_path is not None:
        write_json(json_path, report)
    table = Table("stratum", "anatomies", "expert success", "impassable", title=f"Expert cohort on the {split} split")
    for name, block in report["per_stratum"].items():
        table.add_row(name, str(block["n_anatomies"]), f"{100 * block['success_rate']:.0f} %",
                      str(block["impassable"]))
    console.print(table)
    console.print(f"impassable (no expert trial reached the cavity): {report['impassable'] or 'none'}; wrote "
                  f"{len(anatomies)} datasets and bank_cohort.json to {out}/")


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
