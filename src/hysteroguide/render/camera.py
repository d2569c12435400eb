"""`EndoscopeCamera`: the deformed visual surface of an anatomy seen from the scope tip, headless on the CPU.

>>> cam = EndoscopeCamera(anatomy, CameraSpec(resolution_px=128, optics_deg=30.0))   # doctest: +SKIP
>>> frame = cam.render(sim.scope_pose(), nodes=sim.node_positions())                # doctest: +SKIP
>>> frame.rgb.shape, frame.rgb.dtype, frame.depth_m.dtype                           # doctest: +SKIP
((128, 128, 3), dtype('uint8'), dtype('float32'))
>>> cam.close()                                                                      # doctest: +SKIP

One draw per frame: the visual surface's vertices (mapped from the FEM nodes, or given) are written into one
dynamic buffer, and the faces that can be seen (facing the lens, inside the view frustum: culled on the CPU,
:mod:`._cull_kernel`) into another; the per-vertex surface data (rest position for the mucosa's texture, lumen or
outer surface) and the shaders are uploaded once. RGB, metric depth and (optionally) face ids come from one pass
and are flipped to a top-left origin.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..anatomy import Anatomy
from ..physics.types import ScopePose
from ._cull_kernel import map_vertices, visible_faces
from .context import bind_default_framebuffer, check_thread, gl_context
from .optics import CameraSpec, projection_matrix, view_frame
from .shading import COLOUR_RED_OUT, GAMMA, VERTEX_SHADER, fragment_shader, mucosa_tint, shading_uniforms


@dataclass(frozen=True)
class Frame:
    """One endoscope image, row 0 at the top.

    ``rgb``: (H, W, 3) uint8. ``depth_m``: (H, W) float32, distance from the lens along the view axis in metres,
    ``inf`` where nothing is hit before the far plane. ``face_id``: (H, W) int32 index into
    ``anatomy.visual.triangles``, -1 where nothing is hit; ``None`` unless the camera was made with ``face_ids``.
    A lens inside the tissue volume (pushed into the wall) sees the red-out everywhere, at depth 0 (no face).
    """

    rgb: np.ndarray
    depth_m: np.ndarray
    face_id: np.ndarray | None = None


def _lumen_share(anatomy: Anatomy) -> np.ndarray:
    """Per visual vertex, the share of its faces that are lumen faces (1 inside, 0 outside, between at the os)."""
    tri = anatomy.visual.triangles
    n = len(anatomy.visual.vertices)
    total = np.bincount(tri.ravel(), minlength=n)
    lumen = np.bincount(tri[anatomy.visual_is_inner].ravel(), minlength=n)
    return lumen / np.maximum(total, 1)


class EndoscopeCamera:
    """Render ``anatomy.visual`` from a :class:`~hysteroguide.physics.ScopePose` with the optics of ``spec``.

    Uses the process's one GL context (:func:`~hysteroguide.render.context.gl_context`); raises
    :class:`~hysteroguide.render.context.RenderUnavailable` where moderngl or EGL is missing. ``face_ids`` adds
    the per-pixel face index to every frame (``gl_PrimitiveID``: about a fifth more time per frame on llvmpipe). Call
    :meth:`close` (or use it as a context manager) to release its GL objects.
    """

    def __init__(self, anatomy: Anatomy, spec: CameraSpec | None = None, *, face_ids: bool = False) -> None:
        self.anatomy = anatomy
        self.spec = spec or CameraSpec()
        self.surface = anatomy.visual
        self.face_ids = bool(face_ids)
        self._closed = True
        self._ctx = ctx = gl_context()
        self._vertex_nodes = np.ascontiguousarray(anatomy.tets[self.surface.tet_index], dtype=np.int64)
        self._weights = np.ascontiguousarray(self.surface.weights, dtype=float)
        self._n_nodes = len(anatomy.nodes)
        self._rest = np.ascontiguousarray(self.surface.vertices, dtype=float)
        self._triangles = np.ascontiguousarray(self.surface.triangles, dtype=np.int64)
        self._codes = np.empty(len(self._rest), dtype=np.uint8)
        self._view = np.empty((len(self._rest), 3), dtype=float)
        self._visible = np.empty((len(self._triangles), 3), dtype=np.uint32)
        self._visible_face = np.empty(len(self._triangles), dtype=np.int32)
        self._visible_z = np.empty(len(self._triangles), dtype=float)
        self._tan_half = float(np.tan(np.radians(0.5 * self.spec.fov_deg)))
        self._objects: list = []
        try:
            self._build(ctx)
        except BaseException:
            bind_default_framebuffer()
            for obj in reversed(self._objects):
                obj.release()
            raise
        self._closed = False

    def _build(self, ctx) -> None:
        keep = self._objects.append
        size = (self.spec.resolution_px, self.spec.resolution_px)
        self._prog = ctx.program(vertex_shader=VERTEX_SHADER, fragment_shader=fragment_shader(self.face_ids))
        keep(self._prog)
        for name, value in shading_uniforms().items():
            if name in self._prog:  # (a uniform the compiler found unused is not there)
                self._prog[name].value = value
        self._prog["u_proj"].write(projection_matrix(self.spec).T.astype("f4").tobytes())
        self._vbo = ctx.buffer(reserve=len(self._rest) * 12, dynamic=True)
        keep(self._vbo)
        surface = np.column_stack([mucosa_tint(len(self._rest)), _lumen_share(self.anatomy)]).astype("f4")
        static = ctx.buffer(surface.tobytes())
        keep(static)
        self._ibo = ctx.buffer(reserve=self._visible.nbytes, dynamic=True)
        keep(self._ibo)
        self._vao = ctx.vertex_array(self._prog, [(self._vbo, "3f", "in_pos"), (static, "2f", "in_surface")],
                                     index_buffer=self._ibo, index_element_size=4)
        keep(self._vao)
        colour = ctx.texture(size, 4, dtype="f1")
        depth_id = ctx.texture(size, 2, dtype="f4")
        zbuffer = ctx.depth_renderbuffer(size)
        self._objects += [colour, depth_id, zbuffer]
        self._fbo = ctx.framebuffer(color_attachments=[colour, depth_id], depth_attachment=zbuffer)
        keep(self._fbo)

    # --- rendering ----------------------------------------------------------------------------------------
    def vertices_of(self, nodes: np.ndarray) -> np.ndarray:
        """The visual vertices (n, 3) on FEM node positions ``nodes`` (N, 3): the barycentric mapping."""
        nodes = np.ascontiguousarray(nodes, dtype=float)
        if nodes.shape != (self._n_nodes, 3):
            raise ValueError(f"nodes must have shape ({self._n_nodes}, 3), got {nodes.shape}")
        out = np.empty_like(self._rest)
        map_vertices(nodes, self._vertex_nodes, self._weights, out)
        return out

    def render(self, pose: ScopePose, *, nodes: np.ndarray | None = None, vertices: np.ndarray | None = None
               ) -> Frame:
        """The view from ``pose``: of the surface mapped from FEM ``nodes`` (N, 3), or of the visual
        ``vertices`` (n, 3) themselves, or of the rest surface when neither is given (metres, world frame)."""
        if self._closed:
            raise RuntimeError("EndoscopeCamera is closed")
        check_thread()
        if nodes is not None and vertices is not None:
            raise ValueError("give nodes or vertices, not both")
        if nodes is not None:
            vertices = self.vertices_of(nodes)
        data = self._rest if vertices is None else np.ascontiguousarray(vertices, dtype=float)
        if data.shape != self._rest.shape:
            raise ValueError(f"vertices must have shape {self._rest.shape}, got {data.shape}")
        culled = self._cull(pose, data)
        if culled is None:
            return self._inside_tissue()
        view, m, faces = culled
        self._draw(data, view, m)
        return self._read(faces)

    # the three stages of a frame (benchmarks/render.py --stages times them one by one)
    def _cull(self, pose: ScopePose, data: np.ndarray):
        """(view, number of faces drawn, their face indices near first), or None for a lens inside the tissue."""
        view = view_frame(pose, self.spec.optics_deg)
        m, crossings = visible_faces(data, self._triangles, view.eye, view.right, view.up, view.forward,
                                     self._tan_half, self.spec.near_m, self.spec.far_m, self._codes, self._view,
                                     self._visible, self._visible_face, self._visible_z)
        if crossings % 2:
            return None
        # front to back, so that the depth test spares shading the hidden fragments (a fifth of a frame)
        self._near_first = np.argsort(self._visible_z[:m])
        return view, m, self._visible_face[:m][self._near_first]

    def _draw(self, data: np.ndarray, view, m: int) -> None:
        """Upload the vertices and the culled faces, and draw them into the framebuffer."""
        self._vbo.write(data.astype("f4"))
        self._ibo.write(self._visible[:m][self._near_first])
        self._prog["u_view"].write(view.view_matrix().T.astype("f4").tobytes())
        ctx = self._ctx
        self._fbo.use()
        ctx.enable_only(ctx.DEPTH_TEST | ctx.CULL_FACE)  # the surface's normals point out of the tissue (CCW)
        self._fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        if m:
            self._vao.render(vertices=3 * m)

    def _read(self, faces: np.ndarray) -> Frame:
        """Read RGB, depth and (optionally) face ids back, flipped to a top-left origin."""
        n = self.spec.resolution_px
        rgb = np.frombuffer(self._fbo.read(components=3, attachment=0), dtype=np.uint8).reshape(n, n, 3)[::-1]
        raw = np.frombuffer(self._fbo.read(components=2, attachment=1, dtype="f4"), dtype=np.float32)
        raw = raw.reshape(n, n, 2)[::-1]
        hit = raw[:, :, 1] > 0.5
        depth = raw[:, :, 0].copy()
        depth[~hit] = np.inf
        face = None
        if self.face_ids:
            face = np.full((n, n), -1, dtype=np.int32)
            face[hit] = faces[raw[:, :, 1][hit].astype(np.int64) - 1]
        return Frame(np.ascontiguousarray(rgb), depth, face)

    def _inside_tissue(self) -> Frame:
        """The frame of a lens inside the tissue volume (pressed into the wall): the red-out, depth 0."""
        n = self.spec.resolution_px
        rgb = np.empty((n, n, 3), dtype=np.uint8)
        rgb[:] = np.round(255.0 * np.asarray(COLOUR_RED_OUT) ** (1.0 / GAMMA)).astype(np.uint8)
        depth = np.zeros((n, n), dtype=np.float32)
        return Frame(rgb, depth, np.full((n, n), -1, dtype=np.int32) if self.face_ids else None)

    # --- lifetime -----------------------------------------------------------------------------------------
    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        """Release this camera's GL objects (framebuffer, vertex array, buffers, textures, program); idempotent."""
        if self._closed:
            return
        self._closed = True
        try:
            check_thread()
        except RuntimeError:  # another thread may not touch the context: they stay until it is released
            self._objects.clear()
            return
        bind_default_framebuffer()
        for obj in reversed(self._objects):
            obj.release()
        self._objects.clear()

    def __del__(self) -> None:
        if not getattr(self, "_closed", True):
            self.close()

    def __enter__(self) -> EndoscopeCamera:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
