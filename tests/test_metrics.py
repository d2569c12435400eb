"""Numerics tier: the metrics of SPEC §6 on signals whose answer is known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hysteroguide.metrics import (
    FFT_SAMPLE_RATE_HZ,
    LOWER_IS_BETTER,
    METRIC_NAMES,
    AttemptMetrics,
    attempt_metrics,
    cohort_summary,
    force_metrics,
    idle_time_s,
    path_length_mm,
    sparc,
)
from hysteroguide.trajectory import Trajectory

FS = FFT_SAMPLE_RATE_HZ
N = 1500  # 10 s at 150 Hz: a whole number of periods of 5 Hz (50) and of 20 Hz (200), so no leakage
T = np.arange(N) / FS
F0, A = 1.0, 0.2  # constant force and ripple amplitude (N); F0 > A keeps |F| = F(t)


def ripple(freq_hz: float) -> np.ndarray:
    return F0 + A * np.sin(2 * np.pi * freq_hz * T)


# --- force -------------------------------------------------------------------------------------------------

def test_5hz_ripple_is_in_the_band_with_the_analytic_fft_magnitude():
    metrics = force_metrics(T, ripple(5.0))
    # rfft of A·sin over an integer number of periods: |X_k| = A·n/2 in the 5 Hz bin, 0 elsewhere; DC is out.
    assert metrics.force_fft == pytest.approx(A * N / 2, rel=1e-9)
    assert metrics.force_band_power == pytest.approx(A**2 / 2, rel=1e-3)


def test_20hz_ripple_is_outside_the_band():
    constant = force_metrics(T, np.full(N, F0))
    metrics = force_metrics(T, ripple(20.0))
    assert constant.force_fft == pytest.approx(0.0, abs=1e-9)
    assert metrics.force_fft == pytest.approx(constant.force_fft, abs=1e-9)
    assert metrics.force_band_power == pytest.approx(0.0, abs=1e-6 * A**2)


def test_band_edges_are_inclusive_at_1_and_13_hz_and_exclude_below_and_above():
    for freq_hz, inside in ((0.6, False), (1.0, True), (13.0, True), (13.8, False)):
        x = F0 + A * np.sin(2 * np.pi * freq_hz * T)  # all four are whole periods in 10 s
        assert force_metrics(T, x).force_fft == pytest.approx(A * N / 2 if inside else 0.0, abs=1e-9), freq_hz


def test_integral_of_a_constant_force_is_force_times_duration():
    t = np.linspace(0.0, 7.5, 901)
    assert force_metrics(t, np.full(len(t), 1.3)).integral_force_Ns == pytest.approx(1.3 * 7.5, rel=1e-12)


def test_max_force_is_the_single_spike():
    x = np.full(N, 0.4)
    x[717] = 2.9
    assert force_metrics(T, x).max_force_N == 2.9


def test_vector_force_uses_its_magnitude_and_scalar_force_its_absolute_value():
    vec = np.tile([3.0, 4.0, 0.0], (N, 1))
    metrics = force_metrics(T, vec)
    assert metrics.max_force_N == pytest.approx(5.0)
    assert metrics.integral_force_Ns == pytest.approx(5.0 * T[-1])
    assert force_metrics(T, np.full(N, -5.0)) == metrics


def test_300hz_and_150hz_samplings_of_one_signal_give_the_same_force_fft():
    def signal(t):
        return F0 + 0.3 * np.sin(2 * np.pi * 3.0 * t) + 0.1 * np.sin(2 * np.pi * 7.0 * t + 0.4)

    t150 = np.arange(1500) / 150.0
    t300 = np.arange(3000) / 300.0
    m150, m300 = force_metrics(t150, signal(t150)), force_metrics(t300, signal(t300))
    assert m300.force_fft == pytest.approx(m150.force_fft, rel=0.01)
    assert m300.force_band_power == pytest.approx(m150.force_band_power, rel=0.01)
    assert m300.integral_force_Ns == pytest.approx(m150.integral_force_Ns, rel=0.01)


def test_irregular_sampling_is_resampled_onto_150hz():
    rng = np.random.default_rng(0)
    t_end = (N - 1) / FS
    t = np.sort(np.concatenate([[0.0, t_end], rng.uniform(0.0, t_end, 5000)]))
    metrics = force_metrics(t, F0 + A * np.sin(2 * np.pi * 5.0 * t))
    # The 150 Hz grid from 0 to t_end is T again (N points, 50 whole periods): back to the analytic value, up to
    # the interpolation error that Σ|X_k| picks up over its 360 bins. Without resampling the 5002 samples would
    # read as a 1.5 Hz sine with F_FFT ≈ A·5002/2 ≈ 500.
    assert metrics.force_fft == pytest.approx(A * N / 2, rel=0.02)
    assert metrics.force_band_power == pytest.approx(A**2 / 2, rel=0.01)


@pytest.mark.parametrize(
    ("t", "force", "message"),
    [
        (T, np.ones((N, 2)), r"force must have shape \(n, 3\) or \(n,\), got \(1500, 2\)"),
        (T, np.ones(N - 1), "force has 1499 samples but t has 1500"),
        (T[:, None], np.ones(N), r"t must have shape \(n,\)"),
        (T, np.where(T > 3, np.nan, 1.0), "force contains non-finite"),
        (np.where(T > 3, np.inf, T), np.ones(N), "t contains non-finite"),
        (T[:1], np.ones(1), "t needs at least 2 samples"),
        (np.r_[0.0, 0.1, 0.1, 0.2], np.ones(4), "t must be strictly increasing"),
    ],
)
def test_force_metrics_rejects_bad_input_naming_the_argument(t, force, message):
    with pytest.raises(ValueError, match=message):
        force_metrics(t, force)


# --- motion ------------------------------------------------------------------------------------------------

def minimum_jerk_speed(n: int) -> np.ndarray:
    tau = np.linspace(0.0, 1.0, n)
    return 30 * tau**2 * (1 - tau) ** 2  # d/dτ of the minimum-jerk position 10τ³ − 15τ⁴ + 6τ⁵


def test_straight_10mm_move_has_path_length_10mm():
    t = np.linspace(0.0, 2.0, 301)
    tip = np.outer(minimum_jerk_speed(301).cumsum() / minimum_jerk_speed(301).sum(), [0.006, -0.008, 0.0])
    tip[0] = 0.0
    assert path_length_mm(t, tip) == pytest.approx(10.0, rel=1e-12)


def test_path_length_counts_going_back_and_forth():
    t = np.arange(3.0)
    tip = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.004], [0.0, 0.0, 0.0]])
    assert path_length_mm(t, tip) == pytest.approx(8.0)


def test_idle_time_of_a_2s_hold_in_5s_is_2s():
    t = np.arange(751) / FS  # 0 … 5 s
    z = np.where(t < 1.5, 0.005 * t, np.where(t < 3.5, 0.0075, 0.0075 + 0.005 * (t - 3.5)))  # hold 1.5–3.5 s
    tip = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    assert idle_time_s(t, tip) == pytest.approx(2.0, abs=1.5 / FS)
    assert idle_time_s(t, tip, speed_threshold_m_s=0.01) == pytest.approx(5.0)  # 5 mm/s is "idle" below 10 mm/s


def test_minimum_jerk_speed_profile_has_the_published_sparc():
    # Balasubramanian et al. 2015: a single minimum-jerk movement scores ≈ −1.4 to −1.6.
    for fs, duration_s in ((150.0, 1.0), (150.0, 3.0), (1000.0, 1.0)):
        assert -1.7 <= sparc(minimum_jerk_speed(int(duration_s * fs) + 1), fs) <= -1.35


def test_sparc_is_independent_of_amplitude_and_oscillation_makes_it_more_negative():
    fs = 150.0
    smooth = minimum_jerk_speed(151)
    t = np.arange(151) / fs
    assert sparc(0.004 * smooth, fs) == pytest.approx(sparc(smooth, fs), rel=1e-12)
    wobbly = smooth + 0.3 * np.sin(2 * np.pi * 4.0 * t) ** 2  # 8 Hz tremor-like ripple on the bell
    assert sparc(wobbly, fs) < sparc(smooth, fs) - 0.3


def test_sparc_of_no_movement_is_nan():
    assert math.isnan(sparc(np.zeros(100), 150.0))


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: sparc(np.ones((10, 2)), 150.0), r"speed must have shape \(n,\)"),
        (lambda: sparc(np.ones(10), 0.0), "fs=0.0 must be a positive"),
        (lambda: path_length_mm(np.arange(4.0), np.zeros((4, 2))), r"tip_m must have shape \(n, 3\)"),
        (lambda: path_length_mm(np.arange(4.0), np.zeros((5, 3))), "tip_m has 5 samples but t has 4"),
        (lambda: idle_time_s(np.arange(4.0), np.zeros((4, 3)), -1.0), "speed_threshold_m_s=-1.0"),
    ],
)
def test_motion_metrics_reject_bad_input_naming_the_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()


# --- attempt -----------------------------------------------------------------------------------------------

def make_trajectory(outcome: str, duration_s: float = 4.0, contact_s: float | None = 1.0) -> Trajectory:
    n = int(round(duration_s * FS)) + 1
    t = np.arange(n) / FS
    z = 0.03 * np.cumsum(minimum_jerk_speed(n)) / minimum_jerk_speed(n).sum()  # 30 mm straight advance
    tip = np.column_stack([np.zeros(n), np.zeros(n), z])
    force = np.zeros((n, 3))
    if contact_s is not None:
        force[t >= contact_s, 2] = -0.5  # the tissue pushes back on the scope
    return Trajectory(time_s=t, command_tip_m=tip, command_axis=np.tile([0.0, 0.0, 1.0], (n, 1)), tip_m=tip,
                      axis=np.tile([0.0, 0.0, 1.0], (n, 1)), force_n=force, checkpoint_index=np.zeros(n, np.int64),
                      action_time_s=t[::5], actions=np.zeros((len(t[::5]), 2)), outcome=outcome)


def test_attempt_metrics_of_a_successful_attempt():
    metrics = attempt_metrics(make_trajectory("success"))
    assert metrics.success is True
    assert metrics.execution_time_s == pytest.approx(4.0)
    assert metrics.time_from_first_contact_s == pytest.approx(3.0)
    assert metrics.max_force_N == pytest.approx(0.5)
    assert metrics.integral_force_Ns == pytest.approx(0.5 * 3.0, abs=0.5 / FS)  # the step's half-interval
    assert metrics.path_length_mm == pytest.approx(30.0, rel=1e-9)
    assert -1.7 <= metrics.smoothness <= -1.35
    assert metrics.n_steps == 601
    # Only the slow ends of the bell: speed 0.225·τ²(1−τ)² m/s < 1 mm/s for τ(1−τ) < 1/15, i.e. τ < 0.0718 at
    # each end of the 4 s move.
    assert metrics.idle_time_s == pytest.approx(2 * 4.0 * (1 - math.sqrt(1 - 4 / 15)) / 2, abs=2 / FS)


def test_failed_attempt_has_no_execution_time_and_no_contact_gives_nan():
    metrics = attempt_metrics(make_trajectory("unsafe_force", contact_s=None))
    assert metrics.success is False
    assert math.isnan(metrics.execution_time_s)
    assert math.isnan(metrics.time_from_first_contact_s)
    assert metrics.max_force_N == 0.0 and metrics.force_fft == 0.0


def test_as_dict_holds_every_metric_and_the_paper_metrics_are_lower_is_better():
    d = attempt_metrics(make_trajectory("success")).as_dict()
    assert list(d) == [*METRIC_NAMES[:6], "success", "tissue_failure", *METRIC_NAMES[6:]]
    assert set(LOWER_IS_BETTER) == {"max_force_N", "integral_force_Ns", "force_fft", "execution_time_s"}
    assert all(LOWER_IS_BETTER.values())


# --- cohort ------------------------------------------------------------------------------------------------

def fake_metrics(i: int, execution_time_s: float, success: bool) -> AttemptMetrics:
    return AttemptMetrics(max_force_N=1.0 + 0.1 * i, integral_force_Ns=5.0 * i, force_fft=100.0 * i**2,
                          force_band_power=0.01, execution_time_s=execution_time_s, time_from_first_contact_s=1.0,
                          success=success, tissue_failure=not success and i % 2 == 0, path_length_mm=40.0,
                          smoothness=-2.0 - i, idle_time_s=0.5, n_steps=100 + i)


def test_cohort_summary_matches_numpy_and_ignores_nans():
    times = [9.0, float("nan"), 12.5, 7.0, float("nan"), 20.0, 10.0]
    items = [fake_metrics(i, te, not math.isnan(te)) for i, te in enumerate(times)]
    summary = cohort_summary(items)
    assert list(summary) == [*METRIC_NAMES, "success_rate"]

    fft = np.array([100.0 * i**2 for i in range(7)])
    s = summary["force_fft"]
    assert (s.median, s.mean, s.n) == (pytest.approx(np.median(fft)), pytest.approx(fft.mean()), 7)
    assert s.sd == pytest.approx(np.std(fft, ddof=1))
    assert s.iqr == pytest.approx(np.percentile(fft, 75) - np.percentile(fft, 25))
    assert (s.q25, s.q75) == (pytest.approx(np.percentile(fft, 25)), pytest.approx(np.percentile(fft, 75)))

    te = summary["execution_time_s"]
    finite = np.array([9.0, 12.5, 7.0, 20.0, 10.0])
    assert te.n == 5
    assert te.median == pytest.approx(10.0)
    assert te.sd == pytest.approx(np.std(finite, ddof=1))
    assert summary["success_rate"].mean == pytest.approx(5 / 7)
    assert summary["success_rate"].n == 7


def test_cohort_summary_accepts_dicts_and_handles_all_nan_and_single_values():
    items = [fake_metrics(0, float("nan"), False).as_dict()]
    summary = cohort_summary(items)
    assert summary["execution_time_s"].n == 0 and math.isnan(summary["execution_time_s"].median)
    assert summary["max_force_N"].median == 1.0 and math.isnan(summary["max_force_N"].sd)
    assert summary["success_rate"].as_dict()["mean"] == 0.0


def test_cohort_summary_rejects_empty_and_incomplete_items():
    with pytest.raises(ValueError, match="items is empty"):
        cohort_summary([])
    incomplete = fake_metrics(0, 1.0, True).as_dict()
    del incomplete["force_fft"]
    with pytest.raises(ValueError, match=r"items\[0\] lacks the metric\(s\) force_fft"):
        cohort_summary([incomplete])


def test_paper_summary_counts_tissue_failures():
    from hysteroguide.metrics.cohort import paper_summary

    times = [9.0, float("nan"), 12.5, float("nan"), float("nan")]  # failures at i = 1, 3 (odd), 4 (even)
    items = [fake_metrics(i, te, not math.isnan(te)) for i, te in enumerate(times)]
    out = paper_summary(items)
    assert out["tissue_failures"] == 1 and out["n_trials"] == 5
    assert paper_summary([m.as_dict() for m in items])["tissue_failures"] == 1
