"""The user-observable state: what a hysteroscopist has (the endoscope image, the hand's pose, the force felt).

``observation_mode="user"`` of :class:`~hysteroguide.envs.CervicalPassageEnv` (issue 15, the seed paper's second
limitation): a ``Dict`` of

- ``image``: the endoscope view from the tip, ``(H, W, 3)`` uint8 RGB, or ``(H, W, 1)`` float32 depth along the
  view axis in metres, clipped to the far plane where nothing is hit (``EnvConfig.camera_image``), H = W =
  ``EnvConfig.camera_observation_px``;
- ``pose``: ``(6,)`` float32, the tip position relative to the external os (cm, world frame) and the scope's
  orientation as Euler angles (roll = 0, pitch, yaw; rad), as in the paper state;
- ``force``: ``(3,)`` float32, the force of the tissue on the scope at the last physics step (N, world frame).

No checkpoint and no target vector: the checkpoints still shape the reward (a trainer may know them, the policy
may not). :class:`EndoscopeView` keeps one camera per view, made on first use (so an env that never renders
needs no GL) and remade when the anatomy's mesh changes.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium import spaces

from ..anatomy import Anatomy
from ..render.optics import CameraSpec
from .config import EnvConfig

OBSERVATION_MODES = ("paper", "user")
CM = 1e-2


class EndoscopeView:
    """The endoscope camera of an env's current anatomy, made lazily (moderngl is imported only then)."""

    def __init__(self, spec: CameraSpec) -> None:
        self.spec = spec
        self._camera: Any = None

    def frame(self, anatomy: Anatomy, sim):
        """The :class:`~hysteroguide.render.Frame` of ``sim``'s scope pose on its deformed tissue."""
        if self._camera is None or self._camera.surface is not anatomy.visual:
            self.close()
            from ..render import EndoscopeCamera

            self._camera = EndoscopeCamera(anatomy, self.spec)
        return self._camera.render(sim.scope_pose(), nodes=sim.node_positions())

    def close(self) -> None:
        if self._camera is not None:
            self._camera.close()
            self._camera = None


def user_observation_space(config: EnvConfig, position_limit_cm: float, force_limit_n: float) -> spaces.Dict:
    px = config.camera_observation_px
    if config.camera_image == "rgb":
        image = spaces.Box(0, 255, shape=(px, px, 3), dtype=np.uint8)
    else:
        image = spaces.Box(0.0, config.camera_spec(observation=True).far_m, shape=(px, px, 1), dtype=np.float32)
    pose_lim = np.array([position_limit_cm] * 3 + [math.pi] * 3, dtype=np.float32)
    force_lim = np.full(3, force_limit_n, dtype=np.float32)
    return spaces.Dict({"image": image, "pose": spaces.Box(-pose_lim, pose_lim, dtype=np.float32),
                        "force": spaces.Box(-force_lim, force_lim, dtype=np.float32)})


def user_observation(space: spaces.Dict, frame, tip_rel_m: np.ndarray, pitch: float, yaw: float,
                     force_n: np.ndarray) -> dict[str, np.ndarray]:
    """The user observation of one state (``frame`` from :meth:`EndoscopeView.frame`)."""
    img_space = space["image"]
    if img_space.dtype == np.uint8:
        image = frame.rgb
    else:
        image = np.minimum(frame.depth_m, img_space.high.flat[0])[:, :, None].astype(np.float32)
    pose = np.concatenate([np.asarray(tip_rel_m) / CM, [0.0, pitch, yaw]])
    return {"image": image,
            "pose": np.clip(pose, space["pose"].low, space["pose"].high).astype(np.float32),
            "force": np.clip(force_n, space["force"].low, space["force"].high).astype(np.float32)}
