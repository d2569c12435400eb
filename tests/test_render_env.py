"""The endoscope camera in the env (render_mode="endoscope", the user observation, the cache keys) and
``hysteroguide play --video``: real renders of the small anatomy, skipped only where EGL is unavailable."""

from __future__ import annotations

import dataclasses
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import hysteroguide  # noqa: F401  (registers the envs)
from hysteroguide.envs import ENV_ID, USER_ENV_ID, EnvConfig
from hysteroguide.envs.cervical_passage import CM, CervicalPassageEnv, angles_from_axis
from hysteroguide.envs.config import CAMERA_FIELDS


# --- the env ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("env_id, kwargs", [(ENV_ID, {"render_mode": "endoscope"}), (USER_ENV_ID, {})])
def test_check_env_is_clean_for_both_ids(env_id, kwargs, small_params, gl):
    env = gym.make(env_id, anatomy=small_params, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    ours = [w for w in caught if "gymnasium" in str(w.filename) or "hysteroguide" in str(w.filename)]
    assert not ours, [str(w.message) for w in ours]
    env.close()


def test_render_mode_endoscope_returns_the_camera_image(small_params, gl):
    env = CervicalPassageEnv(small_params, render_mode="endoscope", config=EnvConfig(camera_resolution_px=96))
    env.reset(seed=0)
    img = env.render()
    assert img.shape == (96, 96, 3) and img.dtype == np.uint8 and img.std() > 0
    np.testing.assert_array_equal(img, env.endoscope_frame().rgb)
    env.close()


def _user_env(params, **config):
    return CervicalPassageEnv(params, observation_mode="user", config=EnvConfig(**config))


def test_user_observation_layout(small_params, gl):
    env = _user_env(small_params, camera_image="depth", camera_observation_px=80)
    obs, _ = env.reset(seed=3)
    assert set(obs) == {"image", "pose", "force"} and env.observation_space.contains(obs)
    assert obs["image"].shape == (80, 80, 1) and obs["image"].dtype == np.float32
    pose = env.sim.scope_pose()
    pitch, yaw = angles_from_axis(pose.axis)
    np.testing.assert_allclose(obs["pose"], np.r_[(pose.tip_position - env.anatomy.external_os) / CM, 0, pitch, yaw],
                               atol=1e-6)
    obs, *_ = env.step(np.array([1.0, 0, 0, 0, 0]))
    np.testing.assert_allclose(obs["force"], env.sim.last_force, atol=1e-6)
    env.close()


def _rollout(env, seed, actions, move_checkpoints_m=None):
    obs, _ = env.reset(seed=seed)
    if move_checkpoints_m is not None:
        a = env.anatomy
        env.anatomy = dataclasses.replace(a, checkpoints=a.checkpoints + move_checkpoints_m)
    out, rewards = [obs], []
    for act in actions:
        obs, r, *_ = env.step(act)
        out.append(obs)
        rewards.append(r)
    return out, rewards


def test_the_user_observation_holds_no_checkpoint_information(small_params, gl):
    actions = [np.array([1.0, 0.0, 0.1, 0.0, 0.0])] * 12
    shift = np.array([2e-3, -1e-3, 1.5e-3])
    user = _user_env(small_params)
    base, r_base = _rollout(user, 5, actions)
    moved, r_moved = _rollout(user, 5, actions, shift)
    for a, b in zip(base, moved, strict=True):
        for k in ("image", "pose", "force"):
            np.testing.assert_array_equal(a[k], b[k])
    assert r_base != r_moved  # the checkpoints still shape the reward
    paper = CervicalPassageEnv(small_params)  # control: the paper state does hold them (the target vector)
    p_base, _ = _rollout(paper, 5, actions)
    p_moved, _ = _rollout(paper, 5, actions, shift)
    assert not np.array_equal(p_base[-1][6:9], p_moved[-1][6:9])
    np.testing.assert_array_equal(p_base[-1][:6], p_moved[-1][:6])
    user.close()


def test_the_paper_observation_is_unchanged_by_the_camera(small_params, gl):
    actions = [np.array([0.8, 0.0, 0.2, 0.1, -0.1])] * 10
    plain, _ = _rollout(CervicalPassageEnv(small_params), 7, actions)
    cam_env = CervicalPassageEnv(small_params, render_mode="endoscope",
                                 config=EnvConfig(camera_resolution_px=64, camera_fov_deg=60.0, camera_optics_deg=0.0))
    obs, _ = cam_env.reset(seed=7)
    other = [obs]
    for act in actions:
        cam_env.render()
        obs, *_ = cam_env.step(act)
        other.append(obs)
    assert cam_env.observation_space == CervicalPassageEnv(small_params).observation_space
    for a, b in zip(plain, other, strict=True):
        assert a.dtype == np.float32 and a.shape == (12,) and a.tobytes() == b.tobytes()
    cam_env.close()


def test_user_env_settings_round_trip(small_params, gl):
    from hysteroguide.envs.settings import env_from_settings, env_settings

    env = _user_env(small_params, camera_observation_px=72)
    s = env_settings(env)
    assert s["observation_mode"] == "user" and s["env_config"]["camera_observation_px"] == 72
    again = env_from_settings(s)
    assert again.observation_mode == "user" and again.observation_space == env.observation_space
    assert "observation_mode" not in env_settings(CervicalPassageEnv(small_params))
    env.close()
    again.close()


def test_the_cache_keys_ignore_the_camera(monkeypatch):
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.envs import config as config_module
    from hysteroguide.evaluation.defaults import default_policy_path
    from hysteroguide.experts import generate
    from hysteroguide.experts.trials import expert_config

    before = EnvConfig().to_dict()
    assert set(before) - set(EnvConfig().key_dict()) == set(CAMERA_FIELDS)
    # the fields before issue 15, exactly: a new field must be a camera field or change the keys on purpose (issue
    # 13's workspace did: it changes the physics of an attempt that reaches it)
    assert list(EnvConfig().key_dict()) == ["frame_skip", "max_episode_time_s", "max_translation_mm_s",
                                            "max_rotation_deg_s", "unsafe_force_n", "checkpoint_window_mm",
                                            "checkpoint_tolerance_mm", "reset_noise_mm", "reset_noise_deg",
                                            "workspace", "tissue", "tissue_set"]
    params = AnatomyParams()
    demos, policy = generate.default_demos_root(params), default_policy_path(params)
    camera = {"camera_resolution_px": 64, "camera_observation_px": 96, "camera_fov_deg": 60.0,
              "camera_optics_deg": 0.0, "camera_image": "depth"}
    monkeypatch.setattr(generate, "expert_config", lambda: dataclasses.replace(expert_config(), **camera))
    real = config_module.EnvConfig
    monkeypatch.setattr(config_module, "EnvConfig", lambda **kw: real(**{**camera, **kw}))
    assert config_module.EnvConfig().camera_fov_deg == 60.0
    assert generate.default_demos_root(params) == demos and default_policy_path(params) == policy


# --- hysteroguide play --video ----------------------------------------------------------------------------
SMALL_SET = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
             "--set", "target_visual_faces=4000"]


@pytest.fixture(scope="module")
def short_policy(small_params, tmp_path_factory):
    """A real (untrained) policy file whose env ends after 1 s (30 control steps)."""
    import torch

    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.agents.policy import save_policy
    from hysteroguide.envs.settings import env_settings

    torch.manual_seed(0)
    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=1.0))
    path = tmp_path_factory.mktemp("policy") / "policy.pt"
    save_policy(path, TanhGaussianPolicy(12, 5, (16, 16)), obs_dim=12, act_dim=5, hidden_sizes=(16, 16),
                log_std_bounds=(-20.0, 2.0), env_settings=env_settings(env))
    return path


def test_play_writes_the_first_episode_as_a_gif(short_policy, tmp_path, gl):
    from PIL import Image
    from typer.testing import CliRunner

    from hysteroguide.cli import app

    out = tmp_path / "clips" / "first.gif"
    res = CliRunner().invoke(app, ["play", "--policy", str(short_policy), "--episodes", "2", "--video", str(out),
                                   *SMALL_SET])
    assert res.exit_code == 0, res.output
    assert "31 frames" in res.output  # the reset and 30 control steps of the first episode
    with Image.open(out) as gif:
        assert gif.format == "GIF" and gif.n_frames == 16  # 15 frames/s: every second 30 Hz frame
        assert gif.size == (256 + 384, 256)
        gif.seek(0)
        left = np.asarray(gif.convert("RGB"))[:, :256]
        assert left.std() > 5  # the endoscope view, not a blank
    assert [p.name for p in out.parent.iterdir()] == ["first.gif"]  # nothing left beside it


@pytest.mark.parametrize("name, message", [("clip.avi", "must end in .gif or .mp4"), ("adir.gif", "is a folder"),
                                           ("afile/clip.gif", "is not a folder")])
def test_play_refuses_bad_video_paths_and_changes_nothing(short_policy, tmp_path, name, message):
    from typer.testing import CliRunner

    from hysteroguide.cli import app

    (tmp_path / "adir.gif").mkdir()
    (tmp_path / "afile").write_text("keep")
    before = sorted(p.name for p in tmp_path.iterdir())
    res = CliRunner().invoke(app, ["play", "--policy", str(short_policy), "--video", str(tmp_path / name),
                                   *SMALL_SET])
    assert res.exit_code == 2 and message in res.output and len(res.output.strip().splitlines()) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == before and (tmp_path / "afile").read_text() == "keep"


def test_mp4_without_ffmpeg_is_a_one_line_error(short_policy, tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from hysteroguide.cli import app
    from hysteroguide.report import video

    monkeypatch.setattr(video.shutil, "which", lambda name: None)
    res = CliRunner().invoke(app, ["play", "--policy", str(short_policy), "--video", str(tmp_path / "a.mp4")])
    assert res.exit_code == 2 and "needs ffmpeg" in res.output and not (tmp_path / "a.mp4").exists()
