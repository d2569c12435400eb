"""The trained policy as a file (``policy.pt``): the actor's weights plus what it was trained on.

A policy file holds only tensors and plain data, so it loads with ``torch.load(weights_only=True)``: opening one
runs no code from the file.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch

from .._io import write_with
from .networks import TanhGaussianPolicy

POLICY_FORMAT = "hysteroguide-policy"
POLICY_VERSION = 1


class PolicyError(ValueError):
    """A policy file that is missing, unreadable, or does not fit an environment; the message names the file."""


@dataclasses.dataclass
class TrainedPolicy:
    """A deterministic policy ``action = policy(obs)`` (the tanh of the Gaussian mean)."""

    net: TanhGaussianPolicy
    obs_dim: int
    act_dim: int
    env_settings: dict[str, Any]
    info: dict[str, Any]
    path: Path | None = None

    @torch.no_grad()
    def __call__(self, obs: np.ndarray) -> np.ndarray:
        o = torch.as_tensor(np.asarray(obs, dtype=np.float32)).unsqueeze(0)
        return self.net.deterministic(o).squeeze(0).numpy().astype(np.float32)

    def check_env(self, env: gym.Env) -> None:
        """Refuse an environment whose spaces differ from the ones the policy was trained on."""
        obs_shape, act_shape = env.observation_space.shape, env.action_space.shape
        if obs_shape != (self.obs_dim,) or act_shape != (self.act_dim,):
            raise PolicyError(f"{self.path or 'policy'}: trained for observations ({self.obs_dim},) and actions "
                              f"({self.act_dim},); the environment has {obs_shape} and {act_shape}")


def save_policy(path: str | Path, net: TanhGaussianPolicy, *, obs_dim: int, act_dim: int, hidden_sizes: tuple,
                log_std_bounds: tuple[float, float], env_settings: dict[str, Any],
                info: dict[str, Any] | None = None) -> Path:
    data = {"format": POLICY_FORMAT, "version": POLICY_VERSION, "obs_dim": obs_dim, "act_dim": act_dim,
            "hidden_sizes": list(hidden_sizes), "log_std_bounds": list(log_std_bounds),
            "state_dict": {k: v.detach().clone() for k, v in net.state_dict().items()},
            "env_settings": env_settings, "info": info or {}}
    return write_with(path, lambda p: torch.save(data, p))


def read_versioned(path: str | Path, fmt: str, version: int, what: str,
                   error: type[ValueError]) -> dict[str, Any]:
    """A dict saved with ``torch.save`` carrying ``format`` = fmt and ``version``, read with ``weights_only``;
    ``error(one line naming the file)`` when it is missing, unreadable, of another format or version."""
    path = Path(path)
    if not path.is_file():
        raise error(f"{path}: {what} not found")
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a damaged file
        raise error(f"{path}: not a readable {what} ({type(exc).__name__})") from None
    if not isinstance(data, dict) or data.get("format") != fmt:
        raise error(f"{path}: not a hysteroguide {what} (expected format {fmt!r})")
    if data.get("version") != version:
        raise error(f"{path}: {what} version {data.get('version')!r}; this release reads {version}")
    return data


def load_policy(path: str | Path) -> TrainedPolicy:
    path = Path(path)
    data = read_versioned(path, POLICY_FORMAT, POLICY_VERSION, "policy file", PolicyError)
    try:
        lo, hi = data["log_std_bounds"]
        net = TanhGaussianPolicy(int(data["obs_dim"]), int(data["act_dim"]), tuple(data["hidden_sizes"]), lo, hi)
        net.load_state_dict(data["state_dict"])
    except (KeyError, RuntimeError, TypeError, ValueError) as exc:
        raise PolicyError(f"{path}: damaged policy file ({type(exc).__name__}: {str(exc).splitlines()[0]})") from None
    net.eval()
    return TrainedPolicy(net, int(data["obs_dim"]), int(data["act_dim"]), dict(data.get("env_settings") or {}),
                         dict(data.get("info") or {}), path)
