"""The small vocabulary every tissue backend speaks: scope pose and parameters, step result, the protocol."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

from ..anatomy import Anatomy

PHYSICS_DT_S = 1.0 / 150.0  # the paper's SOFA physics loop ran at ~150 Hz (seed paper, Simulation Platform)


class SimulationUnstable(RuntimeError):
    """The physics produced non-finite or runaway values; the state is no longer meaningful."""


class ScopePose(NamedTuple):
    """Pose of the rigid, axisymmetric scope: distal tip apex (m, world) and unit axis pointing distally."""

    tip_position: np.ndarray
    axis: np.ndarray

    @classmethod
    def make(cls, tip_position: np.ndarray, axis: np.ndarray) -> ScopePose:
        a = np.asarray(axis, dtype=float)
        n = float(np.linalg.norm(a))
        if not math.isfinite(n) or n < 1e-12:
            raise ValueError(f"scope axis {axis!r} must be a finite non-zero vector")
        tip = np.asarray(tip_position, dtype=float).reshape(3)
        if not np.all(np.isfinite(tip)):
            raise ValueError(f"scope tip position {tip_position!r} must be finite")
        return cls(tip.copy(), a.reshape(3) / n)


@dataclass(frozen=True)
class ScopeParams:
    """The rigid hysteroscope and its virtual coupling to the commanded (haptic-device) pose."""

    outer_diameter_m: float = 5.0e-3  # diagnostic sheath 5 mm OD (Bradley, obgynkey) [S]
    shaft_length_m: float = 0.09  # modelled shaft behind the tip: canal + vaginal part [E]
    mass_kg: float = 0.05  # virtual tool mass of the coupling [E]
    coupling_stiffness_n_m: float = 2000.0  # virtual coupling; omega.7 renders up to 14.5 N/mm [E]
    coupling_damping_ns_m: float = 20.0  # ~critical for mass and stiffness above: 2 sqrt(k m) [D]
    rotational_stiffness_nm_rad: float = 2.0  # [E] 1 N at 50 mm lever -> 1.4° lag
    rotational_damping_nms_rad: float = 0.03  # ~critical with the inertia below [D]
    rotational_inertia_kg_m2: float = 1.2e-4  # m (L/2)^2 / 3 of the shaft about the tip [D]

    @property
    def radius_m(self) -> float:
        return 0.5 * self.outer_diameter_m

    def __post_init__(self) -> None:
        for name in ("outer_diameter_m", "shaft_length_m", "mass_kg", "coupling_stiffness_n_m",
                     "rotational_stiffness_nm_rad", "rotational_inertia_kg_m2"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"ScopeParams.{name}={v!r} must be a positive number")
        if not 1e-3 <= self.outer_diameter_m <= 12e-3:
            raise ValueError(f"ScopeParams.outer_diameter_m={self.outer_diameter_m} must be in [0.001, 0.012] m")


class StepResult(NamedTuple):
    time_s: float
    force_n: np.ndarray  # (3,) force of the tissue on the scope, world frame
    tip_position: np.ndarray  # (3,) actual tip apex
    axis: np.ndarray  # (3,) actual axis
    max_penetration_m: float  # deepest point of the collision surface inside the scope after the step
    n_contacts: int
    tip_force_n: float = 0.0  # normal force on the tip hemisphere within 60° of the axis (failure criterion)
    tissue_depth_m: float = 0.0  # deepest point of the scope's distal 10 mm inside the tissue volume
    failure: Any = None  # the episode's TissueFailure once one has fired (backends without it: None)
    min_volume_ratio: float = 1.0  # smallest V/V0 of the tetrahedra at an active contact (< 0: inverted)


@runtime_checkable
class TissueSim(Protocol):
    """A tissue backend: the same anatomy, a scope driven through a virtual coupling, the force every step."""

    anatomy: Anatomy
    scope: ScopeParams
    dt: float

    @property
    def time_s(self) -> float: ...

    def reset(self, pose: ScopePose) -> None: ...

    def step(self, command: ScopePose) -> StepResult: ...

    def scope_pose(self) -> ScopePose: ...

    def node_positions(self) -> np.ndarray: ...
