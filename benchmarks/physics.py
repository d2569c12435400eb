"""Physics benchmark: our FEM and the MuJoCo flex reference on the same meshes and the same scripted path.

    python benchmarks/physics.py [--json FILE] [--runs 3] [--sizes 2900,500] [--backends fem,fem-elastic,mujoco]
                                 [--no-profile] [--accuracy]

For each mesh size and backend: one warm-up (JIT compilation, caches), then ``--runs`` full scripted insertions;
steps/s is the median over the runs (wall time of the physics steps only). A cProfile pass of one FEM run at
the first size shows where the time goes (the sim's steps alone: the scripted path's own geometry, ~0.4 ms a
step in Python, is not physics and, since issue 16, not in steps/s either). ``--accuracy`` adds the peak force
against a converged reference (PGS tolerance 1e-8, and dt/4). Single process, one thread per library.
"""

from __future__ import annotations

import argparse
import cProfile
import functools
import os
import platform
import pstats
import statistics
import sys
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide.anatomy import AnatomyParams, build_anatomy  # noqa: E402
from hysteroguide.physics import run_insertion  # noqa: E402
from hysteroguide.physics.fem_sim import FemTissueSim  # noqa: E402
from hysteroguide.physics.tissue import TissueModel  # noqa: E402
from hysteroguide.physics.types import PHYSICS_DT_S  # noqa: E402

PHASES = {
    "corotational_forces": "elastic forces (numba)",
    "viscoelastic_forces": "elastic forces (numba)",
    "_cholesky.py:_solve": "sparse back-substitution (1 per step; block Cholesky, numba)",
    "compliance_response": "contact response from the A^-1 rows (numba)",
    "add_support_forces": "elastic forces (numba)",
    "contact_rows": "contact rows (numba)",
    "pgs_friction": "frictional contact solve, PGS on the factored Delassus operator (numba)",
    "map_points": "collision mapping + feature detection (numba)",
    "detect_features": "collision mapping + feature detection (numba)",
    "select_candidates": "collision mapping + feature detection (numba)",
    "gather_rows": "contact rows (numba)",
    "tissue_depths": "failure checks: volumetric backstop, V/V0 (numba)",
    "min_volume_ratio": "failure checks: volumetric backstop, V/V0 (numba)",
}


def backends() -> dict[str, object]:
    """Name -> sim factory: our FEM with its default (viscoelastic) tissue and with the elastic one (the model
    before issue 12), MuJoCo flex (elastic only)."""
    out: dict[str, object] = {"fem": FemTissueSim,
                              "fem-elastic": functools.partial(FemTissueSim, tissue=TissueModel("elastic"))}
    try:
        from hysteroguide.physics.mujoco_backend import MujocoTissueSim

        out["mujoco"] = MujocoTissueSim
    except ImportError:
        print("mujoco not installed: reference backend skipped (pip install 'hysteroguide[mujoco]')")
    return out


def measure(sim_cls: type, anatomy, runs: int) -> dict:
    sim = sim_cls(anatomy)
    run_insertion(sim, max_steps=60)  # warm-up
    records = [run_insertion(sim) for _ in range(runs)]
    rec = records[-1]
    return {
        "steps_per_second": statistics.median(r.steps_per_second for r in records),
        "steps_per_second_runs": [round(r.steps_per_second, 1) for r in records],
        "peak_force_N": float(np.linalg.norm(rec.force_n, axis=1).max()),
        "max_penetration_mm": float(rec.max_penetration_m.max() * 1e3),
        "reached_cavity": bool(rec.reached_cavity),
        "steps": rec.steps,
    }


def contact_rows(anatomy) -> dict:
    """Candidate rows per step on the scripted insertion, by feature kind (vertex, edge, face)."""
    from hysteroguide.physics import ScriptedInsertion

    sim = FemTissueSim(anatomy)
    path = ScriptedInsertion(anatomy)
    sim.reset(path.initial_pose())
    nv, ne = sim.contact.surface.n_vertices, len(sim.contact.surface.edges)
    kinds = []
    for _ in range(int(path.duration_s / sim.dt)):
        sim.step(path.pose(sim.time_s))
        f = sim.last_contact.features
        kinds.append(((f < nv).sum(), ((f >= nv) & (f < nv + ne)).sum(), (f >= nv + ne).sum()))
    k = np.array(kinds)
    touching = k.sum(1) > 0
    return {"rows_per_step_mean": float(k.sum(1).mean()), "rows_per_step_max": int(k.sum(1).max()),
            "vertex_edge_face_rows_mean": [float(v) for v in k.mean(0)],
            "share_of_contact_steps_with_edge_or_face_rows": float((k[touching, 1:].sum(1) > 0).mean())
            if touching.any() else 0.0}


def profile_fem(anatomy) -> list[tuple[str, float]]:
    sim = FemTissueSim(anatomy)
    run_insertion(sim, max_steps=60)
    prof = cProfile.Profile()
    prof.enable()
    rec = run_insertion(sim)
    prof.disable()
    stats = pstats.Stats(prof)
    total = rec.step_time_s  # the sim's steps alone, as steps/s (the scripted path's geometry is not physics)
    phases: dict[str, float] = {}
    for (file, _, name), (_, _, tottime, _, _) in stats.stats.items():  # type: ignore[attr-defined]
        label = next((lab for key, lab in PHASES.items() if key in f"{Path(file).name}:{name}"), None)
        if label is not None:
            phases[label] = phases.get(label, 0.0) + tottime
    phases["Python glue (numpy calls, coupling, bookkeeping)"] = max(total - sum(phases.values()), 0.0)
    return sorted(((k, v / rec.steps * 1e3) for k, v in phases.items()), key=lambda kv: -kv[1])


def accuracy(anatomy) -> list[dict]:
    """Peak force of the scripted passage with the default solver settings and with a converged reference
    (PGS tolerance 1e-4 -> 1e-8 with up to 1000 sweeps, and the same at dt/4), issue 16's accuracy check."""
    out = []
    for label, dt_div, tol, sweeps in (("default", 1, None, None), ("tight PGS", 1, 1e-8, 1000),
                                       ("tight PGS, dt/4", 4, 1e-8, 1000)):
        sim = FemTissueSim(anatomy, dt=PHYSICS_DT_S / dt_div)
        if tol is not None:
            sim.contact.pgs_tolerance, sim.contact.pgs_max_sweeps = tol, sweeps
        rec = run_insertion(sim)
        peak = float(np.linalg.norm(rec.force_n, axis=1).max())
        out.append({"setting": label, "dt_s": sim.dt, "pgs_tolerance": sim.contact.pgs_tolerance,
                    "pgs_max_sweeps": sim.contact.pgs_max_sweeps, "peak_force_N": peak,
                    "max_penetration_mm": float(rec.max_penetration_m.max() * 1e3),
                    "reached_cavity": bool(rec.reached_cavity), "steps": rec.steps})
    for row in out:
        row["vs_default_percent"] = 100 * (row["peak_force_N"] / out[0]["peak_force_N"] - 1)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, help="write the rows here")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="2900,500", help="target tetrahedra, comma-separated")
    ap.add_argument("--backends", default=None, help="comma-separated subset of fem, fem-elastic, mujoco (default all)")
    ap.add_argument("--no-profile", action="store_true")
    ap.add_argument("--accuracy", action="store_true", help="also the peak force against a converged reference "
                    "(tight PGS, dt/4) at the first size")
    args = ap.parse_args()
    if args.runs < 1:
        print("error: --runs must be >= 1", file=sys.stderr)
        return 2
    try:
        sizes = [int(s) for s in args.sizes.split(",")]
    except ValueError:
        print(f"error: --sizes {args.sizes!r} must be comma-separated integers", file=sys.stderr)
        return 2
    rows = []
    impls = backends()
    if args.backends:
        wanted = args.backends.split(",")
        unknown = [b for b in wanted if b not in impls]
        if unknown or "fem" not in wanted:
            print(f"error: --backends {args.backends!r}: must include fem and be among {', '.join(impls)}",
                  file=sys.stderr)
            return 2
        impls = {k: v for k, v in impls.items() if k in wanted}
    for size in sizes:
        anatomy = build_anatomy(AnatomyParams(target_tetrahedra=size))
        for name, cls in impls.items():
            print(f"… {name} at {anatomy.n_tetrahedra} tetrahedra ({args.runs} runs)", flush=True)
            rows.append({"backend": name, "n_tetrahedra": anatomy.n_tetrahedra, **measure(cls, anatomy, args.runs)})
    print(f"\nmachine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, one thread; dt = 1/150 s, scripted insertion to the cavity\n")
    head = (f"{'backend':9} {'tets':>6} {'steps/s (median)':>17} {'runs':>22} {'peak F (N)':>11} "
            f"{'max pen (mm)':>13} {'cavity':>7}")
    print(head)
    print("-" * len(head))
    for r in rows:
        print(f"{r['backend']:9} {r['n_tetrahedra']:6d} {r['steps_per_second']:17.1f} "
              f"{str(r['steps_per_second_runs']):>22} {r['peak_force_N']:11.3f} {r['max_penetration_mm']:13.5f} "
              f"{str(r['reached_cavity']):>7}")
    for size in sorted({r["n_tetrahedra"] for r in rows}, reverse=True):
        by = {r["backend"]: r for r in rows if r["n_tetrahedra"] == size}
        if "mujoco" in by:
            ratio = by["fem"]["steps_per_second"] / by["mujoco"]["steps_per_second"]
            print(f"speed-up of fem over mujoco at {size} tets: {ratio:.1f}x")
    for size in sizes:
        anatomy = build_anatomy(AnatomyParams(target_tetrahedra=size))
        rows_info = contact_rows(anatomy)
        next(r for r in rows if r["backend"] == "fem" and r["n_tetrahedra"] == anatomy.n_tetrahedra).update(rows_info)
        v, e, f = rows_info["vertex_edge_face_rows_mean"]
        print(f"fem contact at {anatomy.n_tetrahedra} tets: {rows_info['rows_per_step_mean']:.1f} candidate rows per "
              f"step (max {rows_info['rows_per_step_max']}; vertex {v:.1f}, edge {e:.1f}, face {f:.1f}); "
              f"{100 * rows_info['share_of_contact_steps_with_edge_or_face_rows']:.0f} % of contact steps have "
              "edge or face rows")
    if not args.no_profile:
        anatomy = build_anatomy(AnatomyParams(target_tetrahedra=sizes[0]))
        print(f"\nwhere the FEM step goes at {anatomy.n_tetrahedra} tetrahedra (cProfile, ms per step):")
        for label, ms in profile_fem(anatomy):
            print(f"  {ms:6.3f}  {label}")
    if args.accuracy:
        anatomy = build_anatomy(AnatomyParams(target_tetrahedra=sizes[0]))
        print(f"\npeak force against a converged reference at {anatomy.n_tetrahedra} tetrahedra (fem):")
        acc = accuracy(anatomy)
        for a in acc:
            print(f"  {a['setting']:16} dt {a['dt_s'] * 1e3:6.3f} ms  PGS tol {a['pgs_tolerance']:.0e} "
                  f"({a['pgs_max_sweeps']} sweeps)  peak {a['peak_force_N']:.4f} N ({a['vs_default_percent']:+.2f} %)"
                  f"  max pen {a['max_penetration_mm']:.3f} mm  cavity {a['reached_cavity']}")
        next(r for r in rows if r["backend"] == "fem" and r["n_tetrahedra"] == anatomy.n_tetrahedra)["accuracy"] = acc
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, rows)
        print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
