"""Scope–lumen contact as constraints with Coulomb friction, solved on the exact Delassus operator.

Each collision-surface vertex p_i (bound barycentrically to a tetrahedron) must stay outside the scope capsule:
g_i = |p_i - c_i| - r >= 0, c_i the closest point on the scope axis. Per candidate (gap below a margin) the
rows are the normal n_i and two tangents (along the shaft and around it). With the implicit tissue matrix A
factorised once, the compliance A^-1 of every node a collision vertex can move is precomputed, so the
Delassus operator W = G A^-1 G^T + G_s M_s^-1 G_s^T (scope coupling included) is exact each step. The mixed
complementarity problem u = dt W lam + b, 0 <= u_n ⊥ lam_n >= 0, |lam_t| <= mu lam_n (stick when inside the
cone) is solved by projected block Gauss-Seidel, warm-started per vertex from the previous step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _fem_kernels as kern
from .fem import CorotationalFEM
from .types import ScopeParams

CONTACT_MARGIN_M = 0.05e-3  # candidates: closer than this plus 2x what the scope swept in the last step
PENETRATION_TOLERANCE_M = 2e-6  # a step leaving a vertex deeper than this is re-solved with a wider margin
PGS_MAX_SWEEPS = 50
PGS_TOLERANCE = 1e-4  # relative change of the multipliers: forces to ~1e-4 N (1e-5 with 150 sweeps gave
# the same cohort medians to 4 digits and was 15 % slower)


@dataclass
class ContactSolution:
    vertices: np.ndarray  # (k,) collision-vertex indices
    frames: np.ndarray  # (k, 3, 3) rows: normal (out of the scope), shaft tangent, circumferential tangent
    levers: np.ndarray  # (k, 3) contact point on the scope minus the scope reference point
    forces: np.ndarray  # (k, 3) multipliers along the frame rows: force ON the tissue, N
    sweeps: int

    @property
    def n_active(self) -> int:
        return int(np.count_nonzero(self.forces[:, 0] > 0.0))

    def force_on_scope(self) -> np.ndarray:
        return -np.einsum("ka,kar->r", self.forces, self.frames) if len(self.vertices) else np.zeros(3)

    def torque_on_scope(self) -> np.ndarray:
        if not len(self.vertices):
            return np.zeros(3)
        f = np.einsum("ka,kar->kr", self.forces, self.frames)
        return -np.cross(self.levers, f).sum(0)


class ScopeContact:
    """Detection and solution of the contact between the scope and the collision surface."""

    def __init__(self, fem: CorotationalFEM, scope: ScopeParams, friction: float) -> None:
        anat = fem.anatomy
        self.fem = fem
        self.scope = scope
        self.mu = float(friction)
        self.tet_index = np.ascontiguousarray(anat.collision.tet_index, dtype=np.int64)
        self.weights = np.ascontiguousarray(anat.collision.weights, dtype=np.float64)
        self.vertex_nodes = fem.tets[self.tet_index]  # (V, 4)
        self.contact_nodes = np.unique(self.vertex_nodes)
        self._local = np.full(len(fem.rest), -1, dtype=np.int64)
        self._local[self.contact_nodes] = np.arange(len(self.contact_nodes))
        self.compliance = fem.compliance(self.contact_nodes)  # (3nc, 3nc)
        self.points = np.zeros((len(self.tet_index), 3))
        self.gaps = np.zeros(len(self.tet_index))
        self._closest_t = np.zeros(len(self.tet_index))
        self._warm = np.zeros((len(self.tet_index), 3))
        self._slot = np.full(len(fem.rest), -1, dtype=np.int64)

    def reset(self) -> None:
        self._warm[:] = 0.0

    def update_gaps(self, x: np.ndarray, centre: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Map the collision vertices onto ``x`` and measure their gaps to the capsule."""
        kern.map_points(x, self.fem.tets, self.tet_index, self.weights, self.points)
        kern.capsule_gaps(self.points, centre, axis, self.scope.shaft_length_m, self.scope.radius_m,
                          self.gaps, self._closest_t)
        return self.gaps

    def candidates(self, v: np.ndarray, w: np.ndarray, axis: np.ndarray, margin: float) -> np.ndarray:
        """Vertices closer than ``margin`` plus twice what the scope surface beside them sweeps in a step
        for the rigid motion (v, w) about the tip centre."""
        return kern.select_candidates(self.gaps, self._closest_t, axis, v, w, margin, self.fem.dt)

    def trial_gaps(self, x: np.ndarray, centre: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Gaps for a trial state, leaving the committed points and gaps untouched until :meth:`commit_trial`."""
        pts = np.empty_like(self.points)
        gaps = np.empty_like(self.gaps)
        closest = np.empty_like(gaps)
        kern.map_points(x, self.fem.tets, self.tet_index, self.weights, pts)
        kern.capsule_gaps(pts, centre, axis, self.scope.shaft_length_m, self.scope.radius_m, gaps, closest)
        self._trial = (pts, gaps, closest)
        return gaps

    def commit_trial(self) -> np.ndarray:
        """Adopt the last trial state's points and gaps (the state the step committed)."""
        self.points, self.gaps, self._closest_t = self._trial
        return self.gaps

    def solve(self, v_nodes: np.ndarray, centre: np.ndarray, axis: np.ndarray, v_scope: np.ndarray,
              w_scope: np.ndarray, mass_eff: float, inertia_eff: float, cand: np.ndarray) -> ContactSolution:
        """Contact forces for the step, given unconstrained velocities (gaps from ``update_gaps``) and the
        candidate vertices."""
        dt = self.fem.dt
        k = len(cand)
        if k == 0:
            self._warm[:] = 0.0
            return ContactSolution(cand, np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros((0, 3)), 0)
        frames, levers, W, b = kern.assemble_contact(
            cand, self.points, self._closest_t, self.gaps, centre, axis, self.scope.radius_m, self.vertex_nodes,
            self.weights, self._local, self.compliance, v_nodes, v_scope, w_scope, 1.0 / mass_eff,
            1.0 / inertia_eff, dt, self._slot)
        lam = np.ascontiguousarray(self._warm[cand].ravel())
        sweeps = kern.pgs_friction(W, b, self.mu, lam, PGS_MAX_SWEEPS,
                                   PGS_TOLERANCE)
        forces = lam.reshape(k, 3)
        self._warm[:] = 0.0
        self._warm[cand] = forces
        return ContactSolution(cand, frames, levers, forces, sweeps)

    def nodal_forces(self, sol: ContactSolution) -> np.ndarray:
        """Contact forces on the tissue nodes (N, 3)."""
        f = np.zeros_like(self.fem.rest)
        if len(sol.vertices):
            fv = np.einsum("ka,kar->kr", sol.forces, sol.frames)
            contrib = self.weights[sol.vertices][:, :, None] * fv[:, None, :]
            np.add.at(f, self.vertex_nodes[sol.vertices].ravel(), contrib.reshape(-1, 3))
        return f
