"""The instructor study: novice styles and ratios, the cue-following model, sham and oracle arms, the statistics,
the expert-likeness classifier and the ``instructor evaluate`` command's bad input."""

from __future__ import annotations

import dataclasses
import json
from types import SimpleNamespace

import numpy as np
import pytest

from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig
from hysteroguide.envs.scripted import CentrelinePolicy
from hysteroguide.evaluation import instructor_stats
from hysteroguide.evaluation.follower import CueFollower, FollowerConfig, SilentRecord, latency_stats
from hysteroguide.evaluation.instructor_stats import paired_change, summarise
from hysteroguide.evaluation.instructor_study import StudyConfig
from hysteroguide.experts import novice as nv
from hysteroguide.experts.cohort import expert_by_name
from hysteroguide.instructor import ExpertCohort, Instructor


@pytest.fixture(scope="module")
def small_cohort(small_anatomy, small_demos):
    _, demos = small_demos
    return ExpertCohort.from_trajectories(small_anatomy, demos.trajectories())


# --- the novice cohort ----------------------------------------------------------------------------------------
def test_novice_styles_are_the_section3_mapping_of_their_experts():
    pairs = {"pusher": "steady", "eager": "brisk", "freezer": "cautious", "shaky": "tremulous"}
    for style in nv.NOVICE_STYLES:
        e = nv.frozen_expert(pairs[style.name])  # the experts' hands the table was frozen on
        current = expert_by_name(e.name)  # which differ from today's only in the aim (issue 12's recalibration)
        assert e.aim_skill == nv.FROZEN_EXPERT_AIM_SKILL[e.name] and e.speed_mm_s == current.speed_mm_s
        # the §3 factors as calibrated and frozen in experts/novice.py (speed x0.5, aim skill -0.5: see there)
        assert style.speed_mm_s == pytest.approx(nv.SPEED_FACTOR * e.speed_mm_s) and nv.SPEED_FACTOR < 1
        assert style.comfort_force_n == pytest.approx(1.8 * e.comfort_force_n)
        assert style.tremor_rms_um == pytest.approx(1.3 * e.tremor_rms_um)
        assert style.corrective_probability == pytest.approx(min(0.8, 2 * e.corrective_probability))
        assert style.aim_skill == pytest.approx(max(0.0, e.aim_skill - nv.AIM_SKILL_DROP))
        assert style.os_pause_s in (0.0, pytest.approx(2 * e.os_pause_s))
    assert nv.HELD_OUT_STYLE.name not in {s.name for s in nv.NOVICE_STYLES}
    assert nv.novice_by_name("average") is nv.HELD_OUT_STYLE
    with pytest.raises(KeyError, match="unknown novice style"):
        nv.novice_by_name("nobody")
    assert nv.novice_config().max_episode_time_s == 300.0


def test_measured_novice_ratios_against_the_published_ones():
    """The calibration measured by ``python -m hysteroguide.experts.novice`` (module docstring), against
    instructor-evidence §3: F_max 1.8x ±25 % (met); t_e at least GI Mentor's 1.4x and below the absolute
    beginners' 6.1x (the 2.5x target was exceeded: 3.3x); mean force above the experts' (the 2.3x target was
    missed: 1.6x)."""
    r = nv.NOVICE_RATIOS_MEASURED
    assert r is not None, "the novice cohort has not been calibrated"
    assert 1.8 * 0.75 <= r["max_force_N"] <= 1.8 * 1.25
    assert 1.4 <= r["execution_time_s"] <= 6.1
    assert 1.0 < r["mean_force_N"] <= 2.3 * 1.25
    assert r["integral_force_Ns"] == pytest.approx(r["execution_time_s"] * r["mean_force_N"], rel=0.25)


def test_novice_ratio_arithmetic():
    novices = [{"execution_time_s": 40.0, "max_force_N": 2.6, "mean_force_N": 1.2, "integral_force_Ns": 48.0},
               {"execution_time_s": float("nan"), "max_force_N": 3.0, "mean_force_N": 1.0, "integral_force_Ns": 9.0}]
    experts = [{"execution_time_s": 20.0, "max_force_N": 1.4, "mean_force_N": 0.5, "integral_force_Ns": 10.0}]
    r = nv.novice_ratios(novices, experts)
    assert r["execution_time_s"] == pytest.approx(2.0)  # the failed trial has no t_e
    assert r["max_force_N"] == pytest.approx(2.8 / 1.4)


# --- the cue-following model --------------------------------------------------------------------------------------
def _novice(anatomy, style="pusher", seed=3):
    n = nv.NovicePolicy(anatomy, nv.novice_by_name(style))
    n.reset(np.random.default_rng(seed))
    return n


def test_follower_latency_and_compliance_statistics(small_anatomy, small_cohort):
    f = CueFollower(_novice(small_anatomy), "full", np.random.default_rng(0),
                    instructor=Instructor(CentrelinePolicy(small_anatomy), small_cohort))
    arrow = latency_stats([f.draw_latency(0.25) for _ in range(4000)])
    assert arrow["median_s"] == pytest.approx(0.25, rel=0.03)
    assert 0.17 <= arrow["p05_s"] <= 0.21 and 0.33 <= arrow["p95_s"] <= 0.40  # §4.6: 5-95 % about 200-400 ms
    text = latency_stats([f.draw_latency(0.5) for _ in range(4000)])
    assert text["median_s"] == pytest.approx(0.5, rel=0.03)
    first = [f._complies(f"cue{i}") for i in range(4000)]  # the first episode of many different cues
    assert np.mean(first) == pytest.approx(0.5, abs=0.03)
    repeated = [f._complies("same") for _ in range(4000)]  # one cue over and over: habituated after the 5th
    assert np.mean(repeated[5:]) == pytest.approx(0.5 * 0.8, abs=0.03)


def test_a_followed_cue_acts_one_latency_after_onset(small_anatomy, small_cohort):
    cfg = FollowerConfig(compliance=1.0)
    novice = _novice(small_anatomy)
    f = CueFollower(novice, "force", np.random.default_rng(1), config=cfg,
                    instructor=Instructor(CentrelinePolicy(small_anatomy), small_cohort))
    before = novice.set_point_n
    f._schedule("light", 1.0, cfg.latency_median_s, {"zone": "amber", "force_n": 1.0})
    (p,) = f.pending
    assert p.due_s == pytest.approx(1.0 + f.events[0]["latency_s"]) and f.events[0]["complied"]
    f._execute(p, p.due_s, np.zeros(12))
    assert novice.set_point_n == pytest.approx(before - 0.5 * (before - 1.0))  # a fraction g down to the felt 1 N


def _light_then_green(anatomy, recovery_s, amber_steps=30, green_steps=150):
    """A compliant follower shown an amber light for ``amber_steps`` steps (felt force 1 N), then green: its
    novice's push set-point before, at the end of the amber and at the end."""
    cfg = FollowerConfig(compliance=1.0, set_point_recovery_s=recovery_s)
    novice = _novice(anatomy)
    f = CueFollower(novice, "sham", np.random.default_rng(1), config=cfg, instructor=_dummy_instructor(anatomy),
                    sham_source=SilentRecord(("amber",) * amber_steps, (), amber_steps / 30))
    obs = np.zeros(12)
    obs[9] = 1.0
    own, seen = novice.set_point_n, []
    for k in range(amber_steps + green_steps):
        t = k * f.dt
        for p in [p for p in f.pending if p.due_s <= t + 1e-9]:
            f.pending.remove(p)
            f._execute(p, t, obs)
        f.zones.append("green")  # what the instructor showed; the sham's light is its own sequence
        f._see(None, t, obs)
        seen.append(novice.set_point_n)
    return own, seen[amber_steps - 1], seen[-1]


def test_a_lowered_push_relaxes_back_once_the_light_is_green(small_anatomy):
    own, at_amber_end, end = _light_then_green(small_anatomy, 1.0)
    assert own > 1.0
    assert at_amber_end == pytest.approx(own - 0.5 * (own - 1.0))  # lowered by g towards the felt 1 N, held
    assert end == pytest.approx(own, rel=1e-2)  # 5 s of green: back to the novice's own push (e^-5 left)
    own0, at_amber_end0, end0 = _light_then_green(small_anatomy, 0.0)  # no recovery: the model before
    assert (own0, at_amber_end0) == (own, at_amber_end) and end0 == pytest.approx(at_amber_end)


def test_follower_config_is_validated():
    with pytest.raises(ValueError, match="compliance"):
        FollowerConfig(compliance=1.5)
    with pytest.raises(ValueError, match="input"):
        FollowerConfig(input="joystick")
    with pytest.raises(ValueError, match="arm"):
        CueFollower(None, "placebo", np.random.default_rng(0))  # type: ignore[arg-type]


def test_keyboard_input_is_bang_bang_with_the_same_mean(small_anatomy):
    f = CueFollower(_novice(small_anatomy), "none", np.random.default_rng(0),
                    config=FollowerConfig(input="keyboard"))
    out = np.array([f._quantise(np.array([0.3, -0.1, 0.0, 0.7, 1.0])) for _ in range(300)])
    assert set(np.unique(out)) <= {-1.0, 0.0, 1.0}
    np.testing.assert_allclose(out.mean(axis=0), [0.3, -0.1, 0.0, 0.7, 1.0], atol=0.01)


def test_oracle_with_gain_1_and_no_latency_is_the_agents_passage(small_params, small_anatomy, small_demos):
    _, demos = small_demos
    agent = CentrelinePolicy(small_anatomy)
    reference = demos.trajectories()[0]  # the agent's own episode, reset seed 1 (conftest)
    env = CervicalPassageEnv(small_params, config=EnvConfig())
    cfg = FollowerConfig(gain=1.0, latency_median_s=0.0)
    traj = nv.run_novice_trial(env, "pusher", 1, controller=lambda novice: CueFollower(
        novice, "oracle", np.random.default_rng(0), agent=agent, config=cfg))
    assert traj.outcome == reference.outcome == "success"
    np.testing.assert_array_equal(traj.actions, reference.actions)
    np.testing.assert_array_equal(traj.force_n, reference.force_n)
    np.testing.assert_array_equal(traj.tip_m, reference.tip_m)


def test_sham_cues_carry_no_information_about_the_state(small_anatomy):
    """The sham is yoked to the paired no-cue trial: its light episodes whole, in another order, and its arrows
    the recorded ones at random times -- drawn from the follower's generator alone, so two followers on different
    novices show the same sham stream."""
    zones = tuple(["green"] * 60 + ["amber"] * 30 + ["red"] * 10 + ["green"] * 50 + ["amber"] * 20 + ["green"] * 5)
    vectors = ((0.0, 0.0, 1.0), (0.6, 0.0, 0.8), (0.0, -0.6, 0.8))
    source = SilentRecord(zones, (1.0, 2.5, 4.0), len(zones) / 30, vectors)
    a = CueFollower(_novice(small_anatomy, "pusher", 1), "sham", np.random.default_rng(7), sham_source=source,
                    instructor=_dummy_instructor(small_anatomy))
    b = CueFollower(_novice(small_anatomy, "shaky", 2), "sham", np.random.default_rng(7), sham_source=source,
                    instructor=_dummy_instructor(small_anatomy))
    sham = a._sham["zones"]
    assert sorted(sham) == sorted(zones) and sham != list(zones)  # the same zones, in another order
    text = "".join(z[0] for z in sham)  # g / a / r
    assert "a" * 30 + "r" * 10 in text and "a" * 20 in text  # each light episode whole
    assert text.count("ga") + text.startswith("a") <= 2  # no more onsets of light than the pair had
    assert a._sham == b._sham
    assert a._sham["rate_hz"] == pytest.approx(3 / source.duration_s)
    assert sorted(a._sham["arrows"]) == sorted(vectors)  # the pair's own arrows, in a random order
    assert [a.sham_zone(k) for k in range(len(zones))] == sham
    assert {a.sham_zone(len(zones) + k) for k in range(200)} == {"green"}  # used up: no more light, not a cycle
    with pytest.raises(ValueError, match="arrow vectors"):
        CueFollower(_novice(small_anatomy), "sham", np.random.default_rng(0), instructor=_dummy_instructor(
            small_anatomy), sham_source=SilentRecord(zones, (1.0,), 5.0))


def test_light_episodes_are_shuffled_whole():
    from hysteroguide.evaluation.follower import shuffle_light_episodes

    rng = np.random.default_rng(0)
    for zones in (["amber", "red", "green", "green", "amber"], ["green"] * 4, ["stop"] * 3, []):
        out = shuffle_light_episodes(zones, rng)
        assert sorted(out) == sorted(zones)
    for seed in range(20):
        zones = list(np.random.default_rng(seed).choice(["green", "green", "green", "amber", "red"], size=200))
        out = shuffle_light_episodes(zones, np.random.default_rng(seed))
        onsets = sum(1 for i, z in enumerate(out) if z != "green" and (i == 0 or out[i - 1] == "green"))
        before = sum(1 for i, z in enumerate(zones) if z != "green" and (i == 0 or zones[i - 1] == "green"))
        assert sorted(out) == sorted(zones) and onsets <= before


def _dummy_instructor(anatomy):
    from hysteroguide.instructor import ExpertReference

    u = np.linspace(0.0, 1.0, 51)
    values = {k: [np.sort(u)] for k in ("force_n", "force_rate_n_s", "speed_mm_s", "offset_mm", "heading_deg")}
    ref = ExpertReference(2.0, np.array([-10.0, 100.0]), values, [np.linspace(0.1, 1.0, 10)], 1)
    return Instructor(CentrelinePolicy(anatomy), ExpertCohort(anatomy, (), (), ref))


def test_sham_is_indistinguishable_from_no_cues_on_a_small_run(small_params, small_anatomy, small_cohort):
    from hysteroguide.evaluation.instructor_study import run_arm
    from hysteroguide.metrics import attempt_metrics

    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=8.0))
    coach = Instructor(CentrelinePolicy(small_anatomy), small_cohort)
    change = {}
    for k, style in enumerate(("eager", "pusher")):
        seed = nv.novice_seed(0, k)
        none, fol = run_arm(env, coach, None, style, seed, k, 0, "none", FollowerConfig())
        sham, sfol = run_arm(env, coach, None, style, seed, k, 0, "sham", FollowerConfig(),
                             sham_source=fol.silent_record())
        assert sfol.events, "the sham showed nothing"
        change[style] = {m: getattr(attempt_metrics(sham), m) / getattr(attempt_metrics(none), m) - 1.0
                         for m in ("integral_force_Ns", "max_force_N", "path_length_mm")}
    for style, c in change.items():
        assert abs(c["integral_force_Ns"]) <= 0.15 and abs(c["path_length_mm"]) <= 0.15, (style, c)


# --- statistics ------------------------------------------------------------------------------------------------------
def test_paired_change_statistics():
    rng = np.random.default_rng(0)
    none = np.array([10.0, 20.0, 30.0, 40.0, 50.0, 60.0])
    c = paired_change(none, none * 0.7, rng, 500)
    assert c["median_pct"] == pytest.approx(-30.0) and c["ci95"] == pytest.approx([-30.0, -30.0])
    assert c["rank_biserial"] == -1.0 and c["p"] < 0.05 and c["n"] == 6
    same = paired_change(none, none, rng, 500)
    assert same["median_pct"] == 0.0 and same["p"] == 1.0 and same["rank_biserial"] == 0.0
    gaps = paired_change([1.0, np.nan, 2.0], [2.0, 1.0, np.nan], rng, 100)
    assert gaps["n"] == 1 and gaps["median_pct"] == pytest.approx(100.0)


def _row(index, arm, fi, te, success=True):
    return {"index": index, "arm": arm, "success": success, "max_force_N": 2.0, "integral_force_Ns": fi,
            "force_fft": 1.0, "execution_time_s": te, "time_above_3n_s": 0.0, "cue_episodes": 1, "duration_s": te,
            "messages": 0}


def test_the_arrow_arms_are_also_compared_with_the_sham_of_the_same_novice(monkeypatch):
    rows = []
    for i in range(6):  # the sham takes 20 % off no cues; direction 50 %, so 37.5 % off the sham
        fi = 10.0 + 5 * i
        rows += [_row(i, "none", fi, 60.0), _row(i, "sham", 0.8 * fi, 48.0), _row(i, "direction", 0.5 * fi, 30.0),
                 _row(i, "full", 0.8 * fi, 48.0 if i else 40.0, success=i != 5), _row(i, "force", fi, 60.0)]
    config = StudyConfig(n_novices=6, arms=("none", "direction", "force", "full", "sham"), bootstrap_resamples=200)
    experts = [SimpleNamespace(success=True, max_force_N=1.0, integral_force_Ns=v, force_fft=1.0, execution_time_s=20.0)
               for v in (4.0, 5.0, 6.0)]
    arms = summarise(rows, experts, config, metrics=("integral_force_Ns", "execution_time_s"))
    d = arms["direction"]["change_vs_sham"]
    assert d["integral_force_Ns"]["median_pct"] == pytest.approx(-37.5) and d["integral_force_Ns"]["n"] == 6
    assert d["execution_time_s"]["median_pct"] == pytest.approx(-37.5)
    f = arms["full"]["change_vs_sham"]
    assert f["integral_force_Ns"]["median_pct"] == pytest.approx(0.0) and f["integral_force_Ns"]["p"] == 1.0
    assert f["execution_time_s"]["n"] == 5  # t_e only where both attempts succeeded (novice 5 failed in full)
    assert f["execution_time_s"]["median_pct"] == pytest.approx(0.0)  # novice 0: -16.7 %, the rest 0
    assert "change_vs_sham" not in arms["force"] and "change_vs_sham" not in arms["sham"]
    assert arms["direction"]["change_vs_none"]["integral_force_Ns"]["median_pct"] == pytest.approx(-50.0)
    # the comparison with the sham draws from a generator of its own: without it, every other figure is the same
    monkeypatch.setattr(instructor_stats, "CUE_ARMS", ())
    without = summarise(rows, experts, config, metrics=("integral_force_Ns", "execution_time_s"))
    assert all("change_vs_sham" not in b for b in without.values())
    assert without == {a: {k: v for k, v in b.items() if k != "change_vs_sham"} for a, b in arms.items()}


def test_study_seed_ranges_are_separate():
    held = StudyConfig(n_novices=10).novices()
    tune = StudyConfig(n_novices=10, held_out=False).novices()
    assert not {s for _, _, s in held} & {s for _, _, s in tune}
    assert {st for _, st, _ in held} == {s.name for s in nv.ALL_NOVICE_STYLES}
    assert nv.HELD_OUT_STYLE.name not in {st for _, st, _ in tune}


# --- expert-likeness -------------------------------------------------------------------------------------------------
def test_the_instructor_settings_are_part_of_the_study_identity(tmp_path):
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.evaluation.instructor_study import study_identity
    from hysteroguide.instructor.config import InstructorConfig

    plain = study_identity(StudyConfig(), "centreline", tmp_path, AnatomyParams())
    assert plain["config"]["instructor"]["amber_entry_s"] == InstructorConfig().amber_entry_s
    tuned = study_identity(StudyConfig(instructor=InstructorConfig(amber_entry_s=1.0)), "centreline", tmp_path,
                           AnatomyParams())
    assert tuned["config"] != plain["config"]  # so --resume refuses to mix two instructors' attempts


def test_likeness_classifier_cross_validates_and_separates():
    from hysteroguide.instructor.likeness import LIKENESS_FEATURES, LikenessClassifier

    rng = np.random.default_rng(0)
    d = len(LIKENESS_FEATURES)
    experts = rng.normal(0.0, 1.0, (25, d))
    novices = rng.normal(0.0, 1.0, (12, d)) + 3.0  # well apart
    x, y = np.vstack([experts, novices]), np.r_[np.ones(25), np.zeros(12)]
    clf = LikenessClassifier.fit_features(x, y, np.random.default_rng(1))
    assert clf.cv_accuracy >= 0.95 and clf.cv_folds == 5
    assert clf.probability_of_features(experts[0]) > 0.9 and clf.probability_of_features(novices[0]) < 0.1
    noise = LikenessClassifier.fit_features(rng.normal(size=(40, d)), rng.permutation(np.r_[np.ones(20),
                                                                                          np.zeros(20)]),
                                            np.random.default_rng(2))
    assert noise.cv_accuracy < 0.8  # random labels: no better than chance, give or take
    again = LikenessClassifier.from_dict(clf.to_dict())
    assert again == clf


def test_assess_uses_a_given_likeness_classifier(small_anatomy, small_cohort):
    from hysteroguide.instructor import assess
    from hysteroguide.instructor.likeness import LikenessClassifier, likeness_features

    experts = list(small_cohort.trajectories)
    pushed = [dataclasses.replace(t, force_n=t.force_n * 3.0) for t in experts]
    x = np.stack([likeness_features(small_anatomy, t) for t in (*experts, *pushed)])
    clf = LikenessClassifier.fit_features(x, np.r_[np.ones(2), np.zeros(2)], np.random.default_rng(0), folds=2)
    a = assess(experts[0], small_cohort, likeness=clf)
    b = assess(pushed[0], small_cohort, likeness=clf)
    assert a.expert_likeness > 0.5 > b.expert_likeness
    assert a.expert_likeness_cv_accuracy == clf.cv_accuracy and "cross-validated" in a.notes[0]


# --- the command -----------------------------------------------------------------------------------------------------
def test_instructor_evaluate_bad_input_exits_2_and_writes_nothing(small_demos, tmp_path):
    from typer.testing import CliRunner

    from hysteroguide.cli import app

    root, _ = small_demos
    bad_policy = tmp_path / "policy.pt"
    bad_policy.write_text("not a policy")
    full = tmp_path / "full"
    full.mkdir()
    (full / "x").write_text("x")
    cases = [
        (["--novices", "0", "--experts", str(root), "--policy", str(bad_policy)], "--novices"),
        (["--experts", str(tmp_path / "no-demos"), "--policy", str(bad_policy)], "--experts"),
        (["--experts", str(root), "--policy", str(bad_policy)], "policy"),
        (["--experts", str(root), "--policy", str(tmp_path / "missing.pt")], "not found"),
        (["--workers", "0", "--experts", str(root)], "--workers"),
        (["--input", "joystick", "--experts", str(root)], "input"),
    ]
    for i, (args, text) in enumerate(cases):
        out = tmp_path / f"out{i}"
        res = CliRunner().invoke(app, ["instructor", "evaluate", "--out", str(out), *args])
        assert res.exit_code == 2, res.output
        assert text in res.output and res.output.count("error:") == 1
        assert not out.exists()
    res = CliRunner().invoke(app, ["instructor", "evaluate", "--out", str(full), "--experts", str(root)])
    assert res.exit_code == 2 and "already holds files" in res.output
    assert sorted(p.name for p in full.iterdir()) == ["x"]


def test_instructor_evaluate_smoke_run_writes_results_and_report(small_params, small_demos, tmp_path):
    import json

    from typer.testing import CliRunner

    from hysteroguide.agents import save_policy
    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.cli import app
    from hysteroguide.envs.settings import env_settings

    root, _ = small_demos
    env = CervicalPassageEnv(small_params)
    import torch

    torch.manual_seed(0)
    policy = save_policy(tmp_path / "policy.pt", TanhGaussianPolicy(12, 5, (16, 16)), obs_dim=12, act_dim=5,
                         hidden_sizes=(16, 16), log_std_bounds=(-20.0, 2.0), env_settings=env_settings(env))
    out = tmp_path / "study"
    res = CliRunner().invoke(app, ["instructor", "evaluate", "--out", str(out), "--novices", "1", "--workers", "1",
                                   "--policy", str(policy), "--experts", str(root), "--trial-limit-s", "0.7",
                                   "--json", str(tmp_path / "r.json")])
    assert res.exit_code == 0, res.output
    data = json.loads((out / "results.json").read_text())
    assert set(data["arms"]) == {"none", "direction", "force", "full", "sham", "oracle", "experts"}
    for arm, block in data["arms"].items():
        assert {"success_rate", "median", "change_vs_none"} <= set(block)
        assert set(block["median"]) >= {"max_force_N", "integral_force_Ns", "force_fft", "execution_time_s"}
        if arm != "none":
            assert {"median_pct", "ci95", "p"} <= set(block["change_vs_none"]["integral_force_Ns"])
    assert data["n_novices"] == 1 and data["held_out"] is True and len(data["seeds"]) == 1
    assert len(data["attempts"]) == 6 and all(r["outcome"] == "time_limit" for r in data["attempts"])
    assert {a for a, b in data["arms"].items() if "change_vs_sham" in b} == {"direction", "full"}
    page = (out / "report.html").read_text()
    assert "<img" in page and "sham" in page and "Paired change against the sham" in page
    assert json.loads((tmp_path / "r.json").read_text())["seeds"] == data["seeds"]
    assert data["environment"]["packages"]["numpy"] == np.__version__  # what the attempts were measured with
    # a study started on another stack resumes, with a warning naming what changed
    started = json.loads((out / "study.json").read_text())
    started["environment"]["packages"]["numpy"] = "1.0.0"
    (out / "study.json").write_text(json.dumps(started))
    # an interrupted study goes on with --resume: the first job's two attempts kept, a torn line skipped, the
    # rest run again, and the attempts are those of the uninterrupted run
    lines = (out / "attempts.jsonl").read_text().splitlines()
    (out / "attempts.jsonl").write_text("\n".join(lines[:2]) + "\n" + lines[2][:40])
    (out / "results.json").unlink()
    common = ["instructor", "evaluate", "--out", str(out), "--novices", "1", "--workers", "1", "--policy",
              str(policy), "--experts", str(root), "--trial-limit-s", "0.7", "--resume"]
    res = CliRunner().invoke(app, common)
    assert res.exit_code == 0, res.output
    assert f"numpy: 1.0.0 → {np.__version__}" in " ".join(res.output.split())
    again = json.loads((out / "results.json").read_text())
    assert again["timings"]["resumed_attempts"] == 2
    assert again["timings"]["earlier_runs"] == []  # the results.json of the first run was deleted above
    assert again["attempts"] == data["attempts"] and again["arms"]["none"] == data["arms"]["none"]
    # what is measured so far, without running anything: the missing attempts listed
    lines = (out / "attempts.jsonl").read_text().splitlines()
    (out / "attempts.jsonl").write_text("\n".join(lines[:2]) + "\n")
    res = CliRunner().invoke(app, [*common, "--summarise-only"])
    assert res.exit_code == 0, res.output
    part = json.loads((out / "results.json").read_text())
    assert len(part["attempts"]) == 2 and {m["arm"] for m in part["missing"]} == {"direction", "force", "full",
                                                                                   "oracle"}
    assert part["arms"]["sham"]["n"] == 1 and part["arms"]["full"]["n"] == 0
    runs = part["timings"]["earlier_runs"]  # the resumed run's cost is kept; summarising measures nothing
    assert [r["measured_attempts"] for r in runs] == [4] and runs[0]["total_s"] == again["timings"]["total_s"]
    assert len((out / "attempts.jsonl").read_text().splitlines()) == 2  # nothing ran
    res = CliRunner().invoke(app, common)  # and on to the whole study again
    whole = json.loads((out / "results.json").read_text())
    assert res.exit_code == 0 and whole["attempts"] == data["attempts"]
    assert whole["timings"]["earlier_runs"] == runs and "4 in " in (out / "report.html").read_text()
    res = CliRunner().invoke(app, [*common[:-1], "--summarise-only"])
    assert res.exit_code == 2 and "needs --resume" in res.output
    # the study taken on to 2 novices: the first novice's attempts reused, the second's run (novice-major jobs)
    res = CliRunner().invoke(app, [*common[:5], "2", *common[6:]])
    assert res.exit_code == 0, res.output
    two = json.loads((out / "results.json").read_text())
    assert two["timings"]["resumed_attempts"] == 6 and len(two["attempts"]) == 12
    assert [r for r in two["attempts"] if r["index"] == data["attempts"][0]["index"]] == data["attempts"]
    before = (out / "attempts.jsonl").read_text()
    res = CliRunner().invoke(app, [*common[:-1], "--seed", "3", "--resume"])  # another study: refused
    assert res.exit_code == 2 and "other config" in res.output
    res = CliRunner().invoke(app, [*common[:3], str(tmp_path / "nothing-here"), *common[4:]])
    assert res.exit_code == 2 and "no study.json" in res.output
    assert (out / "attempts.jsonl").read_text() == before


def test_default_policy_trains_once_into_the_cache(small_params, small_demos, tmp_path, monkeypatch):
    """The cache path and the train-once-then-reuse logic, with a tiny schedule standing in for the fast preset."""
    from hysteroguide.agents import load_policy, preset
    from hysteroguide.evaluation import defaults
    from hysteroguide.experts import generate

    root, _ = small_demos
    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path / "cache"))
    tiny = preset("fast").replace(**{"schedule.episodes": 1, "schedule.pretrain_updates": 5,
                                     "schedule.learning_starts": 16, "sac.batch_size": 16, "schedule.eval_every": 0,
                                     "schedule.buffer_size": 2000, "sac.hidden_sizes": (16, 16)})
    monkeypatch.setattr(defaults, "_training_config", lambda seed: tiny.replace(**{"schedule.seed": seed}))
    monkeypatch.setattr(generate, "default_demos", lambda params, progress=None: root)
    path = defaults.default_policy_path(small_params, seed=3)
    assert not path.exists() and path.parent.parent == tmp_path / "cache" / "policies"
    stages = []
    got = defaults.default_policy(small_params, seed=3, progress=lambda stage, info: stages.append(stage))
    assert got == path and path.is_file() and "episode" in stages
    assert not [p for p in path.parent.parent.iterdir() if p.name.startswith(".")]  # no temporary folder left
    load_policy(path)
    stamp = path.stat().st_mtime_ns
    assert defaults.default_policy(small_params, seed=3) == path and path.stat().st_mtime_ns == stamp  # reused
    assert defaults.default_policy_path(small_params, seed=4) != path


def test_a_reproduce_run_that_is_the_default_policy_is_published_into_its_cache(small_params, tmp_path, monkeypatch):
    """reproduce --preset quick trains exactly the default policy's run: it is copied into that cache (without its
    TensorBoard logs, with the provenance) so the trainer does not train it again; any other run is not."""
    from types import SimpleNamespace

    from hysteroguide.evaluation import defaults
    from hysteroguide.experts.generate import default_demos_root

    monkeypatch.setenv("HYSTEROGUIDE_CACHE", str(tmp_path / "cache"))
    run = tmp_path / "train"
    (run / "tensorboard").mkdir(parents=True)
    (run / "policy.pt").write_bytes(b"weights")
    result = SimpleNamespace(episodes=7, env_steps=70, updates=700, elapsed_s=1.0, stopped_early=True,
                             success_rate_last=1.0)
    cfg = defaults._training_config(0)
    demos = default_demos_root(small_params)
    other = cfg.replace(**{"schedule.seed": 1})
    assert defaults.publish_default_policy(run, other, demos, result, small_params, 0) is None
    assert defaults.publish_default_policy(run, cfg, tmp_path / "elsewhere", result, small_params, 0) is None
    assert not (tmp_path / "cache" / "policies").exists() or not any((tmp_path / "cache" / "policies").iterdir())
    path = defaults.publish_default_policy(run, cfg, demos, result, small_params, 0)
    assert path == defaults.default_policy_path(small_params, 0) and path.read_bytes() == b"weights"
    assert not (path.parent / "tensorboard").exists()
    assert json.loads((path.parent / "provenance.json").read_text())["episodes"] == 7
    assert not [p for p in path.parent.parent.iterdir() if p.name.startswith(".")]
