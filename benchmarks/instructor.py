"""Instructor benchmark: the time of one `Instructor.step` (guidance at 30 Hz must keep up beside the physics).

    python benchmarks/instructor.py [--policy RUN/policy.pt] [--experts DEMOS] [--episodes 3] [--json FILE]

A scripted centreline passage (the person) on the default anatomy, guided by a trained agent (``--policy``;
without it the centreline policy stands in for the agent and the table says so) against the expert cohort
(``--experts``; default: the cached default cohort). With a policy whose critic can be read
(:func:`hysteroguide.agents.load_critic`) the same attempts are guided a second time with the critic's opinion
(:class:`hysteroguide.instructor.CriticOpinion`), and both rows are reported. Times only the `step` calls: median,
P95 and max in ms, one process, one thread; the goal is 5 ms per step (issue 10).
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide._io import write_json  # noqa: E402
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
    coaches = {"no critic": Instructor(agent, cohort)}
    if args.policy is not None:
        from hysteroguide.agents.policy import PolicyError, load_critic
        from hysteroguide.instructor import CriticOpinion

        try:
            opinion = CriticOpinion.from_demos(load_critic(args.policy), cohort, experts)
            coaches["with critic"] = Instructor(agent, cohort, critic=opinion, research_view=True)
        except PolicyError as exc:
            print(f"no critic: {exc}")
    machine = f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"
    rows = []
    for mode, coach in coaches.items():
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
        rows.append({"agent": agent_name, "mode": mode, "steps": int(len(ms)), "median_ms": float(np.median(ms)),
                     "p95_ms": float(np.percentile(ms, 95)), "max_ms": float(ms.max()), "goal_ms": 5.0,
                     "budget_ms": 1000 / 30, "machine": machine,
                     "load_average_1min": os.getloadavg()[0]})  # other work on the machine inflates the times
    print(f"Instructor.step ({agent_name}); {machine}, one thread")
    print(f"{'mode':>12} {'steps':>6} {'median (ms)':>12} {'P95 (ms)':>10} {'max (ms)':>10} {'goal (ms)':>10}")
    for row in rows:
        print(f"{row['mode']:>12} {row['steps']:6d} {row['median_ms']:12.3f} {row['p95_ms']:10.3f} "
              f"{row['max_ms']:10.3f} {5.0:10.1f}")
    if args.json:
        write_json(args.json, rows)


if __name__ == "__main__":
    main()
