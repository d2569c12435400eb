"""Scope–tissue contact as constraints with Coulomb friction, solved on the exact Delassus operator.

The collision surface (:mod:`.surface`: the lumen and the outer surface) must stay outside the scope capsule.
Its features are vertices, edge interiors and face interiors (faces against the tip hemisphere), so the
capsule–triangle distance is exact and the rounded tip cannot slip between vertices (issue 18; the design in
``shared/reference/contact-no-tunnelling.md`` §5). Each feature's closest surface point is a barycentric
combination of at most 3 collision vertices, each bound to a tetrahedron, so a row touches at most 12 nodes:
g = |p - c| - r (+ the faceting tolerance of edges and faces) >= 0, c the closest point on the scope axis. Per
candidate (gap below a margin) the rows are the normal and two tangents (along the shaft and around it). With
the implicit tissue matrix A factorised once, the compliance A^-1 of every node a collision vertex can move is
precomputed, so the Delassus operator W = G A^-1 G^T + G_s M_s^-1 G_s^T (scope coupling included) is exact each
step. The mixed complementarity problem u = dt W lam + b, 0 <= u_n ⊥ lam_n >= 0, |lam_t| <= mu lam_n (stick
inside the cone) is solved by projected block Gauss-Seidel, warm-started per feature from the previous step.
W is left factored (the kernel's ``pgs_friction``): u is kept as b + G z + J_s y with z = dt A^-1 G^T lam on the
few nodes the rows touch, so a step costs the contact set's rows, not the (3k)^2 entries of W (k candidates:
60-640 in a novice's passage, 3-13 of them in contact).

Candidates cover the motion of a step: a feature is in the solve when its gap is below a margin plus twice
what the scope surface beside it and the feature's own vertices moved in the last step (§5b).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _contact_kernels as ck
from . import _detect_kernels as dk
from . import _fem_kernels as kern
from .fem import CorotationalFEM
from .surface import CollisionSurface, build_collision_surface
from .types import ScopeParams

CONTACT_MARGIN_M = 0.05e-3  # candidates: closer than this plus 2x what scope and tissue moved in the last step
PENETRATION_TOLERANCE_M = 2e-6  # a step leaving a feature deeper than this is re-solved with a wider margin
DETECTION_CULL_M = 5e-3  # features farther than this beyond their vertices' reach are not measured [E]
TIP_CONE_COS = 0.5  # tip force: rows on the tip hemisphere within 60° of the axis (design §5e) [E]
FRICTION_REFERENCE_SPEED_M_S = 5e-3  # v_ref of the optional mu(v) (tissue-viscoelasticity.md §4.2) [E]
FRICTION_SPEED_CLIP = (0.5, 2.0)  # mu(v) stays within [0.5, 2] mu_ref (tissue-viscoelasticity.md §4.2) [E]
PGS_MAX_SWEEPS = 50
PGS_TOLERANCE = 1e-4  # relative change of the multipliers: forces to ~1e-4 N (1e-5 with 150 sweeps gave
# the same cohort medians to 4 digits and was 15 % slower)


@dataclass
class ContactSolution:
    features: np.ndarray  # (k,) feature ids (vertices, then edges, then faces; see surface.py)
    nodes: np.ndarray  # (k, 12) tissue nodes each row's surface point is bound to
    weights: np.ndarray  # (k, 12) their weights (0 in unused slots)
    closest_t: np.ndarray  # (k,) closest axis point, m behind the tip centre (0: the tip hemisphere)
    frames: np.ndarray  # (k, 3, 3) rows: normal (out of the scope), shaft tangent, circumferential tangent
    levers: np.ndarray  # (k, 3) contact point on the scope minus the scope reference point
    forces: np.ndarray  # (k, 3) multipliers along the frame rows: force ON the tissue, N
    sweeps: int

    @property
    def n_active(self) -> int:
        """Features carrying a normal force (a feature with rows in both passes of a step counts once)."""
        return len(np.unique(self.features[self.forces[:, 0] > 0.0]))

    def joined(self, other: ContactSolution) -> ContactSolution:
        """This solution and a projection pass's (:meth:`ScopeContact.project`) as one set of rows: forces,
        torques and the scatter onto the tissue are sums over the rows."""
        if not len(other.features):
            return self
        return ContactSolution(*(np.concatenate([getattr(self, f), getattr(other, f)]) for f in
                                 ("features", "nodes", "weights", "closest_t", "frames", "levers", "forces")),
                               self.sweeps + other.sweeps)

    def force_on_scope(self) -> np.ndarray:
        return -np.einsum("ka,kar->r", self.forces, self.frames) if len(self.features) else np.zeros(3)

    def torque_on_scope(self) -> np.ndarray:
        if not len(self.features):
            return np.zeros(3)
        f = np.einsum("ka,kar->kr", self.forces, self.frames)
        r = self.levers  # sum of r x f, written out (np.cross costs ~25 µs of overhead per call)
        return -np.array([(r[:, 1] * f[:, 2] - r[:, 2] * f[:, 1]).sum(), (r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]).sum(),
                          (r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]).sum()])

    def tip_normal_force(self, axis: np.ndarray) -> float:
        """Sum of the normal forces on the tip hemisphere within 60° of the axis (N): the load that could
        break the tissue ahead of the scope."""
        if not len(self.features):
            return 0.0
        ahead = (self.closest_t <= 0.0) & (self.frames[:, 0] @ axis >= TIP_CONE_COS)
        return float(self.forces[ahead, 0].sum())


def _empty_solution() -> ContactSolution:
    return ContactSolution(np.zeros(0, dtype=np.int64), np.zeros((0, 12), dtype=np.int64), np.zeros((0, 12)),
                           np.zeros(0), np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros((0, 3)), 0)


@dataclass
class _Detection:
    points: np.ndarray  # (V, 3) collision vertices mapped onto the tissue
    gap: np.ndarray  # (n_features,)
    close_t: np.ndarray
    velocity: np.ndarray  # (V, 3) of the collision vertices
    edge_s: np.ndarray
    face_b: np.ndarray
    crossings: int
    deepest: float = 0.0  # deepest surface point inside the scope, faceting tolerance included (m, >= 0)


class ScopeContact:
    """Detection and solution of the contact between the scope and the collision surface."""

    def __init__(self, fem: CorotationalFEM, scope: ScopeParams, friction: float,
                 surface: CollisionSurface | None = None, *, friction_speed_exponent: float = 0.0) -> None:
        self.fem = fem
        self.scope = scope
        self.mu = float(friction)
        self.pgs_max_sweeps, self.pgs_tolerance = PGS_MAX_SWEEPS, PGS_TOLERANCE  # a converged reference tightens them
        self.friction_speed_exponent = float(friction_speed_exponent)
        self.surface = surface or build_collision_surface(fem.anatomy, scope.radius_m)
        s = self.surface
        self.tet_index = s.vertex_tet
        self.weights = s.vertex_weights
        self.vertex_nodes = np.ascontiguousarray(fem.tets[self.tet_index])  # (V, 4)
        self.contact_nodes = np.unique(self.vertex_nodes)
        self._local = np.full(len(fem.rest), -1, dtype=np.int64)
        self._local[self.contact_nodes] = np.arange(len(self.contact_nodes))
        # A^-1 rows of the contact nodes (3nc x 3N, ~37 MB at paper scale): the contact solve reads its
        # contact blocks, and the tissue's response to contact forces is a product with it instead of a second
        # sparse back-substitution per step (issue 16: 2.3 -> ~0.3 ms)
        self.compliance = fem.compliance_rows(self.contact_nodes)
        self._response = np.zeros(3 * len(fem.rest))
        nf = s.n_features
        self._warm = np.zeros((nf, 3))
        self._warm_ids = np.zeros(0, dtype=np.int64)
        self._slot = np.full(len(fem.rest), -1, dtype=np.int64)
        self.state = self._detect(fem.x, fem.v, np.zeros(3), np.array([1.0, 0.0, 0.0]))
        self._trial = self.state

    def friction_at(self, speed_m_s: float) -> float:
        """mu at a scope speed: Coulomb ``mu`` (rate-independent, the default), or with the sensitivity option
        mu(v) = mu (v / v_ref)^m clipped to [0.5, 2] mu (tissue-viscoelasticity.md §4.2)."""
        m = self.friction_speed_exponent
        if m == 0.0:
            return self.mu
        ratio = max(float(speed_m_s), 1e-9) / FRICTION_REFERENCE_SPEED_M_S
        lo, hi = FRICTION_SPEED_CLIP
        return self.mu * min(max(ratio**m, lo), hi)

    def reset(self) -> None:
        self._warm[:] = 0.0
        self._warm_ids = np.zeros(0, dtype=np.int64)

    def _detect(self, x: np.ndarray, v_nodes: np.ndarray, centre: np.ndarray, axis: np.ndarray) -> _Detection:
        s = self.surface
        nv = s.n_vertices
        pts = np.empty((nv, 3))
        vel = np.empty((nv, 3))
        kern.map_points(x, self.fem.tets, self.tet_index, self.weights, pts)
        kern.map_points(v_nodes, self.fem.tets, self.tet_index, self.weights, vel)
        n = s.n_features
        det = _Detection(pts, np.empty(n), np.empty(n), vel, np.empty(len(s.edges)),
                         np.empty((len(s.triangles), 2)), 0)
        crossings, deepest = dk.detect_features(
            pts, s.edges, s.triangles, s.edge_tolerance_m, s.face_tolerance_m, s.edge_reach_m, s.face_reach_m,
            centre, axis, self.scope.shaft_length_m, self.scope.radius_m, DETECTION_CULL_M, det.gap, det.close_t,
            det.edge_s, det.face_b)
        det.crossings, det.deepest = int(crossings), float(deepest)
        return det

    def update_gaps(self, x: np.ndarray, centre: np.ndarray, axis: np.ndarray,
                    v_nodes: np.ndarray | None = None) -> np.ndarray:
        """Map the collision surface onto ``x`` and measure its features' gaps to the capsule."""
        self.state = self._detect(x, self.fem.v if v_nodes is None else v_nodes, centre, axis)
        return self.state.gap

    def candidates(self, v: np.ndarray, w: np.ndarray, axis: np.ndarray, margin: float) -> np.ndarray:
        """Features closer than ``margin`` plus twice what the scope surface beside them (rigid motion (v, w)
        about the tip centre) moves relative to their vertices in a step."""
        st = self.state
        return dk.select_candidates(st.gap, st.close_t, st.velocity, self.surface.edges, self.surface.triangles,
                                    axis, v, w, margin, self.fem.dt)

    def trial_gaps(self, x: np.ndarray, v_nodes: np.ndarray, centre: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Gaps for a trial state, leaving the committed state untouched until :meth:`commit_trial`."""
        self._trial = self._detect(x, v_nodes, centre, axis)
        return self._trial.gap

    def commit_trial(self) -> np.ndarray:
        """Adopt the last trial state (the state the step committed)."""
        self.state = self._trial
        return self.state.gap

    def max_penetration(self) -> float:
        """Deepest point of the collision surface inside the scope (m, >= 0), faceting tolerance included."""
        return self.state.deepest

    @property
    def axis_crossings(self) -> int:
        """How many collision triangles the scope axis crosses in the committed state (0 unless tunnelled)."""
        return self.state.crossings

    def solve(self, v_nodes: np.ndarray, centre: np.ndarray, axis: np.ndarray, v_scope: np.ndarray,
              w_scope: np.ndarray, mass_eff: float, inertia_eff: float, cand: np.ndarray) -> ContactSolution:
        """Contact forces for the step, given unconstrained velocities (committed detection) and the
        candidate features."""
        k = len(cand)
        if k == 0:
            self._warm[self._warm_ids] = 0.0
            self._warm_ids = cand
            return _empty_solution()
        lam = np.ascontiguousarray(self._warm[cand].ravel())
        mu = self.friction_at(float(np.linalg.norm(v_scope)))
        sol = self._solve_rows(self.state, cand, v_nodes, centre, axis, v_scope, w_scope, mass_eff, inertia_eff,
                               mu, lam)
        self._warm[self._warm_ids] = 0.0  # only the last step's candidates hold a warm start
        self._warm[cand] = sol.forces
        self._warm_ids = cand
        return sol

    def project(self, centre: np.ndarray, axis: np.ndarray, mass_eff: float, inertia_eff: float,
                margin: float) -> ContactSolution:
        """A projection pass on the trial state (:meth:`trial_gaps`): normal impulses (no friction) that push
        the features closer than ``margin`` back to a gap >= 0, linearised where they are now. The first solve
        is linearised at the start of the step; when a step moves or turns the surface under the scope by a
        large part of a millimetre (a stiff viscoelastic wall at 30 mm/s, a face whose closest point only
        becomes interior during the step) that linearisation leaves a feature inside; this pass, as the
        post-stabilisation of constraint solvers, corrects it with the same Delassus operator. The impulses
        are velocity corrections with the step's other forces (they are reported in the contact force)."""
        st = self._trial
        cand = np.flatnonzero(st.gap < margin)
        if not len(cand):
            return _empty_solution()
        zero = np.zeros(3)
        return self._solve_rows(st, cand, np.zeros(self.fem.x.shape), centre, axis,
                                zero, zero, mass_eff, inertia_eff, 0.0, np.zeros(3 * len(cand)))

    def _solve_rows(self, st: _Detection, cand: np.ndarray, v_nodes: np.ndarray, centre: np.ndarray,
                    axis: np.ndarray, v_scope: np.ndarray, w_scope: np.ndarray, mass_eff: float,
                    inertia_eff: float, mu: float, lam: np.ndarray) -> ContactSolution:
        s = self.surface
        nodes, w, pt, ct, cg = ck.gather_rows(cand, st.points, st.gap, st.close_t, s.edges, s.triangles,
                                              st.edge_s, st.face_b, self.vertex_nodes, self.weights)
        frames, levers, b, js, rnodes, gidx, gcoef, cnt = ck.contact_rows(
            nodes, w, pt, ct, cg, centre, axis, self.scope.radius_m, v_nodes, v_scope, w_scope, 1.0 / mass_eff,
            1.0 / inertia_eff, self.fem.dt, self._slot)
        sweeps = ck.pgs_friction(self.compliance, self._local, rnodes, js, gidx, gcoef, cnt, b, self.fem.dt, mu, lam,
                                 self.pgs_max_sweeps, self.pgs_tolerance)
        return ContactSolution(cand, nodes, w, ct, frames, levers, lam.reshape(len(cand), 3), sweeps)

    def nodal_forces(self, sol: ContactSolution) -> np.ndarray:
        """Contact forces on the tissue nodes (N, 3)."""
        f = np.zeros_like(self.fem.rest)
        if len(sol.features):
            ck.scatter_forces(sol.nodes, sol.weights, sol.forces, sol.frames, f)
        return f

    def tissue_response(self, sol: ContactSolution) -> np.ndarray:
        """A^-1 (contact forces on the tissue nodes), (N, 3): the tissue's velocity change per unit dt."""
        ck.compliance_response(self.compliance, self._local, self.nodal_forces(sol), self._response)
        return self._response.reshape(-1, 3).copy()
