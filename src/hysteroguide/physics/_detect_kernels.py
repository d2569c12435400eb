"""numba kernels of the scope's collision detection: the capsule's gaps to the features of the collision surface
(vertex, edge, face), the candidate rows, and the failure checks (the volumetric backstop, V/V0) (hot loops only;
no Python objects).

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
