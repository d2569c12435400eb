"""Anatomy parameters, the three meshes, their binding, checkpoints, and the `hysteroguide anatomy` command."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hysteroguide.anatomy import AnatomyError, AnatomyParams, build_anatomy
from hysteroguide.cli import app


@pytest.mark.parametrize(
    ("change", "field", "allowed"),
    [
        ({"canal_length_mm": -3.0}, "canal_length_mm=-3", "[10, 60]"),
        ({"flexion_angle_deg": 300.0}, "flexion_angle_deg=300", "[90, 210]"),
        ({"version_deg": -80.0}, "version_deg=-80", "[-45, 45]"),
        ({"poisson_ratio": 0.5}, "poisson_ratio=0.5", "[0, 0.49]"),
    ],
)
def test_out_of_range_names_field_and_range(change, field, allowed):
    with pytest.raises(AnatomyError) as exc:
        AnatomyParams(**change)
    assert field in str(exc.value) and allowed in str(exc.value)


def test_lumen_larger_than_wall_is_refused():
    with pytest.raises(AnatomyError, match=r"lumen diameter 11 mm must be in \(0, 9\] mm"):
        AnatomyParams(cervix_outer_diameter_mm=15.0, external_os_diameter_mm=11.0, mid_canal_diameter_mm=11.0)


def test_internal_os_must_be_narrowest():
    with pytest.raises(AnatomyError, match="internal_os_diameter_mm=6 must be the narrowest"):
        AnatomyParams(internal_os_diameter_mm=6.0)


def test_non_number_and_unknown_field(tmp_path):
    with pytest.raises(AnatomyError, match="canal_length_mm='long' must be a number"):
        AnatomyParams(canal_length_mm="long")
    f = tmp_path / "a.toml"
    f.write_text("[anatomy]\ncanal_lenght_mm = 30\n")
    with pytest.raises(AnatomyError, match="unknown field"):
        AnatomyParams.from_toml(f)


def test_toml_round_trip_with_comments(tmp_path):
    p = AnatomyParams(flexion_angle_deg=150.0, target_tetrahedra=800)
    f = tmp_path / "a.toml"
    f.write_text(p.to_toml())
    assert AnatomyParams.from_toml(f) == p


def test_rayleigh_beta_from_loss_tangent():
    assert AnatomyParams(loss_tangent=0.4, damping_reference_hz=1.0).rayleigh_stiffness_s == pytest.approx(
        0.4 / (2 * np.pi))


def test_default_meshes_hit_the_paper_sizes(default_anatomy):
    a = default_anatomy
    assert abs(a.n_tetrahedra - 2873) / 2873 < 0.10  # paper: 2873 tetrahedra
    assert abs(a.n_collision_triangles - 3000) / 3000 < 0.10  # paper: 3000 triangles
    assert abs(a.n_visual_faces - 28910) / 28910 < 0.10  # paper: 28910 faces
    x = a.nodes[a.tets]
    vol = np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0]) / 6
    assert vol.min() > 0  # positively oriented, no degenerate element


def test_collision_surface_covers_the_canal_evenly(default_anatomy):
    """Regression: a seam curve meshed at the coarse outer size once left half the canal without vertices."""
    a = default_anatomy
    v, t = a.collision.vertices, a.collision.triangles
    c = v[t].mean(1)
    s, _ = a.geometry.project(c)
    canal = (s > 2e-3) & (s < a.geometry.canal_length_m - 3e-3)
    edge = np.linalg.norm(v[t[:, [1, 2, 0]]] - v[t], axis=2).max(1)
    assert edge[canal].max() < 2.5e-3
    side = (c - a.geometry.point(s))[:, 1]  # left/right of the (tortuous) centreline
    up, down = canal & (side > 0), canal & (side < 0)
    assert abs(up.sum() - down.sum()) < 0.2 * canal.sum()


def test_lumen_surface_matches_the_analytic_radius(default_anatomy):
    a = default_anatomy
    g = a.geometry
    v = a.collision.vertices
    s, d = g.project(v, n=3000)
    canal = (s > 1e-3) & (s < g.canal_length_m - 2e-3) & (g.cavity_level(v) > 1.0)
    assert canal.sum() > 100
    np.testing.assert_allclose(d[canal], g.lumen_radius(s[canal]), atol=0.08e-3)


def test_barycentric_binding_reproduces_the_surfaces(default_anatomy):
    a = default_anatomy
    for surf in (a.collision, a.visual):
        mapped = np.einsum("km,kmr->kr", surf.weights, a.nodes[a.tets[surf.tet_index]])
        np.testing.assert_allclose(mapped, surf.vertices, atol=1e-12)
        np.testing.assert_allclose(surf.weights.sum(1), 1.0, atol=1e-12)
    assert a.collision.weights.min() > -0.25  # near the tets, not wild extrapolation


def test_tissue_regions(default_anatomy):
    a = default_anatomy
    p = a.params
    cen = a.nodes[a.tets].mean(1)
    s, _ = a.geometry.project(cen)
    L = a.geometry.canal_length_m
    e = a.young_modulus_pa
    near_ext, near_int, corpus = s < 0.2 * L, (s > 0.85 * L) & (s < L), s > L + 8e-3
    assert e[near_int].mean() > e[near_ext].mean()  # internal os stiffer than external os
    assert e[corpus].mean() == pytest.approx(p.myometrium_young_kpa * 1e3)
    assert e.max() <= p.internal_os_young_kpa * 1e3 + 1e-9


def test_checkpoints_inside_canal_last_in_cavity(default_anatomy):
    a = default_anatomy
    g = a.geometry
    cps = a.checkpoints
    assert len(cps) == a.params.n_checkpoints
    assert np.all(np.diff(a.checkpoint_arclength_m) > 0)
    s, d = g.project(cps, n=4000)
    assert np.all(d < 0.05e-3)  # on the centreline
    assert np.all(s[:-1] <= g.canal_length_m + 1e-9)
    assert a.in_cavity(cps[-1])
    assert not a.in_cavity(cps[0])


def test_anchoring_springs_hold_the_outside_only(default_anatomy):
    a = default_anatomy
    outer = np.unique(a.outer_faces)
    supported = np.flatnonzero(a.support_stiffness_n_m > 0)
    assert len(supported) > 50
    assert np.isin(supported, outer).all()
    # portio (vaginal cervix) hangs free
    axial = a.nodes @ a.geometry.tangent(np.zeros(1))[0]
    assert not np.any(a.support_stiffness_n_m[axial < 0.3 * a.geometry.canal_length_m] > 0)


def test_cli_anatomy_writes_models_and_preview(tmp_path, small_anatomy):
    out = tmp_path / "anat"
    r = CliRunner().invoke(app, ["anatomy", "--out", str(out), "--set", "target_tetrahedra=500",
                                 "--set", "target_collision_triangles=1500", "--set", "target_visual_faces=4000"])
    assert r.exit_code == 0, r.output
    for name in ("mechanical.vtu", "mechanical.msh", "collision.stl", "visual.stl", "preview.png", "anatomy.json"):
        assert (out / name).stat().st_size > 0
    desc = json.loads((out / "anatomy.json").read_text())
    assert desc["summary"]["n_tetrahedra"] == small_anatomy.n_tetrahedra
    import meshio

    m = meshio.read(out / "mechanical.vtu")
    assert m.cells_dict["tetra"].shape == small_anatomy.tets.shape
    assert (out / "preview.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_anatomy_bad_input_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "never"
    r = CliRunner().invoke(app, ["anatomy", "--out", str(out), "--set", "flexion_angle_deg=300"])
    assert r.exit_code == 2
    assert "flexion_angle_deg=300 must be in [90, 210]" in r.output
    assert not out.exists()
    bad = tmp_path / "bad.toml"
    bad.write_text("this is = not [toml")
    r = CliRunner().invoke(app, ["anatomy", "--out", str(out), "--anatomy", str(bad)])
    assert r.exit_code == 2 and "not valid TOML" in r.output and not out.exists()


@pytest.mark.parametrize("example", sorted((Path(__file__).parent.parent / "examples").glob("*.toml")),
                         ids=lambda p: p.name)
def test_example_anatomies_load_and_mesh(example):
    params = AnatomyParams.from_toml(example).replace(target_tetrahedra=500, target_collision_triangles=1200,
                                                      target_visual_faces=3000)
    a = build_anatomy(params)
    assert a.n_tetrahedra > 300 and a.in_cavity(a.checkpoints[-1])


@pytest.mark.parametrize("damage", ["missing array", "bad index", "not a zip"])
def test_a_damaged_cached_mesh_is_rebuilt_never_used(small_params, damage):
    """A cached mesh with an array missing, an index out of range or unreadable bytes is rebuilt."""
    from hysteroguide._io import cache_dir, savez
    from hysteroguide.anatomy.model import _cache_key

    params = small_params.replace(cavity_length_mm=37.0)  # an entry of its own: the shared ones stay intact
    good = build_anatomy(params)
    path = cache_dir() / f"anatomy-{_cache_key(params)}.npz"
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    if damage == "missing array":
        arrays.pop("vis_w")
        savez(path, **arrays)
    elif damage == "bad index":
        arrays["tets"] = arrays["tets"].copy()
        arrays["tets"][0, 0] = len(arrays["nodes"]) + 7
        savez(path, **arrays)
    else:
        path.write_bytes(b"not a zip file")
    again = build_anatomy(params)
    np.testing.assert_array_equal(again.tets, good.tets)
    np.testing.assert_array_equal(again.nodes, good.nodes)
    with np.load(path) as data:  # and the cache holds a good entry again
        assert "vis_w" in data.files and data["tets"].max() < len(data["nodes"])


def test_compiled_centreline_distance_is_bit_identical_to_numpy():
    """The meshing size callbacks' distance (compiled, issue 14's meshing speed) gives the numpy expression's
    floats exactly, so the meshes do not change."""
    from hysteroguide.anatomy.meshing import _min_distance

    rng = np.random.default_rng(2)
    c = rng.normal(scale=0.02, size=(250, 3))
    for p in rng.normal(scale=0.03, size=(200, 3)):
        ref = float(np.sqrt(((c - tuple(p)) ** 2).sum(1).min()))
        assert _min_distance(c, float(p[0]), float(p[1]), float(p[2])) == ref


def test_surface_meshes_are_checked_whole(default_anatomy):
    """A surface mesh is kept only when whole (meshing.py ``_check_surface``, which the bank relies on now that
    gmsh's fallback to MeshAdapt is off): the default's pass; a hole, an edge of three triangles or a degenerate
    triangle is refused."""
    from hysteroguide.anatomy.meshing import _check_surface

    geo = default_anatomy.geometry
    vis, col = default_anatomy.visual, default_anatomy.collision
    _check_surface(geo, vis.vertices, vis.triangles, "visual", closed=True)
    _check_surface(geo, col.vertices, col.triangles, "collision", closed=False)  # open at the external os only
    with pytest.raises(RuntimeError, match="visual mesh has a hole"):
        _check_surface(geo, vis.vertices, vis.triangles[1:], "visual", closed=True)
    s, _ = geo.project(col.vertices[col.triangles].mean(axis=1))
    deep = int(np.argmax(s))  # a triangle deep in the canal (or cavity) gone: a hole the scope could pass
    with pytest.raises(RuntimeError, match="mm from the external os"):
        _check_surface(geo, col.vertices, np.delete(col.triangles, deep, axis=0), "collision", closed=False)
    t = col.triangles
    fin = np.array([[t[0, 0], t[0, 1], t[5, 2]]])  # a third triangle on one edge
    with pytest.raises(RuntimeError, match="shared by 3"):
        _check_surface(geo, col.vertices, np.concatenate([t, fin]), "collision", closed=False)
    flat = np.array([[t[0, 0], t[0, 0], t[0, 1]]])
    with pytest.raises(RuntimeError, match="degenerate"):
        _check_surface(geo, col.vertices, np.concatenate([t, flat]), "collision", closed=False)


def test_the_canal_that_hung_gmsh_meshes():
    """Draw 26 of the test split (13.4 mm, 115°, a wide os) hung gmsh's fallback to MeshAdapt for minutes (the
    bank's 120 s timeout replaced it); without the fallback it meshes in seconds, whole. Run in a child process,
    so that a regression fails here after 120 s instead of hanging the suite."""
    import subprocess
    import sys

    params = {"canal_length_mm": 13.44, "external_os_diameter_mm": 8.71, "mid_canal_diameter_mm": 9.78,
              "internal_os_diameter_mm": 6.83, "isthmus_length_mm": 8.06, "tortuosity_mm": 2.13,
              "flexion_angle_deg": 114.57, "version_deg": 27.07, "cervix_outer_diameter_mm": 25.77}
    code = ("import json, sys; from hysteroguide.anatomy import AnatomyParams; "
            "from hysteroguide.anatomy.geometry import CanalGeometry; "
            "from hysteroguide.anatomy.meshing import build_meshes; "
            "r = build_meshes(CanalGeometry.from_params(AnatomyParams(**json.loads(sys.argv[1])))); "
            "print(len(r.tets), len(r.collision_triangles), len(r.visual_triangles))")
    try:
        out = subprocess.run([sys.executable, "-c", code, json.dumps(params)], capture_output=True, text=True,
                             timeout=120)
    except subprocess.TimeoutExpired:
        pytest.fail("meshing the canal that hung gmsh took over 120 s: the MeshAdapt fallback is back?")
    assert out.returncode == 0, out.stderr[-2000:]
    n_tets, n_col, n_vis = map(int, out.stdout.split())
    assert abs(n_tets - 2900) < 290 and abs(n_col - 3000) < 300 and abs(n_vis - 29000) < 2900
