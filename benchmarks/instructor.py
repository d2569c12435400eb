"""Instructor benchmark: the time of one `Instructor.step` (guidance at 30 Hz must keep up beside the physics).

    python benchmarks/instructor.py [--policy RUN/policy.pt] [--experts DEMOS] [--episodes 3] [--json FILE]

A scripted centreline passage (the person) on the default anatomy, guided by a trained agent (``--policy``;
without it the centreline policy stands in for the agent and the table says so) against the expert cohort
(``--experts``; default: the cached default cohort). Times only the `step` calls: median, P95 and max in ms,
one process, one thread.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.envs.cervical_passage import CervicalPassageEnv  # noqa: E402
from hysteroguide.envs.scripted import CentrelinePolicy  # noqa: E402
from hysteroguide.experts.generate import default_demos_root  # noqa: E402
from hysteroguide.instructor import ExpertCohort, Instructor  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policy", type=Path, default=None)
    ap.add_argument("--experts", type=Path, default=None)
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    experts = args.experts or default_demos_root(AnatomyParams())
    cohort = ExpertCohort.from_demos(experts)
    env = CervicalPassageEnv(cohort.anatomy.params)
    person = CentrelinePolicy(env.anatomy, env.config)
    if args.policy is not None:
        import torch

        from hysteroguide.agents.policy import load_policy

        torch.set_num_threads(1)
        agent, agent_name = load_policy(args.policy), str(args.policy)
    else:
        agent, agent_name = CentrelinePolicy(env.anatomy, env.config), "centreline policy (stand-in for an agent)"
    coach = Instructor(agent, cohort)
    times = []
    for ep in range(args.episodes):
        obs, info = env.reset(seed=ep)
        coach.reset()
        while True:
            action = person(obs)
            t0 = time.perf_counter()
            coach.step(obs, info, action)
            times.append(time.perf_counter() - t0)
            obs, _, term, trunc, info = env.step(action)
            if term or trunc:
                break
    ms = np.array(times[5:]) * 1e3  # the first calls include lazy initialisation
    row = {"agent": agent_name, "steps": int(len(ms)), "median_ms": float(np.median(ms)),
           "p95_ms": float(np.percentile(ms, 95)), "max_ms": float(ms.max()), "budget_ms": 1000 / 30,
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"}
    print(f"Instructor.step over {row['steps']} steps ({agent_name}); {row['machine']}, one thread")
    print(f"{'median (ms)':>12} {'P95 (ms)':>10} {'max (ms)':>10} {'goal (ms)':>10}")
    print(f"{row['median_ms']:12.3f} {row['p95_ms']:10.3f} {row['max_ms']:10.3f} {5.0:10.1f}")
    if args.json:
        args.json.write_text(json.dumps(row, indent=1))


if __name__ == "__main__":
    main()
