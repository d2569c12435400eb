"""Ray Tune's overhead on a real sweep, the per-trial reproduction, and a 2-node local cluster.

    python benchmarks/sweep.py [--json FILE] [--episodes 5] [--two-node]

1. ``sweep``: 12 trials (a 3 x 2 grid of reward.force x reward.time, 2 seeds) of the fast preset on the small
   anatomy (~500 tetrahedra; its own small expert cohort, made first) with 2 concurrent trials on a local Ray
   instance. ``overhead`` = 1 - (sum of the trials' own times / 2) / wall time of the sweep, i.e. everything that
   is not a trial computing on one of the 2 cores: Ray start, scheduling, worker start-up, idle cores at the end.
   Goal (issue 17): <= 10 % for 12 trials of ~2 min each.
2. ``reproduced``: two of those trials rerun one by one here, without Ray; their final metrics must be equal.
3. ``--two-node``: ``ray start --head`` (1 CPU) and a second ``ray start --address`` (1 CPU) with node address
   127.0.0.1, then ``hysteroguide sweep --address`` of 4 short trials; reports which node ran each trial, then
   stops both. (A multi-node cluster binds Ray's ports on every interface, as any Ray cluster does.)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hysteroguide._io import write_json
from hysteroguide.experiments.spec import parse_sweep
from hysteroguide.experiments.trial import run_trial

SMALL = {"anatomy.target_tetrahedra": 500, "anatomy.target_collision_triangles": 1500,
         "anatomy.target_visual_faces": 4000}
HG = [sys.executable, "-m", "hysteroguide.cli"]


def _demos(work: Path) -> Path:
    root = work / "demos"
    subprocess.run([*HG, "demos", "generate", "--out", str(root), "--experts", "5", "--trials", "1",
                    *[a for k, v in SMALL.items() for a in ("--set", f"{k.split('.', 1)[1]}={v}")]],
                   check=True, stdout=subprocess.DEVNULL)
    return root


def _sweep_file(path: Path, demos: Path, episodes: int, grid: dict[str, list[float]], seeds: list[int],
                extra_base: dict | None = None) -> dict:
    base = {**SMALL, "schedule.eval_every": 0, **(extra_base or {})}
    text = (f'preset = "fast"\nepisodes = {episodes}\nseeds = {seeds}\nmetric = "eval/success_rate"\n'
            f'eval_episodes = 2\ndemos = "{demos}"\n[parameters]\n'
            + "".join(f'"{k}" = {v}\n' for k, v in grid.items()) + "[base]\n"
            + "".join(f'"{k}" = {v!r}\n' for k, v in base.items()))
    path.write_text(text)
    import tomllib

    return tomllib.loads(text)


def overhead(work: Path, demos: Path, episodes: int) -> dict:
    cfg = work / "sweep12.toml"
    data = _sweep_file(cfg, demos, episodes, {"reward.force": [1.0, 2.0, 4.0], "reward.time": [0.05, 0.2]}, [0, 1])
    out = work / "sweep12"
    t0 = time.perf_counter()
    subprocess.run([*HG, "sweep", "--config", str(cfg), "--out", str(out), "--max-concurrent", "2"], check=True)
    wall = time.perf_counter() - t0
    res = json.loads((out / "sweep.json").read_text())
    trial_s = [t["trial_s"] for t in res["trials"]]
    row = {"trials": len(trial_s), "concurrent": 2, "episodes": episodes, "wall_s": wall,
           "sweep_wall_s": res["wall_s"], "trial_s_sum": sum(trial_s), "trial_s_median": sorted(trial_s)[6],
           "overhead": 1.0 - (sum(trial_s) / 2) / wall, "finished": res["n_finished"]}
    spec = parse_sweep(data, source=str(cfg))
    same = []
    for trial in (spec.trials()[0], spec.trials()[-1]):
        serial = run_trial(trial, work / "serial" / trial.id)
        swept = next(t for t in res["trials"] if t["id"] == trial.id)
        same.append(serial["metrics"] == swept["metrics"] and serial["env_steps"] == swept["env_steps"])
    row["reproduced"] = f"{sum(same)}/{len(same)}"
    return row


def two_node(work: Path, demos: Path) -> dict:
    # a multi-node cluster needs Ray's default binding (with RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0, the loopback
    # setting of a local instance, 'ray start --address' refuses to join): its ports listen on every interface
    env = {k: v for k, v in os.environ.items() if k != "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"}
    ray = str(Path(sys.executable).with_name("ray"))
    port = "6391"
    head = [ray, "start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1", "--num-cpus=1",
            "--include-dashboard=false", "--disable-usage-stats"]
    subprocess.run(head, check=True, env=env, stdout=subprocess.DEVNULL)
    try:
        subprocess.run([ray, "start", f"--address=127.0.0.1:{port}", "--node-ip-address=127.0.0.1", "--num-cpus=1",
                        "--disable-usage-stats"], check=True, env=env, stdout=subprocess.DEVNULL)
        cfg = work / "sweep4.toml"
        _sweep_file(cfg, demos, 2, {"reward.force": [1.0, 4.0]}, [0, 1], {"env.max_episode_time_s": 3.0})
        out = work / "sweep4"
        t0 = time.perf_counter()
        subprocess.run([*HG, "sweep", "--config", str(cfg), "--out", str(out), "--address", f"127.0.0.1:{port}"],
                       check=True, env=env)
        wall = time.perf_counter() - t0
        res = json.loads((out / "sweep.json").read_text())
        nodes = sorted({t["ray_node"] for t in res["trials"]})
        return {"trials": res["n_trials"], "finished": res["n_finished"], "nodes_used": len(nodes),
                "trials_per_node": [sum(t["ray_node"] == n for t in res["trials"]) for n in nodes], "wall_s": wall}
    finally:
        subprocess.run([ray, "stop", "--force"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path)
    ap.add_argument("--episodes", type=int, default=5, help="training episodes per trial (5: ~2 min here)")
    ap.add_argument("--two-node", action="store_true", help="also the 2-node local cluster (ray start)")
    ap.add_argument("--skip-overhead", action="store_true")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="hg-sweep-bench-"))
    try:
        demos = _demos(work)
        result = {"machine": f"{platform.machine()}, {os.cpu_count()} cores", "python": platform.python_version()}
        if not args.skip_overhead:
            r = result["sweep"] = overhead(work, demos, args.episodes)
            print(f"\n{'trials':>6} {'conc':>4} {'episodes':>8} {'wall s':>8} {'sum trial s':>11} "
                  f"{'median trial s':>14} {'overhead':>8} {'reproduced':>10}")
            print(f"{r['trials']:>6} {r['concurrent']:>4} {r['episodes']:>8} {r['wall_s']:8.1f} "
                  f"{r['trial_s_sum']:11.1f} {r['trial_s_median']:14.1f} {100 * r['overhead']:7.1f}% "
                  f"{r['reproduced']:>10}")
        if args.two_node:
            r = result["two_node"] = two_node(work, demos)
            print(f"\n2-node local cluster: {r['finished']}/{r['trials']} trials on {r['nodes_used']} nodes "
                  f"{r['trials_per_node']} in {r['wall_s']:.1f} s")
        if args.json:
            write_json(args.json, result)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
