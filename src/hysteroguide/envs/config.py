"""Frozen configuration of the cervical-passage environment: reward weights, control limits, randomisation."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields
from typing import Any

from ..anatomy import AnatomyError, AnatomyParams
from ..render.optics import DEFAULT_FOV_DEG, DEFAULT_OPTICS_DEG, RESOLUTION_RANGE_PX, CameraSpec


@dataclass(frozen=True)
class RewardWeights:
    """r = r_c - k_F F - k_t dt - k_d d_c, the paper's final coefficients (seed paper, Reward Model).

    Units (the paper states none; these are ours): ``checkpoint`` per checkpoint reached; ``force`` per newton of
    mean contact-force magnitude over the control step; ``time`` per second of simulated time (dt of one
    control step); ``distance`` per centimetre from the tip to the next checkpoint.
    """

    checkpoint: float = 200.0
    force: float = 2.0
    time: float = 0.1
    distance: float = 0.4

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0:
                raise ValueError(f"RewardWeights.{f.name}={v!r} must be a finite number >= 0")


@dataclass(frozen=True)
class AnatomyRandomization:
    """Per-reset anatomy draws: one of ``choices`` (e.g. a split of the anatomy bank, ``source`` naming it), then
    uniform ``ranges`` for anatomy fields on top, e.g. ``{"flexion_angle_deg": (115.0, 160.0)}``.

    Draws come only from the environment's ``np_random``. Each draw is re-validated by ``AnatomyParams``; a
    range outside a field's allowed range is refused up front. The env keeps the last few anatomies' simulators
    (an LRU cache), so memory stays bounded however many choices there are.
    """

    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    choices: tuple[AnatomyParams, ...] = ()
    source: str = ""  # where the choices come from, e.g. "hysteroguide-anatomies v1 train" (recorded, not used)

    @classmethod
    def from_bank(cls, anatomies: list[AnatomyParams] | tuple[AnatomyParams, ...], source: str) -> AnatomyRandomization:
        if not anatomies:
            raise AnatomyError(f"randomization over {source or 'a bank'}: no anatomies")
        return cls(choices=tuple(anatomies), source=source)

    def __post_init__(self) -> None:
        if any(not isinstance(c, AnatomyParams) for c in self.choices):
            raise AnatomyError("randomization choices must be AnatomyParams")
        allowed = {f.name: f.metadata["range"] for f in fields(AnatomyParams)}
        for name, (lo, hi) in self.ranges.items():
            if name not in allowed:
                raise AnatomyError(f"randomization field {name!r} is not an anatomy field")
            if name.startswith("target_") or name == "n_checkpoints":
                raise AnatomyError(f"randomization of {name!r} is not supported (mesh sizes stay fixed)")
            a_lo, a_hi = allowed[name]
            if not (a_lo <= lo <= hi <= a_hi):
                raise AnatomyError(f"randomization {name}=({lo:g}, {hi:g}) must lie within [{a_lo:g}, {a_hi:g}]")

    def sample(self, base: AnatomyParams, rng: Any) -> AnatomyParams:
        return self.draw(base, rng)[0]

    def draw(self, base: AnatomyParams, rng: Any) -> tuple[AnatomyParams, int | None]:
        """(the anatomy, the index of the choice it came from, ``None`` without choices); the same draws as
        :meth:`sample`."""
        choice = None
        if self.choices:
            choice = int(rng.integers(len(self.choices)))
            base = self.choices[choice]
        if not self.ranges:
            return base, choice
        changes = {name: float(rng.uniform(lo, hi)) for name, (lo, hi) in sorted(self.ranges.items())}
        return base.replace(**changes), choice


@dataclass(frozen=True)
class EnvConfig:
    """Control, episode and safety settings of :class:`~hysteroguide.envs.CervicalPassageEnv`, and its endoscope
    camera's."""

    frame_skip: int = 5  # physics steps (1/150 s) per action: the policy acts at 30 Hz
    max_episode_time_s: float = 20.0  # the paper's episode limit
    max_translation_mm_s: float = 30.0  # |action| = 1 moves the commanded tip 1 mm per 1/30 s: a few cm/s [E]
    max_rotation_deg_s: float = 15.0  # 0.5 degree of pitch/yaw per control step [E]
    unsafe_force_n: float = 10.0  # >= 10 N at a wall: damage / perforation risk (clinical-parameters §4) [E];
    # the training termination. Raise it (e.g. 1000) to let perforation and false passage be experienced: the
    # tissue fails at the anatomy's cervix_failure_force_n / corpus_failure_force_n (10 / 15 N at the tip)
    checkpoint_window_mm: float = 3.0  # a checkpoint counts only while the tip is at most this far past it [E]
    checkpoint_tolerance_mm: float = 0.5  # a checkpoint counts once the tip is this close to passing it
    reset_noise_mm: float = 0.5  # start-pose noise: tip offset SD per axis
    reset_noise_deg: float = 1.0  # start-pose noise: axis tilt SD
    workspace: bool = True  # clip the commanded pose to the hand's / haptic device's workspace (issue 13,
    # envs/workspace.py: a box from the introitus to past the fundus, capped at the omega.7's ∅160 x 110 mm, yaw
    # within ±70°); False: only pitch is clipped (±1.5 rad), the behaviour before it
    tissue: str = "viscoelastic"  # FEM tissue model: "viscoelastic" (Prony series, physics/tissue.py) or
    # "elastic" (linear elastic with Rayleigh damping, the model before issue 12, kept for comparison)
    tissue_set: str = "central"  # Prony set of the viscoelastic tissue: low / central / high, or "random": one of
    # the three drawn per reset from the env's np_random (tissue-viscoelasticity.md §4.1 domain randomisation)
    # --- the endoscope camera (issue 15; render/optics.py has the sources). What render_mode="endoscope" and the
    # "user" observation see; they change neither the physics, the reward nor the paper observation, so these
    # CAMERA_FIELDS stay out of key_dict(), which the cache keys of the expert cohort and the default policy hash
    camera_resolution_px: int = 128  # render_mode="endoscope": square images of 64-256 px
    camera_observation_px: int = 64  # the "user" observation's image: 64-128 px
    camera_fov_deg: float = DEFAULT_FOV_DEG  # full angle across the image: 80° (a 30° rigid-endoscope design) [S/E]
    camera_optics_deg: float = DEFAULT_OPTICS_DEG  # fore-oblique angle: office optics are 30° (0: straight) [S]
    camera_image: str = "rgb"  # the "user" observation's image: "rgb" (uint8) or "depth" (metres, float32)

    def __post_init__(self) -> None:
        from ..physics.tissue import PRONY_SETS, TISSUE_MODELS

        if not isinstance(self.frame_skip, int) or isinstance(self.frame_skip, bool) or not 1 <= self.frame_skip <= 50:
            raise ValueError(f"EnvConfig.frame_skip={self.frame_skip!r} must be an integer in [1, 50]")
        if self.tissue not in TISSUE_MODELS:
            raise ValueError(f"EnvConfig.tissue={self.tissue!r} must be one of {', '.join(TISSUE_MODELS)}")
        if self.tissue_set not in (*PRONY_SETS, "random"):
            raise ValueError(f"EnvConfig.tissue_set={self.tissue_set!r} must be one of {', '.join(PRONY_SETS)} "
                             "or random")
        if not isinstance(self.workspace, bool):
            raise ValueError(f"EnvConfig.workspace={self.workspace!r} must be true or false")
        if self.camera_image not in CAMERA_IMAGES:
            raise ValueError(f"EnvConfig.camera_image={self.camera_image!r} must be one of {', '.join(CAMERA_IMAGES)}")
        for name, (lo, hi) in (("camera_resolution_px", RESOLUTION_RANGE_PX),
                               ("camera_observation_px", OBSERVATION_RANGE_PX)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise ValueError(f"EnvConfig.{name}={v!r} must be an integer in [{lo}, {hi}]")
        try:
            self.camera_spec()
        except ValueError as exc:
            raise ValueError(f"EnvConfig: {exc} (camera_fov_deg / camera_optics_deg)") from None
        for f in fields(self):
            if f.name in ("tissue", "tissue_set", "camera_image", "workspace"):
                continue
            v = getattr(self, f.name)
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"EnvConfig.{f.name}={v!r} must be a finite number >= 0")
        for name in ("max_episode_time_s", "max_translation_mm_s", "max_rotation_deg_s", "unsafe_force_n"):
            if getattr(self, name) <= 0:
                raise ValueError(f"EnvConfig.{name}={getattr(self, name)!r} must be > 0")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def key_dict(self) -> dict[str, Any]:
        """:meth:`to_dict` without the camera's fields: what changes an episode's physics, reward and paper
        observation, hashed into cache keys (adding the camera left the keys of existing caches unchanged)."""
        return {k: v for k, v in self.to_dict().items() if k not in CAMERA_FIELDS}

    def camera_spec(self, observation: bool = False) -> CameraSpec:
        """The :class:`~hysteroguide.render.CameraSpec` of the endoscope view (``observation``: the user
        observation's image size)."""
        px = self.camera_observation_px if observation else self.camera_resolution_px
        return CameraSpec(resolution_px=px, fov_deg=self.camera_fov_deg, optics_deg=self.camera_optics_deg)


CAMERA_FIELDS = ("camera_resolution_px", "camera_observation_px", "camera_fov_deg", "camera_optics_deg",
                 "camera_image")
CAMERA_IMAGES = ("rgb", "depth")
OBSERVATION_RANGE_PX = (64, 128)  # the user observation's image (issue 15)
