"""How hard one anatomy is to pass: a score in [0, 1] from its parameters, a stratum and two clinical flags.

The score is a weighted sum of four components, each scaled to [0, 1] between a sourced "no difficulty" and a
sourced "difficult" anchor (clipped outside them):

=============  ======  ===================================================================================
component      weight  0 ... 1
=============  ======  ===================================================================================
bend           0.35    deviation of the uterocervical angle from straight, |180° - angle|, over 0 ... 90°
                       (90° = the largest deviation AnatomyParams allows; embryo transfer is harder past
                       60° = 0.67 here, Sallam 2002 [S])
lumen          0.35    narrowest lumen d vs the scope diameter D (5 mm): (D - d) / (D - 2.5 mm), 0 when the
                       scope fits, 1 at 2.5 mm, where a Hegar 2.5 dilator will not pass (Baldauf 1996) [S]
tortuosity     0.15    lateral bow over 0 ... 4 mm (the field's range) [E]
stiffness      0.15    internal-os Young's modulus over 32.5 ... 76.5 kPa: 3 rho c^2 of the internal-os mean
                       3.29 m/s (O'Hara 2018) and of the canal after age 50, 5.05 m/s [D]
=============  ======  ===================================================================================

The weights are ours [E]: the angle and the lumen are what clinicians name as the obstacles (severe flexion and
stenosis raise perforation risk [S, UpToDate mirror]); tortuosity and stiffness modulate. They are not yet fitted
to outcomes; the expert cohort's success per stratum (issue 14, later part) is the check.

Strata: ``easy`` below :data:`EASY_BELOW`, ``hard`` from :data:`HARD_FROM`, ``medium`` between, with two
clinical overrides: a retroflexed or a stenotic anatomy is at least ``medium``, one that is both is ``hard``
(the retroflexed, stenotic canal is where trainees need help). The thresholds are the terciles of the score under
:class:`~hysteroguide.anatomy.distribution.AnatomyDistribution` (2·10⁴ draws, seed 0: 0.330 and 0.477), rounded
and frozen here so a bank's strata do not move when the distribution is edited.

Flags: ``retroflexed`` when the angle exceeds 180° (the convention of the non-pregnant UCA, Xholli 2024 [S]);
``stenotic`` when the internal os after stenosis is below 3 mm (a Hegar 3 mm fails, Mathevet [S]);
``retroverted`` when the version angle is negative (AnatomyParams' convention).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from .params import AnatomyError, AnatomyParams

Stratum = Literal["easy", "medium", "hard"]
STRATA: tuple[Stratum, ...] = ("easy", "medium", "hard")

SCOPE_DIAMETER_MM = 5.0
"""The scope's outer diameter: ``ScopeParams.outer_diameter_m`` (physics/types.py), the 5 mm diagnostic sheath
(Bradley, obgynkey) [S]. Repeated here because ``anatomy`` may not import ``physics`` (DESIGN.md); a test keeps
the two equal."""

BEND_FULL_DEG = 90.0  # the largest deviation from straight in AnatomyParams' range (90-210°) [D]
LUMEN_BLOCKED_MM = 2.5  # Hegar 2.5 mm will not pass: stenosis (Baldauf 1996) [S]
TORTUOSITY_FULL_MM = 4.0  # the field's ceiling [E]
STIFFNESS_SOFT_KPA = 32.5  # 3 rho c^2, c = 3.29 m/s internal os anterior (O'Hara 2018) [D]
STIFFNESS_HARD_KPA = 76.5  # 3 rho c^2, c = 5.05 m/s canal after age 50 [D]
WEIGHTS = {"bend": 0.35, "lumen": 0.35, "tortuosity": 0.15, "stiffness": 0.15}  # [E], sum 1
EASY_BELOW = 0.33  # tercile of the score under AnatomyDistribution() [D]
HARD_FROM = 0.48  # tercile of the score under AnatomyDistribution() [D]
STENOSIS_DIAMETER_MM = 3.0  # Hegar 3 mm fails: stenotic (Mathevet) [S]


def _unit(x: float) -> float:
    return min(max(x, 0.0), 1.0)


@dataclass(frozen=True)
class Difficulty:
    """The difficulty of one anatomy: score, its components, stratum and flags."""

    score: float
    bend: float
    lumen: float
    tortuosity: float
    stiffness: float
    narrowest_lumen_mm: float
    stratum: Stratum
    retroflexed: bool
    stenotic: bool
    retroverted: bool

    def to_dict(self) -> dict[str, float | str | bool]:
        return {
            "score": round(self.score, 4), "stratum": self.stratum, "retroflexed": self.retroflexed,
            "stenotic": self.stenotic, "retroverted": self.retroverted,
            "components": {k: round(getattr(self, k), 4) for k in WEIGHTS},
            "narrowest_lumen_mm": round(self.narrowest_lumen_mm, 3),
        }


def stratum_of(score: float, *, retroflexed: bool, stenotic: bool) -> Stratum:
    """The stratum of a score, with the clinical overrides (see the module docstring)."""
    level = 0 if score < EASY_BELOW else (2 if score >= HARD_FROM else 1)
    if retroflexed or stenotic:
        level = max(level, 1)
    if retroflexed and stenotic:
        level = 2
    return STRATA[level]


def difficulty(params: AnatomyParams, scope_diameter_mm: float = SCOPE_DIAMETER_MM) -> Difficulty:
    """The documented difficulty of ``params`` for a rigid scope of ``scope_diameter_mm``."""
    if not scope_diameter_mm > LUMEN_BLOCKED_MM:
        raise AnatomyError(f"scope_diameter_mm={scope_diameter_mm:g} must exceed {LUMEN_BLOCKED_MM:g} mm")
    narrowest = min(params.external_os_diameter_mm, params.mid_canal_diameter_mm,
                    params.internal_os_effective_diameter_mm)
    parts = {
        "bend": _unit(abs(180.0 - params.flexion_angle_deg) / BEND_FULL_DEG),
        "lumen": _unit((scope_diameter_mm - narrowest) / (scope_diameter_mm - LUMEN_BLOCKED_MM)),
        "tortuosity": _unit(params.tortuosity_mm / TORTUOSITY_FULL_MM),
        "stiffness": _unit((params.internal_os_young_kpa - STIFFNESS_SOFT_KPA)
                           / (STIFFNESS_HARD_KPA - STIFFNESS_SOFT_KPA)),
    }
    score = sum(WEIGHTS[k] * v for k, v in parts.items())
    retroflexed = params.flexion_angle_deg > 180.0
    stenotic = params.internal_os_effective_diameter_mm < STENOSIS_DIAMETER_MM
    return Difficulty(score=score, **parts, narrowest_lumen_mm=narrowest,
                      stratum=stratum_of(score, retroflexed=retroflexed, stenotic=stenotic),
                      retroflexed=retroflexed, stenotic=stenotic, retroverted=params.version_deg < 0)
