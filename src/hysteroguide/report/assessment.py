"""The trainee's assessment page: one attempt against the expert cohort (from :func:`hysteroguide.instructor.assess`).

Figures (PNG, embedded): force over time coloured by zone, the step score, depth along the canal over time (a
hesitation shows as a plateau), and each metric against the cohort's interquartile range.
"""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .._io import write_text  # noqa: E402
from .figures import _save  # noqa: E402
from .html import CSS, _fmt, _img  # noqa: E402

ZONE_COLOURS = {"green": "#2e9e5b", "amber": "#e0a21b", "red": "#d2452c", "stop": "#7a1010"}
BAND_COLOURS = {"green": "#2e9e5b", "amber": "#e0a21b", "red": "#d2452c", "n/a": "#9aa3b2"}
METRIC_LABELS = {"max_force_N": ("max force F_max", "N"), "integral_force_Ns": ("integral force F_i", "N·s"),
                 "force_fft": ("force FFT 1–13 Hz", ""), "execution_time_s": ("execution time t_e", "s"),
                 "path_length_mm": ("path length", "mm"), "smoothness": ("smoothness (SPARC)", ""),
                 "idle_time_s": ("idle time", "s")}
CAUSES = {"force_n": "force", "force_rate_n_s": "force rising fast", "speed_mm_s": "tip speed",
          "offset_mm": "off the canal's centre", "heading_deg": "scope not aligned with the canal"}


def timeline_figure(assessment: dict[str, Any], path: str | Path) -> Path:
    s = assessment["series"]
    t = np.asarray(s["t_s"])
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    ax = axes[0]
    f = np.asarray(s["force_n"])
    for z, colour in ZONE_COLOURS.items():
        mask = np.array([zz == z for zz in s["zone"]])
        ax.scatter(t[mask], f[mask], s=4, color=colour, label=z)
    ax.plot(t, f, color="#1d2330", lw=0.5, alpha=0.4)
    ax.set_ylabel("|F| (N)")
    ax.legend(loc="upper right", ncol=4, fontsize=8, markerscale=3)
    axes[1].plot(t, s["score"], color="#3a5fa0", lw=1)
    for m in assessment["worst_moments"]:
        axes[1].axvline(m["t_s"], color="#d2452c", lw=0.8, ls="--")
    axes[1].set_ylim(-2, 102)
    axes[1].set_ylabel("step score")
    axes[2].plot(t, s["depth_mm"], color="#1d2330", lw=1)
    axes[2].set_ylabel("depth along the canal (mm)")
    axes[2].set_xlabel("time (s)")
    fig.tight_layout()
    return _save(fig, path)


def metric_bars(assessment: dict[str, Any], path: str | Path) -> Path:
    names = [n for n in METRIC_LABELS if n in assessment["metrics"]]
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 0.75 * len(names) + 0.6))
    for ax, name in zip(np.atleast_1d(axes), names, strict=True):
        m = assessment["metrics"][name]
        label, unit = METRIC_LABELS[name]
        if m["cohort_iqr"]:
            lo, hi = m["cohort_iqr"]
            ax.axvspan(lo, hi, color="#c9d3e3", label="experts' IQR")
            ax.axvline(m["cohort_median"], color="#5b6577", lw=1)
        if np.isfinite(m["value"]):
            ax.plot([m["value"]], [0], "o", color=BAND_COLOURS[m["band"]], ms=9)
        ax.set_yticks([])
        ax.set_title(f"{label}{f' ({unit})' if unit else ''}", fontsize=9, loc="left")
    fig.tight_layout()
    return _save(fig, path)


def render_assessment(assessment: dict[str, Any], figures: dict[str, Path], title: str) -> str:
    a = assessment
    rows = []
    for name, (label, unit) in METRIC_LABELS.items():
        if name not in a["metrics"]:
            continue
        m = a["metrics"][name]
        iqr = "–" if not m["cohort_iqr"] else f"{_fmt(m['cohort_iqr'][0])}–{_fmt(m['cohort_iqr'][1])}"
        rows.append(f"<tr><td>{label}{f' ({unit})' if unit else ''}</td><td>{_fmt(m['value'])}</td>"
                    f"<td>{_fmt(m['percentile'], 0)}</td><td style='color:{BAND_COLOURS[m['band']]}'><b>"
                    f"{m['band']}</b></td><td>{_fmt(m['cohort_median'])}</td><td>{iqr}</td></tr>")
    zones = " · ".join(f"{z} {_fmt(v, 1)} s" for z, v in a["force_zones_s"].items())
    worst = "".join(f"<li>at {_fmt(w['t_s'], 1)} s: score {_fmt(w['score'], 0)}, "
                    f"{html.escape(CAUSES.get(w['cause'], w['cause']))}</li>" for w in a["worst_moments"])
    tips = "".join(f"<li>{html.escape(t)}</li>" for t in a["tips"])
    notes = "".join(f"<li>{html.escape(n)}</li>" for n in a.get("notes", []))
    failure = a["outcome"] in ("perforation", "false_passage")
    head = ("success" if a["success"] else
            f"<span style='color:#a33a1f'>{html.escape(a['outcome'].replace('_', ' '))}</span>")
    figs = "".join(f"{_img(p, n)}" for n, p in figures.items())
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title><style>{CSS}</style></head><body>
<h1>{html.escape(title)}</h1>
<p class="sub">One attempt against the expert cohort (percentile: share of expert trials that did better; 100 = worse
than all)</p>
<div class="cards">
<div class="card"><b>{head}</b><span>outcome{' — a tissue failure' if failure else ''}</span></div>
<div class="card"><b>{a['red_events']['count']}</b><span>red spells (longest {_fmt(a['red_events']['longest_s'], 1)}
s)</span></div>
<div class="card"><b>{a['stop_events']['count']}</b><span>stop spells (≥ 5 N)</span></div>
</div>
<h2>Metrics</h2>
<table><tr><th>metric</th><th>you</th><th>percentile</th><th>band</th><th>experts' median</th><th>experts' IQR</th>
</tr>{''.join(rows)}</table>
<p>Time in each force zone: {zones}</p>
<h2>Three worst moments</h2><ol>{worst or '<li>none below the green band</li>'}</ol>
<h2>Tips</h2><ul>{tips}</ul>
<h2>Figures</h2>{figs}
<h2>Notes</h2><ul>{notes}</ul>
</body></html>
"""


def write_assessment_page(assessment: dict[str, Any], out: str | Path, title: str = "Assessment") -> Path:
    out = Path(out)
    figs = {"timeline": timeline_figure(assessment, out / "timeline.png"),
            "metrics": metric_bars(assessment, out / "metrics.png")}
    return write_text(out / "assessment.html", render_assessment(assessment, figs, title))
