"""Force against insertion speed, elastic vs viscoelastic tissue, and the relaxation after a stop at the os.

    python benchmarks/tissue_rate.py [--json FILE] [--plot FILE] [--speeds 1,2,5,10,20,30] [--set central]
                                     [--workers 2]
    python benchmarks/tissue_rate.py --dt-check [--json FILE]     # dt 1/150 vs 1/600, added to FILE

The scripted passage (tip along the centreline, shaft pivoting at the external os) on the default anatomy at each
speed, for the viscoelastic model (:mod:`hysteroguide.physics.tissue`, Prony set ``--set``) and the elastic
model (Rayleigh beta from the loss tangent, as before issue 12): peak |F|, integral of |F| dt and F_FFT
(1-13 Hz). Then a stop-and-hold at the internal os after arriving at 30 and at 2 mm/s: the force after 2, 5 and
10 s as a fraction of its value at the stop. Goals (issue 12): peak |F| at 30 mm/s over 2 mm/s in 1.4-1.9;
after the stop the force relaxes to 0.4-0.75 of its value within 5 s (reference §4.3: 0.54 at 30 mm/s, 0.80 at
2 mm/s, [D]).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams, build_anatomy  # noqa: E402
from hysteroguide.metrics.force import force_metrics  # noqa: E402
from hysteroguide.physics.fem_sim import FemTissueSim  # noqa: E402
from hysteroguide.physics.insertion import ScriptedInsertion, run_insertion  # noqa: E402
from hysteroguide.physics.tissue import PRONY_SETS, TissueModel  # noqa: E402

HOLD_S = (2.0, 5.0, 10.0)


@dataclasses.dataclass(frozen=True)
class _StopAt(ScriptedInsertion):
    """The scripted passage that stops at arc length ``stop_m`` and holds there."""

    stop_m: float = 0.0

    @property
    def path_end_m(self) -> float:
        return self.stop_m


def passage(anatomy, tissue: TissueModel, speed_mm_s: float) -> dict:
    rec = run_insertion(FemTissueSim(anatomy, tissue=tissue), speed_m_s=speed_mm_s * 1e-3)
    m = force_metrics(rec.time_s, rec.force_n)
    return {"model": tissue.kind, "speed_mm_s": speed_mm_s, "peak_force_N": m.max_force_N,
            "integral_force_Ns": m.integral_force_Ns, "force_fft": m.force_fft, "reached_cavity": rec.reached_cavity,
            "steps": len(rec.time_s), "wall_s": rec.wall_time_s}


def hold(anatomy, tissue: TissueModel, speed_mm_s: float) -> dict:
    stop = float(anatomy.geometry.canal_length_m)
    script = _StopAt(anatomy, speed_mm_s * 1e-3, stop_m=stop)
    sim = FemTissueSim(anatomy, tissue=tissue)
    sim.reset(script.initial_pose())
    t_stop = script.duration_s
    n = int(np.ceil((t_stop + max(HOLD_S)) / sim.dt))
    t, f = np.empty(n), np.empty(n)
    for k in range(n):
        res = sim.step(script.pose((k + 1) * sim.dt))
        t[k], f[k] = res.time_s, float(np.linalg.norm(res.force_n))
    at_stop = float(np.interp(t_stop, t, f))
    out = {"model": tissue.kind, "arrival_speed_mm_s": speed_mm_s, "force_at_stop_N": at_stop}
    for h in HOLD_S:
        out[f"relaxed_fraction_{h:g}s"] = float(np.interp(t_stop + h, t, f) / at_stop) if at_stop > 0 else None
    return out


def dt_check(anatomy, tissue: TissueModel, speed_mm_s: float = 4.0) -> dict:
    """Timestep convergence (reference §5.5): the scripted passage at dt = 1/150 and 1/600 s, peak |F|."""
    out = {"model": tissue.kind, "speed_mm_s": speed_mm_s}
    for label, dt in (("dt_150", 1 / 150), ("dt_600", 1 / 600)):
        rec = run_insertion(FemTissueSim(anatomy, dt=dt, tissue=tissue), speed_m_s=speed_mm_s * 1e-3)
        out[f"peak_force_N_{label}"] = float(np.linalg.norm(rec.force_n, axis=1).max())
    out["relative_difference"] = abs(out["peak_force_N_dt_150"] / out["peak_force_N_dt_600"] - 1.0)
    return out


def plot(rows: list[dict], holds: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for model, colour in (("viscoelastic", "#c0392b"), ("elastic", "#4a6fa5")):
        rs = [r for r in rows if r["model"] == model]
        v = np.array([r["speed_mm_s"] for r in rs])
        for ax, key, label in ((axes[0], "peak_force_N", "peak |F| (N)"), (axes[1], "integral_force_Ns",
                                                                             "∫|F|dt (N·s)")):
            ax.loglog(v, [r[key] for r in rs], "o-", color=colour, label=model)
            ax.set_xlabel("insertion speed (mm/s)")
            ax.set_ylabel(label)
        for h in holds:
            if h["model"] == model:
                fr = [1.0] + [h[f"relaxed_fraction_{s:g}s"] for s in HOLD_S]
                axes[2].plot([0, *HOLD_S], fr, "o-" if h["arrival_speed_mm_s"] > 5 else "s--", color=colour,
                             label=f"{model}, arrival {h['arrival_speed_mm_s']:g} mm/s")
    axes[0].legend()
    axes[2].axhspan(0.4, 0.75, color="#ddd", zorder=0, label="goal at 5 s")
    axes[2].set_xlabel("time after the stop at the internal os (s)")
    axes[2].set_ylabel("|F| / |F| at the stop")
    axes[2].legend(fontsize=7)
    fig.suptitle("Scripted passage on the default anatomy: elastic vs viscoelastic tissue")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _job(fn, tissue: TissueModel, speed_mm_s: float) -> dict:
    return fn(build_anatomy(AnatomyParams()), tissue, speed_mm_s)


def _run(jobs: list, workers: int, track) -> list[dict]:
    if workers == 1:
        return [_job(*j) for j in track(jobs, description="passages and holds")]
    from concurrent.futures import ProcessPoolExecutor, as_completed

    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(_job, *j) for j in jobs]
        return [f.result() for f in track(as_completed(futures), total=len(futures),
                                          description="passages and holds")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--plot", type=Path, default=None)
    ap.add_argument("--speeds", default="1,2,5,10,20,30")
    ap.add_argument("--set", dest="series", default="central", choices=sorted(PRONY_SETS))
    ap.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1),
                    help="processes for the independent runs (default: one per core, at most 2)")
    ap.add_argument("--dt-check", action="store_true", help="only the timestep convergence check (dt 1/150 vs "
                                                             "1/600, peak |F|), printed and added to --json")
    args = ap.parse_args()
    from rich.console import Console
    from rich.progress import track
    from rich.table import Table

    anatomy = build_anatomy(AnatomyParams())
    if args.dt_check:
        res = dt_check(anatomy, TissueModel.named("viscoelastic", args.series))
        pct = 100 * res["relative_difference"]
        Console().print(f"viscoelastic ({args.series}), 4 mm/s: peak |F| {res['peak_force_N_dt_150']:.4f} N at "
                        f"dt 1/150, {res['peak_force_N_dt_600']:.4f} N at 1/600: {pct:.2f} % apart (goal 3 %)")
        if args.json:
            import json

            data = json.loads(args.json.read_text()) if args.json.exists() else {}
            write_json(args.json, {**data, "dt_check": res})
        return
    speeds = [float(s) for s in args.speeds.split(",")]
    models = (TissueModel.named("viscoelastic", args.series), TissueModel("elastic"))
    t0 = time.perf_counter()
    jobs = [(passage, m, v) for m in models for v in speeds] + [(hold, m, v) for m in models for v in (30.0, 2.0)]
    jobs.sort(key=lambda j: j[2])  # slowest (longest) runs first, so the workers finish together
    results = _run(jobs, max(1, args.workers), track)
    rows = sorted((r for r in results if "speed_mm_s" in r), key=lambda r: (r["model"] != "viscoelastic",
                                                                           r["speed_mm_s"]))
    holds = sorted((r for r in results if "arrival_speed_mm_s" in r),
                   key=lambda r: (r["model"] != "viscoelastic", -r["arrival_speed_mm_s"]))
    table = Table(title=f"force vs speed ({args.series} set), default anatomy, {platform.machine()}")
    for col in ("model", "mm/s", "peak |F| N", "∫|F|dt N·s", "F_FFT", "cavity"):
        table.add_column(col)
    for r in rows:
        table.add_row(r["model"], f"{r['speed_mm_s']:g}", f"{r['peak_force_N']:.3f}", f"{r['integral_force_Ns']:.3f}",
                      f"{r['force_fft']:.1f}", str(r["reached_cavity"]))
    console = Console()
    console.print(table)
    ratios = {}
    for m in models:
        by = {r["speed_mm_s"]: r["peak_force_N"] for r in rows if r["model"] == m.kind}
        if 30.0 in by and 2.0 in by:
            ratios[m.kind] = by[30.0] / by[2.0]
            console.print(f"{m.kind}: peak |F| at 30 mm/s / at 2 mm/s = {ratios[m.kind]:.2f} (goal 1.4-1.9)")
    for h in holds:
        console.print(f"{h['model']}, stop at the os after {h['arrival_speed_mm_s']:g} mm/s: |F| = "
                      f"{h['force_at_stop_N']:.3f} N, then " + ", ".join(
                          f"{h[f'relaxed_fraction_{s:g}s']:.2f} at {s:g} s" for s in HOLD_S))
    if args.json:
        import json

        kept = json.loads(args.json.read_text()) if args.json.exists() else {}  # the --dt-check result stays
        write_json(args.json, {"machine": platform.platform(), "prony_set": args.series, "rows": rows,
                               "hold": holds, "peak_ratio_30_over_2": ratios, "workers": args.workers,
                               "wall_s": time.perf_counter() - t0,
                               **({"dt_check": kept["dt_check"]} if "dt_check" in kept else {})})
    if args.plot:
        plot(rows, holds, args.plot)


if __name__ == "__main__":
    main()
