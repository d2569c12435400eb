"""``hysteroguide reproduce``: the whole study in one command (cohort, training, evaluation, report)."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.table import Table

from ._common import AnatomyOpt, OutOpt, SetOpt, build, console, fail, load_params, training_bar


def reproduce(
    out: OutOpt,
    preset: Annotated[str, typer.Option(help="quick (fast agent, 35-90 min), paper (the paper's 1000 episodes, "
                                             "hours) or tiny (a smoke test).")] = "quick",
    seed: Annotated[int, typer.Option(help="Training and evaluation seed.")] = 0,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """The whole study: expert cohort, training, evaluation, comparison, figures and report.html."""
    from ..reproduce import REPRODUCE_PRESETS, ReproduceError
    from ..reproduce import reproduce as run_pipeline

    if preset not in REPRODUCE_PRESETS:
        fail(f"--preset {preset!r}: allowed values are {', '.join(REPRODUCE_PRESETS)}")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    params = load_params(anatomy, set_)
    build(params)
    console.print(f"[bold]Reproducing the paper[/] ({preset}: {REPRODUCE_PRESETS[preset].description}) into {out}/")
    with training_bar() as bar:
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
