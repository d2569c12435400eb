"""``hysteroguide simulate`` (a scripted insertion on one tissue backend) and ``hysteroguide metrics``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ._common import AnatomyOpt, OutOpt, SetOpt, build, console, fail, load_params, prepare_out, progress_bar


def simulate(
    out: OutOpt,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    backend: Annotated[str, typer.Option(help="Tissue backend: fem (ours) or mujoco (reference).")] = "fem",
    speed_mm_s: Annotated[float, typer.Option(help="Insertion speed along the centreline (mm/s).")] = 4.0,
    tissue: Annotated[str | None, typer.Option(help="FEM tissue model: viscoelastic (Prony series, the default) "
                                                    "or elastic (the model before issue 12). The MuJoCo "
                                                    "reference backend is elastic only.")] = None,
    tissue_set: Annotated[str, typer.Option(help="Prony set of the viscoelastic tissue: low, central or "
                                                 "high.")] = "central",
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the summary JSON here.")] = None,
) -> None:
    """Scripted insertion along the centreline (pivoting at the external os) until the tip is in the cavity."""
    from ..physics.tissue import PRONY_SETS, TISSUE_MODELS, TissueModel

    if backend not in ("fem", "mujoco"):
        fail(f"--backend {backend!r}: allowed values are fem, mujoco")
    if tissue is None:
        tissue = "viscoelastic" if backend == "fem" else "elastic"
    if tissue not in TISSUE_MODELS:
        fail(f"--tissue {tissue!r}: allowed values are {', '.join(TISSUE_MODELS)}")
    if tissue_set not in PRONY_SETS:
        fail(f"--tissue-set {tissue_set!r}: allowed values are {', '.join(PRONY_SETS)}")
    if backend == "mujoco" and tissue != "elastic":
        fail("--tissue viscoelastic needs --backend fem (the MuJoCo reference backend is elastic)")
    if not 0.5 <= speed_mm_s <= 50.0:
        fail(f"--speed-mm-s {speed_mm_s:g} must be in [0.5, 50] mm/s")
    params = load_params(anatomy, set_)
    if json_path is not None and json_path.exists() and json_path.is_dir():
        fail(f"--json {json_path}: is a folder, expected a file path")
    sim_cls = _backend_class(backend)
    out = prepare_out(out)
    anat = build(params)
    from .._io import savez, write_json
    from ..physics import run_insertion
    from ..report.figures import insertion_figure

    with console.status(f"Setting up the {backend} backend…"):
        sim = sim_cls(anat, tissue=TissueModel.named(tissue, tissue_set)) if backend == "fem" else sim_cls(anat)
    with progress_bar() as bar:
        task = bar.add_task("physics steps", total=None)

        def tick(done: int, total: int) -> None:
            if done % 10 == 0 or done == total:
                bar.update(task, completed=done, total=total)

        record = run_insertion(sim, speed_m_s=speed_mm_s * 1e-3, progress=tick)
    summary = {**record.summary(anat, backend), "tissue": tissue,
               **({"tissue_set": tissue_set} if tissue == "viscoelastic" else {})}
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


def _backend_class(backend: str):
    if backend == "fem":
        from ..physics.fem_sim import FemTissueSim

        return FemTissueSim
    try:
        from ..physics.mujoco_backend import MujocoTissueSim
    except ImportError:
        fail("--backend mujoco needs the optional extra: pip install 'hysteroguide[mujoco]'")
    return MujocoTissueSim


def metrics(
    trajectories: Annotated[list[Path], typer.Argument(help="Trajectory .npz files (one per attempt).")],
    json_path: Annotated[Path | None, typer.Option("--json", help="Write per-attempt and cohort metrics here.")]
    = None,
) -> None:
    """Per-attempt metrics (F_max, F_i, F_FFT, t_e, success, path, smoothness, idle) and the cohort summary."""
    from ..metrics import METRIC_NAMES, attempt_metrics, cohort_summary
    from ..trajectory import Trajectory, TrajectoryError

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
        from .._io import write_json

        write_json(json_path, {
            "attempts": [{"file": str(p), **m.as_dict()} for p, m in rows],
            "cohort": {k: v.as_dict() for k, v in summary.items()},
        })
        console.print(f"wrote {json_path}")
