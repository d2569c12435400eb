"""The contact sheet of an anatomy bank split: every anatomy's mid-sagittal section in one grid, on one scale."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from .._io import write_with  # noqa: E402
from ..anatomy import Anatomy  # noqa: E402
from ..anatomy.sections import plane_section  # noqa: E402
from .figures import LUMEN, TISSUE  # noqa: E402

STRATUM_COLOURS = {"easy": "#2e7d32", "medium": "#e08a00", "hard": "#c62828"}


def contact_sheet(anatomies: Sequence[Anatomy], titles: Sequence[str], path: str | Path, *,
                  strata: Sequence[str] | None = None, heading: str = "", columns: int = 10) -> Path:
    """A grid of mid-sagittal sections (outer surface, lumen, centreline), each titled ``titles[i]`` and
    coloured by ``strata[i]``; all panels share one millimetre scale so the anatomies compare at a glance."""
    if len(titles) != len(anatomies) or (strata is not None and len(strata) != len(anatomies)):
        raise ValueError("contact_sheet needs one title (and stratum) per anatomy")
    n = max(1, len(anatomies))
    cols = min(columns, n)
    rows = math.ceil(n / cols)
    mm = 1e3
    sections = []
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for a in anatomies:
        tri = a.visual.triangles
        outer = plane_section(a.visual.vertices, tri[~a.visual_is_inner])[:, :, [0, 2]] * mm
        inner = plane_section(a.visual.vertices, tri[a.visual_is_inner])[:, :, [0, 2]] * mm
        _, c = a.centreline(100)
        sections.append((outer, inner, c[:, [0, 2]] * mm))
        for part in (outer.reshape(-1, 2), inner.reshape(-1, 2)):
            if len(part):
                lo, hi = np.minimum(lo, part.min(0)), np.maximum(hi, part.max(0))
    if not np.all(np.isfinite(lo)):
        lo, hi = np.array([-10.0, -40.0]), np.array([100.0, 60.0])
    pad = 3.0
    span = hi - lo + 2 * pad
    panel = 1.7
    fig, axes = plt.subplots(rows, cols, figsize=(panel * cols, panel * rows * span[1] / span[0] + 0.5 * rows + 0.6),
                             dpi=110, squeeze=False)
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= len(anatomies):
            continue
        outer, inner, centre = sections[k]
        ax.add_collection(LineCollection(outer, colors=TISSUE, linewidths=0.7))
        ax.add_collection(LineCollection(inner, colors=LUMEN, linewidths=0.8))
        ax.plot(centre[:, 0], centre[:, 1], "--", color="0.45", lw=0.5)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal")
        colour = STRATUM_COLOURS.get(strata[k], "k") if strata is not None else "k"
        ax.set_title(titles[k], fontsize=6.5, color=colour, pad=2)
    if heading:
        fig.suptitle(heading, fontsize=9)
    fig.tight_layout(pad=0.4, h_pad=0.3, w_pad=0.2)
    try:
        return write_with(path, lambda tmp: fig.savefig(tmp, format="png"))
    finally:
        plt.close(fig)
