"""n-step targets (sac.n_step): the writer's sums against hand-computed ones, episode boundaries, the critic's
gamma^k, and a training run that stores what the writer makes."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from hysteroguide.agents import SAC, ConfigError, SACConfig
from hysteroguide.agents.buffers import Batch, ImageTransitionBuffer, NStepWriter, TransitionBuffer, n_step_arrays
from hysteroguide.agents.trainer import _demo_arrays
from hysteroguide.datasets import Transitions

torch.set_num_threads(1)


def episode(writer: NStepWriter, rewards: list[float], terminated: bool) -> list[tuple]:
    out = []
    for t, r in enumerate(rewards):
        last = t == len(rewards) - 1
        out += writer.push(f"s{t}", t, r, f"s{t + 1}", terminated and last, last)
    return out


def test_three_step_returns_of_a_truncated_episode_are_the_hand_sums():
    rows = episode(NStepWriter(3, 0.5), [1.0, 2.0, 3.0, 4.0, 5.0], terminated=False)
    assert [(r[0], r[3], r[5]) for r in rows] == [("s0", "s3", 3), ("s1", "s4", 3), ("s2", "s5", 3),
                                                  ("s3", "s5", 2), ("s4", "s5", 1)]
    assert [r[2] for r in rows] == [1 + 1 + 0.75, 2 + 1.5 + 1, 3 + 2 + 1.25, 4 + 2.5, 5]
    assert not any(r[4] for r in rows)  # a truncation bootstraps from where it stopped
    assert [r[1] for r in rows] == [0, 1, 2, 3, 4]  # each keeps its own first action


def test_a_termination_ends_every_window_that_reaches_it():
    rows = episode(NStepWriter(3, 0.5), [1.0, 2.0, 3.0, 4.0], terminated=True)
    assert [r[4] for r in rows] == [False, True, True, True]
    assert [r[3] for r in rows] == ["s3", "s4", "s4", "s4"]


def test_one_step_is_the_transition_as_given_and_short_episodes_flush():
    assert episode(NStepWriter(1, 0.9), [2.0, -1.0], terminated=True) == [
        ("s0", 0, 2.0, "s1", False, 1), ("s1", 1, -1.0, "s2", True, 1)]
    w = NStepWriter(10, 0.9)
    rows = episode(w, [1.0, 1.0], terminated=False)
    assert [(r[2], r[5]) for r in rows] == [(pytest.approx(1.9), 2), (1.0, 1)]
    assert episode(w, [7.0], terminated=False) == [("s0", 0, 7.0, "s1", False, 1)]  # nothing carried over
    with pytest.raises(ValueError, match="horizon"):
        NStepWriter(0, 0.9)


def test_recorded_episodes_do_not_mix():
    rew = np.array([1.0, 1.0, 1.0, 10.0, 10.0])
    obs = np.arange(5, dtype=np.float32)[:, None]
    act = obs.copy()
    ends = np.array([False, False, True, False, True])
    term = np.array([False, False, True, False, False])
    o, a, r, nxt, d, k = n_step_arrays(obs, act, rew, obs + 1, term, ends, 2, 0.5)
    assert o[:, 0].tolist() == [0, 1, 2, 3, 4] and a[:, 0].tolist() == [0, 1, 2, 3, 4]
    assert r.tolist() == [1.5, 1.5, 1.0, 15.0, 10.0]
    assert nxt[:, 0].tolist() == [2, 3, 3, 5, 5] and k.tolist() == [2, 2, 1, 2, 1]
    assert d.tolist() == [False, True, True, False, False]
    # the trainer's demo arrays find the ends from the episode ids and the flags
    tr = Transitions(observations=obs, actions=act, rewards=rew, next_observations=obs + 1, terminations=term,
                     truncations=np.zeros(5, bool), episode_ids=np.array([0, 0, 0, 1, 1]))
    for x, y in zip(_demo_arrays(tr, 2, 0.5), (o, a, r, nxt, d, k), strict=True):
        assert np.array_equal(x, y)
    assert _demo_arrays(tr, 1, 0.5)[2] is rew


def test_the_target_discounts_by_gamma_to_the_horizon():
    rng = np.random.default_rng(0)
    n = 64
    buf = TransitionBuffer.from_arrays(rng.normal(size=(n, 12)).astype(np.float32), rng.uniform(-1, 1, (n, 5)),
                                       rng.normal(size=n), rng.normal(size=(n, 12)).astype(np.float32),
                                       rng.uniform(size=n) < 0.2, np.full(n, 2.0))
    b = buf.sample(32, torch.Generator().manual_seed(0))
    assert torch.equal(b.horizon, torch.full((32,), 2.0))
    one = Batch(*b.fields())
    for variant in ("modern", "paper"):
        cfg = SACConfig(variant=variant, batch_size=32, gamma=0.9)
        two_steps = SAC(12, 5, cfg, seed=4)
        squared = SAC(12, 5, dataclasses.replace(cfg, gamma=0.81), seed=4)
        a = two_steps.update_modern(b) if variant == "modern" else two_steps.update_paper(b)
        c = squared.update_modern(one) if variant == "modern" else squared.update_paper(one)
        assert float(a["critic_loss"]) == pytest.approx(float(c["critic_loss"]), rel=1e-6)
    # horizon 1 everywhere is the one-step target
    ones = dataclasses.replace(b, horizon=torch.ones(32))
    cfg = SACConfig(batch_size=32)
    assert float(SAC(12, 5, cfg, seed=1).update(ones)["critic_loss"]) == \
        pytest.approx(float(SAC(12, 5, cfg, seed=1).update(one)["critic_loss"]), rel=1e-6)


def test_horizons_survive_mixing_and_marking():
    rng = np.random.default_rng(1)
    a = TransitionBuffer.from_arrays(rng.normal(size=(8, 3)).astype(np.float32), rng.normal(size=(8, 2)),
                                     rng.normal(size=8), rng.normal(size=(8, 3)).astype(np.float32),
                                     np.zeros(8, bool), np.full(8, 3.0))
    g = torch.Generator().manual_seed(0)
    mixed = Batch.cat(a.sample(4, g).as_demo(), Batch(*a.sample(4, g).fields()))
    assert mixed.horizon.tolist() == [3.0] * 4 + [1.0] * 4 and mixed.demo.tolist() == [1.0] * 4 + [0.0] * 4


def _image_buffer() -> ImageTransitionBuffer:
    return ImageTransitionBuffer(8, (2, 2, 3), torch.uint8, 9, 5, frame_capacity=18)


def _filled_image_buffer() -> ImageTransitionBuffer:
    buf = _image_buffer()
    for t in range(8):
        obs = {"image": np.full((2, 2, 3), t, np.uint8), "pose": np.full(6, t, np.float32),
               "force": np.zeros(3, np.float32)}
        buf.add(obs, np.zeros(5), 1.0, obs, False, horizon=1 + t % 3)
    return buf


@pytest.mark.parametrize("make", [
    lambda: (TransitionBuffer.from_arrays(np.ones((8, 3), np.float32), np.ones((8, 2)), np.ones(8),
                                          np.ones((8, 3), np.float32), np.zeros(8, bool), 1.0 + np.arange(8) % 3),
             TransitionBuffer(8, 3, 2)),
    lambda: (_filled_image_buffer(), _image_buffer())], ids=["state", "image"])
def test_horizons_survive_checkpoints_and_old_ones_load_as_one_step(make):
    full, fresh = make()
    state = full.state_dict()
    fresh.load_state_dict(state)
    assert torch.equal(fresh.horizon, full.horizon) and fresh.horizon.tolist() == [1.0 + t % 3 for t in range(8)]
    del state["horizon"]  # a checkpoint from before n-step targets
    fresh.load_state_dict(state)
    assert torch.equal(fresh.horizon, torch.ones(8))


def test_n_step_is_checked():
    with pytest.raises(ConfigError, match="n_step"):
        SACConfig(n_step=0)
    assert SACConfig(n_step=3, observation="user").n_step == 3  # the image buffer takes them too
