"""Does an agent without the target vector stall? The fast preset on the paper state with the target vector (the
next checkpoint minus the tip, indices 6-8) zeroed, in the env and in the demonstrations (issue 15).

The user observation holds no checkpoint: the pose, the force and the endoscope image. This experiment takes the
image away too and keeps the paper state's pose and force, so it separates what the missing target costs from
what the image pathway costs. Default anatomy, randomised starts, the default cohort as demonstrations (their
target zeroed alike), the stopping rule off; the run folder is the trainer's (``metrics.jsonl``: the outcome and
checkpoints of every episode, the evaluations every 10 episodes on 5 fixed starts, the critic's mean Q).

    python benchmarks/no_target.py --out RUN [--episodes 30] [--seed 0] [--option sac.bc_weight=0.4 ...]
    python benchmarks/no_target.py --summarise RUN [RUN ...] [--json FILE]   # runs made before, one row each
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import sys
import time
import tomllib
from collections import Counter
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

TARGET = slice(6, 9)  # the paper state's target vector (envs/cervical_passage.py)


class NoTarget(gym.ObservationWrapper):
    """The paper state with its target vector zeroed."""

    def observation(self, obs: np.ndarray) -> np.ndarray:
        out = np.array(obs, dtype=np.float32)
        out[TARGET] = 0.0
        return out


def summary(run: Path) -> dict:
    """One run folder's outcomes, successes, evaluations and the critic's mean Q every 10 episodes."""
    from hysteroguide.agents import read_metrics

    rows = [r for r in read_metrics(run) if "rollout/outcome" in r]
    cfg = tomllib.loads((run / "config.toml").read_text())
    return {
        "run": run.name, "seed": cfg["schedule"]["seed"], "n_step": cfg["sac"].get("n_step", 1),
        "bc_weight": cfg["sac"].get("bc_weight", 0.0), "episodes": len(rows),
        "outcomes": dict(Counter(r["rollout/outcome"] for r in rows)),
        "successes": [r["episode"] for r in rows if r["rollout/success"]],
        "time_limits_by_checkpoints": {str(k): v for k, v in sorted(Counter(
            r["rollout/checkpoints"] for r in rows if r["rollout/outcome"] == "time_limit").items())},
        "evaluations": [{"episode": r["episode"], "success_rate": r["eval/success_rate"],
                         "max_force_N": r["eval/max_force_N"], "time_s": r["eval/time_s"]}
                        for r in rows if "eval/success_rate" in r],
        "mean_q": {str(r["episode"]): r["train/q"] for r in rows if r["episode"] % 10 == 0 and "train/q" in r},
    }


def summarise(runs: list[Path], out: Path | None) -> int:
    missing = [r for r in runs if not (r / "metrics.jsonl").is_file() or not (r / "config.toml").is_file()]
    if missing:
        print(f"error: --summarise {missing[0]} is not a run folder (no metrics.jsonl and config.toml)",
              file=sys.stderr)
        return 2
    table = [summary(r) for r in runs]
    print(f"{'run':<16} {'seed':>4} {'n':>3} {'episodes':>8} {'successes':>9}  evaluations (episode: rate)  mean Q")
    for t in table:
        ev = " ".join(f"{e['episode']}:{e['success_rate']:.1f}" for e in t["evaluations"])
        q = " ".join(f"{v:.0f}" for v in t["mean_q"].values())
        print(f"{t['run']:<16} {t['seed']:>4} {t['n_step']:>3} {t['episodes']:>8} {len(t['successes']):>9}  {ev}  {q}")
    if out is not None:
        from hysteroguide._io import write_text

        write_text(out, json.dumps({"experiment": "fast preset, paper state with the target vector zeroed (env and "
                                    "demos), default anatomy, randomised starts, stopping rule off",
                                    "machine": f"{platform.machine()}, {os.cpu_count()} cores", "runs": table},
                                   indent=1) + "\n")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path)
    ap.add_argument("--summarise", type=Path, nargs="+", help="run folders made before: print (and --json) a row each")
    ap.add_argument("--json", type=Path, help="with --summarise: write the rows here")
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--option", action="append", default=[], help="a training setting, e.g. sac.bc_weight=0.4 "
                    "(repeatable; the value read as TOML, as `hysteroguide train --option`)")
    args = ap.parse_args()
    if args.summarise:
        return summarise(args.summarise, args.json)
    if args.out is None:
        print("error: --out is required (or --summarise RUN ...)", file=sys.stderr)
        return 2
    if args.out.exists():
        print(f"error: --out {args.out} exists; choose a new folder", file=sys.stderr)
        return 2
    torch.set_num_threads(1)
    from hysteroguide.agents import PRESETS, Trainer, read_metrics
    from hysteroguide.anatomy import AnatomyParams
    from hysteroguide.datasets import load_demos
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.experts.generate import default_demos

    params = AnatomyParams()
    tr = load_demos(default_demos(params)).transitions()  # the cached cohort (made once if missing)
    obs, nxt = tr.observations.copy(), tr.next_observations.copy()
    obs[:, TARGET] = 0.0
    nxt[:, TARGET] = 0.0
    tr = dataclasses.replace(tr, observations=obs, next_observations=nxt)
    changes = {"schedule.episodes": args.episodes, "schedule.seed": args.seed, "schedule.stop_after_perfect_evals": 0}
    for item in args.option:
        key, sep, raw = item.partition("=")
        if not sep:
            print(f"error: --option {item!r} must look like section.field=value", file=sys.stderr)
            return 2
        changes[key.strip()] = tomllib.loads(f"v = {raw}")["v"]
    try:
        cfg = PRESETS["fast"].replace(**changes)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    t = time.perf_counter()
    Trainer(cfg, args.out, NoTarget(CervicalPassageEnv()), demos=tr, tensorboard=False).run()
    rows = [r for r in read_metrics(args.out) if "rollout/outcome" in r]
    outcomes = dict(Counter(r["rollout/outcome"] for r in rows))
    print(f"{len(rows)} episodes in {time.perf_counter() - t:.0f} s: {outcomes}")
    print("successes at episodes", [r["episode"] for r in rows if r["rollout/success"]])
    print("time limits by checkpoints reached",
          dict(Counter(r["rollout/checkpoints"] for r in rows if r["rollout/outcome"] == "time_limit")))
    print("evaluations (episode, success)", [(r["episode"], r["eval/success_rate"]) for r in rows
                                              if "eval/success_rate" in r])
    return 0


if __name__ == "__main__":
    sys.exit(main())
