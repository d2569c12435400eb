"""gmsh (OpenCASCADE) construction of the tissue solid and its three meshes.

Solid = (cervical cylinder ∪ corpus ellipsoid) − (lofted canal lumen ∪ cavity ellipsoid). It is meshed three
times, as the paper's SOFA scene had three models: a graded tetrahedral mesh (fine around the canal), a fine
triangulation of the lumen surfaces only (collision), and a finer triangulation of every boundary (visual).
Mesh sizes are found by a short secant search on a global scale so each model hits its target count.
"""

from __future__ import annotations

import contextlib
import math
import os
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
from numba import njit

from .geometry import MM, CanalGeometry

_LOFT_START_MM = -3.0  # the lumen loft starts outside the portio so the cut opens the external os [E]
_LOFT_STATIONS = 18
_gmsh_lock = threading.Lock()


@dataclass(frozen=True)
class RawMeshes:
    nodes: np.ndarray  # (N, 3) m
    tets: np.ndarray  # (M, 4) int, positively oriented
    inner_faces: np.ndarray  # (F, 3) boundary triangles of the tet mesh on the lumen / cavity
    outer_faces: np.ndarray  # (G, 3) boundary triangles on the outside
    collision_vertices: np.ndarray
    collision_triangles: np.ndarray
    visual_vertices: np.ndarray
    visual_triangles: np.ndarray
    visual_is_inner: np.ndarray  # (T,) bool


@contextlib.contextmanager
def _gmsh_session() -> Iterator[object]:
    import gmsh

    with _gmsh_lock:
        gmsh.initialize(interruptible=False)
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.option.setNumber("General.NumThreads", 1)
            gmsh.option.setNumber("Mesh.RandomSeed", 1)
            gmsh.model.add("uterus")
            yield gmsh
        finally:
            gmsh.finalize()


def _build_solid(gmsh: object, geo: CanalGeometry) -> int:
    occ = gmsh.model.occ  # type: ignore[attr-defined]
    L = geo.canal_length_m
    d0 = geo.tangent(np.zeros(1))[0]
    cervix = occ.addCylinder(0.0, 0.0, 0.0, *(d0 * (L + 2 * MM)), geo.cervix_radius_m)

    def ellipsoid(semi: tuple[float, float, float]) -> int:
        tag = occ.addSphere(0.0, 0.0, 0.0, 1.0)
        occ.dilate([(3, tag)], 0.0, 0.0, 0.0, *semi)
        axis = geo.corpus_axis
        heading = math.atan2(axis[2], axis[0])
        occ.rotate([(3, tag)], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -heading)
        occ.translate([(3, tag)], *geo.cavity_centre)
        return tag

    corpus = ellipsoid(geo.corpus_semi_axes_m)
    cavity = ellipsoid(geo.cavity_semi_axes_m)

    s = np.linspace(_LOFT_START_MM * MM, L + 4 * MM, _LOFT_STATIONS)
    pts, tans, radii = geo.point(s), geo.tangent(s), geo.lumen_radius(s)
    loops = []
    for p, t, r in zip(pts, tans, radii, strict=True):
        x_axis = np.array([0.0, 1.0, 0.0]) - t[1] * t  # in the section plane (the canal may bow sideways)
        c = occ.addCircle(*p, float(r), zAxis=list(t), xAxis=list(x_axis / np.linalg.norm(x_axis)))
        loops.append(occ.addCurveLoop([c]))
    lumen = occ.addThruSections(loops, makeSolid=True, makeRuled=False)

    body, _ = occ.fuse([(3, cervix)], [(3, corpus)])
    solid, _ = occ.cut(body, [(3, cavity)] + list(lumen))
    occ.synchronize()
    vols = [tag for dim, tag in solid if dim == 3]
    if len(vols) != 1:
        raise RuntimeError(f"gmsh produced {len(vols)} volumes instead of one uterus")
    return vols[0]


def _inner_surfaces(gmsh: object, geo: CanalGeometry, vol: int) -> set[int]:
    """Surfaces bounding the lumen or cavity, classified from points sampled on them."""
    model = gmsh.model  # type: ignore[attr-defined]
    inner = set()
    for _, tag in model.getBoundary([(3, vol)], oriented=False):
        lo, hi = model.getParametrizationBounds(2, tag)
        uv = np.array([[lo[0] + (hi[0] - lo[0]) * a, lo[1] + (hi[1] - lo[1]) * b]
                       for a in (0.2, 0.4, 0.6, 0.8) for b in (0.2, 0.4, 0.6, 0.8)]).ravel()
        pts = np.asarray(model.getValue(2, tag, uv)).reshape(-1, 3)
        votes = _is_inner_point(geo, pts)
        if votes.mean() > 0.5:
            inner.add(tag)
    return inner


def _is_canal_surface(gmsh: object, geo: CanalGeometry, tag: int) -> bool:
    lo, hi = gmsh.model.getParametrizationBounds(2, tag)  # type: ignore[attr-defined]
    uv = [lo[0] + (hi[0] - lo[0]) * 0.5, lo[1] + (hi[1] - lo[1]) * 0.5]
    pt = np.asarray(gmsh.model.getValue(2, tag, uv)).reshape(1, 3)  # type: ignore[attr-defined]
    return bool(geo.cavity_level(pt)[0] > 1.05)


def _is_inner_point(geo: CanalGeometry, pts: np.ndarray) -> np.ndarray:
    s, dist = geo.project(pts)
    in_canal = (dist <= geo.lumen_radius(s) + 0.6 * MM) & (s <= geo.canal_length_m + 5 * MM)
    return in_canal | (geo.cavity_level(pts) < 1.2)


@njit(cache=True)
def _min_distance(c: np.ndarray, x: float, y: float, z: float) -> float:
    """Distance from (x, y, z) to the nearest row of ``c``: the same sums in the same order as numpy's
    ``sqrt(((c - p) ** 2).sum(1).min())`` (no fastmath), so the mesh sizes and the meshes are unchanged."""
    best = np.inf
    for i in range(c.shape[0]):
        dx, dy, dz = c[i, 0] - x, c[i, 1] - y, c[i, 2] - z
        d2 = dx * dx + dy * dy + dz * dz
        if d2 < best:
            best = d2
    return np.sqrt(best)


def _centreline_distance(geo: CanalGeometry) -> Callable[[float, float, float], float]:
    """The size callbacks' distance to the canal's centreline: gmsh calls it ~80 000 times an anatomy (numpy per
    call took 1.3 of the 7 s of a build; compiled, ~0.05 s)."""
    s, c = geo.centreline_samples(300, extra_m=0.0)
    s_end = geo.canal_length_m + 4 * MM
    c = np.ascontiguousarray(c[s <= s_end], dtype=np.float64)

    def dist(x: float, y: float, z: float) -> float:
        return float(_min_distance(c, x, y, z))

    return dist


def _set_common_options(gmsh: object) -> None:
    opt = gmsh.option  # type: ignore[attr-defined]
    opt.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    opt.setNumber("Mesh.MeshSizeFromPoints", 0)
    opt.setNumber("Mesh.MeshSizeFromCurvature", 0)
    opt.setNumber("Mesh.Algorithm", 6)
    opt.setNumber("Mesh.Algorithm3D", 1)
    opt.setNumber("Mesh.Optimize", 1)
    # No fallback from 2D Delaunay to MeshAdapt: on the loft of some short, strongly bent canals gmsh's switch
    # spun in MeshAdapt's retries for minutes ("elements remain invalid", refine the edges, again; draw 26 of the
    # test split, 13.4 mm at 115°: still in the first collision mesh after 300 s), the bank's 120 s timeout then
    # replacing the draw. Without the switch the same draw meshes in 5 s into a whole surface (one boundary loop,
    # at the external os; consistent orientation). Every surface mesh is checked (_check_surface) instead.
    opt.setNumber("Mesh.AlgorithmSwitchOnFailure", 0)


def _search_scale(run: Callable[[float], int], target: int, power: float, start: float) -> float:
    """Scale factor so that ``run(scale)`` ≈ target, count ∝ scale^-power (secant on logs)."""
    scale = start
    best = (math.inf, scale)
    for _ in range(5):
        n = run(scale)
        err = abs(n - target) / target
        if err < best[0]:
            best = (err, scale)
        if err < 0.04:
            break
        scale *= (n / target) ** (1.0 / power)
    return best[1]


def build_meshes(geo: CanalGeometry) -> RawMeshes:
    """Build the three meshes for ``geo`` (deterministic for the same parameters)."""
    p = geo.params
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    with _gmsh_session() as gmsh:
        vol = _build_solid(gmsh, geo)
        inner = _inner_surfaces(gmsh, geo, vol)
        if not inner:
            raise RuntimeError("could not find the lumen surfaces of the generated solid")
        _set_common_options(gmsh)
        mesh = gmsh.model.mesh
        dist = _centreline_distance(geo)
        r_lumen = float(geo.lumen_radius(np.array([0.0])).max())

        # --- mechanical: graded, ~2.5x finer around the canal than in the corpus -----------------------------
        def tet_size(scale: float) -> Callable[..., float]:
            fine, coarse = 2.6 * MM * scale, 7.0 * MM * scale
            near, far = r_lumen + 3 * MM, r_lumen + 14 * MM

            def size(dim: int, tag: int, x: float, y: float, z: float, lc: float) -> float:
                d = dist(x, y, z)
                u = min(max((d - near) / (far - near), 0.0), 1.0)
                return fine + (coarse - fine) * u

            return size

        def mesh_tets(scale: float) -> int:
            mesh.clear()
            mesh.setSizeCallback(tet_size(scale))
            mesh.generate(3)
            return int(len(mesh.getElementsByType(4)[0]))

        scale = _search_scale(mesh_tets, p.target_tetrahedra, 3.0, (2900 / p.target_tetrahedra) ** (1 / 3))
        mesh_tets(scale)
        node_tags, coords, _ = mesh.getNodes()
        coords = np.asarray(coords).reshape(-1, 3)
        index = np.zeros(int(node_tags.max()) + 1, dtype=np.int64)
        index[node_tags] = np.arange(len(node_tags))
        tets = index[np.asarray(mesh.getElementsByType(4)[1], dtype=np.int64).reshape(-1, 4)]
        inner_faces, outer_faces = [], []
        for _, tag in gmsh.model.getBoundary([(3, vol)], oriented=False):
            tri = mesh.getElementsByType(2, tag)[1]
            tri = index[np.asarray(tri, dtype=np.int64).reshape(-1, 3)]
            (inner_faces if tag in inner else outer_faces).append(tri)
        nodes, tets, inner_f, outer_f = _compact(coords, tets, np.concatenate(inner_faces),
                                                 np.concatenate(outer_faces))

        # --- collision: the lumen surfaces only --------------------------------------------------------------
        area_inner = sum(gmsh.model.occ.getMass(2, t) for t in inner)

        canal = {t for t in inner if _is_canal_surface(gmsh, geo, t)}

        surfaces = [t for _, t in gmsh.model.getBoundary([(3, vol)], oriented=False)]
        curve_surfaces = {c: set(gmsh.model.getAdjacencies(1, c)[0]) for _, c in gmsh.model.getEntities(1)}

        def surface_size(h: float, only_inner: bool) -> Callable[..., float]:
            # collision: the canal, where the scope works, 15 % finer than the cavity; outside coarse
            def of_surface(tag: int) -> float:
                if not only_inner:
                    return h
                return 0.85 * h if tag in canal else (h if tag in inner else 20 * MM)

            by_curve = {c: min((of_surface(t) for t in ss), default=h) for c, ss in curve_surfaces.items()}

            def size(dim: int, tag: int, x: float, y: float, z: float, lc: float) -> float:
                # curves (and their points) take the finest size of the surfaces they bound
                return of_surface(tag) if dim == 2 else by_curve.get(tag, 0.85 * h)

            return size

        # Delaunay for surfaces: its triangle count is monotone in the size (frontal jumps on the loft)
        gmsh.option.setNumber("Mesh.Algorithm", 5)

        def mesh_surface(h: float, only_inner: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            mesh.clear()
            mesh.setSizeCallback(surface_size(h, only_inner))
            mesh.generate(2)
            tags, xyz, _ = mesh.getNodes()
            idx = np.zeros(int(tags.max()) + 1, dtype=np.int64)
            idx[tags] = np.arange(len(tags))
            tris, flags = [], []
            for _, tag in gmsh.model.getBoundary([(3, vol)], oriented=False):
                if only_inner and tag not in inner:
                    continue
                t = idx[np.asarray(mesh.getElementsByType(2, tag)[1], dtype=np.int64).reshape(-1, 3)]
                tris.append(t)
                flags.append(np.full(len(t), tag in inner))
            tri = np.concatenate(tris)
            verts = np.asarray(xyz).reshape(-1, 3)
            used, inv = np.unique(tri, return_inverse=True)
            return verts[used], inv.reshape(-1, 3), np.concatenate(flags)

        def count(only_inner: bool) -> Callable[[float], int]:
            return lambda h: len(mesh_surface(h, only_inner)[1])

        h0 = math.sqrt(4 * area_inner / (math.sqrt(3) * p.target_collision_triangles))
        h_col = _search_scale(count(True), p.target_collision_triangles, 2.0, h0)
        col_v, col_t, _ = mesh_surface(h_col, True)

        area_all = sum(gmsh.model.occ.getMass(2, t) for t in surfaces)
        h1 = math.sqrt(4 * area_all / (math.sqrt(3) * p.target_visual_faces))
        h_vis = _search_scale(count(False), p.target_visual_faces, 2.0, h1)
        vis_v, vis_t, vis_inner = mesh_surface(h_vis, False)

    _check_surface(geo, col_v, col_t, "collision", closed=False)
    _check_surface(geo, vis_v, vis_t, "visual", closed=True)
    col_t = _orient_outward_from_lumen(geo, col_v, col_t)
    return RawMeshes(nodes, tets, inner_f, outer_f, col_v, col_t, vis_v, vis_t, vis_inner)


OS_LOOP_TOLERANCE_M = 0.5e-3  # the collision mesh's open edges lie on the external os plane (measured: 1e-15 mm)


def _check_surface(geo: CanalGeometry, v: np.ndarray, t: np.ndarray, what: str, *, closed: bool) -> None:
    """Raise (the anatomy then fails, and the bank replaces it) unless the surface mesh is whole: no degenerate
    triangle, no edge shared by more than two triangles, and no open edge except, on the open collision surface,
    around the external os (every open edge's ends within ``OS_LOOP_TOLERANCE_M`` of its plane)."""
    area = 0.5 * np.linalg.norm(np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]]), axis=1)
    if not len(t) or area.min() <= 1e-12:
        raise RuntimeError(f"the {what} mesh has a degenerate triangle")
    edges, uses = np.unique(np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1), axis=0,
                            return_counts=True)
    if uses.max() > 2:
        raise RuntimeError(f"the {what} mesh is not a surface: an edge is shared by {uses.max()} triangles")
    open_ends = np.unique(edges[uses == 1])
    if closed and len(open_ends):
        raise RuntimeError(f"the {what} mesh has a hole ({len(open_ends)} vertices on open edges)")
    if len(open_ends):  # the external os: the plane through the canal's start, normal to its tangent there
        s0 = np.zeros(1)
        depth = np.abs((v[open_ends] - geo.point(s0)[0]) @ geo.tangent(s0)[0])
        if float(depth.max()) > OS_LOOP_TOLERANCE_M:
            raise RuntimeError(f"the {what} mesh has a hole {1e3 * float(depth.max()):.1f} mm from the external os")


def signed_volumes(nodes: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Signed volume of each tetrahedron (positive when nodes 1-2-3 turn anticlockwise seen from node 0's side)."""
    x = nodes[tets]
    return np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0]) / 6.0


def _compact(coords: np.ndarray, tets: np.ndarray, inner: np.ndarray, outer: np.ndarray):
    used, inv = np.unique(tets, return_inverse=True)
    remap = np.full(len(coords), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    nodes = coords[used]
    tets = inv.reshape(-1, 4)
    flip = signed_volumes(nodes, tets) < 0
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]
    return nodes, tets, remap[inner], remap[outer]


def _orient_outward_from_lumen(geo: CanalGeometry, v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Orient collision triangles so normals point from the lumen into the tissue."""
    c = v[t].mean(1)
    n = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    s, _ = geo.project(c)
    in_cav = geo.cavity_level(c) < 1.2
    axis_pt = geo.point(s)
    axis_pt[in_cav] = geo.cavity_centre
    outward = np.einsum("ij,ij->i", n, c - axis_pt) > 0
    t = t.copy()
    t[~outward] = t[~outward][:, [0, 2, 1]]
    return t
