"""Transition storage: a ring buffer of torch tensors for online data and the same type filled once from demos."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch


@dataclass(frozen=True)
class Batch:
    """A batch of transitions; ``done`` is 1.0 for terminations only (a time-limit truncation bootstraps)."""

    obs: torch.Tensor
    act: torch.Tensor
    rew: torch.Tensor
    next_obs: torch.Tensor
    done: torch.Tensor

    def __len__(self) -> int:
        return self.rew.shape[0]

    @staticmethod
    def cat(a: Batch, b: Batch) -> Batch:
        return Batch(*(torch.cat([x, y]) for x, y in zip(a.fields(), b.fields(), strict=True)))

    def fields(self) -> tuple[torch.Tensor, ...]:
        return self.obs, self.act, self.rew, self.next_obs, self.done


class TransitionBuffer:
    """Fixed-capacity FIFO of (obs, action, reward, next_obs, terminated) in float32 tensors."""

    def __init__(self, capacity: int, obs_dim: int, act_dim: int) -> None:
        self.capacity = int(capacity)
        self.obs = torch.zeros(self.capacity, obs_dim)
        self.act = torch.zeros(self.capacity, act_dim)
        self.rew = torch.zeros(self.capacity)
        self.next_obs = torch.zeros(self.capacity, obs_dim)
        self.done = torch.zeros(self.capacity)
        self.size = 0
        self.ptr = 0

    def __len__(self) -> int:
        return self.size

    @classmethod
    def from_arrays(cls, obs: np.ndarray, act: np.ndarray, rew: np.ndarray, next_obs: np.ndarray,
                    terminated: np.ndarray) -> TransitionBuffer:
        n = len(rew)
        buf = cls(max(n, 1), obs.shape[1], act.shape[1])
        buf.add_many(obs, act, rew, next_obs, terminated)
        return buf

    def add(self, obs: np.ndarray, act: np.ndarray, rew: float, next_obs: np.ndarray, terminated: bool) -> None:
        i = self.ptr
        self.obs[i] = torch.as_tensor(obs, dtype=torch.float32)
        self.act[i] = torch.as_tensor(act, dtype=torch.float32)
        self.rew[i] = float(rew)
        self.next_obs[i] = torch.as_tensor(next_obs, dtype=torch.float32)
        self.done[i] = float(terminated)
        self.ptr = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def add_many(self, obs, act, rew, next_obs, terminated) -> None:
        n = len(rew)
        if n == 0:
            return
        if n > self.capacity:  # only the newest fit
            obs, act, rew, next_obs, terminated = (x[-self.capacity:] for x in (obs, act, rew, next_obs, terminated))
            n = self.capacity
        idx = (self.ptr + np.arange(n)) % self.capacity
        for name, value in (("obs", obs), ("act", act), ("rew", rew), ("next_obs", next_obs), ("done", terminated)):
            getattr(self, name)[idx] = torch.as_tensor(np.asarray(value, dtype=np.float32))
        self.ptr = int((self.ptr + n) % self.capacity)
        self.size = min(self.size + n, self.capacity)

    def sample(self, n: int, generator: torch.Generator) -> Batch:
        if self.size == 0:
            raise RuntimeError("cannot sample from an empty buffer")
        idx = torch.randint(self.size, (n,), generator=generator)
        return Batch(self.obs[idx], self.act[idx], self.rew[idx], self.next_obs[idx], self.done[idx])

    def state_dict(self) -> dict[str, Any]:
        n = self.size
        return {"capacity": self.capacity, "size": n, "ptr": self.ptr, "obs": self.obs[:n].clone(),
                "act": self.act[:n].clone(), "rew": self.rew[:n].clone(), "next_obs": self.next_obs[:n].clone(),
                "done": self.done[:n].clone()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        n = int(state["size"])
        if int(state["capacity"]) != self.capacity or state["obs"].shape[1:] != self.obs.shape[1:]:
            raise ValueError(f"buffer of capacity {state['capacity']} and observation shape "
                             f"{tuple(state['obs'].shape[1:])} does not fit this one ({self.capacity}, "
                             f"{tuple(self.obs.shape[1:])})")
        for name in ("obs", "act", "rew", "next_obs", "done"):
            getattr(self, name)[:n] = state[name]
        self.size, self.ptr = n, int(state["ptr"])
