"""Experiment figures: for a sweep, each metric against each swept parameter (seeds as points, medians as lines)
and a heat map of the ranked metric's median over two grid parameters; for a multi-seed learning study
(:mod:`.learning`), the evaluation success over training episodes per learner (the mean over seeds with its
bootstrap band, the interquartile mean, each seed thin) beside the 20-episode windows of training success."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from .._io import write_with  # noqa: E402
from .spec import SweepSpec  # noqa: E402
from .stats import seed_stats  # noqa: E402

LABELS = {"eval/success_rate": "success rate", "eval/mean_return": "mean return",
          "eval/max_force_N": "F_max (N)", "eval/integral_force_Ns": "F_i (N·s)",
          "eval/execution_time_s": "t_e (s)", "eval/force_fft": "F_FFT 1-13 Hz",
          "train/success_rate": "training successes", "train/time_limit_rate": "training time limits",
          "train/episodes": "episodes trained"}
SHOWN = ("eval/success_rate", "eval/integral_force_Ns", "eval/execution_time_s")  # the reward study's questions
# and how the trial learned (the paper's claim is about learning: "does not always converge")
LEARNING_SHOWN = ("train/success_rate", "train/episodes")


def sensitivity(spec: SweepSpec, rows: list[dict[str, Any]], path: str | Path) -> Path:
    """One column per swept parameter, one row per metric (the ranked one, then success, F_i and t_e, then the share
    of training episodes that passed and the episodes trained); in a
    one-at-a-time sweep each column shows the points where only its parameter moved (and the base point). Seeds
    are points, the median over seeds a line, the bootstrap 95 % band of the mean shaded."""
    metrics = list(dict.fromkeys([spec.metric, *SHOWN, *LEARNING_SHOWN]))
    params = list(spec.parameters)
    done = [r for r in rows if r["status"] == "finished"]
    fig, axes = plt.subplots(len(metrics), len(params), figsize=(3.2 * len(params) + 0.6, 2.4 * len(metrics)),
                             squeeze=False, sharex="col")
    base = spec.baseline() if spec.search == "one-at-a-time" else None
    rng = np.random.default_rng(0)
    for j, p in enumerate(params):
        mine = done if base is None else [r for r in done if all(r["config"][q] == base[q] for q in params if q != p)]
        values = np.array([float(r["config"][p]) for r in mine])
        log = bool(len(values)) and values.min() > 0 and values.max() / values.min() >= 8
        for i, m in enumerate(metrics):
            ax = axes[i, j]
            y = np.array([np.nan if r["metrics"].get(m) is None else r["metrics"][m] for r in mine], dtype=float)
            ax.plot(values, y, "o", color="#4a6fa5", alpha=0.55, ms=4, label="one seed")
            xs = np.unique(values)
            if len(xs) <= 12:  # grid-like: the median at each value, the bootstrap band of the mean
                med = [np.nanmedian(y[values == x]) if np.isfinite(y[values == x]).any() else np.nan for x in xs]
                band = [_band(y[values == x], rng) for x in xs]
                ax.fill_between(xs, [b[0] for b in band], [b[1] for b in band], color="#7a1f2b", alpha=0.13,
                                lw=0, label="mean: bootstrap 95 % band")
                ax.plot(xs, med, "-", color="#7a1f2b", lw=1.6, label="median over seeds")
            if log:
                ax.set_xscale("log")
                if len(xs) <= 12:  # the swept values themselves as the ticks, not log decades over each other
                    ax.set_xticks(xs, [f"{x:g}" for x in xs])
                    ax.xaxis.set_minor_formatter(NullFormatter())
            if j == 0:
                ax.set_ylabel(LABELS.get(m, m))
            if i == len(metrics) - 1:
                ax.set_xlabel(p)
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="best")
    n_done = len(done)
    fig.suptitle(f"Sweep: {spec.preset} preset, {spec.episodes} episodes per trial,\nseeds {list(spec.seeds)}, "
                 f"{n_done} of {len(rows)} trials finished", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def _band(y: np.ndarray, rng: np.random.Generator) -> tuple[float, float]:
    y = y[np.isfinite(y)]
    if not len(y):
        return np.nan, np.nan
    s = seed_stats(y, rng)
    return s["ci95_low"], s["ci95_high"]


def heatmap(spec: SweepSpec, rows: list[dict[str, Any]], path: str | Path) -> Path:
    """The median of the ranked metric over seeds at each (x, y) of the two grid parameters."""
    (px, xs), (py, ys) = list(spec.grid_axes.items())
    grid = np.full((len(ys), len(xs)), np.nan)
    for a, x in enumerate(xs):
        for b, yv in enumerate(ys):
            vals = [r["metrics"][spec.metric] for r in rows if r["status"] == "finished"
                    and r["config"][px] == x and r["config"][py] == yv and r["metrics"].get(spec.metric) is not None]
            if vals:
                grid[b, a] = float(np.median(vals))
    fig, ax = plt.subplots(figsize=(1.1 * len(xs) + 2.5, 0.8 * len(ys) + 1.8))
    im = ax.imshow(grid, origin="lower", cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(xs)), [f"{x:g}" if isinstance(x, float) else str(x) for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
    ax.set_xlabel(px)
    ax.set_ylabel(py)
    for b in range(len(ys)):
        for a in range(len(xs)):
            if np.isfinite(grid[b, a]):
                ax.text(a, b, f"{grid[b, a]:.3g}", ha="center", va="center", color="w", fontsize=8)
    fig.colorbar(im, ax=ax, label=f"median {LABELS.get(spec.metric, spec.metric)}")
    fig.tight_layout()
    return _save(fig, path)


def learning_curves(summary: dict[str, Any], curves: list[dict[str, Any]], path: str | Path) -> Path:
    """``summary``: :func:`.learning.summarise`'s; ``curves``: the seeds' :meth:`SeedCurve.to_dict`."""
    fig, (ax, aw) = plt.subplots(1, 2, figsize=(11, 3.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (learner, s) in enumerate(summary.items()):
        c = colours[k % len(colours)]
        mine = [x for x in curves if x["learner"] == learner]
        for x in mine:
            ax.plot(x["eval_at"], x["eval_success"], color=c, lw=0.6, alpha=0.35)
            w = x["windows"]
            aw.plot(np.arange(len(w)) + 20, w, color=c, lw=0.6, alpha=0.5)
        e = [b["episode"] for b in s["band"]]
        ax.fill_between(e, [b["ci95_low"] for b in s["band"]], [b["ci95_high"] for b in s["band"]], color=c,
                        alpha=0.18, lw=0)
        ax.plot(e, [b["mean"] for b in s["band"]], color=c, lw=2, label=f"{learner} (n = {s['n_seeds']}): mean")
        ax.plot(e, [b["iqm"] for b in s["band"]], color=c, lw=1.2, ls=":", label=f"{learner}: IQM")
        aw.plot([], [], color=c, label=learner)
    ax.set(xlabel="training episode", ylabel="evaluation success (deterministic policy)", ylim=(-0.03, 1.03),
           title="evaluation success: mean over seeds, bootstrap 95 % band")
    aw.axhline(0.95, color="#888888", lw=0.8, ls="--")
    aw.set(xlabel="last episode of the 20-episode window", ylabel="training success in the window",
           ylim=(-0.03, 1.03), title="training success, 20-episode windows (each seed)")
    ax.legend(fontsize=7, loc="lower right")
    aw.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    return _save(fig, path)


def _save(fig: plt.Figure, path: str | Path) -> Path:
    try:
        return write_with(path, lambda p: fig.savefig(p, dpi=120, format="png"))
    finally:
        plt.close(fig)
