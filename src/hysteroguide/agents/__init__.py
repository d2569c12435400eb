"""Soft Actor-Critic agents, the paper's learning schedule and a faster modern one, checkpoints and policy files.

>>> from hysteroguide.agents import Trainer, preset
>>> Trainer(preset("fast"), "runs/fast", env, demos=load_demos(DIR).transitions()).run()
>>> Trainer(preset("fast-user"), "runs/user", user_env, demos=cached_demo_images(load_demos(DIR))).run()
"""

from __future__ import annotations

from .buffers import Batch, ImageTransitionBuffer, TransitionBuffer
from .config import (
    PRESETS,
    ConfigError,
    SACConfig,
    ScheduleConfig,
    TrainConfig,
    config_from_toml,
    config_to_toml,
    preset,
)
from .policy import PolicyCritic, PolicyError, TrainedPolicy, load_critic, load_policy, save_ensemble, save_policy
from .sac import SAC
from .trainer import BatchSchedule, Trainer, TrainingError, TrainResult, episode_seed, load_checkpoint, read_metrics

__all__ = [
    "PRESETS", "SAC", "Batch", "BatchSchedule", "ConfigError", "ImageTransitionBuffer", "PolicyCritic", "PolicyError",
    "SACConfig",
    "ScheduleConfig", "TrainConfig", "TrainResult", "TrainedPolicy", "Trainer", "TrainingError", "TransitionBuffer",
    "config_from_toml", "config_to_toml", "episode_seed", "load_checkpoint", "load_critic", "load_policy",
    "preset", "read_metrics", "save_ensemble", "save_policy",
]
