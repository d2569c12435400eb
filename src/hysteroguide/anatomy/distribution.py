"""`AnatomyDistribution`: how the cervical canal varies between women, as one distribution per field.

Each field of :class:`~hysteroguide.anatomy.AnatomyParams` that the clinical sources describe is drawn from a
distribution over its sourced range; everything else (cavity, wall, tissue damping and friction, the mesh sizes
``target_*`` and ``n_checkpoints``) stays at the base parameters' value. Sources are abbreviated as in
``shared/reference/clinical-parameters.md``; tags as in :mod:`.params`: [S] stated by the source, [D] derived from
a sourced value, [E] our estimate / design choice.

==========================  =========================================================================  ======
field                       distribution                                                               source
==========================  =========================================================================  ======
flexion_angle_deg           retroflexed with p = 0.161; anteflexed: Normal(131.9, 22.9) on [90, 180];   S/S/E
                            retroflexed: Uniform(180, 210)
canal_length_mm             Normal(23, 7) on [12, 50]                                                   S/E
isthmus_length_mm           Uniform(8, 12), clipped to 0.6 x canal length (AnatomyParams' rule)          S/E
lumen diameters (3 fields)  three Uniform(3, 10) draws, sorted: internal os <= external os <= mid canal  S/E
stenosis_factor             p = 0.10 stenotic: the internal os narrowed to Uniform(1.5, 2.9) mm         E/S
cervix_outer_diameter_mm    Uniform(20, 30)                                                             S
version_deg                 retroverted with p = 0.152: Uniform(-20, -2); anteverted: Uniform(5, 30)    S/E
tortuosity_mm               tortuous with p = 0.82: Uniform(1, 4); otherwise Uniform(0, 0.5);           S/E
                            clipped to 0.5 x canal length / pi (a lateral slope <= 0.5)
external/internal os E      3 rho c^2 of shear-wave speeds Normal(2.70, 0.56) / Normal(3.70, 0.96) m/s,  D/E
                            correlation 0.5, each within +-2.5 SD
myometrium_young_kpa        Normal(6.38, 2.59) on [2.76, 11.31]                                         S
==========================  =========================================================================  ======

Correlations. The sources name associations only through covariates this model does not carry: stenosis is
commoner after menopause and in nulliparas (internal os), acute angulation commoner in nulliparas (21.3 % vs
9.3 %), the cervix stiffer after 50 and the lumen wider after births. None gives a joint distribution of the
fields themselves, so the fields are drawn independently, with two exceptions: the anatomical order of the lumen
(fusiform canal, narrowest at the internal os: Gray's text, Clark & Gupta [S]) and a positive correlation of the
two os stiffnesses (age raises the stiffness of the whole canal, 2.75 -> 5.05 m/s [S]; the coefficient 0.5 is
[E]). Version and flexion are independent for the same reason (no joint table in the sources) [E].

Every draw is validated by :class:`~hysteroguide.anatomy.AnatomyParams`. Truncated normals redraw until inside
their bounds; the isthmus and the stenosis factor are clipped to the limits AnatomyParams imposes, the
tortuosity to what gmsh meshes (documented at the fields); values are rounded (0.01 mm, 0.01°, 0.01 kPa;
stenosis 0.001) so bank files read cleanly. A draw AnatomyParams still refuses is drawn again (none does with
these distributions; the tests sample 10⁴).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .params import AnatomyError, AnatomyParams

_MAX_REDRAWS = 1000  # truncated-normal redraws before giving up (a bound far in the tail is a config error)


@dataclass(frozen=True)
class Uniform:
    lo: float
    hi: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lo) and math.isfinite(self.hi) and self.lo <= self.hi):
            raise AnatomyError(f"Uniform({self.lo}, {self.hi}) needs finite lo <= hi")

    def draw(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.lo, self.hi))

    def describe(self) -> str:
        return f"Uniform({self.lo:g}, {self.hi:g})"


@dataclass(frozen=True)
class TruncatedNormal:
    """Normal(mean, sd) restricted to [lo, hi] by redrawing (not clipping: no mass piles up at the bounds)."""

    mean: float
    sd: float
    lo: float
    hi: float

    def __post_init__(self) -> None:
        if not (self.sd > 0 and self.lo < self.hi and self.lo <= self.mean <= self.hi):
            raise AnatomyError(f"{self.describe()} needs sd > 0 and lo <= mean <= hi")

    def draw(self, rng: np.random.Generator) -> float:
        for _ in range(_MAX_REDRAWS):
            x = float(rng.normal(self.mean, self.sd))
            if self.lo <= x <= self.hi:
                return x
        raise AnatomyError(f"{self.describe()}: no draw inside the bounds in {_MAX_REDRAWS} tries")

    def describe(self) -> str:
        return f"Normal({self.mean:g}, {self.sd:g}) on [{self.lo:g}, {self.hi:g}]"


def _bernoulli(rng: np.random.Generator, p: float) -> bool:
    return bool(rng.random() < p)


@dataclass(frozen=True)
class AnatomyDistribution:
    """Per-field distributions of the anatomy over the sourced clinical ranges (see the module table)."""

    # --- flexion: anteflexed or retroflexed (uterocervical angle, 180° = straight, > 180° retroflexed) -----------
    p_retroflexed: float = 0.161  # TVUS n=914: retroflexed 147 (16.1 %) (Gynecol Surg 2009) [S]
    anteflexed_angle_deg: TruncatedNormal = TruncatedNormal(131.9, 22.9, 90.0, 180.0)
    # ^ anterior UCA 131.9 ± 22.9° (fertile, n=50, TVUS) [S]; 90° = the field's floor, 180° = straight [D]
    retroflexed_angle_deg: Uniform = Uniform(180.0, 210.0)
    # ^ no source gives the spread of retroflexion; Xholli 2024's middle class runs to 210°, the field's ceiling [E]
    # --- canal -----------------------------------------------------------------------------------------------
    canal_length_mm: TruncatedNormal = TruncatedNormal(23.0, 7.0, 12.0, 50.0)
    # ^ TVUS 2.3 ± 0.7 cm (PubMed 24170226) [S]; >= 5.0 cm is elongation (97.5th percentile) [S]; floor 12 mm: a
    #   shorter canal would be mostly isthmus [E]
    isthmus_length_mm: Uniform = Uniform(8.0, 12.0)
    # ^ "about 1 cm" (Mhaskar ch.1) [S] ± 2 mm [E]; clipped to 0.6 x canal length (AnatomyParams' limit)
    lumen_diameter_mm: Uniform = Uniform(3.0, 10.0)
    # ^ endocervical lumen 3-10 mm "depending on the individual and parity" (Mhaskar) [S]; uniform [E]. Three
    #   draws, sorted: internal os (narrowest: Clark & Gupta) <= external os <= mid canal (fusiform: Gray's) [S]
    p_stenosis: float = 0.10
    # ^ no prevalence in the sources; office hysteroscopy fails in 1-5 % for stenosis or pain [S], and milder
    #   stenoses that still pass are commoner, mainly postmenopausal [S]: 10 % [E]
    stenosed_os_diameter_mm: Uniform = Uniform(1.5, 2.9)
    # ^ stenosis = Hegar 2.5 mm (Baldauf 1996) / 3 mm (Mathevet) will not pass [S]; below ~1.5 mm a 1-2 mm probe
    #   fails (complete stenosis), not modelled [E]. The internal os only: where stenosis is commonest [S].
    #   stenosis_factor = 1 - d / internal_os_diameter_mm, clipped to AnatomyParams' 0.75 (d then >= 0.25 x os)
    cervix_outer_diameter_mm: Uniform = Uniform(20.0, 30.0)
    # ^ AP 20-25 mm, transverse 25-30 mm (Nott et al. 2016) [S]; the model's cervix is round, so both [D]
    # --- version: canal axis vs the vaginal approach (+ anterior) -------------------------------------------------
    p_retroverted: float = 0.152  # CT/MRI: retroverted 49/323 (15.2 %) (Appelbaum 2022) [S/D]
    anteverted_version_deg: Uniform = Uniform(5.0, 30.0)  # no sourced angle; centred near the default 15° [E]
    retroverted_version_deg: Uniform = Uniform(-20.0, -2.0)
    # ^ 89.8 % of retroverted cervices lie in line with the vagina (Appelbaum 2022) [S], so small angles [E]
    # --- tortuosity (lateral bow mid-canal) -----------------------------------------------------------------------
    p_tortuous: float = 0.82
    # ^ courses with a lateral turn: DRUS/DLUS 72 %, with DURS about 82 % (Shukla 2021) [S]
    tortuous_mm: Uniform = Uniform(1.0, 4.0)  # bow of a tortuous canal; 4 mm = the field's ceiling [E]
    straight_mm: Uniform = Uniform(0.0, 0.5)  # the rest: nearly straight [E]
    max_tortuosity_slope: float = 0.5
    # ^ the bow is clipped so its steepest lateral slope, pi x bow / canal length, stays <= 0.5 (27°) [E]: gmsh
    #   hung (> 14 min) on two short canals with slopes 0.69 and 0.82; 0.52 meshed in seconds
    # --- stiffness: Young's moduli E = 3 rho c^2 from shear-wave speeds ------------------------------------------
    external_os_speed_m_s: TruncatedNormal = TruncatedNormal(2.70, 0.56, 2.70 - 2.5 * 0.56, 2.70 + 2.5 * 0.56)
    # ^ SWE external os 2.52 ± 0.49 (anterior), 2.87 ± 0.63 m/s (posterior) (O'Hara 2018) [S]: mean of the two
    #   walls and pooled SD [D]; ±2.5 SD [E]
    internal_os_speed_m_s: TruncatedNormal = TruncatedNormal(3.70, 0.96, 3.70 - 2.5 * 0.96, 3.70 + 2.5 * 0.96)
    # ^ SWE internal os 3.29 ± 0.79, 4.10 ± 1.11 m/s (O'Hara 2018) [S]: mean and pooled SD [D]; ±2.5 SD [E]
    os_speed_correlation: float = 0.5
    # ^ stiffness rises with age along the whole canal (2.75 -> 5.05 m/s after 50) [S], so the two os move
    #   together; no source gives the coefficient [E]
    myometrium_young_kpa: TruncatedNormal = TruncatedNormal(6.38, 2.59, 2.76, 11.31)
    # ^ in-vivo SWE 6.38 ± 2.59 kPa, range 2.76-11.31 (n=27, PMC11196258) [S]

    def __post_init__(self) -> None:
        for name in ("p_retroflexed", "p_stenosis", "p_retroverted", "p_tortuous"):
            p = getattr(self, name)
            if not 0.0 <= p <= 1.0:
                raise AnatomyError(f"AnatomyDistribution.{name}={p!r} must be a probability in [0, 1]")
        if not -1.0 < self.os_speed_correlation < 1.0:
            raise AnatomyError(f"os_speed_correlation={self.os_speed_correlation!r} must be in (-1, 1)")

    # --- drawing ---------------------------------------------------------------------------------------------
    def sample(self, rng: np.random.Generator, base: AnatomyParams | None = None) -> AnatomyParams:
        """One anatomy: the drawn fields (:data:`DRAWN_FIELDS`) over ``base`` (default: the sourced defaults)."""
        base = base or AnatomyParams()
        for _ in range(_MAX_REDRAWS):
            try:
                return base.replace(**self._draw(rng, base))
            except AnatomyError:  # a combination AnatomyParams refuses: draw again (never seen; tested)
                continue
        raise AnatomyError(f"no valid anatomy in {_MAX_REDRAWS} draws: the distribution contradicts AnatomyParams")

    def _draw(self, rng: np.random.Generator, base: AnatomyParams) -> dict[str, float]:
        retroflexed = _bernoulli(rng, self.p_retroflexed)
        flexion = (self.retroflexed_angle_deg if retroflexed else self.anteflexed_angle_deg).draw(rng)
        canal = round(self.canal_length_mm.draw(rng), 2)
        isthmus = min(round(self.isthmus_length_mm.draw(rng), 2), math.floor(60.0 * canal) / 100.0)
        internal, external, mid = sorted(round(self.lumen_diameter_mm.draw(rng), 2) for _ in range(3))
        stenosis = 0.0
        if _bernoulli(rng, self.p_stenosis):
            narrowed = self.stenosed_os_diameter_mm.draw(rng)
            stenosis = min(max(round(1.0 - narrowed / internal, 3), 0.0), 0.75)
        outer = self.cervix_outer_diameter_mm.draw(rng)
        version = (self.retroverted_version_deg if _bernoulli(rng, self.p_retroverted)
                   else self.anteverted_version_deg).draw(rng)
        tortuosity = (self.tortuous_mm if _bernoulli(rng, self.p_tortuous) else self.straight_mm).draw(rng)
        tortuosity = min(round(tortuosity, 2), math.floor(100.0 * self.max_tortuosity_slope * canal / math.pi) / 100)
        c_ext, c_int = self._os_speeds(rng)
        rho = base.density_kg_m3
        return {
            "flexion_angle_deg": round(flexion, 2),
            "canal_length_mm": canal,
            "isthmus_length_mm": isthmus,
            "internal_os_diameter_mm": internal,
            "external_os_diameter_mm": external,
            "mid_canal_diameter_mm": mid,
            "stenosis_factor": stenosis,
            "cervix_outer_diameter_mm": round(outer, 2),
            "version_deg": round(version, 2),
            "tortuosity_mm": tortuosity,
            "external_os_young_kpa": round(3.0 * rho * c_ext**2 / 1e3, 2),  # E = 3 rho c^2 [D]
            "internal_os_young_kpa": round(3.0 * rho * c_int**2 / 1e3, 2),
            "myometrium_young_kpa": round(self.myometrium_young_kpa.draw(rng), 2),
        }

    def _os_speeds(self, rng: np.random.Generator) -> tuple[float, float]:
        """Correlated shear-wave speeds at the two os (a shared and an own standard normal each), each kept
        inside its truncation by redrawing the pair."""
        r = self.os_speed_correlation
        a, b = self.external_os_speed_m_s, self.internal_os_speed_m_s
        for _ in range(_MAX_REDRAWS):
            shared, z1, z2 = rng.standard_normal(3)
            sign = 1.0 if r >= 0 else -1.0
            u = math.sqrt(abs(r)) * shared + math.sqrt(1.0 - abs(r)) * z1
            v = sign * math.sqrt(abs(r)) * shared + math.sqrt(1.0 - abs(r)) * z2
            c1, c2 = a.mean + a.sd * u, b.mean + b.sd * v
            if a.lo <= c1 <= a.hi and b.lo <= c2 <= b.hi:
                return float(c1), float(c2)
        raise AnatomyError("os shear-wave speeds: no pair inside the truncation")

    # --- description -----------------------------------------------------------------------------------------
    def describe(self) -> dict[str, str]:
        """Field -> its distribution, in words (written into every bank.json)."""
        flex = (f"retroflexed with p={self.p_retroflexed:g}: {self.retroflexed_angle_deg.describe()}; "
                f"anteflexed: {self.anteflexed_angle_deg.describe()}")
        lumen = f"three {self.lumen_diameter_mm.describe()} draws sorted: internal os <= external os <= mid canal"
        return {
            "flexion_angle_deg": flex,
            "canal_length_mm": self.canal_length_mm.describe(),
            "isthmus_length_mm": f"{self.isthmus_length_mm.describe()}, clipped to 0.6 x canal_length_mm",
            "internal_os_diameter_mm": lumen,
            "external_os_diameter_mm": lumen,
            "mid_canal_diameter_mm": lumen,
            "stenosis_factor": (f"stenotic with p={self.p_stenosis:g}: the internal os narrowed to "
                                f"{self.stenosed_os_diameter_mm.describe()} mm (factor clipped to 0.75); else 0"),
            "cervix_outer_diameter_mm": self.cervix_outer_diameter_mm.describe(),
            "version_deg": (f"retroverted with p={self.p_retroverted:g}: {self.retroverted_version_deg.describe()}; "
                            f"anteverted: {self.anteverted_version_deg.describe()}"),
            "tortuosity_mm": (f"tortuous with p={self.p_tortuous:g}: {self.tortuous_mm.describe()}; "
                              f"else {self.straight_mm.describe()}; clipped to {self.max_tortuosity_slope:g} x "
                              "canal_length_mm / pi"),
            "external_os_young_kpa": (f"3 rho c^2, c ~ {self.external_os_speed_m_s.describe()} m/s, "
                                      f"correlation {self.os_speed_correlation:g} with the internal os"),
            "internal_os_young_kpa": f"3 rho c^2, c ~ {self.internal_os_speed_m_s.describe()} m/s",
            "myometrium_young_kpa": self.myometrium_young_kpa.describe(),
            "other fields": "the base parameters' values (mesh sizes target_* and n_checkpoints included)",
        }

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


DRAWN_FIELDS = frozenset({
    "flexion_angle_deg", "canal_length_mm", "isthmus_length_mm", "internal_os_diameter_mm",
    "external_os_diameter_mm", "mid_canal_diameter_mm", "stenosis_factor", "cervix_outer_diameter_mm",
    "version_deg", "tortuosity_mm", "external_os_young_kpa", "internal_os_young_kpa", "myometrium_young_kpa",
})
"""The fields :meth:`AnatomyDistribution.sample` draws; every other field comes from the base parameters."""
