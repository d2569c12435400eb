"""The agent on the user observation (issue 15): the CNN encoder's gradients, DrQ's random shift, the uint8 image
buffer, the cohort replayed through the camera, and a tiny fast-user run on the small anatomy (policy file,
resume, play)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from hysteroguide.agents import PRESETS, SAC, PolicyError, Trainer, load_checkpoint, load_policy, read_metrics
from hysteroguide.agents.buffers import Batch, ImageTransitionBuffer
from hysteroguide.agents.config import ConfigError
from hysteroguide.agents.encoders import PixelEncoder, PixelObs, pool_image, random_shift, shift_images
from hysteroguide.cli import app
from hysteroguide.datasets import render_demo_images
from hysteroguide.envs import EnvConfig
from hysteroguide.envs.cervical_passage import CervicalPassageEnv

PX = 64


def pixel_batch(n: int, seed: int = 0) -> Batch:
    g = torch.Generator().manual_seed(seed)

    def obs() -> PixelObs:
        return PixelObs(torch.randint(0, 256, (n, PX, PX, 3), dtype=torch.uint8, generator=g),
                        torch.randn(n, 9, generator=g))

    return Batch(obs(), torch.rand(n, 5, generator=g) * 2 - 1, torch.randn(n, generator=g), obs(), torch.zeros(n))


def user_agent(**sac) -> SAC:
    """The fast-user preset's agent reading the 64 px image as it is (the preset pools it; tests below)."""
    cfg = PRESETS["fast-user"].replace(**{f"sac.{k}": v for k, v in {"image_pool": 1, **sac}.items()})
    return SAC(9, 5, cfg.sac, seed=0, image_shape=(PX, PX, 3))


# --- the encoder --------------------------------------------------------------------------------------------
def test_encoder_output_is_features_then_the_proprio_numbers():
    enc = PixelEncoder((PX, PX, 3), 9, feature_dim=50)
    b = pixel_batch(4)
    z = enc(b.obs)
    assert z.shape == (4, 59) and enc.out_dim == 59
    assert torch.equal(z[:, 50:], b.obs.proprio)  # appended unchanged after the conv trunk
    assert torch.all(z[:, :50].abs() <= 1.0)  # LayerNorm + tanh (SAC-AE)


def test_the_critic_trains_the_encoder_and_the_actor_does_not():
    agent = user_agent()
    losses = agent.modern_losses(pixel_batch(8))
    convs = [p for p in agent.encoder.convs.parameters()]
    g_critic = torch.autograd.grad(losses["critic_loss"], convs, retain_graph=True, allow_unused=True)
    assert all(g is not None and g.abs().sum() > 0 for g in g_critic)
    g_actor = torch.autograd.grad(losses["actor_loss"], convs, retain_graph=True, allow_unused=True)
    assert all(g is None for g in g_actor)
    # the actor's loss still reaches the actor
    g_pi = torch.autograd.grad(losses["actor_loss"], list(agent.policy.parameters()), allow_unused=True)
    assert any(g is not None and g.abs().sum() > 0 for g in g_pi)


def test_one_update_changes_the_conv_weights_and_stays_deterministic():
    a, b = user_agent(batch_size=8), user_agent(batch_size=8)
    before = [p.detach().clone() for p in a.encoder.parameters()]
    batch = pixel_batch(8)
    a.update(batch)
    b.update(batch)
    assert any(not torch.equal(x, p) for x, p in zip(before, a.encoder.parameters(), strict=True))
    assert torch.equal(a.parameters_vector(), b.parameters_vector())


# --- pooling: the encoder reads the image averaged over k x k blocks ------------------------------------------
def test_pooling_is_the_mean_of_each_block_in_the_images_dtype():
    img = np.zeros((2, 8, 8, 3), np.uint8)
    img[0, :4, :4] = 200  # one block bright
    img[0, 4:, 4:, 1] = [[0, 1, 2, 3]] * 4  # a block whose mean is 1.5 in channel 1: rounded to 2
    img[1] = 255
    out = pool_image(img, 4)
    assert out.shape == (2, 2, 2, 3) and out.dtype == np.uint8
    assert np.all(out[0, 0, 0] == 200) and np.all(out[0, 0, 1] == 0) and np.all(out[0, 1, 0] == 0)
    assert out[0, 1, 1].tolist() == [0, 2, 0] and np.all(out[1] == 255)
    depth = np.arange(16, dtype=np.float32).reshape(4, 4, 1)
    assert np.allclose(pool_image(depth, 2)[..., 0], [[2.5, 4.5], [10.5, 12.5]])  # floats are not rounded
    assert pool_image(img, 1) is img
    with pytest.raises(ValueError, match="cannot be pooled"):
        pool_image(img[:, :6], 4)


def test_a_pooling_encoder_reads_the_pooled_image_and_its_spec_keeps_the_pool():
    enc = PixelEncoder((PX, PX, 3), 9, pool=4)
    assert enc.input_shape == (16, 16, 3)
    obs = {"image": np.random.default_rng(0).integers(0, 256, (PX, PX, 3), dtype=np.uint8),
           "pose": np.arange(6, dtype=np.float32), "force": np.ones(3, np.float32)}
    o = enc.observe(obs)
    assert o.image.shape == (1, 16, 16, 3) and np.array_equal(o.image[0].numpy(), pool_image(obs["image"], 4))
    assert enc(o).shape == (1, enc.out_dim)
    again = PixelEncoder.from_spec(enc.spec())
    assert again.pool == 4 and again.input_shape == enc.input_shape
    old = {k: v for k, v in enc.spec().items() if k != "pool"}  # a policy file from before image_pool
    assert PixelEncoder.from_spec(old).pool == 1
    with pytest.raises(ValueError, match="pool"):
        PixelEncoder((PX, PX, 3), 9, pool=3)
    with pytest.raises(ConfigError, match="image_pool"):
        PRESETS["fast-user"].replace(**{"sac.image_pool": 3})


def test_a_pooling_buffer_stores_the_pooled_frames():
    buf = ImageTransitionBuffer(4, (16, 16, 3), torch.uint8, 9, 5, pool=4)
    o0, o1 = _obs(10), _obs(20)
    o1["image"][:4, :4] = 0  # the first block dark
    buf.add(o0, np.zeros(5), 1.0, o1, False)
    b = buf.sample(1, torch.Generator().manual_seed(0))
    assert b.obs.image.shape == (1, 16, 16, 3) and torch.all(b.obs.image == 10)
    assert b.next_obs.image[0, 0, 0, 0] == 0 and b.next_obs.image[0, 1, 1, 0] == 20


# --- DrQ's random shift -----------------------------------------------------------------------------------
def test_a_shift_is_a_translation_with_replicate_padding():
    img = np.arange(2 * 10 * 12 * 3, dtype=np.uint8).reshape(2, 10, 12, 3)
    dy, dx = torch.tensor([2, -4]), torch.tensor([-3, 1])
    out = shift_images(torch.from_numpy(img), dy, dx).numpy()
    pad = 4
    padded = np.pad(img, ((0, 0), (pad, pad), (pad, pad), (0, 0)), mode="edge")
    for k in range(2):
        y, x = pad + int(dy[k]), pad + int(dx[k])
        assert np.array_equal(out[k], padded[k, y:y + 10, x:x + 12])
    assert np.array_equal(out[0, :-2, 3:], img[0, 2:, :-3])  # the interior is the image moved by (2, -3)
    assert out.dtype == np.uint8


def test_random_shifts_are_seeded_and_within_the_pad():
    img = torch.from_numpy(np.random.default_rng(0).integers(0, 256, (16, PX, PX, 3), dtype=np.uint8))
    a = random_shift(img, 4, torch.Generator().manual_seed(3))
    b = random_shift(img, 4, torch.Generator().manual_seed(3))
    c = random_shift(img, 4, torch.Generator().manual_seed(4))
    assert torch.equal(a, b) and not torch.equal(a, c)
    offsets = torch.randint(-4, 5, (2, 16), generator=torch.Generator().manual_seed(3))
    assert torch.equal(a, shift_images(img, offsets[0], offsets[1]))
    assert torch.equal(random_shift(img, 0, torch.Generator()), img)


# --- the image buffer ---------------------------------------------------------------------------------------
def _obs(k: int) -> dict[str, np.ndarray]:
    return {"image": np.full((PX, PX, 3), k, np.uint8), "pose": np.full(6, k, np.float32),
            "force": np.zeros(3, np.float32)}


def test_the_image_buffer_stores_each_frame_once_in_uint8_and_drops_the_oldest():
    buf = ImageTransitionBuffer(6, (PX, PX, 3), torch.uint8, 9, 5, frame_capacity=8)
    for episode in (0, 100):
        for t in range(4):  # 4 steps: 5 frames
            buf.add(_obs(episode + t), np.zeros(5), float(episode + t), _obs(episode + t + 1), t == 3)
    assert buf.frames.dtype == torch.uint8 and buf.frames_written == 10
    # 8 frames: the second episode's 5 and the last 3 of the first, which hold its last 2 transitions
    assert len(buf) == 6 and sorted(buf.observations().image[:, 0, 0, 0].tolist()) == [2, 3, 100, 101, 102, 103]
    b = buf.sample(64, torch.Generator().manual_seed(0))
    # every sampled transition's images are its own: s' is one more than s
    assert torch.equal(b.next_obs.image[:, 0, 0, 0].long(), b.obs.image[:, 0, 0, 0].long() + 1)
    assert torch.equal(b.rew.long(), b.obs.image[:, 0, 0, 0].long())
    again = ImageTransitionBuffer(6, (PX, PX, 3), torch.uint8, 9, 5, frame_capacity=8)
    again.load_state_dict(buf.state_dict())
    c = again.sample(64, torch.Generator().manual_seed(0))
    assert torch.equal(c.obs.image, b.obs.image) and torch.equal(c.act, b.act)


def test_the_image_buffer_keeps_n_step_transitions_frames_apart():
    from hysteroguide.agents.buffers import NStepWriter

    buf = ImageTransitionBuffer(8, (PX, PX, 3), torch.uint8, 9, 5, frame_capacity=18)
    writer = NStepWriter(3, 0.5)
    for t in range(5):  # one truncated episode of 5 steps: rewards t
        for row in writer.push(_obs(t), np.full(5, t / 10), float(t), _obs(t + 1), False, t == 4):
            buf.add(*row[:5], horizon=row[5])
    assert len(buf) == 5
    b = buf.sample(64, torch.Generator().manual_seed(1))
    s0, s1 = b.obs.image[:, 0, 0, 0].long(), b.next_obs.image[:, 0, 0, 0].long()
    # s' is min(t + 3, 5) frames on, the horizon that distance, R the discounted sum of the rewards between
    assert torch.equal(s1, torch.clamp(s0 + 3, max=5)) and torch.equal(b.horizon.long(), s1 - s0)
    assert torch.equal(b.next_obs.proprio[:, 0].long(), s1)
    want = {t: sum(0.5 ** i * (t + i) for i in range(min(3, 5 - t))) for t in range(5)}
    assert b.rew.tolist() == [pytest.approx(want[int(t)]) for t in s0]  # checkpoints: tests/test_n_step.py


def test_n_step_image_demos_index_the_frames_k_steps_on():
    from hysteroguide.agents.buffers import episode_ends, n_step_arrays

    # two recorded episodes, frames 0-3 (3 steps, terminated) and 4-6 (2 steps, truncated)
    obs_frame, next_frame = np.array([0, 1, 2, 4, 5]), np.array([1, 2, 3, 5, 6])
    term, trunc = np.array([0, 0, 1, 0, 0], bool), np.array([0, 0, 0, 0, 1], bool)
    ends = episode_ends(term, trunc, np.array([0, 0, 0, 1, 1]))
    assert ends.tolist() == [False, False, True, False, True]
    o, a, r, nxt, d, k = n_step_arrays(obs_frame, np.zeros((5, 5)), np.ones(5), next_frame, term, ends, 2, 0.5)
    assert o.tolist() == [0, 1, 2, 4, 5] and nxt.tolist() == [2, 3, 3, 6, 6] and k.tolist() == [2, 2, 1, 2, 1]
    assert d.tolist() == [False, True, True, False, False] and r.tolist() == [1.5, 1.5, 1.0, 1.5, 1.0]
    frames = np.arange(7, dtype=np.uint8)[:, None, None, None] * np.ones((1, PX, PX, 3), np.uint8)
    buf = ImageTransitionBuffer.from_frames(frames, np.zeros((7, 9), np.float32), o, nxt, a, r, d, k)
    b = buf.sample(32, torch.Generator().manual_seed(0))
    assert torch.equal(b.next_obs.image[:, 0, 0, 0].long() - b.obs.image[:, 0, 0, 0].long(), b.horizon.long())


# --- demonstrations through the camera ---------------------------------------------------------------------
@pytest.fixture(scope="module")
def demo_images(small_demos, gl):
    _, demos = small_demos
    return render_demo_images(demos, image_px=PX, episodes=[0])


def test_replayed_demo_images_are_the_cameras_images_of_the_stored_states(small_demos, small_params, demo_images):
    from hysteroguide.render import EndoscopeCamera

    _, demos = small_demos
    ep = demos[0]
    d = demo_images
    assert d.images.dtype == np.uint8 and d.images.shape == (ep.n_steps + 1, PX, PX, 3)
    assert len(d) == ep.n_steps and np.array_equal(d.actions, ep.actions) and np.array_equal(d.rewards, ep.rewards)
    assert d.metadata["max_tip_deviation_m"] == 0.0
    # independently: the paper env stepped with the stored actions, its state drawn by a camera of its own
    env = CervicalPassageEnv(small_params)
    cam = EndoscopeCamera(env.anatomy, EnvConfig(camera_observation_px=PX).camera_spec(observation=True))
    stored = ep.load_trajectory()
    env.reset(seed=ep.seed)
    checked = 0
    for t in range(13):
        if t in (0, 4, 12):
            frame = cam.render(env.sim.scope_pose(), nodes=env.sim.node_positions())
            assert np.array_equal(d.images[d.obs_frame[t]], frame.rgb), f"step {t}"
            checked += 1
        env.step(ep.actions[t])
    cam.close()
    assert checked == 3
    np.testing.assert_array_equal(env.current_trajectory().tip_m, stored.tip_m[:len(env.current_trajectory().tip_m)])


# --- a tiny fast-user run ----------------------------------------------------------------------------------
def tiny_user(episodes: int):
    return PRESETS["fast-user"].replace(**{
        "schedule.episodes": episodes, "schedule.pretrain_updates": 10, "schedule.learning_starts": 32,
        "schedule.checkpoint_every": 1, "schedule.buffer_size": 2000, "sac.batch_size": 16,
        "schedule.eval_every": 1, "schedule.eval_episodes": 1})


@pytest.fixture(scope="module")
def user_env(small_params, gl):
    return CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=2.0, camera_observation_px=PX),
                              observation_mode="user")


def test_a_tiny_fast_user_run_saves_a_policy_that_acts_the_same_and_resumes_exactly(user_env, demo_images,
                                                                                     tmp_path):
    once = Trainer(tiny_user(3), tmp_path / "once", user_env, demos=demo_images, tensorboard=False)
    once.run()
    Trainer(tiny_user(2), tmp_path / "twice", user_env, demos=demo_images, tensorboard=False).run()
    Trainer(tiny_user(3), tmp_path / "twice", user_env, demos=demo_images, resume=True, tensorboard=False).run()
    a = load_checkpoint(tmp_path / "once" / "checkpoint.pt")
    b = load_checkpoint(tmp_path / "twice" / "checkpoint.pt")
    assert a["episode"] == b["episode"] == 3 and a["env_steps"] == b["env_steps"] >= 150
    for key in ("policy", "q", "target", "encoder"):
        for name, value in a["agent"][key].items():
            assert torch.equal(value, b["agent"][key][name]), f"{key}.{name}"
    assert torch.equal(a["replay"]["frames"], b["replay"]["frames"])
    assert a["replay"]["frames"].dtype == torch.uint8
    rows = read_metrics(tmp_path / "once")
    assert rows[0]["phase"] == "pretrain" and "eval/success_rate" in rows[-1]

    final = tmp_path / "once" / "last_policy.pt"  # written when the evaluation selected an earlier actor
    pol = load_policy(final if final.exists() else tmp_path / "once" / "policy.pt")
    assert pol.encoder is not None and pol.critic is None and pol.env_settings["observation_mode"] == "user"
    pol.check_env(user_env)
    with pytest.raises(PolicyError, match="user observation"):
        pol.check_env(CervicalPassageEnv(user_env.unwrapped.base_anatomy))
    for seed in (5, 6):
        obs, _ = user_env.reset(seed=seed)
        assert np.array_equal(pol(obs), once.agent.act(obs, deterministic=True))
        assert np.all(np.abs(pol(obs)) <= 1.0)


def test_play_runs_a_user_policy(user_env, demo_images, tmp_path):
    out = tmp_path / "run"
    Trainer(tiny_user(1), out, user_env, demos=demo_images, tensorboard=False).run()
    res = CliRunner().invoke(app, ["play", "--policy", str(out / "policy.pt"), "--episodes", "1"])
    assert res.exit_code == 0, res.output
    assert "Policy" in res.output


def test_a_tiny_n_step_user_run_stores_n_step_transitions_online_and_from_the_demos(user_env, demo_images, tmp_path):
    t = Trainer(tiny_user(1).replace(**{"sac.n_step": 3}), tmp_path / "n3", user_env, demos=demo_images,
                tensorboard=False)
    t.run()
    h = t.replay.horizon[:len(t.replay)]
    assert len(t.replay) == t.env_steps >= 3
    assert h.max() == 3 and h[h < 3].tolist() == [2.0, 1.0]  # one episode: its last two windows are cut short
    assert t.demos.horizon.max() == 3 and t.replay.frame_capacity == 2 * 2000 + 2


def test_a_bank_cohort_through_the_camera_is_each_anatomys_replay_joined(small_demos, user_env, gl, tmp_path):
    """`train --preset fast-user --demos <bank cohort>`: every anatomy's dataset replayed through the camera on its
    own anatomy, joined with the frame indices and episode ids moved past the parts before; n-step windows stop at
    each episode's end."""
    import json
    import shutil

    from hysteroguide.datasets import DatasetError, load_demos
    from hysteroguide.experts.bank_cohort import bank_cohort_images

    root, _ = small_demos
    cohort = tmp_path / "cohort"
    for i in (0, 2):  # anatomy indices as a split names them, not necessarily 0..n-1
        shutil.copytree(root, cohort / f"anatomy_{i:03d}")
    (cohort / "bank_cohort.json").write_text(json.dumps({"per_anatomy": [{"index": 0}, {"index": 2}]}))
    seen = []
    both = bank_cohort_images(cohort, image_px=PX, progress=lambda i, n: seen.append((i, n)))
    one = render_demo_images(load_demos(cohort / "anatomy_002"), image_px=PX)
    n, m = len(one), len(one.images)
    assert seen == [(1, 2), (2, 2)] and len(both) == 2 * n and len(both.images) == 2 * m
    assert both.metadata["anatomies"] == [0, 2] and both.metadata["episodes"] == 4
    for part in (slice(0, m), slice(m, 2 * m)):
        np.testing.assert_array_equal(both.images[part], one.images)
    np.testing.assert_array_equal(both.obs_frame, np.concatenate([one.obs_frame, one.obs_frame + m]))
    np.testing.assert_array_equal(both.next_frame, np.concatenate([one.next_frame, one.next_frame + m]))
    np.testing.assert_array_equal(both.actions, np.concatenate([one.actions, one.actions]))
    first, second = set(both.episode_ids[:n]), set(both.episode_ids[n:])
    assert len(first) == len(second) == 2 and not first & second
    t = Trainer(tiny_user(1).replace(**{"sac.n_step": 3}), tmp_path / "n3", user_env, demos=both, tensorboard=False)
    h = t.demos.horizon[:len(t.demos)]
    assert (h < 3).sum() == 2 * 4 and sorted(h[h < 3].tolist()) == [1.0] * 4 + [2.0] * 4  # 4 episode ends
    (cohort / "bank_cohort.json").write_text(json.dumps({"per_anatomy": []}))
    with pytest.raises(DatasetError, match="no anatomy"):
        bank_cohort_images(cohort)
