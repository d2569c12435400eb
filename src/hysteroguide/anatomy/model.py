"""`Anatomy`: the three meshes, their barycentric bindings, tissue regions, anchoring, centreline, checkpoints.

``build_anatomy(params)`` meshes with gmsh (a few seconds) and caches the result on disk keyed by the
parameters, so environments and tests reuse it.
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from .._io import cache_dir, savez
from .geometry import MM, CanalGeometry
from .meshing import build_meshes
from .params import AnatomyParams

_CACHE_VERSION = "4"  # bump when meshing changes (4: no MeshAdapt fallback, surfaces checked; the default unchanged)
_ANCHOR_FROM_FRACTION = 0.35  # the supravaginal cervix (held by the ligaments) starts here [E]


@dataclass(frozen=True)
class SurfaceMesh:
    vertices: np.ndarray  # (n, 3) m, rest positions
    triangles: np.ndarray  # (m, 3) int
    tet_index: np.ndarray  # (n,) containing (or nearest) tetrahedron of each vertex
    weights: np.ndarray  # (n, 4) barycentric coordinates in that tetrahedron (sum to 1)


@dataclass(frozen=True)
class Anatomy:
    """Everything physics needs to know about one patient, in SI units."""

    params: AnatomyParams
    geometry: CanalGeometry
    nodes: np.ndarray  # (N, 3) rest positions of the mechanical mesh, m
    tets: np.ndarray  # (M, 4)
    young_modulus_pa: np.ndarray  # (M,) per tetrahedron (tissue regions)
    anchored: np.ndarray  # (N,) bool: Dirichlet nodes
    support_stiffness_n_m: np.ndarray  # (N,) zero-length springs to the rest position (surrounding organs)
    inner_faces: np.ndarray  # boundary triangles of the tet mesh on the lumen/cavity
    outer_faces: np.ndarray
    collision: SurfaceMesh  # lumen surface
    visual: SurfaceMesh
    visual_is_inner: np.ndarray
    checkpoints: np.ndarray  # (K, 3) m; the last lies inside the cavity
    checkpoint_arclength_m: np.ndarray  # (K,)

    @property
    def n_tetrahedra(self) -> int:
        return len(self.tets)

    @property
    def n_collision_triangles(self) -> int:
        return len(self.collision.triangles)

    @property
    def n_visual_faces(self) -> int:
        return len(self.visual.triangles)

    @property
    def external_os(self) -> np.ndarray:
        return np.zeros(3)

    def centreline(self, n: int = 200) -> tuple[np.ndarray, np.ndarray]:
        """(arc length, points) from the external os to the last checkpoint."""
        return self.geometry.centreline_samples(n)

    def in_cavity(self, point: np.ndarray) -> bool:
        """Inside the cavity ellipsoid and past the internal os."""
        p = np.asarray(point, dtype=float).reshape(1, 3)
        s, _ = self.geometry.project(p)
        return bool(self.geometry.cavity_level(p)[0] < 1.0 and s[0] > self.geometry.canal_length_m)

    def summary(self) -> dict[str, float | int]:
        return {
            "n_nodes": int(len(self.nodes)),
            "n_tetrahedra": self.n_tetrahedra,
            "n_collision_triangles": self.n_collision_triangles,
            "n_visual_faces": self.n_visual_faces,
            "n_anchored_nodes": int(self.anchored.sum()),
            "canal_length_mm": self.params.canal_length_mm,
            "n_checkpoints": int(len(self.checkpoints)),
        }


def barycentric_binding(nodes: np.ndarray, tets: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Containing tetrahedron and barycentric weights of each point (nearest tet, extrapolated, if outside).

    Surface vertices of a finer curved surface lie slightly outside the coarse tetrahedra (chords cut the
    curve), so, as SOFA's BarycentricMapping does, the best tet among the nearest ones is used with weights
    allowed slightly outside [0, 1].
    """
    x = nodes[tets]
    centroids = x.mean(1)
    tree = cKDTree(centroids)
    k = min(12, len(tets))
    _, cand = tree.query(points, k=k)
    cand = np.atleast_2d(cand)
    T = np.transpose(x[:, 1:] - x[:, :1], (0, 2, 1))  # (M, 3, 3) columns = edges
    Tinv = np.linalg.inv(T)
    best_t = np.empty(len(points), dtype=np.int64)
    best_w = np.empty((len(points), 4))
    for i, p in enumerate(points):
        c = cand[i]
        lam = np.einsum("kij,kj->ki", Tinv[c], p - x[c, 0])
        w = np.concatenate([1 - lam.sum(1, keepdims=True), lam], 1)
        j = int(np.argmax(w.min(1)))
        best_t[i], best_w[i] = c[j], w[j]
    return best_t, best_w


def _tissue_young(geo: CanalGeometry, nodes: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Per-tet Young's modulus: external os -> internal os gradient in the cervix, myometrium beyond."""
    p = geo.params
    cen = nodes[tets].mean(1)
    s, _ = geo.project(cen)
    L = geo.canal_length_m
    e_ext, e_int, e_myo = (1e3 * v for v in (p.external_os_young_kpa, p.internal_os_young_kpa,
                                             p.myometrium_young_kpa))
    cervix = e_ext + (e_int - e_ext) * np.clip(s / L, 0.0, 1.0)
    blend = np.clip((s - L) / (6 * MM), 0.0, 1.0)  # 6 mm transition through the lower segment [E]
    return cervix * (1 - blend) + e_myo * blend


def _anchoring(geo: CanalGeometry, nodes: np.ndarray, outer_faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Elastic anchoring of the outer surface: zero-length springs, stiffness per unit area times nodal area.

    The supravaginal cervix is held by the parametrium and the cardinal/uterosacral ligaments, the corpus more
    loosely by the surrounding organs; the vaginal portio (the first 35 % of the canal) hangs free in the
    vault. Ligaments are compliant, so springs rather than a rigid (Dirichlet) clamp: a clamped cervix had to
    be straightened by bending its own wall and gave ~3.7 N at the default flexion, springs 1.7 N. No node is
    clamped by default; ``anchored`` stays for imported meshes.
    """
    p = geo.params
    d0 = geo.tangent(np.zeros(1))[0]
    axial = nodes @ d0
    tri = nodes[outer_faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    nodal_area = np.zeros(len(nodes))
    np.add.at(nodal_area, outer_faces.ravel(), np.repeat(area / 3, 3))
    kpa_per_mm = 1e3 / MM  # -> N/m^3
    portio = axial < _ANCHOR_FROM_FRACTION * geo.canal_length_m
    in_corpus = (geo.cavity_level(nodes) > 1.0) & (axial > geo.canal_length_m + 2 * MM)
    k_area = np.where(in_corpus, p.corpus_support_kpa_per_mm, p.cervix_support_kpa_per_mm) * kpa_per_mm
    support = np.where(portio, 0.0, k_area * nodal_area)
    return np.zeros(len(nodes), dtype=bool), support


def _cache_key(params: AnatomyParams) -> str:
    blob = json.dumps({"v": _CACHE_VERSION, "p": params.geometry_dict()}, sort_keys=True).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


_CACHED = ("nodes", "tets", "inner_faces", "outer_faces", "col_v", "col_t", "vis_v", "vis_t", "vis_inner", "col_tet",
           "col_w", "vis_tet", "vis_w")


def _cached_meshes_ok(a: dict[str, np.ndarray]) -> bool:
    """Every array of a cached mesh there, with the shapes and index ranges the meshes need."""
    if any(k not in a for k in _CACHED):
        return False
    n, m = len(a["nodes"]), len(a["tets"])
    shapes = (a["nodes"].shape == (n, 3) and a["tets"].shape == (m, 4) and m > 0 and n > 0
              and a["col_v"].ndim == 2 and a["vis_v"].ndim == 2 and a["col_t"].ndim == 2 and a["vis_t"].ndim == 2
              and a["col_tet"].shape == (len(a["col_v"]),) and a["vis_tet"].shape == (len(a["vis_v"]),)
              and a["col_w"].shape == (len(a["col_v"]), 4) and a["vis_w"].shape == (len(a["vis_v"]), 4)
              and a["vis_inner"].shape == (len(a["vis_t"]),))
    if not shapes:
        return False
    in_range = (a["tets"].min() >= 0 and a["tets"].max() < n and a["col_tet"].max(initial=0) < m
                and a["vis_tet"].max(initial=0) < m and a["col_t"].max(initial=0) < len(a["col_v"])
                and a["vis_t"].max(initial=0) < len(a["vis_v"]))
    return bool(in_range and np.isfinite(a["nodes"]).all())


def build_anatomy(params: AnatomyParams | None = None, *, use_cache: bool = True) -> Anatomy:
    """Mesh the anatomy for ``params`` (default: the sourced defaults)."""
    params = params or AnatomyParams()
    geo = CanalGeometry.from_params(params)
    path = cache_dir() / f"anatomy-{_cache_key(params)}.npz"
    arrays: dict[str, np.ndarray] | None = None
    if use_cache and path.exists():
        try:
            with np.load(path) as data:
                arrays = {k: data[k] for k in data.files}
        except (OSError, ValueError, EOFError, zipfile.BadZipFile):
            arrays = None  # a corrupt cache entry is rebuilt
        if arrays is not None and not _cached_meshes_ok(arrays):
            arrays = None  # an incomplete or inconsistent one too: never used
    if arrays is None:
        raw = build_meshes(geo)
        arrays = {
            "nodes": raw.nodes, "tets": raw.tets, "inner_faces": raw.inner_faces, "outer_faces": raw.outer_faces,
            "col_v": raw.collision_vertices, "col_t": raw.collision_triangles,
            "vis_v": raw.visual_vertices, "vis_t": raw.visual_triangles, "vis_inner": raw.visual_is_inner,
        }
        arrays["col_tet"], arrays["col_w"] = barycentric_binding(raw.nodes, raw.tets, raw.collision_vertices)
        arrays["vis_tet"], arrays["vis_w"] = barycentric_binding(raw.nodes, raw.tets, raw.visual_vertices)
        if use_cache:
            savez(path, **arrays)
    nodes, tets = arrays["nodes"], arrays["tets"]
    anchored, support = _anchoring(geo, nodes, arrays["outer_faces"])
    s_cp = geo.checkpoint_arclengths()
    return Anatomy(
        params=params,
        geometry=geo,
        nodes=nodes,
        tets=tets,
        young_modulus_pa=_tissue_young(geo, nodes, tets),
        anchored=anchored,
        support_stiffness_n_m=support,
        inner_faces=arrays["inner_faces"],
        outer_faces=arrays["outer_faces"],
        collision=SurfaceMesh(arrays["col_v"], arrays["col_t"], arrays["col_tet"], arrays["col_w"]),
        visual=SurfaceMesh(arrays["vis_v"], arrays["vis_t"], arrays["vis_tet"], arrays["vis_w"]),
        visual_is_inner=arrays["vis_inner"].astype(bool),
        checkpoints=geo.point(s_cp),
        checkpoint_arclength_m=s_cp,
    )
