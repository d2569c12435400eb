"""numba kernels of the scope contact's solve: the rows of the candidate features, the frictional projected
Gauss-Seidel on the Delassus operator (left factored, never formed) and the tissue's response (hot loops only;
no Python objects). Detection is :mod:`._detect_kernels`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_CACHE = True  # error_model="numpy": a non-finite state gives NaN, reported as instability, not ZeroDivisionError;
# no fastmath (as the force pass and the solve): the same bits whether a helper is inlined or not, compiled afresh
# or loaded from numba's cache (Ray's workers against the serial run; README, issue 16)


@njit(cache=_CACHE, error_model="numpy")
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


@njit(cache=_CACHE, error_model="numpy")
def contact_rows(cnodes, cw, cpoint, ct, cgap, centre, axis, radius, v_nodes, v_scope, w_scope, inv_mass,
                 inv_inertia, dt, slot):
    """Rows of the contact problem u = W lam + b for the candidate features (from :func:`gather_rows`), without
    forming W.

    Per candidate: frame rows (normal out of the scope, shaft tangent, circumferential tangent), the lever of
    the contact point about the scope reference point, and the relative velocity (tissue minus scope) of the
    unconstrained step, the normal row also carrying gap/dt. W = dt G A^-1 G^T + Js Js^T is left factored:
    ``nodes`` are the tissue nodes the rows touch (ascending); G's row r = 3i + a has ``cnt[i]`` entries,
    ``gcoef[r, :cnt[i]]`` at the involved-DOF indices ``gidx[i, :cnt[i]]`` (3 x node slot + axis; the weight of
    each node times the row's direction); ``Js`` (3k x 6) holds the scope's rows scaled so that
    Js Js^T = dt (e_r . e_c / m + q_r . q_c / J), q the lever cross the row direction. ``slot`` is a scratch
    array (N,) of -1, restored on return.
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
    nodes = nodes[:ns].copy()
    nodes.sort()  # ascending: the compliance rows are read in memory order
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
    cnt = np.zeros(k, dtype=np.int64)
    gidx = np.empty((k, 36), dtype=np.int64)
    gcoef = np.empty((3 * k, 36))
    Js = np.empty((3 * k, 6))
    sm, sj = np.sqrt(dt * inv_mass), np.sqrt(dt * inv_inertia)
    for i in range(k):
        c = 0
        for m in range(12):
            w = cw[i, m]
            if w != 0.0:
                s3 = 3 * slot[cnodes[i, m]]
                for d in range(3):
                    gidx[i, c + d] = s3 + d
                    for a in range(3):
                        gcoef[3 * i + a, c + d] = w * frames[i, a, d]
                c += 3
        cnt[i] = c
        rx, ry, rz = levers[i, 0], levers[i, 1], levers[i, 2]
        for a in range(3):
            ex, ey, ez = frames[i, a, 0], frames[i, a, 1], frames[i, a, 2]
            r = 3 * i + a
            Js[r, 0], Js[r, 1], Js[r, 2] = sm * ex, sm * ey, sm * ez
            Js[r, 3], Js[r, 4], Js[r, 5] = sj * (ry * ez - rz * ey), sj * (rz * ex - rx * ez), sj * (rx * ey - ry * ex)
    for s in range(ns):
        slot[nodes[s]] = -1
    return frames, levers, b, Js, nodes, gidx, gcoef, cnt


@njit(cache=_CACHE, error_model="numpy")
def _response_rows(i, C, local, nodes, Js, gidx, gcoef, cnt, dt, Cs, have, T, D, t_max):
    """Candidate i's three rows of T = dt G A^-1 (3 x 3ns: the displacement of every involved DOF under each of
    its unit multipliers), their largest magnitudes ``t_max`` and its diagonal block D_i = W_ii, computed on first
    use. The A^-1 blocks among the involved nodes are gathered from the compliance rows C = A^-1[contact DOFs,
    all DOFs] (3nc x 3N; ``local`` maps a node to its block of rows; A^-1 is symmetric) into ``Cs``, one node's
    rows at a time (``have``)."""
    ns = nodes.shape[0]
    m3 = 3 * ns
    for c in range(0, cnt[i], 3):
        s = gidx[i, c] // 3
        if have[s]:
            continue
        rb = 3 * local[nodes[s]]
        for a in range(3):
            src = rb + a
            dst = 3 * s + a
            for col in range(ns):
                cb = 3 * nodes[col]
                Cs[dst, 3 * col] = C[src, cb]
                Cs[dst, 3 * col + 1] = C[src, cb + 1]
                Cs[dst, 3 * col + 2] = C[src, cb + 2]
        have[s] = True
    r0 = 3 * i
    for a in range(3):
        r = r0 + a
        T[r, :] = 0.0
        for c in range(cnt[i]):  # T_r = dt sum_c gcoef[r, c] Cs[gidx c, :] (Cs symmetric)
            g = dt * gcoef[r, c]
            src = gidx[i, c]
            for col in range(m3):
                T[r, col] += g * Cs[src, col]
        t_max[r] = 0.0
        for col in range(m3):
            t_max[r] = max(t_max[r], abs(T[r, col]))
    for a in range(3):  # D_i = T_i G_i^T + Js_i Js_i^T
        r = r0 + a
        for bb in range(3):
            q = r0 + bb
            acc = 0.0
            for c in range(cnt[i]):
                acc += gcoef[q, c] * T[r, gidx[i, c]]
            for d in range(6):
                acc += Js[r, d] * Js[q, d]
            D[i, a, bb] = acc


@njit(cache=_CACHE, error_model="numpy")
def _row_velocity(i, r, Js, gidx, gcoef, cnt, z, y, b):
    """u of row r (of candidate i) = b + G_r . z + Js_r . y."""
    acc = b[r]
    for c in range(cnt[i]):
        acc += gcoef[r, c] * z[gidx[i, c]]
    for d in range(6):
        acc += Js[r, d] * y[d]
    return acc


@njit(cache=_CACHE, error_model="numpy")
def pgs_friction(C, local, nodes, Js, gidx, gcoef, cnt, b, dt, mu, lam, max_sweeps, tol):
    """Projected block Gauss-Seidel on u = W lam + b: u_n >= 0 ⊥ lam_n >= 0, |lam_t| <= mu lam_n, with W left
    factored (rows from :func:`contact_rows`).

    W = G T^T + Js Js^T with T = dt G A^-1 among the involved nodes, so u = b + G z + Js y for z = T^T lam (3ns)
    and y = Js^T lam (6), kept as the multipliers change: a changed candidate costs 3 x 3ns, not a row of the
    3k x 3k W, and W is never formed. The contact set is a few of the candidates (3-13 of 60-640 in a novice's
    passage). A free candidate (lam = 0) whose normal row separates (u_n >= 0) stays free (its projections give
    zero), so only its normal row is evaluated and its T rows are never computed. Nor is that row evaluated
    again while it cannot have turned negative: since it was, u_n moved by at most ||G_n||_1 times the sum, over
    the updates since, of a bound of z's largest change (sum_a |d_a| max |T_a|), plus the same for y and Js_n. A
    candidate whose last u_n exceeds that drift (x 1.01, plus 1e-10 of the magnitudes for rounding) is skipped:
    the decision the evaluation would have made, so the multipliers are the same bits (most solves of a novice's
    passage run all 50 sweeps over hundreds of candidates, most of them far from contact).
    Mathematically the block Gauss-Seidel on the assembled W (issue 16's kernel); tested against it.
    ``lam`` holds the warm start and is overwritten. Returns the number of sweeps used.
    """
    k = b.shape[0] // 3
    ns = nodes.shape[0]
    m3 = 3 * ns
    Cs = np.empty((m3, m3))
    have = np.zeros(ns, dtype=np.bool_)
    T = np.empty((3 * k, m3))
    D = np.empty((k, 3, 3))
    ready = np.zeros(k, dtype=np.bool_)
    t_max = np.zeros(3 * k)
    z = np.zeros(m3)
    y = np.zeros(6)
    for i in range(k):
        r0 = 3 * i
        if lam[r0] != 0.0 or lam[r0 + 1] != 0.0 or lam[r0 + 2] != 0.0:
            _response_rows(i, C, local, nodes, Js, gidx, gcoef, cnt, dt, Cs, have, T, D, t_max)
            ready[i] = True
            for a in range(3):
                la = lam[r0 + a]
                for col in range(m3):
                    z[col] += T[r0 + a, col] * la
                for d in range(6):
                    y[d] += Js[r0 + a, d] * la
    # the separation bound of free candidates: ||G_n||_1, ||Js_n||_1, and the running sums of max |change| of z, y
    gn1 = np.zeros(k)
    jn1 = np.zeros(k)
    js_max = np.zeros(3 * k)
    for i in range(k):
        for c in range(cnt[i]):
            gn1[i] += abs(gcoef[3 * i, c])
        for d in range(6):
            jn1[i] += abs(Js[3 * i, d])
            for a in range(3):
                js_max[3 * i + a] = max(js_max[3 * i + a], abs(Js[3 * i + a, d]))
    z_mag = 0.0
    for col in range(m3):
        z_mag = max(z_mag, abs(z[col]))
    y_mag = 0.0
    for d in range(6):
        y_mag = max(y_mag, abs(y[d]))
    dz_sum = 0.0
    dy_sum = 0.0
    known = np.zeros(k, dtype=np.bool_)
    last_u = np.empty(k)
    last_dz = np.empty(k)
    last_dy = np.empty(k)
    sweeps = 0
    for sweep in range(max_sweeps):
        sweeps = sweep + 1
        change = 0.0
        scale = 1e-12
        for i in range(k):
            r0, r1, r2 = 3 * i, 3 * i + 1, 3 * i + 2
            old0, old1, old2 = lam[r0], lam[r1], lam[r2]
            free = old0 == 0.0 and old1 == 0.0 and old2 == 0.0
            if free and known[i]:
                drift = gn1[i] * (dz_sum - last_dz[i]) + jn1[i] * (dy_sum - last_dy[i])
                rounding = 1e-10 * (abs(b[r0]) + gn1[i] * (z_mag + dz_sum) + jn1[i] * (y_mag + dy_sum))
                if last_u[i] > 1.01 * drift + rounding:
                    continue  # cannot have reached u_n < 0 since it was evaluated: stays free
            u0 = _row_velocity(i, r0, Js, gidx, gcoef, cnt, z, y, b)
            if free and u0 >= 0.0:
                known[i] = True  # free and separating: stays free
                last_u[i], last_dz[i], last_dy[i] = u0, dz_sum, dy_sum
                continue
            known[i] = False
            if not ready[i]:
                _response_rows(i, C, local, nodes, Js, gidx, gcoef, cnt, dt, Cs, have, T, D, t_max)
                ready[i] = True
            # normal first (decoupled scalar), then the tangential pair, each projected
            n_new = old0 - u0 / D[i, 0, 0]
            if n_new < 0.0:
                n_new = 0.0
            # tangential: block solve with the 2x2 tangent block
            a11, a12, a21, a22 = D[i, 1, 1], D[i, 1, 2], D[i, 2, 1], D[i, 2, 2]
            g1 = _row_velocity(i, r1, Js, gidx, gcoef, cnt, z, y, b) + (n_new - old0) * D[i, 1, 0]
            g2 = _row_velocity(i, r2, Js, gidx, gcoef, cnt, z, y, b) + (n_new - old0) * D[i, 2, 0]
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
                for col in range(m3):
                    z[col] += T[r0, col] * d0 + T[r1, col] * d1 + T[r2, col] * d2
                for d in range(6):
                    y[d] += Js[r0, d] * d0 + Js[r1, d] * d1 + Js[r2, d] * d2
                # bounds of max |change| of z and y (rows' largest entries: the z loop stays a plain update)
                dz_sum += abs(d0) * t_max[r0] + abs(d1) * t_max[r1] + abs(d2) * t_max[r2]
                dy_sum += abs(d0) * js_max[r0] + abs(d1) * js_max[r1] + abs(d2) * js_max[r2]
                lam[r0], lam[r1], lam[r2] = n_new, t1, t2
            change = max(change, abs(d0), abs(d1), abs(d2))
            scale = max(scale, abs(n_new))
        if change <= tol * scale:
            break
    return sweeps


@njit(cache=_CACHE, error_model="numpy")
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


@njit(cache=_CACHE, error_model="numpy")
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
