"""Where the instructor study's time goes: the study's first novices in every arm, profiled in this process.

    python benchmarks/study_profile.py [--novices 1] [--json FILE] [--top 0]
    python benchmarks/study_profile.py --unprofiled [--novices 1]   # wall and CPU time only, and a digest

The default study (``hysteroguide instructor evaluate``: the default agent, the default cohort, the study's
novices and follower) made smaller: :func:`~hysteroguide.evaluation.instructor_study.run_study` of its first
``--novices`` novices with one worker, which runs in this process, under cProfile, one thread. It prints the wall
time, the simulated time and a table of the parts (cumulative
seconds, so a part holds the parts below it: the physics step holds the contact solve). cProfile adds to each
Python call, so the shares are those of the profiled run; the wall time per simulated second of the study itself
is in its ``results.json`` (``timings.total_s``). ``--top N`` also prints the N functions of most own time.

``--unprofiled`` runs the same attempts without cProfile and prints the wall and CPU seconds per simulated second
and a digest of the attempts' results: a before/after of a speed-up, with another tree's sources first on the
path (``PYTHONPATH=/old/checkout/src python benchmarks/study_profile.py --unprofiled``, alternated with this
tree's on the same machine), where the same digest says the same study came out.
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
    ap.add_argument("--novices", type=int, default=1, help="how many of the study's novices, from its first")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--top", type=int, default=0)
    ap.add_argument("--unprofiled", action="store_true", help="wall and CPU time without cProfile, and a digest")
    args = ap.parse_args()
    import torch

    from hysteroguide._io import write_text
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.evaluation.defaults import default_policy
    from hysteroguide.evaluation.instructor_study import StudyConfig, StudyError, run_study
    from hysteroguide.experts.generate import default_demos_root

    torch.set_num_threads(1)
    try:
        cfg = StudyConfig(n_novices=args.novices, workers=1)
    except StudyError as exc:
        print(f"error: --novices: {exc}", file=sys.stderr)
        return 2
    params = AnatomyParams()
    policy = default_policy(params)  # trained once when missing (minutes)

    def attempts() -> list[dict]:
        return run_study(cfg, policy_path=policy, demos_root=default_demos_root(params), anatomy=params)["attempts"]

    if args.unprofiled:
        return _unprofiled(attempts)
    prof = cProfile.Profile()
    t0 = time.perf_counter()
    prof.enable()
    rows = attempts()
    prof.disable()
    wall = time.perf_counter() - t0
    simulated = sum(r["duration_s"] for r in rows)
    stats = pstats.Stats(prof)
    cum: dict[str, float] = {}
    for label, file, func in PARTS:
        cum[label] = sum(v[3] for (f, _, fn), v in stats.stats.items() if fn == func and Path(f).name == file)
    styles = sorted({r["style"] for r in rows})
    print(f"{args.novices} novice(s) ({', '.join(styles)}), {len(rows)} attempts: "
          f"wall {wall:.1f} s, simulated {simulated:.1f} s, {wall / simulated:.3f} s per simulated s (profiled)")
    print(f"{'part':<48} {'s':>8} {'% of wall':>10}")
    for label, s in cum.items():
        print(f"{label:<48} {s:8.2f} {100 * s / wall:9.1f} %")
    if args.top:
        stats.sort_stats("tottime").print_stats(args.top)
    if args.json is not None:
        write_text(args.json, json.dumps({
            "novices": args.novices, "styles": styles, "arms": [r["arm"] for r in rows], "wall_s": wall,
            "simulated_s": simulated, "parts_s": cum, "machine": f"{platform.machine()}, {os.cpu_count()} cores",
            "python": platform.python_version(), "command": "python " + " ".join(sys.argv)}, indent=1) + "\n")
    return 0


def _unprofiled(attempts) -> int:
    """Wall and CPU time of the attempts without cProfile, and a digest of their results."""
    import hashlib

    import hysteroguide

    t0, c0 = time.perf_counter(), time.process_time()
    rows = attempts()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    simulated = sum(r["duration_s"] for r in rows)
    digest = hashlib.sha256(json.dumps(rows, sort_keys=True, default=str).encode()).hexdigest()[:16]
    print(f"{Path(hysteroguide.__file__).parent}: {len(rows)} attempts, simulated {simulated:.2f} s, "
          f"wall {wall:.1f} s ({wall / simulated:.4f} s per simulated s), CPU {cpu:.1f} s "
          f"({cpu / simulated:.4f}), results digest {digest}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
