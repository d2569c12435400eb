"""The synthetic expert cohort: determinism, tremor, valid transitions, the demos commands."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.signal import butter, sosfiltfilt, welch
from typer.testing import CliRunner

from hysteroguide.cli import app
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.experts.cohort import EXPERTS, expert_by_name
from hysteroguide.experts.trials import expert_config, run_trial

SMALL = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
         "--set", "target_visual_faces=4000"]


@pytest.fixture(scope="module")
def env(small_params):
    return CervicalPassageEnv(small_params, config=expert_config())


@pytest.fixture(scope="module")
def episode(env):
    return run_trial(env, 0, 0, seed=3)


def test_styles_lie_in_the_sourced_ranges():
    assert len(EXPERTS) == 5 and len({e.name for e in EXPERTS}) == 5
    for e in EXPERTS:
        assert 50 <= e.tremor_rms_um <= 200 and 8 <= e.tremor_hz <= 12  # clinical-parameters §5
        assert 0.5 <= e.speed_mm_s <= 30 and e.rationale
    with pytest.raises(KeyError, match="the cohort is"):
        expert_by_name("nobody")


def test_trial_succeeds_and_is_deterministic(env, episode):
    assert episode.outcome == "success"
    again = run_trial(env, 0, 0, seed=3)
    np.testing.assert_array_equal(episode.actions, again.actions)
    np.testing.assert_array_equal(episode.observations, again.observations)
    other = run_trial(env, 0, 1, seed=3)
    assert not np.array_equal(other.actions[:50], episode.actions[:50])


def test_tremor_spectrum_peaks_in_8_to_12_hz(episode):
    traj = episode.trajectory
    fs = 150.0
    y = traj.command_tip_m[:, 1]  # lateral: the canal lies in the x-z plane, so y is tremor and drift only
    hp = sosfiltfilt(butter(4, 4.0, btype="highpass", fs=fs, output="sos"), y)
    f, p = welch(hp, fs=fs, nperseg=450)
    peak = f[np.argmax(p)]
    assert 8.0 <= peak <= 12.0, peak
    rms_um = np.sqrt(np.mean(hp**2)) * 1e6
    assert 20 <= rms_um <= 200, rms_um


def test_every_transition_replays_to_the_same_next_observation(small_params, episode):
    fresh = CervicalPassageEnv(small_params, config=expert_config())
    obs, _ = fresh.reset(seed=episode.seed)
    np.testing.assert_array_equal(obs, episode.observations[0])
    for k, action in enumerate(episode.actions):
        obs, reward, term, trunc, _ = fresh.step(action)
        np.testing.assert_array_equal(obs, episode.observations[k + 1])
        assert reward == episode.rewards[k] and term == episode.terminations[k]


def test_demos_generate_and_stats(tmp_path, monkeypatch):
    minari = pytest.importorskip("minari")
    out, js = tmp_path / "demos", tmp_path / "demos.json"
    r = CliRunner().invoke(app, ["demos", "generate", "--experts", "2", "--trials", "1", "--seed", "1",
                                 "--out", str(out), "--json", str(js), *SMALL])
    assert r.exit_code == 0, r.output
    report = json.loads(js.read_text())
    for key in ("max_force_N", "integral_force_Ns", "force_fft", "execution_time_s"):
        assert set(report["cohort"][key]) >= {"median", "sd"}
    assert report["cohort"]["success_rate"] == 1.0 and len(report["per_expert"]) == 2
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(out))
    ds = minari.load_dataset("hysteroguide/cervical-passage/experts-v0")
    assert ds.total_episodes == 2
    r = CliRunner().invoke(app, ["demos", "stats", str(out)])
    assert r.exit_code == 0 and "paper" in r.output and "steady" in r.output
    r = CliRunner().invoke(app, ["demos", "generate", "--experts", "1", "--trials", "1", "--out", str(out), *SMALL])
    assert r.exit_code == 2 and "already holds" in r.output
    assert minari.load_dataset("hysteroguide/cervical-passage/experts-v0").total_episodes == 2


def test_demos_bad_input_exits_2(tmp_path):
    r = CliRunner().invoke(app, ["demos", "generate", "--experts", "9", "--out", str(tmp_path / "x")])
    assert r.exit_code == 2 and "--experts 9 must be in [1, 5]" in r.output
    assert not (tmp_path / "x").exists()
    r = CliRunner().invoke(app, ["demos", "stats", str(tmp_path / "none")])
    assert r.exit_code == 2 and "none" in r.output


def test_the_hands_kept_aim_gives_the_same_actions_as_aiming_afresh(env, episode):
    """ExpertPolicy keeps its last centreline point and shaft axis while the plan's arc length stands still (a
    dwell, a pause): the actions equal those of a hand that recomputes them every step, bit for bit."""
    from hysteroguide.experts.motion import ExpertPolicy

    kept, fresh = (ExpertPolicy(env.anatomy, expert_by_name(EXPERTS[0].name), env.config) for _ in range(2))
    kept.reset(np.random.default_rng(5))
    fresh.reset(np.random.default_rng(5))
    obs = np.array(episode.observations, dtype=np.float64)
    obs[:, 9:12] *= 3.0  # felt force above comfort now and then: back-offs change the aim
    reused = 0
    for o in obs:
        fresh._aimed = None
        before = kept._aimed
        assert np.array_equal(kept(o), fresh(o))
        reused += kept._aimed is before
    assert reused > 10  # the kept aim was used
