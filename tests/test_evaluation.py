"""Comparison statistics on known samples, the report from a real (tiny) pipeline run, evaluate/reproduce CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch
from scipy.stats import mannwhitneyu
from typer.testing import CliRunner

from hysteroguide.agents.networks import TanhGaussianPolicy
from hysteroguide.agents.policy import save_policy
from hysteroguide.cli import app
from hysteroguide.evaluation import compare_cohorts, mann_whitney
from hysteroguide.metrics import METRIC_NAMES

runner = CliRunner()
SMALL = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
         "--set", "target_visual_faces=4000"]


def test_mann_whitney_matches_scipy_and_hand_values():
    a, b = [1.0, 2.0, 3.0], [4.0, 5.0, 6.0]
    res = mann_whitney(a, b)
    assert res["u"] == 0.0 and res["effect_size"] == -1.0
    assert res["p_value"] == pytest.approx(0.1)  # exact two-sided: 2 / C(6, 3)
    rng = np.random.default_rng(3)
    x, y = rng.normal(0, 1, 40), rng.normal(0.8, 1, 25)
    ref = mannwhitneyu(x, y, alternative="two-sided")
    res = mann_whitney(x, y)
    assert res["u"] == ref.statistic and res["p_value"] == pytest.approx(ref.pvalue)
    # rank-biserial by counting pairs: P(x > y) - P(x < y)
    diff = x[:, None] - y[None, :]
    assert res["effect_size"] == pytest.approx((diff > 0).mean() - (diff < 0).mean())
    assert math.isnan(mann_whitney([math.nan], [1.0])["p_value"])


def attempt(**values):
    row = {name: 1.0 for name in METRIC_NAMES}
    row.update({"success": True, "n_steps": 10, **values})
    return row


def test_wins_are_counted_on_medians():
    agent = [attempt(max_force_N=2.0, integral_force_Ns=1.0, force_fft=100.0, execution_time_s=5.0 + i)
             for i in range(5)]
    experts = [attempt(max_force_N=1.0, integral_force_Ns=3.0, force_fft=100.0, execution_time_s=20.0 + i)
               for i in range(5)]
    res = compare_cohorts(agent, experts)
    better = {k: v["better"] for k, v in res["comparison"].items()}
    assert better == {"max_force_N": "experts", "integral_force_Ns": "agent", "force_fft": "tie",
                      "execution_time_s": "agent"}
    assert res["wins"] == 2
    assert res["agent"]["max_force_N"]["median"] == 2.0 and res["experts"]["execution_time_s"]["median"] == 22.0
    assert res["agent"]["success_rate"] == 1.0
    failed = [attempt(execution_time_s=math.nan, success=False)] * 3
    res = compare_cohorts(failed, experts)
    assert res["agent"]["success_rate"] == 0.0 and res["comparison"]["execution_time_s"]["better"] == "tie"


PUBLISH_CALLS: list[tuple] = []


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory, small_params):
    from hysteroguide.evaluation import defaults

    real = defaults.publish_default_policy

    def spy(*args, **kwargs):
        PUBLISH_CALLS.append(args)
        return real(*args, **kwargs)

    out = tmp_path_factory.mktemp("repro") / "tiny"
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(defaults, "publish_default_policy", spy)
        res = runner.invoke(app, ["reproduce", "--preset", "tiny", "--out", str(out), *SMALL])
    assert res.exit_code == 0, res.output
    return out


def test_reproduce_from_the_cli_offers_its_agent_to_the_trainer_cache(reproduced, small_params):
    """The CLI passes the anatomy; the pipeline still offers its run as the default agent (the tiny preset is not
    that run, so nothing is cached)."""
    assert len(PUBLISH_CALLS) == 1 and PUBLISH_CALLS[0][4] == small_params
    assert json.loads((reproduced / "results.json").read_text())["default_agent"] is None


def test_reproduce_writes_results_and_a_self_contained_report(reproduced):
    results = json.loads((reproduced / "results.json").read_text())
    for who in ("agent", "experts"):
        assert 0.0 <= results[who]["success_rate"] <= 1.0
        for k in ("max_force_N", "integral_force_Ns", "force_fft", "execution_time_s"):
            assert set(results[who][k]) >= {"median", "sd"}
    assert results["experts"]["n_trials"] == 2 and results["agent"]["n_trials"] == 2
    assert results["wins"] == sum(v["better"] == "agent" for v in results["comparison"].values())
    html = (reproduced / "report.html").read_text()
    assert html.count("data:image/png;base64,") == 3 and "<img" in html and "src=\"http" not in html
    assert f"{results['wins']} / 4" in html
    assert len(list((reproduced / "eval" / "trajectories").glob("*.npz"))) == 2
    assert (reproduced / "train" / "policy.pt").is_file()


def test_reproduce_refuses_a_used_folder_and_unknown_preset(reproduced, tmp_path):
    before = (reproduced / "results.json").read_bytes()
    res = runner.invoke(app, ["reproduce", "--out", str(reproduced)])
    assert res.exit_code == 2 and "already holds files" in res.output
    assert (reproduced / "results.json").read_bytes() == before
    res = runner.invoke(app, ["reproduce", "--preset", "huge", "--out", str(tmp_path / "x")])
    assert res.exit_code == 2 and "huge" in res.output and not (tmp_path / "x").exists()


def test_evaluate_writes_episodes_and_compares(reproduced, tmp_path):
    out = tmp_path / "ev"
    res = runner.invoke(app, ["evaluate", "--policy", str(reproduced / "train" / "policy.pt"), "--episodes", "2",
                              "--out", str(out), "--experts", str(reproduced / "demos"), *SMALL])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_trials"] == 2 and "comparison" in summary
    episodes = json.loads((out / "episodes.json").read_text())
    assert [e["episode"] for e in episodes] == [0, 1]
    assert len(list((out / "trajectories").glob("*.npz"))) == 2
    # the same seed gives the same episodes as the pipeline's evaluation
    first = json.loads((reproduced / "eval" / "episodes.json").read_text())
    assert [e["seed"] for e in first] == [e["seed"] for e in episodes]
    assert [e["max_force_N"] for e in first] == [e["max_force_N"] for e in episodes]


def test_policy_missing_or_not_matching_the_env_exits_2(tmp_path):
    res = runner.invoke(app, ["evaluate", "--policy", str(tmp_path / "none.pt"), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "none.pt: policy file not found" in res.output
    wrong = tmp_path / "wrong.pt"
    save_policy(wrong, TanhGaussianPolicy(7, 5, (16, 16)), obs_dim=7, act_dim=5, hidden_sizes=(16, 16),
                log_std_bounds=(-20.0, 2.0), env_settings={})
    res = runner.invoke(app, ["evaluate", "--policy", str(wrong), "--out", str(tmp_path / "o"), *SMALL])
    assert res.exit_code == 2 and "observations (7,)" in res.output and not (tmp_path / "o").exists()
    torch.save({"format": "something else"}, tmp_path / "other.pt")
    res = runner.invoke(app, ["play", "--policy", str(tmp_path / "other.pt")])
    assert res.exit_code == 2 and "not a hysteroguide policy file" in res.output
