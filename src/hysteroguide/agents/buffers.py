"""Transition storage: ring buffers of torch tensors for online data, and the same types filled once from demos.

:class:`TransitionBuffer` holds vector observations (the paper state) in float32. :class:`ImageTransitionBuffer`
holds user observations (:class:`~.encoders.PixelObs`): the images in their own dtype (uint8 for RGB), each frame
once -- a transition's observation is the previous transition's next observation within an episode, so a frame
ring beside the transition ring stores about one image per transition instead of two (64 px RGB: 12.3 MB per
1000 transitions, against 98 MB as two float32 copies). Batches are gathered from it as uint8; the conversion to
float and the augmentation happen per batch, in the update (:meth:`~hysteroguide.agents.SAC.update`).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from .encoders import PixelObs, pool_image, proprio_of


@dataclass(frozen=True)
class Batch:
    """A batch of transitions; ``done`` is 1.0 for terminations only (a time-limit truncation bootstraps).

    ``demo`` marks the transitions drawn from the demonstrations (1.0) apart from the agent's own (0.0); None
    when the sampler did not say (then none count as demonstrations). ``horizon`` is each transition's number of
    environment steps k (an n-step transition, :class:`NStepWriter`: ``rew`` is then the discounted sum of k
    rewards and the target bootstraps with gamma^k); None means 1 for all."""

    obs: torch.Tensor | PixelObs
    act: torch.Tensor
    rew: torch.Tensor
    next_obs: torch.Tensor | PixelObs
    done: torch.Tensor
    demo: torch.Tensor | None = None
    horizon: torch.Tensor | None = None

    def __len__(self) -> int:
        return self.rew.shape[0]

    def as_demo(self, flag: bool = True) -> Batch:
        """The same transitions, every one marked as from the demonstrations (or, ``flag=False``, as not)."""
        return Batch(*self.fields(), torch.full_like(self.rew, float(flag)), self.horizon)

    @staticmethod
    def cat(a: Batch, b: Batch) -> Batch:
        parts = [PixelObs.cat(x, y) if isinstance(x, PixelObs) else torch.cat([x, y])
                 for x, y in zip(a.fields(), b.fields(), strict=True)]
        demo = None
        if a.demo is not None or b.demo is not None:
            demo = torch.cat([torch.zeros_like(x.rew) if x.demo is None else x.demo for x in (a, b)])
        horizon = None
        if a.horizon is not None or b.horizon is not None:
            horizon = torch.cat([torch.ones_like(x.rew) if x.horizon is None else x.horizon for x in (a, b)])
        return Batch(*parts, demo, horizon)

    def fields(self) -> tuple[torch.Tensor, ...]:
        return self.obs, self.act, self.rew, self.next_obs, self.done


class TransitionBuffer:
    """Fixed-capacity FIFO of (obs, action, reward, next_obs, terminated, horizon) in float32 tensors; the horizon
    is 1 except for n-step transitions (:class:`NStepWriter`)."""

    def __init__(self, capacity: int, obs_dim: int, act_dim: int) -> None:
        self.capacity = int(capacity)
        self.obs = torch.zeros(self.capacity, obs_dim)
        self.act = torch.zeros(self.capacity, act_dim)
        self.rew = torch.zeros(self.capacity)
        self.next_obs = torch.zeros(self.capacity, obs_dim)
        self.done = torch.zeros(self.capacity)
        self.horizon = torch.ones(self.capacity)
        self.size = 0
        self.ptr = 0

    def __len__(self) -> int:
        return self.size

    @classmethod
    def from_arrays(cls, obs: np.ndarray, act: np.ndarray, rew: np.ndarray, next_obs: np.ndarray,
                    terminated: np.ndarray, horizon: np.ndarray | None = None) -> TransitionBuffer:
        n = len(rew)
        buf = cls(max(n, 1), obs.shape[1], act.shape[1])
        buf.add_many(obs, act, rew, next_obs, terminated, horizon)
        return buf

    def add(self, obs: np.ndarray, act: np.ndarray, rew: float, next_obs: np.ndarray, terminated: bool,
            horizon: int = 1) -> None:
        i = self.ptr
        self.obs[i] = torch.as_tensor(obs, dtype=torch.float32)
        self.act[i] = torch.as_tensor(act, dtype=torch.float32)
        self.rew[i] = float(rew)
        self.next_obs[i] = torch.as_tensor(next_obs, dtype=torch.float32)
        self.done[i] = float(terminated)
        self.horizon[i] = float(horizon)
        self.ptr = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def add_many(self, obs, act, rew, next_obs, terminated, horizon=None) -> None:
        n = len(rew)
        if n == 0:
            return
        horizon = np.ones(n) if horizon is None else horizon
        if n > self.capacity:  # only the newest fit
            obs, act, rew, next_obs, terminated, horizon = (x[-self.capacity:] for x in
                                                            (obs, act, rew, next_obs, terminated, horizon))
            n = self.capacity
        idx = (self.ptr + np.arange(n)) % self.capacity
        for name, value in (("obs", obs), ("act", act), ("rew", rew), ("next_obs", next_obs), ("done", terminated),
                            ("horizon", horizon)):
            getattr(self, name)[idx] = torch.as_tensor(np.asarray(value, dtype=np.float32))
        self.ptr = int((self.ptr + n) % self.capacity)
        self.size = min(self.size + n, self.capacity)

    def sample(self, n: int, generator: torch.Generator) -> Batch:
        if self.size == 0:
            raise RuntimeError("cannot sample from an empty buffer")
        idx = torch.randint(self.size, (n,), generator=generator)
        return Batch(self.obs[idx], self.act[idx], self.rew[idx], self.next_obs[idx], self.done[idx],
                     horizon=self.horizon[idx])

    def state_dict(self) -> dict[str, Any]:
        n = self.size
        return {"capacity": self.capacity, "size": n, "ptr": self.ptr, "obs": self.obs[:n].clone(),
                "act": self.act[:n].clone(), "rew": self.rew[:n].clone(), "next_obs": self.next_obs[:n].clone(),
                "done": self.done[:n].clone(), "horizon": self.horizon[:n].clone()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        n = int(state["size"])
        if int(state["capacity"]) != self.capacity or state["obs"].shape[1:] != self.obs.shape[1:]:
            raise ValueError(f"buffer of capacity {state['capacity']} and observation shape "
                             f"{tuple(state['obs'].shape[1:])} does not fit this one ({self.capacity}, "
                             f"{tuple(self.obs.shape[1:])})")
        for name in ("obs", "act", "rew", "next_obs", "done"):
            getattr(self, name)[:n] = state[name]
        self.horizon[:n] = state["horizon"] if "horizon" in state else 1.0  # checkpoints from before n-step: 1
        self.size, self.ptr = n, int(state["ptr"])


class NStepWriter:
    """Turns one episode's one-step transitions into n-step ones, as they come.

    ``push(s_t, a_t, r_t, s_t+1, terminated, end)`` returns the transitions now complete:
    (s_t, a_t, R, s_t+k, terminated, k) with R = sum_{i<k} gamma^i r_t+i and k = n, or fewer at the end of the
    episode (``end``: terminated, truncated, or the last of a recorded episode). The critic's target is then
    R + gamma^k (1 - terminated) V(s_t+k) (:class:`Batch`'s ``horizon``). ``terminated`` is that of the last step
    summed, so a truncation still bootstraps, from the state it reached. n = 1 returns each transition as given.

    Multi-step targets as in Rainbow (Hessel et al. 2018, n = 3), DDPGfD (Vecerik et al. 2017, n = 10 on
    demonstrations) and DrQ-v2 (Yarats et al. 2021, n = 3). As there, the intermediate actions are the behaviour's
    and are not corrected for (no importance weights), and SAC's entropy bonus enters only at the bootstrap state.
    """

    def __init__(self, n: int, gamma: float) -> None:
        if int(n) < 1:
            raise ValueError(f"n-step horizon must be >= 1, got {n}")
        self.n, self.gamma = int(n), float(gamma)
        self._pending: deque[tuple[Any, Any, float]] = deque()  # (obs, act, reward) of steps not yet written

    def push(self, obs: Any, act: Any, rew: float, next_obs: Any, terminated: bool, end: bool
             ) -> list[tuple[Any, Any, float, Any, bool, int]]:
        self._pending.append((obs, act, float(rew)))
        out = []
        if len(self._pending) == self.n:
            out.append(self._pop(next_obs, bool(terminated)))
        if end:
            while self._pending:
                out.append(self._pop(next_obs, bool(terminated)))
        return out

    def _pop(self, next_obs: Any, terminated: bool) -> tuple[Any, Any, float, Any, bool, int]:
        k = len(self._pending)
        ret = sum(self.gamma ** i * r for i, (_, _, r) in enumerate(self._pending))
        obs, act, _ = self._pending.popleft()
        return obs, act, ret, next_obs, terminated, k


def episode_ends(terminations: np.ndarray, truncations: np.ndarray, episode_ids: np.ndarray) -> np.ndarray:
    """Where each recorded episode's last transition is: a termination, a truncation, or the episode id changing
    (or the data ending) after it."""
    ids = np.asarray(episode_ids)
    return np.asarray(terminations, bool) | np.asarray(truncations, bool) | np.append(ids[1:] != ids[:-1], True)


def recorded_n_step(rows: tuple[np.ndarray, ...], demos: Any, n: int, gamma: float) -> tuple[np.ndarray, ...]:
    """A demo set's (obs, act, rew, next_obs, terminated) as the buffers store them: as given for n = 1, else
    n-step within each recorded episode (``demos``' terminations, truncations and episode ids), with the horizon
    appended. ``obs`` and ``next_obs`` may be the rows themselves or frame indices (image demos)."""
    if n == 1:
        return rows
    return n_step_arrays(*rows, episode_ends(demos.terminations, demos.truncations, demos.episode_ids), n, gamma)


def n_step_arrays(obs: np.ndarray, act: np.ndarray, rew: np.ndarray, next_obs: np.ndarray, terminated: np.ndarray,
                  ends: np.ndarray, n: int, gamma: float) -> tuple[np.ndarray, ...]:
    """Recorded one-step transitions (in episode order; ``ends`` marks each episode's last) as n-step ones, one per
    step as before: (obs, act, R, next_obs, terminated, horizon); see :class:`NStepWriter`."""
    writer = NStepWriter(n, gamma)
    rows = [row for t in range(len(rew))
            for row in writer.push(t, None, rew[t], t, bool(terminated[t]), bool(ends[t]))]
    first = np.array([r[0] for r in rows], dtype=np.int64)
    last = np.array([r[3] for r in rows], dtype=np.int64)
    return (obs[first], act[first], np.array([r[2] for r in rows]), next_obs[last],
            np.array([r[4] for r in rows], dtype=bool), np.array([r[5] for r in rows], dtype=np.float32))


class ImageTransitionBuffer:
    """Fixed-capacity FIFO of user-observation transitions; each image stored once, in its own dtype.

    Two rings: ``capacity`` transitions (frame indices of s and s', the proprio numbers of both, action, reward,
    terminated) and ``frame_capacity`` frames (default 1.25 x capacity: one frame per transition plus the first
    frame of each episode, for episodes of 4 or more steps). Frames are allocated as they are first needed
    (doubling), so a large capacity costs memory only when filled. When a frame is overwritten, the oldest
    transitions that still refer to it are dropped first, so every live transition's frames are its own.
    With ``pool`` > 1, :meth:`add` stores each image averaged over pool x pool blocks
    (:func:`~.encoders.pool_image`); ``image_shape`` is then the pooled shape. n-step transitions (``horizon``,
    :class:`NStepWriter`) come in with s and s' k steps apart, so consecutive ones share no frame: each writes two,
    and a buffer that takes them needs ``frame_capacity`` of 2 x capacity to keep them all.
    """

    def __init__(self, capacity: int, image_shape: tuple[int, ...], image_dtype: torch.dtype, proprio_dim: int,
                 act_dim: int, frame_capacity: int | None = None, pool: int = 1) -> None:
        self.capacity, self.pool = int(capacity), int(pool)
        self.frame_capacity = max(2, int(frame_capacity or self.capacity + max(1, self.capacity // 4)))
        self.image_shape, self.image_dtype = tuple(image_shape), image_dtype
        self.frames = torch.zeros((min(self.frame_capacity, 1024), *self.image_shape), dtype=image_dtype)
        self.frame_ptr = 0  # next frame slot
        self.frames_written = 0
        self.obs_frame = torch.zeros(self.capacity, dtype=torch.int64)
        self.next_frame = torch.zeros(self.capacity, dtype=torch.int64)
        self.proprio = torch.zeros(self.capacity, proprio_dim)
        self.next_proprio = torch.zeros(self.capacity, proprio_dim)
        self.act = torch.zeros(self.capacity, act_dim)
        self.rew = torch.zeros(self.capacity)
        self.done = torch.zeros(self.capacity)
        self.horizon = torch.ones(self.capacity)
        self.size = 0
        self.ptr = 0  # next transition slot
        self._last_next: tuple[int, torch.Tensor] | None = None  # frame and proprio of the newest s'

    def __len__(self) -> int:
        return self.size

    @classmethod
    def from_frames(cls, frames: np.ndarray, proprio: np.ndarray, obs_frame: np.ndarray, next_frame: np.ndarray,
                    act: np.ndarray, rew: np.ndarray, terminated: np.ndarray,
                    horizon: np.ndarray | None = None) -> ImageTransitionBuffer:
        """A buffer holding exactly these transitions (frames and the indices into them, as an image demo set
        stores them: :class:`~hysteroguide.datasets.ImageDemos`; ``horizon``: n-step ones, :func:`n_step_arrays`
        of the frame indices)."""
        n, m = len(rew), len(frames)
        buf = cls(max(n, 1), frames.shape[1:], torch.from_numpy(np.asarray(frames[:0])).dtype, proprio.shape[1],
                  act.shape[1], frame_capacity=max(m, 2))
        buf.frames = torch.from_numpy(np.ascontiguousarray(frames))
        buf.frames_written = buf.frame_ptr = m
        buf.obs_frame[:n] = torch.as_tensor(obs_frame, dtype=torch.int64)
        buf.next_frame[:n] = torch.as_tensor(next_frame, dtype=torch.int64)
        buf.proprio[:n] = torch.as_tensor(np.asarray(proprio, dtype=np.float32)[obs_frame])
        buf.next_proprio[:n] = torch.as_tensor(np.asarray(proprio, dtype=np.float32)[next_frame])
        buf.act[:n] = torch.as_tensor(np.asarray(act, dtype=np.float32))
        buf.rew[:n] = torch.as_tensor(np.asarray(rew, dtype=np.float32))
        buf.done[:n] = torch.as_tensor(np.asarray(terminated, dtype=np.float32))
        if horizon is not None:
            buf.horizon[:n] = torch.as_tensor(np.asarray(horizon, dtype=np.float32))
        buf.size, buf.ptr = n, n % buf.capacity
        return buf

    @property
    def oldest(self) -> int:
        return (self.ptr - self.size) % self.capacity

    def add(self, obs: dict[str, np.ndarray], act: np.ndarray, rew: float, next_obs: dict[str, np.ndarray],
            terminated: bool, horizon: int = 1) -> None:
        image = torch.as_tensor(np.ascontiguousarray(pool_image(obs["image"], self.pool)))
        proprio = torch.as_tensor(proprio_of(obs))
        last = self._last_next
        if last is not None and torch.equal(self.frames[last[0]], image) and torch.equal(last[1], proprio):
            obs_f = last[0]  # the same episode goes on: s is the previous s'
        else:
            obs_f = self._write_frame(image)
        next_proprio = torch.as_tensor(proprio_of(next_obs))
        next_f = self._write_frame(torch.as_tensor(np.ascontiguousarray(pool_image(next_obs["image"], self.pool))))
        self._last_next = (next_f, next_proprio)
        i = self.ptr
        self.obs_frame[i], self.next_frame[i] = obs_f, next_f
        self.proprio[i], self.next_proprio[i] = proprio, next_proprio
        self.act[i] = torch.as_tensor(act, dtype=torch.float32)
        self.rew[i] = float(rew)
        self.done[i] = float(terminated)
        self.horizon[i] = float(horizon)
        self.ptr = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def _write_frame(self, image: torch.Tensor) -> int:
        slot = self.frame_ptr
        if self.frames_written >= self.frame_capacity:  # the ring has wrapped: free the slot's old frame
            while self.size and slot in (int(self.obs_frame[self.oldest]), int(self.next_frame[self.oldest])):
                self.size -= 1
        elif slot >= len(self.frames):  # grow (only before the first wrap, so the order of slots is kept)
            grown = torch.zeros((min(max(2 * len(self.frames), 1024), self.frame_capacity), *self.image_shape),
                                dtype=self.image_dtype)
            grown[:len(self.frames)] = self.frames
            self.frames = grown
        self.frames[slot] = image
        self.frame_ptr = (slot + 1) % self.frame_capacity
        self.frames_written += 1
        return slot

    def sample(self, n: int, generator: torch.Generator) -> Batch:
        if self.size == 0:
            raise RuntimeError("cannot sample from an empty buffer")
        idx = (self.oldest + torch.randint(self.size, (n,), generator=generator)) % self.capacity
        return Batch(PixelObs(self.frames[self.obs_frame[idx]], self.proprio[idx]), self.act[idx], self.rew[idx],
                     PixelObs(self.frames[self.next_frame[idx]], self.next_proprio[idx]), self.done[idx],
                     horizon=self.horizon[idx])

    def observations(self) -> PixelObs:
        """Every live transition's observation, oldest first."""
        idx = (self.oldest + torch.arange(self.size)) % self.capacity
        return PixelObs(self.frames[self.obs_frame[idx]], self.proprio[idx])

    _ARRAYS = ("obs_frame", "next_frame", "proprio", "next_proprio", "act", "rew", "done", "horizon")

    def state_dict(self) -> dict[str, Any]:
        filled = min(self.frames_written, self.frame_capacity)
        state = {"capacity": self.capacity, "frame_capacity": self.frame_capacity, "size": self.size,
                 "ptr": self.ptr, "frame_ptr": self.frame_ptr, "frames_written": self.frames_written,
                 "frames": self.frames[:filled].clone(),
                 "last_next": None if self._last_next is None else [self._last_next[0], self._last_next[1].clone()]}
        state.update({name: getattr(self, name).clone() for name in self._ARRAYS})
        return state

    def load_state_dict(self, state: dict[str, Any]) -> None:
        if (int(state["capacity"]), int(state["frame_capacity"])) != (self.capacity, self.frame_capacity) or \
                tuple(state["frames"].shape[1:]) != self.image_shape:
            raise ValueError(f"image buffer of capacity {state['capacity']} and image shape "
                             f"{tuple(state['frames'].shape[1:])} does not fit this one ({self.capacity}, "
                             f"{self.image_shape})")
        self.frames = state["frames"].clone()
        for name in self._ARRAYS:
            if name == "horizon" and name not in state:  # a checkpoint from before n-step targets: horizon 1
                self.horizon[:] = 1.0
            else:
                getattr(self, name)[:] = state[name]
        self.size, self.ptr = int(state["size"]), int(state["ptr"])
        self.frame_ptr, self.frames_written = int(state["frame_ptr"]), int(state["frames_written"])
        last = state.get("last_next")
        self._last_next = None if last is None else (int(last[0]), last[1].clone())
