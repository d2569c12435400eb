"""``hysteroguide assess``: assess recorded attempts against the expert cohort (the trainee's report)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ._common import OutOpt, console, fail, load_cohort


def assess_cmd(
    trajectories: Annotated[list[Path], typer.Argument(help="Trajectory files (.npz) of the attempts to assess.")],
    out: OutOpt,
    experts: Annotated[Path | None, typer.Option(help="Expert dataset ('demos generate --out'); default: the "
                                                      "cached default cohort.")] = None,
    json_path: Annotated[Path | None, typer.Option("--json", help="Also write the (first) assessment here.")]
    = None,
) -> None:
    """Assess attempts against the expert cohort: assessment.json and a self-contained assessment.html."""
    from ..instructor import CohortError, assess
    from ..trajectory import Trajectory, TrajectoryError

    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; choose a new folder (nothing was changed)")
    experts, cohort = load_cohort(experts)
    loaded = []
    for path in trajectories:
        try:
            loaded.append((path, Trajectory.load(path)))
        except TrajectoryError as exc:
            fail(str(exc))
    results = []
    for path, traj in loaded:  # everything is checked before anything is written
        try:
            results.append((path, assess(traj, cohort).to_dict()))
        except (CohortError, ValueError) as exc:
            fail(f"{path}: {exc}")
    from .._io import write_json
    from ..report.assessment import write_assessment_page

    for path, a in results:
        folder = out if len(results) == 1 else out / path.stem
        write_json(folder / "assessment.json", a)
        write_assessment_page(a, folder, title=f"Assessment of {path.name}")
        table = Table("metric", "value", "percentile", "band", title=f"{path.name}: {a['outcome']}")
        for name, m in a["metrics"].items():
            table.add_row(name, f"{m['value']:.4g}", f"{m['percentile']:.0f}", m["band"])
        console.print(table)
        for tip in a["tips"]:
            console.print(f"tip: {tip}")
        console.print(f"wrote {folder}/assessment.json and assessment.html")
    if json_path is not None:
        write_json(json_path, results[0][1])
