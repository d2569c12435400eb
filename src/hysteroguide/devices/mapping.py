"""The device frame: where a handle pose lands in the anatomy, and how a world force is turned back to the hand.

Origin at the home pose, ``HOME_BEFORE_OS_M`` before the external os on the vaginal approach line (where
:class:`~hysteroguide.physics.FemTissueSim` starts the scope); +x along the approach (advance), +y the anatomy's
lateral axis, +z completing a right-handed frame. A device driver maps its own base frame onto this one once
(a rotation and an offset in the driver, see docs/haptic-bridge.md). ``motion_scale`` scales hand motion into
the scene (1: the hand moves the scope as far as it moves; the rendered force is never scaled), and positions
are clipped to a sphere of ``workspace_radius_m`` around home, so that no packet can command the scope far
outside the scene.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy
from ..physics import ScopePose

HOME_BEFORE_OS_M = 0.02  # as FemTissueSim's initial pose (physics/fem_sim.py)


def axis_from_quaternion(q) -> tuple[float, float, float]:
    """The image of +x under the unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in q)
    return (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y))


def quaternion_from_axis(axis) -> tuple[float, float, float, float]:
    """The shortest rotation (w, x, y, z) taking +x onto ``axis`` (what a simulated handle reports)."""
    d = np.asarray(axis, dtype=float)
    d = d / np.linalg.norm(d)
    w, x, y, z = 1.0 + d[0], 0.0, -d[2], d[1]  # (1 + x̂·d, x̂ × d), normalised below
    n = math.sqrt(w * w + y * y + z * z)
    if n < 1e-9:  # d = -x̂: half a turn about z
        return (0.0, 0.0, 0.0, 1.0)
    return (w / n, x / n, y / n, z / n)


@dataclass(frozen=True)
class DeviceMapping:
    """Device frame <-> world frame for one anatomy."""

    origin_m: np.ndarray  # (3,) world position of the device origin (home tip)
    frame: np.ndarray  # (3, 3) columns: the device's x, y, z axes in world coordinates
    motion_scale: float = 1.0
    workspace_radius_m: float = 0.1

    @classmethod
    def for_anatomy(cls, anatomy: Anatomy, *, motion_scale: float = 1.0,
                    workspace_radius_m: float = 0.1) -> DeviceMapping:
        geo = anatomy.geometry
        a = np.asarray(geo.approach_direction, dtype=float)
        lat = np.asarray(geo.lateral_axis, dtype=float)
        lat = lat - a * float(a @ lat)
        lat /= np.linalg.norm(lat)
        frame = np.column_stack([a, lat, np.cross(a, lat)])
        return cls(np.asarray(anatomy.external_os, dtype=float) - HOME_BEFORE_OS_M * a, frame,
                   motion_scale, workspace_radius_m)

    def home_pose(self) -> ScopePose:
        return ScopePose.make(self.origin_m, self.frame[:, 0])

    def to_world(self, position_m, quaternion) -> ScopePose:
        """The commanded scope pose of a handle pose (device frame, clipped to the workspace). Plain float
        arithmetic: it runs for every datagram of the 1 kHz loop (numpy's per-call cost was most of its time)."""
        px, py, pz = (float(v) for v in position_m)
        n = math.sqrt(px * px + py * py + pz * pz)
        k = self.motion_scale * (min(1.0, self.workspace_radius_m / n) if n > 0 else 1.0)
        ax, ay, az = axis_from_quaternion(quaternion)
        na = math.sqrt(ax * ax + ay * ay + az * az)
        f, o = self.rows, self.origin
        tip = [o[i] + k * (f[i][0] * px + f[i][1] * py + f[i][2] * pz) for i in range(3)]
        axis = [(f[i][0] * ax + f[i][1] * ay + f[i][2] * az) / na for i in range(3)]
        return ScopePose(np.array(tip), np.array(axis))

    @functools.cached_property
    def rows(self) -> tuple:
        """``frame`` as nested tuples of floats (row i: world axis i in device coordinates)."""
        return tuple(tuple(float(v) for v in row) for row in self.frame)

    @functools.cached_property
    def origin(self) -> tuple:
        return tuple(float(v) for v in self.origin_m)

    def to_device(self, pose: ScopePose) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """The handle pose that commands ``pose`` (inverse of :meth:`to_world` inside the workspace sphere)."""
        p = self.frame.T @ (np.asarray(pose.tip_position) - self.origin_m) / self.motion_scale
        return p, quaternion_from_axis(self.frame.T @ np.asarray(pose.axis))

    def force_to_device(self, force_world) -> np.ndarray:
        return self.frame.T @ np.asarray(force_world, dtype=float)
