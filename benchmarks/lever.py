"""The levered cervix (issue 16): the physics of the instructor study's oracle attempt of novice 1 000 005, whose
blend of novice and agent levers the scope ~80 degrees out of the canal's line, with the implicit matrix warped
at large rotation (the default) or always the rest matrix (``--no-warp``).

    python benchmarks/lever.py [--until 20] [--no-warp] [--json FILE]

Prints, per second of simulated time: the physics step's wall time (median and max, env overhead included), the
force, the contacts carrying force, the largest element rotation, the fastest tissue node and the matrix rebuilds
so far. Needs the default agent and cohort (``make demo`` makes them; the cache is reused). One process, one
thread; the figures are this machine's.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import sys
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

NOVICE_INDEX = 1_000_005  # the held-out pusher whose oracle attempt did not finish (docs/instructor-study)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--until", type=float, default=20.0, help="simulated seconds (the attempt's limit is 300)")
    ap.add_argument("--no-warp", action="store_true", help="keep the rest matrix (the physics before the warp)")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    if not 0 < args.until <= 300:
        print("error: --until must be in (0, 300] seconds", file=sys.stderr)
        return 2
    import torch

    from hysteroguide.agents import load_policy
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.evaluation.defaults import default_policy_path
    from hysteroguide.evaluation.follower import FollowerConfig
    from hysteroguide.evaluation.instructor_study import run_arm
    from hysteroguide.experts.generate import default_demos_root
    from hysteroguide.experts.novice import novice_config, novice_seed
    from hysteroguide.instructor import ExpertCohort, Instructor
    from hysteroguide.physics import fem
    from hysteroguide.physics.fem import rotation_deg

    torch.set_num_threads(1)
    if args.no_warp:
        fem.WARP_ENTER_DEG = 360.0  # never
    params = AnatomyParams()
    policy_path, demos = default_policy_path(params), default_demos_root(params)
    if not policy_path.is_file() or not demos.is_dir():
        print(f"error: the default agent ({policy_path}) or cohort ({demos}) is not cached yet: run make demo",
              file=sys.stderr)
        return 2
    env = CervicalPassageEnv(params, config=dataclasses.replace(novice_config(), max_episode_time_s=args.until))
    agent = load_policy(policy_path)
    instructor = Instructor(agent, ExpertCohort.from_demos(demos))
    rows: list[tuple] = []
    last = [time.perf_counter()]

    def on_physics_step(res) -> None:
        now = time.perf_counter()
        if res is not None:
            f = env.sim.fem
            rows.append((res.time_s, now - last[0], float(np.linalg.norm(res.force_n)), res.n_contacts,
                         float(rotation_deg(f.quats).max()), float(np.linalg.norm(f.v, axis=1).max()), f.warps))
        last[0] = now

    env.on_physics_step = on_physics_step
    t0 = time.perf_counter()
    traj, _ = run_arm(env, instructor, agent, "pusher", novice_seed(0, NOVICE_INDEX), NOVICE_INDEX, 0, "oracle",
                      FollowerConfig())
    wall = time.perf_counter() - t0
    a = np.array(rows)
    table = []
    print(f"{'t (s)':>6s} {'ms/step med':>11s} {'max':>7s} {'F med (N)':>9s} {'contacts':>8s} {'max rot (deg)':>13s} "
          f"{'max node (mm/s)':>15s} {'rebuilds':>8s}")
    for s in range(int(np.ceil(a[-1, 0]))):
        b = a[(a[:, 0] > s) & (a[:, 0] <= s + 1)]
        if not len(b):
            continue
        row = {"t_s": s + 1, "ms_median": 1e3 * float(np.median(b[:, 1])), "ms_max": 1e3 * float(b[:, 1].max()),
               "force_median_N": float(np.median(b[:, 2])), "contacts_median": float(np.median(b[:, 3])),
               "max_rotation_deg": float(b[:, 4].max()), "max_node_speed_mm_s": 1e3 * float(b[:, 5].max()),
               "rebuilds": int(b[-1, 6])}
        table.append(row)
        print(f"{row['t_s']:6d} {row['ms_median']:11.1f} {row['ms_max']:7.1f} {row['force_median_N']:9.2f} "
              f"{row['contacts_median']:8.0f} {row['max_rotation_deg']:13.1f} {row['max_node_speed_mm_s']:15.1f} "
              f"{row['rebuilds']:8d}")
    print(f"{'warp off' if args.no_warp else 'warp on'}: {len(rows)} physics steps in {wall:.0f} s, outcome "
          f"{traj.outcome} at {traj.time_s[-1]:.1f} s")
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"warp": not args.no_warp, "until_s": args.until, "outcome": traj.outcome,
                               "wall_s": wall, "physics_steps": len(rows), "per_second": table,
                               "machine": f"{platform.machine()}, {os.cpu_count()} cores",
                               "command": "python benchmarks/lever.py " + " ".join(sys.argv[1:])})
    return 0


if __name__ == "__main__":
    sys.exit(main())
