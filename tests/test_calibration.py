"""The critic-calibration diagnostic (issue 13): returns-to-go, episode cutting, and a run's critic scored."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from hysteroguide.experiments.calibration import CalibrationError, calibrate, episodes_of, returns_to_go


def test_returns_to_go_are_the_discounted_sums():
    np.testing.assert_allclose(returns_to_go(np.array([1.0, 1.0, 1.0]), 0.5), [1.75, 1.5, 1.0])
    # a bootstrapped tail enters discounted once more per step back
    np.testing.assert_allclose(returns_to_go(np.array([1.0, 2.0]), 0.5, tail=8.0), [1 + 0.5 * (2 + 0.5 * 8), 6.0])


def test_episodes_are_cut_at_terminals_and_at_breaks_in_the_observations():
    # episode A: steps 0-2, terminated; episode B: steps 3-4, cut by a time limit (the next observation is not
    # step 5's); episode C: steps 5-6, time-limited at the buffer's end (checkpoints fall between episodes)
    obs = np.arange(7, dtype=float)[:, None]
    nxt = obs + 1
    nxt[4] = 99.0  # B's last next observation is not the observation of step 5
    done = np.zeros(7, bool)
    done[2] = True
    assert episodes_of(obs, nxt, done) == [(0, 3, True), (3, 5, False), (5, 7, False)]


def test_a_runs_critic_is_scored_against_its_own_returns(small_params, small_demos, tmp_path):
    from hysteroguide.agents import SAC, load_checkpoint
    from hysteroguide.agents.config import config_from_dict
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import EnvConfig
    from hysteroguide.experiments.learning import run_preset

    def env():
        return CervicalPassageEnv(small_params, config=dataclasses.replace(EnvConfig(), max_episode_time_s=0.5))

    run_preset("paper", 0, run_dir=tmp_path / "run", episodes=3, eval_every=0, eval_episodes=1,
               demos=small_demos[1].transitions(), env_factory=env,
               overrides={"schedule.pretrain_updates": 5, "schedule.learning_starts": 8, "sac.hidden_sizes": (16, 16),
                          "sac.batch_size": 8})
    out = calibrate(tmp_path / "run", n_episodes=10)
    kinds = out["kinds"]
    assert sum(k["episodes"] for k in kinds.values()) == 3 and out["variant"] == "paper"
    for k in kinds.values():
        assert k["bias"] == pytest.approx(k["q_mean"] - k["g_mean"])
    # recompute every episode independently from the checkpoint
    ck = load_checkpoint(tmp_path / "run" / "checkpoint.pt")
    cfg = config_from_dict(ck["config"])
    rb = ck["replay"]
    n = int(rb["size"])
    obs, act, rew, nxt, done = (rb[k][:n] for k in ("obs", "act", "rew", "next_obs", "done"))
    agent = SAC(obs.shape[1], act.shape[1], cfg.sac)
    agent.load_state_dict(ck["agent"])
    sums = {}
    for a, b, term in episodes_of(obs.numpy(), nxt.numpy(), done.numpy()):
        with torch.no_grad():
            tail = 0.0 if term else float(agent.target(nxt[b - 1:b])[0])
            q = agent.q(obs[a:b], act[a:b]).min(0).values.numpy()
        g = returns_to_go(rew[a:b].numpy(), cfg.sac.gamma, tail)
        acc = sums.setdefault("terminated" if term else "time_limit", [0.0, 0.0, 0])
        acc[0] += float(q.sum())
        acc[1] += float(g.sum())
        acc[2] += b - a
    assert set(sums) == set(kinds)
    for kind, (qs, gs, steps) in sums.items():
        assert kinds[kind]["q_mean"] == pytest.approx(qs / steps, rel=1e-5, abs=1e-6)
        assert kinds[kind]["g_mean"] == pytest.approx(gs / steps, rel=1e-5, abs=1e-6)
    # the expert episodes scored the same way: every one, cut at its episode id
    tr = small_demos[1].transitions()
    with_experts = calibrate(tmp_path / "run", n_episodes=10, demos=tr)
    ex = with_experts["kinds"]["experts"]
    assert ex["episodes"] == len(np.unique(tr.episode_ids)) == 2
    assert {k: v for k, v in with_experts["kinds"].items() if k != "experts"} == kinds
    ids = np.asarray(tr.episode_ids)
    q0s, g0s = [], []
    for e in np.unique(ids):
        idx = np.flatnonzero(ids == e)
        a, b = int(idx[0]), int(idx[-1]) + 1
        o = torch.as_tensor(tr.observations[a:b], dtype=torch.float32)
        with torch.no_grad():
            a0 = torch.as_tensor(tr.actions[a:a + 1], dtype=torch.float32)
            q0s.append(float(agent.q(o[:1], a0).min(0).values[0]))
            tail = 0.0 if tr.terminations[b - 1] else \
                float(agent.target(torch.as_tensor(tr.next_observations[b - 1:b], dtype=torch.float32))[0])
        g0s.append(returns_to_go(np.asarray(tr.rewards[a:b], float), cfg.sac.gamma, tail)[0])
    assert ex["q0_median"] == pytest.approx(float(np.median(q0s)), rel=1e-5, abs=1e-6)
    assert ex["g0_median"] == pytest.approx(float(np.median(g0s)), rel=1e-5, abs=1e-6)
    with pytest.raises(CalibrationError, match="no checkpoint"):
        calibrate(tmp_path)
