"""Tissue failure as an event: a false passage in the cervix, a perforation of the corpus.

Without it, a scope pushed hard enough either stopped at a wall forever or (before issue 18) tunnelled through
it silently. Here failure is a physical criterion with sourced thresholds, checked every physics step
(``shared/reference/contact-no-tunnelling.md`` §5e):

- **tip force** (primary): the normal force on the tip hemisphere within 60° of the axis
  (:meth:`ContactSolution.tip_normal_force`) at or above the region's threshold for ``SUSTAIN_STEPS``
  consecutive steps (20 ms). Thresholds are tissue fields of :class:`~hysteroguide.anatomy.AnatomyParams`:
  cervix 10 N (≈ 0.5 MPa under a 2.5 mm-radius tip, against the 0.40 MPa the internal os resists during balloon
  dilation, Trials 2015), corpus 15 N (inserters at 12–14 N did not perforate fresh specimens, a metal sound at
  17.9 ± 7.6 N perforated all 16, Duncan et al. 2021).
- **inside tissue** (backstop): a point of the scope's distal 10 mm lies inside the deformed tetrahedra deeper
  than ``BACKSTOP_DEPTH_M`` (3 mm) for ``SUSTAIN_STEPS`` steps. The contact should never allow it; if it
  happens it is a failure of the wall, never a silent pass. Why 3 mm and not less: linear co-rotational
  tetrahedra at the contact invert under the tip (on the coarse portio face already at 1–2 N of tip force),
  and an inverted element folds over the scope. Measured: the tip centre then lies 2.3–2.45 mm "inside"
  tetrahedra while the collision surface stays outside the capsule (within its 0.2 mm tolerance) — a
  volume-mesh artefact, not a passage through tissue. With a 1.5 mm backstop, 8 of 12 approaches that
  missed the os ended on it, 5 of them at only 1.2–1.9 N of tip force.
- **axis crossing** (backstop): the scope axis crosses a collision triangle for ``SUSTAIN_STEPS`` steps.

Not a criterion: element crush. The design (§5b) suggests flagging V/V0 < 0.2 near the contact as failure, since
linear co-rotational tetrahedra offer no resistance to inversion and an inverted wall overlaps the scope
(measured on the straight ram into the bend of the default anatomy: elements at the tip inverted from ~4 N
total force on, and the tip centre then lay 2.3 mm inside inverted tetrahedra while no collision feature was
deeper than its tolerance). But the scripted passage of the stenotic extremes (internal os 1.0–1.6 mm dilated by
the 5 mm scope) inverts elements at 0.75–1.2 N of tip force, so the criterion would fail legitimate passages.
The smallest V/V0 at the contact is reported every step (``StepResult.min_volume_ratio``) instead; the
inside-tissue backstop catches an inverted wall that lets the scope through.

The region is where the tip is along the resting canal: up to the internal os (the ectocervix included) a
failure is a ``false_passage``, beyond it a ``perforation``. The event latches until the simulator is reset.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..anatomy import Anatomy

SUSTAIN_STEPS = 3  # 20 ms at 150 Hz: a sustained load, not one solver step [E] (design §5e)
BACKSTOP_DEPTH_M = 3.0e-3  # above the folded-mesh artefact (below), at the depth the goal names [E]
CRITERIA = ("tip_force", "inside_tissue", "axis_crossing")


@dataclass(frozen=True)
class TissueFailure:
    kind: str  # "false_passage" (cervix) or "perforation" (corpus)
    criterion: str  # "tip_force", "inside_tissue" or "axis_crossing"
    region: str  # "cervix" or "corpus"
    time_s: float
    tip_position_m: tuple[float, float, float]
    tip_force_n: float
    depth_m: float

    def to_dict(self) -> dict:
        return asdict(self)


class FailureMonitor:
    """Counts sustained over-threshold steps and raises one :class:`TissueFailure` per episode."""

    def __init__(self, anatomy: Anatomy) -> None:
        self.anatomy = anatomy
        p = anatomy.params
        self.threshold_n = {"cervix": float(p.cervix_failure_force_n), "corpus": float(p.corpus_failure_force_n)}
        self.reset()

    def reset(self) -> None:
        self.event: TissueFailure | None = None
        self._counts = {name: 0 for name in CRITERIA}

    def region(self, tip: np.ndarray) -> str:
        s, _ = self.anatomy.geometry.project(np.asarray(tip, dtype=float).reshape(1, 3))
        return "cervix" if s[0] <= self.anatomy.geometry.canal_length_m else "corpus"

    def update(self, time_s: float, tip: np.ndarray, tip_force_n: float, depth_m: float,
               crossings: int) -> TissueFailure | None:
        """Feed one physics step; returns the event on the step it fires (and keeps it in ``event``)."""
        if self.event is not None:
            return None
        hits = {"tip_force": tip_force_n >= min(self.threshold_n.values()), "inside_tissue": depth_m > BACKSTOP_DEPTH_M,
                "axis_crossing": crossings > 0}
        region = "cervix"
        if any(hits.values()):  # (projecting the tip costs ~25 µs: only when needed)
            region = self.region(tip)
            hits["tip_force"] = tip_force_n >= self.threshold_n[region]
        for name, hit in hits.items():
            self._counts[name] = self._counts[name] + 1 if hit else 0
        for name in CRITERIA:
            if self._counts[name] >= SUSTAIN_STEPS:
                kind = "false_passage" if region == "cervix" else "perforation"
                self.event = TissueFailure(kind, name, region, float(time_s),
                                           tuple(float(v) for v in tip), float(tip_force_n), float(depth_m))
                return self.event
        return None
