"""Co-rotational linear FEM of the tissue, implicit Euler with a matrix factorised once; elastic or
generalized-Maxwell viscoelastic (:mod:`.tissue`: the history per element in its unrotated frame, the matrix's
K0 scaled by the within-step stiffness c, still factorised once).

Time step (backward Euler, linearised about the current state with the rest stiffness K0):

    [(1 + alpha dt) M + (beta dt + dt^2)(K0 + Ks)] v' = M v + dt (f_el(x) + f_c),    x' = x + dt v'

``f_el`` is the exact co-rotational force sum_e -R_e K_e (R_e^T x_e - X_e) (rotations from a warm-started polar
decomposition per element), so equilibria are those of the co-rotational model; only the implicit matrix uses
K0 instead of R K0 R^T. The cervix deforms by millimetres around a canal whose elements rotate little, so the
constant matrix keeps the solve stable without re-factorising (re-assembling and re-factorising each step ran
~23 steps/s in prototypes, SPEC §2). Rayleigh damping: C = alpha M + beta (K0 + Ks), beta from the measured loss
tangent (``AnatomyParams.rayleigh_stiffness_s``), alpha = 0 (no tissue data for mass damping). Anchored nodes are
removed from the system (Dirichlet); ``Ks`` are the zero-length support springs of the corpus. The matrix is
factorised as L L^T in 3 x 3 node blocks (:mod:`._cholesky`; SuperLU's L U before issue 16's speed-up).

**Warped matrix at large rotation** (issue 16). When an element has turned more than ``WARP_ENTER_DEG`` from
the rotations the matrix holds, the matrix is rebuilt with every element's current rotation, sum_e R_e K_e R_e^T
(stiffness warping, Mueller et al. 2002), and factorised again (~30 ms); while warped it is rebuilt when an element
has turned ``WARP_UPDATE_DEG`` from the rotations it holds, and the rest matrix comes back (its factorisation kept)
once every element is within ``WARP_EXIT_DEG`` of rest. Passages stay below the entry angle (the default agent
44-50 degrees, the centreline script 31), so they step with the rest matrix as before; a scope levering the
cervix (90-110 degrees) made the viscoelastic tissue ring without it. The contact's compliance (``ScopeContact``)
stays the rest matrix's.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..anatomy import Anatomy
from . import _fem_kernels as kern
from ._cholesky import BlockCholesky
from .tissue import TissueModel

ROTATION_ITERATIONS_PER_STEP = 3
# stiffness warping of the implicit matrix (module doc), measured [E]: in the oracle attempt of novice 1 000 005
# (a pusher levering the cervix until the scope's axis is ~82 degrees from the canal) the viscoelastic tissue rang
# (collision vertices at 0.7-1.9 m/s, 136-239 ms a step) once elements had turned ~110 degrees from rest; warped
# from 90 degrees on it stayed below 70 mm/s (15-47 ms a step, 8 rebuilds in 20 s; from 60: below 85 mm/s).
# Successful passages turn no element more than 50 degrees (the default agent 44-50, the centreline script 31,
# 3 starts each). Why not 60: the 1000 N straight ram at the anteflexed stenotic os (tests/test_solid_tissue.py)
# ends in a false passage at 75 degrees on the rest matrix, but warped from 61.5 degrees on, the os's elements
# inverted (170 degrees) and folded over the scope at < 10 N instead (the inversion weakness of linear tetrahedra,
# physics/failure.py): the rest matrix's spurious stiffness of turned elements was part of that wall's resistance
WARP_ENTER_DEG = 90.0
WARP_UPDATE_DEG = 30.0
WARP_EXIT_DEG = 30.0
RUNAWAY_DISPLACEMENT_M = 0.05  # 5 cm of tissue displacement is not a cervix any more: report instability


def assemble_stiffness(K_e: np.ndarray, tets: np.ndarray, n_nodes: int) -> sp.csr_matrix:
    """Global stiffness (3N x 3N, node-major DOFs) from element matrices (M, 12, 12)."""
    dofs = (3 * tets[:, :, None] + np.arange(3)).reshape(-1, 12)
    rows = np.repeat(dofs, 12, axis=1).ravel()
    cols = np.tile(dofs, (1, 12)).ravel()
    return sp.csr_matrix((K_e.ravel(), (rows, cols)), shape=(3 * n_nodes, 3 * n_nodes))


def element_matrices(nodes: np.ndarray, tets: np.ndarray, young_pa: np.ndarray | float, nu: float):
    """(K_e (M,12,12), inverse rest edge matrices (M,3,3), volumes (M,)) of linear tetrahedra."""
    nodes = np.ascontiguousarray(nodes, dtype=np.float64)
    tets = np.ascontiguousarray(tets, dtype=np.int64)
    young = np.ascontiguousarray(np.broadcast_to(np.asarray(young_pa, dtype=np.float64), (len(tets),)))
    return kern.element_stiffness(nodes, tets, young, float(nu))


def element_lame(young_pa: np.ndarray | float, nu: float, volumes: np.ndarray) -> np.ndarray:
    """(M, 2): V lambda and V mu per element, the material the force pass reads (K_e u = V B^T D B u)."""
    volumes = np.ascontiguousarray(volumes, dtype=np.float64)
    young = np.ascontiguousarray(np.broadcast_to(np.asarray(young_pa, dtype=np.float64), volumes.shape))
    return kern.element_lame(young, float(nu), volumes)


def corotational_force(x: np.ndarray, rest: np.ndarray, tets: np.ndarray, Dm_inv: np.ndarray, lame: np.ndarray,
                       quats: np.ndarray | None = None, max_iter: int = 60) -> np.ndarray:
    """Co-rotational elastic nodal forces at positions x (N, 3): sum_e -R_e K_e (R_e^T x_e - X_e)."""
    tets = np.ascontiguousarray(tets, dtype=np.int64)
    if quats is None:
        quats = np.zeros((len(tets), 4))
        quats[:, 0] = 1.0
    out = np.zeros((len(x), 3))
    kern.corotational_forces(np.ascontiguousarray(x, dtype=np.float64), np.ascontiguousarray(rest, dtype=np.float64),
                             tets, Dm_inv, lame, quats, out, max_iter)
    return out


def rotation_matrices(quats: np.ndarray) -> np.ndarray:
    """(M, 3, 3) rotation matrices of unit quaternions (M, 4) (w, x, y, z), as the force pass builds them."""
    q0, q1, q2, q3 = np.asarray(quats, dtype=np.float64).T
    return np.stack([np.stack([1 - 2 * (q2 * q2 + q3 * q3), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)], -1),
                     np.stack([2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1 * q1 + q3 * q3), 2 * (q2 * q3 - q0 * q1)], -1),
                     np.stack([2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2)], -1)],
                    axis=1)


def _half_angle_cos(quats: np.ndarray, reference: np.ndarray | None) -> np.ndarray:
    """|cos(angle / 2)| of each element's rotation (unit quaternions, (M, 4)), from rest or from ``reference``."""
    return np.abs(quats[:, 0]) if reference is None else np.abs(np.einsum("ij,ij->i", quats, reference))


def rotation_deg(quats: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray:
    """Angle (degrees) of each element's rotation (unit quaternions, (M, 4)), from rest or from ``reference``."""
    return 2.0 * np.degrees(np.arccos(np.clip(_half_angle_cos(quats, reference), 0.0, 1.0)))


def _turned_beyond(quats: np.ndarray, reference: np.ndarray | None, deg: float) -> bool:
    """Whether some element's rotation angle (from rest or ``reference``) exceeds ``deg``, without an arccos per
    element (a check every step)."""
    return bool(_half_angle_cos(quats, reference).min() < np.cos(np.radians(0.5 * deg)))


def warped_element_matrices(K_e: np.ndarray, quats: np.ndarray) -> np.ndarray:
    """R_e K_e R_e^T per element (M, 12, 12), R_e acting on each of its four nodes' 3-blocks."""
    R = rotation_matrices(quats)
    blocks = K_e.reshape(-1, 4, 3, 4, 3)
    return np.einsum("mij,majbk,mlk->maibl", R, blocks, R, optimize=True).reshape(K_e.shape)


def map_bound_points(x: np.ndarray, tets: np.ndarray, tet_index: np.ndarray, weights: np.ndarray,
                     out: np.ndarray | None = None) -> np.ndarray:
    """Points bound barycentrically to tetrahedra (a surface's ``tet_index`` and ``weights``) on node positions
    ``x`` (N, 3): the mapping of the visual and collision surfaces onto the deforming tissue (numba)."""
    if out is None:
        out = np.empty((len(tet_index), 3))
    kern.map_points(np.ascontiguousarray(x, dtype=np.float64), np.ascontiguousarray(tets, dtype=np.int64),
                    np.ascontiguousarray(tet_index, dtype=np.int64), np.ascontiguousarray(weights, dtype=np.float64),
                    out)
    return out


class CorotationalFEM:
    """Tissue state (positions, velocities, element rotations) and the pre-factorised implicit system."""

    def __init__(self, anatomy: Anatomy, dt: float, *, rayleigh_mass: float = 0.0,
                 tissue: TissueModel | None = None) -> None:
        p = anatomy.params
        self.anatomy = anatomy
        self.dt = dt
        self.tissue = tissue or TissueModel()
        self.rest = np.ascontiguousarray(anatomy.nodes, dtype=np.float64)
        self.tets = np.ascontiguousarray(anatomy.tets, dtype=np.int64)
        n = len(self.rest)
        visco = self.tissue.viscoelastic
        series = self.tissue.series
        # viscoelastic: the anatomy's moduli are E(1 s); the elements carry E0 (tissue.py)
        young = anatomy.young_modulus_pa * (series.instantaneous_over_anchor() if visco else 1.0)
        K_e, self.Dm_inv, self.volumes = element_matrices(self.rest, self.tets, young, p.poisson_ratio)
        if np.any(self.volumes <= 0):
            raise ValueError("mechanical mesh has degenerate tetrahedra")
        self.lame = element_lame(young, p.poisson_ratio, self.volumes)  # the force pass's material (K_e: K0 only)
        # lumped mass: a quarter of each element's mass to each node
        self.mass = np.zeros(n)
        np.add.at(self.mass, self.tets.ravel(), np.repeat(p.density_kg_m3 * self.volumes / 4, 4))
        self.support = np.asarray(anatomy.support_stiffness_n_m, dtype=np.float64)
        self._visco_supports = visco and self.tissue.relax_supports
        if self._visco_supports:  # calibrated as E(1 s) stiffnesses, like the moduli: instantaneous = E0 scale
            self.support = self.support * series.instantaneous_over_anchor()
        self.K0 = assemble_stiffness(K_e, self.tets, n)
        self._K_e = K_e  # for the warped matrix (3.3 MB at 2 903 elements)
        beta = self.tissue.rayleigh_stiffness_s if visco else p.rayleigh_stiffness_s
        self.beta = beta
        self.step_stiffness = series.step_stiffness(dt) if visco else 1.0  # c: the within-step response of K0
        self._decay = series.decay(dt) if visco else np.zeros(0)
        self._gain = series.history_gain(dt) if visco else np.zeros(0)
        mass3 = np.repeat(self.mass, 3)
        Ks = sp.diags(np.repeat(self.support * (self.step_stiffness if self._visco_supports else 1.0), 3))
        A = sp.diags((1 + rayleigh_mass * dt) * mass3) + (beta * dt + dt * dt) * (self.step_stiffness * self.K0 + Ks)
        self.free_nodes = ~np.asarray(anatomy.anchored, dtype=bool)
        self.free_dofs = np.flatnonzero(np.repeat(self.free_nodes, 3))
        self._all_free = bool(self.free_nodes.all())
        self._lu = self._lu_rest = self._factorise(A)
        # the warped matrix's parts (A itself stays assembled as above, so the rest matrix keeps its last digits)
        self._matrix_diag = sp.diags((1 + rayleigh_mass * dt) * mass3) + (beta * dt + dt * dt) * Ks
        self._matrix_scale = (beta * dt + dt * dt) * self.step_stiffness
        self._mass3_free = mass3[self.free_dofs]
        self.warp_quats: np.ndarray | None = None  # the rotations the implicit matrix holds (None: rest, K0)
        self.warps = 0  # rebuilds of the warped matrix since reset
        self.reset()

    def _factorise(self, A: sp.spmatrix) -> BlockCholesky:
        """The block Cholesky factor of A on the free DOFs (whole nodes); a warped matrix reuses the rest
        matrix's order and symbolic factor (the same blocks)."""
        A_ff = sp.csr_matrix(A)[self.free_dofs][:, self.free_dofs]
        return BlockCholesky(A_ff, like=getattr(self, "_lu_rest", None))

    # --- state -----------------------------------------------------------------------------------------
    def reset(self) -> None:
        self.x = self.rest.copy()
        self.v = np.zeros_like(self.rest)
        self.quats = np.zeros((len(self.tets), 4))
        self.quats[:, 0] = 1.0
        self._f = np.zeros_like(self.rest)
        self.history = np.zeros((len(self.tets), len(self._decay), 6))  # per element and branch: strain (unrotated)
        self._eps_prev = np.zeros((len(self.tets), 6))
        self._support_history = np.zeros((len(self.rest), len(self._decay), 3))
        self._support_prev = np.zeros_like(self.rest)
        self._new_level = True  # the history takes the next time level's strain at the next force pass
        self._lu, self.warp_quats, self.warps = self._lu_rest, None, 0

    def elastic_forces(self, x: np.ndarray | None = None, *, converge: bool = False) -> np.ndarray:
        """Co-rotational elastic forces plus support springs at ``x`` (default: the current state), N.

        In time stepping the element rotations are tracked with a few warm-started iterations per step;
        ``converge=True`` iterates each to convergence (for a static query of an arbitrary state)."""
        stepping = x is None and not converge
        x = self.x if x is None else np.ascontiguousarray(x, dtype=np.float64)
        iters = 60 if converge else ROTATION_ITERATIONS_PER_STEP
        if self.tissue.viscoelastic:
            update = stepping and self._new_level
            if update:
                self._new_level = False
            kern.viscoelastic_forces(x, self.rest, self.tets, self.Dm_inv, self.lame, self.quats, self._f, iters,
                                     self.history, self._eps_prev, self._decay, self._gain,
                                     self.tissue.series.g_inf, update, stepping)
            return self._with_supports(x, update, stepping)
        kern.corotational_forces(x, self.rest, self.tets, self.Dm_inv, self.lame, self.quats, self._f, iters)
        return self._with_supports(x, False, False)

    def _with_supports(self, x: np.ndarray, update: bool, predict: bool) -> np.ndarray:
        """The element forces (``self._f``) plus the support springs' force, relaxing (the same recursion as the
        elements) with ``relax_supports`` (numba; a new array)."""
        out = np.empty_like(self._f)
        kern.add_support_forces(x, self.rest, self.support, self._support_history, self._support_prev, self._decay,
                                self._gain, self.tissue.series.g_inf if self.tissue.viscoelastic else 1.0,
                                self._visco_supports, update, predict, self._f, out)
        return out

    def material_level(self, x: np.ndarray, *, max_iter: int = 60) -> np.ndarray:
        """Virtual material test: the tissue is at ``x`` at the next time level (dt after the last one); the
        history takes the strain increment and the elastic forces at that level are returned (no dynamics)."""
        self.x = np.ascontiguousarray(x, dtype=np.float64)
        if not self.tissue.viscoelastic:
            return self.elastic_forces(self.x, converge=True)
        kern.viscoelastic_forces(self.x, self.rest, self.tets, self.Dm_inv, self.lame, self.quats, self._f, max_iter,
                                 self.history, self._eps_prev, self._decay, self._gain, self.tissue.series.g_inf,
                                 True, False)
        return self._with_supports(self.x, True, False)

    # --- solves ----------------------------------------------------------------------------------------
    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """A^-1 rhs on the free DOFs; rhs (N,3) or (3N, k); anchored DOFs get zero."""
        flat = rhs.reshape(3 * len(self.rest), -1)
        if self._all_free:  # no Dirichlet node (the default anatomy): no gather and scatter
            return self._lu.solve(np.ascontiguousarray(flat)).reshape(rhs.shape)
        sol = self._lu.solve(np.ascontiguousarray(flat[self.free_dofs]))
        out = np.zeros((3 * len(self.rest), flat.shape[1]))
        out[self.free_dofs] = sol
        return out.reshape(rhs.shape)

    def predict_velocity(self, f_el: np.ndarray) -> np.ndarray:
        """Unconstrained v' for the current state and elastic forces (the element rotations of the force pass
        that gave ``f_el`` decide whether the implicit matrix is warped first: :meth:`follow_rotations`)."""
        self.follow_rotations()
        rhs = self.mass[:, None] * self.v + self.dt * f_el
        return self.solve(rhs)

    def follow_rotations(self) -> bool:
        """Warp the implicit matrix to the current element rotations, or go back to the rest matrix, as the module
        doc says; True when the matrix changed."""
        q = self.quats
        if self.warp_quats is None:
            if not _turned_beyond(q, None, WARP_ENTER_DEG):
                return False
        elif not _turned_beyond(q, None, WARP_EXIT_DEG):
            self._lu, self.warp_quats = self._lu_rest, None
            return True
        elif not _turned_beyond(q, self.warp_quats, WARP_UPDATE_DEG):
            return False
        K = assemble_stiffness(warped_element_matrices(self._K_e, q), self.tets, len(self.rest))
        self._lu = self._factorise(self._matrix_diag + self._matrix_scale * K)
        self.warp_quats = q.copy()
        self.warps += 1
        return True

    def compliance_rows(self, nodes: np.ndarray) -> np.ndarray:
        """Dense A^-1[DOFs of ``nodes``, all DOFs] (3n x 3N, node-blocked rows); anchored nodes give zeros. A^-1
        is symmetric, so these rows are also its columns: the response of every DOF to a force on ``nodes``."""
        n3 = 3 * len(self.rest)
        cols = (3 * nodes[:, None] + np.arange(3)).ravel()
        rhs = np.zeros((n3, len(cols)))
        rhs[cols, np.arange(len(cols))] = 1.0
        return np.ascontiguousarray(self.solve(rhs).T)

    def advance(self, v_new: np.ndarray) -> None:
        self.v = v_new
        self.x = self.x + self.dt * v_new
        self._new_level = True

    def check_finite(self) -> str | None:
        """None when the state is sane, else a one-line reason."""
        if not (np.isfinite(self.x).all() and np.isfinite(self.v).all()):
            return "non-finite tissue state"
        disp = float(np.abs(self.x - self.rest).max())
        if disp > RUNAWAY_DISPLACEMENT_M:
            return f"tissue displacement {disp * 1e3:.1f} mm exceeds {RUNAWAY_DISPLACEMENT_M * 1e3:.0f} mm"
        return None
