"""The actor's behaviour-cloning term on demonstration transitions (sac.bc_weight, sac.bc_q_filter)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from hysteroguide.agents import SAC, ConfigError, SACConfig, TransitionBuffer
from hysteroguide.agents.buffers import Batch

torch.set_num_threads(1)
OBS, ACT = 12, 5
BC = SACConfig(variant="modern", batch_size=64, bc_weight=0.4, bc_q_filter=False)


def buffer(n=256, seed=0) -> TransitionBuffer:
    rng = np.random.default_rng(seed)
    return TransitionBuffer.from_arrays(rng.normal(size=(n, OBS)).astype(np.float32),
                                        rng.uniform(-0.8, 0.8, (n, ACT)).astype(np.float32), rng.normal(size=n),
                                        rng.normal(size=(n, OBS)).astype(np.float32), rng.uniform(size=n) < 0.1)


def test_the_actor_loss_is_the_sac_loss_plus_the_scaled_cloning_term():
    batch = buffer().sample(128, torch.Generator().manual_seed(0)).as_demo()
    with_bc = SAC(OBS, ACT, BC, seed=3)
    plain = SAC(OBS, ACT, dataclasses.replace(BC, bc_weight=0.0), seed=3)
    a, b = with_bc.modern_losses(batch), plain.modern_losses(batch)
    # same seed, same noise: everything but the actor's loss is the plain SAC's
    for k in ("critic_loss", "alpha_loss", "entropy", "q"):
        assert torch.allclose(a[k], b[k])
    with torch.no_grad():
        mu = with_bc.policy.deterministic(batch.obs)
    bc = float((mu - batch.act).pow(2).sum(1).mean())
    assert float(a["bc_loss"]) == pytest.approx(bc, rel=1e-5)
    assert float(a["bc_kept"]) == 1.0  # no filter: every demonstration transition counts
    # the scale is the batch's mean |Q| of the policy's sampled actions: the same draws, replayed on a twin
    twin = SAC(OBS, ACT, BC, seed=3)
    with torch.no_grad():
        twin.policy.sample(batch.next_obs, twin.generator)  # the target's draw comes first
        a_new, _ = twin.policy.sample(batch.obs, twin.generator)
        q_abs = float(twin.q(batch.obs, a_new).min(0).values.abs().mean())
    actor, plain_actor = float(a["actor_loss"].detach()), float(b["actor_loss"].detach())
    assert actor == pytest.approx(plain_actor + 0.4 * q_abs * bc, rel=1e-5)
    assert "bc_loss" not in b


def test_only_demonstration_transitions_are_cloned():
    batch = buffer().sample(128, torch.Generator().manual_seed(1))
    agent = SAC(OBS, ACT, BC, seed=0)
    assert float(agent.modern_losses(batch.as_demo(False))["bc_loss"]) == 0.0
    assert float(agent.modern_losses(batch)["bc_loss"]) == 0.0  # unmarked: not demonstrations
    half = Batch.cat(buffer(64, 2).sample(64, agent.generator).as_demo(), buffer(64, 3).sample(64, agent.generator))
    assert half.demo.tolist() == [1.0] * 64 + [0.0] * 64
    with torch.no_grad():
        per = (agent.policy.deterministic(half.obs) - half.act).pow(2).sum(1)
    assert float(agent.modern_losses(half)["bc_loss"]) == pytest.approx(float(per[:64].mean()), rel=1e-5)


def test_the_q_filter_keeps_the_transitions_the_critic_rates_above_the_policy():
    batch = buffer().sample(128, torch.Generator().manual_seed(4)).as_demo()
    agent = SAC(OBS, ACT, dataclasses.replace(BC, bc_q_filter=True), seed=0)
    with torch.no_grad():
        mu = agent.policy.deterministic(batch.obs)
        better = agent.q(batch.obs, batch.act).min(0).values > agent.q(batch.obs, mu).min(0).values
        expected = float(((mu - batch.act).pow(2).sum(1) * better).sum() / len(batch))
    out = agent.modern_losses(batch)
    assert 0 < int(better.sum()) < len(batch)  # the test means something: some kept, some not
    assert float(out["bc_kept"]) == pytest.approx(float(better.float().mean()))
    assert float(out["bc_loss"]) == pytest.approx(expected, rel=1e-5)


def test_cloning_alone_brings_the_mean_action_to_the_experts():
    """With the Q term negligible against the cloning term, the policy's mean action learns the demo actions."""
    batch = buffer(128, 5).sample(128, torch.Generator().manual_seed(0)).as_demo()
    strong, none = (SAC(OBS, ACT, dataclasses.replace(BC, bc_weight=w, learning_rate=1e-3), seed=0)
                    for w in (100.0, 0.0))
    for _ in range(400):
        strong.update(batch)
        none.update(batch)
    with torch.no_grad():
        err = {n: float((a.policy.deterministic(batch.obs) - batch.act).pow(2).sum(1).mean())
               for n, a in (("strong", strong), ("none", none))}
    assert err["strong"] < 0.05 < err["none"]


def test_bad_cloning_settings_are_refused():
    with pytest.raises(ConfigError, match="bc_weight"):
        SACConfig(bc_weight=-1.0)
    with pytest.raises(ConfigError, match="bc_weight > 0 needs variant='modern'"):
        SACConfig(variant="paper", n_critics=1, critic_subset=1, bc_weight=0.4)
    with pytest.raises(ConfigError, match="bc_q_filter"):
        SACConfig(bc_q_filter="yes")
