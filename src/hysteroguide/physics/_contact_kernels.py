"""numba kernels of the scope contact's solve: the rows of the candidate features, the Delassus operator, the
frictional projected Gauss-Seidel and the tissue's response (hot loops only; no Python objects). Detection is
:mod:`._detect_kernels`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_CACHE = True  # error_model="numpy": a non-finite state gives NaN, reported as instability, not ZeroDivisionError


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def gather_rows(cand, points, gap, close_t, edges, tris, edge_s, face_b, vertex_nodes, weights):
    """For each candidate feature: its surface point, axis parameter, gap, and up to 12 (node, weight) pairs
    (a vertex: the 4 of its tetrahedron; an edge: 2 x 4; a face: 3 x 4; unused slots have weight 0)."""
    nv = points.shape[0]
    ne = edges.shape[0]
    k = cand.shape[0]
    nodes = np.zeros((k, 12), dtype=np.int64)
    w = np.zeros((k, 12))
    pt = np.zeros((k, 3))
    ct = np.empty(k)
    cg = np.empty(k)
    for i in range(k):
        f = cand[i]
        ct[i] = close_t[f]
        cg[i] = gap[f]
        if f < nv:
            verts = (f, f, f)
            coef = (1.0, 0.0, 0.0)
        elif f < nv + ne:
            s = edge_s[f - nv]
            verts = (edges[f - nv, 0], edges[f - nv, 1], edges[f - nv, 1])
            coef = (1.0 - s, s, 0.0)
        else:
            g = f - nv - ne
            verts = (tris[g, 0], tris[g, 1], tris[g, 2])
            coef = (1.0 - face_b[g, 0] - face_b[g, 1], face_b[g, 0], face_b[g, 1])
        for j in range(3):
            c = coef[j]
            if c == 0.0:
                continue
            vj = verts[j]
            for r in range(3):
                pt[i, r] += c * points[vj, r]
            for m in range(4):
                nodes[i, 4 * j + m] = vertex_nodes[vj, m]
                w[i, 4 * j + m] = c * weights[vj, m]
    return nodes, w, pt, ct, cg


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def assemble_contact(cnodes, cw, cpoint, ct, cgap, centre, axis, radius, local, C, v_nodes, v_scope, w_scope,
                     inv_mass, inv_inertia, dt, slot, wbuf):
    """Rows of the contact problem u = W lam + b for the candidate features (from :func:`gather_rows`).

    Per candidate: frame rows (normal out of the scope, shaft tangent, circumferential tangent), the lever of
    the contact point about the scope reference point, and the relative velocity (tissue minus scope) of the
    unconstrained step, the normal row also carrying gap/dt. W = dt (G A^-1 G^T + G_s M_s^-1 G_s^T) with A^-1
    read from the precomputed compliance rows C = A^-1[contact DOFs, all DOFs] (3nc x 3N; ``local`` maps a node to
    its block of rows; A^-1 is symmetric, so C[local j, node i] is the (i, j) block). ``slot``
    is a scratch array (N,) of -1, restored on return. W is a view of ``wbuf`` (at least (3k)^2 floats; kept
    by the caller across steps: a fresh 30 MB W per step of a ram cost more in page faults than its arithmetic),
    valid until the next call.
    """
    k = cnodes.shape[0]
    frames = np.empty((k, 3, 3))
    levers = np.empty((k, 3))
    b = np.empty(3 * k)
    nodes = np.empty(12 * k, dtype=np.int64)
    ns = 0
    for i in range(k):
        for m in range(12):
            if cw[i, m] == 0.0:
                continue
            nd = cnodes[i, m]
            if slot[nd] < 0:
                slot[nd] = ns
                nodes[ns] = nd
                ns += 1
    nodes[:ns].sort()  # ascending: the compliance block below is read in memory order
    for s in range(ns):
        slot[nodes[s]] = s
    for i in range(k):
        t = ct[i]
        cx, cy, cz = centre[0] - t * axis[0], centre[1] - t * axis[1], centre[2] - t * axis[2]
        dx, dy, dz = cpoint[i, 0] - cx, cpoint[i, 1] - cy, cpoint[i, 2] - cz
        dist = np.sqrt(dx * dx + dy * dy + dz * dz)
        if dist > 1e-12:
            nx, ny, nz = dx / dist, dy / dist, dz / dist
        else:  # on the axis: any perpendicular
            rx, ry, rz = (0.0, 0.0, 1.0) if abs(axis[2]) < 0.9 else (1.0, 0.0, 0.0)
            nx, ny, nz = axis[1] * rz - axis[2] * ry, axis[2] * rx - axis[0] * rz, axis[0] * ry - axis[1] * rx
            nn = np.sqrt(nx * nx + ny * ny + nz * nz)
            nx, ny, nz = nx / nn, ny / nn, nz / nn
        an = axis[0] * nx + axis[1] * ny + axis[2] * nz
        tx, ty, tz = axis[0] - an * nx, axis[1] - an * ny, axis[2] - an * nz
        tn = np.sqrt(tx * tx + ty * ty + tz * tz)
        if tn > 1e-9:
            tx, ty, tz = tx / tn, ty / tn, tz / tn
        else:  # contact at the apex: any tangent
            rx, ry, rz = (0.0, 0.0, 1.0) if abs(nz) < 0.9 else (1.0, 0.0, 0.0)
            tx, ty, tz = ny * rz - nz * ry, nz * rx - nx * rz, nx * ry - ny * rx
            tn = np.sqrt(tx * tx + ty * ty + tz * tz)
            tx, ty, tz = tx / tn, ty / tn, tz / tn
        frames[i, 0, 0], frames[i, 0, 1], frames[i, 0, 2] = nx, ny, nz
        frames[i, 1, 0], frames[i, 1, 1], frames[i, 1, 2] = tx, ty, tz
        frames[i, 2, 0], frames[i, 2, 1], frames[i, 2, 2] = ny * tz - nz * ty, nz * tx - nx * tz, nx * ty - ny * tx
        lx, ly, lz = cx + radius * nx - centre[0], cy + radius * ny - centre[1], cz + radius * nz - centre[2]
        levers[i, 0], levers[i, 1], levers[i, 2] = lx, ly, lz
        # relative velocity: tissue point minus scope surface point
        ux = uy = uz = 0.0
        for m in range(12):
            w = cw[i, m]
            if w == 0.0:
                continue
            nd = cnodes[i, m]
            ux += w * v_nodes[nd, 0]
            uy += w * v_nodes[nd, 1]
            uz += w * v_nodes[nd, 2]
        ux -= v_scope[0] + (w_scope[1] * lz - w_scope[2] * ly)
        uy -= v_scope[1] + (w_scope[2] * lx - w_scope[0] * lz)
        uz -= v_scope[2] + (w_scope[0] * ly - w_scope[1] * lx)
        for a in range(3):
            b[3 * i + a] = frames[i, a, 0] * ux + frames[i, a, 1] * uy + frames[i, a, 2] * uz
        b[3 * i] += cgap[i] / dt
    # A^-1 among the involved nodes, gathered once into a compact block Cs (3ns x 3ns; issue 16: reading the
    # 37 MB compliance rows in the loops below jumped between pages at every access)
    m3 = 3 * ns
    Cs = np.empty((m3, m3))
    for s in range(ns):
        rb = 3 * local[nodes[s]]
        for a in range(3):
            src = rb + a
            dst = 3 * s + a
            for col in range(ns):
                cb = 3 * nodes[col]
                Cs[dst, 3 * col] = C[src, cb]
                Cs[dst, 3 * col + 1] = C[src, cb + 1]
                Cs[dst, 3 * col + 2] = C[src, cb + 2]
    # per candidate: its non-zero (node block, weight) pairs, and q = lever x e for each frame row (the scope's
    # rotational row); then block row by block row (issue 16: T = G A^-1 is never stored, so a sustained ram with
    # ~500 candidates runs in cache): P = sum_m w_m Cs[node_m block, :] (3 x 3ns), Ti = frames_i P, and for
    # every j >= i the 3 x 3 block G3 = sum_m w_jm Ti[:, node_jm block] . frames_j^T + the scope's term
    cnt = np.zeros(k, dtype=np.int64)
    sl = np.empty((k, 12), dtype=np.int64)
    wt = np.empty((k, 12))
    q = np.empty((k, 3, 3))
    for i in range(k):
        c = 0
        for m in range(12):
            w = cw[i, m]
            if w != 0.0:
                sl[i, c] = 3 * slot[cnodes[i, m]]
                wt[i, c] = w
                c += 1
        cnt[i] = c
        rx, ry, rz = levers[i, 0], levers[i, 1], levers[i, 2]
        for a in range(3):
            ex, ey, ez = frames[i, a, 0], frames[i, a, 1], frames[i, a, 2]
            q[i, a, 0], q[i, a, 1], q[i, a, 2] = ry * ez - rz * ey, rz * ex - rx * ez, rx * ey - ry * ex
    n3 = 3 * k
    # the scope's term dt (e_r . e_c / m + q_r . q_c / J) for every pair of rows, as one rank-6 product (BLAS)
    Js = np.empty((n3, 6))
    sm, sj = np.sqrt(dt * inv_mass), np.sqrt(dt * inv_inertia)
    for i in range(k):
        for a in range(3):
            r = 3 * i + a
            for d in range(3):
                Js[r, d] = sm * frames[i, a, d]
                Js[r, 3 + d] = sj * q[i, a, d]
    W = wbuf[:n3 * n3].reshape((n3, n3))
    np.dot(Js, Js.T, W)
    P = np.empty((3, m3))
    Ti = np.empty((3, m3))
    for i in range(k):
        P[:, :] = 0.0
        for c in range(cnt[i]):
            w = wt[i, c]
            sb = sl[i, c]
            for a in range(3):
                for col in range(m3):
                    P[a, col] += w * Cs[sb + a, col]
        for a in range(3):
            e0, e1, e2 = frames[i, a, 0], frames[i, a, 1], frames[i, a, 2]
            for col in range(m3):
                Ti[a, col] = dt * (e0 * P[0, col] + e1 * P[1, col] + e2 * P[2, col])
        r0, r1, r2 = 3 * i, 3 * i + 1, 3 * i + 2
        for j in range(i, k):
            # the tissue displacement of candidate j's surface point under each of i's unit multipliers
            g00 = g01 = g02 = g10 = g11 = g12 = g20 = g21 = g22 = 0.0
            for c in range(cnt[j]):
                w = wt[j, c]
                s3 = sl[j, c]
                g00 += w * Ti[0, s3]
                g01 += w * Ti[0, s3 + 1]
                g02 += w * Ti[0, s3 + 2]
                g10 += w * Ti[1, s3]
                g11 += w * Ti[1, s3 + 1]
                g12 += w * Ti[1, s3 + 2]
                g20 += w * Ti[2, s3]
                g21 += w * Ti[2, s3 + 1]
                g22 += w * Ti[2, s3 + 2]
            for bb in range(3):
                fx, fy, fz = frames[j, bb, 0], frames[j, bb, 1], frames[j, bb, 2]
                col = 3 * j + bb
                W[r0, col] += fx * g00 + fy * g01 + fz * g02
                W[r1, col] += fx * g10 + fy * g11 + fz * g12
                W[r2, col] += fx * g20 + fy * g21 + fz * g22
    tile = 8  # the lower off-diagonal blocks from the upper, in tiles small enough for the TLB
    for t0 in range(0, n3, tile):
        for u0 in range(0, t0 + 1, tile):
            for r in range(t0, min(t0 + tile, n3)):
                lim = min(min(u0 + tile, r), 3 * (r // 3))  # below the row's own candidate block
                for c in range(u0, lim):
                    W[r, c] = W[c, r]
    for s in range(ns):
        slot[nodes[s]] = -1
    return frames, levers, W, b


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def pgs_friction(W, b, mu, lam, max_sweeps, tol):
    """Projected block Gauss-Seidel on u = W lam + b: u_n >= 0 ⊥ lam_n >= 0, |lam_t| <= mu lam_n.

    ``lam`` holds the warm start and is overwritten. Returns the number of sweeps used.
    """
    k = b.shape[0] // 3
    u = W @ lam + b
    sweeps = 0
    for sweep in range(max_sweeps):
        sweeps = sweep + 1
        change = 0.0
        scale = 1e-12
        for i in range(k):
            r0, r1, r2 = 3 * i, 3 * i + 1, 3 * i + 2
            # normal first (decoupled scalar), then the tangential pair, each projected
            old0, old1, old2 = lam[r0], lam[r1], lam[r2]
            n_new = old0 - u[r0] / W[r0, r0]
            if n_new < 0.0:
                n_new = 0.0
            # tangential: block solve with the 2x2 tangent block
            a11, a12, a21, a22 = W[r1, r1], W[r1, r2], W[r2, r1], W[r2, r2]
            du0 = (n_new - old0) * W[r1, r0]
            du1 = (n_new - old0) * W[r2, r0]
            g1 = u[r1] + du0
            g2 = u[r2] + du1
            det = a11 * a22 - a12 * a21
            t1 = old1 - (a22 * g1 - a12 * g2) / det
            t2 = old2 - (-a21 * g1 + a11 * g2) / det
            lim = mu * n_new
            mag = np.sqrt(t1 * t1 + t2 * t2)
            if mag > lim:
                if mag > 0.0:
                    t1 *= lim / mag
                    t2 *= lim / mag
                else:
                    t1 = 0.0
                    t2 = 0.0
            d0, d1, d2 = n_new - old0, t1 - old1, t2 - old2
            if d0 != 0.0 or d1 != 0.0 or d2 != 0.0:
                for r in range(u.shape[0]):  # W is symmetric: its rows (contiguous) are its columns
                    u[r] += W[r0, r] * d0 + W[r1, r] * d1 + W[r2, r] * d2
                lam[r0], lam[r1], lam[r2] = n_new, t1, t2
            change = max(change, abs(d0), abs(d1), abs(d2))
            scale = max(scale, abs(n_new))
        if change <= tol * scale:
            break
    return sweeps


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def scatter_forces(nodes, weights, forces, frames, out):
    """out[node] += weight * (frame^T lam) for every row's up to 12 (node, weight) pairs (out zeroed first)."""
    out[:, :] = 0.0
    for i in range(nodes.shape[0]):
        fx = forces[i, 0] * frames[i, 0, 0] + forces[i, 1] * frames[i, 1, 0] + forces[i, 2] * frames[i, 2, 0]
        fy = forces[i, 0] * frames[i, 0, 1] + forces[i, 1] * frames[i, 1, 1] + forces[i, 2] * frames[i, 2, 1]
        fz = forces[i, 0] * frames[i, 0, 2] + forces[i, 1] * frames[i, 1, 2] + forces[i, 2] * frames[i, 2, 2]
        for m in range(12):
            w = weights[i, m]
            if w != 0.0:
                n = nodes[i, m]
                out[n, 0] += w * fx
                out[n, 1] += w * fy
                out[n, 2] += w * fz


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def compliance_response(C, local, f, out):
    """out = A^-1 f for nodal forces ``f`` (N, 3) that are non-zero on contact nodes only: the sum of the rows of
    C = A^-1[contact DOFs, :] (A^-1 symmetric) weighted by the force components (out (3N,), zeroed first)."""
    out[:] = 0.0
    n3 = out.shape[0]
    for node in range(f.shape[0]):
        for b in range(3):
            fb = f[node, b]
            if fb != 0.0:
                row = 3 * local[node] + b
                for k in range(n3):
                    out[k] += fb * C[row, k]
