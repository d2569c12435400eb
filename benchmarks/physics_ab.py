"""Physics before/after: the sim's steps alone, for this source tree and another one, alternated in one sitting.

    python benchmarks/physics_ab.py --before /path/to/old/checkout/src [--rounds 3] [--runs 2] [--json FILE]

Three scenarios on the default (paper-scale) anatomy, each in a fresh process per tree and round (the trees
alternate, so a machine whose speed drifts drifts for both): the scripted insertion to the cavity, a straight
ram along the approach axis at 30 mm/s into the bend (400 physics steps, or until 20 N), where the candidate rows
grow to hundreds, and ``novice``: the first held-out novice of the default instructor study without cues (its
whole attempt through the env, the study's workload: 60-600 candidates a step). Timed: ``sim.step`` alone, CPU
time and wall time; the script's own geometry (and the novice's hand, the env) is not. Prints the
median CPU ms per step of each tree and scenario, their ratio, and the peak force of each (the same physics gives
the same force). ``--before`` is the ``src`` folder of another checkout (e.g. ``git worktree add /tmp/old REV``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

_CHILD = r'''
import json, os, sys, time
for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(v, "1")
import numpy as np
from hysteroguide.anatomy import AnatomyParams, build_anatomy
from hysteroguide.physics.fem_sim import FemTissueSim
from hysteroguide.physics.insertion import ScriptedInsertion, tip_reached_cavity
from hysteroguide.physics.types import ScopePose, SimulationUnstable

scenario, runs = sys.argv[1], int(sys.argv[2])
an = build_anatomy(AnatomyParams())
sim = FemTissueSim(an)
a = an.geometry.approach_direction


def commands(limit):
    if scenario == "scripted":
        script = ScriptedInsertion(an)
        sim.reset(script.initial_pose())
        total = int(np.ceil((script.duration_s + 1.0) / sim.dt))
        for k in range(min(total, limit)):
            yield script.pose((k + 1) * sim.dt)
    else:
        start = an.external_os - 0.006 * a
        sim.reset(ScopePose.make(start, a))
        for k in range(min(400, limit)):
            yield ScopePose.make(start + (k + 1) * 0.2e-3 * a, a)  # 30 mm/s at 150 Hz


def run_novice(limit_s):
    import dataclasses
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.evaluation.instructor_study import StudyConfig
    from hysteroguide.experts.novice import novice_config, run_novice_trial

    env = CervicalPassageEnv(AnatomyParams(), config=dataclasses.replace(novice_config(), max_episode_time_s=limit_s))
    _, style, seed = StudyConfig().novices()[0]
    clock = {"cpu": 0.0, "wall": 0.0, "n": 0}
    step = FemTissueSim.step

    def timed(self, cmd):
        c0, w0 = time.process_time(), time.perf_counter()
        out = step(self, cmd)
        clock["cpu"] += time.process_time() - c0
        clock["wall"] += time.perf_counter() - w0
        clock["n"] += 1
        return out

    FemTissueSim.step = timed
    try:
        traj = run_novice_trial(env, style, seed)
    finally:
        FemTissueSim.step = step
    n = clock["n"]
    return {"steps": n, "cpu_ms": 1e3 * clock["cpu"] / n, "wall_ms": 1e3 * clock["wall"] / n,
            "peak_N": float(np.linalg.norm(traj.force_n, axis=1).max()), "outcome": traj.outcome}


def run(limit=10**9):
    if scenario == "novice":
        return run_novice(300.0 if limit == 10**9 else 2.0)
    cpu = wall = peak = 0.0
    n = 0
    for cmd in commands(limit):
        c0, w0 = time.process_time(), time.perf_counter()
        try:
            res = sim.step(cmd)
        except SimulationUnstable:
            break
        cpu += time.process_time() - c0
        wall += time.perf_counter() - w0
        n += 1
        f = float(np.linalg.norm(res.force_n))
        peak = max(peak, f)
        if (scenario == "scripted" and tip_reached_cavity(an, res.tip_position)) or (scenario == "ram" and f > 20):
            break
    return {"steps": n, "cpu_ms": 1e3 * cpu / n, "wall_ms": 1e3 * wall / n, "peak_N": peak}


run(60)
print(json.dumps([run() for _ in range(runs)]))
'''


def measure(src: Path, scenario: str, runs: int) -> list[dict]:
    env = {**os.environ, "PYTHONPATH": str(src)}
    out = subprocess.run([sys.executable, "-c", _CHILD, scenario, str(runs)], env=env, capture_output=True, text=True,
                         check=False)
    if out.returncode != 0:
        raise SystemExit(f"error: the {scenario} run with {src} failed:\n{out.stderr.strip()[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, required=True, help="the src folder of the other checkout")
    ap.add_argument("--rounds", type=int, default=3, help="alternations of the two trees (default 3)")
    ap.add_argument("--runs", type=int, default=2, help="timed runs per process (default 2)")
    ap.add_argument("--scenarios", default="scripted,ram,novice", help="comma-separated: scripted, ram, novice")
    ap.add_argument("--json", type=Path, help="write the results here")
    args = ap.parse_args()
    after = Path(__file__).resolve().parents[1] / "src"
    if not (args.before / "hysteroguide" / "__init__.py").is_file():
        print(f"error: --before {args.before}: no hysteroguide package there (give a checkout's src folder)",
              file=sys.stderr)
        return 2
    scenarios = args.scenarios.split(",")
    if any(s not in ("scripted", "ram", "novice") for s in scenarios) or args.rounds < 1 or args.runs < 1:
        print("error: --scenarios must be among scripted, ram, novice; --rounds and --runs >= 1", file=sys.stderr)
        return 2
    trees = {"before": args.before.resolve(), "after": after}
    rows: dict[str, dict[str, list[dict]]] = {s: {t: [] for t in trees} for s in scenarios}
    for r in range(args.rounds):
        for s in scenarios:
            for t, src in trees.items():
                print(f"… round {r + 1}/{args.rounds}: {s}, {t}", flush=True)
                rows[s][t] += measure(src, s, args.runs)
    print(f"\n{'scenario':9} {'tree':7} {'CPU ms/step (median)':>21} {'all runs':>34} {'peak F (N)':>11}")
    summary = {}
    for s in scenarios:
        med = {}
        for t in trees:
            cpu = [x["cpu_ms"] for x in rows[s][t]]
            med[t] = statistics.median(cpu)
            print(f"{s:9} {t:7} {med[t]:21.3f} {str([round(c, 2) for c in cpu]):>34} {rows[s][t][0]['peak_N']:11.4f}")
        summary[s] = {"before_cpu_ms": med["before"], "after_cpu_ms": med["after"],
                      "speed_up": med["before"] / med["after"], "runs": rows[s]}
        print(f"{s:9} speed-up {summary[s]['speed_up']:.2f}x")
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"before": str(trees["before"]), "after": str(after), "scenarios": summary})
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
