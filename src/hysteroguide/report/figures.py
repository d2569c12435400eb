"""matplotlib figures: the anatomy preview (sagittal section) and force over time of one insertion."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from .._io import write_with  # noqa: E402
from ..anatomy import Anatomy  # noqa: E402
from ..anatomy.sections import deformed_surface, plane_section  # noqa: E402

TISSUE = "#c98b8b"
LUMEN = "#7a1f2b"
SCOPE = "#4a6fa5"


def _section_axes(ax: plt.Axes, anatomy: Anatomy, nodes: np.ndarray | None = None) -> None:
    verts = anatomy.visual.vertices if nodes is None else deformed_surface(anatomy, anatomy.visual, nodes)
    tri = anatomy.visual.triangles
    mm = 1e3
    outer = plane_section(verts, tri[~anatomy.visual_is_inner])
    inner = plane_section(verts, tri[anatomy.visual_is_inner])
    ax.add_collection(LineCollection(outer[:, :, [0, 2]] * mm, colors=TISSUE, linewidths=1.4, label="uterus (outer)"))
    ax.add_collection(LineCollection(inner[:, :, [0, 2]] * mm, colors=LUMEN, linewidths=1.4,
                                     label="canal and cavity (lumen)"))
    _, c = anatomy.centreline(200)
    ax.plot(c[:, 0] * mm, c[:, 2] * mm, "--", color="0.35", lw=1.0, label="centreline")
    cp = anatomy.checkpoints * mm
    ax.plot(cp[:, 0], cp[:, 2], "o", color="#e0a100", mec="k", ms=6, label="checkpoints", zorder=5)
    for i, p in enumerate(cp, 1):
        ax.annotate(str(i), p[[0, 2]], textcoords="offset points", xytext=(5, -11), fontsize=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x: along the vaginal approach (mm)")
    ax.set_ylabel("z: anterior (mm)")


def anatomy_preview(anatomy: Anatomy, path: str | Path) -> Path:
    """Side view (mid-sagittal section) with centreline and checkpoints, plus the model sizes."""
    p = anatomy.params
    fig, ax = plt.subplots(figsize=(8.5, 6.0), dpi=120)
    _section_axes(ax, anatomy)
    a = anatomy.geometry.approach_direction * 1e3
    ax.annotate("", xy=(0, 0), xytext=(-14 * a[0], -14 * a[2]),
                arrowprops={"arrowstyle": "-|>", "color": SCOPE, "lw": 2})
    ax.text(-15, 1.2, "scope\napproach", color=SCOPE, fontsize=8)
    ax.set_xlim(left=min(ax.get_xlim()[0], -17))
    ax.set_title(
        f"Mid-sagittal section — canal {p.canal_length_mm:g} mm, uterocervical angle {p.flexion_angle_deg:g}°, "
        f"version {p.version_deg:g}°\nmeshes: {anatomy.n_tetrahedra} tetrahedra · "
        f"{anatomy.n_collision_triangles} collision triangles · {anatomy.n_visual_faces} visual faces",
        fontsize=9,
    )
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    ax.grid(alpha=0.25)
    fig.tight_layout()
    return _save(fig, path)


def insertion_figure(anatomy: Anatomy, time_s: np.ndarray, force_n: np.ndarray, tip_m: np.ndarray,
                     path: str | Path, title: str = "", nodes_at_peak: np.ndarray | None = None) -> Path:
    """Force magnitude and components over time, and the tip path over the anatomy section."""
    mag = np.linalg.norm(force_n, axis=1)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 4.6), dpi=110, gridspec_kw={"width_ratios": [1.35, 1]})
    ax0.plot(time_s, mag, color="k", lw=1.6, label="|F|")
    for k, (name, col) in enumerate(zip("xyz", ("#d62728", "#2ca02c", "#1f77b4"), strict=True)):
        ax0.plot(time_s, force_n[:, k], color=col, lw=0.9, alpha=0.8, label=f"F{name}")
    if len(mag):
        i = int(np.argmax(mag))
        ax0.annotate(f"peak {mag[i]:.2f} N", (time_s[i], mag[i]), textcoords="offset points", xytext=(-60, 8),
                     fontsize=9)
    ax0.set_xlabel("time (s)")
    ax0.set_ylabel("force of the tissue on the scope (N)")
    ax0.grid(alpha=0.3)
    ax0.legend(fontsize=8, loc="upper left")
    ax0.set_title(title or "Scripted insertion", fontsize=10)
    _section_axes(ax1, anatomy, nodes_at_peak)
    ax1.plot(tip_m[:, 0] * 1e3, tip_m[:, 2] * 1e3, color=SCOPE, lw=1.8, label="scope tip path")
    ax1.legend(fontsize=7, loc="lower right")
    ax1.set_title("tip path" + (" (tissue at peak force)" if nodes_at_peak is not None else ""), fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def _save(fig: plt.Figure, path: str | Path) -> Path:
    try:
        return write_with(path, lambda tmp: fig.savefig(tmp, format="png"))
    finally:
        plt.close(fig)


def reward_curve(runs: dict[str, list[dict]] | list[dict], path: str | Path, title: str = "",
                 window: int = 10) -> Path:
    """The paper's reward figure: episode reward over training episodes (thin: each episode; thick: the mean of
    the last ``window``), with the rolling success rate below. ``runs``: a run's metrics rows, or {label: rows}."""
    runs = {"": runs} if isinstance(runs, list) else runs
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(8, 5.6), dpi=110, sharex=True,
                                   gridspec_kw={"height_ratios": [2.2, 1]})
    colors = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")
    for k, (label, rows) in enumerate(runs.items()):
        eps = [r for r in rows if "rollout/return" in r]
        if not eps:
            continue
        x = np.array([r["episode"] for r in eps])
        y = np.array([r["rollout/return"] for r in eps])
        ok = np.array([r["rollout/success"] for r in eps])
        kernel = np.ones(min(window, len(y)))
        counts = np.convolve(np.ones(len(y)), kernel)[:len(y)]
        mean = np.convolve(y, kernel)[:len(y)] / counts
        rate = np.convolve(ok, kernel)[:len(y)] / counts
        c = colors[k % len(colors)]
        ax0.plot(x, y, color=c, lw=0.6, alpha=0.35)
        ax0.plot(x, mean, color=c, lw=2.0, label=f"{label + ': ' if label else ''}mean of last {len(kernel)}")
        ax1.plot(x, 100 * rate, color=c, lw=1.8, label=label or None)
    ax0.set_ylabel("episode reward")
    ax0.grid(alpha=0.3)
    ax0.legend(fontsize=8, loc="lower right")
    ax0.set_title(title or "Episode reward during training", fontsize=10)
    ax1.set_ylabel(f"success, last {window} (%)")
    ax1.set_xlabel("training episode")
    ax1.set_ylim(-5, 105)
    ax1.grid(alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


METRIC_LABELS = {"max_force_N": "max force F_max (N)", "integral_force_Ns": "integral force F_i (N·s)",
                 "force_fft": "force FFT 1–13 Hz, F_FFT", "execution_time_s": "execution time t_e (s), successes"}
AGENT_COLOR, EXPERT_COLOR = "#1f77b4", "#ff7f0e"


def metric_boxplots(agent: dict[str, list[float]], experts: dict[str, list[float]], path: str | Path,
                    p_values: dict[str, float] | None = None) -> Path:
    """The paper's results figure: one box plot per metric, agent beside experts, every attempt as a dot."""
    names = list(METRIC_LABELS)
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.8), dpi=110)
    rng = np.random.default_rng(0)  # jitter of the dots only
    for ax, name in zip(axes, names, strict=True):
        data = [np.asarray([v for v in agent[name] if np.isfinite(v)]),
                np.asarray([v for v in experts[name] if np.isfinite(v)])]
        bp = ax.boxplot(data, tick_labels=["agent", "experts"], widths=0.55, patch_artist=True, showfliers=False)
        for patch, c in zip(bp["boxes"], (AGENT_COLOR, EXPERT_COLOR), strict=True):
            patch.set_facecolor(c)
            patch.set_alpha(0.35)
        for med in bp["medians"]:
            med.set_color("k")
        for k, (vals, c) in enumerate(zip(data, (AGENT_COLOR, EXPERT_COLOR), strict=True)):
            ax.scatter(k + 1 + rng.uniform(-0.12, 0.12, len(vals)), vals, s=9, color=c, alpha=0.8, zorder=3)
            if len(vals) == 0:
                ax.text(k + 1, 0.5, "no successful\nattempt", transform=ax.get_xaxis_transform(), ha="center",
                        fontsize=8, color="0.4")
        title = METRIC_LABELS[name]
        if p_values and name in p_values and np.isfinite(p_values[name]):
            title += f"\nMann-Whitney p = {p_values[name]:.2g}"
        ax.set_title(title, fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


def force_profiles(agent: list[tuple[np.ndarray, np.ndarray]], experts: list[tuple[np.ndarray, np.ndarray]],
                   path: str | Path, agent_labels: list[str] | None = None,
                   expert_labels: list[str] | None = None) -> Path:
    """The paper's force-profile figure: |F| over time of sampled agent (left) and expert (right) attempts.

    Each entry is (time_s, force_n (n, 3)).
    """
    fig, axes = plt.subplots(1, 2, figsize=(12, 3.8), dpi=110, sharey=True)
    for ax, group, labels, title, cmap in ((axes[0], agent, agent_labels, "agent", plt.cm.Blues),
                                           (axes[1], experts, expert_labels, "experts", plt.cm.Oranges)):
        for k, (t, f) in enumerate(group):
            mag = np.linalg.norm(f, axis=1)
            label = labels[k] if labels else None
            ax.plot(t, mag, lw=1.0, color=cmap(0.45 + 0.5 * k / max(1, len(group) - 1)), label=label)
        ax.set_title(f"{title}: force magnitude of {len(group)} randomly sampled attempts", fontsize=10)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        if labels:
            ax.legend(fontsize=7, loc="upper right")
    axes[0].set_ylabel("|F| on the scope (N)")
    fig.tight_layout()
    return _save(fig, path)
