"""Frozen configuration of the agent (:class:`SACConfig`) and of its learning process (:class:`ScheduleConfig`).

Three presets (``PRESETS``):

- ``paper`` -- the seed paper's learner: SAC as in Haarnoja et al. 2018 (soft V with a Polyak target, one soft Q,
  fixed temperature), 1000 updates on the expert data alone, then one update after every 5 environment steps
  in the pattern 4 replay-buffer updates : 1 expert update, 1000 episodes of at most 20 s.
- ``fast`` -- the modern options that learned the task fastest in our measurements (see the README): twin-Q
  SAC with a learned temperature, LayerNorm critics, symmetric 50/50 demo/online batches (RLPD, Ball et al.
  2023) and an update-to-data ratio of 4; it evaluates every 10 episodes, keeps the best-evaluated policy and
  stops once 3 evaluations in a row succeeded on every start (past ~70 episodes its Q values kept growing and the
  policy began to stall before the cavity).
- ``fast-user`` -- ``fast`` on the user observation (issue 15): the endoscope image, the pose and the force, no
  checkpoint; a CNN encoder trained by the critic on the image averaged to 16 px, DrQ's random shifts, two
  updates per env step, 10-step critic targets (see :class:`SACConfig` and the preset's comment).

All are TOML round-trippable (:func:`config_to_toml`, :func:`config_from_toml`); every run writes its resolved
config beside its results.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any


class ConfigError(ValueError):
    """A configuration value or file that is not allowed; the message names the field and what is allowed."""


VARIANTS = ("paper", "modern")
OBSERVATIONS = ("paper", "user")


@dataclass(frozen=True)
class SACConfig:
    """Soft Actor-Critic: networks, losses and optimiser.

    ``variant="paper"``: the paper's equations 3-6 -- V_psi with a Polyak target V_psi_bar, ``n_critics`` soft Q
    networks (the paper: 1), temperature ``alpha`` (fixed unless ``learn_alpha``). ``variant="modern"``: no V;
    ``n_critics`` Q networks with Polyak targets, the target the minimum over ``critic_subset`` of them drawn at
    random (2 of 2 = clipped double Q; 2 of 10 = a REDQ/RLPD ensemble), temperature learned towards
    ``target_entropy`` (default -action_dim).

    ``observation="user"`` (issue 15): the agent sees the user observation (the endoscope image of
    ``image_px`` pixels, the pose, the force; no checkpoint), through a small CNN encoder
    (:class:`~.encoders.PixelEncoder`, ``encoder_features`` image features) trained by the critic, with DrQ's
    random shift of +-``image_shift_px`` pixels on every sampled batch (Kostrikov et al. 2020: 4). With
    ``image_pool`` = k > 1 the agent reads the image averaged over k x k blocks (64 px -> 16 px at k = 4), once
    per observation, before it is stored, augmented or encoded; the shift is then in those coarser pixels. Modern
    variant only.
    """

    variant: str = "modern"
    hidden_sizes: tuple[int, ...] = (128, 128)  # the paper: every network 2 hidden layers x 128
    n_critics: int = 2
    critic_subset: int = 2
    layer_norm: bool = False  # LayerNorm after each hidden layer of the critics, V included (RLPD)
    gamma: float = 0.99
    tau: float = 0.005  # Polyak rate of the target networks
    learning_rate: float = 3e-4  # Adam, every network and the temperature
    batch_size: int = 256
    alpha: float = 0.2  # initial (or fixed) temperature
    learn_alpha: bool = True
    target_entropy: float | None = None  # None: -action_dim
    log_std_min: float = -20.0
    log_std_max: float = 2.0
    observation: str = "paper"  # "paper": the 12-number state, MLPs; "user": image + pose + force, CNN encoder
    image_px: int = 64  # the user observation's image (EnvConfig.camera_observation_px), 64-128
    encoder_features: int = 50  # the encoder's image features (SAC-AE, DrQ: 50)
    image_shift_px: int = 0  # DrQ's random shift, +- pixels with replicate padding (0: no augmentation)
    image_pool: int = 1  # the agent reads the image averaged over k x k blocks (1: as the env gives it)
    # the actor's behaviour cloning on demonstration transitions, times the batch's mean |Q| (0: none; TD3+BC,
    # Fujimoto & Gu 2021, weigh it as 1/alpha = 1/2.5 = 0.4); modern variant only
    bc_weight: float = 0.0
    bc_q_filter: bool = True  # clone only where Q(s, a_expert) > Q(s, mu(s)) (Nair et al. 2018's Q-filter)
    # the critic's target looks n env steps ahead, online and demo transitions alike (1: the one-step target of the
    # paper; Rainbow and DrQ-v2: 3; DDPGfD: 10)
    n_step: int = 1

    def __post_init__(self) -> None:
        _check_choice(self, "variant", VARIANTS)
        _check_choice(self, "observation", OBSERVATIONS)
        _check_int(self, "image_px", 64, 128)
        _check_int(self, "encoder_features", 1, 1024)
        _check_int(self, "image_shift_px", 0, 16)
        _check_int(self, "image_pool", 1, 16)
        if self.image_px % self.image_pool:
            raise ConfigError(f"SACConfig.image_pool={self.image_pool} must divide image_px={self.image_px}")
        if self.observation == "user" and self.variant != "modern":
            raise ConfigError("SACConfig.observation='user' needs variant='modern' (the image encoder is trained "
                              "by the twin-Q critic)")
        if not self.hidden_sizes or any(not _is_int(h) or h < 1 for h in self.hidden_sizes):
            raise ConfigError(f"SACConfig.hidden_sizes={self.hidden_sizes!r} must be positive integers")
        object.__setattr__(self, "hidden_sizes", tuple(int(h) for h in self.hidden_sizes))
        _check_int(self, "n_critics", 1, 64)
        _check_int(self, "critic_subset", 1, self.n_critics)
        _check_int(self, "batch_size", 1, 1 << 16)
        _check_float(self, "gamma", 0.0, 1.0)
        _check_float(self, "tau", 0.0, 1.0)
        _check_float(self, "learning_rate", 1e-8, 1.0)
        _check_float(self, "alpha", 1e-8, 1e3)
        _check_float(self, "log_std_min", -30.0, 0.0)
        _check_float(self, "log_std_max", 0.0, 10.0)
        if self.target_entropy is not None:
            _check_float(self, "target_entropy", -1e3, 1e3)
        _check_float(self, "bc_weight", 0.0, 1e3)
        _check_int(self, "n_step", 1, 100)
        if self.bc_weight > 0 and self.variant != "modern":
            raise ConfigError("SACConfig.bc_weight > 0 needs variant='modern' (the behaviour-cloning term is in "
                              "the modern actor loss)")
        for name in ("layer_norm", "learn_alpha", "bc_q_filter"):
            if not isinstance(getattr(self, name), bool):
                raise ConfigError(f"SACConfig.{name}={getattr(self, name)!r} must be true or false")


@dataclass(frozen=True)
class ScheduleConfig:
    """When the agent acts, updates and saves.

    Phase 1: ``pretrain_updates`` updates on demonstrations alone. Phase 2: episodes with the stochastic policy;
    once ``learning_starts`` online transitions exist, after every ``update_every`` environment steps run
    ``updates_per_round`` updates (update-to-data ratio = updates_per_round / update_every). Each update's batch
    comes either from one source in the cycle ``replay_per_expert`` replay updates then 1 expert update (the
    paper: 4) -- when ``demo_fraction`` = 0 -- or is mixed, ``demo_fraction`` of every batch from the demos
    (RLPD's symmetric sampling: 0.5). ``replay_per_expert`` = 0 and ``demo_fraction`` = 0: online data only.
    """

    episodes: int = 1000
    pretrain_updates: int = 1000
    update_every: int = 5
    updates_per_round: int = 1
    replay_per_expert: int = 4
    demo_fraction: float = 0.0
    learning_starts: int = 256
    buffer_size: int = 1_000_000
    checkpoint_every: int = 10  # episodes between checkpoints
    eval_every: int = 0  # episodes between deterministic evaluations (0: none during training)
    eval_episodes: int = 10
    stop_after_perfect_evals: int = 0  # stop once this many evaluations in a row succeeded on every start (0: never)
    # a training episode that reaches no new checkpoint for this long (simulated s) ends there, its last transition
    # stored as terminal, outcome "stalled" (0: never; the paper's episodes end at the time limit only). The
    # evaluations keep the env's own ending. Issue 14: the critics overrate a stall they bootstrap from
    stall_limit_s: float = 0.0
    # taken from the stored reward of that last transition: without it the stop is an exit from the per-step
    # costs (value 0 after it), which an agent learns to seek; ~0.9 / (1 - gamma) = 90 prices it as stalling on
    stall_penalty: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        _check_int(self, "episodes", 0, 10_000_000)
        _check_int(self, "pretrain_updates", 0, 100_000_000)
        _check_int(self, "update_every", 1, 100_000)
        _check_int(self, "updates_per_round", 0, 1000)
        _check_int(self, "replay_per_expert", 0, 1000)
        _check_float(self, "demo_fraction", 0.0, 1.0)
        _check_int(self, "learning_starts", 1, 100_000_000)
        _check_int(self, "buffer_size", 1, 100_000_000)
        _check_int(self, "checkpoint_every", 1, 10_000_000)
        _check_int(self, "eval_every", 0, 10_000_000)
        _check_int(self, "eval_episodes", 1, 100_000)
        _check_int(self, "stop_after_perfect_evals", 0, 1_000_000)
        _check_float(self, "stall_limit_s", 0.0, 1e4)
        _check_float(self, "stall_penalty", 0.0, 1e6)
        _check_int(self, "seed", 0, 2**31 - 1)

    @property
    def uses_demos(self) -> bool:
        return self.pretrain_updates > 0 or self.replay_per_expert > 0 or self.demo_fraction > 0


@dataclass(frozen=True)
class TrainConfig:
    """A whole run: the agent and its schedule."""

    sac: SACConfig = dataclasses.field(default_factory=SACConfig)
    schedule: ScheduleConfig = dataclasses.field(default_factory=ScheduleConfig)
    preset: str = "custom"

    def replace(self, **changes: Any) -> TrainConfig:
        """Override ``section.field`` values, e.g. ``replace(**{"schedule.episodes": 4})``."""
        sac = {k.split(".", 1)[1]: v for k, v in changes.items() if k.startswith("sac.")}
        sched = {k.split(".", 1)[1]: v for k, v in changes.items() if k.startswith("schedule.")}
        bad = sorted(k for k in changes if not k.startswith(("sac.", "schedule.")))
        if bad:
            raise ConfigError(f"unknown setting(s) {', '.join(bad)}; allowed: sac.<field>, schedule.<field>")
        return TrainConfig(_replace(self.sac, sac), _replace(self.schedule, sched), self.preset)


# --- TOML ---------------------------------------------------------------------------------------------------
def config_to_toml(config: TrainConfig) -> str:
    lines = ["# hysteroguide training configuration (resolved)", f'preset = "{config.preset}"']
    for section, obj in (("sac", config.sac), ("schedule", config.schedule)):
        lines += ["", f"[{section}]"]
        for f in fields(obj):
            value = getattr(obj, f.name)
            if value is None:
                lines.append(f"# {f.name} = (default)")
            else:
                lines.append(f"{f.name} = {_toml_value(value)}")
    return "\n".join(lines) + "\n"


def config_from_toml(path: str | Path) -> TrainConfig:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError(f"{path}: file not found") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not valid TOML ({exc})") from None
    unknown = sorted(set(data) - {"preset", "sac", "schedule"})
    if unknown:
        raise ConfigError(f"{path}: unknown key(s) {', '.join(unknown)}; allowed: preset, [sac], [schedule]")
    try:
        sac = _from_dict(SACConfig, data.get("sac", {}))
        sched = _from_dict(ScheduleConfig, data.get("schedule", {}))
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    return TrainConfig(sac, sched, str(data.get("preset", "custom")))


def config_to_dict(config: TrainConfig) -> dict[str, Any]:
    return dataclasses.asdict(config)


def config_from_dict(data: dict[str, Any]) -> TrainConfig:
    return TrainConfig(_from_dict(SACConfig, data["sac"]), _from_dict(ScheduleConfig, data["schedule"]),
                       data.get("preset", "custom"))


# --- helpers ------------------------------------------------------------------------------------------------
def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, tuple | list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} to TOML")


def _from_dict(cls, data: dict[str, Any]):
    known = {f.name: f for f in fields(cls)}
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise ConfigError(f"{cls.__name__}: unknown field(s) {', '.join(unknown)}; allowed: {', '.join(known)}")
    values = {k: (tuple(v) if isinstance(v, list) else v) for k, v in data.items()}
    try:
        return cls(**values)
    except TypeError as exc:
        raise ConfigError(f"{cls.__name__}: {exc}") from None


def _replace(obj, changes: dict[str, Any]):
    known = {f.name for f in fields(obj)}
    unknown = sorted(set(changes) - known)
    if unknown:
        raise ConfigError(f"{type(obj).__name__}: unknown field(s) {', '.join(unknown)}; allowed: "
                          f"{', '.join(sorted(known))}")
    return dataclasses.replace(obj, **changes)


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _check_int(obj, name: str, lo: int, hi: int) -> None:
    v = getattr(obj, name)
    if not _is_int(v) or not lo <= v <= hi:
        raise ConfigError(f"{type(obj).__name__}.{name}={v!r} must be an integer in [{lo}, {hi}]")


def _check_float(obj, name: str, lo: float, hi: float) -> None:
    v = getattr(obj, name)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or not lo <= v <= hi:
        raise ConfigError(f"{type(obj).__name__}.{name}={v!r} must be a number in [{lo:g}, {hi:g}]")
    object.__setattr__(obj, name, float(v))


def _check_choice(obj, name: str, allowed: tuple[str, ...]) -> None:
    v = getattr(obj, name)
    if v not in allowed:
        raise ConfigError(f"{type(obj).__name__}.{name}={v!r} must be one of {', '.join(allowed)}")


# --- presets ------------------------------------------------------------------------------------------------
# paper: the paper's SAC and schedule as published (V, one Q, pi; fixed alpha 0.2; 1000 demo updates, then an update
# every 5 steps, 4 replay : 1 expert). LayerNorm in V and Q is the one choice the paper leaves open that mattered
# (issue 13, README "Why the paper preset did not learn"): without it, 0 successes in 251 episodes (seed 0) and a
# second Q did not help (1 in 66); with it, seeds 0, 1 and 2 first passed at episodes 47, 23 and 19 (steadily on
# seed 1 only). sac.layer_norm=false gives the literal variant back.
PRESETS: dict[str, TrainConfig] = {
    "paper": TrainConfig(
        SACConfig(variant="paper", n_critics=1, critic_subset=1, layer_norm=True, alpha=0.2, learn_alpha=False),
        ScheduleConfig(episodes=1000, pretrain_updates=1000, update_every=5, updates_per_round=1,
                       replay_per_expert=4, demo_fraction=0.0, learning_starts=256, checkpoint_every=25),
        "paper"),
    "fast": TrainConfig(
        SACConfig(variant="modern", n_critics=2, critic_subset=2, layer_norm=True, learn_alpha=True),
        ScheduleConfig(episodes=100, pretrain_updates=1000, update_every=1, updates_per_round=4,
                       replay_per_expert=0, demo_fraction=0.5, learning_starts=256, checkpoint_every=10,
                       eval_every=10, eval_episodes=5, stop_after_perfect_evals=3),
        "fast"),
}
# fast-user (issue 15): the fast preset's SAC and schedule (1000 demo updates, 50/50 demo/online batches, the
# evaluation and stopping rule) on the user observation (64 px RGB + pose + force) with the CNN encoder and DrQ's
# random shift. The encoder reads the image averaged over 4 x 4 blocks (16 px; the shift +-1 of those pixels, the
# +-4 of 64 px), because one CPU core cannot pay for 64 px: an update at batch 256 took 0.36 s at 64 px and
# 0.05 s at 16 px on this machine (python benchmarks/sac_update.py --user), the state agent's 0.012 s.
# Two updates per env step (fast: 4; UTD 2 ranked next to it, README "Why these options"), and a
# smaller replay buffer than fast's, since each transition holds an image (768 bytes pooled).
# 10-step critic targets (DDPGfD's n): with the one-step target the agent stalled after the canal's checkpoints
# while its critic's mean Q rose (1 success in 29 episodes, 0/5 evaluations); with n = 10 seeds 0 and 2 passed
# 50 of 50 held-out starts after 40 episodes (~9 min) (README, "An agent on what a person sees")
PRESETS["fast-user"] = TrainConfig(
    dataclasses.replace(PRESETS["fast"].sac, observation="user", image_px=64, encoder_features=50, image_shift_px=1,
                        image_pool=4, n_step=10),
    dataclasses.replace(PRESETS["fast"].schedule, updates_per_round=2, buffer_size=100_000), "fast-user")


def preset(name: str) -> TrainConfig:
    if name not in PRESETS:
        raise ConfigError(f"preset {name!r} is not known; allowed: {', '.join(PRESETS)}")
    return PRESETS[name]
