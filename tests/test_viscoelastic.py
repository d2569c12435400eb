"""The generalized-Maxwell (Prony) co-rotational tissue against closed forms (issue 12): relaxation after a ramp,
the virtual DMA, objectivity under rigid rotation, a fixed-matrix free-vibration stability run; and bad
parameters refused with the field named."""

from __future__ import annotations

import numpy as np
import pytest

from hysteroguide.physics.material_test import UniaxialTest, block_specimen, dma, elastic_reference_force
from hysteroguide.physics.tissue import PRONY_SETS, PronySeries, TissueModel

DT = 1.0 / 150.0


@pytest.fixture(scope="module")
def block(small_anatomy):
    return block_specimen(small_anatomy, h_mm=3.0)


@pytest.mark.parametrize("series", [PRONY_SETS["central"], PRONY_SETS["high"],
                                    PronySeries("SLS", 0.4, (0.6,), (0.5,))])
@pytest.mark.parametrize("ramp_steps", [1, 15])
def test_relaxation_after_a_ramp_follows_the_closed_form(block, series, ramp_steps):
    """1 % strain ramped over ``ramp_steps`` steps, then held 8 s: the exponential update is exact for strain
    linear within a step, so the force follows sigma(t) = (eps0/t_r)[E_inf t_r + sum E_i tau_i (...)] (§5.1)."""
    eps0 = 0.01
    test = UniaxialTest(block, TissueModel("viscoelastic", series), DT)
    n = int(8.0 / DT)
    k = np.arange(1, n + 1)
    f = test.run(eps0 * np.minimum(k / ramp_steps, 1.0))
    ref = elastic_reference_force(block, eps0, series.instantaneous_over_anchor())
    closed = series.ramp_response(k * DT, ramp_steps * DT)
    assert np.max(np.abs(f / ref - closed) / closed) < 0.005
    assert f[-1] / f[ramp_steps - 1] < 0.75  # it does relax


@pytest.mark.parametrize("freq_hz", [0.1, 1.0, 3.0, 10.0])
def test_virtual_dma_matches_the_storage_and_loss_moduli(block, freq_hz):
    series = PRONY_SETS["central"]
    e1, e2 = dma(block, TissueModel("viscoelastic", series), freq_hz, dt=DT, cycles=4 if freq_hz < 1 else 8,
                 settle_cycles=2 if freq_hz < 1 else 4)
    c1, c2 = series.storage_loss(freq_hz)
    assert e1 == pytest.approx(float(c1), rel=0.02)
    assert e2 == pytest.approx(float(c2), rel=0.02)


def test_the_spectrum_is_in_the_measured_range():
    """Against the data (reference §1): E' rises 0.13-0.20 per decade over 0.1-10 Hz; tan(delta) at 1 Hz in
    0.2-0.45 (Kiss 2006; Ultrason Imaging 2010)."""
    series = PRONY_SETS["central"]
    e1, e2 = series.storage_loss(np.array([0.1, 10.0]))
    slope = float(np.log10(e1[1] / e1[0]) / 2.0)
    assert 0.13 <= slope <= 0.20
    s1, l1 = series.storage_loss(1.0)
    assert 0.2 <= float(l1 / s1) <= 0.45


def _rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_a_rigidly_rotated_prestrained_block_relaxes_as_the_unrotated_one(block):
    """Objectivity: 1 % strain in one step, then the block turned rigidly by 90 degrees over 0.5 s while it
    relaxes; the force turns with it and its magnitude follows the unrotated curve (history in the unrotated frame)."""
    tissue = TissueModel("viscoelastic", PRONY_SETS["central"])
    still, turning = UniaxialTest(block, tissue, DT), UniaxialTest(block, tissue, DT)
    n = int(1.0 / DT)
    for k in range(1, n + 1):
        angle = 0.5 * np.pi * min(k * DT / 0.5, 1.0)
        a = still.force(0.01)
        b = turning.force(0.01, _rot_z(angle))
        assert np.linalg.norm(b) == pytest.approx(np.linalg.norm(a), rel=1e-6)
        assert np.allclose(_rot_z(angle).T @ b, a, rtol=1e-6, atol=1e-6 * np.linalg.norm(a))  # rotation tol 1e-7 rad


def test_a_rigid_rotation_of_an_unstrained_block_stays_stress_free(block):
    test = UniaxialTest(block, TissueModel("viscoelastic", PRONY_SETS["high"]), DT)
    scale = abs(elastic_reference_force(block, 0.01, PRONY_SETS["high"].instantaneous_over_anchor()))
    for k in range(1, 76):
        f = test.fem.material_level(test.positions(0.0, _rot_z(np.pi * k / 75)))
        assert np.abs(f).max() < 1e-9 * scale


@pytest.mark.parametrize("series", ["low"])  # the least damped set
def test_free_vibration_with_the_fixed_matrix_does_not_gain_energy(small_anatomy, series):
    """10^4 steps of the free small cervix after a velocity kick: the energy decays, even with beta = 0.01 s
    (beta/dt = 1.5, the free FEM's bound; the default is higher for contact, physics/tissue.py)."""
    import dataclasses

    from hysteroguide.physics.fem import CorotationalFEM

    tissue = dataclasses.replace(TissueModel.named("viscoelastic", series), rayleigh_stiffness_s=0.01)
    fem = CorotationalFEM(small_anatomy, DT, tissue=tissue)
    rng = np.random.default_rng(0)
    free = fem.free_nodes
    fem.v[free] = rng.normal(scale=0.02, size=(int(free.sum()), 3))  # 2 cm/s random kick

    def kinetic():
        return 0.5 * float((fem.mass[:, None] * fem.v ** 2).sum())

    e0 = kinetic()
    peak_late = 0.0
    for k in range(10_000):
        fem.advance(fem.predict_velocity(fem.elastic_forces()))
        if k >= 5000:
            peak_late = max(peak_late, kinetic())
    assert fem.check_finite() is None
    assert peak_late < 0.1 * e0


@pytest.mark.parametrize("kwargs, field", [
    (dict(g_inf=-0.1, g=(1.1,), tau_s=(1.0,)), "g_inf"),
    (dict(g_inf=0.5, g=(0.6,), tau_s=(1.0,)), "must be 1"),
    (dict(g_inf=0.5, g=(0.5,), tau_s=(0.0,)), "tau_s[0]"),
    (dict(g_inf=0.5, g=(0.5, 0.0), tau_s=(1.0,)), "same"),
])
def test_bad_prony_parameters_are_refused(kwargs, field):
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
        PronySeries("bad", **kwargs)


def test_unknown_tissue_model_or_set_is_refused():
    with pytest.raises(ValueError, match="tissue='rubber'"):
        TissueModel("rubber")
    with pytest.raises(ValueError, match="tissue set 'soft'"):
        TissueModel.named("viscoelastic", "soft")


def test_scripted_passage_on_viscoelastic_tissue_reaches_the_cavity_without_penetration(small_anatomy):
    from hysteroguide.physics.fem_sim import FemTissueSim
    from hysteroguide.physics.insertion import run_insertion
    from hysteroguide.physics.surface import FACET_SLACK_M, FACET_TOLERANCE_MAX_M

    rec = run_insertion(FemTissueSim(small_anatomy, tissue=TissueModel.named("viscoelastic", "central")))
    assert rec.reached_cavity and rec.finite
    assert rec.max_penetration_m.max() < FACET_TOLERANCE_MAX_M + FACET_SLACK_M + 0.01e-3  # as the elastic test


@pytest.mark.parametrize("tissue", ["viscoelastic", "elastic"])
def test_the_env_passes_check_env_with_both_tissue_models(small_params, tissue):
    from gymnasium.utils.env_checker import check_env

    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import EnvConfig

    env = CervicalPassageEnv(small_params, config=EnvConfig(tissue=tissue, tissue_set="high"))
    assert env.sim.tissue.kind == tissue and env.sim.tissue.series.name == "high"
    check_env(env, skip_render_check=True)
    with pytest.raises(ValueError, match="EnvConfig.tissue='jelly'"):
        EnvConfig(tissue="jelly")


def test_support_springs_relax_with_the_series(block):
    """The corpus's zero-length support springs relax like the elements (relax_supports): a block of no stiffness
    on springs, translated by 1 mm in one step and held, pulls back with k u E(t)/E(1 s)."""
    import dataclasses

    from hysteroguide.physics.fem import CorotationalFEM

    k = 50.0  # N/m per node
    sprung = dataclasses.replace(block, young_modulus_pa=np.zeros(len(block.tets)),
                                 support_stiffness_n_m=np.full(len(block.nodes), k))
    series = PRONY_SETS["central"]
    fem = CorotationalFEM(sprung, DT, tissue=TissueModel("viscoelastic", series))
    moved = sprung.nodes + np.array([1e-3, 0.0, 0.0])
    n = int(5.0 / DT)
    f = np.array([fem.material_level(moved)[:, 0].sum() for _ in range(n)])
    closed = -k * 1e-3 * len(sprung.nodes) * series.instantaneous_over_anchor() * series.ramp_response(
        DT * np.arange(1, n + 1), DT)
    assert np.allclose(f, closed, rtol=1e-9)
    elastic = CorotationalFEM(sprung, DT, tissue=TissueModel("viscoelastic", series, relax_supports=False))
    assert elastic.material_level(moved)[:, 0].sum() == pytest.approx(-k * 1e-3 * len(sprung.nodes))


def test_the_tissue_set_is_drawn_per_reset_when_random(small_params):
    """tissue_set="random": one of low/central/high per reset from the env's np_random (recorded in the
    trajectory's metadata), the same sequence for the same seed; the default config draws nothing extra."""
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import EnvConfig

    assert EnvConfig().tissue == "viscoelastic" and EnvConfig().tissue_set == "central"

    def sets(seed):
        env = CervicalPassageEnv(small_params, config=EnvConfig(tissue="viscoelastic", tissue_set="random"))
        out = []
        env.reset(seed=seed)
        for _ in range(8):
            assert env.sim.tissue.series.name == env.tissue_set
            env.step(np.zeros(5))
            out.append(env.current_trajectory().metadata["tissue_set"])
            env.reset()
        return out

    drawn = sets(3)
    assert drawn == sets(3)
    assert len(set(drawn)) >= 2 and set(drawn) <= set(PRONY_SETS)
    with pytest.raises(ValueError, match="EnvConfig.tissue_set='soft'"):
        EnvConfig(tissue_set="soft")


def test_speed_dependent_friction_is_off_by_default_and_clipped(small_anatomy):
    """mu(v) = mu (v / 5 mm/s)^m within [0.5, 2] mu (reference §4.2); m = 0 (default) is Coulomb."""
    from hysteroguide.anatomy import AnatomyError, AnatomyParams
    from hysteroguide.physics.contact import ScopeContact
    from hysteroguide.physics.fem_sim import FemTissueSim

    sim = FemTissueSim(small_anatomy)
    assert small_anatomy.params.friction_coefficient == 0.08 and sim.contact.friction_at(0.03) == 0.08
    c = ScopeContact(sim.fem, sim.scope, 0.1, surface=sim.contact.surface, friction_speed_exponent=0.3)
    assert c.friction_at(5e-3) == pytest.approx(0.1)
    assert c.friction_at(20e-3) == pytest.approx(0.1 * 4**0.3)
    assert c.friction_at(30.0) == pytest.approx(0.2)  # clipped at 2 mu
    assert c.friction_at(0.0) == pytest.approx(0.05)  # clipped at 0.5 mu
    with pytest.raises(AnatomyError, match="friction_speed_exponent"):
        AnatomyParams(friction_speed_exponent=2.0)


# --- the warped implicit matrix at large rotation (issue 16) -------------------------------------------------------
def _quat_z(deg):
    h = np.radians(deg) / 2
    return np.array([np.cos(h), 0.0, 0.0, np.sin(h)])


def _rigid_free(fem):
    """Remove the rigid part (translation, rotation about the centre of mass) from fem.v; the deformation's
    kinetic energy."""
    m, x, v = fem.mass[:, None], fem.x, fem.v
    c, vcm = (m * x).sum(0) / m.sum(), (m * v).sum(0) / m.sum()
    r = x - c
    inertia = np.einsum("n,nij->ij", fem.mass, np.einsum("ni,ni->n", r, r)[:, None, None] * np.eye(3)
                        - r[:, :, None] * r[:, None, :])
    w = np.linalg.solve(inertia, (m * np.cross(r, v - vcm)).sum(0))
    fem.v = v - vcm - np.cross(w, r)
    return 0.5 * float((m * fem.v ** 2).sum())


def test_warped_element_matrices_are_the_rotated_rest_matrices(block):
    from hysteroguide.physics.fem import CorotationalFEM, assemble_stiffness, rotation_deg, warped_element_matrices

    fem = CorotationalFEM(block, DT, tissue=TissueModel.named("viscoelastic"))
    ident = np.tile([1.0, 0.0, 0.0, 0.0], (len(fem.tets), 1))
    K = assemble_stiffness(warped_element_matrices(fem._K_e, ident), fem.tets, len(fem.rest))
    assert abs(K - fem.K0).max() == 0.0
    q = np.tile(_quat_z(70.0), (len(fem.tets), 1))
    K = assemble_stiffness(warped_element_matrices(fem._K_e, q), fem.tets, len(fem.rest)).toarray()
    big = np.kron(np.eye(len(fem.rest)), _rot_z(np.radians(70.0)))
    np.testing.assert_allclose(K, big @ fem.K0.toarray() @ big.T, rtol=0, atol=1e-12 * abs(K).max())
    np.testing.assert_allclose(rotation_deg(q), 70.0)
    np.testing.assert_allclose(rotation_deg(q, np.tile(_quat_z(50.0), (len(q), 1))), 20.0)


def test_the_matrix_warps_past_the_entry_angle_follows_and_comes_back_at_rest(block):
    from hysteroguide.physics import fem as F

    fem = F.CorotationalFEM(block, DT, tissue=TissueModel.named("viscoelastic"))
    rest_lu = fem._lu
    quats = fem.quats.copy()

    def turn(deg):
        fem.quats[:] = quats
        fem.quats[0] = _quat_z(deg)  # one element turned
        return fem.follow_rotations()

    assert not turn(F.WARP_ENTER_DEG - 1) and fem.warp_quats is None and fem._lu is rest_lu
    assert turn(F.WARP_ENTER_DEG + 1) and fem.warps == 1 and fem._lu is not rest_lu
    assert not turn(F.WARP_ENTER_DEG + 1 + F.WARP_UPDATE_DEG - 2) and fem.warps == 1  # held within the update angle
    assert turn(F.WARP_ENTER_DEG + 1 + F.WARP_UPDATE_DEG + 2) and fem.warps == 2
    assert turn(F.WARP_EXIT_DEG - 1) and fem.warp_quats is None and fem._lu is rest_lu  # back to the rest matrix
    turn(F.WARP_ENTER_DEG + 5)
    fem.reset()
    assert fem.warp_quats is None and fem._lu is rest_lu and fem.warps == 0


@pytest.mark.parametrize("warp", [True, False])
def test_a_rigidly_turned_block_vibrates_stably_only_with_the_warped_matrix(block, monkeypatch, warp):
    """The block turned rigidly by 90 degrees (no strain), its deformation kicked at 2 cm/s: with the matrix
    warped to the elements' rotation the vibration decays as the unturned block's does; with the rest matrix the
    implicit step misses the rotated stiffness and blows up within steps."""
    from hysteroguide.physics import fem as F

    if not warp:
        monkeypatch.setattr(F, "WARP_ENTER_DEG", 360.0)  # never
    fem = F.CorotationalFEM(block, DT, tissue=TissueModel.named("viscoelastic"))
    fem.x = fem.rest @ _rot_z(np.radians(90.0)).T
    fem.elastic_forces(fem.x, converge=True)  # the elements' rotations, converged
    fem.v = np.random.default_rng(0).normal(scale=0.02, size=fem.v.shape)
    e0 = _rigid_free(fem)
    blew_up_at = None
    for k in range(1500):
        fem.advance(fem.predict_velocity(fem.elastic_forces()))
        if fem.check_finite() is not None:
            blew_up_at = k
            break
    if warp:
        assert blew_up_at is None and fem.warps == 1
        assert _rigid_free(fem) < 1e-9 * e0
    else:
        assert blew_up_at is not None and blew_up_at < 10 and fem.warps == 0


def test_a_passage_steps_with_the_rest_matrix(small_params):
    """The scripted passage turns no element past the entry angle: it never warps, so passages (and the cached
    cohorts and agents made from them) step as before the warp existed."""
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.physics.fem import WARP_ENTER_DEG, rotation_deg

    env = CervicalPassageEnv(small_params)
    policy = CentrelinePolicy(env.anatomy)
    obs, _ = env.reset(seed=0)
    fem, peak = env.sim.fem, 0.0
    assert fem.tissue.viscoelastic  # the default tissue
    while True:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        peak = max(peak, float(rotation_deg(fem.quats).max()))
        assert fem.warps == 0
        if terminated or truncated:
            break
    assert info["outcome"] == "success" and 5.0 < peak < WARP_ENTER_DEG
