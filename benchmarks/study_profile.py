"""Where the instructor study's time goes: one novice's attempts in every arm, profiled in this process.

    python benchmarks/study_profile.py [--novice 0] [--json FILE] [--top 0]

The default study (``hysteroguide instructor evaluate``: the default agent, the default cohort, the study's
novices and follower) runs one job per novice and arm group; this runs those of one novice under cProfile, one
process and one thread, and prints the wall time, the simulated time and a table of the parts (cumulative
seconds, so a part holds the parts below it: the physics step holds the contact solve). cProfile adds to each
Python call, so the shares are those of the profiled run; the wall time per simulated second of the study itself
is in its ``results.json`` (``timings.total_s``). ``--top N`` also prints the N functions of most own time.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import os
import platform
import pstats
import sys
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

# (label, file, function): cumulative time of each, matched on the file's name and the function's
PARTS = [
    ("env step (physics, reward, observation)", "cervical_passage.py", "step"),
    ("  physics step (150 Hz)", "fem_sim.py", "step"),
    ("    contact solve", "contact.py", "solve"),
    ("      friction PGS kernel", "_contact_kernels.py", "pgs_friction"),
    ("    contact detection", "contact.py", "_detect"),
    ("    viscoelastic forces", "_fem_kernels.py", "viscoelastic_forces"),
    ("    Cholesky solve", "_cholesky.py", "_solve"),
    ("follower (the simulated novice and its cues)", "follower.py", "__call__"),
    ("  instructor step", "instructor.py", "step"),
    ("  novice motion model", "motion.py", "__call__"),
    ("agent's action (policy forward)", "policy.py", "__call__"),
]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--novice", type=int, default=0, help="which of the study's novices (0-based)")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--top", type=int, default=0)
    args = ap.parse_args()
    import torch

    from hysteroguide._io import write_text
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.evaluation import instructor_study as study
    from hysteroguide.evaluation.defaults import default_policy
    from hysteroguide.experts.generate import default_demos_root

    torch.set_num_threads(1)
    cfg = study.StudyConfig()
    novices = cfg.novices()
    if not 0 <= args.novice < len(novices):
        print(f"error: --novice {args.novice} must be 0 to {len(novices) - 1}", file=sys.stderr)
        return 2
    params = AnatomyParams()
    policy = default_policy(params)  # trained once when missing (minutes)
    study._init_worker(params, str(policy), str(default_demos_root(params)), float(cfg.trial_limit_s),
                       cfg.instructor)
    index, style, seed = novices[args.novice]
    jobs = [(index, style, seed, cfg.seed, tuple(a for a in group if a in cfg.arms), cfg.follower)
            for group in study.JOB_ARMS if any(a in cfg.arms for a in group)]
    prof = cProfile.Profile()
    t0 = time.perf_counter()
    prof.enable()
    rows = [row for job in jobs for row in study._job(*job)]
    prof.disable()
    wall = time.perf_counter() - t0
    simulated = sum(r["duration_s"] for r in rows)
    stats = pstats.Stats(prof)
    cum: dict[str, float] = {}
    for label, file, func in PARTS:
        cum[label] = sum(v[3] for (f, _, fn), v in stats.stats.items() if fn == func and Path(f).name == file)
    print(f"novice {args.novice} ({style}), {len(rows)} attempts ({', '.join(r['arm'] for r in rows)}): "
          f"wall {wall:.1f} s, simulated {simulated:.1f} s, {wall / simulated:.3f} s per simulated s (profiled)")
    print(f"{'part':<48} {'s':>8} {'% of wall':>10}")
    for label, s in cum.items():
        print(f"{label:<48} {s:8.2f} {100 * s / wall:9.1f} %")
    if args.top:
        stats.sort_stats("tottime").print_stats(args.top)
    if args.json is not None:
        write_text(args.json, json.dumps({
            "novice": args.novice, "style": style, "arms": [r["arm"] for r in rows], "wall_s": wall,
            "simulated_s": simulated, "parts_s": cum, "machine": f"{platform.machine()}, {os.cpu_count()} cores",
            "python": platform.python_version(), "command": "python " + " ".join(sys.argv)}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
