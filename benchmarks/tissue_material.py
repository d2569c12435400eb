"""Virtual material test of the viscoelastic tissue: relaxation and DMA of a block in the FEM, beside the closed
forms of the Prony series and the published cervix figures.

    python benchmarks/tissue_material.py [--json FILE] [--plot FILE]

A 10 x 12 x 12 mm block (3 mm cubes, 6 tetrahedra each), homogeneous uniaxial strain, dt = 1/150 s (the
simulator's). Printed per Prony set (low / central / high): the relaxation E(t)/E(1 s) at 0.1, 1, 10 s after a
1 % step (ramp over one step), and from the virtual DMA at 0.1, 1, 3, 10 Hz E'/E(1 s) and tan(delta), beside the
closed forms; the E' slope per decade over 0.1-10 Hz. Published (reference §1): E' slope 0.15-0.16 per decade
(Kiss 2006: 30 -> 90 kPa over 0.1-100 Hz), tan(delta) 0.35-0.45 over 1-30 Hz (Ultrason Imaging 2010).
"""

from __future__ import annotations

import argparse
import os
import platform
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams, build_anatomy  # noqa: E402
from hysteroguide.physics.material_test import UniaxialTest, block_specimen, dma, elastic_reference_force  # noqa: E402
from hysteroguide.physics.tissue import PRONY_SETS, TissueModel  # noqa: E402

DT = 1.0 / 150.0
FREQS = (0.1, 1.0, 3.0, 10.0)
TIMES = (0.1, 1.0, 10.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--plot", type=Path, default=None)
    args = ap.parse_args()
    from rich.console import Console
    from rich.table import Table

    block = block_specimen(build_anatomy(AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500,
                                                       target_visual_faces=4000)), h_mm=3.0)
    out: dict = {"machine": platform.platform(), "dt_s": DT, "sets": {}}
    console = Console()
    for name, series in PRONY_SETS.items():
        tissue = TissueModel("viscoelastic", series)
        anchor = float(series.relaxation(1.0))
        n = int(max(TIMES) / DT) + 1
        test = UniaxialTest(block, tissue, DT)
        f = test.run(np.full(n, 0.01)) / elastic_reference_force(block, 0.01, series.instantaneous_over_anchor())
        t = DT * np.arange(1, n + 1)
        relax = {f"{s:g}": {"fem": float(np.interp(s, t, f)) / anchor,
                            "closed": float(series.ramp_response(np.array([s]), DT)[0]) / anchor} for s in TIMES}
        spectrum = {}
        for hz in FREQS:
            e1, e2 = dma(block, tissue, hz, dt=DT, cycles=4 if hz < 1 else 8, settle_cycles=2 if hz < 1 else 4)
            c1, c2 = series.storage_loss(hz)
            spectrum[f"{hz:g}"] = {"storage_fem": e1 / anchor, "storage_closed": float(c1) / anchor,
                                   "tan_delta_fem": e2 / e1, "tan_delta_closed": float(c2 / c1)}
        slope = float(np.log10(spectrum["10"]["storage_fem"] / spectrum["0.1"]["storage_fem"]) / 2.0)
        out["sets"][name] = {"relaxation": relax, "dma": spectrum, "storage_slope_per_decade": slope,
                             "source": series.source}
        table = Table(title=f"{name} set: E'/E(1 s) and tan(delta), FEM vs closed form; E' slope {slope:.3f}/decade "
                            "(published 0.15-0.16)")
        for col in ("f (Hz)", "E' FEM", "E' closed", "tan d FEM", "tan d closed"):
            table.add_column(col)
        for hz, r in spectrum.items():
            table.add_row(hz, f"{r['storage_fem']:.4f}", f"{r['storage_closed']:.4f}", f"{r['tan_delta_fem']:.4f}",
                          f"{r['tan_delta_closed']:.4f}")
        console.print(table)
        console.print("  relaxation E(t)/E(1 s) after a 1 % step: " + ", ".join(
            f"{s} s {v['fem']:.3f} (closed {v['closed']:.3f})" for s, v in relax.items()))
    if args.json:
        write_json(args.json, out)
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(13, 3.8))
        hz = np.logspace(-1, 1.5, 60)
        tt = np.logspace(-2, 2, 80)
        for (name, series), colour in zip(PRONY_SETS.items(), ("#4a6fa5", "#c0392b", "#2ca02c"), strict=True):
            anchor = float(series.relaxation(1.0))
            c1, c2 = series.storage_loss(hz)
            a1.loglog(hz, c1 / anchor, color=colour, label=f"{name} (closed form)")
            a2.semilogx(hz, c2 / c1, color=colour)
            a3.loglog(tt, series.relaxation(tt) / anchor, color=colour)
            r = out["sets"][name]
            fs = [float(k) for k in r["dma"]]
            a1.plot(fs, [v["storage_fem"] for v in r["dma"].values()], "o", color=colour)
            a2.plot(fs, [v["tan_delta_fem"] for v in r["dma"].values()], "o", color=colour)
            a3.plot([float(k) for k in r["relaxation"]], [v["fem"] for v in r["relaxation"].values()], "o",
                    color=colour)
        a2.axhspan(0.35, 0.45, xmin=0.4, color="#ddd", zorder=0, label="cervix 1-30 Hz (published)")
        a1.set(xlabel="frequency (Hz)", ylabel="E' / E(1 s)", title="storage modulus (dots: FEM)")
        a2.set(xlabel="frequency (Hz)", ylabel="tan δ", title="loss tangent")
        a3.set(xlabel="time after a 1 % step (s)", ylabel="E(t) / E(1 s)", title="relaxation")
        a1.legend(fontsize=7)
        a2.legend(fontsize=7)
        fig.tight_layout()
        args.plot.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot, dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
