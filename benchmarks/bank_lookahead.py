"""Does the bank agent fail because its observation does not tell one anatomy from another? (issue 14)

The paper's state holds the tip, the axis, the force and the vector to the *next* checkpoint only. Over many
anatomies the same state can lie in a straight canal or just before a sharp bend into the cavity, so the critic
learns an average over anatomies, and the fast preset's critic values grow while the success falls (measured
2026-12-24, README). This experiment appends one more vector to the state, the checkpoint after the next minus
the tip (cm, world frame; zero once fewer than two are left): how a clinician knows where the canal turns. It is
an experiment, not a feature: the env is wrapped here, the policy file records the paper env's settings only, so
the evaluation below runs here too.

    python benchmarks/bank_lookahead.py --demos experts-train/ --out RUN --json FILE [--episodes 100]
        [--option schedule.updates_per_round=1 ...]

Trains the fast preset over the bank's train split (demonstrations: a bank cohort, ``demos generate --split
train``, their states extended the same way from the stored states: the next checkpoint is tip + target, so the
one after it is known), keeps the policy that scored best over the validation split (10 starts), then evaluates
it on the 50 test anatomies with the starts ``hysteroguide evaluate --anatomies test --episodes-per-anatomy 1``
uses, and prints the success per stratum. Needs the three splits built (``hysteroguide anatomy bank``).
"""

from __future__ import annotations

import argparse
import sys
import time
import tomllib
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

CM = 1e-2


class NextCheckpointAfter(gym.ObservationWrapper):
    """The paper state plus (checkpoint i+1) - tip in cm, i the next checkpoint's index; zeros past the last."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        base = env.observation_space
        lim = np.full(3, 30.0, dtype=np.float32)
        self.observation_space = gym.spaces.Box(np.concatenate([base.low, -lim]), np.concatenate([base.high, lim]),
                                                dtype=np.float32)

    def observation(self, obs: np.ndarray) -> np.ndarray:
        u = self.env.unwrapped
        i, cps = u._checkpoint_index, u.anatomy.checkpoints
        tip = u.sim.scope_pose().tip_position
        after = (cps[i + 1] - tip) / CM if i + 1 < len(cps) else np.zeros(3)
        return np.concatenate([obs, np.clip(after, -30.0, 30.0)]).astype(np.float32)


def extend_states(obs: np.ndarray, checkpoints_m: np.ndarray) -> np.ndarray:
    """The same extension of stored paper states: the next checkpoint is tip + target (nearest of the anatomy's
    checkpoints; none once the target is zero)."""
    tip, target = obs[:, 0:3].astype(np.float64), obs[:, 6:9].astype(np.float64)
    cps = checkpoints_m / CM
    nxt = tip + target
    i = np.argmin(np.linalg.norm(nxt[:, None, :] - cps[None], axis=2), axis=1)
    done = np.all(target == 0.0, axis=1)
    has_after = (i + 1 < len(cps)) & ~done
    after = np.where(has_after[:, None], cps[np.minimum(i + 1, len(cps) - 1)] - tip, 0.0)
    return np.concatenate([obs, np.clip(after, -30.0, 30.0)], axis=1).astype(np.float32)


def bank_demos(root: Path):
    """The bank cohort's transitions (``experts.bank_cohort_transitions``), each dataset's states extended with
    its own anatomy's checkpoints."""
    from hysteroguide.anatomy import build_anatomy
    from hysteroguide.anatomy.params import AnatomyParams
    from hysteroguide.experts.bank_cohort import bank_cohort_transitions

    def extend(states: np.ndarray, demos) -> np.ndarray:
        params = AnatomyParams.from_dict(demos.trajectories()[0].metadata["anatomy"])
        return extend_states(states, build_anatomy(params).checkpoints)

    return bank_cohort_transitions(root, extend)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--demos", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--option", action="append", default=[], help="a training setting, e.g. "
                    "schedule.updates_per_round=1 (repeatable)")
    ap.add_argument("--pretrain", type=int, default=None, help="pretraining updates (default: the preset's)")
    ap.add_argument("--evaluate-only", action="store_true", help="no training: evaluate the best policy of the "
                    "run in --out so far (its checkpoint's; for a run that was stopped early)")
    args = ap.parse_args()
    from hysteroguide._io import write_json
    from hysteroguide.agents import PRESETS
    from hysteroguide.agents.config import ConfigError
    from hysteroguide.agents.policy import load_policy
    from hysteroguide.agents.trainer import Trainer, TrainingError, read_metrics
    from hysteroguide.anatomy import AnatomyError
    from hysteroguide.anatomy.bank import read_split
    from hysteroguide.datasets import DatasetError
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.config import AnatomyRandomization
    from hysteroguide.evaluation.bank import anatomy_seed
    from hysteroguide.evaluation.run import evaluate_policy

    torch.set_num_threads(1)
    if args.out.exists() and not args.evaluate_only:
        print(f"error: --out {args.out} exists; choose a new folder (or --evaluate-only)", file=sys.stderr)
        return 2
    changes = {"schedule.seed": args.seed, "schedule.episodes": args.episodes, "schedule.eval_episodes": 10}
    try:
        for item in args.option:  # section.field=value, the value read as TOML (as `hysteroguide train --option`)
            key, sep, raw = item.partition("=")
            if not sep:
                raise ConfigError(f"--option {item!r} must look like section.field=value")
            changes[key.strip()] = tomllib.loads(f"v = {raw}")["v"]
        if args.pretrain is not None:
            changes["schedule.pretrain_updates"] = args.pretrain
        cfg = PRESETS["fast"].replace(**changes)
        split = {s: read_split(s) for s in ("train", "validation", "test")}
    except (ConfigError, tomllib.TOMLDecodeError, AnatomyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2

    def env_over(name):
        r = AnatomyRandomization.from_bank([e.params for e in split[name].entries], f"bank {name}")
        return NextCheckpointAfter(CervicalPassageEnv(r.choices[0], randomization=r))

    train_min = None
    try:
        if args.evaluate_only:
            policy, episodes = best_so_far(args.out)
        else:
            t0 = time.perf_counter()
            trainer = Trainer(cfg, args.out, env_over("train"), demos=bank_demos(args.demos),
                              eval_env=env_over("validation"))
    except (TrainingError, DatasetError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.evaluate_only:
        result = trainer.run()
        train_min = round((time.perf_counter() - t0) / 60, 1)
        policy, episodes = load_policy(result.policy_path), result.episodes
    rows = []
    for e in split["test"].entries:  # the starts of `hysteroguide evaluate --anatomies test` (evaluation/bank.py)
        env = NextCheckpointAfter(CervicalPassageEnv(e.params))
        o = evaluate_policy(policy, env, 1, seed=anatomy_seed(0, e.index)).outcomes[0]
        rows.append({"index": e.index, "stratum": e.difficulty.stratum, "flexion_angle_deg": e.params.flexion_angle_deg,
                     "outcome": o.outcome, "checkpoints_reached": int(o.trajectory.checkpoint_index[-1]),
                     "max_force_N": o.max_force_n})
        env.close()
    strata = {s: float(np.mean([r["outcome"] == "success" for r in rows if r["stratum"] == s]))
              for s in ("easy", "medium", "hard")}
    total = float(np.mean([r["outcome"] == "success" for r in rows]))
    metrics = read_metrics(args.out)
    evals = [[m["episode"], m["eval/success_rate"]] for m in metrics if "eval/success_rate" in m]
    kept = [m["eval/best_episode"] for m in metrics if "eval/best_episode" in m]
    out = {"what": "fast preset over the bank's train split with the checkpoint after the next in the state "
                   "(benchmarks/bank_lookahead.py); kept policy best over 10 validation starts; one start per test "
                   "anatomy", "command": "python benchmarks/bank_lookahead.py " + " ".join(sys.argv[1:]),
           "episodes": episodes, "training_min": train_min, "validation_evaluations": evals,
           "kept_policy_episode": kept[-1] if kept else None, "test_success_rate": total, "strata": strata,
           "per_anatomy": rows}
    write_json(args.json, out)
    per = ", ".join(f"{s} {100 * v:.0f} %" for s, v in strata.items())
    print(f"test success {100 * total:.0f} % ({per}); kept episode {out['kept_policy_episode']} of {episodes}")
    return 0


def best_so_far(run: Path):
    """The best-evaluated actor of a (stopped) run, from its last checkpoint, as a deterministic policy."""
    from hysteroguide.agents.config import config_from_dict
    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.agents.policy import TrainedPolicy
    from hysteroguide.agents.trainer import CHECKPOINT_FILE, load_checkpoint

    ck = load_checkpoint(run / CHECKPOINT_FILE)
    sac = config_from_dict(ck["config"]).sac
    weights = ck["best"]["policy"] if ck.get("best") else ck["agent"]["policy"]
    obs_dim = weights["trunk.0.weight"].shape[1]
    net = TanhGaussianPolicy(obs_dim, 5, sac.hidden_sizes, sac.log_std_min, sac.log_std_max)
    net.load_state_dict(weights)
    return TrainedPolicy(net, obs_dim, 5, {}, {}), int(ck["episode"])


if __name__ == "__main__":
    raise SystemExit(main())
