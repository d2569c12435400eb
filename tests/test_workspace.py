"""The workspace of the hand / haptic device (issue 13): the clip itself, the env under extreme actions, the old
behaviour when it is off, the settings that carry it, and the expert cohort inside it."""

from __future__ import annotations

import dataclasses
import json
import math
import tomllib

import numpy as np
import pytest

from hysteroguide.anatomy import AnatomyParams
from hysteroguide.anatomy.bank import SPLITS, plan_split
from hysteroguide.anatomy.geometry import CanalGeometry
from hysteroguide.envs.cervical_passage import OBS_POSITION_LIMIT_CM, CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig
from hysteroguide.envs.scripted import CentrelinePolicy
from hysteroguide.envs.settings import env_from_settings, env_settings
from hysteroguide.envs.workspace import DEVICE_STROKE_MM, Workspace, clip_command
from hysteroguide.experts.cohort import EXPERTS
from hysteroguide.experts.trials import expert_config, run_trial
from hysteroguide.trajectory import Trajectory

COARSE = {"target_tetrahedra": 500, "target_collision_triangles": 1500, "target_visual_faces": 4000}


@pytest.fixture(scope="module")
def workspace() -> Workspace:
    return Workspace.for_geometry(CanalGeometry.from_params(AnatomyParams()))


def _angles(axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.arctan2(axes[:, 2], np.hypot(axes[:, 0], axes[:, 1])), np.arctan2(axes[:, 1], axes[:, 0])


def test_commands_inside_are_unchanged_and_outside_are_clipped(workspace):
    ws = workspace
    lo, hi = np.asarray(ws.low_m), np.asarray(ws.high_m)
    rng = np.random.default_rng(0)
    for _ in range(200):
        tip = rng.uniform(lo, hi)
        pitch, yaw = rng.uniform(-ws.max_pitch_rad, ws.max_pitch_rad), rng.uniform(-ws.max_yaw_rad, ws.max_yaw_rad)
        out = clip_command(ws, tip, pitch, yaw)
        assert not out.clipped and ws.contains(tip, pitch, yaw)
        np.testing.assert_array_equal(out.tip_m, tip)  # exact: inside, the clip is the identity
        assert out.pitch_rad == pitch and out.yaw_rad == yaw
    for corner in (lo, hi):  # the faces themselves are inside
        assert not clip_command(ws, corner, ws.max_pitch_rad, -ws.max_yaw_rad).clipped
    for _ in range(200):
        tip = rng.uniform(lo - 0.1, hi + 0.1)
        pitch, yaw = rng.uniform(-3.0, 3.0, 2)
        out = clip_command(ws, tip, pitch, yaw)
        np.testing.assert_array_equal(out.tip_m, np.clip(tip, lo, hi))  # the nearest point of the box
        assert out.pitch_rad == np.clip(pitch, -ws.max_pitch_rad, ws.max_pitch_rad)
        assert out.yaw_rad == np.clip(yaw, -ws.max_yaw_rad, ws.max_yaw_rad)
        assert ws.contains(out.tip_m, out.pitch_rad, out.yaw_rad)
        assert out.clipped == (not ws.contains(tip, pitch, yaw))
    out = clip_command(ws, np.array([-0.5, 0.0, 0.01]), 0.0, 0.0)  # pulled far out: onto the vaginal face only
    np.testing.assert_array_equal(out.tip_m, [lo[0], 0.0, 0.01])
    assert out.clipped
    assert Workspace.from_dict(json.loads(json.dumps(ws.to_dict()))) == ws
    with pytest.raises(ValueError, match="below high_m"):
        Workspace((0.0, 0.0, 0.0), (0.1, 0.0, 0.1))


def test_the_default_workspace_reaches_from_outside_the_introitus_past_the_fundus(workspace):
    ws = workspace
    np.testing.assert_allclose(ws.low_m, [-0.0827, -0.0435, -0.0402], atol=1e-4)  # introitus 62.7 mm + 20 mm
    np.testing.assert_allclose(ws.high_m, [0.0726, 0.0435, 0.0698], atol=1e-4)  # z: the device's 110 mm
    assert ws.size_m[2] == pytest.approx(0.110)
    assert ws.max_pitch_rad == 1.5 and ws.max_yaw_rad == pytest.approx(math.radians(70.0))
    assert ws.diagonal_m == pytest.approx(0.209, abs=1e-3)  # bounds the distance term: >= -0.4 x 20.9 per step


@pytest.mark.parametrize("split", SPLITS)
def test_every_bank_anatomy_has_a_workspace_inside_the_device_and_the_observation(split):
    """Built from the geometry alone (no mesh): the canal to past the last checkpoint, the cavity and the start
    lie inside with room; the box fits the device's strokes and the observation's position bound."""
    assert 0.16 + 0.02 < OBS_POSITION_LIMIT_CM * 1e-2  # room for the coupling's lag: the clip is never reached
    for entry in plan_split(split):
        geo = CanalGeometry.from_params(entry.params)
        ws = Workspace.for_geometry(geo)
        assert np.all(ws.size_m <= np.asarray(DEVICE_STROKE_MM) * 1e-3 + 1e-12), entry.index
        assert np.all(np.abs(ws.low_m) <= 0.16) and np.all(np.abs(ws.high_m) <= 0.16), entry.index
        assert ws.margin_m(np.array([-6e-3, 0.0, 0.0])) >= 14e-3, entry.index  # the start pose
        s = np.linspace(0.0, geo.checkpoint_arclengths()[-1] + 5e-3, 100)  # the experts' path and beyond
        assert min(ws.margin_m(p) for p in geo.point(s)) >= 10e-3, entry.index
        assert ws.margin_m(geo.cavity_centre) >= 10e-3, entry.index


def test_extreme_actions_never_leave_the_workspace_and_the_observation_stays_in_bounds(small_params, tmp_path):
    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=6.0, unsafe_force_n=1000.0))
    ws = env.workspace
    lo, hi = np.asarray(ws.low_m), np.asarray(ws.high_m)
    rng = np.random.default_rng(1)
    policies = {
        "out and up": lambda t: np.array([-1.0, 1.0, 1.0, 1.0, 1.0]),
        "in and down": lambda t: np.array([1.0, -1.0, -1.0, -1.0, -1.0]),
        "bang-bang": lambda t: rng.choice([-1.0, 1.0], 5),
    }
    for k, (name, policy) in enumerate(policies.items()):
        obs, _ = env.reset(seed=k)
        clipped = 0
        while True:
            obs, _, term, trunc, info = env.step(policy(0))
            clipped += info["workspace_clipped"]
            assert ws.contains(env._cmd_tip, env._cmd_pitch, env._cmd_yaw), name  # the integrated command, exactly
            assert env.observation_space.contains(obs), (name, obs)
            assert np.all(np.abs(obs[:3]) < OBS_POSITION_LIMIT_CM) and np.all(np.abs(obs[6:9]) < OBS_POSITION_LIMIT_CM)
            assert np.all(obs[:3] >= lo * 100 - 1.0) and np.all(obs[:3] <= hi * 100 + 1.0)  # the tip: lag < 1 cm
            if term or trunc:
                break
        traj = env.trajectory  # the physics-rate command interpolates two inside ones: inside up to rounding
        assert np.all(traj.command_tip_m >= lo - 1e-12) and np.all(traj.command_tip_m <= hi + 1e-12), name
        pitch, yaw = _angles(traj.command_axis)
        assert np.all(np.abs(pitch) <= ws.max_pitch_rad + 1e-9) and np.all(np.abs(yaw) <= ws.max_yaw_rad + 1e-9)
        assert traj.metadata["workspace_clipped_steps"] == clipped, name
        if name == "out and up":  # 180 steps of 1 mm and 0.5°: held in the corner, the angles at their limits
            assert traj.outcome == "time_limit" and clipped > 100
            np.testing.assert_array_equal(traj.command_tip_m[-1], [lo[0], hi[1], hi[2]])
            assert env._cmd_pitch == ws.max_pitch_rad and env._cmd_yaw == ws.max_yaw_rad
    back = Trajectory.load(traj.save(tmp_path / "t.npz"))
    assert Workspace.from_dict(back.metadata["workspace"]) == ws
    assert back.metadata["workspace_clipped_steps"] == clipped and back.metadata["env_config"]["workspace"] is True


def test_off_is_the_old_behaviour(small_params):
    """With ``workspace=False`` the command integrates the actions as before issue 13 (only pitch clipped, to
    ±1.5 rad) and leaves the box; a policy that stays inside gives the same episode, bit for bit, either way."""
    off = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=3.0, workspace=False))
    assert off.workspace is None
    action = np.array([-1.0, 0.5, 0.0, 1.0, -1.0])
    obs, info = off.reset(seed=4)
    start_tip, start_pitch, start_yaw = off._cmd_tip.copy(), off._cmd_pitch, off._cmd_yaw
    n = 0
    while True:
        obs, _, term, trunc, info = off.step(action)
        n += 1
        assert not info["workspace_clipped"]
        if term or trunc:
            break
    step_m, step_rad = off._step_translation_m, off._step_rotation_rad
    tip, pitch, yaw = start_tip.copy(), start_pitch, start_yaw
    for _ in range(n):  # the integrator before issue 13
        tip = tip + action[:3] * step_m
        pitch = float(np.clip(pitch + action[3] * step_rad, -1.5, 1.5))
        yaw = yaw + action[4] * step_rad
    np.testing.assert_array_equal(off._cmd_tip, tip)
    assert off._cmd_pitch == pitch and off._cmd_yaw == yaw
    assert tip[0] < -0.08  # 90 mm out: beyond where the workspace would have held it
    assert off.trajectory.metadata["workspace"] is None and off.trajectory.metadata["workspace_clipped_steps"] == 0

    on = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=3.0))
    runs = []
    for env in (on, off):
        obs, _ = env.reset(seed=2)
        policy = CentrelinePolicy(env.anatomy)
        observations = [obs]
        while True:
            obs, _, term, trunc, _ = env.step(policy(obs))
            observations.append(obs)
            if term or trunc:
                break
        runs.append((np.array(observations), env.trajectory))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    for key, value in runs[0][1].arrays().items():
        np.testing.assert_array_equal(value, runs[1][1].arrays()[key], err_msg=key)
    assert runs[0][1].metadata["workspace_clipped_steps"] == 0


def test_the_setting_round_trips_and_old_settings_load_with_the_default(small_params):
    from hysteroguide.experiments.spec import parse_sweep

    off = CervicalPassageEnv(small_params, config=EnvConfig(workspace=False))
    settings = json.loads(json.dumps(env_settings(off)))
    assert settings["env_config"]["workspace"] is False
    assert env_from_settings(settings).config == off.config
    old = {**settings, "env_config": {k: v for k, v in settings["env_config"].items() if k != "workspace"}}
    rebuilt = env_from_settings(old)  # written before issue 13: the default (on)
    assert rebuilt.config.workspace is True and rebuilt.workspace == Workspace.for_geometry(rebuilt.anatomy.geometry)
    assert EnvConfig().key_dict()["workspace"] is True  # it changes the physics outside the box: in cache keys
    with pytest.raises(ValueError, match="workspace='yes' must be true or false"):
        EnvConfig(workspace="yes")
    sweep = parse_sweep(tomllib.loads('episodes = 1\n[parameters]\n"env.workspace" = [true, false]\n'))
    assert [t.env["workspace"] for t in sweep.trials()] == [True, False]


def _expert_trial_checks(env_on, env_off, expert: int, trial: int) -> dict[str, float]:
    """One expert trial with the workspace on and off: the same episode, bit for bit, never clipped; the margins."""
    on, off = run_trial(env_on, expert, trial, seed=0), run_trial(env_off, expert, trial, seed=0)
    assert on.outcome == off.outcome == "success", (EXPERTS[expert].name, on.outcome, off.outcome)
    np.testing.assert_array_equal(on.actions, off.actions)
    np.testing.assert_array_equal(on.observations, off.observations)
    np.testing.assert_array_equal(on.trajectory.force_n, off.trajectory.force_n)
    traj, ws = on.trajectory, env_on.workspace
    assert traj.metadata["workspace_clipped_steps"] == 0
    pitch, yaw = _angles(traj.command_axis)
    return {"tip_mm": 1e3 * min(ws.margin_m(p) for p in traj.command_tip_m),
            "pitch_deg": math.degrees(ws.max_pitch_rad - np.abs(pitch).max()),
            "yaw_deg": math.degrees(ws.max_yaw_rad - np.abs(yaw).max())}


def test_expert_trials_stay_inside_the_workspace_on_the_default_anatomy(small_params):
    """The default anatomy's geometry (coarse meshes): the commanded tip stays >= 35 mm from every face (measured
    39.5-40.1 mm over 2 trials of each of the 5 experts, nearest the posterior face; 41.5-42.4 mm laterally and
    past the fundus), the pitch >= 45° and the yaw >= 60° from their limits (measured at most 38° and 8°)."""
    on = CervicalPassageEnv(small_params, config=expert_config())
    off = CervicalPassageEnv(small_params, config=dataclasses.replace(expert_config(), workspace=False))
    for name in ("steady", "brisk", "tremulous"):
        m = _expert_trial_checks(on, off, [e.name for e in EXPERTS].index(name), 0)
        assert m["tip_mm"] >= 35.0 and m["pitch_deg"] >= 45.0 and m["yaw_deg"] >= 60.0, (name, m)


def test_expert_trials_stay_inside_the_workspace_on_the_steepest_bank_anatomies():
    """The test split's most anteflexed (uterocervical angle 92°: the experts' pitch reaches 72°, 14° inside the
    1.5 rad limit; ±70° would have clipped it) and most retroflexed (209°) anatomies, coarse meshes."""
    entries = plan_split("test")
    steep = [min(entries, key=lambda e: e.params.flexion_angle_deg),
             max(entries, key=lambda e: e.params.flexion_angle_deg)]
    brisk = [e.name for e in EXPERTS].index("brisk")
    for entry in steep:
        params = entry.params.replace(**COARSE)
        on = CervicalPassageEnv(params, config=expert_config())
        off = CervicalPassageEnv(params, config=dataclasses.replace(expert_config(), workspace=False))
        m = _expert_trial_checks(on, off, brisk, 0)
        assert m["tip_mm"] >= 15.0 and m["pitch_deg"] >= 5.0 and m["yaw_deg"] >= 30.0, (entry.index, m)
