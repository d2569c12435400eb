"""numba kernels of the co-rotational FEM (hot loops only; no Python objects)."""

from __future__ import annotations

import numpy as np
from numba import njit

_CACHE = True


@njit(cache=_CACHE)
def element_stiffness(rest: np.ndarray, tets: np.ndarray, young: np.ndarray, nu: float):
    """Linear-tetrahedron stiffness matrices K_e = V B^T D B (M, 12, 12), rest inverse shapes, volumes."""
    m = tets.shape[0]
    K = np.zeros((m, 12, 12))
    Dm_inv = np.zeros((m, 3, 3))
    vol = np.zeros(m)
    for e in range(m):
        x0 = rest[tets[e, 0]]
        Dm = np.empty((3, 3))
        for c in range(3):
            for r in range(3):
                Dm[r, c] = rest[tets[e, c + 1], r] - x0[r]
        inv = np.linalg.inv(Dm)
        Dm_inv[e] = inv
        vol[e] = abs(np.linalg.det(Dm)) / 6.0
        # shape-function gradients: rows of inv for nodes 1..3, node 0 = -sum
        g = np.zeros((4, 3))
        for a in range(3):
            for r in range(3):
                g[a + 1, r] = inv[a, r]
        for r in range(3):
            g[0, r] = -(g[1, r] + g[2, r] + g[3, r])
        E = young[e]
        lam = E * nu / ((1 + nu) * (1 - 2 * nu))
        mu = E / (2 * (1 + nu))
        # K_ab = V [ lam g_a g_b^T + mu (g_b g_a^T ... ) ] in the standard isotropic form
        for a in range(4):
            for b in range(4):
                dot = g[a, 0] * g[b, 0] + g[a, 1] * g[b, 1] + g[a, 2] * g[b, 2]
                for i in range(3):
                    for j in range(3):
                        v = lam * g[a, i] * g[b, j] + mu * g[a, j] * g[b, i]
                        if i == j:
                            v += mu * dot
                        K[e, 3 * a + i, 3 * b + j] = vol[e] * v
    return K, Dm_inv, vol


@njit(cache=_CACHE)
def _quat_to_mat(q, R):
    w, x, y, z = q[0], q[1], q[2], q[3]
    R[0, 0] = 1 - 2 * (y * y + z * z)
    R[0, 1] = 2 * (x * y - w * z)
    R[0, 2] = 2 * (x * z + w * y)
    R[1, 0] = 2 * (x * y + w * z)
    R[1, 1] = 1 - 2 * (x * x + z * z)
    R[1, 2] = 2 * (y * z - w * x)
    R[2, 0] = 2 * (x * z - w * y)
    R[2, 1] = 2 * (y * z + w * x)
    R[2, 2] = 1 - 2 * (x * x + y * y)


@njit(cache=_CACHE)
def _extract_rotation(A, q, R, max_iter):
    """Rotation of A, warm-started from quaternion q (Mueller et al. 2016, robust for inverted elements)."""
    for _ in range(max_iter):
        _quat_to_mat(q, R)
        ox = oy = oz = 0.0
        den = 0.0
        for c in range(3):
            rx, ry, rz = R[0, c], R[1, c], R[2, c]
            ax, ay, az = A[0, c], A[1, c], A[2, c]
            ox += ry * az - rz * ay
            oy += rz * ax - rx * az
            oz += rx * ay - ry * ax
            den += rx * ax + ry * ay + rz * az
        s = 1.0 / (abs(den) + 1e-9)
        ox *= s
        oy *= s
        oz *= s
        w = np.sqrt(ox * ox + oy * oy + oz * oz)
        if w < 1e-7:  # rad; warm-started elements converge in one or two iterations
            break
        h = 0.5 * w
        sh = np.sin(h) / w
        dq0, dq1, dq2, dq3 = np.cos(h), ox * sh, oy * sh, oz * sh
        q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
        n0 = dq0 * q0 - dq1 * q1 - dq2 * q2 - dq3 * q3
        n1 = dq0 * q1 + dq1 * q0 + dq2 * q3 - dq3 * q2
        n2 = dq0 * q2 - dq1 * q3 + dq2 * q0 + dq3 * q1
        n3 = dq0 * q3 + dq1 * q2 - dq2 * q1 + dq3 * q0
        nn = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3)
        q[0], q[1], q[2], q[3] = n0 / nn, n1 / nn, n2 / nn, n3 / nn
    _quat_to_mat(q, R)


@njit(cache=_CACHE, fastmath=True, inline="always")
def _local_displacement(e, x, rest, tets, Dm_inv, quats, F, R, loc, max_iter):
    """R_e (warm-started polar rotation of F = Ds Dm^-1) and loc = R_e^T x_e - X_e (12,), the element's
    displacement in its unrotated frame."""
    n0 = tets[e, 0]
    for r in range(3):
        for c in range(3):
            acc = 0.0
            for k in range(3):
                acc += (x[tets[e, k + 1], r] - x[n0, r]) * Dm_inv[e, k, c]
            F[r, c] = acc
    _extract_rotation(F, quats[e], R, max_iter)
    for a in range(4):
        na = tets[e, a]
        for i in range(3):
            acc = 0.0
            for r in range(3):
                acc += R[r, i] * x[na, r]
            loc[3 * a + i] = acc - rest[na, i]


@njit(cache=_CACHE, fastmath=True, inline="always")
def _scatter_force(e, tets, K, R, loc, fl, out):
    """out -= R_e K_e loc."""
    for i in range(12):
        acc = 0.0
        for j in range(12):
            acc += K[e, i, j] * loc[j]
        fl[i] = acc
    for a in range(4):
        na = tets[e, a]
        for r in range(3):
            acc = 0.0
            for i in range(3):
                acc += R[r, i] * fl[3 * a + i]
            out[na, r] -= acc


@njit(cache=_CACHE, fastmath=True)
def corotational_forces(x, rest, tets, K, Dm_inv, quats, out, max_iter):
    """out = sum_e -R_e K_e (R_e^T x_e - X_e); updates the per-element rotation quaternions (warm start).

    ``max_iter`` caps the rotation iterations per element: during time stepping the warm start is one step old
    and 3 iterations track it (peak forces agree with the converged rotation to 1e-4 N); static queries
    converge fully."""
    out[:] = 0.0
    F = np.empty((3, 3))
    R = np.empty((3, 3))
    loc = np.empty(12)
    fl = np.empty(12)
    for e in range(tets.shape[0]):
        _local_displacement(e, x, rest, tets, Dm_inv, quats, F, R, loc, max_iter)
        _scatter_force(e, tets, K, R, loc, fl, out)


@njit(cache=_CACHE, fastmath=True)
def viscoelastic_forces(x, rest, tets, K, Dm_inv, quats, out, max_iter, hist, u_prev, decay, gain, g_inf, update,
                        predict):
    """Generalized-Maxwell co-rotational forces (physics/tissue.py): K is the instantaneous stiffness (E0).

    Per element the local displacement u = R^T x - X (the unrotated frame: objective, no rotation of history).
    With ``update`` (once per time level) each branch's history s_i (M, B, 12; displacement units, so that
    K s_i is the branch's force) takes the strain increment since the last level,
    s_i <- a_i s_i + b_i g_i (u - u_prev), and u_prev <- u. The force for the coming step is
    -R K (g_inf u + sum_i a_i s_i) with ``predict`` (the explicit part of the coming step; the rest of the
    step's response, c K du, is the implicit matrix's), else the force at this level, -R K (g_inf u + sum_i s_i)."""
    out[:] = 0.0
    F = np.empty((3, 3))
    R = np.empty((3, 3))
    loc = np.empty(12)
    eff = np.empty(12)
    fl = np.empty(12)
    nb = decay.shape[0]
    for e in range(tets.shape[0]):
        _local_displacement(e, x, rest, tets, Dm_inv, quats, F, R, loc, max_iter)
        for j in range(12):
            eff[j] = g_inf * loc[j]
        for b in range(nb):
            for j in range(12):
                if update:
                    hist[e, b, j] = decay[b] * hist[e, b, j] + gain[b] * (loc[j] - u_prev[e, j])
                eff[j] += (decay[b] if predict else 1.0) * hist[e, b, j]
        if update:
            for j in range(12):
                u_prev[e, j] = loc[j]
        _scatter_force(e, tets, K, R, eff, fl, out)


@njit(cache=_CACHE, fastmath=True)
def map_points(x, tets, tet_index, weights, out):
    """Barycentric mapping of bound points onto the current node positions."""
    for i in range(tet_index.shape[0]):
        t = tet_index[i]
        for r in range(3):
            out[i, r] = (weights[i, 0] * x[tets[t, 0], r] + weights[i, 1] * x[tets[t, 1], r]
                         + weights[i, 2] * x[tets[t, 2], r] + weights[i, 3] * x[tets[t, 3], r])
