"""Where a policy stalls on a test anatomy of the bank, and what its own critic thinks of staying (issue 14).

    python benchmarks/bank_stall.py --policy RUN/policy.pt --anatomy 24 [--at 300] [--seed 1024]

Runs the policy's deterministic actions on one anatomy of the built test split (reset seed ``--seed``, default
1000 + the anatomy's index), prints the tip, target, force and action every 60 steps and, at step ``--at``, the
critic's Q (the minimum of its members) of the policy's action, of a few named actions and of 2000 uniform random
actions; then acts greedily on that critic (the best of 500 random actions each step) for up to 120 steps and
prints how that ends. The policy file must hold its critic (format 2, ``hysteroguide train``).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import torch


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", required=True)
    ap.add_argument("--anatomy", type=int, required=True, help="index in the test split")
    ap.add_argument("--at", type=int, default=300, help="the step at which the critic is asked")
    ap.add_argument("--seed", type=int, default=None)
    args = ap.parse_args()
    from hysteroguide.agents.policy import PolicyError, load_critic, load_policy
    from hysteroguide.anatomy import AnatomyError
    from hysteroguide.anatomy.bank import read_split
    from hysteroguide.evaluation.bank import entry_env

    torch.set_num_threads(1)
    try:
        pol, critic = load_policy(args.policy), load_critic(args.policy)
        entries = read_split("test").entries
    except (PolicyError, AnatomyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not 0 <= args.anatomy < len(entries):
        print(f"error: --anatomy {args.anatomy}: the test split has anatomies 0-{len(entries) - 1}", file=sys.stderr)
        return 2
    entry = entries[args.anatomy]
    env = entry_env(pol.env_settings, entry)
    obs, _ = env.reset(seed=1000 + args.anatomy if args.seed is None else args.seed)
    print(f"anatomy {args.anatomy}: {entry.difficulty.stratum}, angle {entry.params.flexion_angle_deg:.1f} deg; "
          f"checkpoints (mm) {np.round(env.unwrapped.anatomy.checkpoints * 1e3, 1).tolist()}")
    info: dict = {}
    for t in range(args.at):
        a = pol(obs)
        if t % 60 == 0:
            print(f"step {t:3d}  tip {np.round(obs[:3] * 10, 1)} mm  target {np.round(obs[6:9] * 10, 1)} mm  "
                  f"|F| {np.linalg.norm(obs[9:12]):.2f} N  action {np.round(a, 2)}")
        obs, _, term, trunc, info = env.step(a)
        if term or trunc:
            print(f"ended before step {args.at}: {info['outcome']}")
            return 0

    def q(actions: np.ndarray) -> np.ndarray:
        return critic.q_values(np.repeat(obs[None], len(actions), 0), actions).min(0)

    named = {"the policy's": pol(obs), "zero": np.zeros(5), "+x (advance)": np.eye(5)[0], "+z": np.eye(5)[2],
             "pitch up": np.eye(5)[3], "pitch down": -np.eye(5)[3],
             "toward the target": np.r_[obs[6:9] / (np.linalg.norm(obs[6:9]) + 1e-9), 0, 0]}
    print(f"at step {args.at}, checkpoint {info['checkpoint_index']} reached; the critic's Q of:")
    for name, a in named.items():
        print(f"  {name:18s} {np.round(a, 2)}  {q(a[None])[0]:7.1f}")
    rng = np.random.default_rng(0)
    rand = rng.uniform(-1, 1, size=(2000, 5))
    qr = q(rand)
    print(f"  2000 random actions: median {np.median(qr):.1f}, best {qr.max():.1f} at {np.round(rand[qr.argmax()], 2)}")
    total, steps = 0.0, 0
    while steps < 120:
        cand = rng.uniform(-1, 1, size=(500, 5))
        obs, r, term, trunc, info = env.step(cand[q(cand).argmax()].astype(np.float32))
        total, steps = total + r, steps + 1
        if term or trunc:
            break
    print(f"greedy on the critic for {steps} steps: {info['outcome']}, checkpoint {info['checkpoint_index']}, "
          f"return {total:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
