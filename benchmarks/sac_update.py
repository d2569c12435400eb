"""SAC gradient-update benchmark: our updates/s vs Stable-Baselines3 SAC, same networks, batch and threads.

    python benchmarks/sac_update.py [--json FILE] [--updates 2000] [--threads 1]
    python benchmarks/sac_update.py --user [--updates 50] [--json FILE]


Both learners get the cervical-passage spaces (12 observations, 5 actions), 2 hidden layers x 128 for the
actor and each critic, twin Q, a learned temperature, batch 256, Adam 3e-4, and a replay buffer pre-filled with
the same 20 000 random transitions; no environment runs. Each is timed over ``--updates`` updates after 200
warm-up updates, median of 3 repetitions, in one process with ``torch.set_num_threads(--threads)``. Rows:
``impl`` (ours: modern = the same algorithm as SB3; fast = the fast preset's LayerNorm critics; paper = V + Q
+ pi), ``updates_per_second``.

``--user``: the ``fast-user`` preset's update (the image encoder, DrQ's shift) on random 64 px RGB batches of 128
and 256, with the image read as it is (pool 1) or averaged over 2 x 2 and 4 x 4 blocks, beside the fast preset's
state update: rows ``impl``, ``ms_per_update``. The buffers hold the pooled images, so a batch is drawn pooled.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

from hysteroguide.agents import SAC, SACConfig, TransitionBuffer  # noqa: E402
from hysteroguide.agents.config import PRESETS  # noqa: E402

OBS_DIM, ACT_DIM, BATCH, N_DATA = 12, 5, 256, 20_000


def random_data(seed: int = 0) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    return (rng.normal(size=(N_DATA, OBS_DIM)).astype(np.float32),
            rng.uniform(-1, 1, size=(N_DATA, ACT_DIM)).astype(np.float32),
            rng.normal(size=N_DATA).astype(np.float32),
            rng.normal(size=(N_DATA, OBS_DIM)).astype(np.float32),
            (rng.uniform(size=N_DATA) < 0.01))


def time_ours(config: SACConfig, data, updates: int) -> float:
    agent = SAC(OBS_DIM, ACT_DIM, config, seed=0)
    buf = TransitionBuffer.from_arrays(*data)
    gen = torch.Generator().manual_seed(0)
    for _ in range(200):
        agent.update(buf.sample(BATCH, gen))
    t = time.perf_counter()
    for _ in range(updates):
        agent.update(buf.sample(BATCH, gen))
    return updates / (time.perf_counter() - t)


class _Spaces(gym.Env):
    observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS_DIM,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (ACT_DIM,), np.float32)

    def reset(self, *, seed=None, options=None):
        return np.zeros(OBS_DIM, np.float32), {}

    def step(self, action):
        return np.zeros(OBS_DIM, np.float32), 0.0, False, False, {}


def time_sb3(data, updates: int) -> float:
    from stable_baselines3 import SAC as SB3SAC

    model = SB3SAC("MlpPolicy", _Spaces(), batch_size=BATCH, learning_rate=3e-4, buffer_size=N_DATA,
                   policy_kwargs={"net_arch": [128, 128]}, device="cpu", seed=0, verbose=0)
    obs, act, rew, nxt, done = data
    for i in range(N_DATA):
        model.replay_buffer.add(obs[i:i + 1], nxt[i:i + 1], act[i:i + 1], rew[i:i + 1], done[i:i + 1], [{}])
    model._setup_learn(total_timesteps=1)  # the logger SB3's train() writes to
    model.train(gradient_steps=200, batch_size=BATCH)
    t = time.perf_counter()
    model.train(gradient_steps=updates, batch_size=BATCH)
    return updates / (time.perf_counter() - t)


def time_user(pool: int, batch: int, updates: int) -> float:
    """ms per update of the fast-user preset's SAC, the image pooled over ``pool`` x ``pool`` blocks."""
    from hysteroguide.agents.buffers import Batch
    from hysteroguide.agents.encoders import PixelObs

    px = PRESETS["fast-user"].sac.image_px
    shift = max(1, PRESETS["fast-user"].sac.image_shift_px * PRESETS["fast-user"].sac.image_pool // pool)
    cfg = PRESETS["fast-user"].replace(**{"sac.image_pool": pool, "sac.batch_size": batch,
                                          "sac.image_shift_px": shift}).sac
    agent = SAC(9, ACT_DIM, cfg, seed=0, image_shape=(px, px, 3))
    g = torch.Generator().manual_seed(0)
    side = px // pool

    def obs() -> PixelObs:
        return PixelObs(torch.randint(0, 256, (batch, side, side, 3), dtype=torch.uint8, generator=g),
                        torch.randn(batch, 9, generator=g))

    b = Batch(obs(), torch.rand(batch, ACT_DIM, generator=g) * 2 - 1, torch.randn(batch, generator=g), obs(),
              torch.zeros(batch))
    for _ in range(3):
        agent.update(b)
    t = time.perf_counter()
    for _ in range(updates):
        agent.update(b)
    return 1e3 * (time.perf_counter() - t) / updates


def main_user(args) -> int:
    rows = []
    state = SAC(OBS_DIM, ACT_DIM, PRESETS["fast"].sac, seed=0)
    buf = TransitionBuffer.from_arrays(*random_data())
    gen = torch.Generator().manual_seed(0)
    t = time.perf_counter()
    for _ in range(args.updates):
        state.update(buf.sample(BATCH, gen))
    rows.append({"impl": "fast preset, 12-number state, batch 256", "ms_per_update":
                 1e3 * (time.perf_counter() - t) / args.updates})
    for batch in (128, 256):
        for pool in (1, 2, 4):
            px = PRESETS["fast-user"].sac.image_px // pool
            rows.append({"impl": f"fast-user, {px} px (pool {pool}), batch {batch}", "pool": pool, "batch": batch,
                         "ms_per_update": time_user(pool, batch, args.updates)})
    print(f"{'impl':46s} {'ms/update':>10s}   ({args.threads} thread(s), torch {torch.__version__}, "
          f"{platform.machine()})")
    for r in rows:
        print(f"{r['impl']:46s} {r['ms_per_update']:10.1f}")
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"machine": platform.platform(), "cpu_count": os.cpu_count(), "threads": args.threads,
                               "updates": args.updates, "torch": torch.__version__, "rows": rows})
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path)
    ap.add_argument("--updates", type=int, default=2000)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--user", action="store_true", help="time the fast-user preset's image update instead")
    args = ap.parse_args()
    if args.updates < 1 or args.threads < 1 or args.repeats < 1:
        print("error: --updates, --threads and --repeats must be >= 1", file=sys.stderr)
        return 2
    torch.set_num_threads(args.threads)
    if args.user:
        return main_user(args)
    data = random_data()
    modern = SACConfig(variant="modern", n_critics=2, critic_subset=2, layer_norm=False, learn_alpha=True)
    impls = {"ours (modern)": lambda: time_ours(modern, data, args.updates),
             "ours (fast preset)": lambda: time_ours(PRESETS["fast"].sac, data, args.updates),
             "ours (paper)": lambda: time_ours(PRESETS["paper"].sac, data, args.updates)}
    try:
        import stable_baselines3  # noqa: F401

        impls["stable-baselines3"] = lambda: time_sb3(data, args.updates)
    except ImportError:
        print("stable-baselines3 is not installed: its row is skipped (pip install stable-baselines3)")
    times: dict[str, list[float]] = {k: [] for k in impls}
    for _ in range(args.repeats):  # interleaved, so machine noise hits every implementation alike
        for name, fn in impls.items():
            times[name].append(fn())
    rows = [{"impl": name, "updates_per_second": statistics.median(v), "runs": v} for name, v in times.items()]
    sb3 = next((r["updates_per_second"] for r in rows if r["impl"] == "stable-baselines3"), None)
    print(f"{'impl':22s} {'updates/s':>10s} {'vs SB3':>7s}   (batch {BATCH}, 2x128, {args.threads} thread(s), "
          f"torch {torch.__version__}, {platform.machine()})")
    for r in rows:
        ratio = f"{r['updates_per_second'] / sb3:6.2f}x" if sb3 else "   -"
        print(f"{r['impl']:22s} {r['updates_per_second']:10.0f} {ratio:>7s}")
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, {"machine": platform.platform(), "cpu_count": os.cpu_count(), "threads": args.threads,
                               "batch_size": BATCH, "hidden_sizes": [128, 128], "updates": args.updates,
                               "torch": torch.__version__, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
