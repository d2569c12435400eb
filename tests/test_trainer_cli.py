"""``hysteroguide trainer``: the ready line of the contract, /healthz, and bad input (exit 2, nothing written)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import urllib.request

import pytest
from typer.testing import CliRunner

pytest.importorskip("fastapi")
from hysteroguide.cli import app  # noqa: E402

SMALL = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
         "--set", "target_visual_faces=4000"]
runner = CliRunner()


@pytest.fixture(scope="module")
def untrained_policy(tmp_path_factory):
    """An untrained actor of the right shape: enough to serve the page (this test checks the plumbing)."""
    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.agents.policy import save_policy

    path = tmp_path_factory.mktemp("policy") / "policy.pt"
    save_policy(path, TanhGaussianPolicy(12, 5, (16, 16)), obs_dim=12, act_dim=5, hidden_sizes=(16, 16),
                log_std_bounds=(-20.0, 2.0), env_settings={})
    return path


def test_trainer_prints_the_url_when_ready_and_serves(small_demos, untrained_policy, tmp_path):
    data = tmp_path / "data"
    cmd = [sys.executable, "-m", "hysteroguide.cli", "trainer", "--port", "0", "--policy", str(untrained_policy),
           "--experts", str(small_demos[0]), "--data", str(data), *SMALL]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        line = ""
        t0 = time.monotonic()
        while time.monotonic() - t0 < 120:
            line = proc.stdout.readline()
            if line.startswith("hysteroguide trainer: ") or proc.poll() is not None:
                break
        assert line.startswith("hysteroguide trainer: http://127.0.0.1:"), (line, proc.stderr.read()[-2000:])
        url = line.split(": ", 1)[1].strip()
        base, token = url.split("/?token=")
        assert len(token) >= 16
        with urllib.request.urlopen(base + "/healthz", timeout=10) as r:
            assert r.status == 200 and json.loads(r.read())["status"] == "ok"
        with pytest.raises(urllib.error.HTTPError) as exc:
            urllib.request.urlopen(base + "/api/scene", timeout=10)
        assert exc.value.code == 401
        with urllib.request.urlopen(url, timeout=10) as r:
            assert r.status == 200
        assert data.is_dir()
    finally:
        proc.terminate()
        proc.wait(timeout=20)


@pytest.mark.parametrize("args, message", [
    (["--port", "70000"], "port=70000"),
    (["--policy", "/nonexistent/policy.pt"], "--policy /nonexistent/policy.pt: not found"),
    (["--experts", "/nonexistent/demos"], "--experts /nonexistent/demos: not found"),
    (["--set", "flexion_angle_deg=1000"], "flexion_angle_deg"),
    (["--max-trials", "0"], "max_active_trials"),
])
def test_bad_input_exits_2_and_writes_nothing(args, message, tmp_path):
    data = tmp_path / "data"
    res = runner.invoke(app, ["trainer", "--data", str(data), *args])
    assert res.exit_code == 2, res.output
    assert message in " ".join(res.output.split())
    assert not data.exists()


def test_a_policy_of_another_shape_is_refused(small_demos, tmp_path):
    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.agents.policy import save_policy

    wrong = tmp_path / "wrong.pt"
    save_policy(wrong, TanhGaussianPolicy(7, 5, (16, 16)), obs_dim=7, act_dim=5, hidden_sizes=(16, 16),
                log_std_bounds=(-20.0, 2.0), env_settings={})
    res = runner.invoke(app, ["trainer", "--data", str(tmp_path / "d"), "--policy", str(wrong), "--experts",
                              str(small_demos[0]), *SMALL])
    assert res.exit_code == 2 and "observations (7,)" in " ".join(res.output.split())
    assert not (tmp_path / "d").exists()
