"""The sweep file (TOML): what varies, over which seeds, with which budget, ranked by which metric.

::

    preset = "fast"                      # the base preset (agents.config.PRESETS)
    episodes = 30                        # budget per trial: training episodes ...
    minutes = 20                         # ... and, optionally, wall-clock minutes (checked between episodes)
    seeds = [0, 1, 2]                    # every point runs each seed
    metric = "eval/success_rate"         # what the plots and the search rank by (TRIAL_METRICS)
    mode = "max"                         # optional: max / min (default: the metric's natural direction)
    search = "grid"                      # grid: the product of the lists; one-at-a-time: each list varied
                                         # alone, the others at their base value, plus the base point (a
                                         # sensitivity study: 1 + sum of the lists' lengths points, not their
                                         # product); random: ranges drawn with a seeded generator, crossed with
                                         # the grid axes; optuna: Optuna's TPE sampler proposes each point from
                                         # the results so far (lists are categorical), every seed of a point
                                         # runs in one Tune trial and the search ranks their mean
    samples = 8                          # points drawn from the ranges (random, optuna)
    sampler_seed = 0                     # the draws of random and optuna
    eval_episodes = 5                    # the final deterministic evaluation of each trial's policy
    demos = "path/to/demos"              # optional: a demo dataset (relative to this file's folder); default:
                                         # each anatomy's synthetic cohort
    [parameters]
    "reward.force" = [1.0, 2.0, 4.0]     # a list is a grid axis
    "reward.time" = { low = 0.025, high = 0.4, log = true }   # a range is sampled
    [base]                               # fixed overrides for every trial, same keys
    "schedule.eval_every" = 10

A key is ``namespace.field`` with the namespaces ``reward`` (:class:`RewardWeights`), ``sac`` / ``schedule``
(:class:`TrainConfig`), ``env`` (:class:`EnvConfig`) and ``anatomy`` (:class:`AnatomyParams`). Every trial's
configuration is built and validated when the file is read, so a bad value stops the sweep before anything
starts (:class:`SweepError`: one line naming the key and what is allowed).
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from ..agents.config import PRESETS, ConfigError, TrainConfig, config_from_dict, config_to_dict
from ..anatomy import AnatomyError, AnatomyParams
from ..envs.config import EnvConfig, RewardWeights

NAMESPACES = ("reward", "sac", "schedule", "env", "anatomy")
SEARCHES = ("grid", "one-at-a-time", "random", "optuna")
LIST_SEARCHES = ("grid", "one-at-a-time")
# the final metrics of a trial (experiments.trial.final_metrics) and the direction that is better
TRIAL_METRICS = {"eval/success_rate": "max", "eval/max_force_N": "min", "eval/integral_force_Ns": "min",
                 "eval/execution_time_s": "min", "eval/force_fft": "min", "eval/mean_return": "max"}
# what the training log says of how the trial learned (experiments.trial.learning_metrics): the share of its
# training episodes that passed, the share that ran to the time limit (the paper's failure, "learning to stay idle
# in the proximity of one of the checkpoints"), and the episodes it trained (the stopping rule's episode; the budget
# where it never fired). Analysed beside TRIAL_METRICS, not ranked by.
LEARNING_METRICS = {"train/success_rate": "max", "train/time_limit_rate": "min", "train/episodes": "min"}
RESERVED = {"schedule.seed": "seeds", "schedule.episodes": "episodes"}  # set at the top level of the file
TOP_KEYS = ("preset", "episodes", "minutes", "seeds", "metric", "mode", "search", "samples", "sampler_seed",
            "eval_episodes", "demos", "parameters", "base")
SPEC_FORMAT = 1


class SweepError(ValueError):
    """A sweep file that cannot run; the message names the file, the key and what is allowed."""


@dataclass(frozen=True)
class Range:
    """A sampled parameter: uniform in [low, high], or log-uniform when ``log``; integers when ``integer``."""

    low: float
    high: float
    log: bool = False
    integer: bool = False

    def draw(self, rng: np.random.Generator) -> float | int:
        if self.log:
            v = float(math.exp(rng.uniform(math.log(self.low), math.log(self.high))))
        else:
            v = float(rng.uniform(self.low, self.high))
        return int(round(v)) if self.integer else v


@dataclass(frozen=True)
class TrialSpec:
    """One training run of a sweep: a point (its parameter values) and a seed, every setting resolved."""

    id: str  # "p003-s1": point 3, seed 1 (the folder name; stable across resumes)
    point: int
    seed: int
    values: dict[str, Any]  # the swept parameters of this point
    train: dict[str, Any]  # config_to_dict(TrainConfig)
    reward: dict[str, float]
    env: dict[str, Any]
    anatomy: dict[str, Any]
    eval_episodes: int
    minutes: float | None
    demos: str | None  # a dataset folder, or None: the anatomy's default cohort

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrialSpec:
        return cls(**data)

    def train_config(self) -> TrainConfig:
        return config_from_dict(self.train)

    def anatomy_params(self) -> AnatomyParams:
        return AnatomyParams.from_dict(self.anatomy)

    def env_settings(self) -> dict[str, Any]:
        """What :func:`~hysteroguide.envs.settings.env_from_settings` rebuilds the trial's env from."""
        return {"anatomy": self.anatomy, "env_config": self.env, "reward_weights": self.reward}


@dataclass(frozen=True)
class SweepSpec:
    preset: str
    episodes: int
    seeds: tuple[int, ...]
    metric: str
    mode: str
    search: str
    samples: int
    sampler_seed: int
    eval_episodes: int
    minutes: float | None
    demos: str | None
    parameters: dict[str, tuple[Any, ...] | Range]
    base: dict[str, Any]
    source: str = "sweep file"

    @property
    def grid_axes(self) -> dict[str, tuple[Any, ...]]:
        return {k: v for k, v in self.parameters.items() if isinstance(v, tuple)}

    @property
    def ranges(self) -> dict[str, Range]:
        return {k: v for k, v in self.parameters.items() if isinstance(v, Range)}

    def points_grid(self) -> list[dict[str, Any]]:
        """The product of the grid axes (one empty point when there are none)."""
        axes = self.grid_axes
        return [dict(zip(axes, combo, strict=True)) for combo in itertools.product(*axes.values())] or [{}]

    def points(self) -> list[dict[str, Any]]:
        """The parameter values of every point: the grid's product, crossed (random) with ``samples`` draws."""
        if self.search == "one-at-a-time":
            base = self.baseline()
            points = [dict(base)]
            for key, values in self.grid_axes.items():
                points += [{**base, key: v} for v in values if v != base[key]]
            return points
        grid = self.points_grid()
        if self.search == "grid":
            return grid
        rng = np.random.default_rng(self.sampler_seed)
        out = []
        for _ in range(self.samples):
            draw = {k: r.draw(rng) for k, r in sorted(self.ranges.items())}
            out += [{**g, **draw} for g in grid]
        return out

    def baseline(self) -> dict[str, Any]:
        """Each swept parameter's value when it is not swept: from [base], else the preset's or the default."""
        out = {}
        for key in self.parameters:
            if key in self.base:
                out[key] = self.base[key]
                continue
            namespace, name = key.split(".", 1)
            source = {"reward": RewardWeights(), "env": EnvConfig(), "anatomy": AnatomyParams(),
                      "sac": PRESETS[self.preset].sac, "schedule": PRESETS[self.preset].schedule}[namespace]
            out[key] = getattr(source, name)
        return out

    def check_extremes(self) -> None:
        """Optuna proposes points as it goes: validate every parameter at each of its extreme values (the others
        at their first), so a bad bound stops the sweep before it starts."""
        first = {k: (v[0] if isinstance(v, tuple) else v.low) for k, v in self.parameters.items()}
        for key, v in self.parameters.items():
            for value in (v if isinstance(v, tuple) else (v.low, v.high)):
                self.trial(0, {**first, key: value}, self.seeds[0])

    def trials(self) -> list[TrialSpec]:
        """Every (point, seed) as a resolved :class:`TrialSpec` (raises :class:`SweepError` on a bad value)."""
        return [self.trial(i, values, seed) for i, values in enumerate(self.points()) for seed in self.seeds]

    def trial(self, point: int, values: dict[str, Any], seed: int) -> TrialSpec:
        settings = {**self.base, **values}
        where = ", ".join(f"{k}={v!r}" for k, v in values.items()) or "the base settings"
        try:
            train = PRESETS[self.preset].replace(**{k: v for k, v in settings.items()
                                                    if k.startswith(("sac.", "schedule."))},
                                                 **{"schedule.seed": seed, "schedule.episodes": self.episodes})
            reward = RewardWeights(**_section(settings, "reward"))
            env = EnvConfig(**_section(settings, "env"))
            anatomy = AnatomyParams().replace(**_section(settings, "anatomy"))
        except (ConfigError, AnatomyError, ValueError, TypeError) as exc:
            raise SweepError(f"{self.source}: at {where}: {exc}") from None
        return TrialSpec(id=f"p{point:03d}-s{seed}", point=point, seed=seed, values=dict(values),
                         train=config_to_dict(train), reward=dataclasses.asdict(reward), env=env.to_dict(),
                         anatomy=anatomy.to_dict(), eval_episodes=self.eval_episodes, minutes=self.minutes,
                         demos=self.demos)

    def smoke(self) -> SweepSpec:
        """The same points at a token budget (first seed, 1 episode of at most 1 s, 20 pretraining updates, 1
        evaluation episode, at most 2 Optuna proposals): checks that a sweep file runs end to end, in minutes."""
        tiny = {"schedule.pretrain_updates": 20, "schedule.learning_starts": 32, "sac.batch_size": 32,
                "schedule.eval_every": 0, "env.max_episode_time_s": 1.0}
        spec = dataclasses.replace(self, episodes=1, eval_episodes=1, seeds=self.seeds[:1], minutes=None,
                                   samples=min(self.samples, 2) if self.search == "optuna" else self.samples,
                                   base={**self.base, **{k: v for k, v in tiny.items() if k not in self.parameters}})
        if self.search != "optuna":
            spec.trials()
        return spec

    def to_dict(self) -> dict[str, Any]:
        params = {k: (list(v) if isinstance(v, tuple) else _range_dict(v)) for k, v in self.parameters.items()}
        return {"format": SPEC_FORMAT, "preset": self.preset, "episodes": self.episodes, "seeds": list(self.seeds),
                "metric": self.metric, "mode": self.mode, "search": self.search, "samples": self.samples,
                "sampler_seed": self.sampler_seed, "eval_episodes": self.eval_episodes, "minutes": self.minutes,
                "demos": self.demos, "parameters": params, "base": dict(self.base)}

    def fingerprint(self) -> str:
        """A hash of everything that defines the sweep (a resume must find the same)."""
        return hashlib.sha256(json.dumps(self.to_dict(), sort_keys=True).encode()).hexdigest()[:16]


def _range_dict(r: Range) -> dict[str, Any]:
    cast = int if r.integer else float
    return {"low": cast(r.low), "high": cast(r.high), "log": r.log}


def _section(settings: dict[str, Any], namespace: str) -> dict[str, Any]:
    return {k.split(".", 1)[1]: v for k, v in settings.items() if k.startswith(namespace + ".")}


_FIELDS = {"reward": {f.name for f in fields(RewardWeights)}, "env": {f.name for f in fields(EnvConfig)},
           "anatomy": {f.name for f in fields(AnatomyParams)}}
_FIELDS["sac"] = {f.name for f in fields(TrainConfig().sac)}
_FIELDS["schedule"] = {f.name for f in fields(TrainConfig().schedule)}


def _check_key(source: str, table: str, key: str) -> None:
    namespace, dot, name = key.partition(".")
    if not dot or namespace not in NAMESPACES:
        raise SweepError(f"{source}: [{table}] {key!r} must look like namespace.field with namespace one of "
                         f"{', '.join(NAMESPACES)}")
    if name not in _FIELDS[namespace]:
        raise SweepError(f"{source}: [{table}] {key!r}: unknown parameter; {namespace}.<field> allows "
                         f"{', '.join(sorted(_FIELDS[namespace]))}")
    if key in RESERVED:
        raise SweepError(f"{source}: [{table}] {key!r} is set by the top-level key {RESERVED[key]!r}")


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _parse_parameter(source: str, key: str, value: Any) -> tuple[Any, ...] | Range:
    if isinstance(value, list):
        if not value:
            raise SweepError(f"{source}: [parameters] {key!r} is an empty list; give at least one value")
        return tuple(value)
    if isinstance(value, dict):
        unknown = sorted(set(value) - {"low", "high", "log"})
        if unknown or not {"low", "high"} <= set(value):
            raise SweepError(f"{source}: [parameters] {key!r} must be a list or {{ low = …, high = …, log = … }} "
                             f"(got keys {', '.join(sorted(value))})")
        lo, hi, log = value["low"], value["high"], value.get("log", False)
        if not (_is_number(lo) and _is_number(hi) and lo < hi) or not isinstance(log, bool) or (log and lo <= 0):
            raise SweepError(f"{source}: [parameters] {key!r}: need numbers low < high (low > 0 when log = true); "
                             f"got low={lo!r}, high={hi!r}, log={log!r}")
        integer = isinstance(lo, int) and isinstance(hi, int)
        return Range(lo if integer else float(lo), hi if integer else float(hi), log, integer)
    raise SweepError(f"{source}: [parameters] {key!r} must be a list (grid axis) or a range table, not {value!r}")


def parse_sweep(data: dict[str, Any], source: str = "sweep file", base_dir: str | Path | None = None) -> SweepSpec:
    """A :class:`SweepSpec` from the file's parsed TOML (every trial resolved once, to validate it); a relative
    ``demos`` path is taken from ``base_dir`` (the sweep file's folder), else from the current folder."""
    data = {k: v for k, v in data.items() if k != "format"}  # SweepSpec.to_dict() reads back
    unknown = sorted(set(data) - set(TOP_KEYS))
    if unknown:
        raise SweepError(f"{source}: unknown key(s) {', '.join(unknown)}; allowed: {', '.join(TOP_KEYS)}")
    preset = data.get("preset", "fast")
    if preset not in PRESETS:
        raise SweepError(f"{source}: preset {preset!r} is not known; allowed: {', '.join(PRESETS)}")
    episodes = data.get("episodes", PRESETS[preset].schedule.episodes)
    if not isinstance(episodes, int) or isinstance(episodes, bool) or episodes < 1:
        raise SweepError(f"{source}: episodes={episodes!r} must be an integer >= 1 (the budget per trial)")
    minutes = data.get("minutes")
    if minutes is not None and (not _is_number(minutes) or minutes <= 0):
        raise SweepError(f"{source}: minutes={minutes!r} must be a number > 0 (wall-clock budget per trial)")
    seeds = data.get("seeds", [0])
    if (not isinstance(seeds, list) or not seeds or len(set(seeds)) != len(seeds)
            or any(not isinstance(s, int) or isinstance(s, bool) or not 0 <= s < 2**31 for s in seeds)):
        raise SweepError(f"{source}: seeds={seeds!r} must be a non-empty list of distinct integers >= 0")
    metric = data.get("metric", "eval/success_rate")
    if metric not in TRIAL_METRICS:
        raise SweepError(f"{source}: metric={metric!r} is not a trial metric; allowed: {', '.join(TRIAL_METRICS)}")
    mode = data.get("mode", TRIAL_METRICS[metric])
    if mode not in ("max", "min"):
        raise SweepError(f"{source}: mode={mode!r} must be max or min")
    eval_episodes = data.get("eval_episodes", 5)
    if not isinstance(eval_episodes, int) or isinstance(eval_episodes, bool) or not 1 <= eval_episodes <= 1000:
        raise SweepError(f"{source}: eval_episodes={eval_episodes!r} must be an integer in [1, 1000]")
    raw_params, raw_base = data.get("parameters", {}), data.get("base", {})
    for table, raw in (("parameters", raw_params), ("base", raw_base)):
        if not isinstance(raw, dict):
            raise SweepError(f"{source}: [{table}] must be a table of namespace.field = value")
        for key in raw:
            _check_key(source, table, key)
    parameters = {k: _parse_parameter(source, k, v) for k, v in raw_params.items()}
    has_ranges = any(isinstance(v, Range) for v in parameters.values())
    search = data.get("search", "random" if has_ranges else "grid")
    if search not in SEARCHES:
        raise SweepError(f"{source}: search={search!r} must be one of {', '.join(SEARCHES)}")
    both = sorted(set(raw_params) & set(raw_base))
    if both and search != "one-at-a-time":  # there [base] holds the value a parameter keeps while others move
        raise SweepError(f"{source}: {', '.join(both)} both swept in [parameters] and fixed in [base]")
    if search in LIST_SEARCHES and has_ranges:
        raise SweepError(f"{source}: search = {search!r} takes lists only; a range needs search = \"random\"")
    samples = data.get("samples", 1 if search in LIST_SEARCHES else 8)
    if not isinstance(samples, int) or isinstance(samples, bool) or not 1 <= samples <= 100_000:
        raise SweepError(f"{source}: samples={samples!r} must be an integer in [1, 100000]")
    if search == "random" and not has_ranges:
        raise SweepError(f"{source}: search = {search!r} needs at least one range {{ low, high }} in [parameters]")
    if search == "optuna" and not parameters:
        raise SweepError(f"{source}: search = \"optuna\" needs at least one parameter in [parameters]")
    sampler_seed = data.get("sampler_seed", 0)
    if not isinstance(sampler_seed, int) or isinstance(sampler_seed, bool) or sampler_seed < 0:
        raise SweepError(f"{source}: sampler_seed={sampler_seed!r} must be an integer >= 0")
    demos = data.get("demos")
    if demos is not None:
        where = Path(base_dir) / demos if isinstance(demos, str) and base_dir is not None else Path(str(demos))
        if not isinstance(demos, str) or not where.is_dir():
            raise SweepError(f"{source}: demos={demos!r} is not a folder (a dataset from 'demos generate --out'; "
                             f"a relative path is taken from the sweep file's folder)")
        demos = str(where.resolve())
    spec = SweepSpec(preset=preset, episodes=episodes, seeds=tuple(seeds), metric=metric, mode=mode, search=search,
                     samples=samples, sampler_seed=sampler_seed, eval_episodes=eval_episodes,
                     minutes=float(minutes) if minutes is not None else None, demos=demos, parameters=parameters,
                     base=dict(raw_base), source=source)
    if search == "optuna":
        spec.check_extremes()
    else:
        spec.trials()  # every value validated now
    return spec


def load_sweep(path: str | Path) -> SweepSpec:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise SweepError(f"{path}: file not found") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SweepError(f"{path}: not valid TOML ({exc})") from None
    return parse_sweep(data, source=str(path), base_dir=path.parent)
