"""The FEM tissue simulation behind `TissueSim`: contact, force, determinism, blow-up, the simulate command."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from hysteroguide.anatomy import build_anatomy
from hysteroguide.cli import app
from hysteroguide.physics import ScopePose, ScriptedInsertion, SimulationUnstable, TissueSim, run_insertion
from hysteroguide.physics.fem_sim import FemTissueSim
from hysteroguide.physics.surface import FACET_SLACK_M, FACET_TOLERANCE_MAX_M


@pytest.fixture(scope="module")
def small_run(small_anatomy):
    return run_insertion(FemTissueSim(small_anatomy))


def test_is_a_tissue_sim(small_anatomy):
    assert isinstance(FemTissueSim(small_anatomy), TissueSim)


def test_zero_force_when_the_scope_touches_nothing(small_anatomy):
    sim = FemTissueSim(small_anatomy)
    start = ScriptedInsertion(small_anatomy).initial_pose()
    away = ScopePose.make(start.tip_position - 0.02 * start.axis, start.axis)
    sim.reset(away)
    for k in range(60):  # wiggle in free space
        cmd = ScopePose.make(away.tip_position + 1e-3 * np.array([0, np.sin(k / 5), 0]), away.axis)
        res = sim.step(cmd)
        assert np.array_equal(res.force_n, np.zeros(3))
        assert res.n_contacts == 0
    np.testing.assert_array_equal(sim.node_positions(), small_anatomy.nodes)


def test_scripted_insertion_reaches_the_cavity_without_penetration(small_run):
    rec = small_run
    assert rec.finite and rec.reached_cavity
    # vertices stay out to the solver's tolerance; edges and faces dip at most their faceting tolerance
    assert rec.max_penetration_m.max() < FACET_TOLERANCE_MAX_M + FACET_SLACK_M + 0.01e-3
    mag = np.linalg.norm(rec.force_n, axis=1)
    assert 0.2 < mag.max() < 10.0  # contact happened and stayed in a plausible range
    assert rec.n_contacts.max() > 0
    # the scope follows its command through the coupling: lag stays within a few millimetres
    assert np.linalg.norm(rec.tip_m - rec.command_tip_m, axis=1).max() < 5e-3


def test_force_balances_the_virtual_coupling(small_anatomy):
    """Held still inside the canal, the tissue force equals the coupling spring's pull (static equilibrium)."""
    sim = FemTissueSim(small_anatomy)
    script = ScriptedInsertion(small_anatomy)
    sim.reset(script.initial_pose())
    t_hold = 1.0 + 0.9 * small_anatomy.geometry.canal_length_m / script.speed_m_s
    n = int(t_hold / sim.dt)
    for k in range(n):
        sim.step(script.pose((k + 1) * sim.dt))
    hold = script.pose(n * sim.dt)
    for _ in range(450):  # 3 s: the tissue settles
        res = sim.step(hold)
    k = sim.scope.coupling_stiffness_n_m
    centre_cmd = hold.tip_position - sim.scope.radius_m * hold.axis
    spring = k * (centre_cmd - sim.body.centre)
    assert np.linalg.norm(res.force_n) > 0.1
    np.testing.assert_allclose(-res.force_n, spring, atol=0.02 * np.linalg.norm(spring))


def test_same_inputs_give_identical_records(small_anatomy):
    a = run_insertion(FemTissueSim(small_anatomy), max_steps=900)
    b = run_insertion(FemTissueSim(small_anatomy), max_steps=900)
    for key, value in a.arrays().items():
        np.testing.assert_array_equal(value, b.arrays()[key], err_msg=key)


def test_dense_contact_response_equals_the_sparse_solve(small_anatomy):
    """The contact correction read from the precomputed A^-1 rows (issue 16) is the sparse back-substitution it
    replaced, at every contact step of a passage (tight tolerance)."""
    sim = FemTissueSim(small_anatomy)
    script = ScriptedInsertion(small_anatomy, speed_m_s=8e-3)
    sim.reset(script.initial_pose())
    compared = 0
    while sim.time_s < 3.0:
        sim.step(script.pose(sim.time_s))
        sol = sim.last_contact
        if sol is not None and len(sol.features) and (sol.forces[:, 0] > 0).any():
            dense = sim.contact.tissue_response(sol)
            sparse = sim.fem.solve(sim.contact.nodal_forces(sol))
            np.testing.assert_allclose(dense, sparse, rtol=0, atol=1e-9 * np.abs(sparse).max())
            compared += 1
    assert compared > 50


def test_force_scales_about_linearly_with_young_modulus(small_anatomy, small_run):
    p = small_anatomy.params
    stiff = build_anatomy(p.replace(external_os_young_kpa=2 * p.external_os_young_kpa,
                                    internal_os_young_kpa=2 * p.internal_os_young_kpa,
                                    myometrium_young_kpa=2 * p.myometrium_young_kpa,
                                    cervix_support_kpa_per_mm=2 * p.cervix_support_kpa_per_mm,
                                    corpus_support_kpa_per_mm=2 * p.corpus_support_kpa_per_mm))
    rec2 = run_insertion(FemTissueSim(stiff))
    f1 = np.linalg.norm(small_run.force_n, axis=1).max()
    f2 = np.linalg.norm(rec2.force_n, axis=1).max()
    # displacement-driven linear tissue: ~2x; the finite coupling stiffness lets a stiffer wall push back more
    assert 1.6 < f2 / f1 < 2.1, (f1, f2)


def test_blow_up_is_reported_not_returned_as_nan(small_anatomy):
    sim = FemTissueSim(small_anatomy)
    pose = ScriptedInsertion(small_anatomy).initial_pose()
    sim.reset(pose)
    sim.fem.v[3] = np.nan
    with pytest.raises(SimulationUnstable, match="non-finite"):
        sim.step(pose)
    assert sim.unstable
    with pytest.raises(SimulationUnstable, match="call reset"):
        sim.step(pose)
    sim.reset(pose)
    assert np.isfinite(sim.step(pose).force_n).all()


def test_scope_pose_rejects_bad_values():
    with pytest.raises(ValueError, match="axis"):
        ScopePose.make(np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match="tip position"):
        ScopePose.make(np.array([np.nan, 0, 0]), np.array([1.0, 0, 0]))


def test_cli_simulate_writes_record_plot_and_summary(tmp_path, small_anatomy):
    out, js = tmp_path / "sim", tmp_path / "summary.json"
    r = CliRunner().invoke(app, ["simulate", "--out", str(out), "--json", str(js), "--set", "target_tetrahedra=500",
                                 "--set", "target_collision_triangles=1500", "--set", "target_visual_faces=4000"])
    assert r.exit_code == 0, r.output
    summary = json.loads(js.read_text())
    for key in ("reached_cavity", "peak_force_N", "mean_force_N", "max_penetration_mm", "n_tetrahedra",
                "n_collision_triangles", "n_visual_faces", "steps", "steps_per_second", "finite"):
        assert key in summary
    assert summary["reached_cavity"] is True and summary["finite"] is True
    assert summary["n_tetrahedra"] == small_anatomy.n_tetrahedra
    rec = np.load(out / "record.npz")
    assert rec["force_n"].shape == (summary["steps"], 3)
    assert summary["peak_force_N"] == pytest.approx(np.linalg.norm(rec["force_n"], axis=1).max())
    assert (out / "force.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--backend", "sofa"], "allowed values are fem, mujoco"),
        (["--speed-mm-s", "500"], "--speed-mm-s 500 must be in [0.5, 50]"),
        (["--set", "canal_length_mm=-3"], "canal_length_mm=-3 must be in [10, 60]"),
        (["--set", "canal_length_mm"], "must look like field=value"),
    ],
)
def test_cli_simulate_bad_input_exits_2(tmp_path, args, message):
    out = tmp_path / "sim"
    r = CliRunner().invoke(app, ["simulate", "--out", str(out), *args])
    assert r.exit_code == 2
    assert message in " ".join(r.output.split())
    assert not out.exists()
