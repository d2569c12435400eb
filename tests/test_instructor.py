"""The virtual instructor's live cues: force zones, direction cue, messages, per-step score, fading."""

from __future__ import annotations

import numpy as np
import pytest

from hysteroguide.envs.cervical_passage import CM, angles_from_axis
from hysteroguide.instructor import ExpertCohort, ExpertReference, FadingSchedule, Instructor, InstructorConfig
from hysteroguide.instructor.cues import ForceZone, MessageBoard, scope_frame
from hysteroguide.instructor.reference import FEATURES, RULE_FEATURES, trajectory_features

DT = 1 / 30


def _reference(bins=40, bin_mm=2.0, lo=-10.0):
    """Expert values per bin: force uniform on [0, 1] N, force rate on [-2, 2] N/s, speed on [0, 5] mm/s,
    offset on [0, 1] mm, heading on [0, 10] deg (the rule series: advance as speed, force rise as force rate);
    idle spells of 0.1-1 s."""
    u = np.linspace(0.0, 1.0, 101)
    scale = {"force_n": (0, 1), "force_rate_n_s": (-2, 2), "speed_mm_s": (0, 5), "offset_mm": (0, 1),
             "heading_deg": (0, 10), "advance_mm_s": (0, 5), "force_rise_n_s": (-2, 2)}
    values = {k: [np.sort(a + (b - a) * u) for _ in range(bins)] for k, (a, b) in scale.items()}
    idle = [np.linspace(0.1, 1.0, 10) for _ in range(bins)]
    return ExpertReference(bin_mm, lo + bin_mm * np.arange(bins + 1), values, idle, 25)


def _cohort(anatomy):
    return ExpertCohort(anatomy, (), (), _reference())


def _obs(anatomy, s_mm, force_n=0.0, offset_mm=0.0):
    """An observation with the tip on the centreline at arc length s (plus a lateral offset along +y)."""
    s = np.array([s_mm * 1e-3])
    tip = anatomy.geometry.point(s)[0] + np.array([0.0, offset_mm * 1e-3, 0.0])
    pitch, yaw = angles_from_axis(anatomy.geometry.tangent(s)[0])
    return np.concatenate([tip / CM, [0.0, pitch, yaw], np.zeros(3), [force_n, 0.0, 0.0]]).astype(np.float32)


def _advance(obs, mm):
    o = obs.copy()
    o[0] += mm * 1e-3 / CM
    return o


def forward_policy(obs):
    return np.array([1.0, 0, 0, 0, 0], dtype=np.float32)


@pytest.fixture()
def coach(default_anatomy):
    return Instructor(forward_policy, _cohort(default_anatomy))


def test_force_zones_and_hysteresis():
    z = ForceZone(InstructorConfig(amber_entry_s=0.0))  # amber at once (the dwell: the next test)
    green = 1.2
    assert z.update(0.0, 1.0, green) == "green"
    assert z.update(0.1, 1.2, green) == "amber"  # entered at once at the threshold
    assert z.update(0.2, 3.0, green) == "red"
    assert z.update(0.3, 5.0, green) == "stop"
    assert z.update(0.4, 4.6, green) == "stop"  # above 90 % of 5 N: stays
    assert z.update(0.5, 4.4, green) == "stop"  # below 4.5 N, but not yet for 0.3 s
    assert z.update(0.7, 4.4, green) == "stop"
    assert z.update(0.8, 4.4, green) == "red"  # 0.3 s below: one level down
    assert z.update(0.9, 0.1, green) == "red"
    assert z.update(1.2, 0.1, green) == "amber"
    assert z.update(1.5, 0.1, green) == "amber"  # each level down needs its own 0.3 s
    assert z.update(1.8, 0.1, green) == "green"


def test_amber_after_a_dwell_with_bandwidth_feedback_and_red_at_once():
    z = ForceZone(InstructorConfig(amber_entry_s=0.5))
    green = 1.2
    assert z.update(0.0, 1.3, green) == "green"  # above green, the dwell starts
    assert z.update(0.4, 1.3, green) == "green"
    assert z.update(0.45, 1.0, green) == "green"  # back below green: the dwell starts again
    assert z.update(0.5, 1.3, green) == "green" and z.update(0.9, 1.3, green) == "green"
    assert z.update(1.0, 1.3, green) == "amber"  # 0.5 s above green
    assert z.update(1.1, 1.0, green) == "amber"  # leaving is the hysteresis, as without the dwell
    z.reset()
    assert z.update(0.0, 3.2, green) == "red"  # red (and STOP) need no dwell
    z.reset()
    assert z.update(0.0, 1.3, green) == "green" and z.update(0.1, 3.1, green) == "red"


def test_green_never_extends_past_amber(default_anatomy):
    z = ForceZone(InstructorConfig())
    assert z.thresholds(10.0) == (3.0, 3.0, 5.0)
    assert z.thresholds(0.01) == (0.5, 3.0, 5.0)  # the floor: a light touch at the os is green
    assert z.update(0.0, 2.9, 10.0) == "green" and z.update(0.1, 3.0, 10.0) == "red"


def test_message_board_priorities_and_rate_limit():
    b = MessageBoard(InstructorConfig())
    m, new = b.offer(0.0, [("slow_down", "r1")])
    assert new and m.key == "slow_down" and m.rule == "r1"
    m, new = b.offer(1.0, [("advance", "r2")])  # lower priority within 2 s: the first stays
    assert not new and m.key == "slow_down"
    m, new = b.offer(1.5, [("stop_withdraw", "r3"), ("advance", "r2")])  # safety replaces it at once
    assert new and m.key == "stop_withdraw"
    m, new = b.offer(4.0, [("advance", "r2")])  # after the interval
    assert new and m.key == "advance"
    for k in range(10):  # at most 5 times per trial
        b.offer(10.0 + 2.0 * k, [("ease_off", "r")])
    assert b.counts["ease_off"] == 5


def test_scope_frame_is_the_image_frame_with_anterior_up():
    R = scope_frame(np.array([1.0, 0.0, 0.0]))
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R[1], [0, 0, 1])  # up: anterior
    np.testing.assert_allclose(R[0], [0, -1, 0])  # right of a view along +x with z up
    assert np.linalg.det(R) == pytest.approx(-1.0)  # (right, up, viewing direction): screen-space handedness


def test_the_fast_paths_give_numpys_numbers_bit_for_bit():
    """bin_of, the cached quantiles, the exceedances from one set of percentiles, the window mean and the written-out
    cross product of the endoscope frame: the same numbers as the numpy calls they replace (issue 10's speed-up)."""
    from hysteroguide.instructor.instructor import _mean
    from hysteroguide.instructor.reference import exceedances_of

    ref = _reference(bins=7, lo=-3.0)
    rng = np.random.default_rng(3)
    depths = np.concatenate([rng.uniform(-20, 30, 500), ref.edges_mm, [np.nan, -np.inf, np.inf]])
    for d in depths:
        expected = int(np.clip(np.digitize(d, ref.edges_mm) - 1, 0, len(ref.edges_mm) - 2))
        assert ref.bin_of(float(d)) == expected
    for d in rng.uniform(-5, 12, 50):
        for q in (50.0, 90.0, 97.5):
            x = ref._samples(ref.values["force_n"], ref.bin_of(d), 30)
            assert ref.quantile("force_n", d, q) == float(np.percentile(x, q))
            assert ref.quantile("force_n", d, q) == ref.quantile("force_n", d, q)  # cached: still the same
        values = {k: float(rng.uniform(-3, 12)) for k in FEATURES}
        pct = {k: ref.percentile_of(k, d, values[k]) for k in FEATURES}
        assert exceedances_of(pct, 90.0) == ref.exceedances(d, values, 90.0)
    for n in range(1, 12):
        xs = list(rng.uniform(0, 100, n) * rng.choice([1.0, 1e-9, 1e9], n))
        assert _mean(xs) == float(np.mean(xs))
    for _ in range(200):
        axis = rng.normal(size=3)
        R = scope_frame(axis)
        assert np.array_equal(R[0], np.cross(R[2], R[1]))


def test_calm_expert_like_steps_score_100_and_fire_nothing(coach, default_anatomy):
    obs = _obs(default_anatomy, 5.0, force_n=0.3)
    for k in range(40):  # 2 mm/s, 0.3 N: mid-cohort on every feature
        g = coach.step(obs, {"time_s": k * DT}, np.array([0.07, 0, 0, 0, 0]))
        obs = _advance(obs, 2.0 * DT)
    assert g.zone == "green" and g.message is None
    assert g.score == pytest.approx(100.0) and g.score_band == "green" and g.score_cause is None
    assert not g.direction.shown


def test_high_force_enters_red_says_ease_off_then_stop(coach, default_anatomy):
    obs = _obs(default_anatomy, 5.0)
    seen = []
    for k, f in enumerate([0.2] * 5 + [3.5] * 40):
        o = obs.copy()
        o[9] = f
        g = coach.step(o, {"time_s": k * DT}, np.zeros(5))
        if g.message_new:
            seen.append((g.message.key, round(g.time_s, 2)))
    assert [k for k, _ in seen] == ["ease_off", "stop_withdraw"]
    assert seen[1][1] - seen[0][1] == pytest.approx(1.0, abs=DT + 1e-9)  # after 1 s in red
    assert g.zone == "red" and g.score_band == "red" and g.score_cause == "force_n"


def test_stop_zone_fires_the_safety_message(coach, default_anatomy):
    o = _obs(default_anatomy, 5.0, force_n=6.0)
    g = coach.step(o, {"time_s": 0.0}, np.zeros(5))
    assert g.zone == "stop" and g.message.key == "stop_withdraw" and "stop" in g.message.rule


def _fast_rising(coach, anatomy, steps=6):
    obs = _obs(anatomy, 4.0)
    for k in range(steps):  # 20 mm/s (experts: <= 5 mm/s) while the force rises, 0.1 -> 0.35 N in 6 steps
        o = obs.copy()
        o[9] = 0.1 + 0.05 * k
        g = coach.step(o, {"time_s": k * DT}, np.array([0.7, 0, 0, 0, 0]))
        obs = _advance(obs, 20.0 * DT)
    return g


def test_fast_advance_with_rising_force_says_slow_down(coach, default_anatomy):
    assert _fast_rising(coach, default_anatomy).message is None  # 0.17 s: within the default 0.4 s dwell
    g = _fast_rising(coach, default_anatomy, steps=16)  # 0.5 s
    assert g.message is not None and g.message.key == "slow_down" and "mm/s" in g.message.rule
    assert g.score_cause == "speed_mm_s"


def test_slow_down_waits_for_the_force_floor_when_one_is_set(default_anatomy):
    quiet = Instructor(forward_policy, _cohort(default_anatomy), InstructorConfig(slow_min_force_n=0.5,
                                                                                  slow_dwell_s=0.0))
    g = _fast_rising(quiet, default_anatomy)  # the same fast advance, below 0.5 N throughout
    assert g.message is None and g.score_cause == "speed_mm_s"  # the score still names the speed
    fires = Instructor(forward_policy, _cohort(default_anatomy), InstructorConfig(slow_min_force_n=0.3,
                                                                                  slow_dwell_s=0.0))
    g = _fast_rising(fires, default_anatomy)  # 0.35 N at the last step
    assert g.message is not None and g.message.key == "slow_down"


def test_slow_down_waits_for_its_dwell(default_anatomy):
    """The fast advance is fast from its 2nd step (t = DT) on; with a 0.1 s dwell "slow down" comes at 4 DT, with
    0.5 s not within the 6 steps."""
    patient = Instructor(forward_policy, _cohort(default_anatomy), InstructorConfig(slow_dwell_s=0.5))
    assert _fast_rising(patient, default_anatomy).message is None
    prompt = Instructor(forward_policy, _cohort(default_anatomy), InstructorConfig(slow_dwell_s=0.1))
    obs, said = _obs(default_anatomy, 4.0), []
    for k in range(6):
        o = obs.copy()
        o[9] = 0.1 + 0.05 * k
        g = prompt.step(o, {"time_s": k * DT}, np.array([0.7, 0, 0, 0, 0]))
        said += [(k, g.message.rule)] if g.message_new else []
        obs = _advance(obs, 20.0 * DT)
    assert [k for k, _ in said] == [4] and said[0][1].endswith("for 0.1 s")


def test_a_replay_says_what_the_live_instructor_said(default_anatomy):
    from hysteroguide.instructor import replay

    obs = [_obs(default_anatomy, 4.0)]
    for k in range(12):  # 20 mm/s with a rising force, then held still
        o = _advance(obs[-1], 20.0 * DT if k < 6 else 0.0)
        o[9] = 0.1 + 0.05 * k
        obs.append(o)
    acts = np.tile([0.7, 0, 0, 0, 0], (12, 1))
    prompt = InstructorConfig(slow_dwell_s=0.0)
    live = Instructor(forward_policy, _cohort(default_anatomy), prompt)
    live.reset()
    heard = [(round(g.time_s, 6), g.message.key) for k in range(12)
             if (g := live.step(obs[k + 1], {"time_s": (k + 1) * DT}, acts[k])).message_new]
    said = replay(Instructor(forward_policy, _cohort(default_anatomy), prompt), np.array(obs), acts)
    assert heard and [(round(s.time_s, 6), s.key) for s in said] == heard and said[0].key == "slow_down"
    with pytest.raises(ValueError, match="one row more"):
        replay(live, np.array(obs[:-1]), acts)


def test_lateral_tremor_without_progress_along_the_canal_is_not_told_to_slow_down(coach, default_anatomy):
    """A tip shaking +-0.5 mm across the canal (30 mm/s of 3-D speed, far above the experts' 5 mm/s) at a fixed
    depth while the force rises: the score names the speed, but the "slow down" rule reads progress along the
    canal over 0.2 s, which is nil, so it stays quiet."""
    for k in range(12):
        o = _obs(default_anatomy, 4.0, force_n=0.1 + 0.02 * k, offset_mm=0.5 * (-1) ** k)
        g = coach.step(o, {"time_s": k * DT}, np.array([0.7, 0, 0, 0, 0]))
        assert g.message is None or g.message.key != "slow_down"
    assert g.features["speed_mm_s"] > 25 and abs(g.features["advance_mm_s"]) < 0.5
    assert g.score_cause == "speed_mm_s"


def test_window_rate_is_the_slope_over_the_last_window():
    from hysteroguide.instructor.reference import WindowRate, window_rates

    t = np.arange(20) * DT
    v = 3.0 * t + 0.2 * (t > 0.4)  # slope 3, one step of 0.2 at t = 0.43 s
    r = window_rates(t, v, window_s=0.2)
    assert r[0] == 0.0 and r[1] == pytest.approx(3.0)
    assert r[6] == pytest.approx(3.0)  # a full window: (v[6] - v[0]) / 0.2
    assert r[13] == pytest.approx(3.0 + 0.2 / 0.2)  # the step is inside the window [t7, t13]...
    assert r[19] == pytest.approx(3.0)  # ...and has left it by t19 (window [t13, t19])
    online = WindowRate(0.2)
    assert [online.update(a, b) for a, b in zip(t, v, strict=True)] == pytest.approx(list(r))


def test_reaching_the_internal_os_without_a_pause(coach, default_anatomy):
    L = default_anatomy.geometry.canal_length_m * 1e3
    obs = _obs(default_anatomy, L - 1.5)
    keys = []
    for k in range(30):  # a steady 2 mm/s through the os, no pause
        g = coach.step(obs, {"time_s": k * DT}, np.array([0.07, 0, 0, 0, 0]))
        keys.append(g.message.key if g.message_new else None)
        obs = _obs(default_anatomy, L - 1.5 + 2.0 * DT * (k + 1))
    assert "pause_os" in keys and keys.count("pause_os") == 1


def test_a_pause_at_the_os_with_a_shaking_hand_counts_as_a_pause(default_anatomy):
    """Held 2.5 mm before the os for 0.5 s with the tip shaking 0.1 mm across the canal (3 mm/s of 3-D speed, no
    progress along it), then through the os at 2 mm/s: no "pause at the internal os". Without the hold: told."""
    L = default_anatomy.geometry.canal_length_m * 1e3

    def keys_of(hold_steps):
        coach = Instructor(forward_policy, _cohort(default_anatomy))
        keys, s = [], L - 2.5
        for k in range(hold_steps + 45):
            moving = k >= hold_steps
            s += 2.0 * DT if moving else 0.0
            o = _obs(default_anatomy, s, offset_mm=0.0 if moving else 0.05 * (-1) ** k)
            g = coach.step(o, {"time_s": k * DT}, np.array([0.07, 0, 0, 0, 0]))
            keys.append(g.message.key if g.message_new else None)
        return keys

    assert "pause_os" not in keys_of(15)
    assert keys_of(0).count("pause_os") == 1


def test_idle_at_low_force_says_you_can_advance(coach, default_anatomy):
    obs = _obs(default_anatomy, 8.0, force_n=0.2)
    keys = []
    for k in range(60):  # 2 s still (experts' longest spell: 1 s)
        g = coach.step(obs, {"time_s": k * DT}, np.zeros(5))
        keys.append(g.message.key if g.message_new else None)
    assert "advance" in keys and "idle" in g.message.rule


def test_direction_cue_needs_a_sustained_error(coach, default_anatomy):
    obs = _obs(default_anatomy, 6.0)
    backwards = np.array([-0.5, 0, 0, 0, 0])
    shown = []
    for k in range(15):
        g = coach.step(obs, {"time_s": k * DT}, backwards if k >= 3 else np.array([0.5, 0, 0, 0, 0]))
        shown.append(g.direction.shown)
    first = shown.index(True)
    assert not any(shown[:3]) and (first - 3) * DT >= 0.3 - 1e-9  # 0.3 s off by more than 20 degrees
    assert g.direction.axial == "advance" and g.direction.error_deg == pytest.approx(180.0, abs=1.0)


def test_guidance_is_deterministic(default_anatomy):
    rng = np.random.default_rng(3)
    seq = [(_obs(default_anatomy, 3.0 + 0.1 * k, force_n=float(rng.uniform(0, 4))), rng.uniform(-1, 1, 5))
           for k in range(40)]
    runs = []
    for _ in range(2):
        c = Instructor(forward_policy, _cohort(default_anatomy))
        runs.append([c.step(o, {"time_s": k * DT}, a) for k, (o, a) in enumerate(seq)])
    assert runs[0] == runs[1]


def test_fading_schedule():
    f = FadingSchedule()
    assert [f.cues_for_trial(n) for n in range(1, 9)] == ["all", "all", "none", "bandwidth", "force_only", "none",
                                                          "force_only", "force_only"]
    with pytest.raises(ValueError, match="cue set"):
        FadingSchedule(stages=((1, "loud"),))


def test_force_only_trials_hide_arrow_and_messages(default_anatomy):
    c = Instructor(forward_policy, _cohort(default_anatomy))
    c.reset(cues="force_only")
    g = c.step(_obs(default_anatomy, 5.0, force_n=6.0), {"time_s": 0.0}, np.zeros(5))
    assert g.show_zone and not g.show_direction and not g.show_message and g.message is not None
    with pytest.raises(ValueError, match="cues"):
        c.reset(cues="loud")


def test_reference_from_trajectories_puts_a_cohort_trial_mid_band(small_anatomy, small_demos):
    _, demos = small_demos
    trajs = demos.trajectories()
    ref = ExpertReference.from_trajectories(small_anatomy, trajs)
    f = trajectory_features(small_anatomy, trajs[0])
    assert set(FEATURES) <= set(f) and set(RULE_FEATURES) <= set(f) and set(RULE_FEATURES) <= set(ref.values)
    pct = [ref.percentile_of("force_n", d, x) for d, x in zip(f["depth_mm"], f["force_n"], strict=True)]
    assert 20 < float(np.median(pct)) < 80
    with pytest.raises(ValueError, match="at least one"):
        ExpertReference.from_trajectories(small_anatomy, [])


def test_instructor_config_is_validated():
    with pytest.raises(ValueError, match="amber_max_n"):
        InstructorConfig(amber_max_n=6.0)
    with pytest.raises(ValueError, match="green_percentile"):
        InstructorConfig(green_percentile=100.0)


# --- assess -------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def small_cohort(small_anatomy, small_demos):
    _, demos = small_demos
    return ExpertCohort.from_trajectories(small_anatomy, demos.trajectories())


def test_assess_a_cohort_trial_sits_in_the_middle(small_cohort):
    from hysteroguide.instructor import assess

    a = assess(small_cohort.trajectories[0], small_cohort)
    assert a.success and a.outcome == "success"
    for name in ("max_force_N", "integral_force_Ns", "execution_time_s"):
        assert 0 <= a.metrics[name]["percentile"] <= 100 and a.metrics[name]["band"] in ("green", "amber")
    assert sum(a.force_zones_s.values()) == pytest.approx(a.series["t_s"][-1] - a.series["t_s"][0] + 1 / 30,
                                                          abs=0.05)
    assert len(a.tips) >= 1 and a.expert_likeness is None and a.notes


def test_assess_names_force_on_a_high_force_attempt(small_cohort):
    import dataclasses

    from hysteroguide.instructor import assess

    traj = small_cohort.trajectories[1]
    pushed = dataclasses.replace(traj, force_n=traj.force_n * 4.0 + np.array([2.0, 0.0, 0.0]))
    a = assess(pushed, small_cohort)
    assert a.metrics["max_force_N"]["band"] == "red" and a.metrics["max_force_N"]["percentile"] == 100.0
    assert a.force_zones_s["red"] + a.force_zones_s["stop"] > 0 and a.red_events["count"] >= 1
    assert a.worst_moments and a.worst_moments[0]["cause"] in ("force_n", "force_rate_n_s")
    assert "force" in a.tips[0].lower() or "ease off" in a.tips[0].lower()


def test_assess_refuses_another_anatomy(small_cohort, default_anatomy):
    import dataclasses

    from hysteroguide.instructor import CohortError, assess

    traj = small_cohort.trajectories[0]
    moved = default_anatomy.params.replace(flexion_angle_deg=150).to_dict()
    other = dataclasses.replace(traj, metadata={**traj.metadata, "anatomy": moved})
    with pytest.raises(CohortError, match="another anatomy"):
        assess(other, small_cohort)


def test_assess_command_writes_json_and_html(small_demos, tmp_path):
    import json

    from typer.testing import CliRunner

    from hysteroguide.cli import app

    root, demos = small_demos
    traj = demos[0].trajectory_path
    out = tmp_path / "a"
    res = CliRunner().invoke(app, ["assess", str(traj), "--experts", str(root), "--out", str(out),
                                   "--json", str(tmp_path / "a.json")])
    assert res.exit_code == 0, res.output
    data = json.loads((out / "assessment.json").read_text())
    assert {"metrics", "force_zones_s", "worst_moments", "tips", "expert_likeness"} <= set(data)
    assert set(data["metrics"]["max_force_N"]) >= {"value", "percentile", "band"}
    page = (out / "assessment.html").read_text()
    assert "<img" in page and "Metrics" in page
    assert json.loads((tmp_path / "a.json").read_text())["outcome"] == data["outcome"]


def test_assess_command_bad_input_exits_2_and_writes_nothing(small_demos, tmp_path):
    import dataclasses

    from typer.testing import CliRunner

    from hysteroguide.cli import app
    from hysteroguide.trajectory import Trajectory

    root, demos = small_demos
    traj = Trajectory.load(demos[0].trajectory_path)
    other = dataclasses.replace(traj, metadata={**traj.metadata, "anatomy": {"flexion_angle_deg": 150.0}})
    other_path = other.save(tmp_path / "other.npz")
    cases = [
        ([str(tmp_path / "missing.npz"), "--experts", str(root)], "file not found"),
        ([str(other_path), "--experts", str(root)], "another anatomy"),
        ([str(demos[0].trajectory_path), "--experts", str(tmp_path / "no-demos")], "--experts"),
    ]
    for i, (args, text) in enumerate(cases):
        out = tmp_path / f"out{i}"
        res = CliRunner().invoke(app, ["assess", *args, "--out", str(out)])
        assert res.exit_code == 2, res.output
        assert text in res.output and res.output.count("error:") == 1
        assert not out.exists()


def test_a_tissue_failure_is_flagged_at_once(coach, default_anatomy):
    o = _obs(default_anatomy, 20.0, force_n=0.5)
    event = {"kind": "false_passage", "criterion": "tip_force", "region": "cervix"}
    g = coach.step(o, {"time_s": 0.0, "failure": event}, np.zeros(5))
    assert g.message.key == "stop_withdraw" and "false passage" in g.message.rule
