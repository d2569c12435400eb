"""Learning curves over seeds (issue 13): one of our presets, or the Stable-Baselines3 peer, trained from the same
expert demonstrations on the same env, its deterministic policy evaluated every ``eval_every`` training episodes
on the same fixed starts (``EVAL_SEED_BASE + i``, as :class:`~hysteroguide.agents.Trainer` evaluates).

Per seed (:class:`SeedCurve`): the evaluation curve, every training episode's success, the episodes to the first
perfect evaluation and the wall time (evaluation time apart). Over seeds (:func:`summarise`): at each evaluation
the mean success with a bootstrap 95 % band and the interquartile mean (Agarwal et al. 2021, rliable), the median
episodes to the first perfect evaluation (seeds that never got there are counted, not imputed), and the
20-episode windows of training success (the fast preset's stability goal: ≥ 95 % in every window from episode
20 on).

**The peer** (:func:`run_sb3`): ``stable_baselines3.SAC`` with ``MlpPolicy`` at our fast preset's sizes and
schedule — two hidden layers of 128 (ReLU), batch 256, learning rate 3e-4, γ 0.99, τ 0.005, learned entropy
coefficient (target −dim A, as ours), 4 gradient steps per env step — with the demonstrations put into its replay
buffer (time-limit truncations marked as SB3 wants them, so it bootstraps through them) and the same number of
pretraining updates on them before its first env step (``model.train``). What stays different, because SB3
offers no option for it: no LayerNorm in its critics, no fixed demo share in a batch (demos are sampled with
the agent's own transitions uniformly), and its env resets are seeded once (at ``seed``) rather than per episode.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from .stats import iqm, seed_stats

SB3 = "sb3"
WINDOW = 20  # training-success window of the stability goal (issue 13: every 20-episode window from 20 on)


@dataclass
class SeedCurve:
    """One learner's run on one seed."""

    learner: str  # a preset name, or "sb3"
    seed: int
    eval_at: list[int] = field(default_factory=list)  # training episodes after which the policy was evaluated
    eval_success: list[float] = field(default_factory=list)  # the evaluation's success rate there
    train_success: list[bool] = field(default_factory=list)  # every training episode, in order
    wall_s: float = 0.0  # the whole run, evaluation included
    eval_s: float = 0.0  # of which evaluation

    @property
    def first_perfect(self) -> int | None:
        """The first training episode after which every evaluation start succeeded (None: never)."""
        return next((e for e, s in zip(self.eval_at, self.eval_success, strict=True) if s >= 1.0), None)

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "first_perfect": self.first_perfect,
                "windows": window_success(self.train_success)}


def curves_from_json(path: str | Path) -> list[SeedCurve]:
    """The curves of an earlier ``benchmarks/learning.py --json FILE`` (whose run folders may be gone), to be
    summarised again beside new runs."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
        names = {f.name for f in fields(SeedCurve)}
        return [SeedCurve(**{k: v for k, v in c.items() if k in names}) for c in data["curves"]]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(f"{path}: not a learning-curves JSON ({exc})") from None


def window_success(train_success: Sequence[bool], window: int = WINDOW) -> list[float]:
    """Success rate of each complete ``window``-episode window, the k-th covering episodes k+1 … k+window."""
    x = np.asarray(train_success, dtype=float)
    if len(x) < window:
        return []
    c = np.concatenate([[0.0], np.cumsum(x)])
    return list((c[window:] - c[:-window]) / window)


def summarise(curves: Sequence[SeedCurve], seed: int = 0) -> dict[str, Any]:
    """Per learner, over its seeds: the band at each evaluation point that every seed reached, episodes to the
    first perfect evaluation, the stability windows and the wall time."""
    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    for learner in dict.fromkeys(c.learner for c in curves):
        mine = [c for c in curves if c.learner == learner]
        points = sorted(set.intersection(*(set(c.eval_at) for c in mine)))
        band = []
        for e in points:
            x = np.array([c.eval_success[c.eval_at.index(e)] for c in mine])
            band.append({"episode": e, **seed_stats(x, rng)})
        firsts = [c.first_perfect for c in mine]
        reached = [f for f in firsts if f is not None]
        windows = [window_success(c.train_success) for c in mine]
        stable = [bool(w[WINDOW - 1:]) and min(w[WINDOW - 1:]) >= 0.95 for w in windows]  # windows from ep. 20
        out[learner] = {
            "n_seeds": len(mine),
            "band": band,
            "first_perfect": firsts,
            "first_perfect_median": float(np.median(reached)) if len(reached) == len(mine) else None,
            "first_perfect_reached": len(reached),
            "final_eval_iqm": iqm(np.array([c.eval_success[-1] for c in mine])) if all(c.eval_success for c in mine)
            else None,
            "min_window_from_20": [min(w[WINDOW - 1:]) if w[WINDOW - 1:] else None for w in windows],
            "stable_seeds": int(sum(stable)),
            "wall_s_median": float(np.median([c.wall_s for c in mine])),
            "train_wall_s_median": float(np.median([c.wall_s - c.eval_s for c in mine])),
        }
    return out


# --- the learners -------------------------------------------------------------------------------------------------
def run_preset(preset: str, seed: int, *, episodes: int, eval_every: int, eval_episodes: int, demos: Any,
               env_factory: Callable[[], Any], run_dir: str | Path, overrides: dict[str, Any] | None = None
               ) -> SeedCurve:
    """Our preset ``preset`` (its stopping rule off), seed ``seed``, in ``run_dir`` (an ordinary run folder)."""
    from ..agents import PRESETS, Trainer

    cfg = PRESETS[preset].replace(**{"schedule.episodes": episodes, "schedule.eval_every": eval_every,
                                     "schedule.eval_episodes": eval_episodes, "schedule.stop_after_perfect_evals": 0,
                                     "schedule.seed": seed, **(overrides or {})})
    t0 = time.perf_counter()
    Trainer(cfg, Path(run_dir), env_factory(), demos=demos, eval_env=env_factory(), tensorboard=False).run()
    curve = curve_from_run(run_dir, learner=preset)
    curve.wall_s = time.perf_counter() - t0
    return curve


def curve_from_run(run_dir: str | Path, learner: str | None = None) -> SeedCurve:
    """The :class:`SeedCurve` of an ordinary run folder (``hysteroguide train --out DIR``, finished or not): every
    training episode's success and every evaluation in its ``metrics.jsonl``, the learner (default: the run's
    preset) and seed from its ``config.toml``, the wall time from its last ``time/elapsed_s``. Runs of several seeds
    trained side by side (one process each) are summarised this way."""
    from ..agents import read_metrics
    from ..agents.config import ConfigError, config_from_toml

    run_dir = Path(run_dir)
    try:
        cfg = config_from_toml(run_dir / "config.toml")
    except ConfigError as exc:
        raise ValueError(f"{run_dir}: not a training run folder ({exc})") from None
    curve = SeedCurve(learner or cfg.preset, cfg.schedule.seed)
    for r in read_metrics(run_dir):
        if "rollout/success" in r:
            curve.train_success.append(bool(r["rollout/success"]))
        if "eval/success_rate" in r:
            curve.eval_at.append(int(r["episode"]))
            curve.eval_success.append(float(r["eval/success_rate"]))
            curve.eval_s += float(r.get("time/eval_s", 0.0))
        if "time/elapsed_s" in r:  # the time since the start, earlier evaluations included, this row's not
            curve.wall_s = float(r["time/elapsed_s"]) + float(r.get("time/eval_s", 0.0))
    return curve


def sb3_model(env: Any, seed: int, *, hidden: Sequence[int] = (128, 128), utd: int = 4, batch_size: int = 256,
              learning_rate: float = 3e-4, buffer_size: int = 1_000_000):
    """The peer's ``stable_baselines3.SAC`` on ``env`` (see the module docstring)."""
    from stable_baselines3 import SAC as SB3SAC
    from stable_baselines3.common.logger import configure

    model = SB3SAC("MlpPolicy", env, policy_kwargs={"net_arch": list(hidden)}, learning_rate=learning_rate,
                   buffer_size=buffer_size, learning_starts=0, batch_size=batch_size, tau=0.005, gamma=0.99,
                   train_freq=1, gradient_steps=utd, ent_coef="auto", seed=seed, device="cpu", verbose=0)
    model.set_logger(configure(None, []))  # no stdout or files: the curve is what is recorded
    return model


def add_demos(model: Any, demos: Any) -> int:
    """Put the demonstration transitions into the SB3 model's replay buffer; returns how many. A truncated
    (time-limit) step is ``done`` with ``TimeLimit.truncated``, so SB3 bootstraps through it; a terminal one is
    not bootstrapped."""
    rb = model.replay_buffer
    for i in range(len(demos)):
        term, trunc = bool(demos.terminations[i]), bool(demos.truncations[i])
        rb.add(demos.observations[i][None], demos.next_observations[i][None], demos.actions[i][None],
               np.array([demos.rewards[i]], dtype=np.float32), np.array([term or trunc]),
               [{"TimeLimit.truncated": trunc and not term}])
    return len(demos)


def run_sb3(seed: int, *, episodes: int, eval_every: int, eval_episodes: int, demos: Any,
            env_factory: Callable[[], Any], pretrain_updates: int = 1000, **model_kwargs: Any) -> SeedCurve:
    """The Stable-Baselines3 peer, seed ``seed``: demos into its buffer, ``pretrain_updates`` updates on them,
    then ``episodes`` training episodes with an evaluation every ``eval_every``."""
    from stable_baselines3.common.callbacks import BaseCallback

    from ..agents.trainer import EVAL_SEED_BASE
    from ..envs.rollout import run_episode

    t0 = time.perf_counter()
    model = sb3_model(env_factory(), seed, **model_kwargs)
    add_demos(model, demos)
    if pretrain_updates:
        model.train(gradient_steps=pretrain_updates, batch_size=model.batch_size)
    eval_env = env_factory()
    curve = SeedCurve(SB3, seed)

    class _Episodes(BaseCallback):
        def _on_step(self) -> bool:
            for done, info in zip(self.locals["dones"], self.locals["infos"], strict=True):
                if not done:
                    continue
                curve.train_success.append(info.get("outcome") == "success")
                n = len(curve.train_success)
                if n % eval_every == 0:
                    te = time.perf_counter()
                    outs = [run_episode(eval_env, lambda o: model.predict(o, deterministic=True)[0],
                                        EVAL_SEED_BASE + i) for i in range(eval_episodes)]
                    curve.eval_s += time.perf_counter() - te
                    curve.eval_at.append(n)
                    curve.eval_success.append(float(np.mean([o.success for o in outs])))
                if n >= episodes:
                    return False
            return True

    model.learn(total_timesteps=10**9, callback=_Episodes(), reset_num_timesteps=False)
    curve.wall_s = time.perf_counter() - t0
    return curve


__all__ = ["SB3", "SeedCurve", "add_demos", "curve_from_run", "run_preset", "run_sb3", "sb3_model", "summarise",
           "window_success"]
