"""An environment's settings as plain JSON data, and the environment rebuilt from them.

Datasets and trained policies store these settings so that what they were made on can be rebuilt and checked.
"""

from __future__ import annotations

import dataclasses
import json
from typing import Any

import gymnasium as gym

from .._io import json_default


def env_settings(env: gym.Env) -> dict[str, Any]:
    """Anatomy, config, reward weights, randomisation, backend (and a non-paper observation mode) of a (wrapped)
    cervical-passage env."""
    u = env.unwrapped
    out: dict[str, Any] = {"env_class": f"{type(u).__module__}.{type(u).__qualname__}"}
    for key, attr in (("anatomy", "base_anatomy"), ("env_config", "config"), ("reward_weights", "weights"),
                      ("randomization", "randomization")):
        value = getattr(u, attr, None)
        if value is None or not dataclasses.is_dataclass(value):
            continue
        if key == "randomization":
            out[key] = {k: list(v) for k, v in value.ranges.items()}
            if value.choices:  # a separate key, so settings without choices read exactly as before
                out["anatomy_choices"] = {"source": value.source, "anatomies": [c.to_dict() for c in value.choices]}
            continue
        out[key] = dataclasses.asdict(value)
    if isinstance(getattr(u, "backend", None), str):
        out["backend"] = u.backend
    if getattr(u, "observation_mode", "paper") != "paper":  # absent for the paper state (settings as before)
        out["observation_mode"] = u.observation_mode
    return json.loads(json.dumps(out, default=json_default))


def env_from_settings(settings: dict[str, Any], **overrides: Any):
    """A :class:`CervicalPassageEnv` with the stored anatomy, config, reward weights, randomisation, backend and
    observation mode."""
    from ..anatomy import AnatomyParams
    from .cervical_passage import CervicalPassageEnv
    from .config import AnatomyRandomization, EnvConfig, RewardWeights

    s = settings
    kwargs: dict[str, Any] = {}
    if "anatomy" in s:
        kwargs["anatomy"] = AnatomyParams.from_dict(s["anatomy"])
    if "env_config" in s:
        # settings written before issue 12 have no "tissue" and ran on the elastic model
        kwargs["config"] = EnvConfig(**{"tissue": "elastic", **s["env_config"]})
    if "reward_weights" in s:
        kwargs["reward_weights"] = RewardWeights(**s["reward_weights"])
    choices = s.get("anatomy_choices") or {}
    if s.get("randomization") or choices:
        kwargs["randomization"] = AnatomyRandomization(
            {k: tuple(v) for k, v in (s.get("randomization") or {}).items()},
            tuple(AnatomyParams.from_dict(a) for a in choices.get("anatomies", [])), str(choices.get("source", "")))
    if "backend" in s:
        kwargs["backend"] = s["backend"]
    if "observation_mode" in s:
        kwargs["observation_mode"] = s["observation_mode"]
    kwargs.update(overrides)
    return CervicalPassageEnv(**kwargs)
