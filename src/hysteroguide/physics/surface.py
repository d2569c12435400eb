"""The collision surface the scope can touch: the lumen and the whole outer surface, with its features.

Contact used to be tested against the lumen's *vertices* only, so the rounded tip slipped between them and a
scope that missed the os crossed the stroma at 0 N (issue 18). The surface here is the union of

- the lumen collision mesh (canal and cavity, ~3000 triangles, its vertices bound barycentrically to the
  tetrahedra), and
- the outer boundary of the mechanical mesh (its triangles are faces of tetrahedra, so each vertex is a node:
  the portio face around the external os, which a scope that misses the os meets, and the rest of the outside),

and carries the three feature kinds whose exact closest points make the capsule–triangle distance exact
(vertex, edge interior, face interior; SOFA ``MeshIntTool``, iMSTK ``SurfaceMeshToCapsuleCD``, see
``shared/reference/contact-no-tunnelling.md`` §0.3 and §5a). Feature ids: vertices ``0..V-1``, edges
``V..V+E-1``, faces ``V+E..V+E+F-1``.

Faceting tolerance. A triangulated tube around a cylinder touches it at its vertices while the edges and faces
between them cut the curve by the sagitta: ℓ²/(8r) for an edge of length ℓ, R_c²/(2r) for a face of
circumradius R_c on the tip sphere (§5a.4). Edge and face rows therefore only engage once they are deeper than
that (capped at ``FACET_TOLERANCE_MAX_M``) plus ``FACET_SLACK_M``, so in conforming contact the vertices carry
the load as before, and a wall that opens or stretches under the tip gets edge/face rows after 0.1–0.2 mm, long
before the 2.5 mm a slip-through needs. Without the slack every edge between two touching vertices sat in the
candidate band: 132 edge candidates per step on the scripted passage (10 of them carrying load), 6 ms per step
in the Delassus assembly, against 2.5 edge candidates with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy

FACET_TOLERANCE_MAX_M = 0.1e-3  # cap of the sagitta part: a coarse face may dip at most this far... [E]
FACET_SLACK_M = 0.1e-3  # ...plus this: edges between touching vertices stay out of the solve [E]


@dataclass(frozen=True)
class CollisionSurface:
    vertex_tet: np.ndarray  # (V,) tetrahedron each vertex is bound to
    vertex_weights: np.ndarray  # (V, 4) barycentric weights in it
    triangles: np.ndarray  # (F, 3) vertex indices
    edges: np.ndarray  # (E, 2) unique edges, vertex indices
    edge_tolerance_m: np.ndarray  # (E,)
    face_tolerance_m: np.ndarray  # (F,)
    edge_reach_m: np.ndarray  # (E,) half the rest edge length: any edge point lies this close to a vertex
    face_reach_m: np.ndarray  # (F,) longest rest edge: any face point lies this close to a vertex

    @property
    def n_vertices(self) -> int:
        return len(self.vertex_tet)

    @property
    def n_features(self) -> int:
        return len(self.vertex_tet) + len(self.edges) + len(self.triangles)


def _unique_edges(tris: np.ndarray) -> np.ndarray:
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def _one_hot_binding(tets: np.ndarray, nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A tetrahedron containing each node, and the weights that put the point exactly on that node."""
    owner = np.full(int(tets.max()) + 1, -1, dtype=np.int64)
    slot = np.zeros_like(owner)
    for k in range(4):
        owner[tets[:, k]] = np.arange(len(tets))
        slot[tets[:, k]] = k
    tet = owner[nodes]
    if np.any(tet < 0):
        raise ValueError("an outer-surface node belongs to no tetrahedron")
    w = np.zeros((len(nodes), 4))
    w[np.arange(len(nodes)), slot[nodes]] = 1.0
    return tet, w


def build_collision_surface(anatomy: Anatomy, scope_radius_m: float) -> CollisionSurface:
    """The lumen mesh plus the outer surface of ``anatomy``, with edges and faceting tolerances."""
    col = anatomy.collision
    outer = np.asarray(anatomy.outer_faces, dtype=np.int64).reshape(-1, 3)
    outer_nodes, outer_local = np.unique(outer, return_inverse=True)
    o_tet, o_w = _one_hot_binding(np.asarray(anatomy.tets, dtype=np.int64), outer_nodes)
    n_lumen = len(col.vertices)
    tet = np.concatenate([np.asarray(col.tet_index, dtype=np.int64), o_tet])
    weights = np.concatenate([np.asarray(col.weights, dtype=np.float64).reshape(-1, 4), o_w])
    rest = np.concatenate([np.asarray(col.vertices, dtype=np.float64).reshape(-1, 3), anatomy.nodes[outer_nodes]])
    tris = np.concatenate([np.asarray(col.triangles, dtype=np.int64).reshape(-1, 3),
                           n_lumen + outer_local.reshape(-1, 3)])
    edges = _unique_edges(tris)
    r = float(scope_radius_m)
    ell = np.linalg.norm(rest[edges[:, 0]] - rest[edges[:, 1]], axis=1)
    a, b, c = (rest[tris[:, k]] for k in range(3))
    la, lb, lc = (np.linalg.norm(u, axis=1) for u in (b - c, c - a, a - b))
    area2 = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    circum = la * lb * lc / np.maximum(2.0 * area2, 1e-30)
    return CollisionSurface(
        vertex_tet=np.ascontiguousarray(tet),
        vertex_weights=np.ascontiguousarray(weights),
        triangles=np.ascontiguousarray(tris),
        edges=np.ascontiguousarray(edges),
        edge_tolerance_m=np.minimum(ell**2 / (8 * r), FACET_TOLERANCE_MAX_M) + FACET_SLACK_M,
        face_tolerance_m=np.minimum(circum**2 / (2 * r), FACET_TOLERANCE_MAX_M) + FACET_SLACK_M,
        edge_reach_m=0.5 * ell,
        face_reach_m=np.maximum(np.maximum(la, lb), lc),
    )
