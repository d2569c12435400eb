"""The trained policy as a file (``policy.pt``): the actor's weights plus what it was trained on, and the critic.

A policy file holds only tensors and plain data, so it loads with ``torch.load(weights_only=True)``: opening one
runs no code from the file.

Format versions: 1 holds the actor only; 2 (written since issue 10) may add a ``critic`` entry -- the soft Q
members (and V for the paper's variant), the temperature, the discount and the agent's own training states --
which the instructor's critic opinion reads (:class:`PolicyCritic`). Both versions load; a version-1 file, or a
version-2 file saved without a critic, loads with ``critic=None``, and :func:`load_critic` then takes the critic
of the run's ``checkpoint.pt`` beside it (the final agent, with its own actor). Version 3 (issue 15) adds an
``encoder`` entry -- the :class:`~.encoders.PixelEncoder`'s spec and weights -- for a policy acting on the user
observation (``obs_dim`` is then the number of proprio values beside the image); it holds no critic (the
instructor reads the paper state). Policies without an encoder are still written as version 2, so older
releases read them. Version 4 is an ensemble (:func:`save_ensemble`, ``hysteroguide ensemble``): ``members``, each
an actor's weights with its hidden sizes and log-std bounds (and, for the ``vote`` rule, its critic's Q weights),
acting as one :class:`~.networks.ActorEnsemble` by its ``rule``; ``info.members`` names the files they came from
(path and sha256). It holds no critic for the instructor and no encoder.
"""

from __future__ import annotations

import dataclasses
import hashlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

import gymnasium as gym
import numpy as np
import torch

from .._io import write_with
from .encoders import PROPRIO_KEYS, PixelEncoder, proprio_dim
from .networks import ENSEMBLE_RULES, ActorEnsemble, QEnsemble, TanhGaussianPolicy, ValueNetwork

if TYPE_CHECKING:
    from .sac import SAC

POLICY_FORMAT = "hysteroguide-policy"
POLICY_VERSION = 2
ENCODER_POLICY_VERSION = 3  # a policy with an image encoder (issue 15)
ENSEMBLE_POLICY_VERSION = 4  # several actors acting as one
READABLE_POLICY_VERSIONS = (1, 2, 3, 4)
MAX_AGENT_STATES = 20_000  # agent states kept with the critic (a uniform subsample beyond this): ~1 MB [E]


class PolicyError(ValueError):
    """A policy file that is missing, unreadable, or does not fit an environment; the message names the file."""


@dataclasses.dataclass
class PolicyCritic:
    """The agent's critic as saved beside its actor: soft Q members Q_k(s, a), V(s) (paper variant only), the
    temperature alpha and discount gamma it was trained with, ``agent_states``: the observations of the
    agent's own replay buffer when it was saved (what the critic was trained on besides the demonstrations; the
    instructor's out-of-distribution gate measures distances to them), and ``actor``: the policy trained together
    with this critic, whose deterministic action mu(s) is the baseline of the advantage."""

    q: QEnsemble
    v: ValueNetwork | None
    alpha: float
    gamma: float
    variant: str
    agent_states: np.ndarray  # (N, obs_dim) float32
    actor: TanhGaussianPolicy
    source: str = ""  # where it was read from (the policy file, or the checkpoint beside it)

    @property
    def members(self) -> int:
        return self.q.members

    @torch.no_grad()
    def mu(self, obs: np.ndarray) -> np.ndarray:
        """The actor's deterministic actions, shape (N, act_dim)."""
        o = torch.as_tensor(np.asarray(obs, dtype=np.float32).reshape(-1, self.agent_states.shape[1]))
        return self.actor.deterministic(o).numpy().astype(np.float64)

    @torch.no_grad()
    def q_values(self, obs: np.ndarray, act: np.ndarray) -> np.ndarray:
        """Q_k(s, a) of every member, shape (members, N), for observations (N, obs_dim) and actions (N, act_dim)."""
        o = torch.as_tensor(np.asarray(obs, dtype=np.float32).reshape(-1, self.agent_states.shape[1]))
        a = torch.as_tensor(np.asarray(act, dtype=np.float32).reshape(len(o), -1))
        return self.q(o, a).numpy().astype(np.float64)

    def fingerprint(self) -> str:
        """SHA-256 of the critic's and its actor's weights (Q, V, mu, alpha): which critic a validation result
        belongs to."""
        h = hashlib.sha256()
        for sd in (self.q.state_dict(), self.v.state_dict() if self.v is not None else {}, self.actor.state_dict()):
            for k in sorted(sd):
                h.update(k.encode())
                h.update(sd[k].detach().to(torch.float32).contiguous().numpy().tobytes())
        h.update(np.float64(self.alpha).tobytes())
        return h.hexdigest()


def critic_state(agent: SAC, agent_states: np.ndarray | torch.Tensor,
                 weights: dict[str, Any] | None = None) -> dict[str, Any]:
    """The ``critic`` entry of a policy file (plain data and tensors) from a SAC agent: its current critic, or
    ``weights`` (``{"q", "v", "log_alpha"}``, e.g. kept from the best evaluation) in its place. At most
    ``MAX_AGENT_STATES`` agent states are kept (a uniform subsample, fixed generator)."""
    c = agent.config
    w = weights or critic_weights(agent)
    states = torch.as_tensor(np.asarray(agent_states, dtype=np.float32)).reshape(-1, agent.obs_dim)
    if len(states) > MAX_AGENT_STATES:
        keep = np.sort(np.random.default_rng(0).choice(len(states), MAX_AGENT_STATES, replace=False))
        states = states[torch.as_tensor(keep)]
    return {"variant": c.variant, "hidden_sizes": list(c.hidden_sizes), "n_critics": int(c.n_critics),
            "layer_norm": bool(c.layer_norm), "gamma": float(c.gamma),
            "q_state_dict": {k: v.detach().clone() for k, v in w["q"].items()},
            "v_state_dict": ({k: v.detach().clone() for k, v in w["v"].items()} if w.get("v") is not None else None),
            "log_alpha": float(w["log_alpha"]), "agent_states": states.clone()}


def critic_weights(agent: SAC) -> dict[str, Any]:
    """A detached copy of the agent's critic weights (Q members, V or None, log alpha)."""
    return {"q": {k: v.detach().clone() for k, v in agent.q.state_dict().items()},
            "v": ({k: v.detach().clone() for k, v in agent.v.state_dict().items()} if agent.v is not None else None),
            "log_alpha": float(agent.log_alpha.detach())}


@dataclasses.dataclass
class TrainedPolicy:
    """A deterministic policy ``action = policy(obs)`` (the tanh of the Gaussian mean); ``critic`` when the file
    holds one (see the module doc)."""

    net: TanhGaussianPolicy | ActorEnsemble
    obs_dim: int
    act_dim: int
    env_settings: dict[str, Any]
    info: dict[str, Any]
    path: Path | None = None
    critic: PolicyCritic | None = None
    encoder: PixelEncoder | None = None  # the user observation's image encoder (format 3)

    @torch.no_grad()
    def __call__(self, obs: np.ndarray | dict[str, np.ndarray]) -> np.ndarray:
        if self.encoder is not None:
            o = self.encoder(self.encoder.observe(obs))
        else:
            o = torch.as_tensor(np.asarray(obs, dtype=np.float32)).unsqueeze(0)
        return self.net.deterministic(o).squeeze(0).numpy().astype(np.float32)

    def check_env(self, env: gym.Env) -> None:
        """Refuse an environment whose spaces differ from the ones the policy was trained on."""
        space, act_shape = env.observation_space, env.action_space.shape
        if self.encoder is not None:
            image = tuple(self.encoder.image_shape)
            ok = isinstance(space, gym.spaces.Dict) and set(space.spaces) >= {"image", *PROPRIO_KEYS} and \
                space["image"].shape == image and proprio_dim(space) == self.obs_dim
            if not ok or act_shape != (self.act_dim,):
                raise PolicyError(f"{self.path or 'policy'}: trained on the user observation (image {image}, "
                                  f"{self.obs_dim} pose and force values) and actions ({self.act_dim},); the "
                                  f"environment has {space} and {act_shape} (make it with "
                                  f"observation_mode='user' and the policy's env settings)")
            return
        obs_shape = space.shape
        if obs_shape != (self.obs_dim,) or act_shape != (self.act_dim,):
            raise PolicyError(f"{self.path or 'policy'}: trained for observations ({self.obs_dim},) and actions "
                              f"({self.act_dim},); the environment has {obs_shape} and {act_shape}")


def save_policy(path: str | Path, net: TanhGaussianPolicy, *, obs_dim: int, act_dim: int, hidden_sizes: tuple,
                log_std_bounds: tuple[float, float], env_settings: dict[str, Any],
                info: dict[str, Any] | None = None, critic: dict[str, Any] | None = None,
                encoder: PixelEncoder | None = None) -> Path:
    """Write a policy file (format version 2; 3 with an image ``encoder``); ``critic`` is a :func:`critic_state`
    entry or None."""
    version = POLICY_VERSION if encoder is None else ENCODER_POLICY_VERSION
    data = {"format": POLICY_FORMAT, "version": version, "obs_dim": obs_dim, "act_dim": act_dim,
            "hidden_sizes": list(hidden_sizes), "log_std_bounds": list(log_std_bounds),
            "state_dict": {k: v.detach().clone() for k, v in net.state_dict().items()},
            "env_settings": env_settings, "info": info or {}}
    if critic is not None:
        data["critic"] = critic
    if encoder is not None:
        data["encoder"] = {"spec": encoder.spec(),
                           "state_dict": {k: v.detach().clone() for k, v in encoder.state_dict().items()}}
    return write_with(path, lambda p: torch.save(data, p))


def save_ensemble(path: str | Path, members: list[TrainedPolicy], rule: str = "mean") -> Path:
    """Write the policy file (format version 4) of ``members`` acting as one by ``rule`` (``mean`` or ``vote``, see
    :class:`~.networks.ActorEnsemble`). They must act on the paper observation and share their observation and
    action sizes and their env settings (what they were trained on); for the vote each must hold its critic (a
    policy file written since issue 10, or a vote ensemble). :class:`PolicyError` names the first that does not.
    An ensemble among the members adds its own members."""
    if rule not in ENSEMBLE_RULES:
        raise PolicyError(f"ensemble rule {rule!r}: choose one of {', '.join(ENSEMBLE_RULES)}")
    if len(members) < 2:
        raise PolicyError(f"an ensemble needs at least 2 policies, got {len(members)}")
    first = members[0]
    entries, sources = [], []
    for m in members:
        name = m.path or "policy"
        if m.encoder is not None:
            raise PolicyError(f"{name}: acts on the user observation (the endoscope image); an ensemble takes "
                              f"policies of the paper observation")
        if (m.obs_dim, m.act_dim) != (first.obs_dim, first.act_dim):
            raise PolicyError(f"{name}: observations ({m.obs_dim},) and actions ({m.act_dim},), against "
                              f"({first.obs_dim},) and ({first.act_dim},) of {first.path}")
        if m.env_settings != first.env_settings:
            keys = sorted(k for k in set(m.env_settings) | set(first.env_settings)
                          if m.env_settings.get(k) != first.env_settings.get(k))
            raise PolicyError(f"{name}: trained on other env settings than {first.path} ({', '.join(keys)})")
        if isinstance(m.net, ActorEnsemble):
            nets, critics = list(m.net.members), list(m.net.critics) if m.net.critics is not None else None
        else:
            nets, critics = [m.net], [m.critic.q] if m.critic is not None else None
        if rule == "vote" and critics is None:
            raise PolicyError(f"{name}: holds no critic, which the vote needs (a policy file from before issue 10, "
                              f"or a mean ensemble); use --rule mean")
        for i, net in enumerate(nets):
            entry = {"hidden_sizes": list(net.hidden), "log_std_bounds": [net.log_std_min, net.log_std_max],
                     "state_dict": {k: v.detach().clone() for k, v in net.state_dict().items()}}
            if rule == "vote":
                q = critics[i]
                entry["q"] = {"hidden_sizes": list(q.hidden_sizes), "n_critics": q.members,
                              "layer_norm": q.layer_norm,
                              "state_dict": {k: v.detach().clone() for k, v in q.state_dict().items()}}
            entries.append(entry)
        digest = hashlib.sha256(Path(m.path).read_bytes()).hexdigest() if m.path is not None else None
        sources.append({"path": str(m.path) if m.path is not None else None, "sha256": digest, "info": m.info})
    data = {"format": POLICY_FORMAT, "version": ENSEMBLE_POLICY_VERSION, "obs_dim": first.obs_dim,
            "act_dim": first.act_dim, "rule": rule, "members": entries, "env_settings": first.env_settings,
            "info": {"ensemble": rule, "members": sources}}
    return write_with(path, lambda p: torch.save(data, p))


def read_versioned(path: str | Path, fmt: str, version: int | tuple[int, ...], what: str,
                   error: type[ValueError]) -> dict[str, Any]:
    """A dict saved with ``torch.save`` carrying ``format`` = fmt and ``version`` (one of ``version`` when a
    tuple), read with ``weights_only``; ``error(one line naming the file)`` when it is missing, unreadable, of
    another format or version."""
    path = Path(path)
    versions = version if isinstance(version, tuple) else (version,)
    if not path.is_file():
        raise error(f"{path}: {what} not found")
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a damaged file
        raise error(f"{path}: not a readable {what} ({type(exc).__name__})") from None
    if not isinstance(data, dict) or data.get("format") != fmt:
        raise error(f"{path}: not a hysteroguide {what} (expected format {fmt!r})")
    if data.get("version") not in versions:
        raise error(f"{path}: {what} version {data.get('version')!r}; this release reads "
                    f"{' or '.join(str(v) for v in versions)}")
    return data


def load_policy(path: str | Path) -> TrainedPolicy:
    path = Path(path)
    data = read_versioned(path, POLICY_FORMAT, READABLE_POLICY_VERSIONS, "policy file", PolicyError)
    try:
        if data["version"] == ENSEMBLE_POLICY_VERSION:
            return _load_ensemble(path, data)
        lo, hi = data["log_std_bounds"]
        encoder = None
        if data.get("encoder") is not None:
            encoder = PixelEncoder.from_spec(data["encoder"]["spec"])
            encoder.load_state_dict(data["encoder"]["state_dict"])
            encoder.eval()
        in_dim = encoder.out_dim if encoder is not None else int(data["obs_dim"])
        net = TanhGaussianPolicy(in_dim, int(data["act_dim"]), tuple(data["hidden_sizes"]), lo, hi)
        net.load_state_dict(data["state_dict"])
        critic = (_load_critic(data["critic"], int(data["obs_dim"]), int(data["act_dim"]), net, f"{path}")
                  if data.get("critic") is not None else None)
    except (KeyError, RuntimeError, TypeError, ValueError) as exc:
        raise PolicyError(f"{path}: damaged policy file ({type(exc).__name__}: {str(exc).splitlines()[0]})") from None
    net.eval()
    return TrainedPolicy(net, int(data["obs_dim"]), int(data["act_dim"]), dict(data.get("env_settings") or {}),
                         dict(data.get("info") or {}), path, critic, encoder)


def _load_ensemble(path: Path, data: dict[str, Any]) -> TrainedPolicy:
    obs_dim, act_dim = int(data["obs_dim"]), int(data["act_dim"])
    nets, critics = [], []
    rule = str(data["rule"])
    for m in data["members"]:
        lo, hi = m["log_std_bounds"]
        net = TanhGaussianPolicy(obs_dim, act_dim, tuple(int(h) for h in m["hidden_sizes"]), lo, hi)
        net.load_state_dict(m["state_dict"])
        nets.append(net)
        if rule == "vote":
            c = m["q"]
            q = QEnsemble(obs_dim, act_dim, tuple(int(h) for h in c["hidden_sizes"]), int(c["n_critics"]),
                          layer_norm=bool(c["layer_norm"]))
            q.load_state_dict(c["state_dict"])
            critics.append(q)
    net = ActorEnsemble(nets, rule, critics if rule == "vote" else None)
    net.eval()
    return TrainedPolicy(net, obs_dim, act_dim, dict(data.get("env_settings") or {}), dict(data.get("info") or {}),
                         path)


def load_critic(path: str | Path) -> PolicyCritic:
    """The critic that goes with the policy file ``path``: its own ``critic`` entry (format 2), else the final
    agent of the training run's ``checkpoint.pt`` beside it (critic, its actor and its replay states -- an
    older policy file, or one selected by evaluation before issue 10); :class:`PolicyError` when neither has one."""
    path = Path(path)
    policy = load_policy(path)
    if policy.critic is not None:
        return policy.critic
    if isinstance(policy.net, ActorEnsemble):  # a checkpoint.pt beside it would be some other agent's critic
        raise PolicyError(f"{path}: an ensemble of {len(policy.net.members)} policies holds no critic; the critic's "
                          f"opinion needs one of its members' policy files")
    if policy.encoder is not None:
        raise PolicyError(f"{path}: the policy acts on the user observation (the endoscope image); the instructor's "
                          f"critic reads the paper state, so use a policy trained with the paper observation")
    ckpt = path.parent / "checkpoint.pt"
    if not ckpt.is_file():
        raise PolicyError(f"{path}: the policy file holds no critic and there is no checkpoint.pt beside it "
                          f"(retrain with this release, which saves the critic in policy.pt)")
    from .config import config_from_dict
    from .trainer import TrainingError, load_checkpoint

    try:
        ck = load_checkpoint(ckpt)
        c = config_from_dict(ck["config"]).sac
        agent, obs = ck["agent"], ck["replay"]["obs"]
        actor = TanhGaussianPolicy(policy.obs_dim, policy.act_dim, c.hidden_sizes, c.log_std_min, c.log_std_max)
        actor.load_state_dict(agent["policy"])
        entry = {"variant": c.variant, "hidden_sizes": list(c.hidden_sizes), "n_critics": c.n_critics,
                 "layer_norm": c.layer_norm, "gamma": c.gamma, "q_state_dict": agent["q"],
                 "v_state_dict": agent.get("v"), "log_alpha": float(agent["log_alpha"]), "agent_states": obs}
        return _load_critic(entry, policy.obs_dim, policy.act_dim, actor,
                            f"{ckpt} (episode {int(ck['episode'])})")
    except TrainingError as exc:
        raise PolicyError(str(exc)) from None
    except (KeyError, RuntimeError, TypeError, ValueError) as exc:
        raise PolicyError(f"{ckpt}: no usable critic ({type(exc).__name__}: {str(exc).splitlines()[0]})") from None


def _load_critic(c: dict[str, Any], obs_dim: int, act_dim: int, actor: TanhGaussianPolicy,
                 source: str) -> PolicyCritic:
    hidden = tuple(int(h) for h in c["hidden_sizes"])
    q = QEnsemble(obs_dim, act_dim, hidden, int(c["n_critics"]), layer_norm=bool(c["layer_norm"]))
    q.load_state_dict(c["q_state_dict"])
    q.eval()
    v = None
    if c.get("v_state_dict") is not None:
        v = ValueNetwork(obs_dim, hidden)
        v.load_state_dict(c["v_state_dict"])
        v.eval()
    states = np.asarray(c["agent_states"], dtype=np.float32).reshape(-1, obs_dim)
    actor.eval()
    return PolicyCritic(q, v, float(np.exp(float(c["log_alpha"]))), float(c["gamma"]), str(c["variant"]), states,
                        actor, source)
