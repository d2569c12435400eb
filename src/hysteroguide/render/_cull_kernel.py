"""numba kernels of the camera's per-frame work on the CPU: the mesh update and the face culling.

:func:`map_vertices` is the barycentric mapping of :func:`hysteroguide.anatomy.sections.deformed_surface` as a
loop (the same sums, ~5× faster than its ``einsum``; a test holds them equal).

:func:`visible_faces`: only faces that can cover a pixel go to the rasteriser.

On llvmpipe the cost of a frame is mostly per triangle (vertex shading, set-up and clipping of all ~29 k faces,
even of those it then culls), not per pixel. From inside the lumen about one face in six faces the lens and lies
in the view, so culling on the CPU first (well under a millisecond here) makes the frame several times faster.
Both tests are conservative, so the image is the one GL would draw with back-face culling:

- back faces: a triangle faces the eye iff the eye lies on the side its normal (v1 - v0) × (v2 - v0) points to
  (the surface's normals point out of the tissue), which is GL's counter-clockwise front face under a
  perspective projection;
- the view frustum: a triangle is dropped only if all three vertices lie outside one and the same plane (near,
  far, and the four sides, widened by 0.1 %), the classic outcode test.

The same loop counts the faces that a ray from the eye crosses (the parity test of a point in a closed surface):
an odd count means the lens is inside the tissue.
"""

from __future__ import annotations

from numba import njit

_SIDE_MARGIN = 1.001  # widen the side planes a little: a face touching the image border is kept
_RAY_SKEW_X = 1.2345679e-4  # the parity ray leaves the view axis by ~0.1 mrad, so it never runs along the
_RAY_SKEW_Y = 0.7654321e-4  # edges a mesh has in its symmetry plane (a ray through an edge would count it twice)


@njit(cache=True, fastmath=False)
def map_vertices(nodes, vertex_nodes, weights, out):
    """``out[i] = sum_k weights[i, k] * nodes[vertex_nodes[i, k]]``: the visual vertices on the FEM nodes."""
    for i in range(out.shape[0]):
        x = 0.0
        y = 0.0
        z = 0.0
        for k in range(4):
            j = vertex_nodes[i, k]
            w = weights[i, k]
            x += w * nodes[j, 0]
            y += w * nodes[j, 1]
            z += w * nodes[j, 2]
        out[i, 0] = x
        out[i, 1] = y
        out[i, 2] = z


@njit(cache=True, fastmath=True)
def visible_faces(vertices, triangles, eye, right, up, forward, tan_half, near, far, codes, view, out_tri,
                  out_face, out_z):
    """Write the faces that can be seen to ``out_tri`` (their vertex indices), ``out_face`` (their index in
    ``triangles``) and ``out_z`` (their nearest vertex's depth along the view axis), in order. Returns (how many,
    how many faces a ray from the eye along the view axis crosses: odd when the eye is inside the closed surface).
    ``codes`` (one byte per vertex) and ``view`` (view coordinates, (n, 3)) are scratch space."""
    t = tan_half * _SIDE_MARGIN
    for i in range(vertices.shape[0]):
        dx = vertices[i, 0] - eye[0]
        dy = vertices[i, 1] - eye[1]
        dz = vertices[i, 2] - eye[2]
        z = dx * forward[0] + dy * forward[1] + dz * forward[2]
        x = dx * right[0] + dy * right[1] + dz * right[2]
        y = dx * up[0] + dy * up[1] + dz * up[2]
        c = 0
        if z < near:
            c |= 1
        if z > far:
            c |= 2
        if x < -z * t:
            c |= 4
        if x > z * t:
            c |= 8
        if y < -z * t:
            c |= 16
        if y > z * t:
            c |= 32
        codes[i] = c
        view[i, 0] = x - _RAY_SKEW_X * z  # in the frame of the skewed parity ray
        view[i, 1] = y - _RAY_SKEW_Y * z
        view[i, 2] = z
    m = 0
    crossings = 0
    for f in range(triangles.shape[0]):
        i0, i1, i2 = triangles[f, 0], triangles[f, 1], triangles[f, 2]
        # the parity ray: does the triangle's projection along the ray hold the origin, in front of the eye?
        x0, y0, x1, y1, x2, y2 = view[i0, 0], view[i0, 1], view[i1, 0], view[i1, 1], view[i2, 0], view[i2, 1]
        w2 = x0 * y1 - y0 * x1  # twice the signed areas of (origin, edge): the barycentric weights' numerators
        w0 = x1 * y2 - y1 * x2
        w1 = x2 * y0 - y2 * x0
        if (w0 > 0.0 and w1 > 0.0 and w2 > 0.0) or (w0 < 0.0 and w1 < 0.0 and w2 < 0.0):
            if (w0 * view[i0, 2] + w1 * view[i1, 2] + w2 * view[i2, 2]) * (w0 + w1 + w2) > 0.0:
                crossings += 1
        if codes[i0] & codes[i1] & codes[i2]:
            continue
        ax, ay, az = vertices[i0, 0], vertices[i0, 1], vertices[i0, 2]
        e1x, e1y, e1z = vertices[i1, 0] - ax, vertices[i1, 1] - ay, vertices[i1, 2] - az
        e2x, e2y, e2z = vertices[i2, 0] - ax, vertices[i2, 1] - ay, vertices[i2, 2] - az
        nx = e1y * e2z - e1z * e2y
        ny = e1z * e2x - e1x * e2z
        nz = e1x * e2y - e1y * e2x
        if nx * (eye[0] - ax) + ny * (eye[1] - ay) + nz * (eye[2] - az) <= 0.0:
            continue
        out_tri[m, 0] = i0
        out_tri[m, 1] = i1
        out_tri[m, 2] = i2
        out_face[m] = f
        out_z[m] = min(view[i0, 2], min(view[i1, 2], view[i2, 2]))
        m += 1
    return m, crossings
