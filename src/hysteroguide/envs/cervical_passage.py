"""`CervicalPassageEnv`: the paper's reinforcement-learning task on the soft-tissue simulator."""

from __future__ import annotations

import dataclasses
import math
from collections import OrderedDict
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import __version__
from ..anatomy import Anatomy, AnatomyParams, build_anatomy
from ..physics import (
    PHYSICS_DT_S,
    ScopePose,
    ScriptedInsertion,
    SimulationUnstable,
    StepResult,
    TissueSim,
    tip_reached_cavity,
)
from ..trajectory import FAILURE_OUTCOMES, Trajectory, TrajectoryBuilder
from .config import AnatomyRandomization, EnvConfig, RewardWeights
from .observations import OBSERVATION_MODES, EndoscopeView, user_observation, user_observation_space
from .workspace import Workspace, clip_command

CM = 1e-2
OBS_POSITION_LIMIT_CM = 30.0  # every workspace lies within 16 cm of the external os (envs/workspace.py), so with it
# on, the tip position and the target vector never reach this clip
OBS_FORCE_LIMIT_N = 100.0
_SIM_CACHE_SIZE = 4


def axis_from_angles(pitch: float, yaw: float) -> np.ndarray:
    """Distal axis from pitch (elevation towards +z, anterior) and yaw (about z, from +x towards +y)."""
    cp = math.cos(pitch)
    return np.array([cp * math.cos(yaw), cp * math.sin(yaw), math.sin(pitch)])


def angles_from_axis(axis: np.ndarray) -> tuple[float, float]:
    """(pitch, yaw) of a unit axis; inverse of :func:`axis_from_angles`."""
    return math.atan2(axis[2], math.hypot(axis[0], axis[1])), math.atan2(axis[1], axis[0])


class CervicalPassageEnv(gym.Env):
    """Pass a rigid hysteroscope through the cervical canal into the uterine cavity, fast and gently.

    The scope is driven like a haptic device drives a virtual tool: each action moves the *commanded* pose; the
    simulated scope follows it through a spring-damper and the tissue pushes back (co-rotational FEM with
    constraint contact, :class:`~hysteroguide.physics.fem_sim.FemTissueSim`). Physics runs at 150 Hz; the policy
    acts every ``frame_skip`` physics steps (default 5: 30 Hz), the command being interpolated linearly in
    between. World frame: origin at the external os, x along the vaginal approach, z anterior, y = z × x.

    ## Action space
    ``Box(-1, 1, (5,), float32)``; values are clipped to [-1, 1]; NaN or inf raise ``ValueError``.

    | index | action | unit at ±1 (default config) |
    |---|---|---|
    | 0 | increment of the commanded tip along x | ± max_translation_mm_s · dt_control = ±1.0 mm |
    | 1 | increment along y | ±1.0 mm |
    | 2 | increment along z | ±1.0 mm |
    | 3 | increment of pitch (elevation of the axis towards +z) | ± max_rotation_deg_s · dt_control = ±0.5° |
    | 4 | increment of yaw (rotation about z) | ±0.5° |

    30 mm/s and 15°/s at full scale are hand speeds (mm/s to a few cm/s, SPEC §3). The roll of the axisymmetric
    scope is not controlled.

    ## Workspace
    The commanded pose stays in the workspace of the hand (or the paper's omega.7 haptic device) that holds the
    scope at the vaginal approach (``EnvConfig.workspace``, on by default; :mod:`hysteroguide.envs.workspace`):
    the tip in a box from 20 mm outside the introitus (62.7 mm before the external os) to 20 mm past the uterus
    (fundus and wall: a perforation stays possible), around the canal and the vagina, each side capped at the
    omega.7's ∅160 × 110 mm (a long uterus shortens the vaginal end); pitch within ±1.5 rad and yaw within ±70°
    of the approach axis. Each step the increment is added and the result clipped, so the command cannot wind up
    outside; a command inside is unchanged. ``info["workspace_clipped"]`` says whether this step's command was
    clipped; the Trajectory's ``metadata["workspace"]`` holds the box and the ranges (``None`` when off) and
    ``metadata["workspace_clipped_steps"]`` the number of steps clipped. ``env.unwrapped.workspace`` is the
    current anatomy's. With ``workspace=False`` only pitch is clipped (±1.5 rad), as before issue 13.

    ## Observation space
    ``observation_mode="paper"`` (the default): ``Box((12,), float32)``, the paper's state, clipped to the bounds
    (±30 cm for positions and the target vector, ±π rad, ±100 N; with the workspace on, the positions and the
    target vector stay within 16 cm plus the coupling's lag and never reach their clip):

    | index | observation | unit / frame |
    |---|---|---|
    | 0-2 | actual scope tip (apex) position | cm, world frame (origin at the external os) |
    | 3-5 | scope orientation as Euler angles (roll, pitch, yaw); roll is always 0 | rad |
    | 6-8 | target vector: next checkpoint minus tip | cm, world frame (zero once all are reached) |
    | 9-11 | force of the tissue on the scope at the last physics step | N, world frame |

    ``observation_mode="user"`` (``hysteroguide/CervicalPassageUser-v0``): what a person has, and no checkpoint
    or target vector: ``Dict(image, pose, force)``, the endoscope image from the tip (RGB uint8 or depth, 64-128
    px, ``EnvConfig.camera_*``), the pose (indices 0-5 above) and the force (9-11); see
    :mod:`hysteroguide.envs.observations`. It needs moderngl and EGL (the ``render`` extra).

    ## Rewards
    ``r = reward_checkpoint + reward_force + reward_time + reward_distance`` (the paper's r = r_c - r_F - r_t -
    r_d) with weights from :class:`RewardWeights` (checkpoint=200, force=2.0, time=0.1, distance=0.4):

    - ``reward_checkpoint`` = checkpoint × (number of checkpoints reached during this step); checkpoints count
      in order, checked at every physics step: the next one is reached when the tip passes it (within
      ``checkpoint_tolerance_mm``) inside the lumen and at most ``checkpoint_window_mm`` beyond it, so a tip
      that reaches the cavity any other way than along the canal counts none; the last one, in the cavity,
      only together with success (tip in the cavity, past it);
    - ``reward_force`` = -force × mean |F| over the step's physics steps (N);
    - ``reward_time`` = -time × dt_control (s), i.e. -0.1/30 per step by default;
    - ``reward_distance`` = -distance × |next checkpoint - tip| (cm), 0 once all are reached. With the workspace
      on it is bounded by the box's diagonal (20.9 cm on the default anatomy: at least -8.4 per step; at most 25 cm
      for any box) plus the coupling's lag; it is not clipped further (a cap would flatten the pull back).

    ``info`` holds these four signed terms (their sum is exactly the reward), ``checkpoint_index`` (checkpoints
    reached so far), ``force_N`` (vector at the last physics step), ``outcome``, ``time_s``, ``tip_position_m``,
    ``failure`` (``None``, or the tissue-failure event as a dict), ``workspace_clipped`` (bool).

    ## Starting state
    The tip 6 mm outside the external os on the approach axis (+x), the axis along +x, plus Gaussian noise from
    ``np_random``: ``reset_noise_mm`` per axis on the tip, ``reset_noise_deg`` on pitch and yaw. The tissue is
    at rest.

    ## Episode end
    - Terminated, ``outcome="success"``: at the end of a control step the tip is in the cavity and has reached the
      last checkpoint (inside the cavity). That checkpoint is judged only then, so it is paid exactly when the
      episode succeeds.
    - Terminated, ``outcome="unsafe_force"``: |F| exceeded ``unsafe_force_n`` (default 10 N) at a physics step.
    - Terminated, ``outcome="false_passage"`` / ``"perforation"``: the tissue failed (FEM backend,
      :mod:`hysteroguide.physics.failure`): a sustained tip force above the anatomy's failure threshold (cervix
      10 N, corpus 15 N), or, as a backstop, the scope inside the tissue volume or its axis through a wall; in
      the cervix (to the internal os) a false passage, beyond it a perforation. ``info["failure"]`` and the
      Trajectory's ``metadata["failure"]`` hold the event (criterion, region, time, tip position, force). With
      the default ``unsafe_force_n`` the unsafe-force stop usually comes first; raise it to experience failure.
    - Terminated, ``outcome="unstable"``: the physics reported a numerical blow-up (never raised in training);
      ``info["unstable_reason"]`` (and the Trajectory's metadata) says what blew up.
    - Truncated, ``outcome="time_limit"``: ``max_episode_time_s`` (20 s, the paper's limit) of simulated time;
      registration also sets ``max_episode_steps`` = 600 (20 s at 30 Hz).

    After an episode, ``env.unwrapped.trajectory`` is its :class:`~hysteroguide.trajectory.Trajectory`.

    ## Arguments
    ``anatomy`` (:class:`AnatomyParams`, default the sourced defaults), ``config`` (:class:`EnvConfig`),
    ``reward_weights`` (:class:`RewardWeights`), ``randomization`` (:class:`AnatomyRandomization`, off by default:
    a new anatomy per reset drawn from ``np_random``; meshing a new anatomy takes seconds), ``backend``
    (``"fem"`` or ``"mujoco"``), ``render_mode`` (``None``, ``"rgb_array"``: a mid-sagittal view, or
    ``"endoscope"``: the endoscope image, ``(H, W, 3)`` uint8 with H = W = ``EnvConfig.camera_resolution_px``,
    :mod:`hysteroguide.render`), ``observation_mode`` (``"paper"`` or ``"user"``).

    ## Version history
    - v0: first release (paper state, action and reward); solid tissue (contact against vertices, edges and
      faces of the lumen and the outer surface), tissue failure outcomes and in-order checkpoints added in place
      (issue 18: before, the scope could pass through walls); the viscoelastic tissue and mu = 0.08 made the
      defaults in place (issue 12; ``EnvConfig(tissue="elastic")`` and ``AnatomyParams(friction_coefficient=0.05)``
      give the dynamics before it); ``render_mode="endoscope"`` and ``observation_mode="user"`` added (issue 15;
      the paper observation unchanged); the workspace added in place, on by default (issue 13; an attempt that
      stays inside it is unchanged, ``EnvConfig(workspace=False)`` gives the behaviour before it).
    """

    metadata = {"render_modes": ["rgb_array", "endoscope"], "render_fps": 30}

    def __init__(
        self,
        anatomy: AnatomyParams | None = None,
        *,
        config: EnvConfig | None = None,
        reward_weights: RewardWeights | None = None,
        randomization: AnatomyRandomization | None = None,
        backend: str = "fem",
        render_mode: str | None = None,
        observation_mode: str = "paper",
    ) -> None:
        if backend not in ("fem", "mujoco"):
            raise ValueError(f"backend={backend!r} must be 'fem' or 'mujoco'")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode={render_mode!r} must be None, 'rgb_array' or 'endoscope'")
        if observation_mode not in OBSERVATION_MODES:
            raise ValueError(f"observation_mode={observation_mode!r} must be 'paper' or 'user'")
        if anatomy is not None and not isinstance(anatomy, AnatomyParams):
            raise TypeError(f"anatomy must be AnatomyParams, got {type(anatomy).__name__}")
        self.base_anatomy = anatomy or AnatomyParams()
        self.config = config or EnvConfig()
        self.weights = reward_weights or RewardWeights()
        self.randomization = randomization or AnatomyRandomization()
        self.backend = backend
        self.render_mode = render_mode
        self.observation_mode = observation_mode
        self.dt = PHYSICS_DT_S * self.config.frame_skip
        self._step_translation_m = self.config.max_translation_mm_s * 1e-3 * self.dt
        self._step_rotation_rad = math.radians(self.config.max_rotation_deg_s) * self.dt
        self.action_space = spaces.Box(-1.0, 1.0, shape=(5,), dtype=np.float32)
        lim = np.array([OBS_POSITION_LIMIT_CM] * 3 + [math.pi] * 3 + [OBS_POSITION_LIMIT_CM] * 3
                       + [OBS_FORCE_LIMIT_N] * 3, dtype=np.float32)
        self._paper_space = spaces.Box(-lim, lim, dtype=np.float32)
        self.observation_space = self._paper_space if observation_mode == "paper" else \
            user_observation_space(self.config, OBS_POSITION_LIMIT_CM, OBS_FORCE_LIMIT_N)
        self._views = {"render": EndoscopeView(self.config.camera_spec()),
                       "observation": EndoscopeView(self.config.camera_spec(observation=True))}
        self._sims: OrderedDict[tuple[AnatomyParams, str], TissueSim] = OrderedDict()
        self.tissue_set = "central" if self.config.tissue_set == "random" else self.config.tissue_set
        self.sim = self._sim_for(self.base_anatomy, self.tissue_set)
        self.anatomy: Anatomy = self.sim.anatomy
        self._seed: int | None = None
        self.anatomy_choice: int | None = None  # the randomization choice of this episode's anatomy (its
        # index in AnatomyRandomization.choices, e.g. a bank split's order); None without choices
        self.workspace: Workspace | None = self._workspace_for(self.anatomy)
        self._builder: TrajectoryBuilder | None = None
        self._trajectory: Trajectory | None = None
        # called after every physics step with its StepResult (None when the step blew up): a haptic device's
        # force loop reads the sim's state at the physics rate through it (app/device.py)
        self.on_physics_step: Callable[[StepResult | None], None] | None = None
        self._reset_state()

    # --- simulators ---------------------------------------------------------------------------------------
    def _sim_for(self, params: AnatomyParams, tissue_set: str) -> TissueSim:
        key = (params, tissue_set)
        if key in self._sims:
            self._sims.move_to_end(key)
            return self._sims[key]
        anatomy = build_anatomy(params)
        if self.backend == "fem":
            from ..physics.fem_sim import FemTissueSim
            from ..physics.tissue import TissueModel

            sim: TissueSim = FemTissueSim(anatomy, tissue=TissueModel.named(self.config.tissue, tissue_set))
        else:
            from ..physics.mujoco_backend import MujocoTissueSim

            sim = MujocoTissueSim(anatomy)
        self._sims[key] = sim
        while len(self._sims) > _SIM_CACHE_SIZE:
            self._sims.popitem(last=False)
        return sim

    def _workspace_for(self, anatomy: Anatomy) -> Workspace | None:
        return Workspace.for_geometry(anatomy.geometry) if self.config.workspace else None

    def _reset_state(self) -> None:
        self._checkpoint_index = 0
        self._workspace_clipped_steps = 0
        self._workspace_clipped = False
        self._last_force = np.zeros(3)
        self._outcome = "running"
        self._failure: dict[str, Any] | None = None
        self._unstable_reason: str | None = None
        self._done = False

    # --- gymnasium API ----------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self._seed = seed
        params, self.anatomy_choice = self.randomization.draw(self.base_anatomy, self.np_random)
        if self.config.tissue_set == "random":  # drawn only when asked, so other configs keep their draw sequence
            from ..physics.tissue import PRONY_SETS

            self.tissue_set = str(self.np_random.choice(sorted(PRONY_SETS)))
        self.sim = self._sim_for(params, self.tissue_set)
        self.anatomy = self.sim.anatomy
        self.workspace = self._workspace_for(self.anatomy)
        start = ScriptedInsertion(self.anatomy).initial_pose()
        noise = self.np_random.normal(size=5)
        pitch, yaw = angles_from_axis(start.axis)
        pitch += math.radians(self.config.reset_noise_deg) * noise[3]
        yaw += math.radians(self.config.reset_noise_deg) * noise[4]
        tip = start.tip_position + self.config.reset_noise_mm * 1e-3 * noise[:3]
        if self.workspace is not None:  # the start lies ~14 mm inside; clipped all the same, so it is always inside
            tip, pitch, yaw, _ = clip_command(self.workspace, tip, pitch, yaw)
        self._cmd_tip = tip
        self._cmd_pitch, self._cmd_yaw = pitch, yaw
        self.sim.reset(ScopePose.make(tip, axis_from_angles(pitch, yaw)))
        self._reset_state()
        self._builder = TrajectoryBuilder(self._metadata())
        self._trajectory = None
        obs = self._observation()
        return obs, self._info({"reward_checkpoint": 0.0, "reward_force": 0.0, "reward_time": 0.0,
                                "reward_distance": 0.0})

    def step(self, action):
        if self._builder is None:
            raise RuntimeError("call reset() before step()")
        if self._done:
            raise RuntimeError("the episode has ended; call reset()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (5,):
            raise ValueError(f"action must have shape (5,), got {np.shape(action)}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"action {np.asarray(action).tolist()} contains NaN or inf")
        a = np.clip(a, -1.0, 1.0)
        builder = self._builder
        builder.add_action(self.sim.time_s, a)

        prev_tip, prev_pitch, prev_yaw = self._cmd_tip, self._cmd_pitch, self._cmd_yaw
        self._cmd_tip = prev_tip + a[:3] * self._step_translation_m
        self._cmd_pitch = float(np.clip(prev_pitch + a[3] * self._step_rotation_rad, -1.5, 1.5))
        self._cmd_yaw = prev_yaw + a[4] * self._step_rotation_rad
        if self.workspace is not None:  # clip the integrated command, so it cannot wind up outside
            self._cmd_tip, self._cmd_pitch, self._cmd_yaw, self._workspace_clipped = clip_command(
                self.workspace, self._cmd_tip, self._cmd_pitch, self._cmd_yaw)
            if self._workspace_clipped:
                self._workspace_clipped_steps += 1
                builder.metadata["workspace_clipped_steps"] = self._workspace_clipped_steps
        n = self.config.frame_skip
        forces = []
        outcome = "running"
        reached = 0
        for k in range(1, n + 1):
            u = k / n
            cmd = ScopePose.make((1 - u) * prev_tip + u * self._cmd_tip,
                                 axis_from_angles((1 - u) * prev_pitch + u * self._cmd_pitch,
                                                  (1 - u) * prev_yaw + u * self._cmd_yaw))
            try:
                res = self.sim.step(cmd)
            except SimulationUnstable as exc:
                outcome = "unstable"
                self._unstable_reason = str(exc)
                builder.metadata["unstable_reason"] = self._unstable_reason
                if self.on_physics_step is not None:
                    self.on_physics_step(None)
                break
            if self.on_physics_step is not None:
                self.on_physics_step(res)
            self._last_force = res.force_n
            forces.append(float(np.linalg.norm(res.force_n)))
            reached += self._advance_checkpoints(res.tip_position)
            builder.add_physics_step(res.time_s, cmd.tip_position, cmd.axis, res.tip_position, res.axis,
                                     res.force_n, self._checkpoint_index)
            if forces[-1] > self.config.unsafe_force_n:
                outcome = "unsafe_force"
                break
            if res.failure is not None:
                outcome = res.failure.kind
                self._failure = res.failure.to_dict()
                builder.metadata["failure"] = self._failure
                break
        tip = self.sim.scope_pose().tip_position
        if outcome == "running" and self._advance_checkpoints(tip, last=True):
            # the last checkpoint and success are judged together, on the step's final tip: judged at a physics
            # step, the tip could pass it and slip back before the step ended -- paid, not a success, and then
            # no target left to steer by (the stall of the fast preset's late collapse, issue 13)
            reached += 1
            builder.amend_checkpoint_index(self._checkpoint_index)
            outcome = "success"
        truncated = outcome == "running" and self.sim.time_s >= self.config.max_episode_time_s - 1e-9
        if truncated:
            outcome = "time_limit"
        terminated = outcome in ("success", "unsafe_force", "unstable", *FAILURE_OUTCOMES)

        terms = {
            "reward_checkpoint": self.weights.checkpoint * reached,
            "reward_force": -self.weights.force * (float(np.mean(forces)) if forces else 0.0),
            "reward_time": -self.weights.time * self.dt,
            "reward_distance": -self.weights.distance * self._distance_to_next_m() / CM,
        }
        reward = terms["reward_checkpoint"] + terms["reward_force"] + terms["reward_time"] + terms["reward_distance"]
        self._outcome = outcome
        if terminated or truncated:
            self._done = True
            builder.outcome = outcome
            self._trajectory = builder.build()
        return self._observation(), float(reward), terminated, truncated, self._info(terms)

    # --- helpers ------------------------------------------------------------------------------------------
    def _advance_checkpoints(self, tip: np.ndarray, *, last: bool = False) -> int:
        """Count the next checkpoint if the tip has just passed it along the canal (at most one per physics
        step: at the action limit the tip moves 0.2 mm per step, the checkpoints are millimetres apart). The
        last one (in the cavity) only with ``last``: at the end of a control step, with the success test."""
        cps = self.anatomy.checkpoint_arclength_m
        i = self._checkpoint_index
        if i >= len(cps) or (i == len(cps) - 1) != last:
            return 0
        s, dist = self.anatomy.geometry.project(tip.reshape(1, 3))
        tol = self.config.checkpoint_tolerance_mm * 1e-3
        if not cps[i] - tol <= s[0] <= cps[i] + self.config.checkpoint_window_mm * 1e-3:
            return 0
        if dist[0] > float(self.anatomy.geometry.lumen_radius(s)[0]) + 2e-3:
            return 0  # (the lumen radius costs ~0.8 ms: only asked inside the window)
        if last and not tip_reached_cavity(self.anatomy, tip):
            return 0  # the last one, in the cavity, counts only with the success test: until then its
            # distance term keeps pulling (else an agent could stop 0.5 mm short, owing nothing)
        self._checkpoint_index += 1
        return 1

    def _distance_to_next_m(self) -> float:
        if self._checkpoint_index >= len(self.anatomy.checkpoints):
            return 0.0
        tip = self.sim.scope_pose().tip_position
        return float(np.linalg.norm(self.anatomy.checkpoints[self._checkpoint_index] - tip))

    def _observation(self) -> np.ndarray | dict[str, np.ndarray]:
        pose = self.sim.scope_pose()
        pitch, yaw = angles_from_axis(pose.axis)
        if self.observation_mode == "user":
            return user_observation(self.observation_space, self._views["observation"].frame(self.anatomy, self.sim),
                                    pose.tip_position - self.anatomy.external_os, pitch, yaw, self._last_force)
        if self._checkpoint_index < len(self.anatomy.checkpoints):
            target = self.anatomy.checkpoints[self._checkpoint_index] - pose.tip_position
        else:
            target = np.zeros(3)
        obs = np.concatenate([pose.tip_position / CM, [0.0, pitch, yaw], target / CM, self._last_force])
        return np.clip(obs, self._paper_space.low, self._paper_space.high).astype(np.float32)

    def _info(self, terms: dict[str, float]) -> dict[str, Any]:
        return {
            **terms,
            "checkpoint_index": self._checkpoint_index,
            "force_N": self._last_force.copy(),
            "outcome": self._outcome,
            "time_s": self.sim.time_s,
            "tip_position_m": self.sim.scope_pose().tip_position,
            "failure": self._failure,
            "unstable_reason": self._unstable_reason,  # why the physics blew up (outcome "unstable"), else None
            "workspace_clipped": self._workspace_clipped,  # this step's command was clipped to the workspace
        }

    def _metadata(self) -> dict[str, Any]:
        return {
            "anatomy": self.anatomy.params.to_dict(),
            "env_config": self.config.to_dict(),
            "tissue_set": self.tissue_set,  # the set this episode ran on (drawn when tissue_set is "random")
            "reward_weights": dataclasses.asdict(self.weights),
            "backend": self.backend,
            "seed": self._seed,
            "hysteroguide_version": __version__,
            "physics_dt_s": PHYSICS_DT_S,
            "workspace": self.workspace.to_dict() if self.workspace is not None else None,  # of this episode's anatomy
            "workspace_clipped_steps": 0,  # control steps whose command was clipped to it (updated as they happen)
            **({"anatomy_choice": self.anatomy_choice, "anatomy_source": self.randomization.source}
               if self.anatomy_choice is not None else {}),  # which of the randomization's choices, when drawn
        }

    @property
    def commanded_pose(self) -> tuple[np.ndarray, float, float]:
        """The commanded pose the actions integrate: tip (m, world frame), pitch and yaw (rad)."""
        return self._cmd_tip.copy(), float(self._cmd_pitch), float(self._cmd_yaw)

    @property
    def trajectory(self) -> Trajectory | None:
        """The last finished episode's record (``None`` before the first episode ends)."""
        return self._trajectory

    def current_trajectory(self) -> Trajectory:
        """The record of the episode so far (a snapshot)."""
        if self._builder is None:
            raise RuntimeError("call reset() first")
        return self._builder.build()

    def render(self):
        if self.render_mode == "endoscope":
            return self.endoscope_frame().rgb
        if self.render_mode != "rgb_array":
            return None
        from .render import render_scene

        return render_scene(self.anatomy, self.sim.node_positions(), self.sim.scope_pose(),
                            self.sim.scope.radius_m, self._checkpoint_index)

    def endoscope_frame(self):
        """The endoscope view of the current state at ``EnvConfig.camera_resolution_px``: a
        :class:`~hysteroguide.render.Frame` (RGB, metric depth), whatever the render mode."""
        return self._views["render"].frame(self.anatomy, self.sim)

    def close(self) -> None:
        for view in self._views.values():
            view.close()
        super().close()
