"""Run a policy for N episodes, keep every Trajectory, and summarise them with the paper's metrics.

Episodes run one after another on the given env, or, with a ``mapper`` (Ray tasks, a process pool), each on an
env rebuilt from the env's settings in a worker; every episode starts with a reset seeded by
:func:`evaluation_seed`, so both ways give the same :class:`Evaluation`.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .._io import write_json
from ..envs.rollout import EpisodeOutcome, run_episode
from ..envs.settings import env_from_settings, env_settings
from ..experts.trials import Mapper
from ..metrics import AttemptMetrics, attempt_metrics, paper_summary


def evaluation_seed(seed: int, episode: int) -> int:
    """Reset seed of evaluation episode ``episode`` (a stream apart from the training seeds)."""
    return int(np.random.SeedSequence([seed, 0xE7A1, episode]).generate_state(1)[0])


@dataclass(frozen=True)
class Evaluation:
    outcomes: list[EpisodeOutcome]
    metrics: list[AttemptMetrics]
    seeds: list[int]

    @property
    def success_rate(self) -> float:
        return float(np.mean([o.success for o in self.outcomes])) if self.outcomes else 0.0

    def summary(self) -> dict[str, Any]:
        """Median/SD/IQR of the four paper metrics, success rate, mean return."""
        out = paper_summary(self.metrics)
        out["mean_return"] = float(np.mean([o.total_reward for o in self.outcomes]))
        return out

    def episodes_table(self) -> list[dict[str, Any]]:
        return [{"episode": i, "seed": s, "outcome": o.outcome, "return": o.total_reward, "steps": o.n_steps,
                 **m.as_dict()} for i, (o, m, s) in enumerate(zip(self.outcomes, self.metrics, self.seeds,
                                                                     strict=True))]

    def save(self, out: str | Path) -> list[Path]:
        """``trajectories/episode_NNN.npz``, ``episodes.json`` (per-episode metrics) and ``summary.json``."""
        out = Path(out)
        paths = [o.trajectory.save(out / "trajectories" / f"episode_{i:03d}.npz")
                 for i, o in enumerate(self.outcomes)]
        paths.append(write_json(out / "episodes.json", self.episodes_table()))
        paths.append(write_json(out / "summary.json", self.summary()))
        return paths


def evaluate_policy(policy: Callable[[np.ndarray], np.ndarray], env: gym.Env, episodes: int, *, seed: int = 0,
                    progress: Callable[[int, EpisodeOutcome], None] | None = None,
                    mapper: Mapper | None = None) -> Evaluation:
    """``episodes`` episodes of ``policy`` on ``env``, reset with :func:`evaluation_seed` (seed, i).

    With ``mapper`` each episode runs as one job on an env rebuilt from :func:`env_settings` of ``env`` (which must
    not be wrapped: wrappers do not travel) and ``policy`` must pickle; the result is the serial one, in episode
    order. ``progress(episodes finished, outcome)`` is called as each episode ends.
    """
    if episodes < 1:
        raise ValueError(f"episodes={episodes} must be >= 1")
    if mapper is not None:
        return _evaluate_mapped(policy, env, episodes, seed, progress, mapper)
    outcomes, metrics, seeds = [], [], []
    for i in range(episodes):
        s = evaluation_seed(seed, i)
        o = run_episode(env, policy, s)
        outcomes.append(o)
        metrics.append(attempt_metrics(o.trajectory))
        seeds.append(s)
        if progress is not None:
            progress(i + 1, o)
    return Evaluation(outcomes, metrics, seeds)


def _evaluate_mapped(policy: Callable[[np.ndarray], np.ndarray], env: gym.Env, episodes: int, seed: int,
                     progress: Callable[[int, EpisodeOutcome], None] | None, mapper: Mapper) -> Evaluation:
    if env is not env.unwrapped:
        raise ValueError(f"a mapped evaluation rebuilds the env from its settings; {env} is wrapped")
    settings = env_settings(env)
    seeds = [evaluation_seed(seed, i) for i in range(episodes)]
    done: dict[int, tuple[EpisodeOutcome, AttemptMetrics]] = {}
    for i, result in mapper(evaluation_episode, [(policy, settings, s) for s in seeds]):
        done[i] = result
        if progress is not None:
            progress(len(done), result[0])
    if sorted(done) != list(range(episodes)):
        raise RuntimeError(f"the mapper returned episodes {sorted(done)}, not 0..{episodes - 1}")
    return Evaluation([done[i][0] for i in range(episodes)], [done[i][1] for i in range(episodes)], seeds)


_worker_env: tuple[str, gym.Env] | None = None


def evaluation_episode(policy: Callable[[np.ndarray], np.ndarray], settings: dict[str, Any], seed: int
                       ) -> tuple[EpisodeOutcome, AttemptMetrics]:
    """One evaluation episode in a worker: on an env built from ``settings`` (kept for the worker's next episode
    with the same settings), reset with ``seed``; its outcome and metrics."""
    global _worker_env
    key = json.dumps(settings, sort_keys=True)
    if _worker_env is None or _worker_env[0] != key:
        _worker_env = (key, env_from_settings(settings))
    outcome = run_episode(_worker_env[1], policy, seed)
    return outcome, attempt_metrics(outcome.trajectory)
