"""The endoscope camera (render/) and what the env makes of it: render_mode="endoscope", the user observation.

Real renders on llvmpipe (moderngl on EGL) of the small anatomy; they skip only where EGL is unavailable.
"""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import threading

import numpy as np
import pytest

import hysteroguide  # noqa: F401  (registers the envs)
from hysteroguide.physics import ScopePose
from hysteroguide.render import CameraSpec, EndoscopeCamera, RenderUnavailable, context, view_frame
from hysteroguide.render import camera as camera_module
from hysteroguide.render.optics import projection_matrix

PX = 64


@pytest.fixture(scope="session")
def ctx():
    try:
        c = context.gl_context()
    except RenderUnavailable as exc:
        pytest.skip(f"EGL is unavailable here: {exc}")
    assert c.error == "GL_NO_ERROR"
    yield c
    assert c.error == "GL_NO_ERROR"


@pytest.fixture(scope="session")
def camera(ctx, small_anatomy):
    """A 0° camera with face ids on the small anatomy, shared by the tests; GL errors checked around it."""
    cam = EndoscopeCamera(small_anatomy, CameraSpec(resolution_px=PX, optics_deg=0.0), face_ids=True)
    assert ctx.error == "GL_NO_ERROR"
    yield cam
    cam.close()
    assert ctx.error == "GL_NO_ERROR"


@pytest.fixture()
def gl_clean(ctx):
    assert ctx.error == "GL_NO_ERROR"
    yield
    assert ctx.error == "GL_NO_ERROR"


def _canal_pose(anatomy, s_m: float) -> ScopePose:
    geo = anatomy.geometry
    return ScopePose.make(geo.point(np.array([s_m]))[0], geo.tangent(np.array([s_m]))[0])


def _facing(anatomy, face: int, distance_m: float) -> tuple[ScopePose, np.ndarray]:
    """A lens ``distance_m`` off the centroid of visual face ``face`` along its normal, looking at it."""
    v = anatomy.visual.vertices[anatomy.visual.triangles[face]]
    n = np.cross(v[1] - v[0], v[2] - v[0])
    n /= np.linalg.norm(n)
    c = v.mean(0)
    return ScopePose.make(c + distance_m * n, -n), c


def _big_lumen_face(anatomy, s_range=(0.006, 0.02)) -> int:
    """The largest lumen face in the middle of the canal (so that a 64-px view of it is all one face)."""
    tri = anatomy.visual.triangles
    v = anatomy.visual.vertices
    area = 0.5 * np.linalg.norm(np.cross(v[tri[:, 1]] - v[tri[:, 0]], v[tri[:, 2]] - v[tri[:, 0]]), axis=1)
    s, _ = anatomy.geometry.project(v[tri].mean(1))
    ok = anatomy.visual_is_inner & (s > s_range[0]) & (s < s_range[1])
    return int(np.flatnonzero(ok)[np.argmax(area[ok])])


# --- the camera -------------------------------------------------------------------------------------------
def test_frame_shapes_dtypes_and_gl_errors(camera, small_anatomy, gl_clean):
    f = camera.render(_canal_pose(small_anatomy, 0.01))
    assert f.rgb.shape == (PX, PX, 3) and f.rgb.dtype == np.uint8 and f.rgb.flags.c_contiguous
    assert f.depth_m.shape == (PX, PX) and f.depth_m.dtype == np.float32
    assert f.face_id.shape == (PX, PX) and f.face_id.dtype == np.int32
    assert f.rgb.std() > 5 and np.isfinite(f.depth_m).all() and (f.face_id >= 0).all()


def test_rendering_is_deterministic_for_a_state(camera, ctx, small_anatomy, gl_clean):
    nodes = small_anatomy.nodes + 2e-4 * np.random.default_rng(1).normal(size=small_anatomy.nodes.shape)
    pose = _canal_pose(small_anatomy, 0.012)
    a, b = camera.render(pose, nodes=nodes), camera.render(pose, nodes=nodes)
    with EndoscopeCamera(small_anatomy, camera.spec, face_ids=True) as other:
        c = other.render(pose, nodes=nodes)
    for x, y in ((a, b), (a, c)):
        np.testing.assert_array_equal(x.rgb, y.rgb)
        np.testing.assert_array_equal(x.depth_m, y.depth_m)
        np.testing.assert_array_equal(x.face_id, y.face_id)
    assert not np.array_equal(a.rgb, camera.render(pose).rgb)  # the nodes matter


def test_the_node_mapping_is_the_anatomy_s_barycentric_mapping(camera, small_anatomy):
    from hysteroguide.anatomy.sections import deformed_surface

    nodes = small_anatomy.nodes + 1e-3 * np.random.default_rng(2).normal(size=small_anatomy.nodes.shape)
    np.testing.assert_allclose(camera.vertices_of(nodes), deformed_surface(small_anatomy, small_anatomy.visual, nodes),
                               rtol=0, atol=1e-15)


@pytest.mark.parametrize("s_mm", [8.0, 12.0])
def test_inside_the_lumen_the_canal_ahead_is_dark_and_deepest_near_the_centre(camera, small_anatomy, s_mm):
    f = camera.render(_canal_pose(small_anatomy, s_mm * 1e-3))
    lum = f.rgb.astype(float).mean(2)
    q = PX // 4
    centre = lum[q:-q, q:-q].mean()
    border = np.concatenate([lum[:q // 2].ravel(), lum[-q // 2:].ravel(), lum[:, :q // 2].ravel(),
                             lum[:, -q // 2:].ravel()]).mean()
    assert centre < 0.5 * border, (centre, border)  # the dark lumen ahead, the wall lit near the tip
    r, c = np.unravel_index(np.argmax(f.depth_m), f.depth_m.shape)
    assert np.hypot(r - (PX - 1) / 2, c - (PX - 1) / 2) < PX / 4, (r, c)
    assert f.depth_m.max() > 5 * np.median(f.depth_m[:q // 2])  # far ahead vs the wall beside the lens


def test_metric_depth_of_a_face_at_a_known_distance(camera, small_anatomy):
    face = _big_lumen_face(small_anatomy)
    for d in (0.4e-3, 1.0e-3):
        pose, _ = _facing(small_anatomy, face, d)
        f = camera.render(pose)
        centre = (slice(PX // 2 - 1, PX // 2 + 1),) * 2
        assert (f.face_id[centre] == face).all()
        # depth is along the view axis: a plane facing the lens is at d in every pixel it covers
        np.testing.assert_allclose(f.depth_m[f.face_id == face], d, rtol=1e-4)


def test_projection_of_a_known_point_and_the_top_left_origin(camera, small_anatomy):
    pose = _canal_pose(small_anatomy, 0.01)
    f = camera.render(pose)
    view = view_frame(pose, 0.0)
    tri = small_anatomy.visual.triangles
    cents = small_anatomy.visual.vertices[tri].mean(1)
    hits = 0
    for face in np.unique(f.face_id[f.face_id >= 0])[::7]:
        row, col, z = view.pixel_of(cents[face], camera.spec)
        r, c = int(np.floor(row)), int(np.floor(col))
        if 0 <= r < PX and 0 <= c < PX and f.face_id[r, c] == face:
            hits += 1
            np.testing.assert_allclose(f.depth_m[r, c], z, rtol=0.05)
    assert hits >= 5
    # row 0 is the top: the image's up is anterior; faces above the view axis lie in the upper half
    up = (cents - view.eye) @ view.up
    seen = f.face_id >= 0
    rows = np.broadcast_to(np.arange(PX)[:, None], f.face_id.shape)[seen]
    assert rows[up[f.face_id[seen]] > 1e-3].mean() < PX / 2 < rows[up[f.face_id[seen]] < -1e-3].mean()


def test_fore_oblique_optics_look_30_degrees_towards_anterior(small_anatomy):
    pose = _canal_pose(small_anatomy, 0.01)
    spec = CameraSpec(resolution_px=128, optics_deg=30.0)
    view = view_frame(pose, 30.0)
    assert np.degrees(np.arccos(view.forward @ pose.axis)) == pytest.approx(30.0)
    row, col, _ = view.pixel_of(pose.tip_position + pose.axis, spec)  # the shaft's direction: below the centre
    assert row - 64 == pytest.approx(spec.focal_px * np.tan(np.radians(30.0))) and col == pytest.approx(64)
    ndc = projection_matrix(spec) @ np.array([0.0, 0.0, -0.05, 1.0])
    assert ndc[3] == pytest.approx(0.05)  # w is the metric depth along the view axis


def test_pressed_against_the_wall_depth_collapses(camera, small_anatomy):
    face = _big_lumen_face(small_anatomy)
    free = camera.render(_canal_pose(small_anatomy, 0.012))
    pose, _ = _facing(small_anatomy, face, 0.15e-3)
    pressed = camera.render(pose)
    assert np.median(free.depth_m) > 2e-3 and np.median(pressed.depth_m) < 0.3e-3
    r, g, b = pressed.rgb[PX // 2, PX // 2].astype(int)
    assert r > 2 * g and r > 2 * b  # the red-out of mucosa against the lens
    inside, _ = _facing(small_anatomy, face, -0.3e-3)  # pushed into the wall: the lens is in the tissue
    f = camera.render(inside)
    assert (f.depth_m == 0).all() and (f.face_id == -1).all() and len(np.unique(f.rgb.reshape(-1, 3), axis=0)) == 1


def test_the_fem_pushed_into_the_ectocervix_collapses_the_depth(ctx, default_anatomy):
    """A real press: the FEM scope driven 10 mm into the ectocervix beside the os (default anatomy)."""
    from hysteroguide.physics.fem_sim import FemTissueSim

    sim = FemTissueSim(default_anatomy)
    tip0, axis = np.array([-8e-3, 7e-3, 0.0]), np.array([1.0, 0.0, 0.0])
    sim.reset(ScopePose.make(tip0, axis))
    with EndoscopeCamera(default_anatomy, CameraSpec(resolution_px=PX, optics_deg=0.0)) as cam:
        before = cam.render(sim.scope_pose(), nodes=sim.node_positions())
        for k in range(1, 301):
            sim.step(ScopePose.make(tip0 + np.array([k * 1e-2 / 150, 0.0, 0.0]), axis))
        after = cam.render(sim.scope_pose(), nodes=sim.node_positions())
    c = (slice(PX // 2 - 4, PX // 2 + 4),) * 2
    assert before.depth_m[c].min() > 5e-3
    assert after.depth_m[c].max() < 1e-3


def test_cpu_culling_draws_the_same_image_as_drawing_every_face(small_anatomy, ctx, monkeypatch):
    poses = [_canal_pose(small_anatomy, s) for s in (0.0, 0.01, 0.025, 0.034)]
    poses.append(ScopePose.make(np.array([-6e-3, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])))
    with EndoscopeCamera(small_anatomy, CameraSpec(resolution_px=PX, optics_deg=30.0)) as cam:
        culled = [cam.render(p) for p in poses]
        kernel = camera_module.visible_faces

        def every_face(vertices, triangles, *args):
            m, crossings = kernel(vertices, triangles, *args)  # (for the inside test)
            out_tri, out_face, out_z = args[-3:]
            out_tri[:] = triangles
            out_face[:] = np.arange(len(triangles))
            out_z[:] = 0.0
            return len(triangles), crossings

        monkeypatch.setattr(camera_module, "visible_faces", every_face)
        full = [cam.render(p) for p in poses]
    for a, b in zip(culled, full, strict=True):
        assert (a.rgb != b.rgb).any(axis=2).mean() < 2e-3
        assert np.isclose(a.depth_m, b.depth_m, rtol=1e-5).mean() > 0.998


def test_closed_camera_and_other_threads_are_refused(small_anatomy, ctx):
    cam = EndoscopeCamera(small_anatomy, CameraSpec(resolution_px=PX))
    errors = []
    t = threading.Thread(target=lambda: errors.append(pytest.raises(RuntimeError, cam.render,
                                                                    _canal_pose(small_anatomy, 0.01))))
    t.start()
    t.join()
    assert "thread" in str(errors[0].value)
    cam.close()
    cam.close()  # idempotent
    with pytest.raises(RuntimeError, match="closed"):
        cam.render(_canal_pose(small_anatomy, 0.01))
    assert ctx.error == "GL_NO_ERROR"


def test_bad_camera_specs_are_refused():
    for kw in ({"resolution_px": 32}, {"resolution_px": 512}, {"fov_deg": 5.0}, {"optics_deg": 90.0},
               {"resolution_px": 100.0}):
        with pytest.raises(ValueError, match="CameraSpec"):
            CameraSpec(**kw)


# --- missing moderngl / EGL -------------------------------------------------------------------------------
def test_missing_moderngl_is_one_line_naming_the_packages_and_the_extra(monkeypatch, small_anatomy):
    monkeypatch.setattr(context, "_ctx", None)
    monkeypatch.setitem(sys.modules, "moderngl", None)  # import moderngl -> ImportError
    with pytest.raises(RenderUnavailable) as err:
        EndoscopeCamera(small_anatomy)
    msg = str(err.value)
    assert "\n" not in msg and "moderngl is not installed" in msg
    assert "libegl1 libegl-mesa0 libgl1-mesa-dri" in msg and "hysteroguide[render]" in msg


def test_an_egl_failure_is_one_line_too(monkeypatch):
    moderngl = pytest.importorskip("moderngl", reason="moderngl is not installed (the render extra)")

    def fail(**kwargs):
        raise Exception("eglInitialize failed (0x3001)\nmore detail")

    monkeypatch.setattr(context, "_ctx", None)
    monkeypatch.setattr(moderngl, "create_standalone_context", fail)
    with pytest.raises(RenderUnavailable) as err:
        context.gl_context()
    msg = str(err.value)
    assert "\n" not in msg and "eglInitialize failed" in msg and "libegl-mesa0" in msg


def test_without_moderngl_the_package_imports_and_the_paper_env_works(small_params, tmp_path):
    code = """
import sys
sys.modules["moderngl"] = None
import numpy as np
import hysteroguide, hysteroguide.render, hysteroguide.cli
from hysteroguide.anatomy import AnatomyParams
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.render import RenderUnavailable
params = AnatomyParams(**{dataclasses_fields!r})
env = CervicalPassageEnv(params)
obs, _ = env.reset(seed=0)
for _ in range(3):
    obs, *_ = env.step(np.zeros(5))
assert obs.shape == (12,)
try:
    CervicalPassageEnv(params, observation_mode="user").reset(seed=0)
except RenderUnavailable as exc:
    print("USER:", exc)
"""
    fields = {f.name: getattr(small_params, f.name) for f in dataclasses.fields(small_params)}
    res = subprocess.run([sys.executable, "-c", code.replace("{dataclasses_fields!r}", repr(fields))],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "USER: the endoscope camera needs moderngl" in res.stdout and "libgl1-mesa-dri" in res.stdout

