"""The statistics of sweeps: Kruskal-Wallis H against scipy, permutation p-values, Spearman's ρ, Holm's adjustment,
and the one-at-a-time sensitivity verdicts on rows with a known answer."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats as sps

from hysteroguide.experiments.spec import parse_sweep
from hysteroguide.experiments.stats import (
    holm,
    kruskal_h,
    kruskal_permutation,
    one_at_a_time,
    sensitivity_table,
    spearman_test,
)


def test_kruskal_h_equals_scipys_with_and_without_ties():
    rng = np.random.default_rng(3)
    groups = np.repeat(np.arange(5), 3)
    for values in (rng.normal(size=15), np.round(rng.normal(size=15), 0), np.r_[np.ones(7), np.zeros(8)]):
        expected = sps.kruskal(*[values[groups == g] for g in range(5)]).statistic
        assert kruskal_h(values, groups)[0] == pytest.approx(expected, rel=1e-12)
    assert kruskal_h(np.ones(15), groups)[0] == 0.0


def test_permutation_p_of_separated_groups_and_of_ties():
    rng = np.random.default_rng(0)
    groups = np.repeat(np.arange(5), 3)
    h, p = kruskal_permutation(groups + 0.01 * np.arange(15), groups, rng)
    # the exact p of perfectly ordered groups of 3 is 5!·(3!)^5 / 15! ≈ 7e-8: only the +1 of the estimator remains
    assert h == pytest.approx(12 / (15 * 16) * 3 * sum((3 * g + 2) ** 2 for g in range(5)) - 3 * 16, rel=1e-9)
    assert p < 1e-3
    assert kruskal_permutation(np.ones(15), groups, rng) == (0.0, 1.0)
    noise = np.random.default_rng(5).normal(size=15)
    assert kruskal_permutation(noise, groups, rng)[1] > 0.05


def test_spearman_test_on_a_monotone_and_a_constant_relation():
    rng = np.random.default_rng(1)
    x = np.repeat([0.25, 0.5, 1.0, 1.5, 4.0], 3)
    t = spearman_test(np.log(x), -x ** 2 + 0.001 * np.arange(15), rng)
    assert t["rho"] == pytest.approx(sps.spearmanr(x, -x ** 2 + 0.001 * np.arange(15)).statistic)
    assert t["rho"] < -0.9 and t["p"] < 1e-3 and t["ci95"][1] < -0.8
    assert spearman_test(x, np.ones(15), rng) == {"rho": None, "p": None, "ci95": None}


def test_holm_adjustment_on_a_known_example():
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert holm([0.6, 0.2]) == pytest.approx([0.6, 0.4]) and holm([0.5, 0.9]) == [1.0, 1.0]


def test_one_at_a_time_finds_the_parameter_that_matters_and_not_the_others():
    spec = parse_sweep({"seeds": [0, 1, 2], "search": "one-at-a-time",
                        "parameters": {"reward.force": [0.5, 1.0, 2.0, 3.0, 8.0],
                                       "reward.time": [0.025, 0.05, 0.1, 0.15, 0.4]}})
    base = spec.baseline()
    noise = np.random.default_rng(7)
    rows = []
    for t in spec.trials():
        f = t.values["reward.force"]
        fi = 10.0 / f + 0.05 * noise.standard_normal()  # F_i falls with the force weight; time does nothing
        te = 2.0 + 0.3 * noise.standard_normal()
        rows.append({"config": t.values, "status": "finished",
                     "metrics": {"eval/success_rate": 1.0, "eval/integral_force_Ns": fi,
                                 "eval/execution_time_s": te if t.seed != 2 or f != 8.0 else None}})
    metrics = ["eval/success_rate", "eval/integral_force_Ns", "eval/execution_time_s"]
    s = one_at_a_time(base, list(spec.parameters), rows, metrics)
    force, time = s["parameters"]["reward.force"], s["parameters"]["reward.time"]
    assert force["eval/integral_force_Ns"]["verdict"] == "changes"
    assert force["eval/integral_force_Ns"]["spearman"]["rho"] < -0.9
    move = force["eval/integral_force_Ns"]["largest_move"]
    assert move["value"] == 0.5 and move["diff"] == pytest.approx(20 - 5, abs=0.2) and move["ci95"][0] > 14
    assert time["eval/integral_force_Ns"]["verdict"] == "no detectable change"
    assert force["eval/success_rate"]["kruskal_h"] == 0.0 and force["eval/success_rate"]["p_kruskal"] == 1.0
    assert force["eval/execution_time_s"]["n_undefined"] == 1  # undefined t_e: left out, counted
    assert [e["n"] for e in force["eval/execution_time_s"]["per_value"]] == [3, 3, 3, 3, 2]
    assert one_at_a_time(base, list(spec.parameters), rows, metrics) == s  # seeded: the same numbers again
    table = sensitivity_table(s)
    assert table.count("\n") == 2 + 2 * 3 and "| reward.force | eval/integral_force_Ns |" in table
    assert "**2: " in table  # the base value in bold
