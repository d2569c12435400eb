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


SMALL_H2 = 1e-2  # (|omega| / 2)^2 below which the half-angle series replace sin and cos (error < 3e-17)
CONVERGED_W2 = 1e-14  # |omega|^2 of an update below which an element's rotation is converged (|omega| < 1e-7 rad)


@njit(cache=_CACHE, inline="always")
def _quat_matrix(q0, q1, q2, q3):
    """The rotation matrix of the unit quaternion (w, x, y, z), row-major as 9 scalars."""
    return (1 - 2 * (q2 * q2 + q3 * q3), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2),
            2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1 * q1 + q3 * q3), 2 * (q2 * q3 - q0 * q1),
            2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2))


@njit(cache=_CACHE, inline="always")
def _omega(q0, q1, q2, q3, f00, f01, f02, f10, f11, f12, f20, f21, f22):
    """The rotation update of Mueller et al. (2016; robust for inverted elements) for the unit quaternion q and
    F (scalars, row-major): omega = sum_c R[:, c] x F[:, c] / |sum_c R[:, c] . F[:, c]|."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _quat_matrix(q0, q1, q2, q3)
    ox = (r10 * f20 - r20 * f10) + (r11 * f21 - r21 * f11) + (r12 * f22 - r22 * f12)
    oy = (r20 * f00 - r00 * f20) + (r21 * f01 - r01 * f21) + (r22 * f02 - r02 * f22)
    oz = (r00 * f10 - r10 * f00) + (r01 * f11 - r11 * f01) + (r02 * f12 - r12 * f02)
    den = (r00 * f00 + r10 * f10 + r20 * f20) + (r01 * f01 + r11 * f11 + r21 * f21) + \
        (r02 * f02 + r12 * f12 + r22 * f22)
    sc = 1.0 / (abs(den) + 1e-9)
    return ox * sc, oy * sc, oz * sc


@njit(cache=_CACHE, inline="always")
def _half_angle_series(h2):
    """cos h and sin(h) / |omega| (h = |omega| / 2, h2 = h^2) by their Taylor series to h^8: below SMALL_H2 the
    error is under 3e-17, with no sqrt, sin or cos (and a loop of them vectorises)."""
    ch = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0 - h2 * (1.0 / 720.0 - h2 * (1.0 / 40320.0))))
    sh = 0.5 * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0 - h2 * (1.0 / 5040.0 - h2 * (1.0 / 362880.0)))))
    return ch, sh


@njit(cache=_CACHE, inline="always")
def _turn(q0, q1, q2, q3, ox, oy, oz, ch, sh):
    """q turned by the rotation vector omega (as cos h, sin(h) / |omega|), normalised."""
    d1, d2, d3 = ox * sh, oy * sh, oz * sh
    n0 = ch * q0 - d1 * q1 - d2 * q2 - d3 * q3
    n1 = ch * q1 + d1 * q0 + d2 * q3 - d3 * q2
    n2 = ch * q2 - d1 * q3 + d2 * q0 + d3 * q1
    n3 = ch * q3 + d1 * q2 - d2 * q1 + d3 * q0
    nn = 1.0 / np.sqrt(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3)
    return n0 * nn, n1 * nn, n2 * nn, n3 * nn


@njit(cache=_CACHE)
def _polar_rotation(Q, e, f00, f01, f02, f10, f11, f12, f20, f21, f22, max_iter):
    """Up to ``max_iter`` iterations of the rotation of F (scalars, row-major) for element e, warm-started from
    and written back to its quaternion Q[:, e] (4, M); an update of any size (sin and cos beyond the series)."""
    q0, q1, q2, q3 = Q[0, e], Q[1, e], Q[2, e], Q[3, e]
    for _ in range(max_iter):
        ox, oy, oz = _omega(q0, q1, q2, q3, f00, f01, f02, f10, f11, f12, f20, f21, f22)
        w2 = ox * ox + oy * oy + oz * oz
        if w2 < CONVERGED_W2:  # warm-started elements converge in one or two iterations
            break
        h2 = 0.25 * w2
        if h2 < SMALL_H2:
            ch, sh = _half_angle_series(h2)
        else:
            w = np.sqrt(w2)
            ch = np.cos(0.5 * w)
            sh = np.sin(0.5 * w) / w
        q0, q1, q2, q3 = _turn(q0, q1, q2, q3, ox, oy, oz, ch, sh)
    Q[0, e], Q[1, e], Q[2, e], Q[3, e] = q0, q1, q2, q3


# No fastmath in the force pass (here and in its callers): without contraction or reassociation a function gives
# the same bits whether LLVM inlines it into its caller or not, vectorises its loop or not. With fastmath the
# rotations, compiled afresh in one process and loaded from numba's cache in another (Ray's workers), differed by
# 1e-15 N, and the Ray rollouts no longer equalled the serial ones. error_model="numpy": no zero-division branch,
# so the loop vectorises.
@njit(cache=_CACHE, error_model="numpy")
def _element_rotations(x, rest, tets, Dm_inv, quats, max_iter, H, Q, left):
    """The displacement gradients H (9, M) of every element and their rotations, warm-started from and written
    back to ``quats`` (M, 4): the same iterations as one element at a time, element-wise in structure-of-arrays
    form so that the loop over elements vectorises (issue 16: the iterations' dependency chain of ~100 cycles
    per element and iteration took 3/4 of the force pass). An element whose update needs sin and cos (turned by
    more than 0.2 rad since the last iteration: rare) stops there and finishes its iterations alone."""
    m = tets.shape[0]
    for e in range(m):
        n0, n1, n2, n3 = tets[e, 0], tets[e, 1], tets[e, 2], tets[e, 3]
        u0x, u0y, u0z = x[n0, 0] - rest[n0, 0], x[n0, 1] - rest[n0, 1], x[n0, 2] - rest[n0, 2]
        ax = x[n1, 0] - rest[n1, 0] - u0x
        ay = x[n1, 1] - rest[n1, 1] - u0y
        az = x[n1, 2] - rest[n1, 2] - u0z
        bx = x[n2, 0] - rest[n2, 0] - u0x
        by = x[n2, 1] - rest[n2, 1] - u0y
        bz = x[n2, 2] - rest[n2, 2] - u0z
        cx = x[n3, 0] - rest[n3, 0] - u0x
        cy = x[n3, 1] - rest[n3, 1] - u0y
        cz = x[n3, 2] - rest[n3, 2] - u0z
        d00, d01, d02 = Dm_inv[e, 0, 0], Dm_inv[e, 0, 1], Dm_inv[e, 0, 2]
        d10, d11, d12 = Dm_inv[e, 1, 0], Dm_inv[e, 1, 1], Dm_inv[e, 1, 2]
        d20, d21, d22 = Dm_inv[e, 2, 0], Dm_inv[e, 2, 1], Dm_inv[e, 2, 2]
        H[0, e], H[1, e], H[2, e] = ax * d00 + bx * d10 + cx * d20, ax * d01 + bx * d11 + cx * d21, \
            ax * d02 + bx * d12 + cx * d22
        H[3, e], H[4, e], H[5, e] = ay * d00 + by * d10 + cy * d20, ay * d01 + by * d11 + cy * d21, \
            ay * d02 + by * d12 + cy * d22
        H[6, e], H[7, e], H[8, e] = az * d00 + bz * d10 + cz * d20, az * d01 + bz * d11 + cz * d21, \
            az * d02 + bz * d12 + cz * d22
        for c in range(4):
            Q[c, e] = quats[e, c]
        left[e] = 0
    h00, h01, h02, h10, h11, h12, h20, h21, h22 = H[0], H[1], H[2], H[3], H[4], H[5], H[6], H[7], H[8]
    q0a, q1a, q2a, q3a = Q[0], Q[1], Q[2], Q[3]
    for it in range(max_iter):
        for e in range(m):  # no branch: selects (vectorises)
            q0, q1, q2, q3 = q0a[e], q1a[e], q2a[e], q3a[e]
            ox, oy, oz = _omega(q0, q1, q2, q3, 1.0 + h00[e], h01[e], h02[e], h10[e], 1.0 + h11[e], h12[e],
                                h20[e], h21[e], 1.0 + h22[e])
            w2 = ox * ox + oy * oy + oz * oz
            h2 = 0.25 * w2
            ch, sh = _half_angle_series(h2)
            n0, n1, n2, n3 = _turn(q0, q1, q2, q3, ox, oy, oz, ch, sh)
            move = (w2 >= CONVERGED_W2) & (left[e] == 0)
            small = h2 < SMALL_H2
            ok = move & small
            q0a[e] = n0 if ok else q0
            q1a[e] = n1 if ok else q1
            q2a[e] = n2 if ok else q2
            q3a[e] = n3 if ok else q3
            left[e] = max_iter - it if move & (h2 >= SMALL_H2) else left[e]
    for e in range(m):
        if left[e] > 0:
            _polar_rotation(Q, e, 1.0 + h00[e], h01[e], h02[e], h10[e], 1.0 + h11[e], h12[e], h20[e], h21[e],
                            1.0 + h22[e], left[e])
        for c in range(4):
            quats[e, c] = Q[c, e]


@njit(cache=_CACHE)
def element_lame(young, nu, vol):
    """(M, 2) per element: V lambda and V mu (volume times the Lamé parameters), all the force pass reads of
    the material: K_e u = V B^T D B u = V sigma(eps(u)) g for linear tetrahedra."""
    m = young.shape[0]
    out = np.empty((m, 2))
    for e in range(m):
        out[e, 0] = vol[e] * young[e] * nu / ((1 + nu) * (1 - 2 * nu))
        out[e, 1] = vol[e] * young[e] / (2 * (1 + nu))
    return out


@njit(cache=_CACHE, inline="always")
def _corotated_strain(e, H, quats, R, eps):
    """R_e (into R, from the element's quaternion after :func:`_element_rotations`) and the small strain of the
    element in its unrotated frame, eps = sym(R^T F) - I, as (xx, yy, zz, yz, xz, xy) (tensor components, not
    engineering shears).

    For linear tetrahedra the unrotated displacement u_a = R^T x_a - X_a has the gradient sum_a u_a g_a^T =
    R^T F - I (sum_a X_a g_a^T = I), so this is the strain of R_e^T x_e - X_e without forming it. F = I + H with
    H the gradient of the displacement x - X: an element at rest gets exactly R = I and eps = 0 (no force from
    the rounding of Ds Dm^-1), and small strains keep their digits."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _quat_matrix(quats[e, 0], quats[e, 1], quats[e, 2], quats[e, 3])
    h00, h01, h02 = H[0, e], H[1, e], H[2, e]
    h10, h11, h12 = H[3, e], H[4, e], H[5, e]
    h20, h21, h22 = H[6, e], H[7, e], H[8, e]
    R[0, 0], R[0, 1], R[0, 2] = r00, r01, r02
    R[1, 0], R[1, 1], R[1, 2] = r10, r11, r12
    R[2, 0], R[2, 1], R[2, 2] = r20, r21, r22
    # sym(R^T F) - I = sym(R^T H) + sym(R^T) - I
    eps[0] = r00 * h00 + r10 * h10 + r20 * h20 + (r00 - 1.0)
    eps[1] = r01 * h01 + r11 * h11 + r21 * h21 + (r11 - 1.0)
    eps[2] = r02 * h02 + r12 * h12 + r22 * h22 + (r22 - 1.0)
    eps[3] = 0.5 * ((r01 * h02 + r11 * h12 + r21 * h22) + (r02 * h01 + r12 * h11 + r22 * h21) + (r12 + r21))
    eps[4] = 0.5 * ((r00 * h02 + r10 * h12 + r20 * h22) + (r02 * h00 + r12 * h10 + r22 * h20) + (r02 + r20))
    eps[5] = 0.5 * ((r00 * h01 + r10 * h11 + r20 * h21) + (r01 * h00 + r11 * h10 + r21 * h20) + (r01 + r10))


@njit(cache=_CACHE, inline="always")
def _scatter_stress(e, tets, Dm_inv, lame, R, eps, out):
    """out_a -= V R sigma(eps) g_a for the element's four nodes (= R_e K_e u for the strain of u), with
    sigma = lambda tr(eps) I + 2 mu eps and g_a the shape-function gradients (rows of Dm^-1; g_0 = -sum)."""
    lv, mv = lame[e, 0], lame[e, 1]
    tr = lv * (eps[0] + eps[1] + eps[2])
    s00 = tr + 2.0 * mv * eps[0]
    s11 = tr + 2.0 * mv * eps[1]
    s22 = tr + 2.0 * mv * eps[2]
    s12 = 2.0 * mv * eps[3]
    s02 = 2.0 * mv * eps[4]
    s01 = 2.0 * mv * eps[5]
    # P = R sigma (sigma symmetric)
    p00 = R[0, 0] * s00 + R[0, 1] * s01 + R[0, 2] * s02
    p01 = R[0, 0] * s01 + R[0, 1] * s11 + R[0, 2] * s12
    p02 = R[0, 0] * s02 + R[0, 1] * s12 + R[0, 2] * s22
    p10 = R[1, 0] * s00 + R[1, 1] * s01 + R[1, 2] * s02
    p11 = R[1, 0] * s01 + R[1, 1] * s11 + R[1, 2] * s12
    p12 = R[1, 0] * s02 + R[1, 1] * s12 + R[1, 2] * s22
    p20 = R[2, 0] * s00 + R[2, 1] * s01 + R[2, 2] * s02
    p21 = R[2, 0] * s01 + R[2, 1] * s11 + R[2, 2] * s12
    p22 = R[2, 0] * s02 + R[2, 1] * s12 + R[2, 2] * s22
    f0x = f0y = f0z = 0.0
    for a in range(3):
        ga0, ga1, ga2 = Dm_inv[e, a, 0], Dm_inv[e, a, 1], Dm_inv[e, a, 2]
        fx = p00 * ga0 + p01 * ga1 + p02 * ga2
        fy = p10 * ga0 + p11 * ga1 + p12 * ga2
        fz = p20 * ga0 + p21 * ga1 + p22 * ga2
        na = tets[e, a + 1]
        out[na, 0] -= fx
        out[na, 1] -= fy
        out[na, 2] -= fz
        f0x += fx
        f0y += fy
        f0z += fz
    n0 = tets[e, 0]
    out[n0, 0] += f0x
    out[n0, 1] += f0y
    out[n0, 2] += f0z


@njit(cache=_CACHE)
def corotational_forces(x, rest, tets, Dm_inv, lame, quats, out, max_iter):
    """out = sum_e -R_e K_e (R_e^T x_e - X_e), from each element's corotated strain and stress (issue 16: the
    12 x 12 K_e product read 1.2 kB per element; this reads 11 numbers of material and shape); updates the
    per-element rotation quaternions (warm start).

    ``max_iter`` caps the rotation iterations per element: during time stepping the warm start is one step old
    and 3 iterations track it (peak forces agree with the converged rotation to 1e-4 N); static queries
    converge fully."""
    out[:] = 0.0
    R = np.empty((3, 3))
    eps = np.empty(6)
    m = tets.shape[0]
    H, Q, left = np.empty((9, m)), np.empty((4, m)), np.empty(m, dtype=np.int64)
    _element_rotations(x, rest, tets, Dm_inv, quats, max_iter, H, Q, left)
    for e in range(m):
        _corotated_strain(e, H, quats, R, eps)
        _scatter_stress(e, tets, Dm_inv, lame, R, eps, out)


@njit(cache=_CACHE)
def viscoelastic_forces(x, rest, tets, Dm_inv, lame, quats, out, max_iter, hist, eps_prev, decay, gain, g_inf, update,
                        predict):
    """Generalized-Maxwell co-rotational forces (physics/tissue.py): ``lame`` holds the instantaneous (E0)
    moduli.

    Per element the strain eps of the local displacement u = R^T x - X (the unrotated frame: objective, no
    rotation of history). With ``update`` (once per time level) each branch's history s_i (M, B, 6; a strain,
    so that sigma(s_i) is the branch's stress) takes the strain increment since the last level,
    s_i <- a_i s_i + b_i g_i (eps - eps_prev), and eps_prev <- eps. The force for the coming step is that of the
    strain g_inf eps + sum_i a_i s_i with ``predict`` (the explicit part of the coming step; the rest of the
    step's response, c K du, is the implicit matrix's), else the force at this level, of g_inf eps + sum_i s_i.
    (Strains instead of the 12 nodal displacements of before: K_e s = V B^T D B s depends on s only through its
    strain B s, so the forces are the same.)"""
    out[:] = 0.0
    R = np.empty((3, 3))
    eps = np.empty(6)
    eff = np.empty(6)
    nb = decay.shape[0]
    m = tets.shape[0]
    H, Q, left = np.empty((9, m)), np.empty((4, m)), np.empty(m, dtype=np.int64)
    _element_rotations(x, rest, tets, Dm_inv, quats, max_iter, H, Q, left)
    for e in range(m):
        _corotated_strain(e, H, quats, R, eps)
        for j in range(6):
            eff[j] = g_inf * eps[j]
        for b in range(nb):
            for j in range(6):
                if update:
                    hist[e, b, j] = decay[b] * hist[e, b, j] + gain[b] * (eps[j] - eps_prev[e, j])
                eff[j] += (decay[b] if predict else 1.0) * hist[e, b, j]
        if update:
            for j in range(6):
                eps_prev[e, j] = eps[j]
        _scatter_stress(e, tets, Dm_inv, lame, R, eff, out)


@njit(cache=_CACHE, fastmath=True)
def map_points(x, tets, tet_index, weights, out):
    """Barycentric mapping of bound points onto the current node positions."""
    for i in range(tet_index.shape[0]):
        t = tet_index[i]
        for r in range(3):
            out[i, r] = (weights[i, 0] * x[tets[t, 0], r] + weights[i, 1] * x[tets[t, 1], r]
                         + weights[i, 2] * x[tets[t, 2], r] + weights[i, 3] * x[tets[t, 3], r])


@njit(cache=_CACHE, fastmath=True)
def add_support_forces(x, rest, k, hist, u_prev, decay, gain, g_inf, relax, update, predict, f, out):
    """out = f - k (x - X) per node: the corpus's zero-length support springs added to the element forces ``f``.

    With ``relax`` the springs relax with the Prony series (as the elements, the history per node and branch in
    the world frame, hist (N, B, 3), u_prev (N, 3)): with ``update`` each branch takes the displacement increment
    since the last level, h_i <- a_i h_i + b_i g_i (u - u_prev); the spring carries g_inf u + sum_i a_i h_i with
    ``predict`` (the explicit part of the coming step), else g_inf u + sum_i h_i."""
    nb = decay.shape[0]
    for n in range(x.shape[0]):
        for r in range(3):
            u = x[n, r] - rest[n, r]
            if relax:
                eff = g_inf * u
                for b in range(nb):
                    if update:
                        hist[n, b, r] = decay[b] * hist[n, b, r] + gain[b] * (u - u_prev[n, r])
                    eff += (decay[b] if predict else 1.0) * hist[n, b, r]
                if update:
                    u_prev[n, r] = u
            else:
                eff = u
            out[n, r] = f[n, r] - k[n] * eff
