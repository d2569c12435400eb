"""Several policies acting as one: the mean of their deterministic actions, in a policy file of its own."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from hysteroguide.agents import PolicyError, load_critic, load_policy, save_ensemble, save_policy
from hysteroguide.agents.networks import QEnsemble, TanhGaussianPolicy
from hysteroguide.cli import app

runner = CliRunner()


def _policy(path, seed, hidden=(16, 16), settings=None, critic=False):
    torch.manual_seed(seed)
    net = TanhGaussianPolicy(12, 5, hidden)
    entry = None
    if critic:  # a critic entry as the trainer writes it (random weights: only its use is tested)
        q = QEnsemble(12, 5, (16, 16), 2, layer_norm=True)
        entry = {"variant": "modern", "hidden_sizes": [16, 16], "n_critics": 2, "layer_norm": True, "gamma": 0.99,
                 "q_state_dict": q.state_dict(), "v_state_dict": None, "log_alpha": 0.0,
                 "agent_states": torch.zeros(1, 12)}
    return save_policy(path, net, obs_dim=12, act_dim=5, hidden_sizes=hidden, log_std_bounds=(-20.0, 2.0),
                       env_settings=settings or {"anatomy": {"flexion_angle_deg": 140}}, info={"seed": seed},
                       critic=entry)


def test_the_ensembles_action_is_the_mean_of_its_members(tmp_path):
    paths = [_policy(tmp_path / f"p{i}.pt", i, hidden) for i, hidden in enumerate([(16, 16), (8,), (32, 16, 8)])]
    members = [load_policy(p) for p in paths]
    out = save_ensemble(tmp_path / "ens.pt", members)
    ens = load_policy(out)
    rng = np.random.default_rng(0)
    for obs in rng.normal(size=(20, 12)).astype(np.float32):
        acts = np.array([m(obs) for m in members])
        assert np.allclose(ens(obs), acts.mean(0), atol=1e-6)
        assert not np.allclose(acts[0], acts[1])  # the members differ: the mean is not any one of them
    assert ens.env_settings == members[0].env_settings and ens.critic is None and ens.encoder is None
    sources = ens.info["members"]
    assert [s["path"] for s in sources] == [str(p) for p in paths] and [s["info"]["seed"] for s in sources] == [0, 1, 2]
    assert all(len(s["sha256"]) == 64 for s in sources)
    (tmp_path / "checkpoint.pt").write_bytes(b"")  # another run's checkpoint beside it is not its critic
    with pytest.raises(PolicyError, match="an ensemble of 3 policies holds no critic"):
        load_critic(out)
    # an ensemble of an ensemble and a policy: the members are flattened, the mean weighs each actor once
    again = load_policy(save_ensemble(tmp_path / "ens2.pt", [ens, load_policy(_policy(tmp_path / "p3.pt", 3))]))
    assert len(again.net.members) == 4
    obs = rng.normal(size=12).astype(np.float32)
    four = [*members, load_policy(tmp_path / "p3.pt")]
    assert np.allclose(again(obs), np.mean([m(obs) for m in four], axis=0), atol=1e-6)


def test_the_vote_takes_the_proposal_the_critics_value_most(tmp_path):
    members = [load_policy(_policy(tmp_path / f"p{i}.pt", i, critic=True)) for i in range(3)]
    ens = load_policy(save_ensemble(tmp_path / "vote.pt", members, "vote"))
    assert ens.net.rule == "vote" and ens.info["ensemble"] == "vote"
    rng = np.random.default_rng(1)
    picked = set()
    for obs in rng.normal(size=(40, 12)).astype(np.float32):
        proposals = np.array([m(obs) for m in members])
        # each critic's pessimistic value (the min over its Q members) of every proposal, averaged over critics
        score = np.mean([m.critic.q_values(np.repeat(obs[None], 3, 0), proposals).min(0) for m in members], axis=0)
        j = int(np.argmax(score))
        assert np.allclose(ens(obs), proposals[j], atol=1e-6)
        picked.add(j)
    assert len(picked) > 1  # the critics disagree across states: not one member always
    # a batch gives each row its own choice, the same as one by one
    batch = torch.as_tensor(rng.normal(size=(8, 12)).astype(np.float32))
    with torch.no_grad():
        together = ens.net.deterministic(batch).numpy()
    assert np.allclose(together, [ens(o) for o in batch.numpy()], atol=1e-6)
    with pytest.raises(PolicyError, match="holds no critic, which the vote needs"):
        save_ensemble(tmp_path / "v2.pt", [members[0], load_policy(_policy(tmp_path / "nc.pt", 9))], "vote")
    with pytest.raises(PolicyError, match="rule 'median'"):
        save_ensemble(tmp_path / "v3.pt", members, "median")


def test_members_that_do_not_fit_together_are_refused(tmp_path):
    a = load_policy(_policy(tmp_path / "a.pt", 0))
    with pytest.raises(PolicyError, match="at least 2"):
        save_ensemble(tmp_path / "e.pt", [a])
    other = load_policy(_policy(tmp_path / "b.pt", 1, settings={"anatomy": {"flexion_angle_deg": 200}}))
    with pytest.raises(PolicyError, match=r"b\.pt: trained on other env settings .*\(anatomy\)"):
        save_ensemble(tmp_path / "e.pt", [a, other])
    torch.manual_seed(0)
    small = load_policy(save_policy(tmp_path / "c.pt", TanhGaussianPolicy(7, 5, (8,)), obs_dim=7, act_dim=5,
                                    hidden_sizes=(8,), log_std_bounds=(-20.0, 2.0), env_settings=a.env_settings))
    with pytest.raises(PolicyError, match=r"c\.pt: observations \(7,\)"):
        save_ensemble(tmp_path / "e.pt", [a, small])
    assert not (tmp_path / "e.pt").exists()


def test_the_ensemble_command(tmp_path):
    paths = [str(_policy(tmp_path / f"p{i}.pt", i)) for i in range(3)]
    out = tmp_path / "ens.pt"
    res = runner.invoke(app, ["ensemble", *sum((["--policy", p] for p in paths), []), "--rule", "mean",
                              "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert len(load_policy(out).net.members) == 3 and load_policy(out).net.rule == "mean"
    before = out.read_bytes()
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--policy", paths[1], "--out", str(out)])
    assert res.exit_code == 2 and "already exists" in res.output and out.read_bytes() == before
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--rule", "mean", "--out", str(tmp_path / "one.pt")])
    assert res.exit_code == 2 and "at least 2" in res.output and not (tmp_path / "one.pt").exists()
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--policy", str(tmp_path / "missing.pt"),
                              "--rule", "mean", "--out", str(tmp_path / "m.pt")])
    assert res.exit_code == 2 and "missing.pt: policy file not found" in res.output
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--policy", paths[1], "--rule", "mean",
                              "--out", str(tmp_path / "e.json")])
    assert res.exit_code == 2 and "ends in .pt" in res.output
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--policy", paths[1], "--out", str(tmp_path / "v.pt")])
    assert res.exit_code == 2 and "holds no critic" in res.output and not (tmp_path / "v.pt").exists()
    critics = [str(_policy(tmp_path / f"c{i}.pt", i, critic=True)) for i in range(2)]
    res = runner.invoke(app, ["ensemble", "--policy", critics[0], "--policy", critics[1],
                              "--out", str(tmp_path / "v.pt")])
    assert res.exit_code == 0 and load_policy(tmp_path / "v.pt").net.rule == "vote"  # the default rule
    res = runner.invoke(app, ["ensemble", "--policy", paths[0], "--policy", paths[1], "--rule", "best",
                              "--out", str(tmp_path / "b.pt")])
    assert res.exit_code == 2 and "--rule 'best'" in res.output
    json.dumps(load_policy(out).info)  # plain data: the evaluation folders copy it
