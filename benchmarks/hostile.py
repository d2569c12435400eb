"""Hostile-input benchmark of the solid tissue (issue 18): rams, rotations, random and bang-bang actions at the
action limit on the default and four extreme anatomies.

    python benchmarks/hostile.py [--steps-per-anatomy 2000] [--unsafe-force 10] [--json FILE]

Per anatomy, the policies below take turns (one episode each, new reset seed each round) until the anatomy has
had ``--steps-per-anatomy`` env steps. After every env step the scope's depth inside the tissue volume is
measured against the deformed tetrahedra (apex, tip centre and the distal shaft; `FemTissueSim.tissue_depth`).
The goal: never more than 3 mm inside for more than 10 consecutive steps without the episode ending as
``perforation``, ``false_passage`` or ``unsafe_force``; no NaN, no exception out of ``step``. One process, one
thread; prints a table (and writes JSON with ``--json``).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections import Counter

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.envs.cervical_passage import CervicalPassageEnv  # noqa: E402
from hysteroguide.envs.config import EnvConfig  # noqa: E402

ANATOMIES = {
    "default": AnatomyParams(),
    "anteflexed-stenotic": AnatomyParams(flexion_angle_deg=90.0, stenosis_factor=0.75),
    "retroflexed-stenotic": AnatomyParams(flexion_angle_deg=210.0, stenosis_factor=0.75, version_deg=-45.0),
    "tortuous-narrow": AnatomyParams(tortuosity_mm=4.0, external_os_diameter_mm=3.0, mid_canal_diameter_mm=3.0,
                                     internal_os_diameter_mm=2.0, flexion_angle_deg=110.0),
    "long-anteverted": AnatomyParams(canal_length_mm=50.0, version_deg=45.0, flexion_angle_deg=160.0),
}
DEEP_M = 3e-3
MAX_RUN = 10
FAILURES = ("perforation", "false_passage", "unsafe_force")


def policies(rng: np.random.Generator):
    """name -> callable(step) -> action; the random ones draw from ``rng``."""
    held = {"a": np.zeros(5)}

    def bang_bang(k: int) -> np.ndarray:
        if k % 5 == 0:
            held["a"] = rng.choice([-1.0, 1.0], size=5)
        return held["a"]

    return {
        "straight ram": lambda k: np.array([1.0, 0, 0, 0, 0]),
        "sideways ram": lambda k: np.array([1.0, 1.0, 0, 0, 0]),
        "anterior ram": lambda k: np.array([1.0, 0, 1.0, 0, 0]),
        "rotating ram": lambda k: np.array([1.0, 0, 0, 1.0 if (k // 30) % 2 == 0 else -1.0, 1.0]),
        "random": lambda k: rng.uniform(-1, 1, 5),
        "bang-bang": bang_bang,
    }


def episode(env: CervicalPassageEnv, act, seed: int, limit: int) -> dict:
    env.reset(seed=seed)
    depth_max, run, worst_run, steps, error = 0.0, 0, 0, 0, None
    info: dict = {"outcome": "running"}
    t0 = time.perf_counter()
    for k in range(limit):
        try:
            obs, _, terminated, truncated, info = env.step(act(k))
        except Exception as exc:  # noqa: BLE001 - the benchmark reports any exception out of step
            error = f"{type(exc).__name__}: {exc}"
            break
        steps += 1
        if not np.all(np.isfinite(obs)):
            error = "non-finite observation"
            break
        depth = env.sim.tissue_depth()
        depth_max = max(depth_max, depth)
        run = run + 1 if depth > DEEP_M else 0
        ended_by_event = (terminated or truncated) and info["outcome"] in FAILURES
        if not ended_by_event:
            worst_run = max(worst_run, run)
        if terminated or truncated:
            break
    failure = info.get("failure") or {}
    return {"outcome": info["outcome"], "steps": steps, "depth_max_mm": depth_max * 1e3, "deep_run": worst_run,
            "criterion": failure.get("criterion"), "failure_force_n": failure.get("tip_force_n"),
            "error": error, "wall_s": time.perf_counter() - t0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps-per-anatomy", type=int, default=2000)
    ap.add_argument("--unsafe-force", type=float, default=10.0)
    ap.add_argument("--tissue", choices=("elastic", "viscoelastic"), default=EnvConfig().tissue,
                    help="tissue model of the FEM (default: the env's)")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    rows = []
    for name, params in ANATOMIES.items():
        env = CervicalPassageEnv(params, config=EnvConfig(unsafe_force_n=args.unsafe_force, tissue=args.tissue))
        rng = np.random.default_rng(0)
        pol = policies(rng)
        total, rnd = 0, 0
        while total < args.steps_per_anatomy:
            for pname, act in pol.items():
                limit = min(600, args.steps_per_anatomy - total)
                if limit <= 0:
                    break
                r = episode(env, act, seed=1000 * rnd + len(rows), limit=limit)
                r.update(anatomy=name, policy=pname)
                rows.append(r)
                total += r["steps"]
            rnd += 1
        print(f"{name}: {total} steps", flush=True)
    print(f"\n{'anatomy':<22} {'policy':<14} {'episodes':>8} {'steps':>6} {'steps/s':>8} {'max depth mm':>12} "
          f"{'deep run':>8} {'errors':>6}  outcomes")
    for name in ANATOMIES:
        for pname in policies(np.random.default_rng(0)):
            sel = [r for r in rows if r["anatomy"] == name and r["policy"] == pname]
            if not sel:
                continue
            steps = sum(r["steps"] for r in sel)
            wall = sum(r["wall_s"] for r in sel)
            outs = Counter(r["outcome"] + (f" ({r['criterion']})" if r.get("criterion") else "") for r in sel)
            print(f"{name:<22} {pname:<14} {len(sel):>8} {steps:>6} {steps / wall:>8.1f} "
                  f"{max(r['depth_max_mm'] for r in sel):>12.2f} {max(r['deep_run'] for r in sel):>8} "
                  f"{sum(r['error'] is not None for r in sel):>6}  "
                  + ", ".join(f"{k} {v}" for k, v in sorted(outs.items())))
    total = sum(r["steps"] for r in rows)
    worst = max(r["deep_run"] for r in rows)
    errors = [r["error"] for r in rows if r["error"]]
    print(f"\n{total} env steps; longest run > {DEEP_M * 1e3:.0f} mm inside tissue without an event: {worst} steps "
          f"(goal <= {MAX_RUN}); exceptions/NaN: {len(errors)}")
    for e in errors[:5]:
        print("  ", e)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"machine": platform.machine(), "python": platform.python_version(),
                       "unsafe_force_n": args.unsafe_force, "total_steps": total, "longest_deep_run": worst,
                       "errors": errors, "episodes": rows}, fh, indent=1)


if __name__ == "__main__":
    main()
