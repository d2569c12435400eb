"""Does a trained agent's critic overestimate? Its Q against the discounted return that followed (issue 14).

    python benchmarks/critic_bias.py --policy RUN/policy.pt [--policy ...] [--split validation] [--anatomies 8]
                                     [--gamma 0.99] [--json FILE]

For each policy, one deterministic episode on each of the first ``--anatomies`` anatomies of a built bank split
(reset seed ``evaluation.bank.anatomy_seed(0, index)``, as ``evaluate --anatomies`` seeds them); with ``--split
own``, ``--anatomies`` episodes on the policy's own env (its anatomy, any randomised starts), seeded as the
trainer's evaluations (``EVAL_SEED_BASE + i``). At every step t
it takes the critic's Q(s_t, a_t) (the minimum over its members, as its targets do) of the action taken, and the
discounted return that actually followed, G_t = sum_k gamma^k r_(t+k). The bias is Q - G, averaged over the
episode's steps. A soft critic also counts the entropy bonus, which the deterministic episode does not collect:
at the temperatures of these runs (alpha ~0.1-0.2) that is a few units, against returns of hundreds.

An episode cut by the time limit has no return after its last step. For an agent stalled there (about -0.9 a
step) the rest would be negative, so G is then an upper bound of the true return and the bias is understated.
The policy file must hold its critic (format 2, ``hysteroguide train``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch


def episode_bias(pol, critic, env, seed: int, gamma: float) -> dict:
    """One deterministic episode: its outcome, length, Q and G at the start, and the mean of Q - G over it."""
    obs, _ = env.reset(seed=seed)
    observations, actions, rewards = [], [], []
    while True:
        action = pol(obs)
        observations.append(obs)
        actions.append(action)
        obs, reward, term, trunc, info = env.step(action)
        rewards.append(reward)
        if term or trunc:
            break
    g, returns = 0.0, np.empty(len(rewards))
    for t in range(len(rewards) - 1, -1, -1):
        g = rewards[t] + gamma * g
        returns[t] = g
    q = critic.q_values(np.asarray(observations), np.asarray(actions)).min(0)
    return {"outcome": info["outcome"], "steps": len(rewards), "q_start": float(q[0]), "g_start": float(returns[0]),
            "q_mean": float(q.mean()), "g_mean": float(returns.mean()), "bias_mean": float((q - returns).mean())}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", action="append", required=True, help="a policy.pt with its critic (repeatable)")
    ap.add_argument("--split", default="validation", help="train, validation or test; own: the policy's own env")
    ap.add_argument("--anatomies", type=int, default=8, help="the first N anatomies of the split (own: N episodes)")
    ap.add_argument("--gamma", type=float, default=0.99, help="the discount of the returns (the runs': 0.99)")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    from hysteroguide.agents.policy import PolicyError, load_critic, load_policy
    from hysteroguide.agents.trainer import EVAL_SEED_BASE
    from hysteroguide.anatomy import AnatomyError
    from hysteroguide.anatomy.bank import read_split
    from hysteroguide.envs.settings import env_from_settings
    from hysteroguide.evaluation.bank import anatomy_seed, entry_env

    torch.set_num_threads(1)
    if args.split not in ("train", "validation", "test", "own"):
        print(f"error: --split {args.split!r}: choose one of train, validation, test, own", file=sys.stderr)
        return 2
    if not 0.0 < args.gamma < 1.0:
        print(f"error: --gamma {args.gamma} must be in (0, 1)", file=sys.stderr)
        return 2
    try:
        entries = None if args.split == "own" else read_split(args.split).entries
        loaded = [(p, load_policy(p), load_critic(p)) for p in args.policy]
    except (PolicyError, AnatomyError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if entries is not None and not 1 <= args.anatomies <= len(entries):
        print(f"error: --anatomies {args.anatomies}: the {args.split} split has {len(entries)}", file=sys.stderr)
        return 2
    if not 1 <= args.anatomies <= 10_000:
        print(f"error: --anatomies {args.anatomies} must be in [1, 10000]", file=sys.stderr)
        return 2
    results = []
    for path, pol, critic in loaded:
        print(f"\n{path}")
        print(f"{'anatomy':>7} {'stratum':>7} {'outcome':>11} {'steps':>5} {'Q(s0)':>7} {'G(s0)':>7} "
              f"{'mean Q':>7} {'mean G':>7} {'mean Q-G':>8}")
        rows = []
        for i in range(args.anatomies):
            if entries is None:  # the policy's own env, a start per episode
                env, head = env_from_settings(pol.env_settings), {"anatomy": i, "stratum": "own"}
                seed = EVAL_SEED_BASE + i
            else:
                entry = entries[i]
                env, head = entry_env(pol.env_settings, entry), {"anatomy": entry.index,
                                                                 "stratum": entry.difficulty.stratum}
                seed = anatomy_seed(0, entry.index)
            row = {**head, **episode_bias(pol, critic, env, seed, args.gamma)}
            env.close()
            rows.append(row)
            print(f"{row['anatomy']:7d} {row['stratum']:>7} {row['outcome']:>11} {row['steps']:5d} "
                  f"{row['q_start']:7.1f} {row['g_start']:7.1f} {row['q_mean']:7.1f} {row['g_mean']:7.1f} "
                  f"{row['bias_mean']:8.1f}")
        groups = {"success": [r for r in rows if r["outcome"] == "success"],
                  "failure": [r for r in rows if r["outcome"] != "success"]}
        summary = {k: {"episodes": len(v), "bias_mean": float(np.mean([r["bias_mean"] for r in v])) if v else None}
                   for k, v in groups.items()}
        print("mean Q - G: " + "; ".join(f"{k} {s['bias_mean']:.1f} over {s['episodes']}" if s["episodes"]
                                         else f"{k}: none" for k, s in summary.items()))
        results.append({"policy": str(path), "rows": rows, "summary": summary})
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"split": args.split, "gamma": args.gamma, "policies": results})
    return 0


if __name__ == "__main__":
    sys.exit(main())
