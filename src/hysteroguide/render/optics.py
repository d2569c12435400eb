"""The endoscope's optics as numbers: field of view, fore-oblique angle, clipping, and the camera's matrices.

Pure numpy, no GL: the view frame of a scope pose and the perspective projection that the camera's shaders use,
so they can be checked without a context. Conventions (world frame as in the env: origin at the external os, x
along the vaginal approach, z anterior):

- the lens sits at the tip apex (``ScopePose.tip_position``);
- a fore-oblique optic looks ``optics_deg`` away from the shaft axis, tilted towards anterior (+z, projected
  perpendicular to the axis; -x when the axis is within 1° of z). The scope's roll is not simulated, so the
  light post is taken at 6 o'clock and the view tilts towards 12 o'clock: the direction the shaft advances in
  shows below the image centre, where clinicians keep the canal (the "6 o'clock" entry, see below);
- the image's top edge is that anterior direction, its right edge ``forward × up``; images have their origin at
  the top-left pixel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..physics.types import ScopePose

# Field of view, full angle across the (square) image. No hysteroscope-specific figure was found; a published
# 30° rigid-endoscope design uses ±40° (Acta Optica Sinica 38:0222002), labelled FOVs are often overstated
# (PMC5480555); a 0° flexible hysteroscope has 70° (PubMed 16213429). References/clinical-parameters.md §3. [S/E]
DEFAULT_FOV_DEG = 80.0
FOV_RANGE_DEG = (30.0, 120.0)  # accepted values [E]
# Office rigid optics are 30° fore-oblique (isteroscopia.it; Bradley, obgynkey "Basic equipment for diagnostic
# hysteroscopy"); lens angles on the market 0, 12, 15, 30, 70° (clinical-parameters.md §3). [S]
DEFAULT_OPTICS_DEG = 30.0
OPTICS_RANGE_DEG = (0.0, 70.0)
# The canal kept at 6 and 12 o'clock on entry (Gynecol Surg 10.1007/s10397-013-0792-6, Table 1, via
# instructor-evidence.md): the oblique view is oriented along the canal's anterior curvature. [S]
ANTERIOR = np.array([0.0, 0.0, 1.0])
RESOLUTION_RANGE_PX = (64, 256)  # issue 15: 64-256 px renders, the user observation 64-128 px
NEAR_M = 1e-5  # near clipping plane 10 µm: the lens is at the apex and tissue can touch it; the 24-bit z-buffer
# still resolves 0.1 mm at the far plane [E]
FAR_M = 0.12  # far clipping plane: beyond the whole uterus (uterine depth by sounding, os to fundus, 6-9 cm,
# sometimes ≥ 10 cm: clinical-parameters.md §1) [E]; depth is inf where nothing is hit before it


@dataclass(frozen=True)
class CameraSpec:
    """What the endoscope sees: a square image of ``resolution_px`` pixels, ``fov_deg`` across, looking
    ``optics_deg`` away from the shaft axis (0° or 30° fore-oblique optics)."""

    resolution_px: int = 128
    fov_deg: float = DEFAULT_FOV_DEG
    optics_deg: float = DEFAULT_OPTICS_DEG
    near_m: float = NEAR_M
    far_m: float = FAR_M

    def __post_init__(self) -> None:
        lo, hi = RESOLUTION_RANGE_PX
        r = self.resolution_px
        if isinstance(r, bool) or not isinstance(r, int | np.integer) or not lo <= r <= hi:
            raise ValueError(f"CameraSpec.resolution_px={r!r} must be an integer in [{lo}, {hi}]")
        for name, (a, b) in (("fov_deg", FOV_RANGE_DEG), ("optics_deg", OPTICS_RANGE_DEG)):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and a <= v <= b):
                raise ValueError(f"CameraSpec.{name}={v!r} must be a number in [{a:g}, {b:g}]")
        if not (0 < self.near_m < self.far_m and math.isfinite(self.far_m)):
            raise ValueError(f"CameraSpec near_m={self.near_m!r}, far_m={self.far_m!r} need 0 < near < far < inf")

    @property
    def focal_px(self) -> float:
        """Focal length in pixels: a point at view angle φ from the optical axis lies f·tan φ from the centre."""
        return 0.5 * self.resolution_px / math.tan(math.radians(0.5 * self.fov_deg))


@dataclass(frozen=True)
class ViewFrame:
    """The camera's position and orthonormal frame (right, up, forward) in the world, metres."""

    eye: np.ndarray
    right: np.ndarray
    up: np.ndarray
    forward: np.ndarray

    def view_matrix(self) -> np.ndarray:
        """4×4 world → view (OpenGL: the camera looks down -z, y up), row-major."""
        rot = np.stack([self.right, self.up, -self.forward])
        m = np.eye(4)
        m[:3, :3] = rot
        m[:3, 3] = -rot @ self.eye
        return m

    def pixel_of(self, point: np.ndarray, spec: CameraSpec) -> tuple[float, float, float]:
        """(row, column, depth along the view axis in m) of a world point; row 0 is the top of the image."""
        d = np.asarray(point, dtype=float) - self.eye
        z = float(d @ self.forward)
        f = spec.focal_px
        c = 0.5 * spec.resolution_px
        return c - f * float(d @ self.up) / z, c + f * float(d @ self.right) / z, z


def view_frame(pose: ScopePose, optics_deg: float) -> ViewFrame:
    """The view frame of the lens at the tip of ``pose`` with a fore-oblique angle of ``optics_deg``."""
    axis = np.asarray(pose.axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    ref = ANTERIOR if abs(float(axis @ ANTERIOR)) < math.cos(math.radians(1.0)) else np.array([-1.0, 0.0, 0.0])
    u0 = ref - (ref @ axis) * axis
    u0 /= np.linalg.norm(u0)
    t = math.radians(optics_deg)
    forward = math.cos(t) * axis + math.sin(t) * u0
    up = math.cos(t) * u0 - math.sin(t) * axis
    right = np.cross(forward, up)
    return ViewFrame(np.asarray(pose.tip_position, dtype=float).copy(), right, up, forward)


def projection_matrix(spec: CameraSpec) -> np.ndarray:
    """4×4 OpenGL perspective projection (square aspect), row-major."""
    f = 1.0 / math.tan(math.radians(0.5 * spec.fov_deg))
    n, fa = spec.near_m, spec.far_m
    return np.array([[f, 0, 0, 0], [0, f, 0, 0], [0, 0, (fa + n) / (n - fa), 2 * fa * n / (n - fa)], [0, 0, -1, 0]])
