"""Soft Actor-Critic: the paper's variant (Haarnoja et al. 2018: V, Q, pi) and a modern one (twin Q, learned alpha).

Both update functions follow one pattern: build every loss from the same batch and the same parameters, with
the graphs kept apart (targets under ``no_grad``, the critic frozen while the policy's loss goes through it),
so one ``backward`` of their sum gives each network exactly its own loss's gradient, and one Adam step (Adam is
per parameter, so this equals one optimiser per network) applies them. Then the targets move by Polyak
averaging, ``target <- (1 - tau) target + tau online``.

All randomness (initial weights, policy noise, the critic subset) comes from generators seeded by ``seed``;
the global torch RNG is not touched.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import torch

from .buffers import Batch
from .config import SACConfig
from .encoders import PixelEncoder, PixelObs, augment
from .networks import QEnsemble, TanhGaussianPolicy, ValueNetwork


class SAC:
    """A SAC agent for ``obs_dim`` observations and ``act_dim`` actions in [-1, 1].

    With ``image_shape`` (``config.observation == "user"``) the observations are :class:`~.encoders.PixelObs`:
    ``obs_dim`` is then the number of proprio values beside the image, and a :class:`~.encoders.PixelEncoder`
    turns them into the networks' input (no target copy of it: DrQ-v2's choice, see :mod:`.encoders`).
    """

    def __init__(self, obs_dim: int, act_dim: int, config: SACConfig, seed: int = 0, *,
                 image_shape: tuple[int, int, int] | None = None, image_scale: float = 255.0) -> None:
        self.config = config
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.image_shape = None if image_shape is None else tuple(int(v) for v in image_shape)
        c = config
        if (self.image_shape is not None) != (c.observation == "user"):
            raise ValueError(f"SACConfig.observation={c.observation!r} needs image_shape "
                             f"{'given' if c.observation == 'user' else 'None'}")
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            self.encoder = None
            in_dim = obs_dim
            if self.image_shape is not None:
                self.encoder = PixelEncoder(self.image_shape, obs_dim, c.encoder_features, image_scale,
                                            c.image_pool)
                in_dim = self.encoder.out_dim
            self.policy = TanhGaussianPolicy(in_dim, act_dim, c.hidden_sizes, c.log_std_min, c.log_std_max)
            self.q = QEnsemble(in_dim, act_dim, c.hidden_sizes, c.n_critics, layer_norm=c.layer_norm)
            self.v = ValueNetwork(in_dim, c.hidden_sizes, layer_norm=c.layer_norm) if c.variant == "paper" else None
        # the paper's variant bootstraps from a target V; the modern one from target Qs
        self.target = copy.deepcopy(self.v if self.v is not None else self.q)
        self.target.requires_grad_(False)
        self.log_alpha = torch.nn.Parameter(torch.tensor(float(np.log(c.alpha))), requires_grad=c.learn_alpha)
        self.target_entropy = float(-act_dim if c.target_entropy is None else c.target_entropy)
        params = [*self.policy.parameters(), *self.q.parameters()]
        if self.v is not None:
            params += list(self.v.parameters())
        if self.encoder is not None:
            params += list(self.encoder.parameters())
        if c.learn_alpha:
            params.append(self.log_alpha)
        self.optimizer = torch.optim.Adam(params, lr=c.learning_rate, fused=True)  # one kernel for all tensors
        self._online = list((self.v if self.v is not None else self.q).parameters())
        self._target = list(self.target.parameters())
        self.generator = torch.Generator().manual_seed(seed + 1)
        self.n_updates = 0

    def encode(self, obs: torch.Tensor | PixelObs) -> torch.Tensor:
        """The networks' input: the observation itself (vectors), or the encoder's features (images)."""
        return obs if self.encoder is None else self.encoder(obs)

    @property
    def alpha(self) -> float:
        return float(self.log_alpha.detach().exp())

    # --- acting -------------------------------------------------------------------------------------------
    @torch.no_grad()
    def act(self, obs: np.ndarray | dict[str, np.ndarray], deterministic: bool = False) -> np.ndarray:
        if self.encoder is not None:
            o = self.encoder(self.encoder.observe(obs))
        else:
            o = torch.as_tensor(np.asarray(obs, dtype=np.float32)).unsqueeze(0)
        a = self.policy.deterministic(o) if deterministic else self.policy.sample(o, self.generator)[0]
        return a.squeeze(0).numpy().astype(np.float32)

    # --- learning -----------------------------------------------------------------------------------------
    def update(self, batch: Batch) -> dict[str, torch.Tensor]:
        """One gradient step of every network on ``batch``; returns the (detached) losses. Image observations
        are first augmented, s and s' each with its own random shift (DrQ, K = M = 1 as in DrQ-v2)."""
        if self.encoder is not None and self.config.image_shift_px > 0:
            pad, g = self.config.image_shift_px, self.generator
            batch = Batch(augment(batch.obs, pad, g), batch.act, batch.rew, augment(batch.next_obs, pad, g),
                          batch.done, batch.demo, batch.horizon)
        losses = self.update_paper(batch) if self.config.variant == "paper" else self.update_modern(batch)
        self.n_updates += 1
        return losses

    def update_paper(self, b: Batch) -> dict[str, torch.Tensor]:
        """The paper's equations 3-6 (SAC, Haarnoja et al. 2018).

        J_V  = E_s [ 1/2 (V(s) - E_a~pi [Q(s,a) - alpha log pi(a|s)])^2 ]
        J_Q  = E_(s,a) [ 1/2 (Q(s,a) - (r + gamma (1 - d) V_target(s')))^2 ]   (gamma^k, r summed over k steps,
               for n-step transitions: ``SACConfig.n_step``)
        J_pi = E_s,eps [ alpha log pi(f(eps; s)|s) - Q(s, f(eps; s)) ]
        """
        alpha = self.log_alpha.exp()
        a_new, logp = self.policy.sample(b.obs, self.generator)
        self.q.requires_grad_(False)
        q_new = self.q(b.obs, a_new).min(0).values  # a gradient path to pi only
        self.q.requires_grad_(True)
        v_loss = 0.5 * (self.v(b.obs) - (q_new - alpha.detach() * logp).detach()).pow(2).mean()
        with torch.no_grad():
            q_hat = b.rew + self._discount(b) * (1.0 - b.done) * self.target(b.next_obs)
        q_loss = 0.5 * (self.q(b.obs, b.act) - q_hat).pow(2).mean(1).sum()
        pi_loss = (alpha.detach() * logp - q_new).mean()
        alpha_loss = self._alpha_loss(logp)
        self._step(v_loss + q_loss + pi_loss + alpha_loss)
        return {"value_loss": v_loss.detach(), "critic_loss": q_loss.detach(), "actor_loss": pi_loss.detach(),
                "alpha_loss": alpha_loss.detach(), "entropy": -logp.detach().mean(), "q": q_new.detach().mean()}

    def update_modern(self, b: Batch) -> dict[str, torch.Tensor]:
        """Twin-Q (or ensemble) SAC with a learned temperature (Haarnoja et al. 2018b; RLPD, Ball et al. 2023).

        y    = r + gamma (1 - d) (min_{k in K} Q_target_k(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s'),
               K a random subset of ``critic_subset`` members (gamma^k and s' k steps on, r the discounted sum
               of k rewards, for n-step transitions: ``SACConfig.n_step``)
        J_Q  = sum_k E [ 1/2 (Q_k(s,a) - y)^2 ]
        J_pi = E [ alpha log pi(a|s) - Qbar(s,a) ],  Qbar = min over members (<= 2) or their mean (ensembles)
               + bc_weight |Qbar| E_demo [ m(s,a) |mu(s) - a|^2 ]   (only with ``bc_weight`` > 0, below)
        J_alpha = E [ -log alpha (log pi(a|s) + target_entropy) ]

        With an image encoder f (SAC-AE, Yarats et al. 2019; DrQ, Kostrikov et al. 2020; DrQ-v2, Yarats et al.
        2021) every s above is f(s): J_Q trains f; the target reads f(s') without gradient (no target encoder, as
        in DrQ-v2); pi and J_pi read f(s) detached, so the actor's loss does not reach the encoder.

        The behaviour-cloning term (``bc_weight`` > 0) pulls the policy's mean action mu(s) = tanh(mean) towards
        the expert's action on the batch's demonstration transitions. It is scaled by the batch's mean |Qbar|, so
        its weight against the Q term does not drift as the critic's values grow (TD3+BC, Fujimoto & Gu 2021: their
        alpha = 2.5 is ``bc_weight`` = 1/2.5). With ``bc_q_filter`` the mask m(s,a) keeps only the transitions
        where the critic rates the expert's action above the policy's, min_k Q_k(s,a) > min_k Q_k(s,mu(s))
        (the Q-filter of Nair et al. 2018), so a critic that has learnt better than the expert is not overruled.
        """
        losses = self.modern_losses(b)
        self._step(losses["critic_loss"] + losses["actor_loss"] + losses["alpha_loss"])
        return {k: v.detach() for k, v in losses.items()}

    def modern_losses(self, b: Batch) -> dict[str, torch.Tensor]:
        """:meth:`update_modern`'s losses, still attached to their graphs (no step taken)."""
        c, alpha = self.config, self.log_alpha.exp()
        z = self.encode(b.obs)
        with torch.no_grad():
            z_next = self.encode(b.next_obs)
            a_next, logp_next = self.policy.sample(z_next, self.generator)
            q_next = self.target(z_next, a_next)
            if c.critic_subset < c.n_critics:
                q_next = q_next[torch.randperm(c.n_critics, generator=self.generator)[:c.critic_subset]]
            y = b.rew + self._discount(b) * (1.0 - b.done) * (q_next.min(0).values - alpha * logp_next)
        q_loss = 0.5 * (self.q(z, b.act) - y).pow(2).mean(1).sum()
        z = z.detach()
        a_new, logp = self.policy.sample(z, self.generator)
        self.q.requires_grad_(False)
        q_all = self.q(z, a_new)
        self.q.requires_grad_(True)
        q_new = q_all.min(0).values if c.n_critics <= 2 else q_all.mean(0)
        pi_loss = (alpha.detach() * logp - q_new).mean()
        alpha_loss = self._alpha_loss(logp)
        out = {"critic_loss": q_loss, "actor_loss": pi_loss, "alpha_loss": alpha_loss,
               "entropy": -logp.detach().mean(), "q": q_new.detach().mean()}
        if c.bc_weight > 0:
            bc, kept = self._bc_loss(z, b)
            out["actor_loss"] = pi_loss + c.bc_weight * q_new.detach().abs().mean() * bc
            out.update(bc_loss=bc.detach(), bc_kept=kept)
        return out

    def _bc_loss(self, z: torch.Tensor, b: Batch) -> tuple[torch.Tensor, torch.Tensor]:
        """The mean over the batch's demonstration transitions of m(s,a) |mu(s) - a|^2, and the fraction of
        them the Q-filter kept (see :meth:`update_modern`). Zero when the batch holds no demonstrations."""
        demo = torch.zeros_like(b.rew) if b.demo is None else b.demo
        mu = self.policy.deterministic(z)
        mask = demo
        if self.config.bc_q_filter:
            with torch.no_grad():
                better = self.q(z, b.act).min(0).values > self.q(z, mu).min(0).values
            mask = demo * better.to(demo.dtype)
        n_demo = demo.sum().clamp(min=1.0)
        bc = (mask * (mu - b.act).pow(2).sum(1)).sum() / n_demo
        return bc, (mask.sum() / n_demo).detach()

    def _discount(self, b: Batch) -> float | torch.Tensor:
        """gamma per transition: gamma^k for n-step transitions of k steps (:class:`~.buffers.NStepWriter`)."""
        return self.config.gamma if b.horizon is None else self.config.gamma ** b.horizon

    def _alpha_loss(self, logp: torch.Tensor) -> torch.Tensor:
        if not self.config.learn_alpha:
            return torch.zeros(())
        return -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()

    def _step(self, loss: torch.Tensor) -> None:
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()
        with torch.no_grad():
            torch._foreach_lerp_(self._target, self._online, self.config.tau)

    # --- persistence --------------------------------------------------------------------------------------
    def state_dict(self) -> dict[str, Any]:
        return {"policy": self.policy.state_dict(), "q": self.q.state_dict(),
                "v": self.v.state_dict() if self.v is not None else None, "target": self.target.state_dict(),
                "log_alpha": self.log_alpha.detach().clone(), "optimizer": self.optimizer.state_dict(),
                "generator": self.generator.get_state(), "n_updates": self.n_updates,
                **({"encoder": self.encoder.state_dict()} if self.encoder is not None else {})}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.policy.load_state_dict(state["policy"])
        self.q.load_state_dict(state["q"])
        if self.v is not None:
            self.v.load_state_dict(state["v"])
        self.target.load_state_dict(state["target"])
        if self.encoder is not None:
            self.encoder.load_state_dict(state["encoder"])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.generator.set_state(state["generator"])
        self.n_updates = int(state["n_updates"])

    def parameters_vector(self) -> torch.Tensor:
        """Every learned parameter flattened (for comparing two agents)."""
        nets = [self.policy, self.q, self.target] + ([self.v] if self.v is not None else []) + \
            ([self.encoder] if self.encoder is not None else [])
        return torch.cat([p.detach().reshape(-1) for n in nets for p in n.parameters()]
                         + [self.log_alpha.detach().reshape(1)])
