"""What F_FFT measures: the share of the endpoint discontinuity (spectral leakage) in each attempt's F_FFT.

    python benchmarks/fft_leakage.py [--demos DIR] [--json FILE]

F_FFT (SPEC §6) is Σ |rfft(|F|)| over 1-13 Hz with no window, so the FFT treats the attempt as periodic: an
attempt that starts at |F| = 0 and ends pressing at F_end has a jump of F_end at the wrap-around, whose spectrum
is that of a sawtooth, |X_k| ≈ F_end n / (2π k). Summed over the band's bins this is

    F_FFT_leak ≈ F_end n ln(13) / (2π) ≈ 0.41 n F_end     (n samples at 150 Hz),

independent of how the force got there. For each attempt of the dataset (default: the cached default expert
cohort) this prints F_FFT, the F_FFT of the straight line from |F|(0) to |F|(end) (the leakage alone), the F_FFT of
|F| minus that line (what tremor and voluntary motion put in the band) and the closed form above. Applied to the
paper's medians (t_e and F_FFT of its experts and agent) the closed form gives the end force that would alone
account for their F_FFT.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from hysteroguide._io import write_json
from hysteroguide.metrics.force import FFT_BAND_HZ, FFT_SAMPLE_RATE_HZ, _force_fft, resample_150hz

LEAK_FACTOR = math.log(FFT_BAND_HZ[1] / FFT_BAND_HZ[0]) / (2 * math.pi)  # Σ_k 1/(2πk) over the band ≈ ln(13)/2π
PAPER = {"experts": (18.98, 826.84), "agent": (9.79, 471.11)}  # seed paper, Results: median t_e (s), F_FFT


def decompose(t: np.ndarray, force_n: np.ndarray) -> dict[str, float]:
    """F_FFT of |F|, of its endpoint line (the leakage) and of the rest, and the closed form 0.41 n ΔF."""
    mag = np.linalg.norm(np.asarray(force_n, dtype=float), axis=1)
    x = resample_150hz(np.asarray(t, dtype=float), mag)
    line = np.linspace(x[0], x[-1], len(x))
    return {"n": len(x), "duration_s": (len(x) - 1) / FFT_SAMPLE_RATE_HZ, "end_force_N": float(x[-1]),
            "force_fft": _force_fft(x), "leakage_fft": _force_fft(line), "detrended_fft": _force_fft(x - line),
            "closed_form": LEAK_FACTOR * len(x) * float(x[-1] - x[0])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--demos", type=Path, default=None, help="a demonstration dataset (default: the cached cohort)")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    from rich.console import Console
    from rich.table import Table

    from hysteroguide.datasets import DatasetError, load_demos

    if args.demos is None:
        from hysteroguide.experts.generate import default_demos

        args.demos = default_demos()
    try:
        demos = load_demos(args.demos)
    except DatasetError as exc:
        print(f"error: --demos {exc}", file=sys.stderr)
        return 2
    rows = []
    for ep in demos:
        tr = ep.load_trajectory()
        rows.append({"who": str(ep.metadata.get("expert", "?")), "trial": ep.metadata.get("trial"),
                     **decompose(tr.time_s, tr.force_n)})
    table = Table(title=f"F_FFT and its endpoint leakage, {args.demos}")
    for col in ("who", "trial", "t (s)", "F_end (N)", "F_FFT", "leakage", "detrended", "0.41 n F_end"):
        table.add_column(col, justify="right")
    for r in rows:
        table.add_row(r["who"], str(r["trial"]), f"{r['duration_s']:.1f}", f"{r['end_force_N']:.2f}",
                      f"{r['force_fft']:.0f}", f"{r['leakage_fft']:.0f}", f"{r['detrended_fft']:.0f}",
                      f"{r['closed_form']:.0f}")
    console = Console()
    console.print(table)
    share = np.array([r["leakage_fft"] / r["force_fft"] for r in rows])
    med = {k: float(np.median([r[k] for r in rows])) for k in ("force_fft", "leakage_fft", "detrended_fft",
                                                              "end_force_N", "duration_s")}
    console.print(f"medians: F_FFT {med['force_fft']:.0f}, leakage {med['leakage_fft']:.0f}, detrended "
                  f"{med['detrended_fft']:.0f}, F_end {med['end_force_N']:.2f} N; leakage / F_FFT median "
                  f"{np.median(share):.2f} (range {share.min():.2f}-{share.max():.2f})")
    implied = {}
    for who, (te, fft) in PAPER.items():
        implied[who] = fft / (LEAK_FACTOR * (te * FFT_SAMPLE_RATE_HZ + 1))
        console.print(f"paper's {who}: F_FFT {fft} at t_e {te} s would be all leakage with F_end = "
                      f"{implied[who]:.2f} N")
    if args.json:
        write_json(args.json, {"demos": str(args.demos), "rows": rows, "medians": med,
                               "leakage_share_median": float(np.median(share)),
                               "paper_implied_end_force_N": implied, "leak_factor": LEAK_FACTOR})
    return 0


if __name__ == "__main__":
    sys.exit(main())
