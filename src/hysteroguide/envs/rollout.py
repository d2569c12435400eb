"""Run one episode of any policy (a callable obs -> action) and keep what it produced."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from ..trajectory import Trajectory


@dataclass(frozen=True)
class EpisodeOutcome:
    total_reward: float
    n_steps: int
    outcome: str  # "success", "unsafe_force", "unstable", "time_limit"
    trajectory: Trajectory

    @property
    def success(self) -> bool:
        return self.outcome == "success"

    @property
    def max_force_n(self) -> float:
        f = self.trajectory.force_magnitude_n
        return float(f.max()) if len(f) else 0.0


def run_episode(env: gym.Env, policy: Callable[[np.ndarray], np.ndarray], seed: int | None = None
                ) -> EpisodeOutcome:
    """Reset ``env`` with ``seed`` and step ``policy`` until the episode ends (terminated or truncated)."""
    obs, _ = env.reset(seed=seed)
    total, n = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += float(reward)
        n += 1
        if terminated or truncated:
            break
    u = env.unwrapped
    traj = u.trajectory if u.trajectory is not None else u.current_trajectory()
    return EpisodeOutcome(total, n, str(info.get("outcome", traj.outcome)), traj)
