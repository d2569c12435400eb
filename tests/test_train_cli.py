"""`hysteroguide train` / `play`: tiny real runs, resume after SIGKILL, and bad input (exit 2, nothing changed)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hysteroguide.cli import app

runner = CliRunner()
SMALL = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
         "--set", "target_visual_faces=4000"]
TINY = ["--option", "schedule.pretrain_updates=20", "--option", "schedule.learning_starts=32",
        "--option", "sac.batch_size=32", "--option", "schedule.buffer_size=20000",
        "--option", "schedule.checkpoint_every=1"]


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture(scope="module")
def trained(small_demos, tmp_path_factory):
    root, _ = small_demos
    out = tmp_path_factory.mktemp("runs") / "fast"
    res = invoke("train", "--preset", "fast", "--episodes", 1, "--demos", root, "--out", out, *TINY, *SMALL)
    assert res.exit_code == 0, res.output
    return out


def test_train_writes_the_run_folder(trained):
    for name in ("config.toml", "metrics.jsonl", "checkpoint.pt", "policy.pt", "reward_curve.png"):
        assert (trained / name).is_file(), name
    assert any((trained / "tensorboard").iterdir())
    rows = [json.loads(line) for line in (trained / "metrics.jsonl").read_text().splitlines()]
    keys = set().union(*rows)
    assert {k.split("/")[0] for k in keys if "/" in k} >= {"rollout", "train", "time"}
    assert 'preset = "fast"' in (trained / "config.toml").read_text()


def test_play_runs_the_policy(trained, tmp_path):
    res = invoke("play", "--policy", trained / "policy.pt", "--episodes", 1, "--json", tmp_path / "p.json", *SMALL)
    assert res.exit_code == 0, res.output
    data = json.loads((tmp_path / "p.json").read_text())
    assert data["n_trials"] == 1 and set(data) >= {"success_rate", "max_force_N", "execution_time_s",
                                                   "integral_force_Ns", "force_fft"}


def test_bad_input_exits_2_and_changes_nothing(trained, small_demos, tmp_path):
    root, _ = small_demos
    before = {p.name: p.stat().st_mtime_ns for p in trained.iterdir()}
    res = invoke("train", "--out", trained, "--demos", root, *SMALL)  # not empty, no --resume
    assert res.exit_code == 2 and "already holds files" in res.output
    res = invoke("train", "--out", tmp_path / "new", "--demos", tmp_path / "nowhere", *SMALL)
    assert res.exit_code == 2 and "nowhere" in res.output and not (tmp_path / "new").exists()
    res = invoke("train", "--out", tmp_path / "new", "--resume", *SMALL)
    assert res.exit_code == 2 and "checkpoint" in res.output
    res = invoke("train", "--out", tmp_path / "new", "--preset", "slow", "--demos", root)
    assert res.exit_code == 2 and "preset 'slow'" in res.output
    res = invoke("train", "--out", tmp_path / "new", "--option", "sac.gamma=2", "--demos", root)
    assert res.exit_code == 2 and "gamma" in res.output
    assert {p.name: p.stat().st_mtime_ns for p in trained.iterdir()} == before
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "checkpoint.pt").write_bytes(b"not a checkpoint")
    res = invoke("train", "--out", bad, "--resume", "--demos", root, *SMALL)
    assert res.exit_code == 2 and "checkpoint.pt: not a readable checkpoint" in res.output
    assert (bad / "checkpoint.pt").read_bytes() == b"not a checkpoint"
    for args in (["--policy", tmp_path / "missing.pt"], ["--policy", bad / "checkpoint.pt"]):
        res = invoke("play", *args)
        assert res.exit_code == 2 and len(res.output.strip().splitlines()) == 1


def test_a_killed_run_resumes_losing_at_most_one_checkpoint_interval(small_demos, tmp_path):
    root, _ = small_demos
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "hysteroguide.cli", "train", "--preset", "paper", "--episodes", "6",
           "--demos", str(root), "--out", str(out), *TINY, *SMALL]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=os.environ.copy())
    metrics = out / "metrics.jsonl"
    deadline = time.time() + 240
    try:
        while time.time() < deadline and proc.poll() is None:
            if metrics.is_file() and metrics.read_text().count('"rollout/return"') >= 2:
                break
            time.sleep(0.2)
        assert proc.poll() is None, "the run ended before it could be killed"
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    finally:
        if proc.poll() is None:
            proc.kill()
    from hysteroguide.agents import load_checkpoint

    done = load_checkpoint(out / "checkpoint.pt")["episode"]
    logged = max(json.loads(line)["episode"] for line in metrics.read_text().splitlines() if line.strip())
    assert logged - done <= 1  # checkpoint_every=1: at most one episode is lost
    res = invoke("train", "--out", out, "--resume", "--episodes", 3, "--demos", root, *SMALL)
    assert res.exit_code == 0, res.output
    episodes = [json.loads(line)["episode"] for line in metrics.read_text().splitlines()]
    assert episodes == [0, 1, 2, 3]
    assert Path(out / "policy.pt").is_file()
