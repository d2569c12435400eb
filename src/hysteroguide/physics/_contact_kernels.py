"""numba kernels of the scope contact: feature detection (vertex, edge, face), rows, the frictional PGS, and
the volumetric backstop (hot loops only; no Python objects).

The scope is a capsule: the axis segment from the tip-hemisphere centre ``c`` (t = 0) back to c - L axis
(t = L), radius r. Closest points follow Ericson, *Real-Time Collision Detection* (2005) §5.1.5 (point–
triangle) and §5.1.9 (segment–segment); the crossing test is Möller & Trumbore (1997).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_CACHE = True  # error_model="numpy": a non-finite state gives NaN gaps (reported as instability), not ZeroDivisionError
FAR = 1e30  # the gap of a feature that was culled
_EPS = 1e-9  # a closest point closer than this (in edge or barycentric parameter) to a boundary belongs to it


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def capsule_gaps(points, centre, axis, length, radius, gap, closest_t):
    """Signed gap of each point to the capsule (hemisphere centre ``centre``, shaft along -axis)."""
    for i in range(points.shape[0]):
        dx = points[i, 0] - centre[0]
        dy = points[i, 1] - centre[1]
        dz = points[i, 2] - centre[2]
        t = -(dx * axis[0] + dy * axis[1] + dz * axis[2])  # distance behind the tip centre along the shaft
        if t < 0.0:
            t = 0.0
        elif t > length:
            t = length
        cx = dx + t * axis[0]
        cy = dy + t * axis[1]
        cz = dz + t * axis[2]
        gap[i] = np.sqrt(cx * cx + cy * cy + cz * cz) - radius
        closest_t[i] = t


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def _axis_edge(centre, axis, length, p, q):
    """Closest points of the axis segment and the edge p->q: (t along the axis in m, s in [0, 1] on the edge)."""
    d1x, d1y, d1z = -length * axis[0], -length * axis[1], -length * axis[2]
    d2x, d2y, d2z = q[0] - p[0], q[1] - p[1], q[2] - p[2]
    rx, ry, rz = centre[0] - p[0], centre[1] - p[1], centre[2] - p[2]
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    c = d1x * rx + d1y * ry + d1z * rz
    b = d1x * d2x + d1y * d2y + d1z * d2z
    den = a * e - b * b
    u = 0.0
    if den > 1e-30 * a * e:
        u = min(max((b * f - c * e) / den, 0.0), 1.0)
    s = (b * u + f) / e
    if s < 0.0:
        s = 0.0
        u = min(max(-c / a, 0.0), 1.0)
    elif s > 1.0:
        s = 1.0
        u = min(max((b - c) / a, 0.0), 1.0)
    return u * length, s


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def _closest_on_triangle(px, py, pz, a, b, c):
    """Barycentric (wa, wb, wc) of the point of triangle abc closest to p (Ericson §5.1.5)."""
    abx, aby, abz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    acx, acy, acz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    apx, apy, apz = px - a[0], py - a[1], pz - a[2]
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return 1.0, 0.0, 0.0
    bpx, bpy, bpz = px - b[0], py - b[1], pz - b[2]
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return 0.0, 1.0, 0.0
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        v = d1 / (d1 - d3)
        return 1.0 - v, v, 0.0
    cpx, cpy, cpz = px - c[0], py - c[1], pz - c[2]
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        return 0.0, 0.0, 1.0
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        w = d2 / (d2 - d6)
        return 1.0 - w, 0.0, w
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return 0.0, 1.0 - w, w
    den = 1.0 / (va + vb + vc)
    v = vb * den
    w = vc * den
    return 1.0 - v - w, v, w


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def _segment_crosses(ox, oy, oz, dx, dy, dz, a, b, c):
    """Whether the segment o + u d, u in [0, 1], crosses triangle abc (Möller–Trumbore)."""
    e1x, e1y, e1z = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    e2x, e2y, e2z = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    hx, hy, hz = dy * e2z - dz * e2y, dz * e2x - dx * e2z, dx * e2y - dy * e2x
    det = e1x * hx + e1y * hy + e1z * hz
    if abs(det) < 1e-30:
        return False
    inv = 1.0 / det
    sx, sy, sz = ox - a[0], oy - a[1], oz - a[2]
    u = inv * (sx * hx + sy * hy + sz * hz)
    if u < 0.0 or u > 1.0:
        return False
    qx, qy, qz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
    v = inv * (dx * qx + dy * qy + dz * qz)
    if v < 0.0 or u + v > 1.0:
        return False
    w = inv * (e2x * qx + e2y * qy + e2z * qz)
    return 0.0 <= w <= 1.0


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def detect_features(points, edges, tris, tau_e, tau_f, reach_e, reach_f, centre, axis, length, radius, cull, gap,
                    close_t, edge_s, face_b):
    """Gaps of every feature of the collision surface to the capsule; returns how many triangles the scope
    axis (from the tip centre back) crosses, and the depth of the deepest surface point inside the capsule.

    ``gap`` and ``close_t`` have one entry per feature (vertices, then edges, then faces): the gap (edges and
    faces less their faceting tolerance) and the closest axis point (m behind the tip centre). An edge counts
    only where its closest point is interior (else the vertex is the feature), a face only where the point of it
    closest to the tip centre is interior and in front of the shaft (elsewhere the segment–triangle distance is
    reached on an edge or a vertex unless the axis crosses the face). Features farther than ``cull`` beyond what
    their vertices' gaps allow get FAR.
    """
    nv = points.shape[0]
    ne = edges.shape[0]
    capsule_gaps(points, centre, axis, length, radius, gap[:nv], close_t[:nv])
    deepest = 0.0
    for i in range(nv):
        deepest = max(deepest, -gap[i])
    for j in range(ne):
        k = nv + j
        a, b = edges[j, 0], edges[j, 1]
        close_t[k] = 0.0
        edge_s[j] = 0.0
        if min(gap[a], gap[b]) > reach_e[j] + cull:
            gap[k] = FAR
            continue
        t, s = _axis_edge(centre, axis, length, points[a], points[b])
        if s <= _EPS or s >= 1.0 - _EPS:
            gap[k] = FAR
            continue
        qx = points[a, 0] + s * (points[b, 0] - points[a, 0]) - (centre[0] - t * axis[0])
        qy = points[a, 1] + s * (points[b, 1] - points[a, 1]) - (centre[1] - t * axis[1])
        qz = points[a, 2] + s * (points[b, 2] - points[a, 2]) - (centre[2] - t * axis[2])
        gap[k] = np.sqrt(qx * qx + qy * qy + qz * qz) - radius + tau_e[j]
        deepest = max(deepest, tau_e[j] - gap[k])
        close_t[k] = t
        edge_s[j] = s
    # the crossing test runs from the tip centre back: the apex itself may dip into a face by its tolerance
    ax, ay, az = centre[0], centre[1], centre[2]
    dx, dy, dz = -length * axis[0], -length * axis[1], -length * axis[2]
    crossings = 0
    for f in range(tris.shape[0]):
        k = nv + ne + f
        i0, i1, i2 = tris[f, 0], tris[f, 1], tris[f, 2]
        close_t[k] = 0.0
        face_b[f, 0] = 0.0
        face_b[f, 1] = 0.0
        gmin = min(gap[i0], min(gap[i1], gap[i2]))
        if gmin > reach_f[f] + cull:
            gap[k] = FAR
            continue
        if gmin <= reach_f[f] - radius + 1e-9:  # some face point may lie on the axis
            if _segment_crosses(ax, ay, az, dx, dy, dz, points[i0], points[i1], points[i2]):
                crossings += 1
        wa, wb, wc = _closest_on_triangle(centre[0], centre[1], centre[2], points[i0], points[i1], points[i2])
        if wa <= _EPS or wb <= _EPS or wc <= _EPS:
            gap[k] = FAR
            continue
        qx = wa * points[i0, 0] + wb * points[i1, 0] + wc * points[i2, 0] - centre[0]
        qy = wa * points[i0, 1] + wb * points[i1, 1] + wc * points[i2, 1] - centre[1]
        qz = wa * points[i0, 2] + wb * points[i1, 2] + wc * points[i2, 2] - centre[2]
        if qx * axis[0] + qy * axis[1] + qz * axis[2] < 0.0:  # beside the shaft: an edge is closer
            gap[k] = FAR
            continue
        gap[k] = np.sqrt(qx * qx + qy * qy + qz * qz) - radius + tau_f[f]
        deepest = max(deepest, tau_f[f] - gap[k])
        face_b[f, 0] = wb
        face_b[f, 1] = wc
    return crossings, deepest


@njit(cache=_CACHE, error_model="numpy")
def select_candidates(gap, close_t, vel, edges, tris, axis, v, w, base_margin, dt):
    """Features whose gap is below base_margin + 2 dt |v + w x r - v_tissue|, r the closest axis point from
    the tip centre and v_tissue the velocity of the feature's vertices (the largest relative speed over them):
    everything that can touch the scope within the step gets a row."""
    nv = vel.shape[0]
    ne = edges.shape[0]
    out = np.empty(gap.shape[0], dtype=np.int64)
    k = 0
    for i in range(gap.shape[0]):
        if gap[i] >= base_margin + 1.0:  # culled or far away whatever the motion (1 m): skip the speed
            continue
        t = close_t[i]
        rx, ry, rz = -t * axis[0], -t * axis[1], -t * axis[2]
        sx = v[0] + w[1] * rz - w[2] * ry
        sy = v[1] + w[2] * rx - w[0] * rz
        sz = v[2] + w[0] * ry - w[1] * rx
        if i < nv:
            verts = (i, i, i)
        elif i < nv + ne:
            verts = (edges[i - nv, 0], edges[i - nv, 1], edges[i - nv, 1])
        else:
            f = i - nv - ne
            verts = (tris[f, 0], tris[f, 1], tris[f, 2])
        rel = 0.0
        for q in verts:
            dx, dy, dz = sx - vel[q, 0], sy - vel[q, 1], sz - vel[q, 2]
            rel = max(rel, np.sqrt(dx * dx + dy * dy + dz * dz))
        if gap[i] < base_margin + 2.0 * dt * rel:
            out[k] = i
            k += 1
    return out[:k]


@njit(cache=_CACHE, fastmath=True, error_model="numpy")
def min_volume_ratio(x, tets, rest_volume, node_flag):
    """Smallest V/V0 over the tetrahedra with a flagged node (1.0 when none is flagged); V signed, so an
    inverted element gives a negative ratio."""
    best = 1.0
    for e in range(tets.shape[0]):
        a, b, c, d = tets[e, 0], tets[e, 1], tets[e, 2], tets[e, 3]
        if not (node_flag[a] or node_flag[b] or node_flag[c] or node_flag[d]):
            continue
        ux, uy, uz = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
        vx, vy, vz = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
        wx, wy, wz = x[d, 0] - x[a, 0], x[d, 1] - x[a, 1], x[d, 2] - x[a, 2]
        vol = ((uy * vz - uz * vy) * wx + (uz * vx - ux * vz) * wy + (ux * vy - uy * vx) * wz) / 6.0
        best = min(best, vol / rest_volume[e])
    return best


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
    # A^-1 among the involved nodes, gathered once into a compact block (3ns x 3ns; issue 16: reading the
    # 37 MB compliance rows in the loops below jumped between pages at every access), then
    # T = G A^-1 restricted to the involved nodes: per candidate P = sum_m w_m Csub[node_m block, :] (3 x 3ns),
    # its 3 rows T = frames P; then W = T G^T + scope term.
    m3 = 3 * ns
    Cs = np.empty((m3, m3))
    for s in range(ns):
        rb = 3 * local[nodes[s]]
        for a in range(3):
            src = rb + a
            dst = 3 * s + a
            for q in range(ns):
                cb = 3 * nodes[q]
                Cs[dst, 3 * q] = C[src, cb]
                Cs[dst, 3 * q + 1] = C[src, cb + 1]
                Cs[dst, 3 * q + 2] = C[src, cb + 2]
    # per candidate: its non-zero (node block, weight) pairs, and q = lever x e for each frame row (the scope's
    # rotational row); then block row by block row (issue 16: T = G A^-1 is never stored, so a sustained ram with
    # ~500 candidates runs in cache): P = sum_m w_m Csub[node_m block, :] (3 x 3ns), Ti = frames_i P, and for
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
def tissue_depths(x, tets, faces, samples, out):
    """Depth of each sample point inside the deformed tissue volume (0 outside): if a tetrahedron contains
    it, the distance to the nearest boundary face of the mechanical mesh, else 0. Inverted tetrahedra count too:
    a scope inside a wall folded around it is inside the tissue (the conservative reading)."""
    ns = samples.shape[0]
    inside = np.zeros(ns, dtype=np.bool_)
    lo = np.empty(3)
    hi = np.empty(3)
    s_lo = np.empty(3)  # the samples' bounding box: an element off it on one axis is skipped on that axis alone
    s_hi = np.empty(3)
    for r in range(3):
        s_lo[r] = samples[:, r].min()
        s_hi[r] = samples[:, r].max()
    for e in range(tets.shape[0]):
        off = False
        for r in range(3):
            lo[r] = min(min(x[tets[e, 0], r], x[tets[e, 1], r]), min(x[tets[e, 2], r], x[tets[e, 3], r]))
            hi[r] = max(max(x[tets[e, 0], r], x[tets[e, 1], r]), max(x[tets[e, 2], r], x[tets[e, 3], r]))
            if hi[r] < s_lo[r] or lo[r] > s_hi[r]:
                off = True
                break
        if off:
            continue
        for i in range(ns):
            if inside[i]:
                continue
            px, py, pz = samples[i, 0], samples[i, 1], samples[i, 2]
            if px < lo[0] or px > hi[0] or py < lo[1] or py > hi[1] or pz < lo[2] or pz > hi[2]:
                continue
            o = tets[e, 0]
            m00, m10, m20 = x[tets[e, 1], 0] - x[o, 0], x[tets[e, 1], 1] - x[o, 1], x[tets[e, 1], 2] - x[o, 2]
            m01, m11, m21 = x[tets[e, 2], 0] - x[o, 0], x[tets[e, 2], 1] - x[o, 1], x[tets[e, 2], 2] - x[o, 2]
            m02, m12, m22 = x[tets[e, 3], 0] - x[o, 0], x[tets[e, 3], 1] - x[o, 1], x[tets[e, 3], 2] - x[o, 2]
            det = (m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20))
            if abs(det) < 1e-30:
                continue
            qx, qy, qz = px - x[o, 0], py - x[o, 1], pz - x[o, 2]
            l1 = (qx * (m11 * m22 - m12 * m21) - m01 * (qy * m22 - m12 * qz) + m02 * (qy * m21 - m11 * qz)) / det
            l2 = (m00 * (qy * m22 - m12 * qz) - qx * (m10 * m22 - m12 * m20) + m02 * (m10 * qz - qy * m20)) / det
            l3 = (m00 * (m11 * qz - qy * m21) - m01 * (m10 * qz - qy * m20) + qx * (m10 * m21 - m11 * m20)) / det
            if l1 >= 0.0 and l2 >= 0.0 and l3 >= 0.0 and l1 + l2 + l3 <= 1.0:
                inside[i] = True
    for i in range(ns):
        out[i] = 0.0
        if not inside[i]:
            continue
        px, py, pz = samples[i, 0], samples[i, 1], samples[i, 2]
        best = 1e30
        for f in range(faces.shape[0]):
            a, b, c = x[faces[f, 0]], x[faces[f, 1]], x[faces[f, 2]]
            wa, wb, wc = _closest_on_triangle(px, py, pz, a, b, c)
            dx = wa * a[0] + wb * b[0] + wc * c[0] - px
            dy = wa * a[1] + wb * b[1] + wc * c[1] - py
            dz = wa * a[2] + wb * b[2] + wc * c[2] - pz
            best = min(best, dx * dx + dy * dy + dz * dz)
        out[i] = np.sqrt(best)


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
