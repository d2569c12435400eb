"""A careful human hand as a policy: minimum-jerk submovements, tremor, pauses, force regulation by feel.

The model acts through the environment's own action interface (increments of the commanded pose), so every
demonstration is a valid transition sequence for the agent. It knows the anatomy (the centreline, as a
clinician knows the canal) and sees the current observation; it never uses future information. Sources of
each ingredient (``shared/reference/clinical-parameters.md`` §4-5):

- minimum-jerk submovements x(τ) = x0 + (x1 - x0)(10τ³ - 15τ⁴ + 6τ⁵) (Flash & Hogan 1985), a primary
  ballistic one followed by optional corrective ones (Meyer 1988);
- physiological tremor, band-limited 8-12 Hz, 50-200 µm RMS (Lakie 2015; Riviere), plus 1-3.5 Hz drift
  (Carignan 2010);
- a pause at the internal os, then deliberate advance ("do not push hard at the internal os. Advance slowly
  through it, stop, then proceed", envisionsrh; Clark & Gupta: a pause lets the distension medium open it);
- force regulation by feel: when the felt force rises past the expert's comfort level they back off, pause,
  re-aim the shaft and continue more slowly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import butter, sosfiltfilt

from ..anatomy import Anatomy
from ..envs.cervical_passage import CM, angles_from_axis
from ..envs.config import EnvConfig

PHYSICS_HZ = 150.0


@dataclass(frozen=True)
class ExpertStyle:
    """One clinician's hand: each field is a trait, varied trial to trial around these values."""

    name: str
    rationale: str
    speed_mm_s: float  # mean advance speed within a submovement
    submovement_mm: float  # typical primary submovement length
    corrective_probability: float  # chance a primary submovement undershoots and needs a corrective one
    dwell_s: float  # mean dwell between submovements
    os_pause_s: float  # pause at the internal os
    hesitation_probability: float  # chance of an extra hesitation pause before a submovement
    hesitation_s: float  # mean length of such a pause
    comfort_force_n: float  # felt force at which the expert backs off
    aim_skill: float  # 0: shaft pivots on the external os; 1: shaft laid along the canal (least deformation)
    tremor_rms_um: float  # 50-200 µm RMS physiological tremor
    tremor_hz: float  # centre of the 8-12 Hz tremor band
    isthmus_speed_factor: float = 0.4  # slower through the isthmus and internal os ("advance slowly through it")
    speed_variability: float = 0.15  # trial-to-trial relative SD of speed


def min_jerk(u: float) -> float:
    u = min(max(u, 0.0), 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u * u)


def band_limited_noise(rng: np.random.Generator, n: int, fs: float, band: tuple[float, float], rms: float,
                       dims: int = 3) -> np.ndarray:
    """(n, dims) Gaussian noise filtered to ``band`` (zero-phase Butterworth) and scaled to ``rms`` per axis."""
    sos = butter(4, band, btype="bandpass", fs=fs, output="sos")
    raw = rng.standard_normal((n + 400, dims))
    out = sosfiltfilt(sos, raw, axis=0)[200:-200]
    return out / np.sqrt(np.mean(out**2, axis=0, keepdims=True)) * rms


def canal_fit_axis(anatomy: Anatomy, s_tip: float, n: int = 24) -> np.ndarray:
    """Direction of the straight line through the tip's centreline point that best fits the canal behind it.

    A rigid shaft cannot follow a curved canal; laying it along the best fit (least squares, through the tip)
    deforms the tissue least, which is what a skilled hand does instead of pivoting on the external os."""
    geo = anatomy.geometry
    s = np.linspace(0.0, max(s_tip, 1e-3), n)
    pts = geo.point(s)
    rel = pts - pts[-1]
    _, _, vt = np.linalg.svd(rel, full_matrices=False)
    d = vt[0]
    return d if d @ geo.tangent(np.array([s_tip]))[0] > 0 else -d


class ExpertPolicy:
    """Stateful policy: call :meth:`reset` with a seeded generator before each trial, then ``policy(obs)``."""

    def __init__(self, anatomy: Anatomy, style: ExpertStyle, config: EnvConfig | None = None,
                 max_trial_s: float = 120.0) -> None:
        self.anatomy = anatomy
        self.style = style
        self.config = config or EnvConfig()
        self.dt = self.config.frame_skip / PHYSICS_HZ
        self._step_m = self.config.max_translation_mm_s * 1e-3 * self.dt
        self._step_rad = math.radians(self.config.max_rotation_deg_s) * self.dt
        self._max_steps = int(max_trial_s / self.dt) + 10
        self._s_end = float(anatomy.checkpoint_arclength_m[-1] + 2.5e-3)
        self._s_os = float(anatomy.geometry.canal_length_m - 0.5e-3)  # the pause is taken at the internal os
        self._s_isthmus = float(anatomy.geometry.bend_start_m)
        self.rng: np.random.Generator | None = None

    # --- trial set-up -----------------------------------------------------------------------------------
    def reset(self, rng: np.random.Generator) -> None:
        st = self.style
        self.rng = rng
        self.speed = st.speed_mm_s * 1e-3 * float(np.clip(1 + st.speed_variability * rng.standard_normal(),
                                                          0.5, 1.6))
        self.comfort = st.comfort_force_n * float(np.clip(1 + 0.1 * rng.standard_normal(), 0.7, 1.3))
        fs = 1.0 / self.dt
        f0 = st.tremor_hz + rng.uniform(-0.5, 0.5)
        band = (max(f0 - 2.0, 8.0), min(f0 + 2.0, 12.0))
        # the policy acts at 30 Hz, so the tremor is synthesised at that rate (Nyquist 15 Hz > 12 Hz)
        self.tremor = band_limited_noise(rng, self._max_steps, fs, band, st.tremor_rms_um * 1e-6)
        self.drift = band_limited_noise(rng, self._max_steps, fs, (1.0, 3.5), 0.5 * st.tremor_rms_um * 1e-6)
        self.k = 0
        self.cmd: np.ndarray | None = None
        self.s_plan = 0.0  # arc length the voluntary motion has reached
        self.segment: tuple[float, float, float, float] | None = None  # (s0, s1, t0, duration)
        self.wait_until = 0.0
        self.os_paused = False
        self.backoffs = 0
        self.speed_factor = 1.0
        self.aim = st.aim_skill
        self._aimed: tuple[tuple[float, float], np.ndarray, np.ndarray] | None = None  # _aim_at's last answer

    # --- the hand ---------------------------------------------------------------------------------------
    def _in_difficult_part(self) -> bool:
        """The isthmus, the internal os and the entry into the cavity: where the canal bends and resists."""
        return self.s_plan >= self._s_isthmus - 1e-3

    def _next_segment(self, t: float) -> None:
        st, rng = self.style, self.rng
        assert rng is not None
        # hesitation concentrates where the passage is difficult (twice as likely there, a third as likely before)
        p_hesitate = st.hesitation_probability * (2.0 if self._in_difficult_part() else 0.3)
        if rng.random() < p_hesitate:
            self.wait_until = t + rng.exponential(st.hesitation_s)
            return
        remaining = self._s_end - self.s_plan
        length = min(remaining, st.submovement_mm * 1e-3 * rng.uniform(0.7, 1.3))
        if rng.random() < st.corrective_probability and length > 1.5e-3:
            length *= rng.uniform(0.75, 0.92)  # undershoot: a corrective submovement follows
        if not self.os_paused and self.s_plan < self._s_os < self.s_plan + length:
            length = self._s_os - self.s_plan  # stop at the internal os
        in_isthmus = self.s_plan + 0.5 * length >= self._s_isthmus  # isthmus, os and the entry into the cavity
        speed = self.speed * self.speed_factor * (st.isthmus_speed_factor if in_isthmus else 1.0)
        duration = max(length / speed, 0.25)
        self.segment = (self.s_plan, self.s_plan + length, t, duration)

    def _aim_at(self, s_des: float) -> tuple[np.ndarray, np.ndarray]:
        """The centreline point at ``s_des`` and the axis the hand lays the shaft along there; the last answer is
        kept, since a hand that waits (a dwell, a hesitation, a pause) asks for the same point step after step
        (the same inputs, the same numbers: the fit's SVD is most of a step's cost)."""
        key = (s_des, self.aim)
        if self._aimed is not None and self._aimed[0] == key:
            return self._aimed[1], self._aimed[2]
        geo = self.anatomy.geometry
        target = geo.point(np.array([s_des]))[0]
        if s_des < 2e-3:  # entering: along the canal at the os
            axis = geo.tangent(np.zeros(1))[0]
        else:
            chord = target - self.anatomy.external_os
            chord /= np.linalg.norm(chord)
            axis = (1 - self.aim) * chord + self.aim * canal_fit_axis(self.anatomy, s_des)
            axis /= np.linalg.norm(axis)
        self._aimed = (key, target, axis)
        return target, axis

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        assert self.rng is not None, "call reset(rng) before the trial"
        st, rng = self.style, self.rng
        t = self.k * self.dt
        k = min(self.k, self._max_steps - 1)
        self.k += 1
        tip = np.asarray(obs[:3], dtype=float) * CM
        if self.cmd is None:  # the command starts where the scope is
            self.cmd = np.concatenate([tip, [float(obs[4]), float(obs[5])]])
        felt = float(np.linalg.norm(obs[9:12]))

        if felt > self.comfort and self.segment is not None and t >= self.wait_until:
            # force by feel: back off a little, pause, re-aim, continue more slowly; each back-off raises the
            # force the expert accepts at this point (they know the canal must be passed), so no endless loop
            s0, s1, t0, dur = self.segment
            s_now = s0 + (s1 - s0) * min_jerk((t - t0) / dur)
            self.comfort *= 1.12
            self.s_plan = max(s_now - rng.uniform(0.5, 1.2) * 1e-3, 0.0)
            self.segment = (self.s_plan, self.s_plan, t, 0.3)
            self.wait_until = t + 0.3 + rng.uniform(0.3, 0.9)
            self.speed_factor = max(0.5, self.speed_factor * 0.85)
            self.aim = min(1.0, self.aim + 0.15)
            self.backoffs += 1

        if self.segment is not None:
            s0, s1, t0, dur = self.segment
            u = (t - t0) / dur
            s_des = s0 + (s1 - s0) * min_jerk(u)
            if u >= 1.0:
                self.s_plan = s1
                self.segment = None
                if not self.os_paused and abs(s1 - self._s_os) < 1e-6:
                    self.os_paused = True
                    self.wait_until = t + st.os_pause_s * rng.uniform(0.6, 1.4)
                else:
                    self.wait_until = t + rng.exponential(st.dwell_s * (1.5 if self._in_difficult_part() else 0.5))
        else:
            s_des = self.s_plan
            if t >= self.wait_until and self.s_plan < self._s_end - 1e-6:
                self._next_segment(t)

        target, axis = self._aim_at(s_des)
        target = target + self.tremor[k] + self.drift[k]
        pitch, yaw = angles_from_axis(axis)
        d = np.concatenate([target - self.cmd[:3], [pitch - self.cmd[3],
                                                    (yaw - self.cmd[4] + math.pi) % (2 * math.pi) - math.pi]])
        action = np.clip(np.concatenate([d[:3] / self._step_m, d[3:] / self._step_rad]), -1.0, 1.0)
        self.cmd = self.cmd + np.concatenate([action[:3] * self._step_m, action[3:] * self._step_rad])
        return action.astype(np.float32)
