"""``hysteroguide anatomy``: mesh one anatomy and write its models and a preview."""

from __future__ import annotations

from rich.table import Table

from ._common import AnatomyOpt, OutOpt, SetOpt, build, console, load_params, prepare_out


def anatomy_cmd(out: OutOpt, anatomy: AnatomyOpt = None, set_: SetOpt = None) -> None:
    """Mesh an anatomy and write its three models (.vtu/.msh/.stl), anatomy.json and preview.png."""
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
