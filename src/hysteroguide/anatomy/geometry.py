"""Analytic geometry of the canal and cavity (SI units): centreline, lumen radius profile, checkpoints.

The canal runs straight along the cervical axis (tilted by the version angle from the vaginal approach), then
bends through the isthmus by the flexion (180° - uterocervical angle) into the axis of the corpus, where the
cavity is an ellipsoid whose lower pole meets the internal os. Everything the mesher and the physics need about
the shape is answered here, so the meshes can be checked against it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.interpolate import PchipInterpolator

from .params import AnatomyParams

MM = 1e-3
_BEND_EXTENSION_MM = 4.0  # the flexion bend continues this far into the lower uterine segment [E]
_CANAL_OVERLAP_MM = 1.0  # the cavity's lower pole sits this far inside the canal end, so the two merge [E]
_FUNNEL_MM = 4.0  # past the internal os the lumen opens (by 1 mm) over this length into the cavity [E]
_CAVITY_CHECKPOINT_FRACTION = 0.25  # last checkpoint this fraction of the cavity length past the os [E]


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


@dataclass(frozen=True)
class CanalGeometry:
    """The analytic canal: centreline as a function of arc length s (m) from the external os."""

    params: AnatomyParams
    canal_length_m: float
    version_rad: float
    flexion_turn_rad: float  # 180° - uterocervical angle; > 0 anteflexed (turns towards +z)
    bend_start_m: float
    bend_end_m: float
    cavity_semi_axes_m: tuple[float, float, float]  # along corpus axis, lateral (y), antero-posterior
    corpus_semi_axes_m: tuple[float, float, float]
    cervix_radius_m: float

    @classmethod
    def from_params(cls, p: AnatomyParams) -> CanalGeometry:
        L = p.canal_length_mm * MM
        cav = (p.cavity_length_mm / 2 * MM, p.cavity_width_mm / 2 * MM, p.cavity_depth_mm / 2 * MM)
        w = p.wall_thickness_mm * MM
        return cls(
            params=p,
            canal_length_m=L,
            version_rad=math.radians(p.version_deg),
            flexion_turn_rad=math.radians(180.0 - p.flexion_angle_deg),
            bend_start_m=L - p.isthmus_length_mm * MM,
            bend_end_m=L + _BEND_EXTENSION_MM * MM,
            cavity_semi_axes_m=cav,
            corpus_semi_axes_m=(cav[0] + w, cav[1] + w, cav[2] + w),
            cervix_radius_m=p.cervix_outer_diameter_mm / 2 * MM,
        )

    # --- centreline -------------------------------------------------------------------------------------
    def _heading(self, s: np.ndarray) -> np.ndarray:
        """Angle of the tangent in the sagittal (x-z) plane; cosine-smoothed curvature over the bend."""
        s = np.asarray(s, dtype=float)
        u = np.clip((s - self.bend_start_m) / (self.bend_end_m - self.bend_start_m), 0.0, 1.0)
        # integral of a raised-cosine curvature profile: u - sin(2 pi u)/(2 pi), from 0 to 1
        frac = u - np.sin(2 * np.pi * u) / (2 * np.pi)
        return self.version_rad + self.flexion_turn_rad * frac

    def _lateral(self, s: np.ndarray) -> np.ndarray:
        """Lateral angle of the tangent: a tortuous canal bows sideways by ``tortuosity_mm`` mid-canal.

        y(s) = A/2 (1 - cos(2 pi s / L)) over the canal, so the canal leaves the external os and reaches the internal
        os straight ahead and is offset by A in between (one lateral turn and back, as in "DRUS" courses)."""
        s = np.asarray(s, dtype=float)
        A = self.params.tortuosity_mm * MM
        L = self.canal_length_m
        slope = np.where((s > 0) & (s < L), A * np.pi / L * np.sin(2 * np.pi * np.clip(s, 0, L) / L), 0.0)
        return np.arcsin(np.clip(slope, -0.9, 0.9))

    def tangent(self, s: np.ndarray) -> np.ndarray:
        phi = self._heading(s)
        psi = self._lateral(s)
        return np.stack([np.cos(psi) * np.cos(phi), np.sin(psi), np.cos(psi) * np.sin(phi)], axis=-1)

    @functools.cached_property
    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        """Centreline tabulated every 25 µm; past its end the curve continues straight along the corpus axis."""
        grid = np.linspace(0.0, self.bend_end_m + 0.2, 8001)
        t = self.tangent(grid)
        # cumulative trapezoid of the tangent gives the curve exactly enough (25 µm panels)
        pts = np.concatenate([np.zeros((1, 3)), np.cumsum(0.5 * (t[1:] + t[:-1]) * np.diff(grid)[:, None], 0)])
        return grid, pts

    def point(self, s: np.ndarray) -> np.ndarray:
        """Centreline points at arc lengths s (may be negative: outside the external os, straight)."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        grid, pts = self._table
        out = np.empty((s.size, 3))
        inside = s >= 0
        for k in range(3):
            out[inside, k] = np.interp(s[inside], grid, pts[:, k])
        beyond = s > grid[-1]
        out[beyond] = pts[-1] + (s[beyond, None] - grid[-1]) * self.tangent(np.array([grid[-1]]))
        out[~inside] = s[~inside, None] * self.tangent(np.zeros(1))
        return out

    @functools.cached_property
    def corpus_axis(self) -> np.ndarray:
        return self.tangent(np.array([self.bend_end_m + 1.0]))[0]

    @property
    def lateral_axis(self) -> np.ndarray:
        return np.array([0.0, 1.0, 0.0])

    @functools.cached_property
    def ap_axis(self) -> np.ndarray:
        return _unit(np.cross(self.corpus_axis, self.lateral_axis))

    @functools.cached_property
    def cavity_centre(self) -> np.ndarray:
        """On the corpus axis, with the cavity's lower pole _CANAL_OVERLAP_MM before the internal os."""
        base = self.point(np.array([self.bend_end_m]))[0]
        back = self.bend_end_m - self.canal_length_m + _CANAL_OVERLAP_MM * MM
        return base + self.corpus_axis * (self.cavity_semi_axes_m[0] - back)

    @functools.cached_property
    def cavity_frame(self) -> np.ndarray:
        """Rows: corpus axis, lateral, antero-posterior."""
        return np.stack([self.corpus_axis, self.lateral_axis, self.ap_axis])

    @property
    def approach_direction(self) -> np.ndarray:
        """Direction of the vaginal approach: the scope arrives along +x."""
        return np.array([1.0, 0.0, 0.0])

    # --- lumen --------------------------------------------------------------------------------------------
    @functools.cached_property
    def _lumen_profile(self) -> PchipInterpolator:
        """The radius profile through the canal, built once (rebuilding it cost ~0.8 ms a call)."""
        p, L = self.params, self.canal_length_m
        radii = [d / 2 * MM for d in (p.external_os_diameter_mm, p.mid_canal_diameter_mm,
                                      p.internal_os_effective_diameter_mm)]
        return PchipInterpolator([0.0, 0.45 * L, L], radii)

    def lumen_radius(self, s: np.ndarray) -> np.ndarray:
        """Lumen radius (m) along the canal; fusiform, narrowest at the internal os, opening into the cavity."""
        L = self.canal_length_m
        s = np.asarray(s, dtype=float)
        r = self._lumen_profile(np.clip(s, 0.0, L))
        funnel = np.clip((s - L) / (_FUNNEL_MM * MM), 0.0, 1.0)
        return r + funnel**2 * 1.0 * MM

    def checkpoint_arclengths(self) -> np.ndarray:
        n = self.params.n_checkpoints
        L = self.canal_length_m
        canal = L * np.arange(1, n) / (n - 1)
        cavity = L + _CAVITY_CHECKPOINT_FRACTION * 2 * self.cavity_semi_axes_m[0]
        return np.append(canal, cavity)

    def cavity_level(self, points: np.ndarray) -> np.ndarray:
        """Ellipsoid level function of the cavity: < 1 inside."""
        local = (np.atleast_2d(points) - self.cavity_centre) @ self.cavity_frame.T
        return np.sum((local / np.asarray(self.cavity_semi_axes_m)) ** 2, axis=1)

    def centreline_samples(self, n: int = 200, extra_m: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Arc lengths and points from the external os to the last checkpoint (plus ``extra_m``)."""
        end = self.checkpoint_arclengths()[-1] + (extra_m if extra_m is not None else 0.0)
        s = np.linspace(0.0, end, n)
        return s, self.point(s)

    @functools.cached_property
    def _projection_samples(self) -> tuple[np.ndarray, np.ndarray]:
        """The default dense samples of :meth:`project`, taken once (~0.1 ms a call saved)."""
        return self.centreline_samples(600, extra_m=0.02)

    def project(self, points: np.ndarray, n: int = 600) -> tuple[np.ndarray, np.ndarray]:
        """Closest centreline arc length and distance for each point (dense sampling)."""
        s, c = self._projection_samples if n == 600 else self.centreline_samples(n, extra_m=0.02)
        pts = np.ascontiguousarray(np.atleast_2d(points), dtype=np.float64)
        k, d2 = _nearest_sample(pts, np.ascontiguousarray(c, dtype=np.float64))
        return s[k], np.sqrt(d2)


@njit(cache=True)
def _nearest_sample(pts: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Index of, and squared distance to, the nearest row of ``c`` for each point: the brute-force argmin of
    ``((pts[:, None] - c[None]) ** 2).sum(-1)`` with the same arithmetic in the same order (so the same ties and
    results, bit for bit), without its (N, M, 3) temporary: 15x faster on a mesh's 3000 tetrahedra."""
    n, m = pts.shape[0], c.shape[0]
    k = np.empty(n, dtype=np.int64)
    best = np.empty(n)
    for i in range(n):
        bi, bd = 0, np.inf
        for j in range(m):
            dx = pts[i, 0] - c[j, 0]
            dy = pts[i, 1] - c[j, 1]
            dz = pts[i, 2] - c[j, 2]
            d = dx * dx + dy * dy + dz * dz
            if d < bd:
                bi, bd = j, d
        k[i], best[i] = bi, bd
    return k, best
