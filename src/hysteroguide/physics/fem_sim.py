"""`FemTissueSim`: our co-rotational FEM + constraint contact + virtual coupling, behind `TissueSim`."""

from __future__ import annotations

import numpy as np

from ..anatomy import Anatomy
from . import _detect_kernels as dk
from .contact import CONTACT_MARGIN_M, PENETRATION_TOLERANCE_M, ContactSolution, ScopeContact
from .failure import FailureMonitor, TissueFailure
from .fem import CorotationalFEM
from .scope import RigidScope, rotate
from .tissue import TissueModel
from .types import PHYSICS_DT_S, ScopeParams, ScopePose, SimulationUnstable, StepResult

DEPTH_SAMPLES_BEHIND_CENTRE_M = (0.0, 2.5e-3, 5.0e-3, 7.5e-3)  # the distal 10 mm of the scope, with the apex
MAX_RESOLVES = 4
MAX_PROJECTIONS = 3  # projection passes on the trial state when a feature is still inside (contact.project) [E]
PROJECTION_TOLERANCE_M = 5e-6  # ...deeper than this: 5 µm, 1/40 of the faceting tolerance [E]


class FemTissueSim:
    """One physics step = unconstrained implicit predictions of tissue and scope, then the contact solve,
    then the corrected velocities (one more back-substitution) and the position update; then the tissue-failure
    check (:mod:`.failure`)."""

    def __init__(self, anatomy: Anatomy, scope: ScopeParams | None = None, dt: float = PHYSICS_DT_S, *,
                 tissue: TissueModel | None = None) -> None:
        self.anatomy = anatomy
        self.scope = scope or ScopeParams()
        self.dt = float(dt)
        self.tissue = tissue or TissueModel()
        self.fem = CorotationalFEM(anatomy, self.dt, tissue=self.tissue)
        self.body = RigidScope(self.scope, self.dt)
        self.contact = ScopeContact(self.fem, self.scope, anatomy.params.friction_coefficient,
                                    friction_speed_exponent=anatomy.params.friction_speed_exponent)
        self.monitor = FailureMonitor(anatomy)
        self._boundary = np.ascontiguousarray(np.concatenate([anatomy.inner_faces, anatomy.outer_faces]),
                                              dtype=np.int64)
        self._samples = np.zeros((len(DEPTH_SAMPLES_BEHIND_CENTRE_M) + 1, 3))
        self._depths = np.zeros(len(self._samples))
        self._node_flag = np.zeros(len(anatomy.nodes), dtype=np.bool_)
        self._time = 0.0
        self.last_contact: ContactSolution | None = None
        self.last_force = np.zeros(3)
        self.unstable: str | None = None
        self.reset(ScopePose.make(anatomy.external_os - 0.02 * anatomy.geometry.approach_direction,
                                  anatomy.geometry.approach_direction))

    @property
    def time_s(self) -> float:
        return self._time

    @property
    def failure(self) -> TissueFailure | None:
        """The tissue failure of this episode, once one has fired."""
        return self.monitor.event

    def reset(self, pose: ScopePose) -> None:
        self.fem.reset()
        self.body.reset(pose)
        self.contact.reset()
        self.monitor.reset()
        self._time = 0.0
        self.unstable = None
        self.last_force = np.zeros(3)
        self.last_contact = None
        self.contact.update_gaps(self.fem.x, self.body.centre, self.body.axis)

    def tissue_depth(self) -> float:
        """Deepest point of the scope's distal 10 mm (apex, tip centre and shaft) inside the deformed
        tetrahedra, m (0 when none is)."""
        c, a, r = self.body.centre, self.body.axis, self.scope.radius_m
        self._samples[0] = c + r * a
        for i, t in enumerate(DEPTH_SAMPLES_BEHIND_CENTRE_M):
            self._samples[i + 1] = c - t * a
        dk.tissue_depths(self.fem.x, self.fem.tets, self._boundary, self._samples, self._depths)
        return float(self._depths.max())

    def contact_volume_ratio(self, sol: ContactSolution) -> float:
        """Smallest V/V0 of the tetrahedra holding a node of an active contact row (1 without contact)."""
        active = sol.forces[:, 0] > 0.0
        if not active.any():
            return 1.0
        self._node_flag[:] = False
        rows = sol.nodes[active][sol.weights[active] != 0.0]
        self._node_flag[rows] = True
        return float(dk.min_volume_ratio(self.fem.x, self.fem.tets, self.fem.volumes, self._node_flag))

    def _with_impulses(self, sol: ContactSolution, v_tissue: np.ndarray, v_scope: np.ndarray,
                       w_scope: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The velocities with a contact solution's impulses added (unchanged when it has no rows)."""
        if not len(sol.features):
            return v_tissue, v_scope, w_scope
        dt, body = self.dt, self.body
        return (v_tissue + dt * self.contact.tissue_response(sol),
                v_scope + dt * sol.force_on_scope() / body.mass_eff,
                w_scope + dt * sol.torque_on_scope() / body.inertia_eff)

    def _trial(self, v_tissue: np.ndarray, v_scope: np.ndarray,
               w_scope: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Scope centre and axis after a step with these velocities, and the trial gaps of every feature there."""
        dt, body = self.dt, self.body
        centre_new = body.centre + dt * v_scope
        axis_new = rotate(body.axis, dt * w_scope)
        axis_new = axis_new / np.linalg.norm(axis_new)  # as RigidScope.advance will commit it
        gaps = self.contact.trial_gaps(self.fem.x + dt * v_tissue, v_tissue, centre_new, axis_new)
        return centre_new, axis_new, gaps

    def step(self, command: ScopePose) -> StepResult:
        if self.unstable is not None:
            raise SimulationUnstable(f"simulation already unstable ({self.unstable}); call reset()")
        fem, body, dt = self.fem, self.body, self.dt
        v_free = fem.predict_velocity(fem.elastic_forces())
        vs_free, ws_free = body.predict(command)
        # candidates: near features, the margin covering twice what the scope surface beside each feature and
        # the feature's own vertices moved in the last step
        margin = CONTACT_MARGIN_M
        for _attempt in range(MAX_RESOLVES):
            cand = self.contact.candidates(body.v, body.omega, body.axis, margin)
            sol = self.contact.solve(v_free, body.centre, body.axis, vs_free, ws_free,
                                     body.mass_eff, body.inertia_eff, cand)
            v_tissue, v_scope, w_scope = self._with_impulses(sol, v_free, vs_free, ws_free)
            centre_new, axis_new, gaps = self._trial(v_tissue, v_scope, w_scope)
            if not gaps.min() < -PENETRATION_TOLERANCE_M:
                break  # (fast path: nothing is deep at all)
            missed = gaps < -PENETRATION_TOLERANCE_M
            if len(sol.features):
                missed[sol.features] = False
            if not missed.any():
                break
            margin *= 4.0  # a feature outside the candidate set would enter the scope: widen and re-solve
        for _attempt in range(MAX_PROJECTIONS):
            if not gaps.min() < -PROJECTION_TOLERANCE_M:
                break
            corr = self.contact.project(centre_new, axis_new, body.mass_eff, body.inertia_eff, CONTACT_MARGIN_M)
            v_tissue, v_scope, w_scope = self._with_impulses(corr, v_tissue, v_scope, w_scope)
            sol = sol.joined(corr)
            centre_new, axis_new, gaps = self._trial(v_tissue, v_scope, w_scope)
        fem.advance(v_tissue)
        body.advance(v_scope, w_scope)
        self._time += dt
        reason = fem.check_finite() or body.check_finite()
        force = sol.force_on_scope()
        if reason is None and not np.isfinite(force).all():
            reason = "non-finite contact force"
        if reason is not None:
            self.unstable = reason
            raise SimulationUnstable(f"t={self._time:.3f} s: {reason}")
        self.contact.commit_trial()  # the trial state is the committed one: no second mapping
        self.last_contact, self.last_force = sol, force
        pose = body.pose()
        tip_force = sol.tip_normal_force(body.axis)
        depth = self.tissue_depth()
        self.monitor.update(self._time, pose.tip_position, tip_force, depth, self.contact.axis_crossings)
        return StepResult(self._time, force, pose.tip_position, pose.axis, self.contact.max_penetration(),
                          sol.n_active, tip_force, depth, self.monitor.event, self.contact_volume_ratio(sol))

    def scope_pose(self) -> ScopePose:
        return self.body.pose()

    def scope_force(self) -> np.ndarray:
        return self.last_force.copy()

    def node_positions(self) -> np.ndarray:
        return self.fem.x.copy()
