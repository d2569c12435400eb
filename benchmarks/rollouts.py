"""Parallel rollouts: ``demos generate`` on a process pool against the same trials as Ray tasks.

    python benchmarks/rollouts.py [--experts 5] [--trials 2] [--workers 2] [--default-anatomy] [--serial]
                                  [--repeats 1] [--json FILE]

Timed, in one run, on the same anatomy (meshed once beforehand, so no row pays for gmsh) and the same cohort seed:

- ``pool``: the command as a user runs it, ``hysteroguide demos generate --workers N`` (its own process pool);
- ``ray local``: the command with ``--address local --workers N`` (starts and stops a loopback-only Ray instance
  with N CPUs: the start is part of its time);
- ``ray tasks``: :func:`generate_demos` with the Ray mapper in this process on an instance started beforehand
  (what a user of a running cluster waits for: the workers still start cold);
- ``serial`` (with ``--serial``): ``--workers 1``.

The ratio is wall time over the pool's; the goal of issue 17 is Ray within 10 % of the pool (ratio <= 1.10) on
two cores. With ``--repeats`` the backends take turns and the table shows each one's fastest run (the machine may
be shared: every run's time and the 1-minute load average before it are in the JSON). Every run writes its dataset
to a temporary folder; the datasets' actions are checked equal.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from hysteroguide._io import write_json
from hysteroguide.anatomy import AnatomyParams, build_anatomy
from hysteroguide.datasets import load_demos

SMALL = {"target_tetrahedra": 500, "target_collision_triangles": 1500, "target_visual_faces": 4000}


def cli(out: Path, args: argparse.Namespace, *extra: str) -> float:
    sets = [] if args.default_anatomy else [a for k, v in SMALL.items() for a in ("--set", f"{k}={v}")]
    cmd = [sys.executable, "-m", "hysteroguide.cli", "demos", "generate", "--experts", str(args.experts),
           "--trials", str(args.trials), "--seed", str(args.seed), "--out", str(out), *sets, *extra]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def in_process_ray(out: Path, args: argparse.Namespace, params: AnatomyParams) -> tuple[float, float]:
    """(seconds to start the instance, seconds of generate_demos on it)."""
    from hysteroguide.experiments._ray import connect
    from hysteroguide.experiments.rollouts import ray_mapper
    from hysteroguide.experts.generate import generate_demos

    t0 = time.perf_counter()
    with connect("local", num_cpus=args.workers):
        t1 = time.perf_counter()
        generate_demos(out, n_experts=args.experts, n_trials=args.trials, seed=args.seed, anatomy=params,
                       mapper=ray_mapper(args.workers))
        t2 = time.perf_counter()
    return t1 - t0, t2 - t1


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--experts", type=int, default=5)
    ap.add_argument("--trials", type=int, default=2)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--default-anatomy", action="store_true", help="the default anatomy instead of the small one")
    ap.add_argument("--serial", action="store_true", help="also time --workers 1")
    ap.add_argument("--repeats", type=int, default=1, help="runs of each backend, taking turns")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    params = AnatomyParams() if args.default_anatomy else AnatomyParams(**SMALL)
    build_anatomy(params)
    episodes = args.experts * args.trials
    runs = [("pool", lambda out: cli(out, args, "--workers", str(args.workers))),
            ("ray local", lambda out: cli(out, args, "--workers", str(args.workers), "--address", "local")),
            ("ray tasks", lambda out: in_process_ray(out, args, params))]
    if args.serial:
        runs.append(("serial", lambda out: cli(out, args, "--workers", "1")))
    timings: list[dict] = []
    reference: list[np.ndarray] | None = None
    same = True
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeats):
            for name, run in runs:
                out = Path(tmp) / f"{name.replace(' ', '-')}-{r}"
                load = os.getloadavg()[0]
                result = run(out)
                start_s, wall_s = result if isinstance(result, tuple) else (None, result)
                timings.append({"backend": name, "repeat": r, "wall_s": wall_s, "ray_start_s": start_s,
                                "load_avg_1min_before": load})
                actions = [ep.actions for ep in load_demos(out)]
                reference = actions if reference is None else reference
                same &= all(np.array_equal(a, b) for a, b in zip(reference, actions, strict=True))
    rows = []
    for name, _ in runs:
        mine = [t for t in timings if t["backend"] == name]
        best = min(mine, key=lambda t: t["wall_s"])
        rows.append({"backend": name, "workers": 1 if name == "serial" else args.workers, "episodes": episodes,
                     "wall_s": best["wall_s"], "median_wall_s": float(np.median([t["wall_s"] for t in mine])),
                     "ray_start_s": best["ray_start_s"]})
    pool_s = rows[0]["wall_s"]
    for row in rows:
        row["ratio"] = row["wall_s"] / pool_s
    table = Table("backend", "workers", "episodes", "wall s", "ratio",
                  title=f"demos generate, {'default' if args.default_anatomy else 'small'} anatomy, "
                        f"{os.cpu_count()} cores, best of {args.repeats}")
    for row in rows:
        extra = f" (+{row['ray_start_s']:.1f} s start)" if row["ray_start_s"] is not None else ""
        table.add_row(row["backend"], str(row["workers"]), str(episodes), f"{row['wall_s']:.1f}{extra}",
                      f"{row['ratio']:.2f}")
    Console().print(table)
    Console().print(f"same actions in every dataset: {same}")
    if args.json is not None:
        write_json(args.json, {"machine": platform.platform(), "cores": os.cpu_count(), "anatomy": params.to_dict(),
                               "experts": args.experts, "trials": args.trials, "seed": args.seed,
                               "repeats": args.repeats, "same_actions": same, "goal_ratio": 1.10, "rows": rows,
                               "runs": timings})
    if not same:
        sys.exit(1)


if __name__ == "__main__":
    main()
