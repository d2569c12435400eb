"""The networks: a tanh-squashed Gaussian policy, a soft value network and an ensemble of soft Q networks.

The Q ensemble keeps its members' weights stacked, shape (members, in, out), so a forward pass of all members
is one batched matrix product per layer (``torch.baddbmm``) rather than one small ``Linear`` per member.
"""

from __future__ import annotations

import math

import torch
from torch import nn
from torch.nn import functional as F

LOG_2 = math.log(2.0)


def mlp(in_dim: int, hidden: tuple[int, ...], out_dim: int, *, layer_norm: bool = False) -> nn.Sequential:
    layers: list[nn.Module] = []
    d = in_dim
    for h in hidden:
        layers.append(nn.Linear(d, h))
        if layer_norm:
            layers.append(nn.LayerNorm(h))
        layers.append(nn.ReLU())
        d = h
    layers.append(nn.Linear(d, out_dim))
    return nn.Sequential(*layers)


class EnsembleLinear(nn.Module):
    """``members`` independent affine maps applied to a (members, batch, in) tensor in one ``baddbmm``."""

    def __init__(self, members: int, in_dim: int, out_dim: int) -> None:
        super().__init__()
        self.weight = nn.Parameter(torch.empty(members, in_dim, out_dim))
        self.bias = nn.Parameter(torch.empty(members, 1, out_dim))
        bound = 1.0 / math.sqrt(in_dim)  # nn.Linear's default initialisation, per member
        nn.init.uniform_(self.weight, -bound, bound)
        nn.init.uniform_(self.bias, -bound, bound)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.baddbmm(self.bias, x, self.weight)


class QEnsemble(nn.Module):
    """``members`` soft Q networks Q_k(s, a); ``forward`` returns shape (members, batch)."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...], members: int, *,
                 layer_norm: bool = False) -> None:
        super().__init__()
        self.members = members
        self.hidden_sizes, self.layer_norm = tuple(hidden), layer_norm
        dims = (obs_dim + act_dim, *hidden)
        self.hidden = nn.ModuleList(EnsembleLinear(members, a, b) for a, b in zip(dims[:-1], dims[1:], strict=True))
        self.norms = (nn.ModuleList(nn.LayerNorm(h, elementwise_affine=False) for h in hidden)
                      if layer_norm else None)  # no affine: it would be shared by the members
        self.out = EnsembleLinear(members, dims[-1], 1)

    def forward(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        x = torch.cat([obs, act], dim=-1).unsqueeze(0).expand(self.members, -1, -1)
        for i, layer in enumerate(self.hidden):
            x = layer(x)
            if self.norms is not None:
                x = self.norms[i](x)
            x = F.relu(x)
        return self.out(x).squeeze(-1)


class ValueNetwork(nn.Module):
    """The soft state value V_psi(s) of SAC 2018 (Haarnoja et al., eq. 3); with ``layer_norm``, a LayerNorm after
    each hidden layer, as in the critics (the paper does not say how its networks are normalised)."""

    def __init__(self, obs_dim: int, hidden: tuple[int, ...], *, layer_norm: bool = False) -> None:
        super().__init__()
        self.net = mlp(obs_dim, hidden, 1, layer_norm=layer_norm)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs).squeeze(-1)


class TanhGaussianPolicy(nn.Module):
    """pi_phi(a|s): a = tanh(mu + sigma * eps), eps ~ N(0, I), with the change-of-variables log-density."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...], log_std_min: float = -20.0,
                 log_std_max: float = 2.0) -> None:
        super().__init__()
        self.trunk = mlp(obs_dim, hidden[:-1], hidden[-1]) if len(hidden) > 1 else nn.Linear(obs_dim, hidden[0])
        self.head = nn.Linear(hidden[-1], 2 * act_dim)
        self.act_dim, self.hidden = act_dim, tuple(hidden)
        self.log_std_min, self.log_std_max = log_std_min, log_std_max

    def _dist(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        mu, log_std = self.head(F.relu(self.trunk(obs))).chunk(2, dim=-1)
        return mu, log_std.clamp(self.log_std_min, self.log_std_max)

    def sample(self, obs: torch.Tensor, generator: torch.Generator | None = None
               ) -> tuple[torch.Tensor, torch.Tensor]:
        """A reparameterised action and its log-probability (shape (batch,))."""
        mu, log_std = self._dist(obs)
        eps = torch.randn(mu.shape, generator=generator, dtype=mu.dtype)
        u = mu + log_std.exp() * eps
        # log N(u; mu, sigma) - sum log(1 - tanh(u)^2), the latter written stably as 2 (log 2 - u - softplus(-2u))
        logp = (-0.5 * eps.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
        logp = logp - (2.0 * (LOG_2 - u - F.softplus(-2.0 * u))).sum(-1)
        return torch.tanh(u), logp

    def deterministic(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self._dist(obs)[0])


ENSEMBLE_RULES = ("mean", "vote")


class ActorEnsemble(nn.Module):
    """Several trained actors acting as one. Seeds of one configuration learn different passages of the same
    canal; where one of them stalls the others usually do not (measured in the README's anatomy bank section).
    Two rules:

    - ``"mean"``: the mean of the members' deterministic actions (each the tanh of its Gaussian mean), inside the
      action box;
    - ``"vote"``: each member proposes its deterministic action and the one the members' critics value most is
      taken: the mean over members i of min_k Q_i,k(s, a_j) (each critic's own pessimistic estimate, as in its
      training), argmax over the proposals j. A chosen action is always one a member would take, never a
      compromise between two passages that neither would (averaging two ways round a fold can run into it).
      Needs ``critics`` (one :class:`QEnsemble` per actor, trained with it on the same reward).

    Only the deterministic action is defined: an ensemble is for acting, not for training."""

    def __init__(self, members: list[TanhGaussianPolicy], rule: str = "mean",
                 critics: list[QEnsemble] | None = None) -> None:
        super().__init__()
        if not members:
            raise ValueError("an ensemble needs at least one member")
        if rule not in ENSEMBLE_RULES:
            raise ValueError(f"ensemble rule {rule!r}: choose one of {', '.join(ENSEMBLE_RULES)}")
        if rule == "vote" and (critics is None or len(critics) != len(members)):
            raise ValueError(f"the vote needs one critic per member ({len(members)}), got "
                             f"{0 if critics is None else len(critics)}")
        self.members = nn.ModuleList(members)
        self.critics = nn.ModuleList(critics) if critics is not None else None
        self.rule = rule
        self.act_dim = members[0].act_dim

    def proposals(self, obs: torch.Tensor) -> torch.Tensor:
        """Every member's deterministic action, shape (members, batch, act_dim)."""
        return torch.stack([m.deterministic(obs) for m in self.members])

    def deterministic(self, obs: torch.Tensor) -> torch.Tensor:
        acts = self.proposals(obs)
        if self.rule == "mean":
            return acts.mean(0)
        k, b = acts.shape[:2]
        o = obs.unsqueeze(0).expand(k, *obs.shape).reshape(k * b, -1)
        a = acts.reshape(k * b, -1)
        score = torch.stack([q(o, a).min(0).values for q in self.critics]).mean(0).reshape(k, b)
        best = score.argmax(0)  # (batch,): the first of equal scores
        return acts[best, torch.arange(b)]
