"""The instructor study's statistics: paired arms against the no-cue arm of the same novices, the expert cohort
as an independent group, and §4.7's goals (``shared/reference/instructor-evidence.md``) measured from them.

- :func:`paired_change`: the median over novices of 100 (x_arm − x_none) / x_none, its percentile bootstrap over
  novices, the two-sided Wilcoxon signed-rank p and the matched-pairs rank-biserial correlation;
- :func:`unpaired_change`: the same for an independent group (Mann-Whitney U, r = 2U/(n1 n2) − 1);
- :func:`summarise`: the ``arms`` block of a study's results.json from its attempt rows (t_e only over novices
  who succeeded in both attempts); :func:`goals`: each goal with its figure and whether it was met.

The arrow arms (direction, full) also get ``change_vs_sham``: the same paired change against the sham
attempt of the same novice. The sham holds the cues' number and kind but not their timing, so this is the part
of an arm's effect that is the information in its cues (the yoked sham itself helps the follower model's
novices: its mostly-forward arrows end their waits). Its bootstrap draws come from a generator of their own, so
adding it left every ``change_vs_none`` figure as it was.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.stats import mannwhitneyu, wilcoxon

from ..metrics import PAPER_METRICS

if TYPE_CHECKING:
    from .instructor_study import StudyConfig

BOOTSTRAP_RESAMPLES = 2000
# §4.7 goals [E]: full vs none
GOALS = {"integral_force_Ns": -30.0, "execution_time_s": -20.0, "max_force_N": 5.0, "sham_band_pct": 5.0}


def paired_change(none: Sequence[float], arm: Sequence[float], rng: np.random.Generator,
                  resamples: int = BOOTSTRAP_RESAMPLES) -> dict[str, Any]:
    """Median paired % change of ``arm`` against ``none`` with a bootstrap 95 % CI, Wilcoxon p, rank-biserial."""
    x, y = np.asarray(none, dtype=float), np.asarray(arm, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0)
    x, y = x[ok], y[ok]
    n = len(x)
    if n == 0:
        return {"median_pct": math.nan, "ci95": [math.nan, math.nan], "p": math.nan, "rank_biserial": math.nan,
                "n": 0}
    pct = 100.0 * (y - x) / x
    med = float(np.median(pct))
    boot = np.median(pct[rng.integers(0, n, size=(resamples, n))], axis=1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    d = y - x
    nz = d[d != 0]
    if len(nz) == 0:
        p, r = 1.0, 0.0
    else:
        p = float(wilcoxon(nz, zero_method="wilcox").pvalue) if len(nz) >= 1 else 1.0
        ranks = _ranks(np.abs(nz))
        w_pos, w_neg = float(ranks[nz > 0].sum()), float(ranks[nz < 0].sum())
        r = (w_pos - w_neg) / (w_pos + w_neg)
    return {"median_pct": med, "ci95": [float(lo), float(hi)], "p": p, "rank_biserial": float(r), "n": n}


def unpaired_change(none: Sequence[float], other: Sequence[float], rng: np.random.Generator,
                    resamples: int = BOOTSTRAP_RESAMPLES) -> dict[str, Any]:
    """% change of ``other``'s median against ``none``'s (independent groups): bootstrap CI, Mann-Whitney p and
    rank-biserial r = 2U/(n1 n2) − 1 (negative: ``other`` lower)."""
    x, y = np.asarray(none, dtype=float), np.asarray(other, dtype=float)
    x, y = x[np.isfinite(x)], y[np.isfinite(y)]
    if len(x) == 0 or len(y) == 0 or np.median(x) == 0:
        return {"median_pct": math.nan, "ci95": [math.nan, math.nan], "p": math.nan, "rank_biserial": math.nan,
                "n": 0, "paired": False}
    med = 100.0 * (np.median(y) - np.median(x)) / np.median(x)
    bx = np.median(x[rng.integers(0, len(x), size=(resamples, len(x)))], axis=1)
    by = np.median(y[rng.integers(0, len(y), size=(resamples, len(y)))], axis=1)
    lo, hi = np.percentile(100.0 * (by - bx) / bx, [2.5, 97.5])
    res = mannwhitneyu(y, x, alternative="two-sided")
    return {"median_pct": float(med), "ci95": [float(lo), float(hi)], "p": float(res.pvalue),
            "rank_biserial": float(2.0 * res.statistic / (len(x) * len(y)) - 1.0), "n": int(len(y)), "paired": False}


def _ranks(v: np.ndarray) -> np.ndarray:
    from scipy.stats import rankdata

    return rankdata(v)


def finite_median(values: Sequence[float]) -> float:
    """The median of the finite values (NaN when there is none)."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    return float(np.median(x)) if len(x) else math.nan


CUE_ARMS = ("direction", "full")  # the arms whose cues the sham holds (arrows; full: and the light)


def _paired_block(base: dict[int, dict[str, Any]], got: dict[int, dict[str, Any]], metrics: Sequence[str],
                  rng: np.random.Generator, resamples: int) -> dict[str, Any]:
    """paired_change of ``got`` against ``base`` per metric over the novices in both (t_e only where both
    attempts succeeded)."""
    idx = [i for i in sorted(base) if i in got]
    out = {}
    for k in metrics:
        keep = [i for i in idx if k != "execution_time_s" or (base[i]["success"] and got[i]["success"])]
        out[k] = paired_change([base[i][k] for i in keep], [got[i][k] for i in keep], rng, resamples)
    return out


def summarise(rows: list[dict[str, Any]], expert_metrics: list[Any], config: StudyConfig,
              metrics: Sequence[str] = (*PAPER_METRICS, "time_above_3n_s")) -> dict[str, Any]:
    """The ``arms`` block of results.json (and the goals) from every attempt's row."""
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, 0xB007]))
    by_arm: dict[str, dict[int, dict[str, Any]]] = {}
    for r in rows:
        by_arm.setdefault(r["arm"], {})[r["index"]] = r
    none = by_arm["none"]
    order = sorted(none)
    arms: dict[str, Any] = {}
    for arm in config.arms:
        got = by_arm.get(arm, {})
        paired = [i for i in order if i in got]
        block: dict[str, Any] = {
            "n": len(paired),
            "success_rate": float(np.mean([got[i]["success"] for i in paired])) if paired else math.nan,
            "median": {k: finite_median([got[i][k] for i in paired]) for k in metrics},
            "change_vs_none": {},
            "cue_episodes_per_min": finite_median([60.0 * got[i]["cue_episodes"] / max(got[i]["duration_s"], 1e-9)
                                             for i in paired]),
            "messages_per_5s": float(np.mean([5.0 * got[i]["messages"] / max(got[i]["duration_s"], 1e-9)
                                              for i in paired])) if paired else math.nan,
        }
        if arm != "none":
            block["change_vs_none"] = _paired_block(none, got, metrics, rng, config.bootstrap_resamples)
        arms[arm] = block
    sham = by_arm.get("sham", {})
    if sham and "sham" in config.arms:
        srng = np.random.default_rng(np.random.SeedSequence([config.seed, 0x5A4E]))
        for arm in CUE_ARMS:
            if arm in arms:
                arms[arm]["change_vs_sham"] = _paired_block(sham, by_arm.get(arm, {}), metrics, srng,
                                                            config.bootstrap_resamples)
    # the expert cohort (independent of the novices: unpaired)
    ex = {k: [float(getattr(m, k)) for m in expert_metrics] for k in PAPER_METRICS}
    arms["experts"] = {
        "n": len(expert_metrics), "success_rate": float(np.mean([m.success for m in expert_metrics])),
        "median": {k: finite_median(ex[k]) for k in PAPER_METRICS},
        "change_vs_none": {k: unpaired_change([none[i][k] for i in order], ex[k], rng, config.bootstrap_resamples)
                           for k in PAPER_METRICS},
    }
    return arms


def goals(arms: dict[str, Any]) -> dict[str, Any]:
    """§4.7's goals, measured: each with its figure and whether it was met."""
    out: dict[str, Any] = {}
    full = arms.get("full", {}).get("change_vs_none", {})
    none = arms["none"]
    if full:
        fi, te, fm = full["integral_force_Ns"], full["execution_time_s"], full["max_force_N"]
        out["full_integral_force_-30pct"] = {"median_pct": fi["median_pct"], "ci95": fi["ci95"],
                                             "met": bool(fi["median_pct"] <= GOALS["integral_force_Ns"])}
        out["full_execution_time_-20pct"] = {"median_pct": te["median_pct"], "ci95": te["ci95"],
                                             "met": bool(te["median_pct"] <= GOALS["execution_time_s"])}
        out["full_max_force_not_worse"] = {"median_pct": fm["median_pct"], "ci95": fm["ci95"],
                                           "met": bool(fm["median_pct"] <= GOALS["max_force_N"])}
        out["full_success_not_lower"] = {"full": arms["full"]["success_rate"], "none": none["success_rate"],
                                         "met": bool(arms["full"]["success_rate"] >= none["success_rate"])}
        ta = full.get("time_above_3n_s")
        if ta is not None:
            out["full_time_above_3N_-50pct"] = {"median_pct": ta["median_pct"], "ci95": ta["ci95"],
                                                "met": bool(np.isfinite(ta["median_pct"]) and ta["median_pct"] <= -50)}
        g_none, g_full = none["median"]["integral_force_Ns"], arms["full"]["median"]["integral_force_Ns"]
        g_exp = arms["experts"]["median"]["integral_force_Ns"]
        out["gap_closure_integral_force"] = ((g_none - g_full) / (g_none - g_exp)
                                             if np.isfinite(g_exp) and g_none != g_exp else math.nan)
    sham = arms.get("sham", {}).get("change_vs_none", {})
    if sham:
        band = GOALS["sham_band_pct"]
        for k in ("integral_force_Ns", "execution_time_s"):
            out[f"sham_{k}_within_5pct"] = {"median_pct": sham[k]["median_pct"], "ci95": sham[k]["ci95"],
                                            "met": bool(abs(sham[k]["median_pct"]) <= band)}
    return out
