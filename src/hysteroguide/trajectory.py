"""`Trajectory`: one record per attempt (agent, expert or trainee), the only input of metrics and reports.

Physics-rate arrays (150 Hz): time, commanded and actual scope tip position and axis, force vector of the tissue
on the scope, and the index of the next checkpoint. Control-rate arrays: the time each action was applied and
the action. Plus the outcome and free metadata (anatomy, env config, seed, package version). Saved as one
``.npz`` whose ``metadata_json`` entry holds the JSON metadata; writes are atomic.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import __version__
from ._io import json_default, savez

OUTCOMES = ("success", "unsafe_force", "perforation", "false_passage", "unstable", "time_limit", "running", "aborted")
FAILURE_OUTCOMES = ("perforation", "false_passage")  # tissue failure: the complications training prevents
_PHYSICS_FIELDS = ("time_s", "command_tip_m", "command_axis", "tip_m", "axis", "force_n", "checkpoint_index")
_CONTROL_FIELDS = ("action_time_s", "actions")


class TrajectoryError(ValueError):
    """A trajectory file is missing, corrupt or inconsistent."""


@dataclass(frozen=True)
class Trajectory:
    time_s: np.ndarray  # (n,) s since the start of the attempt
    command_tip_m: np.ndarray  # (n, 3) commanded tip (haptic device / policy set-point)
    command_axis: np.ndarray  # (n, 3)
    tip_m: np.ndarray  # (n, 3) actual tip apex
    axis: np.ndarray  # (n, 3) actual distal axis
    force_n: np.ndarray  # (n, 3) force of the tissue on the scope
    checkpoint_index: np.ndarray  # (n,) int: checkpoints reached so far (index of the next one)
    action_time_s: np.ndarray  # (m,)
    actions: np.ndarray  # (m, a)
    outcome: str
    metadata: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = len(self.time_s)
        for name in _PHYSICS_FIELDS:
            if len(getattr(self, name)) != n:
                raise TrajectoryError(f"Trajectory.{name} has {len(getattr(self, name))} rows, time_s has {n}")
        if len(self.action_time_s) != len(self.actions):
            raise TrajectoryError("Trajectory.actions and action_time_s differ in length")
        if self.outcome not in OUTCOMES:
            raise TrajectoryError(f"Trajectory.outcome={self.outcome!r} must be one of {', '.join(OUTCOMES)}")

    @property
    def n_steps(self) -> int:
        return len(self.time_s)

    @property
    def success(self) -> bool:
        return self.outcome == "success"

    @property
    def dt(self) -> float:
        return float(np.median(np.diff(self.time_s))) if self.n_steps > 1 else float("nan")

    @property
    def force_magnitude_n(self) -> np.ndarray:
        return np.linalg.norm(self.force_n, axis=1)

    def arrays(self) -> dict[str, np.ndarray]:
        return {name: getattr(self, name) for name in _PHYSICS_FIELDS + _CONTROL_FIELDS}

    def save(self, path: str | Path) -> Path:
        meta = {"outcome": self.outcome, "hysteroguide_version": __version__, **self.metadata}
        return savez(path, metadata_json=np.array(json.dumps(meta, default=json_default)), **self.arrays())

    @classmethod
    def load(cls, path: str | Path) -> Trajectory:
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                arrays = {k: data[k] for k in data.files}
        except FileNotFoundError:
            raise TrajectoryError(f"{path}: file not found") from None
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
            raise TrajectoryError(f"{path}: not a readable trajectory file ({exc})") from None
        missing = [k for k in (*_PHYSICS_FIELDS, *_CONTROL_FIELDS, "metadata_json") if k not in arrays]
        if missing:
            raise TrajectoryError(f"{path}: not a trajectory file (missing {', '.join(missing)})")
        try:
            meta = json.loads(str(arrays.pop("metadata_json")))
        except json.JSONDecodeError as exc:
            raise TrajectoryError(f"{path}: corrupt metadata ({exc})") from None
        outcome = meta.pop("outcome", "aborted")
        try:
            return cls(**{k: arrays[k] for k in (*_PHYSICS_FIELDS, *_CONTROL_FIELDS)}, outcome=outcome, metadata=meta)
        except TrajectoryError as exc:
            raise TrajectoryError(f"{path}: {exc}") from None


class TrajectoryBuilder:
    """Accumulates one attempt step by step (used by the environment and by recorders)."""

    def __init__(self, metadata: dict[str, Any] | None = None) -> None:
        self.metadata = dict(metadata or {})
        self._phys: dict[str, list] = {k: [] for k in _PHYSICS_FIELDS}
        self._ctrl: dict[str, list] = {k: [] for k in _CONTROL_FIELDS}
        self.outcome = "running"

    def add_physics_step(self, time_s: float, command_tip: np.ndarray, command_axis: np.ndarray,
                         tip: np.ndarray, axis: np.ndarray, force: np.ndarray, checkpoint_index: int) -> None:
        for key, value in zip(_PHYSICS_FIELDS, (time_s, command_tip, command_axis, tip, axis, force,
                                                checkpoint_index), strict=True):
            self._phys[key].append(np.array(value, copy=True))

    def amend_checkpoint_index(self, checkpoint_index: int) -> None:
        """Set the checkpoint count of the last physics step recorded (a checkpoint judged at the end of a
        control step, after its physics steps were recorded)."""
        self._phys["checkpoint_index"][-1] = np.array(checkpoint_index, copy=True)

    def add_action(self, time_s: float, action: np.ndarray) -> None:
        self._ctrl["action_time_s"].append(float(time_s))
        self._ctrl["actions"].append(np.array(action, dtype=np.float64, copy=True))

    def build(self) -> Trajectory:
        def stack(values: list, shape: tuple[int, ...], dtype: type = np.float64) -> np.ndarray:
            return np.asarray(values, dtype=dtype).reshape((-1, *shape))

        n_act = self._ctrl["actions"][0].shape[0] if self._ctrl["actions"] else 0
        return Trajectory(
            time_s=stack(self._phys["time_s"], ()),
            command_tip_m=stack(self._phys["command_tip_m"], (3,)),
            command_axis=stack(self._phys["command_axis"], (3,)),
            tip_m=stack(self._phys["tip_m"], (3,)),
            axis=stack(self._phys["axis"], (3,)),
            force_n=stack(self._phys["force_n"], (3,)),
            checkpoint_index=stack(self._phys["checkpoint_index"], (), np.int64),
            action_time_s=stack(self._ctrl["action_time_s"], ()),
            actions=stack(self._ctrl["actions"], (n_act,)),
            outcome=self.outcome,
            metadata=self.metadata,
        )
