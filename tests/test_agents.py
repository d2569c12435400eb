"""SAC update functions, targets, determinism, the paper's 4:1 schedule, checkpoints and exact resume."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
import torch

from hysteroguide.agents import (
    PRESETS,
    SAC,
    BatchSchedule,
    ConfigError,
    SACConfig,
    ScheduleConfig,
    TrainConfig,
    Trainer,
    TrainingError,
    TransitionBuffer,
    config_from_toml,
    config_to_toml,
    load_checkpoint,
    load_policy,
    read_metrics,
)
from hysteroguide.agents import trainer as trainer_module
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig

torch.set_num_threads(1)
OBS, ACT = 12, 5
MODERN = SACConfig(variant="modern", batch_size=64)
PAPER = PRESETS["paper"].sac
VARIANTS = {"paper": PAPER, "modern": MODERN, "rlpd": SACConfig(variant="modern", n_critics=10, critic_subset=2,
                                                                  layer_norm=True),
            "paper_plain": dataclasses.replace(PAPER, layer_norm=False)}


def random_buffer(n=512, seed=0) -> TransitionBuffer:
    rng = np.random.default_rng(seed)
    return TransitionBuffer.from_arrays(rng.normal(size=(n, OBS)).astype(np.float32),
                                        rng.uniform(-1, 1, (n, ACT)).astype(np.float32), rng.normal(size=n),
                                        rng.normal(size=(n, OBS)).astype(np.float32), rng.uniform(size=n) < 0.1)


@pytest.mark.parametrize("name", VARIANTS)
def test_updates_lower_the_losses_on_a_fixed_batch(name):
    agent = SAC(OBS, ACT, VARIANTS[name], seed=0)
    batch = random_buffer().sample(128, torch.Generator().manual_seed(0))
    start_policy = copy.deepcopy(agent.policy)
    history = [agent.update(batch) for _ in range(300)]
    first = {k: float(np.mean([float(h[k]) for h in history[:10]])) for k in history[0]}
    last = {k: float(np.mean([float(h[k]) for h in history[-10:]])) for k in history[0]}
    assert last["critic_loss"] < 0.5 * first["critic_loss"]
    if name.startswith("paper"):
        assert last["value_loss"] < 0.5 * first["value_loss"]
    # the policy improved: under the final critic, its actor loss is below the initial policy's (same noise)
    agent.q.requires_grad_(False)

    @torch.no_grad()
    def actor_loss(policy) -> float:
        a, logp = policy.sample(batch.obs, torch.Generator().manual_seed(5))
        q = agent.q(batch.obs, a)
        q = q.min(0).values if agent.config.n_critics <= 2 else q.mean(0)
        return float((agent.alpha * logp - q).mean())

    assert actor_loss(agent.policy) < actor_loss(start_policy) - 0.05


def test_layer_norm_reaches_the_paper_variants_value_network_too():
    """``layer_norm`` normalises every critic, V included; off, V is the plain MLP (the same parameters as before)."""
    plain, normed = SAC(OBS, ACT, VARIANTS["paper_plain"], seed=0), SAC(OBS, ACT, PAPER, seed=0)
    assert PAPER.layer_norm and PAPER.n_critics == 1 and not PAPER.learn_alpha and PAPER.alpha == 0.2
    norms = [m for m in normed.v.modules() if isinstance(m, torch.nn.LayerNorm)]
    assert len(norms) == len(PAPER.hidden_sizes)
    assert not [m for m in plain.v.modules() if isinstance(m, torch.nn.LayerNorm)]
    assert normed.q.norms is not None and plain.q.norms is None
    # the target follows the online V's structure, so the Polyak pairs line up
    assert [p.shape for p in normed._target] == [p.shape for p in normed._online]
    # shifting and scaling a hidden layer's pre-activations leaves a normalised V's output unchanged
    obs = torch.randn(16, OBS)
    first = normed.v.net[0]
    before = normed.v(obs)
    with torch.no_grad():
        first.weight.mul_(3.0)
        first.bias.mul_(3.0)
    torch.testing.assert_close(normed.v(obs), before, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("name", ["paper", "modern"])
def test_polyak_targets_move_by_tau(name):
    agent = SAC(OBS, ACT, VARIANTS[name], seed=3)
    batch = random_buffer().sample(64, torch.Generator().manual_seed(1))
    for _ in range(3):
        agent.update(batch)
    before = [p.detach().clone() for p in agent._target]
    agent.update(batch)
    tau = agent.config.tau
    for old, tgt, online in zip(before, agent._target, agent._online, strict=True):
        torch.testing.assert_close(tgt, (1 - tau) * old + tau * online.detach(), rtol=1e-6, atol=1e-7)
        assert not torch.equal(tgt, old)


def test_the_temperature_is_learned_only_when_asked():
    batch = random_buffer().sample(64, torch.Generator().manual_seed(1))
    fixed = SAC(OBS, ACT, PAPER, seed=0)
    learned = SAC(OBS, ACT, MODERN, seed=0)
    for _ in range(20):
        fixed.update(batch)
        learned.update(batch)
    assert fixed.alpha == pytest.approx(0.2)
    assert learned.alpha != pytest.approx(0.2)


@pytest.mark.parametrize("name", ["paper", "modern"])
def test_same_seed_gives_identical_first_200_updates(name):
    buf = random_buffer()
    agents = [SAC(OBS, ACT, VARIANTS[name], seed=7) for _ in range(2)]
    gens = [torch.Generator().manual_seed(9) for _ in range(2)]
    for _ in range(200):
        losses = [a.update(buf.sample(64, g)) for a, g in zip(agents, gens, strict=True)]
        assert all(torch.equal(losses[0][k], losses[1][k]) for k in losses[0])
    assert torch.equal(agents[0].parameters_vector(), agents[1].parameters_vector())
    other = SAC(OBS, ACT, VARIANTS[name], seed=8)
    assert not torch.equal(agents[0].parameters_vector(), other.parameters_vector())


def test_agent_state_round_trip(tmp_path):
    buf = random_buffer()
    a = SAC(OBS, ACT, MODERN, seed=1)
    g = torch.Generator().manual_seed(0)
    for _ in range(20):
        a.update(buf.sample(64, g))
    torch.save(a.state_dict(), tmp_path / "agent.pt")
    b = SAC(OBS, ACT, MODERN, seed=99)
    b.load_state_dict(torch.load(tmp_path / "agent.pt", weights_only=True))
    assert torch.equal(a.parameters_vector(), b.parameters_vector())
    g1, g2 = torch.Generator().manual_seed(4), torch.Generator().manual_seed(4)
    for _ in range(5):  # optimiser moments and the noise generator came along too
        a.update(buf.sample(64, g1))
        b.update(buf.sample(64, g2))
    assert torch.equal(a.parameters_vector(), b.parameters_vector())
    obs = np.zeros(OBS, np.float32)
    assert np.array_equal(a.act(obs), b.act(obs))


def test_paper_pattern_is_four_replay_then_one_expert():
    s = BatchSchedule(0.0, 4, has_demos=True)
    assert [s.next_source() for _ in range(15)] == (["replay"] * 4 + ["expert"]) * 3
    assert BatchSchedule(0.5, 4, has_demos=True).next_source() == "mixed"
    assert BatchSchedule(0.0, 4, has_demos=False).next_source() == "replay"


def test_mixed_batches_are_half_demo_half_online_and_marked():
    demos, online = random_buffer(seed=1), random_buffer(seed=2)
    demos.rew[:] = 1.0
    online.rew[:] = -1.0
    trainer = object.__new__(Trainer)  # only the batch logic: no env, no files
    trainer.schedule, trainer.demos, trainer.replay = BatchSchedule(0.5, 0, True), demos, online
    trainer.sampler, trainer.counts = torch.Generator().manual_seed(0), {"replay": 0, "expert": 0, "mixed": 0}
    b = trainer._batch(256)
    assert len(b) == 256 and float((b.rew > 0).sum()) == 128
    # each transition is marked as from the demonstrations or not (the actor's cloning reads the mark)
    assert torch.equal(b.demo, (b.rew > 0).float())
    trainer.schedule = BatchSchedule(0.0, 1, True)  # one replay batch, then one expert batch
    assert float(trainer._batch(64).demo.sum()) == 0 and float(trainer._batch(64).demo.sum()) == 64


def test_configs_validate_and_round_trip_through_toml(tmp_path):
    for cfg in PRESETS.values():
        (tmp_path / "c.toml").write_text(config_to_toml(cfg))
        assert config_from_toml(tmp_path / "c.toml") == cfg
    with pytest.raises(ConfigError, match="variant"):
        SACConfig(variant="v2")
    with pytest.raises(ConfigError, match="critic_subset"):
        SACConfig(n_critics=2, critic_subset=3)
    with pytest.raises(ConfigError, match="demo_fraction"):
        ScheduleConfig(demo_fraction=1.5)
    with pytest.raises(ConfigError, match="unknown setting"):
        PRESETS["fast"].replace(**{"episodes": 3})
    (tmp_path / "bad.toml").write_text("[sac]\nlayers = 3\n")
    with pytest.raises(ConfigError, match="bad.toml.*layers"):
        config_from_toml(tmp_path / "bad.toml")


# --- training runs on the small anatomy with 2 s episodes ------------------------------------------------------
def tiny(preset: str, episodes: int, **schedule) -> TrainConfig:
    base = PRESETS[preset]
    sched = {"schedule.episodes": episodes, "schedule.pretrain_updates": 20, "schedule.learning_starts": 32,
             "schedule.checkpoint_every": 2, "schedule.buffer_size": 5000, "sac.batch_size": 32,
             **{f"schedule.{k}": v for k, v in schedule.items()}}
    return base.replace(**sched)


@pytest.fixture(scope="module")
def short_env(small_params):
    return CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=2.0))


def test_paper_schedule_counts_after_pretraining(short_env, small_demos, tmp_path):
    _, demos = small_demos
    cfg = tiny("paper", 2)
    result = Trainer(cfg, tmp_path / "run", short_env, demos=demos.transitions(), tensorboard=False).run()
    rows = read_metrics(tmp_path / "run")
    assert rows[0]["phase"] == "pretrain" and rows[0]["train/updates"] == 20
    last = rows[-1]
    online = last["train/replay_updates"] + last["train/expert_updates"]
    # one update per 5 env steps once learning_starts transitions exist; 4 replay : 1 expert
    steps = last["env_steps"]
    assert online == sum(1 for t in range(cfg.schedule.learning_starts, steps + 1) if t % 5 == 0)
    assert last["train/replay_updates"] == online - online // 5 and last["train/expert_updates"] == online // 5
    assert result.updates == 20 + online


def test_train_two_then_resume_two_equals_train_four(short_env, small_demos, tmp_path):
    _, demos = small_demos
    tr = demos.transitions()
    ev = {"eval_every": 1, "eval_episodes": 1}
    Trainer(tiny("fast", 4, **ev), tmp_path / "once", short_env, demos=tr, tensorboard=False).run()
    Trainer(tiny("fast", 2, **ev), tmp_path / "twice", short_env, demos=tr, tensorboard=False).run()
    Trainer(tiny("fast", 4, **ev), tmp_path / "twice", short_env, demos=tr, resume=True, tensorboard=True).run()
    a = load_checkpoint(tmp_path / "once" / "checkpoint.pt")
    b = load_checkpoint(tmp_path / "twice" / "checkpoint.pt")
    assert a["episode"] == b["episode"] == 4 and a["env_steps"] == b["env_steps"]
    for key in ("policy", "q", "target"):
        for name, value in a["agent"][key].items():
            assert torch.equal(value, b["agent"][key][name]), f"{key}.{name}"
    assert torch.equal(a["replay"]["obs"], b["replay"]["obs"])
    rows_a, rows_b = read_metrics(tmp_path / "once"), read_metrics(tmp_path / "twice")
    assert [r["episode"] for r in rows_b] == [0, 1, 2, 3, 4]
    assert [r["rollout/return"] for r in rows_a[1:]] == [r["rollout/return"] for r in rows_b[1:]]
    assert [r.get("eval/return_mean") for r in rows_a[1:]] == [r.get("eval/return_mean") for r in rows_b[1:]]
    assert (load_policy(tmp_path / "once" / "policy.pt").info["episode"]
            == load_policy(tmp_path / "twice" / "policy.pt").info["episode"])
    pol = load_policy(tmp_path / "twice" / "policy.pt")
    pol.check_env(short_env)
    obs, _ = short_env.reset(seed=0)
    assert np.all(np.abs(pol(obs)) <= 1.0)


def test_resume_refuses_another_configuration_and_a_damaged_checkpoint(short_env, small_demos, tmp_path):
    _, demos = small_demos
    tr = demos.transitions()
    Trainer(tiny("fast", 2), tmp_path / "run", short_env, demos=tr, tensorboard=False).run()
    with pytest.raises(TrainingError, match="another configuration"):
        Trainer(tiny("paper", 4), tmp_path / "run", short_env, demos=tr, resume=True, tensorboard=False)
    with pytest.raises(TrainingError, match="not empty"):
        Trainer(tiny("fast", 4), tmp_path / "run", short_env, demos=tr, tensorboard=False)
    ck = tmp_path / "run" / "checkpoint.pt"
    ck.write_bytes(ck.read_bytes()[:1000])
    with pytest.raises(TrainingError, match="checkpoint.pt: not a readable checkpoint"):
        Trainer(tiny("fast", 4), tmp_path / "run", short_env, demos=tr, resume=True, tensorboard=False)
    with pytest.raises(TrainingError, match="demonstrations"):
        Trainer(tiny("fast", 2), tmp_path / "new", short_env, demos=None, tensorboard=False)


def test_policy_file_is_the_best_evaluated_one(short_env, small_demos, tmp_path):
    _, demos = small_demos
    cfg = tiny("fast", 4, eval_every=1, eval_episodes=1)
    Trainer(cfg, tmp_path / "run", short_env, demos=demos.transitions(), tensorboard=False).run()
    evals = [(r["eval/success_rate"], r["eval/return_mean"], r["episode"]) for r in read_metrics(tmp_path / "run")
             if "eval/success_rate" in r]
    assert [e[2] for e in evals] == [1, 2, 3, 4]
    best = max(evals)[2]  # highest success, then return; the latest of equals
    chosen = load_policy(tmp_path / "run" / "policy.pt")
    assert chosen.info["episode"] == best and chosen.info["episodes_trained"] == 4
    if best != 4:
        assert load_policy(tmp_path / "run" / "last_policy.pt").info["episode"] == 4
    # the chosen weights reproduce the evaluation score logged for that episode
    from hysteroguide.agents.trainer import EVAL_SEED_BASE
    from hysteroguide.envs.rollout import run_episode

    out = run_episode(short_env, chosen, EVAL_SEED_BASE)
    assert out.total_reward == pytest.approx(max(evals)[1])


def test_training_stops_after_k_perfect_evaluations(short_env, small_demos, tmp_path, monkeypatch):
    _, demos = small_demos
    cfg = tiny("fast", 10, eval_every=2, eval_episodes=1, stop_after_perfect_evals=2)
    trainer = Trainer(cfg, tmp_path / "run", short_env, demos=demos.transitions(), tensorboard=False)
    scores = iter([0.0, 1.0, 1.0, 1.0, 1.0])
    monkeypatch.setattr(trainer, "evaluate", lambda n: {"eval/success_rate": next(scores),
                                                        "eval/return_mean": 0.0})
    result = trainer.run()
    assert result.stopped_early and result.episodes == 6  # evaluations at 2 (0 %), 4 and 6 (100 %)
    assert load_checkpoint(tmp_path / "run" / "checkpoint.pt")["stopped_early"]
    again = Trainer(cfg, tmp_path / "run", short_env, demos=demos.transitions(), resume=True, tensorboard=False)
    assert again.run().episodes == 6  # a finished run stays finished


def test_a_training_episode_without_progress_ends_as_stalled(short_env, small_demos, tmp_path, monkeypatch):
    """schedule.stall_limit_s: no new checkpoint for that long ends a training episode; its last transition is
    stored as terminal, the earlier ones are not; the evaluations keep the env's own ending (the time limit)."""
    _, demos = small_demos
    cfg = tiny("fast", 1, stall_limit_s=0.5, stall_penalty=50.0, eval_every=1, eval_episodes=1)
    trainer = Trainer(cfg, tmp_path / "run", short_env, demos=demos.transitions(), tensorboard=False)
    monkeypatch.setattr(trainer.agent, "act", lambda obs, deterministic=False: np.zeros(ACT, np.float32))
    trainer.run()
    row = [r for r in read_metrics(tmp_path / "run") if r.get("episode") == 1][0]
    steps = round(0.5 * 30)  # 30 control steps a second, and the scope never moves: no checkpoint
    assert row["rollout/outcome"] == "stalled" and row["rollout/length"] == steps
    assert row["rollout/time_s"] == pytest.approx(0.5, abs=1e-6) and row["rollout/success"] == 0.0
    done = trainer.replay.done[:len(trainer.replay)]
    assert len(trainer.replay) == steps and float(done[-1]) == 1.0 and float(done[:-1].sum()) == 0.0
    # the stop's penalty is in the stored reward of the last transition only; the logged return is the env's
    stored = trainer.replay.rew[:steps].double()
    assert float(stored.sum()) == pytest.approx(row["rollout/return"] - 50.0, abs=1e-3)
    assert float(stored[-1]) < -50.0 < float(stored[:-1].min())
    assert row["eval/time_s"] == pytest.approx(2.0, abs=0.05)  # the evaluation ran to the env's 2 s limit
    with pytest.raises(ConfigError, match="stall_limit_s"):
        ScheduleConfig(stall_limit_s=-1.0)
    with pytest.raises(ConfigError, match="stall_penalty"):
        ScheduleConfig(stall_penalty=float("nan"))


def test_an_n_step_run_stores_the_writers_transitions(short_env, small_demos, tmp_path):
    _, demos = small_demos
    tr = demos.transitions()
    cfg = tiny("fast", 2).replace(**{"sac.n_step": 3})
    trainer = Trainer(cfg, tmp_path / "run", short_env, demos=tr, tensorboard=False)
    # the demo buffer holds one n-step transition per recorded step, each within its episode
    assert len(trainer.demos) == len(tr.rewards)
    assert set(trainer.demos.horizon[:len(trainer.demos)].tolist()) <= {1.0, 2.0, 3.0}
    expected = trainer_module._demo_arrays(tr, 3, cfg.sac.gamma)
    assert np.allclose(trainer.demos.rew[:len(tr.rewards)].numpy(), expected[2], atol=1e-4)
    trainer.run()
    replay = trainer.replay
    k = replay.horizon[:len(replay)]
    assert len(replay) == trainer.env_steps and set(k.tolist()) <= {1.0, 2.0, 3.0} and float(k.max()) == 3.0
    # an episode's last step is stored as a one-step transition
    assert float(k[len(replay) - 1]) == 1.0 and float(k[len(replay) - 2]) == 2.0
