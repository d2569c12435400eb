"""``hysteroguide anatomy``: mesh one anatomy and write its models and a preview; ``anatomy bank``: the bank.

``anatomy`` is a command group that runs the single-anatomy command when no subcommand is given, so
``hysteroguide anatomy --out DIR [--anatomy FILE] [--set ...]`` works as it always did.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from ._common import AnatomyOpt, SetOpt, build, console, fail, load_params, prepare_out, progress_bar

anatomy_app = typer.Typer(
    invoke_without_command=True,
    help="Mesh an anatomy and write its three models (.vtu/.msh/.stl), anatomy.json and preview.png "
         "('hysteroguide anatomy --out DIR'); 'hysteroguide anatomy bank' builds a split of the anatomy bank.",
)


@anatomy_app.callback()
def anatomy_cmd(
    ctx: typer.Context,
    out: Annotated[Path | None, typer.Option("--out", help="Output folder (created if missing).")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
) -> None:
    """Mesh an anatomy and write its three models (.vtu/.msh/.stl), anatomy.json and preview.png."""
    if ctx.invoked_subcommand is not None:
        if out is not None or anatomy is not None or set_:
            fail(f"options before '{ctx.invoked_subcommand}' belong to 'hysteroguide anatomy': put them after "
                 f"'{ctx.invoked_subcommand}'")
        return
    if out is None:
        fail("missing option --out DIR (or a subcommand: 'hysteroguide anatomy bank --help')")
    params = load_params(anatomy, set_)
    out = prepare_out(out)
    anat = build(params)
    from ..anatomy.io import write_anatomy
    from ..report.figures import anatomy_preview

    files = write_anatomy(anat, out)
    files.append(anatomy_preview(anat, out / "preview.png"))
    table = Table("model", "size", title="Anatomy")
    table.add_row("mechanical (tetrahedra)", str(anat.n_tetrahedra))
    table.add_row("collision (lumen triangles)", str(anat.n_collision_triangles))
    table.add_row("visual (faces)", str(anat.n_visual_faces))
    table.add_row("anchored nodes", str(int(anat.anchored.sum())))
    console.print(table)
    console.print(f"wrote {len(files)} files to {out}/")


@anatomy_app.command("bank")
def bank_cmd(
    split: Annotated[str, typer.Option("--split", help="train, validation or test (the frozen, stratified one).")],
    out: Annotated[Path, typer.Option("--out", help="Output folder for bank.json and contact_sheet.png.")],
    workers: Annotated[int, typer.Option(help="Meshing processes (0: min(2, CPUs); 1: in this process).")] = 0,
    mesh_timeout: Annotated[float, typer.Option(
        help="Seconds after which a mesh counts as failed and is replaced (gmsh can hang); needs --workers >= 2.",
    )] = 120.0,
    size: Annotated[int | None, typer.Option(hidden=True, help="Override the split's size (tests).")] = None,
    set_: Annotated[list[str] | None, typer.Option(
        "--set", help="Override a field the bank does not draw, e.g. --set target_tetrahedra=500 (repeatable).",
    )] = None,
) -> None:
    """Mesh one split of the anatomy bank into the cache; write DIR/bank.json and DIR/contact_sheet.png.

    bank.json holds every anatomy's parameters, difficulty, stratum and flags, and the failed meshes replaced.
    """
    from ..anatomy.bank import DEFAULT_BANK, SPLITS, BankError, BankSpec, build_split
    from ..anatomy.distribution import DRAWN_FIELDS

    if split not in SPLITS:
        fail(f"--split {split!r}: choose one of {', '.join(SPLITS)}")
    if workers < 0:
        fail(f"--workers {workers}: must be >= 0")
    if not mesh_timeout > 0:
        fail(f"--mesh-timeout {mesh_timeout:g}: must be > 0 seconds")
    if size is not None and size < 1:
        fail(f"--size {size}: must be >= 1")
    drawn = sorted({item.partition("=")[0].strip() for item in set_ or []} & DRAWN_FIELDS)
    if drawn:
        fail(f"--set {', '.join(drawn)}: drawn by the bank's distribution; only the other fields can be set")
    base = load_params(None, set_)
    if out.exists() and not out.is_dir():
        fail(f"--out {out}: exists and is not a folder")
    spec = BankSpec(base=base) if set_ else DEFAULT_BANK
    if size is not None:
        spec = spec.with_size(split, size)

    with progress_bar() as bar:
        task = bar.add_task(f"Meshing the {split} split", total=spec.size(split))

        def progress(done: int, total: int, message: str | None) -> None:
            if message:
                bar.console.print(f"[yellow]{message}[/]", highlight=False)
            bar.update(task, completed=done, total=total)

        try:
            result = build_split(split, spec, workers=workers or None, progress=progress, mesh_timeout_s=mesh_timeout)
        except BankError as exc:
            fail(str(exc))

    from .._io import write_json
    from ..anatomy import build_anatomy
    from ..report.contact_sheet import contact_sheet

    out = prepare_out(out)
    record = result.to_dict()
    write_json(out / "bank.json", record)
    entries = result.entries
    with console.status("Drawing the contact sheet…"):
        anatomies = [build_anatomy(e.params) for e in entries]
        titles = [f"#{e.index} {e.difficulty.stratum} {e.params.flexion_angle_deg:.0f}°"
                  + (" R" if e.difficulty.retroflexed else "") + (" S" if e.difficulty.stenotic else "")
                  for e in entries]
        contact_sheet(anatomies, titles, out / "contact_sheet.png", strata=[e.difficulty.stratum for e in entries],
                      heading=f"{spec.name} v{spec.version} — {split} split ({len(entries)} anatomies; "
                              "title: index, stratum, uterocervical angle; R retroflexed, S stenotic)")
    table = Table("stratum", "anatomies", title=f"Anatomy bank {spec.tag}, {split} split")
    for stratum, count in result.strata().items():
        table.add_row(stratum, str(count))
    console.print(table)
    flags = result.flags()
    console.print(f"retroflexed {flags['retroflexed']}, stenotic {flags['stenotic']}, both "
                  f"{flags['retroflexed_and_stenotic']}, retroverted {flags['retroverted']}; "
                  f"{len(result.replaced)} failed mesh(es) replaced; meshing {result.meshing['wall_s']:.1f} s on "
                  f"{result.meshing['workers']} worker(s) ({result.meshing['already_cached']} already cached)")
    console.print(f"wrote {out / 'bank.json'} and {out / 'contact_sheet.png'}")
