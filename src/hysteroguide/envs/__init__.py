"""Gymnasium environments; importing :mod:`hysteroguide` registers ``hysteroguide/CervicalPassage-v0`` (the
paper's state) and ``hysteroguide/CervicalPassageUser-v0`` (the user observation: endoscope image, pose, force)."""

from __future__ import annotations

import gymnasium as gym

from .config import AnatomyRandomization, EnvConfig, RewardWeights

ENV_ID = "hysteroguide/CervicalPassage-v0"
USER_ENV_ID = "hysteroguide/CervicalPassageUser-v0"


def register() -> None:
    for env_id, kwargs in ((ENV_ID, {}), (USER_ENV_ID, {"observation_mode": "user"})):
        if env_id not in gym.registry:
            gym.register(
                id=env_id,
                entry_point="hysteroguide.envs.cervical_passage:CervicalPassageEnv",
                max_episode_steps=600,  # 20 s at 30 Hz (frame_skip 5): the paper's episode limit
                kwargs=kwargs,
            )


def __getattr__(name: str):
    if name == "CervicalPassageEnv":  # lazy: the env pulls in the physics
        from .cervical_passage import CervicalPassageEnv

        return CervicalPassageEnv
    raise AttributeError(name)


register()

__all__ = ["ENV_ID", "USER_ENV_ID", "AnatomyRandomization", "CervicalPassageEnv", "EnvConfig", "RewardWeights",
           "register"]
