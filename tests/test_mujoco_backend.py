"""The MuJoCo reference backend: protocol, no force out of contact, a full scripted insertion, determinism."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from hysteroguide.anatomy import AnatomyParams, build_anatomy  # noqa: E402
from hysteroguide.physics.insertion import ScriptedInsertion, run_insertion  # noqa: E402
from hysteroguide.physics.mujoco_backend import (  # noqa: E402
    MujocoTissueSim,
    capsule_signed_distance,
    mean_young_modulus,
)
from hysteroguide.physics.types import ScopeParams, ScopePose, SimulationUnstable, TissueSim  # noqa: E402


@pytest.fixture(scope="module")
def anatomy():
    return build_anatomy(AnatomyParams(target_tetrahedra=500))


@pytest.fixture(scope="module")
def insertion(anatomy):
    sim = MujocoTissueSim(anatomy)
    return sim, run_insertion(sim)


def test_satisfies_protocol_and_builds_the_anatomy_mesh(anatomy):
    sim = MujocoTissueSim(anatomy)
    assert isinstance(sim, TissueSim)
    assert sim.dt == pytest.approx(1 / 150) and sim.model.opt.timestep == sim.dt
    m = sim.model
    assert m.nflex == 1 and m.flex_dim[0] == 3
    assert m.nflexvert == len(anatomy.nodes) and m.nflexelem == len(anatomy.tets)
    elems = np.sort(np.asarray(m.flex_elem).reshape(-1, 4), axis=1)  # the compiler may reorder within a tet
    assert np.array_equal(elems, np.sort(anatomy.tets, axis=1))
    assert np.allclose(sim.data.flexvert_xpos, anatomy.nodes, atol=1e-12)
    assert np.array_equal(sim.node_positions(), anatomy.nodes)
    # anchored nodes have no degrees of freedom; the others three slides each, plus the scope's 3 + 3
    assert m.nv == 3 * int((~anatomy.anchored).sum()) + 6
    assert min(anatomy.young_modulus_pa) < sim.young_pa < max(anatomy.young_modulus_pa)
    assert sim.young_pa == pytest.approx(mean_young_modulus(anatomy))


def test_no_force_with_the_scope_outside_the_tissue(anatomy):
    sim = MujocoTissueSim(anatomy)
    p0 = ScriptedInsertion(anatomy).initial_pose()
    pose = ScopePose.make(p0.tip_position - 0.02 * p0.axis, p0.axis)
    sim.reset(pose)
    assert np.allclose(sim.scope_pose().tip_position, pose.tip_position)
    for _ in range(30):
        res = sim.step(pose)
        assert np.array_equal(res.force_n, np.zeros(3))
        assert res.n_contacts == 0
        assert res.max_penetration_m == 0.0
    assert res.time_s == pytest.approx(30 * sim.dt)
    assert np.allclose(res.tip_position, pose.tip_position, atol=1e-9)
    assert np.allclose(res.axis, pose.axis, atol=1e-9)
    assert np.allclose(sim.node_positions(), anatomy.nodes, atol=1e-12)


def test_scripted_insertion_reaches_the_cavity(insertion):
    _, rec = insertion
    assert rec.finite and rec.steps > 100
    for v in rec.arrays().values():
        assert np.isfinite(v).all()
    f = np.linalg.norm(rec.force_n, axis=1)
    assert f[0] == 0.0  # the path starts outside the external os
    assert f.max() > 0.1
    assert rec.n_contacts.max() > 0
    assert rec.reached_cavity
    assert rec.max_penetration_m.max() < 1e-3  # near-hard contact: well under a millimetre


def test_force_is_the_tissue_on_the_scope(insertion):
    """Quasi-static: the contact force balances the coupling spring, so its sign and size are checked."""
    sim, rec = insertion
    sp = sim.scope
    r = sp.radius_m
    lag = (rec.command_tip_m - r * rec.command_axis) - (rec.tip_m - r * rec.axis)  # commanded - actual centre
    coupling = sp.coupling_stiffness_n_m * lag  # force of the coupling on the scope
    f = np.linalg.norm(rec.force_n, axis=1)
    k = int(np.argmax(f))
    residual = np.linalg.norm(rec.force_n + coupling, axis=1)
    assert residual[k] < 0.05 * f[k]
    assert np.percentile(residual, 95) < 0.05 * f[k]  # not when the tip pops into the cavity (dynamic)
    # and pushing in, the tissue pushes back against the advance
    advance = rec.command_tip_m[k] - rec.command_tip_m[k - 1]
    assert rec.force_n[k] @ advance < 0


def test_identical_runs_give_identical_records(anatomy):
    steps = 260  # contact starts at ~1.3 s
    a = MujocoTissueSim(anatomy)
    b = MujocoTissueSim(anatomy)
    recs = [run_insertion(a, max_steps=steps), run_insertion(b, max_steps=steps), run_insertion(a, max_steps=steps)]
    assert recs[0].n_contacts.max() > 0
    assert recs[0].steps == steps
    for other in recs[1:]:
        for key, v in recs[0].arrays().items():
            assert np.array_equal(v, other.arrays()[key]), key


def test_non_finite_state_raises(anatomy, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo appends the bad-qvel warning to ./MUJOCO_LOG.TXT
    sim = MujocoTissueSim(anatomy)
    pose = ScriptedInsertion(anatomy).initial_pose()
    sim.reset(pose)
    sim.step(pose)
    sim.data.qvel[0] = np.nan
    with pytest.raises(SimulationUnstable):
        sim.step(pose)


def test_capsule_signed_distance():
    axis = np.array([1.0, 0.0, 0.0])
    c0 = np.zeros(3)  # distal hemisphere centre; the shaft runs to -0.09 m along x
    pts = np.array([
        [0.005, 0.0, 0.0],  # beyond the distal apex
        [-0.05, 0.0, 0.001],  # inside the shaft
        [-0.05, 0.004, 0.0],  # beside the shaft
        [-0.1, 0.0, 0.0],  # behind the proximal end
    ])
    d = capsule_signed_distance(pts, c0, axis, 0.09, 0.0025)
    assert np.allclose(d, [0.0025, -0.0015, 0.0015, 0.0075])


def test_scope_params_are_used(anatomy):
    sp = ScopeParams(outer_diameter_m=4e-3, shaft_length_m=0.05, coupling_stiffness_n_m=1000.0)
    sim = MujocoTissueSim(anatomy, sp, dt=1 / 300)
    m = sim.model
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "scope")
    assert m.geom_size[g][0] == pytest.approx(2e-3) and m.geom_size[g][1] == pytest.approx(0.025)
    assert m.opt.timestep == pytest.approx(1 / 300)
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "scope_x")
    assert m.jnt_stiffness[j] == 1000.0
    assert m.geom_friction[g][0] == anatomy.params.friction_coefficient


def test_speed_dependent_friction_is_refused_with_the_field_named():
    """The MuJoCo reference has only Coulomb friction: mu(v) (an FEM sensitivity option) is refused up front."""
    anat = build_anatomy(AnatomyParams(target_tetrahedra=500, friction_speed_exponent=0.2))
    with pytest.raises(ValueError, match="friction_speed_exponent=0.2"):
        MujocoTissueSim(anat)
