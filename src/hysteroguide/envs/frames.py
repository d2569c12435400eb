"""A wrapper that keeps the endoscope frames of an env's first episode(s), for ``hysteroguide play --video``."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np


class EndoscopeRecorder(gym.Wrapper):
    """Pass-through wrapper of a :class:`~hysteroguide.envs.CervicalPassageEnv`: after the reset and every step of
    the first ``episodes`` episodes it keeps the endoscope image (``env.unwrapped.endoscope_frame().rgb``, at
    ``EnvConfig.camera_resolution_px``) in :attr:`frames` and the simulated time in :attr:`times_s`."""

    def __init__(self, env: gym.Env, episodes: int = 1) -> None:
        super().__init__(env)
        self.episodes = int(episodes)
        self.frames: list[np.ndarray] = []
        self.times_s: list[float] = []
        self._episode = -1

    def reset(self, **kwargs: Any):
        obs, info = self.env.reset(**kwargs)
        self._episode += 1
        self._keep()
        return obs, info

    def step(self, action):
        out = self.env.step(action)
        self._keep()
        return out

    def _keep(self) -> None:
        if 0 <= self._episode < self.episodes:
            u = self.env.unwrapped
            self.frames.append(u.endoscope_frame().rgb.copy())
            self.times_s.append(float(u.sim.time_s))
