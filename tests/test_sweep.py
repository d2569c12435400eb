"""``hysteroguide sweep``: sweep files (bad ones: exit 2, nothing started), a tiny real sweep on a local Ray instance
(layout, per-trial results equal to a serial run, loopback only), an interrupted sweep resumed, and Ray missing."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hysteroguide.cli import app
from hysteroguide.experiments import ray_available
from hysteroguide.experiments.spec import LEARNING_METRICS, TRIAL_METRICS, SweepError, parse_sweep
from hysteroguide.experiments.stats import iqm
from hysteroguide.experiments.sweep import point_summary
from hysteroguide.experiments.trial import learning_metrics, read_final, run_trial

runner = CliRunner()

BASE = {"schedule.pretrain_updates": 20, "schedule.learning_starts": 32, "sac.batch_size": 32,
        "schedule.buffer_size": 20000, "schedule.eval_every": 0, "env.max_episode_time_s": 1.5,
        "anatomy.target_tetrahedra": 500, "anatomy.target_collision_triangles": 1500,
        "anatomy.target_visual_faces": 4000}


def _with_learning(final: dict, trial_dir: Path) -> dict:
    """A trial's final metrics with what its training log says of how it learned, as the sweep gathers them."""
    return final["metrics"] | learning_metrics(trial_dir / "run")


def sweep_toml(demos: Path, *, episodes: int = 2, extra: str = "") -> str:
    base = "\n".join(f'"{k}" = {v!r}' for k, v in BASE.items())
    return (f'preset = "fast"\nepisodes = {episodes}\nseeds = [0, 1]\nmetric = "eval/integral_force_Ns"\n'
            f'eval_episodes = 1\ndemos = "{demos}"\n{extra}\n[parameters]\n"reward.force" = [1.0, 4.0]\n'
            f'[base]\n{base}\n')


# --- the sweep file ------------------------------------------------------------------------------------------
def test_grid_and_random_points_and_trials():
    spec = parse_sweep({"episodes": 3, "seeds": [0, 5], "parameters": {"reward.force": [1.0, 2.0, 4.0],
                                                                        "sac.tau": [0.005, 0.01]}})
    trials = spec.trials()
    assert len(spec.points()) == 6 and len(trials) == 12
    assert [t.id for t in trials[:3]] == ["p000-s0", "p000-s5", "p001-s0"]
    assert trials[0].reward["force"] == 1.0 and trials[0].train["sac"]["tau"] == 0.005
    assert {t.train["schedule"]["episodes"] for t in trials} == {3} and trials[1].train["schedule"]["seed"] == 5
    oat = parse_sweep({"search": "one-at-a-time", "base": {"reward.time": 0.2},
                       "parameters": {"reward.force": [1.0, 2.0, 4.0], "reward.time": [0.1, 0.2]}})
    assert oat.baseline() == {"reward.force": 2.0, "reward.time": 0.2} and oat.points() == [
        {"reward.force": 2.0, "reward.time": 0.2}, {"reward.force": 1.0, "reward.time": 0.2},
        {"reward.force": 4.0, "reward.time": 0.2}, {"reward.force": 2.0, "reward.time": 0.1}]
    data = {"seeds": [0], "samples": 50, "sampler_seed": 3,
            "parameters": {"reward.time": {"low": 0.025, "high": 0.4, "log": True},
                           "schedule.updates_per_round": {"low": 1, "high": 8}}}
    rnd = parse_sweep(data)
    pts = rnd.points()
    t = np.array([p["reward.time"] for p in pts])
    assert rnd.search == "random" and len(pts) == 50 and ((t >= 0.025) & (t <= 0.4)).all()
    assert 0.03 < np.median(t) < 0.3  # log-uniform: the median near the geometric mean 0.1
    assert all(isinstance(p["schedule.updates_per_round"], int) for p in pts)
    assert pts == parse_sweep(data).points()  # seeded draws
    assert pts != parse_sweep({**data, "sampler_seed": 4}).points()


@pytest.mark.parametrize(("data", "message"), [
    ({"parameters": {"reward.forse": [1.0]}}, "unknown parameter"),
    ({"parameters": {"physics.dt": [1.0]}}, "namespace"),
    ({"parameters": {"reward.force": []}}, "empty list"),
    ({"episodes": 0}, "episodes=0"),
    ({"minutes": 0}, "minutes=0"),
    ({"seeds": []}, "seeds"),
    ({"metric": "eval/fun"}, "metric"),
    ({"parameters": {"sac.gamma": [0.99, 2.0]}}, "gamma"),
    ({"parameters": {"reward.force": [-1.0]}}, "RewardWeights.force"),
    ({"parameters": {"schedule.seed": [1, 2]}}, "seeds"),
    ({"search": "grid", "parameters": {"reward.time": {"low": 0.1, "high": 0.2}}}, "lists only"),
    ({"parameters": {"reward.time": {"low": 0.2, "high": 0.1}}}, "low < high"),
    ({"color": "red"}, "unknown key"),
])
def test_bad_sweep_files_name_the_key(data, message):
    with pytest.raises(SweepError, match=message):
        parse_sweep(data, source="s.toml")


def test_bad_file_exits_2_and_starts_nothing(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('episodes = 5\n[parameters]\n"reward.forse" = [1.0, 2.0]\n')
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", "--config", str(bad), "--out", str(out)])
    assert res.exit_code == 2 and "reward.forse" in res.output and len(res.output.strip().splitlines()) <= 3
    assert not out.exists()
    res = runner.invoke(app, ["sweep", "--config", str(tmp_path / "none.toml"), "--out", str(out)])
    assert res.exit_code == 2 and "not found" in res.output and not out.exists()
    busy = tmp_path / "busy"
    busy.mkdir()
    (busy / "keep.txt").write_text("mine")
    good = tmp_path / "good.toml"
    good.write_text('episodes = 5\n[parameters]\n"reward.force" = [1.0, 2.0]\n')
    res = runner.invoke(app, ["sweep", "--config", str(good), "--out", str(busy)])
    assert res.exit_code == 2 and "already holds files" in res.output
    res = runner.invoke(app, ["sweep", "--config", str(good), "--out", str(tmp_path / "new"), "--resume"])
    assert res.exit_code == 2 and "no sweep to resume" in res.output
    assert sorted(p.name for p in busy.iterdir()) == ["keep.txt"]


def test_without_ray_the_sweep_says_how_to_install_and_the_rest_works(tmp_path, monkeypatch):
    from hysteroguide.experiments import _ray

    def missing():
        raise _ray.RayUnavailable(f"Ray is not installed (ray): {_ray.INSTALL_HINT}")

    monkeypatch.setattr(_ray, "ray_module", missing)
    good = tmp_path / "good.toml"
    good.write_text('episodes = 5\n[parameters]\n"reward.force" = [1.0, 2.0]\n')
    res = runner.invoke(app, ["sweep", "--config", str(good), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2 and "pip install 'hysteroguide[ray]'" in res.output
    assert not (tmp_path / "out").exists()
    assert runner.invoke(app, ["version"]).exit_code == 0


def test_point_statistics_on_known_values():
    assert iqm(np.array([1.0, 2.0, 3.0, 4.0, 100.0, 5.0, 6.0, 7.0])) == pytest.approx(np.mean([3, 4, 5, 6]))
    assert iqm(np.array([1.0, 2.0, 9.0])) == pytest.approx(4.0)
    spec = parse_sweep({"seeds": [0, 1, 2], "parameters": {"reward.force": [1.0]}})
    rows = [{"point": 0, "config": {"reward.force": 1.0}, "status": "finished",
             "metrics": {m: float(v) for m in TRIAL_METRICS}} for v in (1, 2, 6)]
    rows[2]["metrics"]["eval/execution_time_s"] = None  # undefined (no success): left out, never a number
    (p,) = point_summary(spec, rows)
    s = p["metrics"]["eval/success_rate"]
    assert (s["median"], s["mean"], s["n"]) == (2.0, 3.0, 3) and 1.0 <= s["ci95_low"] <= 3.0 <= s["ci95_high"] <= 6
    assert p["metrics"]["eval/execution_time_s"]["n"] == 2


def test_a_wall_clock_budget_ends_the_trial_between_episodes(small_demos, tmp_path):
    root, _ = small_demos
    spec = parse_sweep({"episodes": 5, "minutes": 1e-6, "eval_episodes": 1, "demos": str(root), "base": BASE})
    final = run_trial(spec.trials()[0], tmp_path / "t")
    assert final["budget_stopped"] and final["episodes"] == 0 and read_final(tmp_path / "t") == final


# --- on Ray ----------------------------------------------------------------------------------------------------
needs_ray = pytest.mark.skipif(not ray_available(), reason="Ray is not installed (pip install 'hysteroguide[ray]')")


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray instance started by the test (2 CPUs, loopback only, no dashboard)."""
    from hysteroguide.experiments._ray import connect

    with connect("local", num_cpus=2) as c:
        yield c


def _listening_sockets_of_ray() -> list[tuple[str, int, str]]:
    """(process name, pid, local address) of every TCP socket in LISTEN held by a Ray process."""
    inodes: dict[str, str] = {}
    for name in ("tcp", "tcp6"):
        for line in Path(f"/proc/net/{name}").read_text().splitlines()[1:]:
            f = line.split()
            if f[3] == "0A":  # LISTEN
                inodes[f[9]] = f[1]
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            if "ray" not in cmd:
                continue
            for fd in os.listdir(f"/proc/{pid}/fd"):
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
                if target.startswith("socket:[") and target[8:-1] in inodes:
                    out.append((cmd.split()[0], int(pid), inodes[target[8:-1]]))
        except OSError:
            continue
    return out


def _is_loopback(hex_addr: str) -> bool:
    ip = hex_addr.split(":")[0]
    if len(ip) == 8:  # IPv4, little-endian: 127.x.x.x ends in 7F
        return ip[6:8] == "7F"
    return ip == "00000000000000000000000001000000" or ip.endswith("0100007F")  # ::1, ::ffff:127.0.0.1


@needs_ray
def test_a_tiny_sweep_end_to_end_on_local_ray(local_ray, small_demos, tmp_path):
    root, _ = small_demos
    cfg = tmp_path / "tiny.toml"
    cfg.write_text(sweep_toml(root))
    out = tmp_path / "sweep"
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(out), "--max-concurrent", "2"])
    assert res.exit_code == 0, res.output
    listening = _listening_sockets_of_ray()
    assert listening and all(_is_loopback(a) for _, _, a in listening), listening
    data = json.loads((out / "sweep.json").read_text())
    assert data["complete"] and data["n_trials"] == 4 and data["n_finished"] == 4
    assert [t["id"] for t in data["trials"]] == ["p000-s0", "p000-s1", "p001-s0", "p001-s1"]
    for t in data["trials"]:
        assert t["status"] == "finished" and set(t["metrics"]) == set(TRIAL_METRICS) | set(LEARNING_METRICS)
        assert t["episodes"] == 2 and t["metrics"]["train/episodes"] == 2.0
        run = out / t["id"] / "run"
        for name in ("config.toml", "metrics.jsonl", "policy.pt", "checkpoint.pt"):
            assert (run / name).is_file(), (t["id"], name)
        assert (out / t["id"] / "result.json").is_file()  # Ray Tune's own record, in the same trial folder
    assert {t["config"]["reward.force"] for t in data["trials"]} == {1.0, 4.0}
    lines = (out / "sweep.csv").read_text().splitlines()
    assert lines[0].startswith("id,point,seed,reward.force,status") and len(lines) == 5
    assert (out / "sensitivity.png").stat().st_size > 10_000 and (out / "tuner.pkl").is_file()
    # the same trial run here, one by one, without Ray: the same numbers
    spec = parse_sweep(_toml(cfg), source=str(cfg))
    serial = run_trial(spec.trials()[3], tmp_path / "serial")
    assert _with_learning(serial, tmp_path / "serial") == data["trials"][3]["metrics"]
    assert serial["env_steps"] == data["trials"][3]["env_steps"]


def _toml(path: Path) -> dict:
    import tomllib

    return tomllib.loads(path.read_text())


@needs_ray
def test_an_interrupted_sweep_resumes_with_the_same_results(local_ray, small_demos, tmp_path):
    """SIGINT during a sweep (its own local Ray instance in a subprocess), then --resume here: only unfinished
    trials run again, and every trial's numbers equal those of an uninterrupted sweep (previous test's spec)."""
    root, _ = small_demos
    cfg = tmp_path / "tiny.toml"
    cfg.write_text(sweep_toml(root, episodes=3))
    out = tmp_path / "sweep"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "hysteroguide.cli", "sweep", "--config", str(cfg), "--out",
                             str(out), "--max-concurrent", "1"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=env)
    deadline = time.monotonic() + 600  # 240 s ran out once on a machine running 5 processes on 2 cores (2026-12-21)
    while time.monotonic() < deadline and read_final(out / "p000-s0") is None and proc.poll() is None:
        time.sleep(0.5)
    assert read_final(out / "p000-s0") is not None, proc.stdout.read().decode()[-2000:] if proc.poll() else ""
    proc.send_signal(signal.SIGINT)
    text = proc.communicate(timeout=120)[0].decode()
    assert proc.returncode != 0, text  # not every trial finished: never exit 0
    first = (out / "p000-s0" / "final.json").stat().st_mtime_ns
    unfinished = [t for t in ("p000-s1", "p001-s0", "p001-s1") if read_final(out / t) is None]
    assert unfinished, "the interrupt came too late to test a resume"
    carried = tmp_path / "carried"  # the sweep without Ray Tune's files: carried to another machine, say
    carried.mkdir()
    shutil.copy(out / "sweep.toml", carried)
    for trial in ("p000-s0", "p000-s1", "p001-s0", "p001-s1"):
        if (out / trial / "trial.json").is_file():
            (carried / trial).mkdir()
            shutil.copy(out / trial / "trial.json", carried / trial)
            if (out / trial / "final.json").is_file():
                shutil.copy(out / trial / "final.json", carried / trial)
                shutil.copytree(out / trial / "run", carried / trial / "run")
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(out), "--resume"])
    assert res.exit_code == 0, res.output
    data = json.loads((out / "sweep.json").read_text())
    assert data["complete"] and (out / "p000-s0" / "final.json").stat().st_mtime_ns == first
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(carried), "--resume"])
    assert res.exit_code == 0, res.output  # no Tune state: a new Tune run over the trials without final.json
    again = json.loads((carried / "sweep.json").read_text())
    assert again["complete"] and [t["metrics"] for t in again["trials"]] == [t["metrics"] for t in data["trials"]]
    assert (carried / "p000-s0" / "final.json").read_text() == (out / "p000-s0" / "final.json").read_text()
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(carried), "--resume"])
    assert res.exit_code == 0 and json.loads((carried / "sweep.json").read_text())["trials"] == again["trials"]
    spec = parse_sweep(_toml(cfg), source=str(cfg))
    for trial, row in zip(spec.trials(), data["trials"], strict=True):
        if trial.id in unfinished[:1]:  # one interrupted trial, rerun here one by one
            serial = run_trial(trial, tmp_path / "serial" / trial.id)
            assert _with_learning(serial, tmp_path / "serial" / trial.id) == row["metrics"], trial.id
    cfg2 = tmp_path / "other.toml"
    cfg2.write_text(sweep_toml(root, episodes=4))
    res = runner.invoke(app, ["sweep", "--config", str(cfg2), "--out", str(out), "--resume"])
    assert res.exit_code == 2 and "another file" in res.output


@needs_ray
def test_an_optuna_search_proposes_points_within_the_space(local_ray, small_demos, tmp_path):
    root, _ = small_demos
    cfg = tmp_path / "opt.toml"
    cfg.write_text(sweep_toml(root, episodes=1).replace(
        '"reward.force" = [1.0, 4.0]', '"reward.force" = [1.0, 4.0]\n"reward.time" = { low = 0.025, high = 0.4, '
        'log = true }').replace("seeds = [0, 1]", 'seeds = [0]\nsearch = "optuna"\nsamples = 2'))
    out = tmp_path / "sweep"
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(out)])
    assert res.exit_code == 0, res.output
    data = json.loads((out / "sweep.json").read_text())
    assert data["complete"] and data["n_trials"] == 2 and len(data["points"]) == 2
    for t in data["trials"]:
        assert t["id"].startswith("o-") and t["id"].endswith("/s0") and t["status"] == "finished"
        assert t["config"]["reward.force"] in (1.0, 4.0) and 0.025 <= t["config"]["reward.time"] <= 0.4
        assert (out / t["id"] / "run" / "policy.pt").is_file()
    assert (out / "sensitivity.png").is_file() and not (out / "heatmap.png").exists()


def test_the_heat_map_shows_the_median_of_each_cell(tmp_path):
    """Two grid parameters: each cell is the median over its seeds (rows made up here to test the figure)."""
    from PIL import Image

    from hysteroguide.experiments.plots import heatmap

    spec = parse_sweep({"seeds": [0, 1], "parameters": {"reward.force": [1.0, 4.0], "reward.time": [0.1, 0.2]}})
    rows = [{"point": t.point, "seed": t.seed, "config": t.values, "status": "finished",
             "metrics": {m: t.values["reward.force"] * 0.1 for m in TRIAL_METRICS}} for t in spec.trials()]
    path = heatmap(spec, rows, tmp_path / "h.png")
    img = np.asarray(Image.open(path).convert("RGB"), dtype=float)
    assert img.shape[0] > 100 and img.std() > 20  # a drawn figure, two colours of cells at least


def test_the_shipped_reward_sensitivity_file_and_its_smoke_test():
    from hysteroguide.experiments.spec import load_sweep

    path = Path(__file__).parent.parent / "examples" / "sweeps" / "reward-sensitivity.toml"
    spec = load_sweep(path)
    trials = spec.trials()
    assert spec.search == "one-at-a-time" and len(spec.points()) == 17 and len(trials) == 51
    assert spec.baseline() == {"reward.checkpoint": 200.0, "reward.force": 2.0, "reward.time": 0.1,
                               "reward.distance": 0.4}  # the paper's final coefficients
    ratios = sorted({round(t.values[k] / spec.baseline()[k], 3) for t in trials for k in t.values})
    assert ratios == [0.25, 0.5, 1.0, 1.5, 4.0]
    smoke = spec.smoke()
    assert len(smoke.trials()) == 17 and smoke.episodes == 1 and smoke.seeds == (0,)
    assert smoke.trials()[0].env["max_episode_time_s"] == 1.0


def test_the_table_names_what_sets_each_point_apart():
    from hysteroguide.cli.sweep import point_labels
    from hysteroguide.experiments.spec import load_sweep

    spec = load_sweep(Path(__file__).parent.parent / "examples" / "sweeps" / "reward-sensitivity.toml")
    labels = point_labels(spec.points(), spec.search)
    assert labels[:3] == ["base", "checkpoint=50", "checkpoint=100"] and labels[-1] == "distance=1.6"
    assert len(set(labels)) == 17  # every point told apart by the one coefficient that moved
    grid = parse_sweep({"preset": "fast", "episodes": 2, "seeds": [0], "metric": "eval/success_rate",
                        "parameters": {"reward.force": [1.0, 4.0], "reward.time": [0.1]}}).points()
    assert point_labels(grid, "grid") == ["force=1", "force=4"]  # the constant axis left out
    assert point_labels(grid[:1], "grid") == ["force=1, time=0.1"]  # one point: all of it
    assert point_labels([{}], "grid") == ["-"]


def test_a_resume_takes_the_same_sweep_with_edited_comments_and_refuses_another(tmp_path):
    from hysteroguide.experiments.sweep import check_out, same_sweep

    text = '# the study\npreset = "fast"\nepisodes = 2\nseeds = [0]\n[parameters]\n"reward.force" = [1.0, 4.0]\n'
    out = tmp_path / "sweep"
    out.mkdir()
    (out / "sweep.toml").write_text(text)
    edited = text.replace("# the study", "# the study, measured: 3 min a trial").replace("= [0]", "=[0]   # one")
    check_out(out, edited, resume=True)  # the same sweep: comments and layout only
    assert same_sweep(text, text) and not same_sweep(text, "# --smoke-test\n" + text)
    for other in (text.replace("episodes = 2", "episodes = 3"), text.replace("4.0]", "8.0]"), "not = [toml"):
        with pytest.raises(SweepError, match="another file"):
            check_out(out, other, resume=True)


def test_a_relative_demos_path_is_taken_from_the_sweep_files_folder(tmp_path, monkeypatch):
    from hysteroguide.experiments.spec import load_sweep

    (tmp_path / "sweeps" / "demos").mkdir(parents=True)
    path = tmp_path / "sweeps" / "s.toml"
    path.write_text('demos = "demos"\n[parameters]\n"reward.force" = [1.0]\n')
    monkeypatch.chdir(tmp_path)
    assert load_sweep(path).demos == str((tmp_path / "sweeps" / "demos").resolve())
    path.write_text('demos = "nowhere"\n')
    with pytest.raises(SweepError, match="nowhere"):
        load_sweep(path)


def test_summarise_only_rewrites_the_results_of_the_finished_trials_and_runs_nothing(tmp_path):
    """--resume --summarise-only on a sweep folder: the finished trials' final.json (made up here) are gathered,
    the unfinished ones reported as such, no Ray starts; without --resume it is refused (exit 2)."""
    cfg = tmp_path / "s.toml"
    cfg.write_text('preset = "fast"\nepisodes = 2\nseeds = [0, 1]\nsearch = "one-at-a-time"\n'
                   '[parameters]\n"reward.force" = [1.0, 2.0, 4.0]\n')
    out = tmp_path / "sweep"
    out.mkdir()
    (out / "sweep.toml").write_text(cfg.read_text())
    spec = parse_sweep(_toml(cfg), source=str(cfg))
    finished = spec.trials()[:4]  # the base point (force 2) and force 1, both seeds
    for t in finished:
        (out / t.id).mkdir()
        metrics = {m: 1.0 for m in TRIAL_METRICS} | {"eval/integral_force_Ns": 10.0 / t.values["reward.force"]}
        (out / t.id / "final.json").write_text(json.dumps({"id": t.id, "metrics": metrics, "episodes": 2}))
        if t.seed == 0:  # a training log: 2 of 3 episodes passed, one ran to the time limit (evaluation rows between)
            (out / t.id / "run").mkdir()
            log = [{"episode": 0, "phase": "pretrain"},
                   {"episode": 1, "rollout/success": 1.0, "rollout/outcome": "success"},
                   {"episode": 2, "rollout/success": 0.0, "rollout/outcome": "time_limit"},
                   {"episode": 2, "eval/success_rate": 0.5},
                   {"episode": 3, "rollout/success": 1.0, "rollout/outcome": "success"}]
            (out / t.id / "run" / "metrics.jsonl").write_text("".join(json.dumps(r) + "\n" for r in log) + '{"torn')
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(out), "--summarise-only"])
    assert res.exit_code == 2 and "--summarise-only needs --resume" in res.output
    res = runner.invoke(app, ["sweep", "--config", str(cfg), "--out", str(out), "--resume", "--summarise-only"])
    assert res.exit_code == 0, res.output
    data = json.loads((out / "sweep.json").read_text())
    assert data["n_finished"] == 4 and data["n_trials"] == 6 and not data["complete"]
    assert [t["status"] for t in data["trials"]] == ["finished"] * 4 + ["unfinished"] * 2
    cell = data["sensitivity"]["parameters"]["reward.force"]["eval/integral_force_Ns"]
    assert [e["value"] for e in cell["per_value"]] == [1.0, 2.0, 4.0] and cell["per_value"][2]["n"] == 0
    assert cell["largest_move"]["diff"] == pytest.approx(10.0 - 5.0)
    # success (ranked), F_i, t_e, and from the training log the share of training episodes passed, episodes trained
    assert (out / "sensitivity.md").read_text().count("| reward.force |") == 5
    learned = {t["seed"]: t["metrics"] for t in data["trials"] if t["status"] == "finished"}
    assert learned[0]["train/success_rate"] == pytest.approx(2 / 3) and learned[0]["train/episodes"] == 3.0
    assert learned[0]["train/time_limit_rate"] == pytest.approx(1 / 3)
    assert learned[1]["train/success_rate"] is None  # no training log: undefined, never a number
    assert "train/success_rate" in (out / "sweep.csv").read_text().splitlines()[0]
    assert not (out / "tuner.pkl").exists()  # nothing ran
