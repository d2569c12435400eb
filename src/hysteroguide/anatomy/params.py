"""`AnatomyParams`: the parametric uterus and cervical canal, with sourced defaults and validated ranges.

Lengths are in millimetres and angles in degrees here because this is the edge a clinician edits (TOML files,
the CLI); everything downstream converts to SI once, in :mod:`hysteroguide.anatomy.geometry`.

Sources are abbreviated as in ``shared/reference/clinical-parameters.md`` (tags: [S] stated by the source,
[D] derived from a sourced value, [E] our estimate / design choice).
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any


class AnatomyError(ValueError):
    """A parameter of the anatomy is outside its allowed range, or an anatomy file cannot be read."""


def _range(lo: float, hi: float, doc: str, *, lo_open: bool = False, hi_open: bool = False) -> Any:
    """Dataclass field metadata: the allowed range and a one-line doc (with its source)."""
    return {"range": (lo, hi), "lo_open": lo_open, "hi_open": hi_open, "doc": doc}


@dataclass(frozen=True)
class AnatomyParams:
    """Geometry, tissue and mesh-resolution parameters of one patient's cervix and uterus.

    Frame (world, metres once built): origin at the centre of the external os; x points into the patient along
    the vaginal approach of the scope; z is anterior (towards the bladder); y = z × x.
    """

    # --- cervical canal -----------------------------------------------------------------------------------
    canal_length_mm: float = field(
        default=28.0,
        metadata=_range(10.0, 60.0, "external to internal os; anatomic 2.8 ± 1.1 cm (PubMed 24170226) [S]"),
    )
    external_os_diameter_mm: float = field(
        default=5.0,
        metadata=_range(2.0, 12.0, "resting lumen at the external os; 4-5 mm (seed paper), 3-10 mm (Mhaskar) [S]"),
    )
    mid_canal_diameter_mm: float = field(
        default=5.5,
        metadata=_range(2.0, 12.0, "fusiform (spindle) canal, widest mid-canal (Gray's text; Mhaskar) [S/E]"),
    )
    internal_os_diameter_mm: float = field(
        default=4.0,
        metadata=_range(1.0, 12.0, "narrowest, blocks ~4 mm sheaths (Clark & Gupta) [S]"),
    )
    isthmus_length_mm: float = field(
        default=10.0,
        metadata=_range(2.0, 20.0, "isthmus ~1 cm, ends at the internal os (Mhaskar ch.1) [S]"),
    )
    stenosis_factor: float = field(
        default=0.0,
        metadata=_range(0.0, 0.75, "fractional narrowing of the internal os (stenosis: Hegar 2.5-3 mm fails) [E]"),
    )
    cervix_outer_diameter_mm: float = field(
        default=25.0,
        metadata=_range(12.0, 45.0, "AP 20-25 mm, transverse 25-30 mm (Nott et al. 2016) [S]"),
    )
    tortuosity_mm: float = field(
        default=1.5,
        metadata=_range(0.0, 4.0, "lateral bow mid-canal; the course is tortuous in most women (Shukla 2021) [S/E]"),
    )
    # --- angles ---------------------------------------------------------------------------------------------
    flexion_angle_deg: float = field(
        default=132.0,
        metadata=_range(
            90.0, 210.0, "uterocervical angle, 180 = straight, <180 anteflexed; 131.9 ± 22.9° (fertile) [S]"
        ),
    )
    version_deg: float = field(
        default=15.0,
        metadata=_range(-45.0, 45.0, "canal axis vs the vaginal approach, + anterior (retroverted <0) [E]"),
    )
    # --- uterine body ---------------------------------------------------------------------------------------
    cavity_length_mm: float = field(
        default=38.0,
        metadata=_range(15.0, 80.0, "endometrial cavity 3.70-4.25 cm (Canteiro 2010) [S]"),
    )
    cavity_width_mm: float = field(
        default=27.0,
        metadata=_range(10.0, 50.0, "fundal width 27 mm nulliparous (Obstet Gynecol 2010) [S]"),
    )
    cavity_depth_mm: float = field(
        default=10.0,
        metadata=_range(3.0, 40.0, "AP of the distended cavity; 6.3-38.2 mm (Goldstuck 2018) [S range, E value]"),
    )
    wall_thickness_mm: float = field(
        default=10.0,
        metadata=_range(
            3.0, 30.0, "myometrium; 'typical' uterus 7.6 x 4.5 x 3 cm gives ~10 mm [D]; Mhaskar ~2 cm [S]"
        ),
    )
    # --- tissue -------------------------------------------------------------------------------------------
    external_os_young_kpa: float = field(
        default=22.0,
        metadata=_range(1.0, 500.0, "SWE 2.52-2.87 m/s -> E = 3 rho c^2 = 19-25 kPa (O'Hara 2018) [D]"),
    )
    internal_os_young_kpa: float = field(
        default=40.0,
        metadata=_range(1.0, 500.0, "SWE 3.29-4.10 m/s -> 32-50 kPa; internal os stiffer (O'Hara 2018) [D]"),
    )
    myometrium_young_kpa: float = field(
        default=6.4,
        metadata=_range(0.5, 500.0, "in-vivo SWE 6.38 ± 2.59 kPa (PMC11196258) [S]"),
    )
    poisson_ratio: float = field(
        default=0.45,
        metadata=_range(0.0, 0.49, "SOFA soft-tissue scenes 0.45; near-incompressible tissue [S/E]"),
    )
    density_kg_m3: float = field(
        default=1000.0,
        metadata=_range(500.0, 2000.0, "soft tissue ~1000 kg/m^3 (as used for E = 3 rho c^2) [S]"),
    )
    loss_tangent: float = field(
        default=0.4,
        metadata=_range(0.0, 2.0, "cervix tan(delta) 0.35-0.45 at 1 Hz (Ultrason Imaging 2010) [S]"),
    )
    damping_reference_hz: float = field(
        default=1.0,
        metadata=_range(0.1, 20.0, "frequency at which the Rayleigh damping matches loss_tangent [E]"),
    )
    friction_coefficient: float = field(
        default=0.08,
        metadata=_range(0.0, 1.0, "Coulomb mu, central 0.08 of U(0.03, 0.15): GI mucosa 0.0004-0.09 and a lubricated "
                                  "colonoscope 0.09 below, unlubricated needle-tissue 0.12-0.34 above "
                                  "(tissue-viscoelasticity.md §4.2) [E]"),
    )
    friction_speed_exponent: float = field(
        default=0.0,
        metadata=_range(-1.0, 1.0, "sensitivity option mu(v) = mu (v / 5 mm/s)^m clipped to [0.5, 2] mu; 0 = rate-"
                                   "independent (default); m ~ U(-0.1, 0.3), sign not established for mucosa "
                                   "(tissue-viscoelasticity.md §2, §4.2) [E]"),
    )
    cervix_support_kpa_per_mm: float = field(
        default=0.5,
        metadata=_range(
            0.0, 20.0, "parametrium/ligaments holding the supravaginal cervix: ~5 kPa tissue over ~10 mm [E]"
        ),
    )
    corpus_support_kpa_per_mm: float = field(
        default=0.1,
        metadata=_range(0.0, 10.0, "organs around the mobile corpus (bladder, bowel): ~1 kPa over ~10 mm [E]"),
    )
    cervix_failure_force_n: float = field(
        default=10.0,
        metadata=_range(
            5.0, 30.0, "tip force that opens a false passage in the cervix: ~0.5 MPa under the 2.5 mm tip vs"
            " 0.40 MPa the internal os resists in balloon dilation (Trials 2015) [D/E]"
        ),
    )
    corpus_failure_force_n: float = field(
        default=15.0,
        metadata=_range(
            5.0, 60.0, "tip force that perforates the corpus: inserters 12-14 N did not, a sound at"
            " 17.9 ± 7.6 N did (Duncan 2021); 20-54 N in review (Goldstuck 2014) [S/E]"
        ),
    )
    # --- meshes and checkpoints ------------------------------------------------------------------------------
    target_tetrahedra: int = field(
        default=2900,
        metadata=_range(200, 50000, "mechanical mesh size; the paper's model had 2873 tetrahedra [S]"),
    )
    target_collision_triangles: int = field(
        default=3000,
        metadata=_range(200, 50000, "lumen collision surface; the paper's had 3000 triangles [S]"),
    )
    target_visual_faces: int = field(
        default=29000,
        metadata=_range(500, 400000, "visual surface; the paper's had 28910 faces [S]"),
    )
    n_checkpoints: int = field(
        default=5,
        metadata=_range(2, 20, "checkpoints along the path: n-1 inside the canal, the last inside the cavity [E]"),
    )

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise AnatomyError(f"{f.name}={value!r} must be a number")
            if not math.isfinite(float(value)):
                raise AnatomyError(f"{f.name}={value!r} must be finite")
            if f.type == "int" and int(value) != value:
                raise AnatomyError(f"{f.name}={value!r} must be an integer")
            meta = f.metadata
            lo, hi = meta["range"]
            if value < lo or value > hi:
                raise AnatomyError(f"{f.name}={value:g} must be in [{lo:g}, {hi:g}]")
        # Relations between fields.
        if self.internal_os_diameter_mm > min(self.external_os_diameter_mm, self.mid_canal_diameter_mm):
            raise AnatomyError(
                f"internal_os_diameter_mm={self.internal_os_diameter_mm:g} must be the narrowest part of the canal "
                f"(<= external_os_diameter_mm={self.external_os_diameter_mm:g} and "
                f"mid_canal_diameter_mm={self.mid_canal_diameter_mm:g})"
            )
        widest_lumen = max(self.external_os_diameter_mm, self.mid_canal_diameter_mm)
        max_lumen = self.cervix_outer_diameter_mm - 2 * MIN_CERVICAL_WALL_MM
        if widest_lumen > max_lumen:
            raise AnatomyError(
                f"lumen diameter {widest_lumen:g} mm must be in (0, {max_lumen:g}] mm: the cervical wall "
                f"(cervix_outer_diameter_mm={self.cervix_outer_diameter_mm:g}) must stay >= "
                f"{MIN_CERVICAL_WALL_MM:g} mm thick"
            )
        if self.isthmus_length_mm > 0.6 * self.canal_length_mm:
            raise AnatomyError(
                f"isthmus_length_mm={self.isthmus_length_mm:g} must be in [2, {0.6 * self.canal_length_mm:g}] "
                f"(at most 60 % of canal_length_mm={self.canal_length_mm:g})"
            )
        if self.cavity_width_mm + 2 * self.wall_thickness_mm < self.cervix_outer_diameter_mm:
            raise AnatomyError(
                f"cavity_width_mm + 2*wall_thickness_mm = {self.cavity_width_mm + 2 * self.wall_thickness_mm:g} "
                f"must be >= cervix_outer_diameter_mm={self.cervix_outer_diameter_mm:g} (the corpus holds the cervix)"
            )

    # --- derived quantities (SI) -------------------------------------------------------------------------
    @property
    def internal_os_effective_diameter_mm(self) -> float:
        """Internal-os diameter after stenosis."""
        return self.internal_os_diameter_mm * (1.0 - self.stenosis_factor)

    @property
    def rayleigh_stiffness_s(self) -> float:
        """Stiffness-proportional Rayleigh coefficient beta (s).

        A Kelvin-Voigt solid with C = beta K has a loss tangent tan(delta) = beta * omega; matching the measured
        cervical loss tangent at ``damping_reference_hz`` gives beta = tan(delta) / (2 pi f). With the defaults
        (0.4 at 1 Hz) beta = 0.064 s. This choice moves the contact force a lot (SPEC §2: beta 0.1 -> 2.7 N,
        0.01 -> 1.1 N at 45°), which is why it is tied to a measured tissue property rather than tuned.
        """
        return self.loss_tangent / (2.0 * math.pi * self.damping_reference_hz)

    def replace(self, **changes: Any) -> AnatomyParams:
        """A copy with some fields changed (validated again)."""
        unknown = set(changes) - {f.name for f in fields(self)}
        if unknown:
            raise AnatomyError(f"unknown anatomy field(s): {', '.join(sorted(unknown))}")
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, float | int]:
        return dataclasses.asdict(self)

    def geometry_dict(self) -> dict[str, float | int]:
        """The fields that shape the meshes (everything but :data:`TISSUE_FIELDS`)."""
        return {k: v for k, v in self.to_dict().items() if k not in TISSUE_FIELDS}

    def to_toml(self) -> str:
        """TOML text of these parameters, each with its allowed range and source as a comment."""
        lines = ["# hysteroguide anatomy (lengths mm, angles degrees, moduli kPa)", "[anatomy]"]
        for f in fields(self):
            lo, hi = f.metadata["range"]
            value = getattr(self, f.name)
            lines.append(f"# {f.metadata['doc']}; allowed [{lo:g}, {hi:g}]")
            lines.append(f"{f.name} = {value!r}")
        return "\n".join(lines) + "\n"

    @classmethod
    def field_docs(cls) -> dict[str, str]:
        return {f.name: f.metadata["doc"] for f in fields(cls)}

    @classmethod
    def from_dict(cls, data: dict[str, Any], *, source: str = "anatomy") -> AnatomyParams:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise AnatomyError(f"{source}: unknown field(s) {', '.join(unknown)}; allowed: {', '.join(sorted(known))}")
        try:
            return cls(**data)
        except AnatomyError as exc:
            raise AnatomyError(f"{source}: {exc}") from None

    @classmethod
    def from_toml(cls, path: str | Path) -> AnatomyParams:
        """Read ``[anatomy]`` (or top-level keys) from a TOML file."""
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text())
        except FileNotFoundError:
            raise AnatomyError(f"{path}: file not found") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise AnatomyError(f"{path}: not valid TOML ({exc})") from None
        data = data.get("anatomy", data)
        if not isinstance(data, dict):
            raise AnatomyError(f"{path}: [anatomy] must be a table")
        return cls.from_dict(data, source=str(path))


TISSUE_FIELDS = frozenset({
    "external_os_young_kpa", "internal_os_young_kpa", "myometrium_young_kpa", "poisson_ratio", "density_kg_m3",
    "loss_tangent", "damping_reference_hz", "friction_coefficient", "friction_speed_exponent",
    "cervix_support_kpa_per_mm",
    "corpus_support_kpa_per_mm", "cervix_failure_force_n", "corpus_failure_force_n",
})
"""Fields that change the tissue but not the geometry: meshes are shared across them."""

MIN_CERVICAL_WALL_MM = 3.0
"""Thinnest cervical wall we mesh (the stroma around the canal); below this the geometry is not a cervix [E]."""
