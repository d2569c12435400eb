"""Endoscope camera benchmark: frames/s at 64², 128² and 256² with the per-frame mesh update, on one core.

    python benchmarks/render.py [--json FILE] [--frames 300] [--small] [--strip FILE.png] [--stages]

The states are recorded once from a scripted passage (CentrelinePolicy on the default anatomy: the FEM node
positions and the scope pose of every control step until the passage ends, cycled when --frames asks for more).
Each timed frame then does what the env does per step: maps the nodes to the visual surface (the barycentric
binding), culls the faces, uploads the vertices and faces, draws, and reads back RGB and metric depth (and the
face ids, in the second column). llvmpipe rasterises in the calling thread (LP_NUM_THREADS=0, the camera's
default), so the process uses one core. Frames/s are given by wall clock and by the process's CPU time (the two
differ when the machine is shared with other work). ``--strip`` also draws a strip of frames along the passage
(30° and 0° optics, 256 px) into a PNG (docs/endoscope-strip.png). ``--stages`` also times a frame's stages
one by one at 128² (the node mapping, the culling and sorting, the upload and draw waited for with ``finish``,
the read-back): where the time goes.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("LP_NUM_THREADS", "0")

import numpy as np  # noqa: E402

from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.envs.cervical_passage import CervicalPassageEnv  # noqa: E402
from hysteroguide.envs.scripted import CentrelinePolicy  # noqa: E402
from hysteroguide.render import CameraSpec, EndoscopeCamera, RenderUnavailable  # noqa: E402
from hysteroguide.render.context import renderer  # noqa: E402

RESOLUTIONS = (64, 128, 256)
GOAL_FPS_128 = 200.0  # issue 15: rendering is not the env's bottleneck


def record_passage(params: AnatomyParams) -> tuple[CervicalPassageEnv, list, list]:
    """(env, [(nodes, pose)], [(time s, |F| N)]) of every control step of a scripted passage."""
    env = CervicalPassageEnv(params)
    obs, _ = env.reset(seed=0)
    policy = CentrelinePolicy(env.anatomy)
    states = [(env.sim.node_positions().copy(), env.sim.scope_pose())]
    info_rows = [(0.0, 0.0)]
    while True:
        obs, _, term, trunc, info = env.step(policy(obs))
        states.append((env.sim.node_positions().copy(), env.sim.scope_pose()))
        info_rows.append((info["time_s"], float(np.linalg.norm(info["force_N"]))))
        if term or trunc:
            return env, states, info_rows


def draw_strip(path: Path, anatomy, states: list, info_rows: list, n: int = 6) -> None:
    """Frames at ``n`` moments of the passage, 30° optics above 0°, each labelled with time, depth and force."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hysteroguide._io import write_with

    picks = np.linspace(15, len(states) - 1, n).round().astype(int)  # from the os (0.5 s) to the cavity
    fig, axes = plt.subplots(2, n, figsize=(2.2 * n, 5.0), dpi=120)
    for row, optics in enumerate((30.0, 0.0)):
        with EndoscopeCamera(anatomy, CameraSpec(resolution_px=256, optics_deg=optics)) as cam:
            for ax, k in zip(axes[row], picks, strict=True):
                nodes, pose = states[k]
                ax.imshow(cam.render(pose, nodes=nodes).rgb)
                ax.set_xticks([])
                ax.set_yticks([])
                s, _ = anatomy.geometry.project(pose.tip_position.reshape(1, 3))
                t, f = info_rows[k]
                if row == 0:
                    ax.set_title(f"t {t:.1f} s, {s[0] * 1e3:.0f} mm\n|F| {f:.2f} N", fontsize=8)
            axes[row][0].set_ylabel(f"{optics:.0f}° optics", fontsize=9)
    fig.suptitle("Endoscope view along a scripted passage (CentrelinePolicy, default anatomy): "
                 "depth = arc length along the canal from the external os", fontsize=9)
    fig.tight_layout()
    write_with(path, lambda p: fig.savefig(p, format="png"))
    plt.close(fig)


def time_frames(cam: EndoscopeCamera, states: list) -> dict:
    for nodes, pose in states[:10]:  # warm-up: shader JIT, first uploads
        cam.render(pose, nodes=nodes)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    for nodes, pose in states:
        cam.render(pose, nodes=nodes)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    return {"fps_wall": len(states) / wall, "fps_cpu": len(states) / cpu}


def time_stages(cam: EndoscopeCamera, states: list) -> dict:
    """Milliseconds per frame in each stage of :meth:`EndoscopeCamera.render`, over ``states``."""
    totals = dict.fromkeys(("map_ms", "cull_sort_ms", "upload_draw_ms", "read_ms"), 0.0)
    for nodes, pose in states:
        t0 = time.perf_counter()
        data = cam.vertices_of(nodes)
        t1 = time.perf_counter()
        culled = cam._cull(pose, data)
        t2 = time.perf_counter()
        if culled is None:
            continue
        view, m, faces = culled
        cam._draw(data, view, m)
        cam._ctx.finish()  # the draw is asynchronous: wait for it here, not in the read-back
        t3 = time.perf_counter()
        cam._read(faces)
        t4 = time.perf_counter()
        for key, dt in zip(totals, (t1 - t0, t2 - t1, t3 - t2, t4 - t3), strict=True):
            totals[key] += 1e3 * dt
    return {k: v / len(states) for k, v in totals.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--small", action="store_true", help="use the ~4000-face test mesh")
    ap.add_argument("--strip", type=Path, help="also draw a strip of frames along the passage (PNG)")
    ap.add_argument("--stages", action="store_true", help="also time a frame's stages at 128²")
    args = ap.parse_args()
    if not 20 <= args.frames <= 100_000:
        print("error: --frames must be in [20, 100000]", file=sys.stderr)
        return 2
    params = (AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)
              if args.small else AnatomyParams())
    env, passage, info_rows = record_passage(params)
    states = [passage[i % len(passage)] for i in range(args.frames)]
    anatomy = env.anatomy
    load = os.getloadavg()
    rows = []
    try:
        for px in RESOLUTIONS:
            row: dict = {"resolution_px": px, "frames": len(states)}
            for ids in (False, True):
                with EndoscopeCamera(anatomy, CameraSpec(resolution_px=px), face_ids=ids) as cam:
                    r = time_frames(cam, states)
                row.update({f"{k}{'_with_ids' if ids else ''}": v for k, v in r.items()})
            rows.append(row)
        stages = None
        if args.stages:
            with EndoscopeCamera(anatomy, CameraSpec(resolution_px=128)) as cam:
                time_frames(cam, states[:20])  # warm-up
                stages = time_stages(cam, states)
        if args.strip:
            draw_strip(args.strip, anatomy, passage, info_rows)
    except RenderUnavailable as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    faces = anatomy.n_visual_faces
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, load average {load[0]:.2f} at the start; "
          f"GL renderer {renderer()}, LP_NUM_THREADS={os.environ['LP_NUM_THREADS']}")
    print(f"{faces} visual faces, {len(anatomy.nodes)} FEM nodes; per frame: node mapping + upload + draw + "
          "read-back of RGB and depth\n")
    print(f"{'resolution':>10} {'frames/s (wall)':>16} {'frames/s (CPU)':>15} {'+ face ids (wall)':>18} "
          f"{'+ face ids (CPU)':>17}")
    for r in rows:
        print(f"{r['resolution_px']:>7d}²  {r['fps_wall']:16.0f} {r['fps_cpu']:15.0f} {r['fps_wall_with_ids']:18.0f} "
              f"{r['fps_cpu_with_ids']:17.0f}")
    if stages:
        print("\nstages at 128² (ms per frame): " + ", ".join(f"{k[:-3].replace('_', ' + ')} {v:.2f}"
                                                           for k, v in stages.items())
              + f"; sum {sum(stages.values()):.2f}")
    at128 = next(r for r in rows if r["resolution_px"] == 128)
    print(f"\ngoal >= {GOAL_FPS_128:.0f} frames/s at 128²: wall {at128['fps_wall']:.0f}, CPU {at128['fps_cpu']:.0f}")
    if args.json:
        from hysteroguide._io import write_json

        shared = load[0] >= 0.5 * (os.cpu_count() or 1)
        write_json(args.json, {"machine": {"arch": platform.machine(), "cores": os.cpu_count(),
                                           "load_average_at_start": list(load), "gl_renderer": renderer(),
                                           "lp_num_threads": os.environ["LP_NUM_THREADS"],
                                           "note": ("shared with other work while measured (see the load average)"
                                                    if shared else "otherwise idle")},
                               "n_visual_faces": faces, "n_nodes": int(len(anatomy.nodes)),
                               "goal_fps_128": GOAL_FPS_128, "rows": rows,
                               **({"stages_128": stages} if stages else {})})
    return 0


if __name__ == "__main__":
    sys.exit(main())
