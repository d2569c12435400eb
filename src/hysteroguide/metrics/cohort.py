"""`cohort_summary(items)`: median, quartiles, mean and SD of each metric over a cohort of attempts.

The seed paper reports "median ± SD" per group (agent: 50 episodes; experts); we give the quartiles and IQR as
well. NaNs (e.g. the execution time of a failed attempt) are left out metric by metric, and `n` counts the
values that remain, so the execution time is summarised over the successful attempts only.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np

from .attempt import METRIC_NAMES, AttemptMetrics


class MetricSummary(NamedTuple):
    median: float
    q25: float  # 25th percentile (numpy's default linear interpolation)
    q75: float  # 75th percentile
    iqr: float  # q75 − q25
    mean: float
    sd: float  # sample standard deviation (ddof=1); NaN for n < 2
    n: int  # finite values summarised

    def as_dict(self) -> dict[str, float | int]:
        return self._asdict()


def summarise(values: Sequence[float] | np.ndarray) -> MetricSummary:
    """Summary of the finite values among `values` (all fields NaN and n=0 when there are none)."""
    x = np.asarray(values, dtype=np.float64).ravel()
    x = x[np.isfinite(x)]
    if len(x) == 0:
        nan = float("nan")
        return MetricSummary(nan, nan, nan, nan, nan, nan, 0)
    q25, median, q75 = (float(q) for q in np.percentile(x, [25.0, 50.0, 75.0]))
    sd = float(np.std(x, ddof=1)) if len(x) > 1 else float("nan")
    return MetricSummary(median, q25, q75, q75 - q25, float(x.mean()), sd, len(x))


def _as_mapping(item: AttemptMetrics | Mapping[str, object], index: int) -> Mapping[str, object]:
    if isinstance(item, AttemptMetrics):
        return item.as_dict()
    if not isinstance(item, Mapping):
        raise ValueError(f"items[{index}] is a {type(item).__name__}: expected AttemptMetrics or a dict from as_dict()")
    missing = [name for name in (*METRIC_NAMES, "success") if name not in item]
    if missing:
        raise ValueError(f"items[{index}] lacks the metric(s) {', '.join(missing)}")
    return item


def _number(value: object) -> float:
    return float("nan") if value is None else float(value)  # None: a NaN that went through a JSON null


def cohort_summary(items: Sequence[AttemptMetrics | Mapping[str, object]]) -> dict[str, MetricSummary]:
    """{metric: MetricSummary} for every name in METRIC_NAMES, then "success_rate".

    "success_rate" summarises the 0/1 success indicators: its `mean` is the success rate and its `n` the number
    of attempts. ValueError if `items` is empty or an item is neither an AttemptMetrics nor a complete dict.
    """
    if len(items) == 0:
        raise ValueError("items is empty: cohort_summary needs at least one attempt's metrics")
    rows = [_as_mapping(item, i) for i, item in enumerate(items)]
    summary = {name: summarise([_number(row[name]) for row in rows]) for name in METRIC_NAMES}
    summary["success_rate"] = summarise([1.0 if row["success"] else 0.0 for row in rows])
    return summary


def paper_summary(items: Sequence[AttemptMetrics | Mapping[str, object]]) -> dict[str, object]:
    """The paper's four metrics as {name: {median, sd, iqr, q25, q75, n}}, plus ``success_rate``, ``n_trials``
    and ``tissue_failures`` (attempts that ended in a perforation or a false passage)."""
    from .attempt import PAPER_METRICS

    summary = cohort_summary(items)
    out: dict[str, object] = {k: {"median": summary[k].median, "sd": summary[k].sd, "iqr": summary[k].iqr,
                                  "q25": summary[k].q25, "q75": summary[k].q75, "n": summary[k].n}
                              for k in PAPER_METRICS}
    out["success_rate"] = summary["success_rate"].mean
    out["n_trials"] = len(items)
    out["tissue_failures"] = sum(bool(_as_mapping(item, i).get("tissue_failure", False))
                                 for i, item in enumerate(items))
    return out
