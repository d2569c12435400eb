"""``hysteroguide sweep``: training runs over a grid or a random draw of settings and seeds, on Ray Tune."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Column, Table

from ._common import OutOpt, console, fail, progress_bar


def sweep(
    config: Annotated[Path, typer.Option(help="The sweep file (TOML; see examples/sweeps/).")],
    out: OutOpt,
    address: Annotated[str | None, typer.Option(help="A Ray cluster to run on ('ray start --head' prints it; "
                                                     "'auto' finds a local one). Default: a local instance on "
                                                     "127.0.0.1 with one trial per core.")] = None,
    max_concurrent: Annotated[int | None, typer.Option(help="At most this many trials at once (default: as "
                                                            "many as there are CPUs).")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the interrupted sweep in --out (same file): "
                                                          "only unfinished trials run.")] = False,
    smoke_test: Annotated[bool, typer.Option("--smoke-test", help="Every point at a token budget (first seed, one "
                                                                  "1 s episode): does the file run end to end?")]
    = False,
    summarise_only: Annotated[bool, typer.Option("--summarise-only", help="With --resume: run nothing; rewrite "
                                                                          "the results of the finished trials.")]
    = False,
) -> None:
    """Run a sweep: every point of the sweep file × every seed, each an ordinary training run, on Ray Tune.

    Writes DIR/sweep.json, sweep.csv and sensitivity.png; exits 0 only when every trial finished.
    """
    from ..experiments import INSTALL_HINT, RayUnavailable, ray_available
    from ..experiments.spec import SweepError, load_sweep

    if max_concurrent is not None and max_concurrent < 1:
        fail(f"--max-concurrent {max_concurrent} must be >= 1")
    if summarise_only and not resume:
        fail("--summarise-only needs --resume (the results of a sweep already in --out)")
    try:
        from ..experiments.sweep import SMOKE_TEST_MARKER, check_out

        spec = load_sweep(config)
        spec_text = config.read_text()
        if smoke_test:
            spec = spec.smoke()
            spec_text = SMOKE_TEST_MARKER + spec_text  # a resume must ask for the smoke test again
        check_out(out.resolve(), spec_text, resume)
    except SweepError as exc:
        fail(str(exc))
    if summarise_only:
        from ..experiments.sweep import summarise_sweep

        result = summarise_sweep(spec, spec_text, out)
        _print_points(result.summary)
        console.print(f"{result.n_finished} of {len(result.trials)} trials finished (nothing run); wrote "
                      f"{result.out}/sweep.json, sweep.csv" + (", sensitivity.png" if result.n_finished else ""))
        return
    if not ray_available():
        fail(f"sweeps run on Ray, which is not installed: {INSTALL_HINT}")
    from ..experiments.sweep import run_sweep

    n = len(spec.trials())
    console.print(f"sweep {config}: {n} trials ({len(spec.points())} points × {len(spec.seeds)} seeds), "
                  f"{spec.episodes} episodes each" + (f", at most {spec.minutes:g} min each" if spec.minutes else ""))
    with progress_bar() as bar:
        tasks: dict[str, int] = {}

        def progress(stage: str, done: int, total: int) -> None:
            if stage not in tasks:
                tasks[stage] = bar.add_task(stage, total=total)
            bar.update(tasks[stage], completed=done, total=total)

        try:
            result = run_sweep(spec, spec_text, out, address=address, max_concurrent=max_concurrent, resume=resume,
                               progress=progress)
        except (SweepError, RayUnavailable) as exc:
            bar.stop()
            fail(str(exc))
    _print_points(result.summary)
    console.print(f"{result.n_finished} of {len(result.trials)} trials finished in {result.wall_s / 60:.1f} min; "
                  f"wrote {result.out}/sweep.json, sweep.csv" + (", sensitivity.png" if spec.parameters else ""))
    if not result.complete:
        bad = [t for t in result.trials if t["status"] == "error"]
        for t in bad[:5]:
            console.print(f"[red]{t['id']}[/] failed: {t.get('error', '')}", highlight=False)
        console.print(f"not finished: {len(result.trials) - result.n_finished} trials; continue with "
                      f"'hysteroguide sweep --config {config} --out {out} --resume'")
        raise typer.Exit(1)


def _print_points(summary: dict) -> None:
    metric = summary["metric"]
    labels = point_labels([p["config"] for p in summary["points"]], summary["spec"]["search"])
    table = Table("point", Column("settings", no_wrap=True, min_width=max(map(len, labels), default=8)), "seeds",
                  f"{metric.removeprefix('eval/')} median", "mean [95 % CI]", "F_i (N·s)", "t_e (s)",
                  title=f"Sweep: per point (best by {metric}, {summary['mode']})")
    best = (summary.get("best") or {}).get("point")
    for p, cfg in zip(summary["points"], labels, strict=True):
        m = p["metrics"][metric]
        fi, te = p["metrics"]["eval/integral_force_Ns"], p["metrics"]["eval/execution_time_s"]
        table.add_row(f"{p['point']}{' *' if p['point'] == best else ''}", cfg, f"{p['n_finished']}/{p['n_seeds']}",
                      "-" if m is None else f"{m['median']:.3g}",
                      "-" if m is None else f"{m['mean']:.3g} [{m['ci95_low']:.3g}, {m['ci95_high']:.3g}]",
                      "-" if fi is None else f"{fi['median']:.3g}", "-" if te is None else f"{te['median']:.3g}")
    console.print(table)


def point_labels(configs: list[dict], search: str) -> list[str]:
    """Short names of the points for the table: only what sets a point apart.

    A one-at-a-time sweep's first point is the base, ``base``, and every other point names the one parameter that
    moved; otherwise each point names the parameters that are not the same at every point (all of them where none
    differs; ``-`` for a point without parameters).
    """
    def show(key: str, value: object) -> str:
        name = key.split(".")[-1]
        return f"{name}={value:.4g}" if isinstance(value, float) else f"{name}={value}"

    if search == "one-at-a-time" and configs:
        base = configs[0]
        return ["base"] + [", ".join(show(k, v) for k, v in c.items() if v != base.get(k)) or "base"
                           for c in configs[1:]]
    keys = list(configs[0]) if configs else []
    varying = [k for k in keys if len({repr(c.get(k)) for c in configs}) > 1] or keys
    return [", ".join(show(k, c[k]) for k in varying) or "-" for c in configs]

