"""Learning curves over seeds (issue 13): the statistics on known curves, the Stable-Baselines3 peer's replay
buffer and pretraining, and a tiny run of each learner on the small anatomy."""

from __future__ import annotations

import numpy as np
import pytest

from hysteroguide.experiments.learning import SeedCurve, summarise, window_success


def test_windows_and_summary_on_known_curves(tmp_path):
    assert window_success([True, False, True, True], window=2) == [0.5, 0.5, 1.0]
    assert window_success([True] * 3, window=5) == []
    ok = [False] * 5 + [True] * 35  # 40 episodes, every window from episode 20 on at 100 %
    dip = [False] * 5 + [True] * 25 + [False] * 2 + [True] * 8  # a dip to 90 % in the windows over it
    curves = [
        SeedCurve("fast", 0, [10, 20, 30, 40], [0.2, 1.0, 1.0, 1.0], ok),
        SeedCurve("fast", 1, [10, 20, 30, 40], [0.0, 0.6, 1.0, 0.8], dip),
        SeedCurve("fast", 2, [10, 20, 30, 40], [1.0, 1.0, 1.0, 1.0], ok),
        SeedCurve("sb3", 0, [10, 20], [0.0, 0.0], [False] * 20),
    ]
    s = summarise(curves)
    fast, sb3 = s["fast"], s["sb3"]
    assert [b["episode"] for b in fast["band"]] == [10, 20, 30, 40]
    assert fast["band"][1]["mean"] == pytest.approx((1.0 + 0.6 + 1.0) / 3)
    assert fast["band"][1]["ci95_low"] <= fast["band"][1]["mean"] <= fast["band"][1]["ci95_high"]
    assert fast["first_perfect"] == [20, 30, 10] and fast["first_perfect_median"] == 20.0
    assert fast["first_perfect_reached"] == 3 and fast["final_eval_iqm"] == pytest.approx((1.0 + 0.8 + 1.0) / 3)
    assert fast["min_window_from_20"] == [1.0, 0.9, 1.0] and fast["stable_seeds"] == 2
    # a seed that never reached 5/5 is counted, and no median is made up
    assert sb3["first_perfect"] == [None] and sb3["first_perfect_median"] is None and sb3["first_perfect_reached"] == 0
    assert sb3["min_window_from_20"] == [None] and sb3["stable_seeds"] == 0  # 20 episodes: no window from 20 on
    from hysteroguide.experiments.plots import learning_curves

    path = learning_curves(s, [c.to_dict() for c in curves], tmp_path / "curves.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # an earlier summary's curves read back (their run folders gone) summarise to the same numbers
    import json

    from hysteroguide.experiments.learning import curves_from_json

    (tmp_path / "earlier.json").write_text(json.dumps({"curves": [c.to_dict() for c in curves], "summary": s}))
    back = curves_from_json(tmp_path / "earlier.json")
    assert back == curves and summarise(back) == s
    (tmp_path / "bad.json").write_text('{"summary": {}}')
    with pytest.raises(ValueError, match="bad.json: not a learning-curves JSON"):
        curves_from_json(tmp_path / "bad.json")


def test_the_sb3_peer_holds_the_demos_and_pretrains_on_them(small_params, small_demos):
    pytest.importorskip("stable_baselines3")
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.experiments.learning import add_demos, sb3_model

    demos = small_demos[1].transitions()
    model = sb3_model(CervicalPassageEnv(small_params), 0, hidden=(16, 16), buffer_size=5000)
    assert add_demos(model, demos) == len(demos) == model.replay_buffer.size()
    rb = model.replay_buffer
    n = len(demos)
    np.testing.assert_array_equal(rb.observations[:n, 0], demos.observations)
    np.testing.assert_array_equal(rb.actions[:n, 0], demos.actions)
    np.testing.assert_allclose(rb.rewards[:n, 0], demos.rewards, rtol=1e-6)
    # SB3 bootstraps where done and timeout (a truncation), not where done alone (a termination)
    np.testing.assert_array_equal(rb.dones[:n, 0].astype(bool), demos.terminations | demos.truncations)
    np.testing.assert_array_equal(rb.timeouts[:n, 0].astype(bool), demos.truncations & ~demos.terminations)
    model.train(gradient_steps=5, batch_size=32)
    assert model._n_updates == 5


def test_each_learner_gives_a_curve_on_a_tiny_run(small_params, small_demos, tmp_path):
    pytest.importorskip("stable_baselines3")
    import dataclasses

    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import EnvConfig
    from hysteroguide.experiments.learning import run_preset, run_sb3

    demos = small_demos[1].transitions()

    def env():
        return CervicalPassageEnv(small_params, config=dataclasses.replace(EnvConfig(), max_episode_time_s=1.0))

    common = {"episodes": 2, "eval_every": 1, "eval_episodes": 1, "demos": demos, "env_factory": env}
    peer = run_sb3(0, pretrain_updates=5, hidden=(16, 16), batch_size=32, utd=1, buffer_size=5000, **common)
    ours = run_preset("fast", 0, run_dir=tmp_path / "run", overrides={"schedule.pretrain_updates": 5,
                                                                      "sac.hidden_sizes": (16, 16),
                                                                      "sac.batch_size": 32}, **common)
    for c in (peer, ours):
        assert len(c.train_success) == 2 and c.eval_at == [1, 2] and len(c.eval_success) == 2
        assert all(0.0 <= s <= 1.0 for s in c.eval_success) and c.wall_s > c.eval_s > 0
        assert c.to_dict()["first_perfect"] == c.first_perfect
    assert peer.learner == "sb3" and ours.learner == "fast" and (tmp_path / "run" / "metrics.jsonl").is_file()
    # the same curve read back from the run folder (how seeds trained side by side are summarised)
    from hysteroguide.experiments.learning import curve_from_run

    back = curve_from_run(tmp_path / "run")
    assert (back.learner, back.seed) == ("fast", 0)
    assert (back.eval_at, back.eval_success, back.train_success) == (ours.eval_at, ours.eval_success,
                                                                     ours.train_success)
    assert back.eval_s == pytest.approx(ours.eval_s) and 0 < back.wall_s <= ours.wall_s
    assert curve_from_run(tmp_path / "run", learner="fast-seed").learner == "fast-seed"
    with pytest.raises(ValueError, match="not a training run folder"):
        curve_from_run(tmp_path)
