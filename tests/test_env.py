"""The Gymnasium contract of CervicalPassage-v0, its reward, episode ends, determinism and Trajectory."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import hysteroguide  # noqa: F401  (registers the env)
from hysteroguide.anatomy import AnatomyError
from hysteroguide.envs import ENV_ID, AnatomyRandomization, EnvConfig, RewardWeights
from hysteroguide.envs.cervical_passage import CervicalPassageEnv, angles_from_axis, axis_from_angles
from hysteroguide.envs.scripted import CentrelinePolicy
from hysteroguide.trajectory import Trajectory, TrajectoryError


@pytest.fixture(scope="module")
def env(small_params):
    e = CervicalPassageEnv(small_params)
    yield e
    e.close()


def _run(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    out = {"obs": [obs], "rewards": [], "infos": []}
    while True:
        obs, r, term, trunc, info = env.step(policy(obs))
        out["obs"].append(obs)
        out["rewards"].append(r)
        out["infos"].append(info)
        if term or trunc:
            return out, term, trunc


def test_registered_with_the_paper_time_limit():
    spec = gym.spec(ENV_ID)
    assert spec.max_episode_steps == 600  # 20 s at 30 Hz


def test_check_env_passes_without_warnings(env):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, skip_render_check=True)
    ours = [w for w in caught if "gymnasium" in str(w.filename) or "hysteroguide" in str(w.filename)]
    assert not ours, [str(w.message) for w in ours]


def test_render_returns_an_image(small_params):
    e = CervicalPassageEnv(small_params, render_mode="rgb_array")
    e.reset(seed=0)
    img = e.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3 and img.std() > 0


def test_reward_is_exactly_the_sum_of_its_terms(env):
    rng = np.random.default_rng(0)
    env.reset(seed=3)
    for _ in range(40):
        _, r, term, trunc, info = env.step(rng.uniform(-1, 1, 5))
        terms = [info["reward_checkpoint"], info["reward_force"], info["reward_time"], info["reward_distance"]]
        assert r == terms[0] + terms[1] + terms[2] + terms[3]
        assert info["reward_force"] <= 0 and info["reward_time"] < 0 and info["reward_distance"] <= 0
        if term or trunc:
            break


def test_reward_terms_follow_the_weights(small_params):
    w = RewardWeights(checkpoint=100.0, force=0.0, time=3.0, distance=1.0)
    e = CervicalPassageEnv(small_params, reward_weights=w)
    obs, _ = e.reset(seed=0)
    _, _, _, _, info = e.step(np.zeros(5))
    assert info["reward_time"] == pytest.approx(-3.0 * 5 / 150)
    target_cm = np.linalg.norm(e.step(np.zeros(5))[0][6:9])
    assert e.step(np.zeros(5))[4]["reward_distance"] == pytest.approx(-1.0 * target_cm, rel=1e-3)
    with pytest.raises(ValueError, match="RewardWeights.force"):
        RewardWeights(force=-1.0)


def test_scripted_centreline_policy_succeeds(env, small_anatomy):
    policy = CentrelinePolicy(env.anatomy)
    run, term, trunc = _run(env, policy, seed=1)
    info = run["infos"][-1]
    assert term and not trunc
    assert info["outcome"] == "success"
    assert info["checkpoint_index"] == len(small_anatomy.checkpoints)
    assert sum(i["reward_checkpoint"] for i in run["infos"]) == 200.0 * len(small_anatomy.checkpoints)
    traj = env.unwrapped.trajectory
    assert traj.outcome == "success" and traj.n_steps == 5 * len(run["rewards"])
    assert len(traj.actions) == len(run["rewards"])
    assert np.all(np.diff(traj.checkpoint_index) >= 0)
    assert traj.metadata["seed"] == 1 and traj.metadata["anatomy"]["target_tetrahedra"] == 500


def test_the_last_checkpoint_is_paid_only_with_success(small_params, monkeypatch):
    """A tip that passes the last checkpoint within a control step and slips back before it ends: not paid, not
    a success, and the target still points at it (judged at a physics step, it was paid, and left the agent no
    target: the late stalls of issue 13)."""
    env = CervicalPassageEnv(small_params)
    policy = CentrelinePolicy(env.anatomy)
    obs, info = env.reset(seed=1)
    n = len(env.anatomy.checkpoints)
    while info["checkpoint_index"] < n - 1:
        obs, _, term, trunc, info = env.step(policy(obs))
        assert not (term or trunc)
    sim, geo = env.sim, env.anatomy.geometry
    past = geo.point(np.array([env.anatomy.checkpoint_arclength_m[-1] + 1e-3]))[0]  # in the cavity, past it
    assert geo.cavity_level(past[None])[0] < 1.0
    real_step, calls = sim.step, []

    def slips_back(cmd):  # the first physics steps report the tip past the checkpoint; the step ends where it is
        res = real_step(cmd)
        calls.append(1)
        return res._replace(tip_position=past) if len(calls) < env.config.frame_skip else res

    monkeypatch.setattr(sim, "step", slips_back)
    obs, reward, term, trunc, info = env.step(np.zeros(5, np.float32))
    assert len(calls) == env.config.frame_skip and not term and info["outcome"] == "running"
    assert info["reward_checkpoint"] == 0.0 and info["checkpoint_index"] == n - 1
    assert np.linalg.norm(obs[6:9]) > 0  # the target vector still points at the last checkpoint
    monkeypatch.undo()
    while not (term or trunc):  # and the scripted passage still ends in success, paid once
        obs, reward, term, trunc, info = env.step(policy(obs))
    assert info["outcome"] == "success" and info["checkpoint_index"] == n
    assert env.trajectory.checkpoint_index[-1] == n
    env.close()


def test_same_seed_same_episode(env):
    rng_actions = np.random.default_rng(7).uniform(-1, 1, (60, 5))
    results = []
    for _ in range(2):
        obs, _ = env.reset(seed=11)
        seq = [obs]
        rew = []
        for a in rng_actions:
            obs, r, term, trunc, _ = env.step(a)
            seq.append(obs)
            rew.append(r)
            if term or trunc:
                break
        results.append((np.array(seq), np.array(rew), env.unwrapped.current_trajectory()))
    (o1, r1, t1), (o2, r2, t2) = results
    np.testing.assert_array_equal(o1, o2)
    np.testing.assert_array_equal(r1, r2)
    for key, value in t1.arrays().items():
        np.testing.assert_array_equal(value, t2.arrays()[key], err_msg=key)
    o3, _ = env.reset(seed=12)
    assert not np.array_equal(o3, o1[0])  # the start pose noise comes from the seed


def test_observation_layout(env):
    obs, info = env.reset(seed=0)
    tip = info["tip_position_m"]
    np.testing.assert_allclose(obs[:3], tip * 100, atol=1e-5)  # cm
    assert obs[3] == 0.0  # roll of the axisymmetric scope
    np.testing.assert_allclose(obs[6:9], (env.anatomy.checkpoints[0] - tip) * 100, atol=1e-5)
    np.testing.assert_array_equal(obs[9:], np.zeros(3))
    for pitch, yaw in ((0.3, -0.2), (-1.0, 2.5)):
        assert angles_from_axis(axis_from_angles(pitch, yaw)) == pytest.approx((pitch, yaw))


def test_nan_action_raises_and_out_of_range_is_clipped(env):
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action .* contains NaN or inf"):
        env.step(np.array([0.0, np.nan, 0.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(4))
    env.reset(seed=0)
    o_big = env.step(np.full(5, 7.0))[0]
    env.reset(seed=0)
    o_one = env.step(np.ones(5))[0]
    np.testing.assert_array_equal(o_big, o_one)


def test_unsafe_force_terminates(small_params):
    e = CervicalPassageEnv(small_params, config=EnvConfig(unsafe_force_n=0.05))
    run, term, trunc = _run(e, CentrelinePolicy(e.anatomy), seed=0)
    assert term and not trunc and run["infos"][-1]["outcome"] == "unsafe_force"
    assert np.linalg.norm(e.trajectory.force_n[-1]) > 0.05
    with pytest.raises(RuntimeError, match="reset"):
        e.step(np.zeros(5))


def test_time_limit_truncates(small_params):
    e = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=0.5))
    run, term, trunc = _run(e, lambda obs: np.zeros(5), seed=0)
    assert trunc and not term and run["infos"][-1]["outcome"] == "time_limit"
    assert len(run["rewards"]) == 15  # 0.5 s at 30 Hz
    assert e.trajectory.outcome == "time_limit"


def test_instability_ends_the_episode_instead_of_raising(env):
    env.reset(seed=0)
    env.unwrapped.sim.fem.v[0] = np.inf
    _, _, term, trunc, info = env.step(np.zeros(5))
    assert term and info["outcome"] == "unstable"
    assert "non-finite" in info["unstable_reason"] or "nan" in info["unstable_reason"].lower(), info
    assert env.unwrapped.trajectory.metadata["unstable_reason"] == info["unstable_reason"]
    env.reset(seed=0)
    assert env.step(np.zeros(5))[4]["unstable_reason"] is None


def test_randomization_draws_from_the_env_rng(small_params):
    rnd = AnatomyRandomization({"friction_coefficient": (0.02, 0.1), "loss_tangent": (0.3, 0.5)})
    e = CervicalPassageEnv(small_params, randomization=rnd)
    e.reset(seed=5)
    a = e.anatomy.params
    e.reset(seed=5)
    assert e.anatomy.params == a
    e.reset(seed=6)
    assert e.anatomy.params != a
    assert 0.02 <= e.anatomy.params.friction_coefficient <= 0.1
    with pytest.raises(AnatomyError, match=r"within \[90, 210\]"):
        AnatomyRandomization({"flexion_angle_deg": (60.0, 120.0)})


def test_trajectory_round_trip_and_corrupt_file(env, tmp_path):
    run, _, _ = _run(env, CentrelinePolicy(env.anatomy), seed=2)
    traj = env.trajectory
    path = traj.save(tmp_path / "t.npz")
    back = Trajectory.load(path)
    assert back.outcome == traj.outcome and back.metadata["seed"] == 2
    for key, value in traj.arrays().items():
        np.testing.assert_array_equal(value, back.arrays()[key])
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a zip file")
    with pytest.raises(TrajectoryError, match="bad.npz: not a readable trajectory file"):
        Trajectory.load(bad)
    with pytest.raises(TrajectoryError, match="missing.npz: file not found"):
        Trajectory.load(tmp_path / "missing.npz")


def test_async_vector_env_runs(small_params):
    envs = gym.vector.AsyncVectorEnv([lambda: gym.make(ENV_ID, anatomy=small_params)] * 2)
    try:
        obs, _ = envs.reset(seed=[0, 1])
        assert obs.shape == (2, 12)
        for _ in range(5):
            obs, r, term, trunc, _ = envs.step(envs.action_space.sample())
        assert np.isfinite(obs).all() and r.shape == (2,)
    finally:
        envs.close()


def test_stable_baselines3_sac_learns_unmodified(small_params):
    sb3 = pytest.importorskip("stable_baselines3")
    env = gym.make(ENV_ID, anatomy=small_params)
    model = sb3.SAC("MlpPolicy", env, learning_starts=100, seed=0, device="cpu")
    model.learn(300)
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert env.action_space.contains(action)


def test_random_and_extreme_actions_on_bank_anatomies():
    """10^4 env steps of random, bang-bang (+-1) and alternating actions over anatomies drawn from the bank's
    distribution (coarse meshes): no exception out of step, no NaN in observations or rewards; a blow-up would end
    the episode as "unstable" with its reason."""
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.anatomy.distribution import AnatomyDistribution

    coarse = AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)
    rng = np.random.default_rng(17)
    anatomies = [AnatomyDistribution().sample(rng, base=coarse) for _ in range(4)]
    policies = {
        "random": lambda t: rng.uniform(-1.0, 1.0, 5),
        "bang-bang": lambda t: rng.choice([-1.0, 1.0], 5),
        "alternating": lambda t: np.full(5, 1.0 if t % 2 else -1.0),
        "ram": lambda t: np.array([1.0, 0.0, 0.0, 1.0, -1.0]),
    }
    steps, outcomes = 0, []
    for k, params in enumerate(anatomies):
        env = CervicalPassageEnv(params, config=EnvConfig(max_episode_time_s=4.0, unsafe_force_n=1000.0))
        for j, (name, policy) in enumerate(policies.items()):
            obs, _ = env.reset(seed=100 * k + j)
            for t in range(10_000):
                obs, r, term, trunc, info = env.step(policy(t))
                steps += 1
                assert np.isfinite(obs).all() and np.isfinite(r), (k, name, t, info)
                if term or trunc:
                    if info["outcome"] == "unstable":
                        assert info["unstable_reason"], info
                    outcomes.append(info["outcome"])
                    break
            if steps >= 10_000 // len(anatomies) * (k + 1):
                break
        while steps < 10_000 // len(anatomies) * (k + 1):  # fill this anatomy's share with random episodes
            obs, _ = env.reset(seed=int(rng.integers(1 << 30)))
            while True:
                obs, r, term, trunc, info = env.step(rng.uniform(-1.0, 1.0, 5))
                steps += 1
                assert np.isfinite(obs).all() and np.isfinite(r), (k, info)
                if term or trunc:
                    outcomes.append(info["outcome"])
                    break
        env.close()
    assert steps >= 10_000 and outcomes


def test_physics_step_hook_and_commanded_pose(env):
    """``on_physics_step`` sees every physics step of a control step, in order; ``commanded_pose`` is the
    integrated command (a copy)."""
    e = env.unwrapped
    env.reset(seed=3)
    tip0, pitch0, yaw0 = e.commanded_pose
    seen = []
    e.on_physics_step = seen.append
    try:
        env.step(np.array([1.0, 0.0, 0.0, 0.0, 0.0], dtype=np.float32))
    finally:
        e.on_physics_step = None
    assert len(seen) == e.config.frame_skip
    assert [r.time_s for r in seen] == sorted(r.time_s for r in seen)
    assert seen[-1].time_s == pytest.approx(e.sim.time_s)
    tip1, pitch1, yaw1 = e.commanded_pose
    np.testing.assert_allclose(tip1 - tip0, [e.config.max_translation_mm_s * 1e-3 * e.dt, 0.0, 0.0], atol=1e-12)
    assert (pitch1, yaw1) == (pitch0, yaw0)
    tip1[0] += 1.0  # a copy: the env's command is untouched
    assert e.commanded_pose[0][0] != tip1[0]
