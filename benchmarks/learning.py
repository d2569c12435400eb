"""Learning-speed benchmark: which combination of SAC options learns the cervical passage fastest, and learning
curves over seeds for our presets beside the Stable-Baselines3 peer.

    python benchmarks/learning.py [--episodes 40] [--eval-every 5] [--eval-episodes 5] [--json FILE]
        [--variants fast,no_layernorm,...] [--demos DIR]
    python benchmarks/learning.py --presets fast,paper,sb3 --seeds 3 --episodes 300 [--eval-every 10]
        [--eval-episodes 5] [--json FILE] [--plot docs/learning-curves.png] [--demos DIR] [--workers N] [--keep DIR]
    python benchmarks/learning.py --runs [LABEL=]RUN_DIR [...] [--curves EARLIER.json ...] [--json FILE] [--plot FILE]

**Seeds mode** (``--presets``; issue 13's contract): each learner (a preset of ``hysteroguide.agents.PRESETS``
without its stopping rule, or ``sb3``: :func:`hysteroguide.experiments.learning.run_sb3`) on seeds 0 … N−1, one
after the other in this process, or ``--workers N`` side by side (one process and one torch thread each; the
curves are the same, the wall times are each run's own); ``--keep DIR`` keeps our presets' run folders;
``--runs`` summarises run folders trained elsewhere (``hysteroguide train --option
schedule.stop_after_perfect_evals=0 --seed S``, finished or not: the curve is what they hold; ``LABEL=DIR`` names
the learner, e.g. ``paper-ln=runs/p1``, where runs of one preset differ by ``--option``s); ``--curves`` adds the
curves of an earlier ``--json`` (a learner and seed may appear once). Per learner and
seed the evaluation curve, every training episode's success, the episodes to the first perfect evaluation and the
wall time; over seeds the mean with a bootstrap 95 % band, the interquartile mean and the 20-episode windows of
training success (:func:`hysteroguide.experiments.learning.summarise`). The JSON holds all of it; ``--plot``
draws the curves.

**Variants mode** (``--variants``, the default):

Each variant trains from the same expert cohort (the cached default, or --demos) on the default anatomy, seed 0,
evaluating the deterministic policy every ``--eval-every`` episodes on ``--eval-episodes`` fixed starts. The table
gives the first training episode after which the evaluation succeeded on every start, the wall time to get there
(evaluation time excluded) and the final evaluation. One process, one torch thread.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import torch  # noqa: E402

from hysteroguide.agents import PRESETS, Trainer, read_metrics  # noqa: E402
from hysteroguide.datasets import load_demos  # noqa: E402
from hysteroguide.envs.cervical_passage import CervicalPassageEnv  # noqa: E402
from hysteroguide.experts.generate import default_demos  # noqa: E402

FAST = PRESETS["fast"]
VARIANTS = {
    "fast": {},
    "no_layernorm": {"sac.layer_norm": False},
    "utd_1": {"schedule.updates_per_round": 1},
    "utd_2": {"schedule.updates_per_round": 2},
    "ensemble_10": {"sac.n_critics": 10, "sac.critic_subset": 2},
    "no_demo_mixing": {"schedule.demo_fraction": 0.0},
    "no_pretraining": {"schedule.pretrain_updates": 0},
    "paper_schedule_modern_sac": {"schedule.update_every": 5, "schedule.updates_per_round": 1,
                                  "schedule.replay_per_expert": 4, "schedule.demo_fraction": 0.0},
}


def _train_seed(learner: str, seed: int, common: dict, demos_dir: Path | None, run_dir: Path | None):
    """One learner on one seed (in this process or a worker's): its SeedCurve."""
    from hysteroguide.experiments.learning import SB3, run_preset, run_sb3

    torch.set_num_threads(1)
    demos = load_demos(demos_dir or default_demos()).transitions()
    if learner == SB3:
        c = run_sb3(seed, pretrain_updates=FAST.schedule.pretrain_updates, demos=demos,
                    env_factory=CervicalPassageEnv, **common)
    elif run_dir is not None:
        c = run_preset(learner, seed, run_dir=run_dir, demos=demos, env_factory=CervicalPassageEnv, **common)
    else:
        with tempfile.TemporaryDirectory() as tmp:
            c = run_preset(learner, seed, run_dir=Path(tmp) / "run", demos=demos, env_factory=CervicalPassageEnv,
                           **common)
    print(f"{learner:8s} seed {seed}: first 5/5 at {c.first_perfect!s:>5s} | final eval "
          f"{100 * (c.eval_success[-1] if c.eval_success else 0):3.0f} % | train successes "
          f"{sum(c.train_success)}/{len(c.train_success)} | {c.wall_s:.0f} s", flush=True)
    return c


def _labelled_run(arg: str) -> tuple[str | None, Path]:
    """``LABEL=DIR`` or ``DIR`` (the learner is then the run's preset)."""
    label, sep, path = arg.partition("=")
    return (label, Path(path)) if sep and label else (None, Path(arg))


def seeds_mode(args: argparse.Namespace) -> int:
    from hysteroguide.experiments.learning import SB3, curve_from_run, curves_from_json

    if args.runs or args.curves:  # summarise run folders trained elsewhere (e.g. one `hysteroguide train` per
        # seed, side by side), and the curves of earlier summaries
        try:
            curves = [c for f in args.curves or [] for c in curves_from_json(f)]
            curves += [curve_from_run(d, label) for label, d in map(_labelled_run, args.runs or [])]
        except (ValueError, OSError) as exc:
            print(f"error: --runs/--curves: {exc}", file=sys.stderr)
            return 2
        taken = [(c.learner, c.seed) for c in curves]
        if len(set(taken)) != len(taken):
            print(f"error: --runs/--curves: a learner and seed given twice ({taken})", file=sys.stderr)
            return 2
        args.presets = ",".join(dict.fromkeys(c.learner for c in curves))
        args.seeds = max(sum(c.learner == learner for c in curves) for learner in args.presets.split(","))
        args.episodes = max(len(c.train_success) for c in curves)  # the longest run so far (each curve has its own)
        args.eval_every = args.eval_episodes = None  # as each run's config.toml says
        return _report(args, curves)
    learners = [p for p in args.presets.split(",") if p]
    unknown = [p for p in learners if p != SB3 and p not in PRESETS]
    if unknown or not learners or args.seeds < 1 or args.workers < 1:
        print(f"error: --presets {args.presets!r}: allowed are {', '.join([*PRESETS, SB3])}" if unknown or not learners
              else "error: --seeds and --workers must be >= 1", file=sys.stderr)
        return 2
    if SB3 in learners:
        try:
            import stable_baselines3  # noqa: F401
        except ImportError:
            print("error: --presets sb3 needs stable-baselines3 (pip install stable-baselines3)", file=sys.stderr)
            return 2
    if args.keep is not None:
        taken = [args.keep / f"{lr}-seed{s}" for lr in learners if lr != SB3 for s in range(args.seeds)]
        taken = [d for d in taken if d.exists()]
        if taken:
            print(f"error: --keep: {taken[0]} exists; choose an empty folder (nothing is overwritten)",
                  file=sys.stderr)
            return 2
    common = {"episodes": args.episodes, "eval_every": args.eval_every, "eval_episodes": args.eval_episodes}
    jobs = [(lr, s, common, args.demos, None if args.keep is None or lr == SB3 else args.keep / f"{lr}-seed{s}")
            for lr in learners for s in range(args.seeds)]
    if args.workers == 1:
        curves = [_train_seed(*job) for job in jobs]
    else:  # one process per (learner, seed), one torch thread each; the curves in the order of the jobs
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            curves = list(pool.map(_train_seed, *zip(*jobs, strict=True)))
    return _report(args, curves)


def _report(args: argparse.Namespace, curves: list) -> int:
    from hysteroguide.experiments.learning import summarise

    summary = summarise(curves)
    print(f"{'learner':8s} {'seeds':>5s} {'first 5/5 (median)':>19s} {'reached':>8s} {'final IQM':>9s} "
          f"{'stable':>6s} {'wall (median)':>13s}")
    for learner, s in summary.items():
        med = "-" if s["first_perfect_median"] is None else f"{s['first_perfect_median']:.0f}"
        fin = "-" if s["final_eval_iqm"] is None else f"{100 * s['final_eval_iqm']:.0f} %"
        print(f"{learner:8s} {s['n_seeds']:5d} {med:>19s} {s['first_perfect_reached']:>4d}/{s['n_seeds']:<3d} "
              f"{fin:>9s} {s['stable_seeds']:>3d}/{s['n_seeds']:<2d} {s['wall_s_median']:12.0f}s")
    data = {"episodes": args.episodes, "eval_every": args.eval_every, "eval_episodes": args.eval_episodes,
            "seeds": args.seeds, "curves": [c.to_dict() for c in curves], "summary": summary,
            "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
            "command": "python benchmarks/learning.py " + " ".join(sys.argv[1:])}
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, data)
    if args.plot:
        from hysteroguide.experiments.plots import learning_curves

        learning_curves(summary, data["curves"], args.plot)
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=40)
    ap.add_argument("--eval-every", type=int, default=5)
    ap.add_argument("--eval-episodes", type=int, default=5)
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--presets", default=None, help="seeds mode: learners, e.g. fast,paper,sb3")
    ap.add_argument("--seeds", type=int, default=3, help="seeds mode: seeds 0 … N-1 per learner")
    ap.add_argument("--plot", type=Path, default=None, help="seeds mode: the learning-curve figure")
    ap.add_argument("--workers", type=int, default=1, help="seeds mode: runs side by side, one process each")
    ap.add_argument("--keep", type=Path, default=None, help="seeds mode: keep our presets' run folders here "
                    "(LEARNER-seedS each; default: temporary)")
    ap.add_argument("--runs", nargs="+", default=None, help="seeds mode: summarise these finished (or "
                    "unfinished) run folders instead of training, each [LABEL=]DIR; learner = LABEL or the preset")
    ap.add_argument("--curves", nargs="+", type=Path, default=None, help="seeds mode: also summarise the curves "
                    "of earlier --json files (their run folders may be gone), beside --runs")
    ap.add_argument("--demos", type=Path)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    if args.episodes < 1 or args.eval_every < 1 or args.eval_episodes < 1:
        print("error: --episodes, --eval-every and --eval-episodes must be >= 1", file=sys.stderr)
        return 2
    if args.presets is not None or args.runs or args.curves:
        return seeds_mode(args)
    names = [v for v in args.variants.split(",") if v]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown or args.episodes < 1 or args.eval_every < 1 or args.eval_episodes < 1:
        print(f"error: unknown variant(s) {unknown}; allowed: {', '.join(VARIANTS)}" if unknown
              else "error: --episodes, --eval-every and --eval-episodes must be >= 1", file=sys.stderr)
        return 2
    torch.set_num_threads(1)
    demos = load_demos(args.demos or default_demos()).transitions()
    rows = []
    for name in names:
        cfg = FAST.replace(**{"schedule.episodes": args.episodes, "schedule.eval_every": args.eval_every,
                              "schedule.stop_after_perfect_evals": 0,
                              "schedule.eval_episodes": args.eval_episodes, **VARIANTS[name]})
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            Trainer(cfg, Path(tmp) / "run", CervicalPassageEnv(), demos=demos, eval_env=CervicalPassageEnv(),
                    tensorboard=False).run()
            wall = time.perf_counter() - t0
            metrics = read_metrics(Path(tmp) / "run")
        evals = [r for r in metrics if "eval/success_rate" in r]
        first = next((r for r in evals if r["eval/success_rate"] >= 1.0), None)
        eval_time = sum(r.get("time/eval_s", 0.0) for r in metrics if first is None or r["episode"] <= first["episode"])
        row = {"variant": name, "episodes": args.episodes,
               "episodes_to_all_success": first["episode"] if first else None,
               "wall_s_to_all_success": (first["time/elapsed_s"] - eval_time) if first else None,
               "final_eval_success": evals[-1]["eval/success_rate"] if evals else None,
               "final_eval_max_force_N": evals[-1]["eval/max_force_N"] if evals else None,
               "final_eval_time_s": evals[-1]["eval/time_s"] if evals else None,
               "train_successes": sum(r.get("rollout/success", 0) for r in metrics), "wall_s": wall}
        rows.append(row)
        print(f"{name:28s} to-100%: {row['episodes_to_all_success']!s:>5s} ep "
              f"{(row['wall_s_to_all_success'] or float('nan')):7.0f} s | final eval "
              f"{100 * (row['final_eval_success'] or 0):3.0f} %  Fmax {row['final_eval_max_force_N'] or 0:.2f} N  "
              f"t {row['final_eval_time_s'] or 0:.2f} s | train successes {row['train_successes']:.0f}/"
              f"{args.episodes} | {wall:.0f} s", flush=True)
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"eval_every": args.eval_every, "eval_episodes": args.eval_episodes, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
