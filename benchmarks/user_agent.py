"""Train the ``fast-user`` preset (the endoscope image, pose and force; issue 15) for a wall-clock budget and print
its success rate and wall time.

The demonstrations are a subset of the synthetic cohort (``--experts`` x ``--trials``, seed 0, default anatomy;
the whole cohort takes ~25 min to generate on this machine), generated once into the cache and replayed through
the camera (cached too). Training stops at ``--episodes`` or when ``--budget-s`` (pretraining included) is spent;
then the deterministic policy runs on ``--eval-episodes`` fixed starts.

    python benchmarks/user_agent.py --budget-s 660 --json benchmarks/user-agent-results.json
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import torch


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=100, help="at most this many training episodes")
    ap.add_argument("--budget-s", type=float, default=660.0, help="wall-clock budget of training (s)")
    ap.add_argument("--experts", type=int, default=2, help="experts of the cohort used as demos (in cohort order)")
    ap.add_argument("--trials", type=int, default=1, help="trials per expert")
    ap.add_argument("--eval-episodes", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    torch.set_num_threads(1)

    from hysteroguide._io import cache_dir
    from hysteroguide.agents import PRESETS, Trainer, read_metrics
    from hysteroguide.datasets import DEFAULT_DATASET_ID, cached_demo_images, dataset_dir, load_demos
    from hysteroguide.envs import EnvConfig
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.rollout import run_episode
    from hysteroguide.experts.generate import generate_demos

    cfg = PRESETS["fast-user"].replace(**{"schedule.episodes": args.episodes, "schedule.seed": args.seed,
                                          "schedule.eval_every": 0})
    t0 = time.perf_counter()
    root = cache_dir() / "demos" / f"bench-user-agent-{args.experts}x{args.trials}"
    if not dataset_dir(root, DEFAULT_DATASET_ID).is_dir():
        generate_demos(root, n_experts=args.experts, n_trials=args.trials, seed=0, workers=1)
    demos = load_demos(root)
    images = cached_demo_images(demos, image_px=cfg.sac.image_px)
    demos_s = time.perf_counter() - t0
    print(f"demos: {len(demos)} episodes, {len(images)} transitions, {images.images.nbytes / 1e6:.1f} MB of images "
          f"({images.images.nbytes / len(images) * 1000 / 1e6:.1f} MB per 1000 transitions); {demos_s:.0f} s")

    env = CervicalPassageEnv(config=EnvConfig(camera_observation_px=cfg.sac.image_px), observation_mode="user")
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(cfg, Path(tmp) / "run", env, demos=images, tensorboard=False,
                          should_stop=lambda: time.perf_counter() - start > args.budget_s,
                          on_episode=lambda r: print(f"episode {r['episode']:3d}  return {r['rollout/return']:8.1f}  "
                                                     f"{r['rollout/outcome']:12s} {r['rollout/length']:4d} steps  "
                                                     f"{r['time/elapsed_s']:6.0f} s", flush=True))
        result = trainer.run()
        rows = read_metrics(Path(tmp) / "run")
    train_s = time.perf_counter() - start
    successes = [r["rollout/success"] for r in rows if "rollout/success" in r]
    te = time.perf_counter()
    outs = [run_episode(env, lambda o: trainer.agent.act(o, deterministic=True), 2**30 + i)
            for i in range(args.eval_episodes)]
    eval_s = time.perf_counter() - te
    report = {
        "preset": "fast-user", "seed": args.seed, "demo_episodes": len(demos), "demo_transitions": len(images),
        "image_mb_per_1000_transitions": images.images.nbytes / max(len(images), 1) * 1000 / 1e6,
        "episodes": result.episodes, "env_steps": result.env_steps, "updates": result.updates,
        "training_successes": int(sum(successes)), "training_success_rate": float(np.mean(successes or [0.0])),
        "eval_success_rate": float(np.mean([o.success for o in outs])),
        "eval_outcomes": [o.trajectory.outcome for o in outs],
        "demos_s": demos_s, "train_wall_s": train_s, "eval_wall_s": eval_s,
    }
    print(json.dumps(report, indent=1))
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
