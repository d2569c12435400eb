"""Agent vs expert cohort on the paper's four metrics: summaries, Mann-Whitney U, effect size, who is better.

For every metric lower is better (less force, less force over time, less force oscillation, less time). The
execution time is compared over successful attempts only (a failed attempt has none); the force metrics over
all attempts. The effect size is the rank-biserial correlation r = 2 U_agent / (n_agent n_experts) - 1, in
[-1, 1]: -1 when every agent value is below every expert value, 0 when neither group tends lower.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from scipy.stats import mannwhitneyu

from ..metrics import LOWER_IS_BETTER, PAPER_METRICS, AttemptMetrics, paper_summary

PAPER_RESULTS = {  # seed paper, Results: median ± SD; agent 50 episodes (49 successes), experts 5 x 5 trials
    "agent": {"success_rate": 49 / 50, "max_force_N": (1.49, 0.15), "execution_time_s": (9.79, 1.79),
              "integral_force_Ns": (5.37, 1.05), "force_fft": (471.11, 168.22)},
    "experts": {"success_rate": 1.0, "max_force_N": (1.32, 0.79), "execution_time_s": (18.98, 19.31),
                "integral_force_Ns": (14.29, 11.59), "force_fft": (826.84, 1672.70)},
}


def mann_whitney(a: Sequence[float], b: Sequence[float]) -> dict[str, float]:
    """Two-sided Mann-Whitney U of ``a`` vs ``b`` (finite values), U of ``a``, p-value and rank-biserial r."""
    x = np.asarray(a, dtype=float)
    y = np.asarray(b, dtype=float)
    x, y = x[np.isfinite(x)], y[np.isfinite(y)]
    if len(x) == 0 or len(y) == 0:
        return {"u": float("nan"), "p_value": float("nan"), "effect_size": float("nan"), "n_a": len(x),
                "n_b": len(y)}
    res = mannwhitneyu(x, y, alternative="two-sided")
    u = float(res.statistic)
    return {"u": u, "p_value": float(res.pvalue), "effect_size": 2.0 * u / (len(x) * len(y)) - 1.0,
            "n_a": len(x), "n_b": len(y)}


def _values(items: Sequence[AttemptMetrics | Mapping[str, Any]], name: str) -> list[float]:
    out = []
    for m in items:
        d = m.as_dict() if isinstance(m, AttemptMetrics) else m
        v = d[name]
        out.append(float("nan") if v is None else float(v))
    return out


def compare_cohorts(agent: Sequence[AttemptMetrics | Mapping[str, Any]],
                    experts: Sequence[AttemptMetrics | Mapping[str, Any]]) -> dict[str, Any]:
    """``agent`` and ``experts`` summaries, a per-metric ``comparison`` and ``wins`` (metrics the agent's median
    is better on), with the paper's own figures under ``paper``."""
    if not agent or not experts:
        raise ValueError("compare_cohorts needs at least one agent attempt and one expert attempt")
    sa, se = paper_summary(agent), paper_summary(experts)
    comparison = {}
    for name in PAPER_METRICS:
        test = mann_whitney(_values(agent, name), _values(experts, name))
        ma, me = sa[name]["median"], se[name]["median"]
        lower = LOWER_IS_BETTER[name]
        if not (np.isfinite(ma) and np.isfinite(me)) or ma == me:
            better = "tie"
        else:
            better = "agent" if (ma < me) == lower else "experts"
        comparison[name] = {**test, "better": better,
                            "relative_difference": (ma - me) / me if np.isfinite(ma) and me else float("nan")}
    wins = sum(1 for c in comparison.values() if c["better"] == "agent")
    paper = {who: {k: ({"median": v[0], "sd": v[1]} if isinstance(v, tuple) else v) for k, v in block.items()}
             for who, block in PAPER_RESULTS.items()}
    return {"agent": sa, "experts": se, "comparison": comparison, "wins": wins, "paper": paper,
            "paper_wins": 3}
