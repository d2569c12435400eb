"""One trainee trial: the person's command in, the env steps, the instructor's guidance and a frame out.

`Trial` is plain and single-threaded (the session's real-time loop drives it, the tests drive it directly). The
person's command arrives in the **scope frame** of the endoscope image, as a person thinks of it: advance along
the scope, move the tip right / up on the screen, tilt the view up / turn it right. It is mapped to the env's
world-frame ``Box(-1, 1, (5,))`` action with the same frame the instructor's arrow uses
(:func:`~hysteroguide.instructor.cues.scope_frame`), so an arrow pointing right is answered by the key that moves
right. A haptic device's pose (:mod:`.device`) is turned into the same action by
:func:`.device.device_action` instead, when the session passes it. Every trial is recorded by
:class:`~hysteroguide.datasets.EpisodeRecorder` into the trainee's Minari dataset; the finished Trajectory is
assessed against the expert cohort like any other attempt.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..datasets import EpisodeRecorder
from ..envs.cervical_passage import CervicalPassageEnv, axis_from_angles
from ..instructor import Guidance, Instructor
from ..instructor.cues import scope_frame
from ..physics import ScopePose
from ..physics.fem import map_bound_points
from ..trajectory import Trajectory


def scope_axes_to_action(axes: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The env action for a command in the scope frame: ``axes`` = (advance, right, up, tilt up, turn right),
    each in [-1, 1]. The translation's length is capped at 1 (full speed in any direction); turning right on
    the screen is a negative yaw (right = forward × up, the yaw is counter-clockwise about +z)."""
    a = np.clip(np.nan_to_num(np.asarray(axes, dtype=np.float64), nan=0.0), -1.0, 1.0)
    right, up, forward = scope_frame(axis)
    move = a[0] * forward + a[1] * right + a[2] * up
    n = float(np.linalg.norm(move))
    if n > 1.0:
        move /= n
    return np.clip(np.concatenate([move, [a[3], -a[4]]]), -1.0, 1.0).astype(np.float32)


@dataclass
class Ghost:
    """The agent's deterministic passage from the same start (the research view's ghost): tip and axis per env
    step, looked up by time."""

    t: np.ndarray
    tip: np.ndarray
    axis: np.ndarray
    outcome: str

    def at(self, t_s: float) -> dict[str, Any]:
        i = int(np.clip(np.searchsorted(self.t, t_s), 0, len(self.t) - 1))
        return {"tip": self.tip[i].tolist(), "axis": self.axis[i].tolist(), "outcome": self.outcome}


def agent_ghost(env: CervicalPassageEnv, policy: Callable[[np.ndarray], np.ndarray], seed: int,
                max_steps: int = 600) -> Ghost:
    """Run the agent from ``reset(seed)`` to its end (nothing recorded); the trial then resets to the same
    seed, so the ghost starts exactly where the person starts (the sim is deterministic)."""
    obs, info = env.reset(seed=seed)
    ts, tips, axes = [0.0], [info["tip_position_m"]], [axis_from_angles(obs[4], obs[5])]
    outcome = "running"
    for _ in range(max_steps):
        obs, _, term, trunc, info = env.step(policy(obs))
        ts.append(info["time_s"])
        tips.append(info["tip_position_m"])
        axes.append(axis_from_angles(obs[4], obs[5]))
        if term or trunc:
            outcome = info["outcome"]
            break
    return Ghost(np.asarray(ts), np.asarray(tips), np.asarray(axes), outcome)


@dataclass
class TrialResult:
    trajectory: Trajectory | None
    outcome: str
    error: str | None = None
    assessment: dict[str, Any] | None = None
    files: dict[str, str] = field(default_factory=dict)


class Trial:
    """A trial on a (pooled) env: :meth:`begin`, then :meth:`step` until :attr:`done`."""

    def __init__(self, env: CervicalPassageEnv, instructor: Instructor, *, number: int, cues: str,
                 sink: Any = None, view: str = "trainee", ghost_policy: Callable | None = None,
                 metadata: dict[str, Any] | None = None) -> None:
        self.env = env
        self.instructor = instructor
        self.number = number
        self.trainee = "trainee"
        self.cues = cues
        self.view = view
        self.recorder = EpisodeRecorder(env, sink, metadata=metadata or {})
        self.ghost: Ghost | None = None
        self._ghost_policy = ghost_policy
        self.done = False
        self.outcome = "running"
        self.seq = 0
        self.last_guidance: Guidance | None = None
        self.step_cost_ms = 0.0
        self.input_source = "keyboard"  # what drove the last step: "keyboard" (keys or gamepad) or "device"
        self._pos: np.ndarray | None = None

    def begin(self, seed: int) -> tuple[dict[str, Any], np.ndarray]:
        if self.view == "research" and self._ghost_policy is not None:
            self.ghost = agent_ghost(self.env, self._ghost_policy, seed)
        self.obs, self.info = self.recorder.reset(seed=seed)
        self.instructor.reset(self.cues)
        self.action = np.zeros(5, dtype=np.float32)
        self.guidance = None
        return self.frame()

    def step(self, axes: np.ndarray, target: ScopePose | None = None) -> tuple[dict[str, Any], np.ndarray]:
        """One env step (1/30 s of simulated time) with the person's scope-frame command, or, when ``target``
        (a haptic device's hand pose, world frame) is given, towards that pose at the env's speed limits."""
        if self.done:
            raise RuntimeError("the trial has ended")
        t0 = time.perf_counter()
        if target is not None:
            from .device import device_action

            self.action = device_action(self.env, target)
            self.input_source = "device"
        else:
            axis = axis_from_angles(float(self.obs[4]), float(self.obs[5]))
            self.action = scope_axes_to_action(axes, axis)
            self.input_source = "keyboard"
        self.obs, _, term, trunc, self.info = self.recorder.step(self.action)
        self.guidance = self.instructor.step(self.obs, self.info, self.action)
        self.last_guidance = self.guidance
        if term or trunc:
            self.done = True
            self.outcome = self.info["outcome"]
        self.step_cost_ms = 1e3 * (time.perf_counter() - t0)
        return self.frame()

    def trajectory(self) -> Trajectory | None:
        return self.env.trajectory if self.done else None

    def positions(self) -> np.ndarray:
        """The visual surface on the current tissue (barycentric mapping, numba: ~0.1 ms for 14.6 k vertices)."""
        anatomy = self.env.anatomy
        vis = anatomy.visual
        if self._pos is None or len(self._pos) != len(vis.tet_index):
            self._pos = np.empty((len(vis.tet_index), 3))
        return map_bound_points(self.env.sim.node_positions(), anatomy.tets, vis.tet_index, vis.weights, self._pos)

    def frame(self) -> tuple[dict[str, Any], np.ndarray]:
        """The frame header (everything the page shows besides the mesh) and the deformed surface."""
        self.seq += 1
        info, obs = self.info, self.obs
        force = np.asarray(info["force_N"], dtype=float)
        axis = axis_from_angles(float(obs[4]), float(obs[5]))
        header: dict[str, Any] = {
            "seq": self.seq, "trainee": self.trainee, "trial": self.number, "t": float(info["time_s"]),
            "tip": np.asarray(info["tip_position_m"], dtype=float).tolist(), "axis": axis.tolist(),
            "force": force.tolist(), "force_n": float(np.linalg.norm(force)),
            "checkpoint": int(info["checkpoint_index"]), "n_checkpoints": len(self.env.anatomy.checkpoints),
            "outcome": self.outcome, "done": self.done, "cues": self.cues,
            "target_cm": [float(v) for v in obs[6:9]], "step_ms": round(self.step_cost_ms, 2),
            "input": self.input_source,
            "guidance": guidance_header(self.guidance, research=self.view == "research"),
        }
        if self.ghost is not None:
            header["ghost"] = self.ghost.at(float(info["time_s"]))
        return header, self.positions().astype(np.float32)


def guidance_header(g: Guidance | None, *, research: bool = False) -> dict[str, Any] | None:
    """The part of a :class:`Guidance` the page draws (what is shown, and, in the research view, the rest)."""
    if g is None:
        return None
    d = g.direction
    out: dict[str, Any] = {
        "zone": g.zone, "green_max_n": g.green_max_n, "show_zone": g.show_zone,
        "arrow": {"shown": g.show_direction, "image": list(d.image), "axial": d.axial,
                  "error_deg": d.error_deg if math.isfinite(d.error_deg) else None},
        "message": ({"key": g.message.key, "text": g.message.text, "rule": g.message.rule, "new": g.message_new}
                    if g.show_message and g.message is not None else None),
        "score": g.score, "score_band": g.score_band, "score_cause": g.score_cause, "depth_mm": g.depth_mm,
    }
    if g.critic is not None and g.show_critic:  # research view, or a critic that passed its validation
        out["critic"] = dataclasses.asdict(g.critic)
    if research:
        out["features"] = dict(g.features)
        out["percentiles"] = dict(g.percentiles)
    return out
