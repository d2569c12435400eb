"""Tissue material models of the FEM: the elastic model as before, and a generalized-Maxwell (Prony-series)
viscoelastic model (issue 12; ``shared/reference/tissue-viscoelasticity.md``).

Relaxation modulus, normalised to the instantaneous modulus E0:

    E(t) = E0 [g_inf + sum_i g_i exp(-t / tau_i)],   g_inf + sum_i g_i = 1.

The anatomy's Young's moduli stay the calibrated ones and are read as **E(1 s)** (reference §4.1: "anchor
E(1 s), so that forces near 1 s time scales stay as currently calibrated"), so E0 = E(1 s) / (E(1 s)/E0).

Integration (reference §3b-§3c, the recursion of FEBio's ``FEViscoElasticMaterial``): per element and branch a
history in the element's unrotated (co-rotated) frame, updated exactly for strain linear within a step,

    h_i <- a_i h_i + b_i g_i (eps^{n+1} - eps^n),   a_i = exp(-dt/tau_i),  b_i = (1 - a_i) tau_i / dt,

and the constant system matrix scaled by c = g_inf + sum_i g_i b_i (still one factorisation). The whole element
stiffness relaxes (isotropic scaling, so Poisson's ratio is constant; reference §3c.6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

TISSUE_MODELS = ("elastic", "viscoelastic")
ANCHOR_TIME_S = 1.0  # the anatomy's moduli are E(1 s) (reference §4.1) [E]
VISCO_RAYLEIGH_S = 0.03  # stiffness-proportional damping beta with the fixed matrix; the Prony branches carry the
# physical damping. The smallest value that stays stable under contact, with a margin, measured [E]: beta/dt >= 1.5
# (0.01 s, the FEM prototype notes, reference §3c.7) is stable for the free FEM, but the 1000 N ram at the
# anteflexed stenotic os (tests/test_solid_tissue.py) drags elements 20 mm and blows up (the fixed matrix misses
# their rotation): reset seed 1 blows up with 0.01-0.0175 and ends in perforation from 0.02; seeds 0, 2, 3 blow up
# with 0.02 and end in perforation with 0.025 and 0.03. Hostile benchmark at a 1000 N cap (`benchmarks/hostile.py
# --tissue viscoelastic --unsafe-force 1000 --steps-per-anatomy 1000`): "unstable" in 9 of 23 episodes with 0.02,
# 6 of 23 with 0.03, 5 of 21 with the elastic model (beta 0.064). Cost: the total tan(delta) of the central set
# (Prony + 2 pi f beta c E0 / E') is 0.55 / 0.98 / 2.1 at 1 / 3 / 10 Hz (0.36 / 0.49 / 0.81 with 0.01; the
# elastic model's 2 pi f beta: 0.40 / 1.2 / 4.0; published 0.35-0.45 over 1-30 Hz)


@dataclass(frozen=True)
class PronySeries:
    """Normalised Prony series: ``g_inf`` + sum(``g``) = 1, relaxation times ``tau_s`` (s)."""

    name: str
    g_inf: float
    g: tuple[float, ...]
    tau_s: tuple[float, ...]
    source: str = ""

    def __post_init__(self) -> None:
        if len(self.g) != len(self.tau_s) or not self.g:
            raise ValueError(f"PronySeries {self.name}: g ({len(self.g)}) and tau_s ({len(self.tau_s)}) must have "
                             "the same, non-zero length")
        for i, gi in enumerate((self.g_inf, *self.g)):
            name = "g_inf" if i == 0 else f"g[{i - 1}]"
            if not math.isfinite(gi) or gi < 0:
                raise ValueError(f"PronySeries {self.name}: {name}={gi!r} must be a finite number >= 0")
        for i, t in enumerate(self.tau_s):
            if not math.isfinite(t) or t <= 0:
                raise ValueError(f"PronySeries {self.name}: tau_s[{i}]={t!r} must be a finite number > 0")
        total = self.g_inf + sum(self.g)
        if abs(total - 1.0) > 1e-6:
            raise ValueError(f"PronySeries {self.name}: g_inf + sum(g) = {total:.6g} must be 1 (normalised to E0)")

    # --- closed forms (the validation's reference curves) ----------------------------------------------------
    def relaxation(self, t_s: np.ndarray | float) -> np.ndarray:
        """E(t)/E0."""
        t = np.asarray(t_s, dtype=float)
        return self.g_inf + sum(gi * np.exp(-t / ti) for gi, ti in zip(self.g, self.tau_s, strict=True))

    def ramp_response(self, t_s: np.ndarray | float, ramp_s: float) -> np.ndarray:
        """sigma(t) / (E0 eps0) for strain ramped linearly from 0 to eps0 over ``ramp_s``, then held."""
        t = np.asarray(t_s, dtype=float)
        out = np.empty_like(t)
        up = t <= ramp_s
        tr = ramp_s
        out[up] = (self.g_inf * t[up] + sum(gi * ti * (1 - np.exp(-t[up] / ti))
                                            for gi, ti in zip(self.g, self.tau_s, strict=True))) / tr
        th = t[~up]
        out[~up] = (self.g_inf * tr + sum(gi * ti * (np.exp(-(th - tr) / ti) - np.exp(-th / ti))
                                          for gi, ti in zip(self.g, self.tau_s, strict=True))) / tr
        return out

    def storage_loss(self, freq_hz: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """(E'/E0, E''/E0) at ``freq_hz``."""
        w = 2 * np.pi * np.asarray(freq_hz, dtype=float)
        e1 = self.g_inf + sum(gi * (w * ti) ** 2 / (1 + (w * ti) ** 2) for gi, ti in zip(self.g, self.tau_s,
                                                                                        strict=True))
        e2 = sum(gi * w * ti / (1 + (w * ti) ** 2) for gi, ti in zip(self.g, self.tau_s, strict=True))
        return e1, e2

    # --- the integrator's constants ----------------------------------------------------------------------------
    def decay(self, dt: float) -> np.ndarray:
        """a_i = exp(-dt / tau_i)."""
        return np.exp(-dt / np.asarray(self.tau_s))

    def history_gain(self, dt: float) -> np.ndarray:
        """b_i g_i with b_i = (1 - a_i) tau_i / dt (exact for strain linear within the step)."""
        tau = np.asarray(self.tau_s)
        return (1 - np.exp(-dt / tau)) * tau / dt * np.asarray(self.g)

    def step_stiffness(self, dt: float) -> float:
        """c = g_inf + sum_i g_i b_i: the stiffness (fraction of E0) of the response within one step."""
        return float(self.g_inf + self.history_gain(dt).sum())

    def instantaneous_over_anchor(self, anchor_s: float = ANCHOR_TIME_S) -> float:
        """E0 / E(anchor): the factor from the anatomy's calibrated moduli (E(1 s)) to E0."""
        return float(1.0 / self.relaxation(anchor_s))


_FIT = ("NNLS fit of a t^-n power law over 0.02-100 s, max error 2 % (tissue-viscoelasticity.md §4.1, built on "
        "Kiss 2006 and Ultrason Imaging 2010 [S -> D])")
PRONY_SETS: dict[str, PronySeries] = {
    "low": PronySeries("low", 0.24, (0.28, 0.21, 0.14, 0.13), (0.03, 0.3, 3.0, 30.0), f"n = 0.15: {_FIT}"),
    "central": PronySeries("central", 0.18, (0.33, 0.23, 0.14, 0.12), (0.03, 0.3, 3.0, 30.0), f"n = 0.18: {_FIT}"),
    "high": PronySeries("high", 0.12, (0.38, 0.25, 0.14, 0.11), (0.03, 0.3, 3.0, 30.0), f"n = 0.22: {_FIT}"),
}


@dataclass(frozen=True)
class TissueModel:
    """Which material the FEM integrates: ``kind`` "viscoelastic" (the default: the Prony ``series`` and
    ``rayleigh_stiffness_s``, by default the smallest stable beta; with ``relax_supports`` the zero-length
    support springs of the corpus relax with the same series, their history per node in the world frame:
    isotropic springs to fixed points need no rotation) or "elastic" (co-rotational linear elastic with Rayleigh
    damping beta from the anatomy's loss tangent, the model before issue 12)."""

    kind: str = "viscoelastic"
    series: PronySeries = field(default_factory=lambda: PRONY_SETS["central"])
    rayleigh_stiffness_s: float = VISCO_RAYLEIGH_S
    relax_supports: bool = True  # the corpus's support springs (parametrium, ligaments, bowel: soft tissue too)
    # relax with the same series; off, they stay elastic at their E(1 s) stiffness [E]

    def __post_init__(self) -> None:
        if self.kind not in TISSUE_MODELS:
            raise ValueError(f"tissue={self.kind!r} must be one of {', '.join(TISSUE_MODELS)}")
        if not math.isfinite(self.rayleigh_stiffness_s) or self.rayleigh_stiffness_s < 0:
            raise ValueError(f"rayleigh_stiffness_s={self.rayleigh_stiffness_s!r} must be a finite number >= 0")

    @classmethod
    def named(cls, kind: str = "viscoelastic", series: str = "central") -> TissueModel:
        if series not in PRONY_SETS:
            raise ValueError(f"tissue set {series!r} must be one of {', '.join(PRONY_SETS)}")
        return cls(kind, PRONY_SETS[series])

    @property
    def viscoelastic(self) -> bool:
        return self.kind == "viscoelastic"
