"""The workspace of the hand that holds the scope: where the commanded tip and the scope's axis may go.

The scope is held at the vaginal approach by a hand, or in the paper's simulator by an omega.7 haptic device
(Force Dimension; seed paper, Platform). Neither can put the tip anywhere: the hand works through the introitus,
and the device has a bounded translation and rotation range. :class:`Workspace` bounds the *commanded* pose of
:class:`~hysteroguide.envs.CervicalPassageEnv` accordingly (``EnvConfig.workspace``, on by default), and
:func:`clip_command` clips a command to it. Frame: the anatomy's world frame (origin at the external os, x along
the vaginal approach into the body, y lateral, z anterior).

**Translation: a box**, axis-aligned in the anatomy frame: the bounding box of what the task can touch, plus a
margin, each side capped at the device's stroke:

- the vagina, from the introitus, ``INTROITUS_DEPTH_MM`` = 62.7 mm before the external os, to the os, and
  ``VAGINAL_HALF_WIDTH_MM`` = 22.5 mm about the approach axis (half its widest width, 45 mm);
- the canal: the centreline from the external os to the end of the flexion bend, ± the cervix's outer radius;
- the uterus: the corpus ellipsoid (cavity plus wall), so the fundus and the wall beyond it are inside;
- ``MARGIN_MM`` = 20 mm on every side (room to push through the uterine wall: a perforation stays possible);
- capped at the omega.7's translation range, ∅160 × 110 mm: at most 160 mm along the approach and laterally (the
  cylinder's diameter: the device stands on the table, the patient lies in the lithotomy position, anterior up)
  and 110 mm anteroposteriorly (its height). A box too long loses its vaginal end first (the task is the canal and
  the cavity) but keeps ``BEHIND_OS_MM`` = 20 mm behind the os, where the scope starts; one too wide or too high
  shrinks about its middle. Only the strokes are capped: a 160 × 160 mm box has corners outside the device's
  round ∅160 mm, which we do not model.

On the default anatomy the box is x ∈ [-82.7, 72.6] mm, y ∈ [-43.5, 43.5] mm, z ∈ [-40.2, 69.8] mm (its height
capped); over the 270 anatomies of the bank (train, validation, test) its length runs from 126 to 160 mm (102
capped, still reaching at least 57.7 mm behind the os) and its height from 85 to 110 mm (138 capped).

**Rotation: pitch and yaw of the axis** (the env's Euler angles, relative to the approach axis +x). The omega.7's
wrist turns 240 × 140 × 180° (``DEVICE_ROTATION_DEG``); roll, not controlled, takes the handle's 180°, and we give
pitch the 240° joint (±120°) and yaw the 140° one (±70°) [E]: the anatomy varies in the sagittal plane (flexion
and version). An expert's shaft, laid between the chord from the os and the canal's best-fit line, could tilt up
to 84° on the steepest anatomy of the bank and 28° laterally (geometry, every anatomy); measured, the brisk and
the hesitant expert reach a pitch of 70.5° and 71.6° on the test split's steepest (uterocervical angle 92°):
±70° would clip them. The env's own pitch clip, ±1.5 rad (86°, away from the Euler angles' pole at 90°),
is tighter than the device's, so ``max_pitch_rad`` is 1.5 rad; yaw, free without the workspace, is held to ±70°.

**What it does to the env.** Each step's increment is added to the commanded pose and the result is clipped
(:func:`clip_command`); the integrator holds the clipped command, so it cannot wind up outside, and pushing outward
against a face leaves the command on the face while its other coordinates still move. A command inside comes back
unchanged, bit for bit, so an attempt that never reaches the boundary is the same with the workspace on or off;
the experts' trials stay well inside (tests/test_workspace.py). The actual tip follows the command through the
virtual coupling and may lag it by millimetres, so it can sit slightly outside.

**Observation and reward.** Every box holds the external os and its sides are at most 16 cm (x, y) and 11 cm (z)
long, so it lies within 16 cm of the os on every axis (on the bank: x ∈ [-8.3, 10.3] cm, z ∈ [-5.3, 7.6] cm), well
inside the paper observation's ±30 cm position bound (``OBS_POSITION_LIMIT_CM``): with the workspace on, the tip
position (indices 0-2) and the target vector (6-8: checkpoint minus tip, both in the box, so at most a side per
axis) cannot reach their clip. The distance term -k_d·d_c is bounded
by the workspace too: the next checkpoint lies in the box, so d_c is at most the box's diagonal plus the
coupling's lag: 20.9 cm on the default anatomy (-8.4 per step with k_d = 0.4), 25.2 cm for any box the caps allow
(-10.1). Without the workspace a policy could drive the tip 60 cm along each axis in a 20 s episode. We leave the
term unclipped: inside the workspace it is the paper's linear penalty, and a cap on it would flatten the gradient
that pulls a wandering policy back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from ..anatomy.geometry import CanalGeometry

MM = 1e-3
INTROITUS_DEPTH_MM = 62.7  # cervix to introitus, MRI n=28 ("Baseline dimensions of the human vagina", Hum Reprod;
# clinical-parameters §1) [S]: the hand holds the scope there (vaginoscopy, no speculum: §3)
VAGINAL_HALF_WIDTH_MM = 22.5  # half the vagina's widest width, 45 mm (supine MRI n=80, Luo 2016; §1) [S]; taken
# anteroposteriorly too: the distension medium opens the vagina in vaginoscopy [E]
MARGIN_MM = 20.0  # beyond what the task can touch: room to back off, and to push through the wall of the uterus
# (the coupling lags the command by 5-10 mm at 15 N; with 10 mm a scope rammed into the fundus was held against it
# at 15 N without perforating: tests/test_solid_tissue.py) [E]
DEVICE_STROKE_MM = (160.0, 160.0, 110.0)  # omega.7 translation workspace ∅160 x 110 mm, datasheet [V] (as in
# devices/mapping.py): the diameter along the approach (x) and laterally (y), the height anteroposteriorly (z) [E]
DEVICE_ROTATION_DEG = (240.0, 140.0, 180.0)  # omega.7 rotation workspace as its vendor quotes it [V] (not in
# shared/reference; quoted, not re-measured); taken as pitch, yaw, roll [E]
MAX_PITCH_RAD = 1.5  # the env's own pitch clip (cervical_passage.py), tighter than the device's ±120°
MAX_YAW_DEG = 0.5 * DEVICE_ROTATION_DEG[1]  # ±70°
BEHIND_OS_MM = 20.0  # a box capped at the device's stroke keeps this much behind the os: the scope starts 6 mm
# outside it (physics/insertion.py), the haptic device's home is 20 mm (devices/mapping.py) [E]
_CANAL_SAMPLES = 200


@dataclass(frozen=True)
class Workspace:
    """Bounds of the commanded scope pose: a box for the tip (m, anatomy frame) and the tilt ranges (rad)."""

    low_m: tuple[float, float, float]
    high_m: tuple[float, float, float]
    max_pitch_rad: float = MAX_PITCH_RAD  # |pitch| bound: elevation of the axis towards +z
    max_yaw_rad: float = math.radians(MAX_YAW_DEG)  # |yaw| bound: rotation of the axis about z, from +x

    def __post_init__(self) -> None:
        lo, hi = np.asarray(self.low_m, dtype=float), np.asarray(self.high_m, dtype=float)
        if lo.shape != (3,) or hi.shape != (3,) or not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            raise ValueError(f"Workspace low_m={self.low_m!r} and high_m={self.high_m!r} must be 3 finite numbers")
        if np.any(lo >= hi):
            raise ValueError(f"Workspace low_m={self.low_m!r} must be below high_m={self.high_m!r} on every axis")
        for name in ("max_pitch_rad", "max_yaw_rad"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not 0 < v <= math.pi:
                raise ValueError(f"Workspace.{name}={v!r} must be in (0, pi]")

    @classmethod
    def for_geometry(cls, geo: CanalGeometry) -> Workspace:
        """The box around the vagina, canal and uterus of one anatomy, capped at the device (module docstring)."""
        vag = VAGINAL_HALF_WIDTH_MM * MM
        lo = np.array([-INTROITUS_DEPTH_MM * MM, -vag, -vag])  # the vagina (the approach is +x)
        hi = np.array([0.0, vag, vag])
        canal = geo.point(np.linspace(0.0, geo.bend_end_m, _CANAL_SAMPLES))
        lo = np.minimum(lo, canal.min(axis=0) - geo.cervix_radius_m)
        hi = np.maximum(hi, canal.max(axis=0) + geo.cervix_radius_m)
        # an ellipsoid's half-extent along world axis k: sqrt(sum_i (a_i R_ik)^2), the rows of R its axes
        half = np.sqrt(((np.asarray(geo.corpus_semi_axes_m)[:, None] * geo.cavity_frame) ** 2).sum(axis=0))
        lo = np.minimum(lo, geo.cavity_centre - half) - MARGIN_MM * MM
        hi = np.maximum(hi, geo.cavity_centre + half) + MARGIN_MM * MM
        stroke = np.asarray(DEVICE_STROKE_MM) * MM
        if hi[0] - lo[0] > stroke[0]:  # too long: the vaginal end goes first, the start stays behind the os
            lo[0] = min(hi[0] - stroke[0], -BEHIND_OS_MM * MM)
            hi[0] = lo[0] + stroke[0]
        for k in (1, 2):
            if hi[k] - lo[k] > stroke[k]:
                mid = 0.5 * (lo[k] + hi[k])
                lo[k], hi[k] = mid - 0.5 * stroke[k], mid + 0.5 * stroke[k]
        return cls(tuple(float(v) for v in lo), tuple(float(v) for v in hi))  # type: ignore[arg-type]

    @property
    def size_m(self) -> np.ndarray:
        return np.asarray(self.high_m) - np.asarray(self.low_m)

    @property
    def diagonal_m(self) -> float:
        """The longest distance between two points of the box (what bounds the distance term)."""
        return float(np.linalg.norm(self.size_m))

    def margin_m(self, tip: np.ndarray) -> float:
        """Distance from ``tip`` to the nearest face of the box (negative: outside by that much on some axis)."""
        t = np.asarray(tip, dtype=float)
        return float(np.min(np.minimum(t - np.asarray(self.low_m), np.asarray(self.high_m) - t)))

    def contains(self, tip: np.ndarray, pitch: float = 0.0, yaw: float = 0.0) -> bool:
        return self.margin_m(tip) >= 0.0 and abs(pitch) <= self.max_pitch_rad and abs(yaw) <= self.max_yaw_rad

    def to_dict(self) -> dict[str, Any]:
        return {"low_m": list(self.low_m), "high_m": list(self.high_m), "max_pitch_rad": self.max_pitch_rad,
                "max_yaw_rad": self.max_yaw_rad}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Workspace:
        return cls(tuple(data["low_m"]), tuple(data["high_m"]),  # type: ignore[arg-type]
                   float(data["max_pitch_rad"]), float(data["max_yaw_rad"]))


class ClippedCommand(NamedTuple):
    tip_m: np.ndarray  # (3,) m
    pitch_rad: float
    yaw_rad: float
    clipped: bool  # whether any coordinate was outside (and so changed)


def clip_command(workspace: Workspace, tip_m: np.ndarray, pitch_rad: float, yaw_rad: float) -> ClippedCommand:
    """The commanded pose clipped to ``workspace`` coordinate by coordinate (the nearest point of the box, and of
    the tilt ranges); a command inside comes back unchanged, bit for bit."""
    tip = np.asarray(tip_m, dtype=float)
    out = np.minimum(np.maximum(tip, workspace.low_m), workspace.high_m)
    pitch = min(max(float(pitch_rad), -workspace.max_pitch_rad), workspace.max_pitch_rad)
    yaw = min(max(float(yaw_rad), -workspace.max_yaw_rad), workspace.max_yaw_rad)
    clipped = bool(np.any(out != tip)) or pitch != pitch_rad or yaw != yaw_rad
    return ClippedCommand(out, pitch, yaw, clipped)
