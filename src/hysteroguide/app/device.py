"""A haptic device drives the web trainer's scope through the bridge's protocol (``hysteroguide trainer
--device-port 9100``), while the page shows the same view, force gauge, cues and assessment.

**Design: one physics, the trial's.** The trainer already steps a pooled :class:`CervicalPassageEnv` in the
trial's real-time thread, and that env is what the instructor reads, what is recorded into the trainee's
dataset and what the assessment grades. So the device does not get a second FEM (as ``hysteroguide haptic``
has): the trainer opens a :class:`~hysteroguide.devices.DeviceEndpoint`, the bridge's own force loop
(:class:`~hysteroguide.devices.ForceServer`, the same socket code, protocol, safety rules and counters) in a
process of its own so that it keeps 1 kHz while the env steps, and the trial

- **reads the newest hand pose each control step** (1/30 s), through :mod:`hysteroguide.devices.mapping` and its
  workspace clip, and turns it into the env's action: the env integrates *bounded increments* of its commanded
  pose, so the action is the increment from the env's current command towards the hand, **clipped to the env's
  speed limits** (translation at most ``EnvConfig.max_translation_mm_s`` in any direction — the length of the
  translation is capped at 1, as for the keyboard — and pitch and yaw each at most ``max_rotation_deg_s``); a
  hand that moves faster is followed at that speed and the lag is felt as the coupling's pull, as with the bridge
  (:func:`device_action`). The env's own workspace clip then applies as for any action;
- **publishes a snapshot after every physics step** (:class:`SnapshotTap`, the scope's state as the bridge's
  physics publishes it, :func:`~hysteroguide.devices.physics_worker.sim_snapshot`), from which the force loop
  renders the virtual-coupling force at 1 kHz and sends it back to the device. The tap sets the env's
  ``on_physics_step`` for the trial's duration (unset afterwards: the pooled env is unchanged for the next
  trial). Each trial is a new scene: the force ramps from zero again at its start.

**Who drives.** The device wins while it is fresh (a pose within ``BridgeConfig.pose_timeout_s``, 50 ms, the
same rule under which the loop still renders force): keys and gamepad are ignored then. When no device is
connected or it went stale, the keyboard / gamepad drives exactly as without the option (a stale device
neither pushes on the hand nor moves the scope). One device, one trial: the first trial that starts while the
device is free holds it until it ends; a second trial at the same time is keyboard-only.

**What the page sees.** Every frame header carries ``input`` (``device`` or ``keyboard``) and ``device`` (connected,
fresh, driving, poses and forces per second, the newest pose's age, the rendered force, drops), the status bar
shows it, and ``/api/stats`` reports the endpoint's counters. Safety stays the bridge's (:mod:`.devices.loop`):
zero force when the pose or the physics is stale, a ramp after every connection and every new trial, a clamp to
the device's maximum; a malformed datagram is counted and dropped, never raised. The endpoint binds 127.0.0.1
only (the protocol has no authentication).
"""

from __future__ import annotations

import math
import threading
from typing import Any

import numpy as np

from ..anatomy import Anatomy
from ..devices import BridgeConfig, DeviceEndpoint, DeviceMapping
from ..devices.physics_worker import sim_snapshot
from ..envs.cervical_passage import CervicalPassageEnv, angles_from_axis
from ..physics import ScopeParams, ScopePose

DEVICE_HOST = "127.0.0.1"


def device_action(env: CervicalPassageEnv, target: ScopePose) -> np.ndarray:
    """The env action that moves its commanded pose towards ``target`` (the hand's pose in the world frame),
    at most at the env's speed limits: one control step's translation capped at ``max_translation_mm_s · dt``
    in length, pitch and yaw each at ``max_rotation_deg_s · dt``."""
    e = env.unwrapped
    cfg, dt = e.config, e.dt
    tip, pitch, yaw = e.commanded_pose
    move = (np.asarray(target.tip_position, dtype=float) - tip) / (cfg.max_translation_mm_s * 1e-3 * dt)
    n = float(np.linalg.norm(move))
    if n > 1.0:
        move /= n
    t_pitch, t_yaw = angles_from_axis(np.asarray(target.axis, dtype=float))
    turn = math.radians(cfg.max_rotation_deg_s) * dt
    d_yaw = (t_yaw - yaw + math.pi) % (2 * math.pi) - math.pi
    a = np.concatenate([move, [(t_pitch - pitch) / turn, d_yaw / turn]])
    return np.clip(np.nan_to_num(a, nan=0.0), -1.0, 1.0).astype(np.float32)


class SnapshotTap:
    """For one trial: after every physics step of the env, publish the scope's state to the device's loop
    (``with SnapshotTap(env, device, scene):``, through the env's ``on_physics_step``, unset afterwards)."""

    def __init__(self, env: CervicalPassageEnv, device: TrainerDevice, scene: int) -> None:
        self.env = env.unwrapped
        self.device, self.scene = device, scene
        self.steps = 0

    def _publish(self, unstable: bool = False) -> None:
        self.device.endpoint.publish(sim_snapshot(self.env.sim, self.steps, unstable=unstable, scene=self.scene))

    def _stepped(self, result: object) -> None:
        if result is None:  # the step blew up: the loop renders zero at once
            self._publish(unstable=True)
            return
        self.steps += 1
        self._publish()

    def __enter__(self) -> SnapshotTap:
        self.env.on_physics_step = self._stepped
        self._publish()
        return self

    def __exit__(self, *exc: object) -> None:
        self.env.on_physics_step = None


class TrainerDevice:
    """The trainer's device endpoint on ``127.0.0.1:port``, with the mapping of the trainer's anatomy, held by at
    most one trial at a time."""

    def __init__(self, anatomy: Anatomy, *, port: int = 9100, config: BridgeConfig | None = None,
                 scope: ScopeParams | None = None, realtime: bool = False) -> None:
        self.config = config or BridgeConfig()
        self.mapping = DeviceMapping.for_anatomy(anatomy, motion_scale=self.config.motion_scale,
                                                 workspace_radius_m=self.config.workspace_radius_m)
        self.endpoint = DeviceEndpoint(self.mapping, host=DEVICE_HOST, port=port, scope=scope, config=self.config,
                                       realtime=realtime)
        self._holder: Any = None
        self._lock = threading.Lock()
        self._scene = 0

    def start(self, timeout_s: float = 120.0) -> TrainerDevice:
        self.endpoint.start(timeout_s)
        return self

    def close(self) -> None:
        self.endpoint.close()

    @property
    def port(self) -> int:
        return self.endpoint.port

    # --- one trial at a time ----------------------------------------------------------------------------
    def claim(self, holder: Any) -> int | None:
        """Hold the device for ``holder`` (a trial's loop); its scene number, or None if another holds it."""
        with self._lock:
            if self._holder is not None and self._holder is not holder:
                return None
            self._holder = holder
            self._scene += 1
            return self._scene

    def release(self, holder: Any) -> None:
        with self._lock:
            if self._holder is holder:
                self._holder = None

    def holds(self, holder: Any) -> bool:
        return self._holder is holder

    # --- what the trial and the page read ---------------------------------------------------------------
    def target(self) -> ScopePose | None:
        """The hand's pose if the device is fresh (within the force loop's pose timeout), else None."""
        hand = self.endpoint.hand()
        if hand.pose is None or hand.age_s > self.config.pose_timeout_s:
            return None
        return hand.pose

    def status(self, holder: Any = None) -> dict[str, Any]:
        """What the page's indicator and the stats show: ``connected`` (a client within the client timeout),
        ``fresh`` (a pose within the pose timeout), ``driving`` (fresh and held by ``holder``), ``busy`` (held by
        another trial), rates, the newest pose's age, the force rendered now and the drops."""
        s = self.endpoint.stats()
        age = s["pose_age_ms"]
        fresh = age is not None and age <= 1e3 * self.config.pose_timeout_s
        return {"port": self.port, "alive": s["alive"], "connected": age is not None, "fresh": fresh,
                "driving": bool(fresh and holder is not None and self._holder is holder),
                "busy": self._holder is not None and self._holder is not holder,
                "poses_s": round(s["poses_s"], 1), "forces_s": round(s["forces_s"], 1),
                "pose_age_ms": round(age, 1) if age is not None else None, "force_n": round(s["force_n"], 3),
                "flags": s["flags"], "received": s["received"], "accepted": s["accepted"], "sent": s["sent"],
                "malformed": s["malformed"], "dropped": s["dropped"], "engagements": s["engagements"]}


__all__ = ["SnapshotTap", "TrainerDevice", "device_action"]
