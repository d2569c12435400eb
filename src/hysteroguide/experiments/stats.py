"""Statistics of experiments over seeds: per-point summaries (median, mean, interquartile mean, a bootstrap band)
and, for a one-at-a-time sweep, which parameters change which metric.

**Which parameter changes a metric** (:func:`one_at_a_time`). For each swept parameter, its trials are those where
only it moved (its values, the base point included, times the seeds: 5 × 3 = 15 trials in
``examples/sweeps/reward-sensitivity.toml``). Per metric:

- **any change** across the values: the Kruskal-Wallis H on the trials' values, its p from 20 000 permutations of
  the values over the groups (exact enough at 3 seeds per group, where the χ² approximation is not); H is 0 and p 1
  when every trial has the same value (a success rate of 1.0 everywhere);
- **direction**: Spearman's ρ between log(parameter value) and the metric over the same trials, its permutation p,
  and a bootstrap 95 % CI of ρ (trials resampled);
- **the largest move**: the value whose mean over seeds is farthest from the base point's, the difference and
  its bootstrap 95 % CI (the seeds of each group resampled independently);
- **verdict**: ``changes`` where the Holm-adjusted Kruskal-Wallis p (over every parameter × metric tested in the
  sweep) is below 0.05, else ``no detectable change``. With 3 seeds a group this detects only large effects: the
  verdict says "not detected", never "no effect".

All resampling is seeded: the same rows give the same numbers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.stats import rankdata

ALPHA = 0.05  # the family-wise error rate of the sensitivity verdicts (Holm) [convention]
PERMUTATIONS = 20_000
BOOTSTRAP = 2000


def seed_stats(x: np.ndarray, rng: np.random.Generator) -> dict[str, float]:
    """Median, mean, interquartile mean and a bootstrap 95 % CI of the mean (2000 resamples) of values over seeds."""
    boot = rng.choice(x, size=(BOOTSTRAP, len(x)), replace=True).mean(axis=1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return {"median": float(np.median(x)), "mean": float(np.mean(x)), "iqm": iqm(x), "ci95_low": float(lo),
            "ci95_high": float(hi), "n": int(len(x))}


def iqm(x: np.ndarray) -> float:
    """Interquartile mean: the mean of the middle 50 % (rliable; Agarwal et al. 2021), by sorted-rank trimming
    of a quarter at each end (the plain mean below 4 values)."""
    x = np.sort(np.asarray(x, dtype=float))
    n = len(x)
    k = n // 4
    return float(np.mean(x[k:n - k])) if n >= 4 else float(np.mean(x))


def kruskal_h(values: np.ndarray, groups: np.ndarray) -> np.ndarray:
    """The Kruskal-Wallis H (tie-corrected) of ``values`` (…, n) split by ``groups`` (n,); 0 where all tie."""
    v = np.atleast_2d(np.asarray(values, dtype=float))
    n = v.shape[-1]
    r = rankdata(v, axis=-1)
    h = np.zeros(v.shape[0])
    for g in np.unique(groups):
        m = groups == g
        h += r[:, m].sum(axis=1) ** 2 / m.sum()
    h = 12.0 / (n * (n + 1)) * h - 3.0 * (n + 1)
    _, counts = np.unique(v[0], return_counts=True)  # ties are the same in every permutation of one sample
    tie = 1.0 - float(np.sum(counts ** 3 - counts)) / (n ** 3 - n)
    return h / tie if tie > 0 else np.zeros_like(h)


def kruskal_permutation(values: Sequence[float], groups: Sequence[Any], rng: np.random.Generator,
                        permutations: int = PERMUTATIONS) -> tuple[float, float]:
    """(H, permutation p) of a one-way layout; p = (1 + #{H* ≥ H}) / (1 + permutations)."""
    v = np.asarray(values, dtype=float)
    g = np.asarray(groups)
    h = float(kruskal_h(v, g)[0])
    if h <= 0:
        return 0.0, 1.0
    perm = np.argsort(rng.random((permutations, len(v))), axis=1)
    hs = kruskal_h(v[perm], g)
    return h, float((1 + np.sum(hs >= h - 1e-12)) / (1 + permutations))


def spearman(x: Sequence[float], y: Sequence[float]) -> float:
    """Spearman's ρ (nan when either side is constant)."""
    rx, ry = rankdata(x), rankdata(y)
    if np.ptp(rx) == 0 or np.ptp(ry) == 0:
        return math.nan
    return float(np.corrcoef(rx, ry)[0, 1])


def spearman_test(x: Sequence[float], y: Sequence[float], rng: np.random.Generator,
                  permutations: int = PERMUTATIONS) -> dict[str, float | None]:
    """ρ, its two-sided permutation p and a bootstrap 95 % CI (pairs resampled; resamples with a constant side
    are skipped). None where ρ is undefined."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    rho = spearman(x, y)
    if not math.isfinite(rho):
        return {"rho": None, "p": None, "ci95": None}
    ry = rankdata(y)
    rx = rankdata(x)
    perm = ry[np.argsort(rng.random((permutations, len(y))), axis=1)]
    rxc = rx - rx.mean()
    pc = perm - perm.mean(axis=1, keepdims=True)
    rhos = (pc @ rxc) / (np.linalg.norm(pc, axis=1) * np.linalg.norm(rxc))
    p = float((1 + np.sum(np.abs(rhos) >= abs(rho) - 1e-12)) / (1 + permutations))
    idx = rng.integers(0, len(x), size=(BOOTSTRAP, len(x)))
    boot = np.array([spearman(x[i], y[i]) for i in idx])
    boot = boot[np.isfinite(boot)]
    ci = [float(v) for v in np.percentile(boot, [2.5, 97.5])] if len(boot) else None
    return {"rho": rho, "p": p, "ci95": ci}


def diff_ci(a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> list[float]:
    """Bootstrap 95 % CI of mean(a) − mean(b), each group resampled on its own."""
    da = rng.choice(a, size=(BOOTSTRAP, len(a)), replace=True).mean(axis=1)
    db = rng.choice(b, size=(BOOTSTRAP, len(b)), replace=True).mean(axis=1)
    return [float(v) for v in np.percentile(da - db, [2.5, 97.5])]


def holm(p: Sequence[float]) -> list[float]:
    """Holm's step-down adjusted p-values (same order as given)."""
    p = np.asarray(p, dtype=float)
    order = np.argsort(p)
    m = len(p)
    adj = np.empty(m)
    running = 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (m - k) * p[i]))
        adj[i] = running
    return [float(v) for v in adj]


def one_at_a_time(baseline: dict[str, Any], parameters: Sequence[str], rows: list[dict[str, Any]],
                  metrics: Sequence[str], seed: int = 0) -> dict[str, Any]:
    """The sensitivity of each metric to each parameter of a one-at-a-time sweep (see the module docstring).

    ``rows``: the sweep's trial rows (``config``, ``status``, ``metrics``). Returns ``{"alpha", "method",
    "parameters": {param: {metric: {...}}}}``; a metric undefined in a trial (t_e without a success) is left
    out of that trial's tests, and reported in ``n_undefined``.
    """
    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    cells: list[tuple[str, str]] = []
    for p in parameters:
        matching = [r for r in rows if all(r["config"][q] == baseline[q] for q in parameters if q != p)]
        mine = [r for r in matching if r["status"] == "finished"]
        values = sorted({float(r["config"][p]) for r in matching})  # unfinished ones too (n = 0)
        out[p] = {}
        for m in metrics:
            pairs = [(float(r["config"][p]), r["metrics"].get(m)) for r in mine]
            defined = [(x, float(y)) for x, y in pairs if y is not None and math.isfinite(y)]
            xs = np.array([x for x, _ in defined])
            ys = np.array([y for _, y in defined])
            per_value = []
            for v in values:
                y = ys[xs == v]
                per_value.append({"value": v, **(seed_stats(y, rng) if len(y) else {"n": 0})})
            cell: dict[str, Any] = {"base_value": float(baseline[p]), "per_value": per_value, "n_trials": len(pairs),
                                    "n_undefined": len(pairs) - len(defined)}
            if len(defined) >= 3 and len(set(xs)) >= 2:
                h, p_kw = kruskal_permutation(ys, xs, rng)
                trend = spearman_test(np.log(xs) if xs.min() > 0 else xs, ys, rng)
                cell.update({"kruskal_h": h, "p_kruskal": p_kw, "spearman": trend})
                base = ys[xs == float(baseline[p])]
                others = [v for v in values if v != float(baseline[p]) and np.any(xs == v)]
                if len(base) and others:
                    far = max(others, key=lambda v: abs(ys[xs == v].mean() - base.mean()))
                    cell["largest_move"] = {"value": far, "diff": float(ys[xs == far].mean() - base.mean()),
                                            "ci95": diff_ci(ys[xs == far], base, rng),
                                            "base_mean": float(base.mean())}
                cells.append((p, m))
            out[p][m] = cell
    adjusted = holm([out[p][m]["p_kruskal"] for p, m in cells]) if cells else []
    for (p, m), adj in zip(cells, adjusted, strict=True):
        out[p][m]["p_kruskal_holm"] = adj
        out[p][m]["verdict"] = "changes" if adj < ALPHA else "no detectable change"
    for p in out:
        for m in out[p]:
            out[p][m].setdefault("verdict", "not testable")
    return {"alpha": ALPHA, "permutations": PERMUTATIONS, "bootstrap": BOOTSTRAP, "seed": seed,
            "method": "Kruskal-Wallis H across the parameter's values (permutation p, Holm over all cells); "
                      "Spearman rho against log(value) for the direction", "parameters": out}


def sensitivity_table(result: dict[str, Any], labels: dict[str, str] | None = None) -> str:
    """A Markdown table of :func:`one_at_a_time`: one row per parameter × metric."""
    labels = labels or {}
    lines = ["| parameter | metric | mean at each value (base in bold) | largest move vs base [95 % CI] | "
             "Spearman ρ [95 % CI] | p (KW, Holm) | verdict |", "|---|---|---|---|---|---|---|"]

    def fmt(v: float | None) -> str:
        return "–" if v is None or not math.isfinite(v) else f"{v:.3g}"

    for p, by_metric in result["parameters"].items():
        for m, c in by_metric.items():
            move = c.get("largest_move")
            means = []
            for e in c["per_value"]:
                s = f"{e['value']:g}: {fmt(e.get('mean'))}"
                means.append(f"**{s}**" if e["value"] == c["base_value"] else s)
            mv = "–" if move is None else (f"{move['diff']:+.3g} at {move['value']:g} "
                                           f"[{move['ci95'][0]:+.3g}, {move['ci95'][1]:+.3g}]")
            sp = c.get("spearman") or {}
            rho = "–" if sp.get("rho") is None else (f"{sp['rho']:+.2f} [{sp['ci95'][0]:+.2f}, {sp['ci95'][1]:+.2f}]"
                                                     if sp.get("ci95") else f"{sp['rho']:+.2f}")
            pk = "–" if c.get("p_kruskal_holm") is None else f"{c['p_kruskal_holm']:.3f}"
            undefined = f" ({c['n_undefined']} undefined)" if c["n_undefined"] else ""
            lines.append(f"| {p} | {labels.get(m, m)}{undefined} | {'; '.join(means)} | {mv} | {rho} | {pk} | "
                         f"{c['verdict']} |")
    return "\n".join(lines) + "\n"


__all__ = ["diff_ci", "holm", "iqm", "kruskal_h", "kruskal_permutation", "one_at_a_time", "seed_stats",
           "sensitivity_table", "spearman", "spearman_test"]
