"""The critic kept with the policy, and the instructor's critic opinion (advantage, z, OOD gate, validation flag)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from hysteroguide.agents import PRESETS, PolicyError, Trainer, load_checkpoint, load_critic, load_policy
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig
from hysteroguide.instructor import CriticOpinion, CriticValidation, ExpertCohort, Instructor

DT = 1 / 30


@pytest.fixture(scope="module")
def run(small_params, small_demos, tmp_path_factory):
    """A tiny fast-preset run (2 episodes of 2 s, evaluated after each): its folder."""
    _, demos = small_demos
    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=2.0))
    cfg = PRESETS["fast"].replace(**{
        "schedule.episodes": 2, "schedule.pretrain_updates": 20, "schedule.learning_starts": 32,
        "schedule.checkpoint_every": 1, "schedule.buffer_size": 5000, "sac.batch_size": 32,
        "schedule.eval_every": 1, "schedule.eval_episodes": 1})
    out = tmp_path_factory.mktemp("critic-run") / "run"
    Trainer(cfg, out, env, demos=demos.transitions(), tensorboard=False).run()
    return out


@pytest.fixture(scope="module")
def opinion(run, small_anatomy, small_demos):
    root, demos = small_demos
    cohort = ExpertCohort.from_trajectories(small_anatomy, demos.trajectories())
    return CriticOpinion.from_demos(load_critic(run / "policy.pt"), cohort, root)


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_policy_file_keeps_the_critic_of_the_selected_actor(run):
    pol = load_policy(run / "policy.pt")
    ck = load_checkpoint(run / "checkpoint.pt")
    assert pol.critic is not None and pol.critic.members == 2
    best = ck["best"]
    assert pol.info["episode"] == best["episode"]
    assert _same(pol.critic.q.state_dict(), best["critic"]["q"])  # the critic of the same moment as the actor
    assert _same(pol.critic.actor.state_dict(), best["policy"])
    assert pol.critic.alpha == pytest.approx(float(np.exp(best["critic"]["log_alpha"])))
    n = min(best["env_steps"], len(ck["replay"]["obs"]))
    np.testing.assert_array_equal(pol.critic.agent_states, ck["replay"]["obs"][:n].numpy())


def test_an_old_policy_file_still_loads_and_takes_the_checkpoints_critic(run, tmp_path):
    data = torch.load(run / "policy.pt", weights_only=True)
    data.pop("critic")
    data["version"] = 1  # the format before the critic was kept
    old = run / "old_policy.pt"
    torch.save(data, old)
    pol = load_policy(old)
    assert pol.critic is None and pol.info == load_policy(run / "policy.pt").info
    critic = load_critic(old)  # the final agent of checkpoint.pt beside it
    ck = load_checkpoint(run / "checkpoint.pt")
    assert _same(critic.q.state_dict(), ck["agent"]["q"]) and _same(critic.actor.state_dict(), ck["agent"]["policy"])
    assert "checkpoint.pt" in critic.source
    alone = tmp_path / "policy.pt"
    torch.save(data, alone)
    with pytest.raises(PolicyError, match="holds no critic"):
        load_critic(alone)
    data["version"] = 7
    torch.save(data, alone)
    with pytest.raises(PolicyError, match="version 7"):
        load_policy(alone)


def test_the_advantage_of_the_agents_own_action_is_zero(opinion, small_demos):
    obs = small_demos[1].transitions().observations[::7]
    mu = opinion.critic.mu(obs)
    np.testing.assert_allclose(opinion.evaluate(obs, mu).advantage, 0.0, atol=1e-5)
    other = opinion.evaluate(obs, np.clip(mu + 0.5, -1, 1)).advantage
    assert np.abs(other).max() > 1e-3  # another action is not the agent's


def test_z_is_the_percentile_among_the_expert_steps_at_that_depth(opinion, small_demos):
    tr = small_demos[1].transitions()
    rng = np.random.default_rng(0)
    b = opinion.evaluate(tr.observations, rng.uniform(-1, 1, tr.actions.shape))
    assert np.all((b.z >= 0) & (b.z <= 100))
    own = opinion.evaluate(tr.observations, tr.actions)  # the experts themselves: spread over the range
    assert 30 < float(np.median(own.z)) < 70
    depth = own.depth_mm[:1]
    assert opinion.expert_percentile(np.array([1e9]), depth)[0] == 100.0
    assert opinion.expert_percentile(np.array([-1e9]), depth)[0] == 0.0


def test_the_gate_fires_far_away_and_not_on_expert_states(opinion, small_demos):
    tr = small_demos[1].transitions()
    own = opinion.evaluate(tr.observations, tr.actions)
    assert not own.far.any()  # every expert state is in the reference: distance 0
    assert own.disagree.mean() <= 0.02  # the disagreement gate is the experts' own P99
    far = tr.observations[len(tr.observations) // 2].copy()
    far[0:3] += 8.0  # the tip 8 cm away from anything visited
    far[9:12] = [30.0, -30.0, 30.0]  # and a force no one felt
    step = opinion.step(far, tr.actions[0])
    assert step.gated and "nearest agent or expert state" in step.reason
    assert step.distance > opinion.distance_threshold
    calm = opinion.step(tr.observations[10], tr.actions[10])
    assert calm.distance == 0.0 and (not calm.gated or "disagree" in calm.reason)


def test_guidance_with_the_critic_is_deterministic_and_shown_only_when_allowed(run, opinion, small_anatomy,
                                                                              small_demos, tmp_path):
    root, demos = small_demos
    policy = load_policy(run / "policy.pt")
    cohort = ExpertCohort.from_trajectories(small_anatomy, demos.trajectories())
    tr = demos.transitions()
    rng = np.random.default_rng(3)
    seq = [(tr.observations[i], rng.uniform(-1, 1, 5)) for i in range(0, 200, 5)]

    def guide(**kw):
        coach = Instructor(policy, cohort, critic=opinion, **kw)
        return [coach.step(o, {"time_s": k * DT}, a) for k, (o, a) in enumerate(seq)]

    first, second = guide(), guide()
    assert first == second
    assert all(g.critic is not None and 0 <= g.critic.z <= 100 for g in first)
    assert not any(g.show_critic for g in first)  # never validated: hidden from trainees
    assert all(g.show_critic for g in guide(research_view=True))
    assert Instructor(policy, cohort).step(seq[0][0], {"time_s": 0.0}, seq[0][1]).critic is None
    # the validation verdict counts for the critic it names only
    results = tmp_path / "critic-validation.json"
    tests = {f"t{i}": {"passed": True} for i in range(5)}
    results.write_text(json.dumps({"passed": True, "critic_fingerprint": opinion.critic.fingerprint(),
                                   "tests": tests}))
    ok = CriticOpinion.from_demos(opinion.critic, cohort, root, validation=CriticValidation.read(results))
    assert ok.validated and Instructor(policy, cohort, critic=ok).step(seq[0][0], {}, seq[0][1]).show_critic
    results.write_text(json.dumps({"passed": True, "critic_fingerprint": "another critic", "tests": tests}))
    other = CriticOpinion.from_demos(opinion.critic, cohort, root, validation=CriticValidation.read(results))
    assert not other.validated
    results.write_text(json.dumps({"passed": False, "critic_fingerprint": opinion.critic.fingerprint(),
                                   "tests": {**tests, "t4": {"passed": False}}}))
    assert not CriticOpinion.from_demos(opinion.critic, cohort, root,
                                        validation=CriticValidation.read(results)).validated
    with pytest.raises(ValueError, match="not found"):
        CriticValidation.read(tmp_path / "missing.json")


def test_critic_config_is_validated():
    from hysteroguide.instructor import CriticConfig

    with pytest.raises(ValueError, match="distance_percentile"):
        CriticConfig(distance_percentile=100.0)
    with pytest.raises(ValueError, match="distance_folds"):
        CriticConfig(distance_folds=1)
