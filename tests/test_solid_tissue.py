"""Solid tissue (issue 18): the scope cannot pass through walls; false passage and perforation are events."""

from __future__ import annotations

import numpy as np
import pytest

from hysteroguide.anatomy import AnatomyParams, build_anatomy
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig
from hysteroguide.envs.scripted import CentrelinePolicy
from hysteroguide.physics import ScopePose
from hysteroguide.physics.failure import FailureMonitor
from hysteroguide.physics.fem_sim import FemTissueSim
from hysteroguide.physics.material_test import block_specimen
from hysteroguide.physics.surface import FACET_SLACK_M, FACET_TOLERANCE_MAX_M
from hysteroguide.trajectory import Trajectory

MM = 1e-3
ANTEFLEXED_STENOTIC = AnatomyParams(flexion_angle_deg=100, stenosis_factor=0.6)


# --- a capsule pushed into a block --------------------------------------------------------------------------
def _block_anatomy(base, h_mm: float):
    """A 10 x 12 x 12 mm block (x from 0 to 10 mm) of 30 kPa tissue, its back face clamped, meshed with cubes
    of side ``h_mm`` split into 6 tetrahedra each; its boundary is the collision surface (no lumen)."""
    return block_specimen(base, h_mm=h_mm, clamp_back=True)


@pytest.mark.parametrize("tissue", ["elastic", "viscoelastic"])
@pytest.mark.parametrize("h_mm", [1.0, 3.0, 6.0])  # mesh size 0.4x, 1.2x and 2.4x the 2.5 mm scope radius
def test_capsule_pushed_into_a_block_stays_outside(default_anatomy, h_mm, tissue):
    """Pushed at the action limit towards the clamped back face, the block's surface stays ahead of the tip to
    within the faceting tolerance at every step, until the tissue fails (an event, never a silent pass). The
    viscoelastic wall (1.5x stiffer at 30 mm/s than at 1 s) moves under the tip far enough in a step that the
    contact linearised at the step's start alone left a face 0.24 mm inside: the projection pass on the trial
    state (ScopeContact.project) keeps it out."""
    from hysteroguide.physics.tissue import TissueModel

    block = _block_anatomy(default_anatomy, h_mm)
    sim = FemTissueSim(block, tissue=TissueModel(tissue))
    axis = np.array([1.0, 0.0, 0.0])
    # aim between vertices: the centre of a cell face, where vertex-only contact let the tip through
    aim = np.array([0.0, 0.5 * h_mm * MM, 0.5 * h_mm * MM])
    sim.reset(ScopePose.make(aim - 3 * MM * axis, axis))
    speed = 30e-3  # the action limit, m/s
    tol = FACET_TOLERANCE_MAX_M + FACET_SLACK_M + 0.01 * MM
    peak = 0.0
    for k in range(1, 151):  # 1 s: 3 mm to the surface, then up to 27 mm "into" it
        res = sim.step(ScopePose.make(aim + (-3 * MM + speed * k * sim.dt) * axis, axis))
        assert res.max_penetration_m < tol, f"step {k}: surface {res.max_penetration_m * 1e3:.3f} mm inside"
        peak = max(peak, float(np.linalg.norm(res.force_n)))
        if res.failure is not None:
            break
        assert res.tissue_depth_m < 3 * MM
    assert peak > 1.0  # the block pushed back
    assert res.tip_position[0] < 10 * MM + tol  # never through the clamped back face


# --- rams at the action limit on the anatomies --------------------------------------------------------------
def _ram(action, anatomy=None, seed=0, steps=200, unsafe_force_n=10.0):
    env = CervicalPassageEnv(anatomy, config=EnvConfig(unsafe_force_n=unsafe_force_n))
    env.reset(seed=seed)
    rows = []
    for _ in range(steps):
        _, reward, terminated, truncated, info = env.step(np.asarray(action, dtype=float))
        rows.append((float(np.linalg.norm(info["force_N"])), env.sim.tissue_depth(), info["checkpoint_index"]))
        if terminated or truncated:
            break
    return env, info, np.array(rows)


def test_missing_the_os_meets_the_cervix_and_does_not_pass_it():
    env, info, rows = _ram([1, 1, 0, 0, 0], steps=60)
    assert (rows[:15, 0] > 0).any(), "no contact force within the first 15 steps"
    assert rows[:, 1].max() < FACET_TOLERANCE_MAX_M + FACET_SLACK_M + 0.05 * MM  # never inside the stroma
    assert rows[:, 2].max() == 0  # and never in the canal
    assert info["outcome"] in ("running", "time_limit")


def test_straight_ram_into_the_bend_does_not_leave_the_uterus():
    """Before: through the wall at 6.6 N and out of the uterus (tip at 110 mm), force falling to ~1 N."""
    env, info, rows = _ram([1, 0, 0, 0, 0], steps=150)
    assert info["outcome"] in ("unsafe_force", "false_passage", "perforation")
    run = 0
    for depth in rows[:, 1]:
        run = run + 1 if depth > 3 * MM else 0
        assert run <= 10
    traj = env.unwrapped.trajectory
    assert traj.outcome == info["outcome"]
    if info["outcome"] != "unsafe_force":
        assert traj.metadata["failure"]["kind"] == info["outcome"]


def test_anteflexed_side_entry_is_never_a_success():
    """Before: 10 mm of stroma at 0.00 N, into the cavity from the side, all five checkpoints at once."""
    env, info, rows = _ram([1, 0, 1, 0, 0], ANTEFLEXED_STENOTIC, seed=1, steps=120)
    assert info["outcome"] != "success"
    assert rows[:, 2].max() == 0  # no checkpoint counts off the canal
    assert (rows[:10, 0] > 0).any()  # the portio face pushes back


def test_push_at_a_stenotic_internal_os_is_a_tissue_failure():
    """Pass along the centreline to the last canal checkpoint, then push straight on with the unsafe-force stop
    raised: the tissue fails (false passage or perforation) instead of letting the scope through."""
    env = CervicalPassageEnv(ANTEFLEXED_STENOTIC, config=EnvConfig(unsafe_force_n=1000.0))
    obs, info = env.reset(seed=0)
    policy = CentrelinePolicy(env.anatomy, env.config)
    terminated = truncated = False
    while info["checkpoint_index"] < 3 and not (terminated or truncated):
        obs, _, terminated, truncated, info = env.step(policy(obs))
    assert info["checkpoint_index"] == 3
    for _ in range(300):
        obs, _, terminated, truncated, info = env.step(np.array([1.0, 0, 0, 0, 0]))
        assert env.sim.tissue_depth() < 3 * MM or terminated
        if terminated or truncated:
            break
    assert info["outcome"] in ("false_passage", "perforation")
    event = info["failure"]
    assert event["kind"] == info["outcome"] and event["region"] in ("cervix", "corpus")
    assert event["criterion"] in ("tip_force", "inside_tissue", "axis_crossing")


# --- the failure monitor and its record ---------------------------------------------------------------------
def test_failure_needs_a_sustained_force_and_is_classified_by_region(default_anatomy):
    mon = FailureMonitor(default_anatomy)
    in_canal = default_anatomy.geometry.point(np.array([0.5 * default_anatomy.geometry.canal_length_m]))[0]
    in_corpus = default_anatomy.checkpoints[-1]
    assert mon.threshold_n == {"cervix": 10.0, "corpus": 15.0}
    # two steps over the threshold, one under: nothing; then three in a row: a false passage on the third
    for f in (11.0, 11.0, 9.0, 11.0, 11.0):
        assert mon.update(0.1, in_canal, f, 0.0, 0) is None
    event = mon.update(0.2, in_canal, 11.0, 0.0, 0)
    assert event is not None and event.kind == "false_passage" and event.criterion == "tip_force"
    assert mon.update(0.3, in_canal, 50.0, 0.0, 0) is None and mon.event is event  # latched
    mon.reset()
    for _ in range(3):
        event = mon.update(0.1, in_corpus, 12.0, 0.0, 0)  # under the corpus's 15 N
    assert event is None
    for _ in range(3):
        event = mon.update(0.1, in_corpus, 15.0, 0.0, 0)
    assert event is not None and event.kind == "perforation" and event.region == "corpus"


def test_failure_outcome_round_trips_through_the_trajectory(tmp_path):
    """A straight ram at the anteflexed stenotic os ends in a false passage, recorded in the trajectory. (The
    anterior ram, +x+z, ended in a perforation until the implicit matrix followed large rotations (issue 16,
    physics/fem.py); it now drags the uterus past the 50 mm runaway stop: "unstable".)"""
    env = CervicalPassageEnv(ANTEFLEXED_STENOTIC, config=EnvConfig(unsafe_force_n=1000.0))
    env.reset(seed=1)
    total, terms_total = 0.0, 0.0
    for _ in range(200):
        _, reward, terminated, truncated, info = env.step(np.array([1.0, 0, 0, 0, 0]))
        total += reward
        terms_total += sum(info[k] for k in ("reward_checkpoint", "reward_force", "reward_time", "reward_distance"))
        if terminated or truncated:
            break
    assert terminated and info["outcome"] in ("false_passage", "perforation")
    assert total == pytest.approx(terms_total)
    path = env.unwrapped.trajectory.save(tmp_path / "t.npz")
    back = Trajectory.load(path)
    assert back.outcome == info["outcome"] and not back.success
    assert back.metadata["failure"]["kind"] == info["outcome"]


def test_checkpoints_count_in_order_along_the_canal(default_anatomy):
    """The scripted passage counts every checkpoint, one at a time, in order."""
    env = CervicalPassageEnv()
    obs, info = env.reset(seed=0)
    policy = CentrelinePolicy(env.anatomy, env.config)
    seen = [0]
    for _ in range(600):
        obs, _, terminated, truncated, info = env.step(policy(obs))
        if info["checkpoint_index"] != seen[-1]:
            seen.append(info["checkpoint_index"])
        if terminated or truncated:
            break
    assert info["outcome"] == "success"
    assert seen == list(range(len(default_anatomy.checkpoints) + 1))
    assert env.unwrapped.trajectory.metadata.get("failure") is None


def test_failure_thresholds_are_validated_anatomy_fields():
    from hysteroguide.anatomy import AnatomyError

    with pytest.raises(AnatomyError, match="cervix_failure_force_n"):
        AnatomyParams(cervix_failure_force_n=1.0)
    assert build_anatomy(AnatomyParams(corpus_failure_force_n=20.0)).params.corpus_failure_force_n == 20.0
