"""The anatomy distribution, the difficulty score and strata, the versioned bank and `hysteroguide anatomy bank`."""

from __future__ import annotations

import dataclasses
import json
import math
import time
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hysteroguide.anatomy import AnatomyParams
from hysteroguide.anatomy import bank as bank_module
from hysteroguide.anatomy.bank import (
    DEFAULT_BANK,
    SPLITS,
    BankError,
    BankSpec,
    build_split,
    check_disjoint,
    load_bank,
    manifest_path,
    plan_split,
    read_split,
)
from hysteroguide.anatomy.difficulty import SCOPE_DIAMETER_MM, difficulty, stratum_of
from hysteroguide.anatomy.distribution import DRAWN_FIELDS, AnatomyDistribution
from hysteroguide.cli import app

EXAMPLES = Path(__file__).parent.parent / "examples"
COARSE = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
          "--set", "target_visual_faces=4000"]


@pytest.fixture(scope="module")
def samples():
    rng = np.random.default_rng(2026)
    dist = AnatomyDistribution()
    return [dist.sample(rng) for _ in range(10_000)]


def test_every_sampled_anatomy_lies_in_the_documented_ranges(samples):
    base = AnatomyParams()
    d = AnatomyDistribution()
    c_lo = 3.0 * (d.external_os_speed_m_s.lo ** 2), 3.0 * (d.internal_os_speed_m_s.lo ** 2)
    c_hi = 3.0 * (d.external_os_speed_m_s.hi ** 2), 3.0 * (d.internal_os_speed_m_s.hi ** 2)
    for p in samples:
        assert 90.0 <= p.flexion_angle_deg <= 210.0
        assert 12.0 <= p.canal_length_mm <= 50.0
        assert 2.0 <= p.isthmus_length_mm <= min(12.0, 0.6 * p.canal_length_mm)
        assert 3.0 <= p.internal_os_diameter_mm <= p.external_os_diameter_mm <= p.mid_canal_diameter_mm <= 10.0
        assert 0.0 <= p.stenosis_factor <= 0.75
        if p.stenosis_factor > 0:
            assert p.internal_os_effective_diameter_mm < 3.0
        assert 20.0 <= p.cervix_outer_diameter_mm <= 30.0
        assert -20.0 <= p.version_deg <= -2.0 or 5.0 <= p.version_deg <= 30.0
        assert 0.0 <= p.tortuosity_mm <= 0.5 or 1.0 <= p.tortuosity_mm <= 4.0
        assert p.tortuosity_mm <= 0.5 * p.canal_length_mm / math.pi + 1e-9  # a bow gmsh meshes
        assert c_lo[0] - 0.01 <= p.external_os_young_kpa <= c_hi[0] + 0.01
        assert c_lo[1] - 0.01 <= p.internal_os_young_kpa <= c_hi[1] + 0.01
        assert 2.76 <= p.myometrium_young_kpa <= 11.31
        for name, value in p.to_dict().items():  # every other field (mesh sizes included) is the base's
            if name not in DRAWN_FIELDS:
                assert value == getattr(base, name), name


def test_sampled_proportions_match_the_sources(samples):
    n = len(samples)
    tol = 4 * math.sqrt(0.25 / n)  # 4 standard errors
    assert abs(np.mean([p.flexion_angle_deg > 180 for p in samples]) - 0.161) < tol
    assert abs(np.mean([p.version_deg < 0 for p in samples]) - 0.152) < tol
    assert abs(np.mean([p.stenosis_factor > 0 for p in samples]) - 0.10) < tol
    assert abs(np.mean([p.tortuosity_mm >= 1.0 for p in samples]) - 0.82) < tol
    ante = np.array([p.flexion_angle_deg for p in samples if p.flexion_angle_deg <= 180])
    # Normal(131.9, 22.9) cut at 90 and 180: truncated mean 132.6, SD 19.9 (closed form)
    assert abs(ante.mean() - 132.6) < 1.0 and abs(ante.std() - 19.9) < 1.0
    speeds = np.sqrt(np.array([[p.external_os_young_kpa, p.internal_os_young_kpa] for p in samples]) / 3.0)
    assert 0.4 < np.corrcoef(speeds.T)[0, 1] < 0.6  # the os correlation 0.5


def test_the_same_seed_gives_the_same_bank_and_versions_differ():
    for split in SPLITS:
        a, b = plan_split(split), plan_split(split)
        assert [e.params for e in a] == [e.params for e in b]
        assert len(a) == DEFAULT_BANK.size(split)
    v2 = dataclasses.replace(DEFAULT_BANK, version=2)
    assert plan_split("validation", v2)[0].params != plan_split("validation")[0].params
    # a smaller train/validation split is the prefix of the full one (candidate i has its own generator)
    small = plan_split("validation", DEFAULT_BANK.with_size("validation", 5))
    assert [e.params for e in small] == [e.params for e in plan_split("validation")[:5]]


def test_the_test_split_shares_no_anatomy_with_train_or_validation():
    check_disjoint()
    keys = {s: {e.mesh_key for e in plan_split(s)} for s in SPLITS}
    assert not keys["test"] & keys["train"] and not keys["test"] & keys["validation"]
    assert not keys["train"] & keys["validation"]
    assert len(keys["test"]) == 50 and len(keys["train"]) == 200  # no duplicates inside a split either


def test_the_test_split_is_stratified_with_retroflexed_and_stenotic_anatomies():
    entries = plan_split("test")
    d = [e.difficulty for e in entries]
    assert {s: sum(x.stratum == s for x in d) for s in ("easy", "medium", "hard")} == {
        "easy": 15, "medium": 20, "hard": 15}
    assert sum(x.retroflexed for x in d) >= 5 and sum(x.stenotic for x in d) >= 5
    assert sum(x.retroflexed and x.stenotic for x in d) >= 2
    assert [e.draw for e in entries] == sorted(e.draw for e in entries)
    assert [e.index for e in entries] == list(range(50))


def test_difficulty_of_hand_made_anatomies():
    straight_wide = AnatomyParams(flexion_angle_deg=180.0, version_deg=0.0, tortuosity_mm=0.0,
                                  internal_os_diameter_mm=8.0, external_os_diameter_mm=9.0,
                                  mid_canal_diameter_mm=10.0, internal_os_young_kpa=30.0)
    easy = difficulty(straight_wide)
    assert easy.stratum == "easy" and easy.score == pytest.approx(0.0)
    assert not (easy.retroflexed or easy.stenotic or easy.retroverted)
    hard = difficulty(AnatomyParams.from_toml(EXAMPLES / "anatomy-retroflexed-stenotic.toml"))
    assert hard.retroflexed and hard.stenotic is False  # 4 mm x (1 - 0.25) = 3.0 mm: at the threshold
    worse = AnatomyParams.from_toml(EXAMPLES / "anatomy-retroflexed-stenotic.toml").replace(stenosis_factor=0.4)
    both = difficulty(worse)
    assert both.retroflexed and both.stenotic and both.stratum == "hard"
    assert both.narrowest_lumen_mm == pytest.approx(2.4) and both.lumen == 1.0
    # each component moves the score the documented way
    base = AnatomyParams()
    assert difficulty(base.replace(flexion_angle_deg=100.0)).score > difficulty(base).score
    assert difficulty(base.replace(stenosis_factor=0.3)).score > difficulty(base).score
    assert difficulty(base.replace(tortuosity_mm=4.0)).score > difficulty(base).score
    assert difficulty(base.replace(internal_os_young_kpa=70.0)).score > difficulty(base).score
    assert difficulty(base, scope_diameter_mm=3.0).lumen < difficulty(base).lumen
    assert stratum_of(0.0, retroflexed=True, stenotic=False) == "medium"
    assert stratum_of(0.0, retroflexed=True, stenotic=True) == "hard"


def test_difficulty_uses_the_scope_diameter_of_the_physics():
    from hysteroguide.physics.types import ScopeParams

    assert SCOPE_DIAMETER_MM == pytest.approx(ScopeParams().outer_diameter_m * 1e3)


def _fake_mesher(fail_draw_params: set, calls: list):
    def mesh(params):
        calls.append(params)
        if params in fail_draw_params:
            fail_draw_params.discard(params)
            raise RuntimeError("gmsh: fake meshing failure")
        return {"n_tetrahedra": 1}

    return mesh


@pytest.mark.parametrize("split", ["train", "test"])
def test_a_failed_mesh_is_replaced_and_recorded(tmp_path, monkeypatch, split):
    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path))
    spec = BankSpec(name="failing", train_size=3, test_size=4)
    planned = plan_split(split, spec)
    victim = planned[1]
    calls: list = []
    monkeypatch.setattr(bank_module, "_mesh", _fake_mesher({victim.params}, calls))
    messages = []
    result = build_split(split, spec, workers=1, progress=lambda done, total, msg: messages.append(msg))
    assert len(result.entries) == len(planned) and len(calls) == len(planned) + 1
    assert [r.draw for r in result.replaced] == [victim.draw]
    rep = result.replaced[0]
    assert "fake meshing failure" in rep.error and rep.index == 1 and rep.params == victim.params
    new = result.entries[1]
    assert new.draw == rep.replaced_by_draw != victim.draw and new.params != victim.params
    if split == "test":  # the replacement keeps the stratum and flags, so the quotas hold
        assert new.difficulty.stratum == victim.difficulty.stratum
        assert (new.difficulty.retroflexed, new.difficulty.stenotic) == (victim.difficulty.retroflexed,
                                                                          victim.difficulty.stenotic)
    else:
        assert new.draw == len(planned)  # the next draw of the stream
    assert sum(m is not None and "failed to mesh" in m for m in messages) == 1
    record = json.loads(manifest_path(split, spec).read_text())
    assert record["replaced"][0]["error"].startswith("RuntimeError: gmsh: fake meshing failure")
    assert record["anatomies"][1]["draw"] == new.draw
    assert read_split(split, spec).replaced[0].draw == victim.draw


_HANG: dict[str, AnatomyParams] = {}


def _hanging_mesher(params: AnatomyParams) -> dict[str, int]:
    """Module-level (a pool pickles it by name; forked workers see ``_HANG``): hangs on the victim, as gmsh can."""
    if params == _HANG.get("victim"):
        time.sleep(600)
    return {"n_tetrahedra": 1}


def test_a_hanging_mesh_times_out_and_is_replaced(tmp_path, monkeypatch):
    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path))
    spec = BankSpec(name="hanging", validation_size=3)
    planned = plan_split("validation", spec)
    _HANG["victim"] = planned[0].params
    monkeypatch.setattr(bank_module, "_mesh", _hanging_mesher)
    t0 = time.perf_counter()
    result = build_split("validation", spec, workers=2, mesh_timeout_s=1.5)
    assert time.perf_counter() - t0 < 30
    assert [r.draw for r in result.replaced] == [planned[0].draw]
    assert result.replaced[0].error == "TimeoutError: meshing took over 1.5 s"
    assert [e.draw for e in result.entries] == [3, 1, 2]


def test_too_many_failed_meshes_stop_the_build(tmp_path, monkeypatch):
    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path))

    def always_fails(params):
        raise RuntimeError("gmsh: no volume")

    monkeypatch.setattr(bank_module, "_mesh", always_fails)
    with pytest.raises(BankError, match="more than 5 meshes failed"):
        build_split("train", BankSpec(name="hopeless", train_size=2), workers=1)
    assert not manifest_path("train", BankSpec(name="hopeless", train_size=2)).exists()


def test_an_unbuilt_split_is_a_one_line_error(tmp_path, monkeypatch):
    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path))
    with pytest.raises(BankError, match="hysteroguide anatomy bank --split test"):
        load_bank("test")
    with pytest.raises(BankError, match="unknown split 'tests'"):
        plan_split("tests")


def test_cli_bank_on_a_tiny_bank_writes_bank_json_and_contact_sheet(tmp_path, small_params):
    out = tmp_path / "bank"
    r = CliRunner().invoke(app, ["anatomy", "bank", "--split", "validation", "--size", "2", "--out", str(out),
                                 "--workers", "2", *COARSE])
    assert r.exit_code == 0, r.output
    record = json.loads((out / "bank.json").read_text())
    assert record["split"] == "validation" and record["size"] == 2 and len(record["anatomies"]) == 2
    first = record["anatomies"][0]
    assert first["params"]["target_tetrahedra"] == 500 and first["difficulty"]["stratum"] in ("easy", "medium", "hard")
    assert {"retroflexed", "stenotic"} <= set(first["difficulty"]) and "replaced" in record
    assert record["distribution"]["flexion_angle_deg"].startswith("retroflexed with p=0.161")
    assert (out / "contact_sheet.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the same two anatomies come back from the cache
    spec = BankSpec(base=small_params).with_size("validation", 2)
    anatomies = load_bank("validation", spec)
    assert [a.params for a in anatomies] == [e.params for e in plan_split("validation", spec)]
    assert all(a.n_tetrahedra > 200 for a in anatomies)


@pytest.mark.parametrize(("args", "message"), [
    (["--split", "tests"], "--split 'tests': choose one of train, validation, test"),
    (["--split", "test", "--set", "flexion_angle_deg=150"], "--set flexion_angle_deg: drawn by the bank"),
    (["--split", "test", "--set", "target_tetrahedra=5"], "target_tetrahedra=5 must be in [200, 50000]"),
    (["--split", "test", "--workers", "-1"], "--workers -1: must be >= 0"),
])
def test_cli_bank_bad_input_exits_2_and_writes_nothing(tmp_path, args, message):
    out = tmp_path / "never"
    r = CliRunner().invoke(app, ["anatomy", "bank", "--out", str(out), *args])
    assert r.exit_code == 2, r.output
    assert message in r.output and len(r.output.strip().splitlines()) == 1
    assert not out.exists()


def test_cli_anatomy_without_out_or_with_misplaced_options_exits_2(tmp_path):
    r = CliRunner().invoke(app, ["anatomy"])
    assert r.exit_code == 2 and "missing option --out" in r.output
    r = CliRunner().invoke(app, ["anatomy", "--out", str(tmp_path / "x"), "bank", "--split", "test",
                                 "--out", str(tmp_path / "y")])
    assert r.exit_code == 2 and "put them after 'bank'" in r.output
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()


def test_training_over_a_bank_split_draws_its_anatomies(tmp_path, small_params, small_demos):
    """`train --anatomies validation`: each reset draws one of the split's anatomies; the policy file records the
    split, and its env rebuilt from the settings draws from the same anatomies."""
    from hysteroguide.agents.policy import load_policy
    from hysteroguide.envs.settings import env_from_settings

    root, _ = small_demos
    r = CliRunner().invoke(app, ["anatomy", "bank", "--split", "validation", "--size", "2", "--out",
                                 str(tmp_path / "bank"), "--workers", "1", *COARSE])
    assert r.exit_code == 0, r.output
    out = tmp_path / "run"
    tiny = ["--option", "schedule.pretrain_updates=10", "--option", "schedule.learning_starts=16",
            "--option", "sac.batch_size=16", "--option", "schedule.buffer_size=5000",
            "--option", "schedule.eval_every=0"]
    r = CliRunner().invoke(app, ["train", "--anatomies", "validation", "--bank-size", "2", "--episodes", "1",
                                 "--demos", str(root), "--out", str(out), *tiny, *COARSE])
    assert r.exit_code == 0, r.output
    settings = load_policy(out / "policy.pt").env_settings
    bank = [e.params for e in plan_split("validation", BankSpec(base=small_params).with_size("validation", 2))]
    assert settings["anatomy_choices"]["source"].endswith(" validation")
    assert [p["flexion_angle_deg"] for p in settings["anatomy_choices"]["anatomies"]] == [
        p.flexion_angle_deg for p in bank]
    env = env_from_settings(settings)
    seen = set()
    for seed in range(8):
        env.reset(seed=seed)
        u = env.unwrapped
        assert u.anatomy.params in bank
        assert bank[u.anatomy_choice] == u.anatomy.params  # the drawn choice is named
        env.step(np.zeros(5, dtype=np.float32))
        assert u.current_trajectory().metadata["anatomy_choice"] == u.anatomy_choice
        seen.add(u.anatomy.params.flexion_angle_deg)
    assert len(seen) == 2
    rows = [json.loads(line) for line in (out / "metrics.jsonl").read_text().splitlines()]
    trained = [row for row in rows if row.get("phase") != "pretrain"]
    assert len(trained) == 1 and trained[0]["rollout/anatomy"] in (0, 1)  # which anatomy each episode was on
    r = CliRunner().invoke(app, ["train", "--anatomies", "test", "--out", str(tmp_path / "x"), "--demos", str(root),
                                 *COARSE])
    assert r.exit_code == 2 and "not built yet" in r.output and not (tmp_path / "x").exists()
    # evaluating on another split than the training one (the kept policy chosen there)
    evaluated = [*tiny[:-1], "schedule.eval_every=1", "--option", "schedule.eval_episodes=2"]
    r = CliRunner().invoke(app, ["train", "--anatomies", "validation", "--eval-anatomies", "validation",
                                 "--bank-size", "2", "--episodes", "1", "--demos", str(root),
                                 "--out", str(tmp_path / "ev-run"), *evaluated, *COARSE])
    assert r.exit_code == 0, r.output
    assert "on 2 starts over" in r.output and "validation" in r.output
    rows = [json.loads(line) for line in (tmp_path / "ev-run" / "metrics.jsonl").read_text().splitlines()]
    assert [row["episode"] for row in rows if "eval/success_rate" in row] == [1]
    for args, message in ((["--eval-anatomies", "test"], "--eval-anatomies"),
                          (["--eval-anatomies", "validation", *tiny], "schedule.eval_every")):
        r = CliRunner().invoke(app, ["train", "--anatomies", "validation", "--bank-size", "2", "--demos", str(root),
                                     "--out", str(tmp_path / "y"), *args, *COARSE])
        assert r.exit_code == 2 and message in r.output and not (tmp_path / "y").exists(), r.output
    # the policy on every anatomy of the split, per stratum
    ev = tmp_path / "eval"
    r = CliRunner().invoke(app, ["evaluate", "--policy", str(out / "policy.pt"), "--split", "validation",
                                 "--bank-size", "2", "--episodes", "1", "--out", str(ev), *COARSE])
    assert r.exit_code == 0, r.output
    summary = json.loads((ev / "summary.json").read_text())
    assert summary["n_anatomies"] == 2 and [row["flexion_angle_deg"] for row in summary["per_anatomy"]] == [
        p.flexion_angle_deg for p in bank]
    assert sum(b["n_anatomies"] for b in summary["per_stratum"].values()) == 2
    assert summary["overall"]["n_trials"] == 2 and (ev / "anatomy_001" / "episodes.json").is_file()
    for row in summary["per_anatomy"]:  # how each anatomy's episodes ended, and where along the path
        assert sum(row["outcomes"].values()) == 1 and row["n_checkpoints"] == small_params.n_checkpoints
        assert len(row["checkpoints_reached"]) == 1 and 0 <= row["checkpoints_reached"][0] <= row["n_checkpoints"]
        assert (row["checkpoints_reached"][0] == row["n_checkpoints"]) == (row["outcomes"].get("success") == 1)
    r = CliRunner().invoke(app, ["evaluate", "--policy", str(out / "policy.pt"), "--split", "test",
                                 "--out", str(tmp_path / "ev2"), *COARSE])
    assert r.exit_code == 2 and "not built yet" in r.output and not (tmp_path / "ev2").exists()


def test_the_expert_cohort_on_a_bank_split(tmp_path, small_params):
    """`demos generate --split`: one dataset per anatomy, the experts' success per stratum, the impassable rule;
    each anatomy's trial equals the ordinary cohort's on that anatomy."""
    from hysteroguide.datasets import load_demos
    from hysteroguide.experts.trials import run_cohort

    r = CliRunner().invoke(app, ["anatomy", "bank", "--split", "validation", "--size", "2", "--out",
                                 str(tmp_path / "bank"), "--workers", "1", *COARSE])
    assert r.exit_code == 0, r.output
    out = tmp_path / "cohort"
    r = CliRunner().invoke(app, ["demos", "generate", "--split", "validation", "--bank-size", "2", "--experts", "1",
                                 "--trials", "1", "--out", str(out), *COARSE])
    assert r.exit_code == 0, r.output
    report = json.loads((out / "bank_cohort.json").read_text())
    assert report["n_anatomies"] == 2 and "no expert trial" in report["rule"]
    assert sum(b["n_anatomies"] for b in report["per_stratum"].values()) == 2
    for row in report["per_anatomy"]:
        assert row["impassable"] == (row["success_rate"] == 0.0) and row["index"] in (0, 1)
    assert report["impassable"] == [row["index"] for row in report["per_anatomy"] if row["impassable"]]
    bank = [e.params for e in plan_split("validation", BankSpec(base=small_params).with_size("validation", 2))]
    stored = load_demos(out / "anatomy_001")
    (ref,) = run_cohort(bank[1], 1, 1, 0, workers=1)
    np.testing.assert_array_equal(stored[0].actions, ref.actions.astype(stored[0].actions.dtype))
    assert stored.env_settings["anatomy"]["flexion_angle_deg"] == bank[1].flexion_angle_deg
    # the cohort as one set of demonstrations: every anatomy's transitions, in order, episode ids kept apart
    from hysteroguide.experts.bank_cohort import bank_cohort_transitions

    parts = [load_demos(out / f"anatomy_{i:03d}").transitions() for i in (0, 1)]
    both = bank_cohort_transitions(out)
    assert len(both) == len(parts[0]) + len(parts[1])
    np.testing.assert_array_equal(both.actions, np.concatenate([parts[0].actions, parts[1].actions]))
    np.testing.assert_array_equal(both.rewards, np.concatenate([parts[0].rewards, parts[1].rewards]))
    assert not set(both.episode_ids[:len(parts[0])]) & set(both.episode_ids[len(parts[0]):])
    tiny = ["--option", "schedule.pretrain_updates=10", "--option", "schedule.learning_starts=16",
            "--option", "sac.batch_size=16", "--option", "schedule.buffer_size=5000",
            "--option", "schedule.eval_every=0"]
    r = CliRunner().invoke(app, ["train", "--anatomies", "validation", "--bank-size", "2", "--episodes", "1",
                                 "--demos", str(out), "--out", str(tmp_path / "run"), *tiny, *COARSE])
    assert r.exit_code == 0 and f"demos:{out}" in "".join(r.output.split()), r.output  # rich wraps long paths
    # a policy beside that cohort, per stratum
    import torch

    from hysteroguide.agents import save_policy
    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import EnvConfig
    from hysteroguide.envs.settings import env_settings

    torch.manual_seed(0)
    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=2.0))
    policy = save_policy(tmp_path / "policy.pt", TanhGaussianPolicy(12, 5, (16, 16)), obs_dim=12, act_dim=5,
                         hidden_sizes=(16, 16), log_std_bounds=(-20.0, 2.0), env_settings=env_settings(env))
    ev = tmp_path / "eval"
    r = CliRunner().invoke(app, ["evaluate", "--policy", str(policy), "--anatomies", "validation", "--bank-size",
                                 "2", "--episodes-per-anatomy", "1", "--experts", str(out), "--out", str(ev), *COARSE])
    assert r.exit_code == 0, r.output
    summary = json.loads((ev / "summary.json").read_text())
    comparison = summary["comparison"]
    assert comparison["left_out_impassable"] == report["impassable"]
    blocks = comparison["per_stratum"].values()
    assert sum(b["n_anatomies"] for b in blocks) == 2 - len(report["impassable"])
    assert all({"wins", "comparison", "agent", "experts"} <= set(b) for b in blocks)
    # the contract's results.json: the same numbers, in the shape
    results = json.loads((ev / "results.json").read_text())
    assert results["agent"]["success_rate"] == summary["overall"]["success_rate"]
    assert results["episodes_per_anatomy"] == 1 and results["left_out_impassable"] == report["impassable"]
    for name, block in summary["per_stratum"].items():
        mine = results["strata"][name]
        assert mine["success_rate"] == block["success_rate"] and mine["n_anatomies"] == block["n_anatomies"]
        assert mine["agent"]["max_force_N"] == block["max_force_N"]
        if name in comparison["per_stratum"]:
            versus = comparison["per_stratum"][name]
            assert mine["wins"] == versus["wins"] and mine["experts"]["integral_force_Ns"] == versus["experts"][
                "integral_force_Ns"]
    r = CliRunner().invoke(app, ["evaluate", "--policy", str(policy), "--split", "validation", "--bank-size", "2",
                                 "--experts", str(tmp_path), "--out", str(tmp_path / "ev2"), *COARSE])
    assert r.exit_code == 2 and "bank_cohort.json" in r.output and not (tmp_path / "ev2").exists()
