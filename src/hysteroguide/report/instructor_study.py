"""The instructor study's report: one self-contained HTML page with box plots per arm and the paired changes.

``write_study_report(results, out_dir)`` reads the contents of the study's ``results.json`` (every attempt's row
under ``attempts``) and writes ``report.html`` with its figure embedded (``study_boxplots.png`` is written beside
it as well).
"""

from __future__ import annotations

import html
import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .._io import write_text  # noqa: E402
from .figures import METRIC_LABELS, _save  # noqa: E402
from .html import CSS, _fmt, _img, _p  # noqa: E402

ARM_COLORS = {"none": "#7f7f7f", "direction": "#1f77b4", "force": "#2ca02c", "full": "#d62728", "sham": "#9467bd",
              "oracle": "#8c564b", "experts": "#ff7f0e"}
ARM_TEXT = {"none": "no cues (baseline)", "direction": "direction arrow only", "force": "force light only",
            "full": "full instructor (light, arrow, messages)", "sham": "sham: random arrow, light shuffled in time",
            "oracle": "oracle: the agent's action through the same latency and gain",
            "experts": "expert cohort (reference, not paired)"}


def study_boxplots(results: dict[str, Any], path: str | Path) -> Path:
    """One box plot per metric, one box per arm (every novice a dot), the expert cohort beside them."""
    arms = [a for a in results["arms"] if a != "experts"]
    rows = results["attempts"]
    expert_values = results.get("expert_values", {})
    fig, axes = plt.subplots(1, 4, figsize=(15, 4.4), dpi=110)
    rng = np.random.default_rng(0)  # jitter of the dots only
    for ax, name in zip(axes, METRIC_LABELS, strict=True):
        labels = [*arms, "experts"]
        data = [np.asarray([r[name] for r in rows if r["arm"] == a and r[name] is not None
                            and np.isfinite(r[name])], dtype=float) for a in arms]
        data.append(np.asarray([v for v in expert_values.get(name, []) if np.isfinite(v)], dtype=float))
        bp = ax.boxplot(data, tick_labels=labels, widths=0.6, patch_artist=True, showfliers=False)
        for patch, a in zip(bp["boxes"], labels, strict=True):
            patch.set_facecolor(ARM_COLORS.get(a, "#cccccc"))
            patch.set_alpha(0.35)
        for med in bp["medians"]:
            med.set_color("k")
        for k, (vals, a) in enumerate(zip(data, labels, strict=True)):
            ax.scatter(k + 1 + rng.uniform(-0.15, 0.15, len(vals)), vals, s=8, color=ARM_COLORS.get(a, "k"),
                       alpha=0.8, zorder=3)
        ax.set_title(METRIC_LABELS[name], fontsize=9)
        ax.tick_params(axis="x", labelrotation=45, labelsize=8)
        ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


def _pct(c: dict[str, Any] | None) -> str:
    if not c or c.get("median_pct") is None or not math.isfinite(c["median_pct"]):
        return "–"
    lo, hi = c["ci95"]
    return f"{c['median_pct']:+.1f} % [{lo:+.1f}, {hi:+.1f}]"


def _change_rows(arms: dict[str, Any], key: str, metrics: list[str]) -> list[str]:
    """One table row per arm that has ``key`` (change_vs_none / change_vs_sham): % change, CI, p and r."""
    rows = []
    for arm, b in arms.items():
        if arm == "none" or not b.get(key):
            continue
        c = b[key]
        cells = "".join(f"<td>{_pct(c.get(m))}<br><span class='note'>p = {_p(c.get(m, {}).get('p', math.nan))}, "
                        f"r = {_fmt(c.get(m, {}).get('rank_biserial', math.nan))}</span></td>" for m in metrics)
        rows.append(f"<tr><td><b>{arm}</b></td>{cells}</tr>")
    return rows


def render_study(results: dict[str, Any], figure: Path, info: dict[str, Any]) -> str:
    arms = results["arms"]
    metrics = list(METRIC_LABELS)
    head = "".join(f"<th>{html.escape(METRIC_LABELS[m])}</th>" for m in metrics)
    rows = []
    for arm, b in arms.items():
        med = "".join(f"<td>{_fmt(b['median'].get(m))}</td>" for m in metrics)
        rows.append(f"<tr><td><b>{arm}</b> <span class='note'>{html.escape(ARM_TEXT.get(arm, ''))}</span></td>"
                    f"<td>{b.get('n', '–')}</td><td>{_fmt(100 * b['success_rate'], 0)} %</td>{med}</tr>")
    changes = _change_rows(arms, "change_vs_none", metrics)
    vs_sham = _change_rows(arms, "change_vs_sham", metrics)
    sham_table = "" if not vs_sham else f"""<h2>Paired change against the sham</h2>
<p class="note">The same statistics against the sham attempt of the same novice. The sham shows the paired no-cue
trial's own arrows and light episodes at random times: what is left here is the information in the cues, not the
act of showing them.</p>
<table><tr><th>arm</th>{head}</tr>{''.join(vs_sham)}</table>"""
    goal_rows = []
    for name, g in results.get("goals", {}).items():
        if isinstance(g, dict):
            fig = (_pct(g) if "median_pct" in g else
                   f"full {_fmt(100 * g['full'], 0)} % vs none {_fmt(100 * g['none'], 0)} %")
            verdict = "<span class='win'>met</span>" if g.get("met") else "<span class='loss'>missed</span>"
        else:
            fig, verdict = _fmt(g), ""
        goal_rows.append(f"<tr><td>{html.escape(name)}</td><td>{fig}</td><td>{verdict}</td></tr>")
    info_rows = "".join(f"<tr><td>{html.escape(str(k))}</td><td>{html.escape(str(v))}</td></tr>"
                        for k, v in info.items())
    held = "held-out novice seeds" if results.get("held_out") else "<b>tuning</b> seeds (not a result)"
    return f"""<!doctype html><html><head><meta charset="utf-8"><title>hysteroguide: instructor study</title>
<style>{CSS}</style></head><body>
<h1>The virtual instructor on simulated novices</h1>
<p class="sub">{results['n_novices']} novices on {held}, paired across {len(arms) - 1} arms; the expert cohort as
reference. Guided performance under an assumed cue-following model — not learning.</p>
<h2>Arms: medians</h2>
<table><tr><th>arm</th><th>n</th><th>success</th>{head}</tr>{''.join(rows)}</table>
<h2>Paired change against no cues</h2>
<p class="note">Median over novices of 100·(arm − none)/none with its bootstrap 95 % CI; p: Wilcoxon
signed-rank; r: matched-pairs rank-biserial (negative: the arm lower). t<sub>e</sub> over novices who succeeded in
both attempts. The expert row is unpaired (Mann-Whitney, medians).</p>
<table><tr><th>arm</th>{head}</tr>{''.join(changes)}</table>
{sham_table}
<h2>Goals (§4.7 of the evidence document)</h2>
<table><tr><th>goal</th><th>measured</th><th></th></tr>{''.join(goal_rows)}</table>
<h2>Box plots</h2>
{_img(figure, "box plots per arm")}
<h2>How to read this</h2>
<p>The novices are synthetic: the experts' motion model with novice traits (§3 mapping), calibrated to published
novice/expert ratios from other endoscopies; the cue-following model (latency, compliance, gain, misreading,
habituation, load) is an assumption with parameters from basic reaction-time and motor-correction studies
(§4.6). The study measures how good the cues are for such a follower; it says nothing about learning, which
needs a human study with no-cue retention trials. The oracle is the agent's own action followed on every step
with the same latency and gain: an upper bound of following, not a cue a person could see.</p>
<h2>Run</h2><table>{info_rows}</table>
</body></html>
"""


def write_study_report(results: dict[str, Any], out: str | Path, info: dict[str, Any] | None = None) -> Path:
    out = Path(out)
    fig = study_boxplots(results, out / "study_boxplots.png")
    return write_text(out / "report.html", render_study(results, fig, info or {}))
