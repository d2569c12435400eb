"""The trainer's pieces for the user observation (issue 15): the agent and its buffers from the env's ``Dict`` space.

The paper observation is a flat Box and goes into :class:`~.buffers.TransitionBuffer` and MLPs; the user
observation (image, pose, force) goes into :class:`~.buffers.ImageTransitionBuffer` and a SAC agent with a
:class:`~.encoders.PixelEncoder`. The demonstrations for it are an :class:`~hysteroguide.datasets.ImageDemos`
(the expert cohort replayed through the camera, :mod:`hysteroguide.datasets.images`).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import torch

from .buffers import ImageTransitionBuffer, recorded_n_step
from .config import TrainConfig
from .encoders import PROPRIO_KEYS, pool_image, proprio_dim
from .sac import SAC


def image_agent(env: gym.Env, config: TrainConfig, demos: Any, error: type[ValueError]
                ) -> tuple[SAC, ImageTransitionBuffer | None, ImageTransitionBuffer]:
    """(agent, demo buffer or None, replay buffer) for ``env``'s user observation; ``error`` (one line) when the
    env or the demos do not fit the configuration."""
    c, s = config.sac, config.schedule
    space = env.observation_space
    if not isinstance(space, gym.spaces.Dict) or not set(space.spaces) >= {"image", *PROPRIO_KEYS}:
        raise error(f"SACConfig.observation='user' needs the user observation (image, pose, force); the env has "
                    f"{space} (make it with observation_mode='user')")
    image = space["image"]
    if image.shape[:2] != (c.image_px, c.image_px):
        raise error(f"the env's image is {image.shape[0]} px, the configuration's image_px is {c.image_px} (set "
                    f"EnvConfig.camera_observation_px={c.image_px})")
    n_proprio, act_dim = proprio_dim(space), int(np.prod(env.action_space.shape))
    scale = 255.0 if image.dtype == np.uint8 else float(np.max(image.high))
    agent = SAC(n_proprio, act_dim, c, seed=s.seed, image_shape=tuple(image.shape), image_scale=scale)
    stored = agent.encoder.input_shape  # what the buffers hold: the image as the encoder reads it (pooled)
    demo_buffer = None
    if demos is not None and s.uses_demos:
        if not hasattr(demos, "images"):
            raise error("the user observation learns from demonstrations with images: replay the cohort through "
                        "the camera (hysteroguide.datasets.render_demo_images) and pass that")
        if demos.images.shape[1:] != image.shape or demos.images.dtype != image.dtype or \
                demos.proprio.shape[1:] != (n_proprio,) or demos.actions.shape[1:] != (act_dim,):
            raise error(f"the image demos ({demos.images.shape[1:]} {demos.images.dtype}, {demos.proprio.shape[1:]}, "
                        f"actions {demos.actions.shape[1:]}) do not fit the environment ({image.shape} "
                        f"{image.dtype}, ({n_proprio},), ({act_dim},))")
        # n-step within each trial: the same frames, indexed k steps apart
        obs_frame, act, rew, next_frame, term, *horizon = recorded_n_step(
            (demos.obs_frame, demos.actions, demos.rewards, demos.next_frame, demos.terminations), demos,
            c.n_step, c.gamma)
        demo_buffer = ImageTransitionBuffer.from_frames(pool_image(demos.images, c.image_pool), demos.proprio,
                                                        obs_frame, next_frame, act, rew, term, *horizon)
    # n-step transitions share no frame with the one before (see ImageTransitionBuffer): two frames each
    frames = None if c.n_step == 1 else 2 * s.buffer_size + 2
    replay = ImageTransitionBuffer(s.buffer_size, stored, torch.from_numpy(np.zeros(0, image.dtype)).dtype,
                                   n_proprio, act_dim, frame_capacity=frames, pool=c.image_pool)
    return agent, demo_buffer, replay
