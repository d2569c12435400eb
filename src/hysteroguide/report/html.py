"""The self-contained HTML report: agent vs expert cohort, figures embedded, numbers from ``results.json``."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path
from typing import Any

from .._io import write_text

NAMES = {"max_force_N": ("Max force F<sub>max</sub>", "N"),
         "integral_force_Ns": ("Integral force F<sub>i</sub>", "N·s"),
         "force_fft": ("Force FFT energy 1–13 Hz, F<sub>FFT</sub>", ""),
         "execution_time_s": ("Execution time t<sub>e</sub>", "s")}

CSS = """
body{font-family:-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1.2em;
color:#1d2330;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.2em;margin-top:1.8em;border-bottom:1px solid #dde2ea;
padding-bottom:.2em}.sub{color:#5b6577;margin-top:0}
.cards{display:flex;gap:1em;flex-wrap:wrap;margin:1.2em 0}.card{flex:1;min-width:180px;background:#f4f6fa;
border-radius:8px;padding:.8em 1em}.card b{display:block;font-size:1.5em}.card span{color:#5b6577;font-size:.9em}
table{border-collapse:collapse;width:100%;font-size:.92em;margin:.6em 0}th,td{padding:.4em .6em;
border-bottom:1px solid #e4e8ef;text-align:right}th:first-child,td:first-child{text-align:left}
th{background:#f4f6fa;font-weight:600}.win{color:#12733a;font-weight:600}.loss{color:#a33a1f;font-weight:600}
img{max-width:100%;border:1px solid #e4e8ef;border-radius:6px;margin:.4em 0}.note{color:#5b6577;font-size:.9em}
code{background:#f4f6fa;padding:0 .25em;border-radius:3px}
"""


def _fmt(v: Any, digits: int = 2) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    if isinstance(v, float):
        if abs(v) >= 100:
            return f"{v:.0f}"
        return f"{v:.{digits}f}"
    return html.escape(str(v))


def _p(v: float) -> str:
    if v is None or not math.isfinite(v):
        return "–"
    return f"{v:.1e}" if v < 1e-3 else f"{v:.3f}"


def _img(path: Path, alt: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'


def render_report(results: dict[str, Any], figures: dict[str, Path], info: dict[str, Any]) -> str:
    """HTML text of the report. ``results``: the comparison (see ``compare_cohorts``); ``figures``: name -> PNG
    path (``boxplots``, ``force_profiles``, ``reward_curve``); ``info``: run facts shown at the end."""
    a, e, cmp_, paper = results["agent"], results["experts"], results["comparison"], results["paper"]
    wins = results["wins"]
    na, ne = a["n_trials"], e["n_trials"]
    sa, se = round(a["success_rate"] * na), round(e["success_rate"] * ne)
    rows = []
    for key, (label, unit) in NAMES.items():
        c = cmp_[key]
        cls = "win" if c["better"] == "agent" else ("loss" if c["better"] == "experts" else "")
        who = {"agent": "agent", "experts": "experts", "tie": "tie"}[c["better"]]
        u = f" ({unit})" if unit else ""
        rows.append(
            f"<tr><td>{label}{u}</td><td>{_fmt(a[key]['median'])} ± {_fmt(a[key]['sd'])}</td>"
            f"<td>{_fmt(a[key]['iqr'])}</td><td>{_fmt(e[key]['median'])} ± {_fmt(e[key]['sd'])}</td>"
            f"<td>{_fmt(e[key]['iqr'])}</td><td>{_p(c['p_value'])}</td><td>{_fmt(c['effect_size'])}</td>"
            f"<td class='{cls}'>{who}</td><td>{_fmt(paper['agent'][key]['median'])} ± "
            f"{_fmt(paper['agent'][key]['sd'])}</td><td>{_fmt(paper['experts'][key]['median'])} ± "
            f"{_fmt(paper['experts'][key]['sd'])}</td></tr>")
    verdict = (f"The agent's median is better than the expert cohort's on <b>{wins} of 4</b> metrics "
               f"(the paper's agent: 3 of 4, it lost on max force).")
    if a["success_rate"] < e["success_rate"]:
        verdict += (" <b>Caution:</b> the agent fails more often than the experts, and a failed attempt can show "
                    "little force simply because it never got far; read the force metrics with its success rate.")
    figs = []
    captions = {
        "boxplots": "Box plots of the four metrics, agent vs expert cohort (boxes: quartiles; dots: attempts). "
                    "The paper's Fig. “results”.",
        "force_profiles": "Force magnitude on the scope over time for randomly sampled agent and expert attempts. "
                          "The paper's force-profile figure.",
        "reward_curve": "Episode reward over training episodes (the paper's reward figure), with the rolling "
                        "success rate.",
    }
    for name in ("boxplots", "force_profiles", "reward_curve"):
        if name in figures:
            figs.append(f"<h2>{html.escape(name.replace('_', ' ').capitalize())}</h2>"
                        f"{_img(figures[name], name)}<p class='note'>{captions[name]}</p>")
    info_rows = "".join(f"<tr><td>{html.escape(str(k))}</td><td>{_fmt(v)}</td></tr>" for k, v in info.items())
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>hysteroguide — agent vs experts</title>
<style>{CSS}</style></head><body>
<h1>Passage of the cervical canal: SAC agent vs expert cohort</h1>
<p class="sub">hysteroguide reproduction of the seed paper's results on the simulated default anatomy</p>
<div class="cards">
<div class="card"><b>{sa}/{na}</b><span>agent successes (paper: 49/50)</span></div>
<div class="card"><b>{se}/{ne}</b><span>expert-cohort successes</span></div>
<div class="card"><b>{a.get("tissue_failures", 0)} / {e.get("tissue_failures", 0)}</b><span>perforations and false
passages: agent / experts</span></div>
<div class="card"><b>{wins} / 4</b><span>metrics on which the agent is better (paper: 3/4)</span></div>
<div class="card"><b>{_fmt(a['execution_time_s']['median'])} s</b><span>agent median execution time
(experts {_fmt(e['execution_time_s']['median'])} s)</span></div>
</div>
<p>{verdict} Lower is better for every metric. The p-values are two-sided Mann-Whitney U tests of the agent's
{na} episodes against the cohort's {ne} trials; the effect size is the rank-biserial correlation
(−1: every agent attempt below every expert attempt; 0: no tendency).</p>
<h2>Results</h2>
<table><tr><th>metric</th><th>agent median ± SD</th><th>agent IQR</th><th>experts median ± SD</th>
<th>experts IQR</th><th>p</th><th>effect r</th><th>better</th><th>paper agent</th><th>paper experts</th></tr>
{''.join(rows)}</table>
<p class="note">F<sub>max</sub> is the largest |F(t)|; F<sub>i</sub> = ∫|F|dt; F<sub>FFT</sub> is the sum of |rfft(|F|)|
over the 1–13 Hz bins of the 150 Hz force signal; t<sub>e</sub> runs from the start of the attempt to success
and is compared over successful attempts only.</p>
{''.join(figs)}
<h2>How to read this</h2>
<p>The expert cohort is <b>synthetic</b>: five parameterised human-motion models (minimum-jerk submovements,
8–12 Hz tremor, pauses at the internal os, force regulation by feel) calibrated to the paper's expert medians —
not recordings of clinicians. Forces come from our co-rotational FEM tissue model of a parametric uterus, not
from patients, so the absolute numbers describe this simulator; the comparison between agent and cohort is the
result. The agent acts at 30 Hz with at most 30 mm/s and 15°/s: the 6 mm approach and the canal take it at
least about 1.1 s, and a passage that fast loading the wall so little is a property of this tissue model, not
evidence that it would be safe in a patient. A failed attempt has no execution time; its forces still count.</p>
<h2>Run</h2><table>{info_rows}</table>
</body></html>
"""


def write_report(path: str | Path, results: dict[str, Any], figures: dict[str, Path], info: dict[str, Any]) -> Path:
    return write_text(path, render_report(results, figures, info))
