"""The five synthetic experts that stand in for the paper's five clinicians (5 × 5 trials).

The cohort is synthetic: no clinician recorded these. Each expert is a frozen :class:`ExpertStyle` whose
traits sit inside the sourced ranges (tremor 50-200 µm RMS at 8-12 Hz; hand speeds of mm/s; a pause at the
internal os) and whose mix was calibrated so that the cohort's medians of F_max, t_e and F_i fall within ±25 %
of the paper's experts (F_max 1.32 N, t_e 18.98 s, F_i 14.29 N·s) with a spread of the same character: consistent
hands and one slow, hesitant one (the paper's t_e SD was 19.3 s). ``hysteroguide demos stats`` prints the
comparison.

Recalibrated for the viscoelastic tissue and mu = 0.08 (issue 12): with the traits calibrated on the elastic
tissue, F_i fell to 9.41 N·s (−34 %), because the tissue relaxes during the pauses and slow advances; every
``aim_skill`` was lowered by 0.3 (more levering of the canal), which gives F_max 1.53 N (+16 %), t_e 23.13 s
(+22 %), F_i 11.23 N·s (−21 %) (README, "Expert demonstrations"). F_FFT (4.7× the paper's) is not a target: it is
dominated by the spectral leakage of the attempt's end force and by the in-band content of long trials
(``benchmarks/fft_leakage.py``).
"""

from __future__ import annotations

from .motion import ExpertStyle

EXPERTS: tuple[ExpertStyle, ...] = (
    ExpertStyle(
        name="steady",
        rationale="The textbook hand: moderate speed, few corrections, a deliberate pause at the internal os.",
        speed_mm_s=6.0, submovement_mm=5.0, corrective_probability=0.3, dwell_s=0.3, os_pause_s=2.5,
        hesitation_probability=0.05, hesitation_s=1.0, comfort_force_n=1.3, aim_skill=0.3,
        tremor_rms_um=80.0, tremor_hz=10.0,
    ),
    ExpertStyle(
        name="brisk",
        rationale="Experienced and quick: long submovements, short dwell, tolerates a little more force.",
        speed_mm_s=8.0, submovement_mm=7.0, corrective_probability=0.2, dwell_s=0.2, os_pause_s=2.0,
        hesitation_probability=0.02, hesitation_s=0.8, comfort_force_n=1.6, aim_skill=0.4,
        tremor_rms_um=60.0, tremor_hz=10.5,
    ),
    ExpertStyle(
        name="cautious",
        rationale="Gentle above all: backs off early, short submovements, a long pause at the internal os.",
        speed_mm_s=4.5, submovement_mm=3.5, corrective_probability=0.45, dwell_s=0.5, os_pause_s=4.0,
        hesitation_probability=0.1, hesitation_s=1.5, comfort_force_n=1.0, aim_skill=0.5,
        tremor_rms_um=100.0, tremor_hz=9.5,
    ),
    ExpertStyle(
        name="hesitant",
        rationale="Consistent but slow: frequent hesitations and corrections, the cohort's long trials.",
        speed_mm_s=3.0, submovement_mm=3.0, corrective_probability=0.6, dwell_s=0.8, os_pause_s=4.0,
        hesitation_probability=0.2, hesitation_s=2.0, comfort_force_n=1.1, aim_skill=0.2,
        tremor_rms_um=140.0, tremor_hz=9.0,
    ),
    ExpertStyle(
        name="tremulous",
        rationale="Average pace with a marked physiological tremor (upper end of 50-200 µm RMS).",
        speed_mm_s=6.0, submovement_mm=4.5, corrective_probability=0.35, dwell_s=0.4, os_pause_s=2.5,
        hesitation_probability=0.08, hesitation_s=1.2, comfort_force_n=1.3, aim_skill=0.25,
        tremor_rms_um=190.0, tremor_hz=11.0,
    ),
)


def expert_by_name(name: str) -> ExpertStyle:
    for e in EXPERTS:
        if e.name == name:
            return e
    raise KeyError(f"unknown expert {name!r}; the cohort is: {', '.join(e.name for e in EXPERTS)}")
