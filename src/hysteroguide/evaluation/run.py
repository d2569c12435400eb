"""Run a policy for N episodes, keep every Trajectory, and summarise them with the paper's metrics."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .._io import write_json
from ..envs.rollout import EpisodeOutcome, run_episode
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
                    progress: Callable[[int, EpisodeOutcome], None] | None = None) -> Evaluation:
    """``episodes`` episodes of ``policy`` on ``env``, reset with :func:`evaluation_seed` (seed, i)."""
    if episodes < 1:
        raise ValueError(f"episodes={episodes} must be >= 1")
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
