"""Demonstrations with images: a recorded dataset replayed through the endoscope camera (issue 15).

A :class:`~hysteroguide.trajectory.Trajectory` stores the scope's pose and force at every physics step but not
the tissue's node positions, and the camera draws the *deformed* tissue. So the images are made by re-simulating
every episode: the env rebuilt from the dataset's settings in the user observation mode, reset with the
episode's seed and stepped with its stored actions (the actions as the env received them: the recorder stores
them clipped, in float32). The env is deterministic, so this is the recorded episode; :func:`render_demo_images`
checks it -- the same rewards, terminations and truncations at every step, and the re-simulated trajectory's tip
and force at every physics step equal to the stored ones -- and refuses a dataset that does not replay (recorded
with other physics). The dataset itself is not changed.

:class:`ImageDemos` keeps each frame once: an episode of T steps has T + 1 frames (uint8 RGB, or float32 depth)
and T transitions, ``obs_frame``/``next_frame`` index them. At 64 px RGB that is 12.3 MB per 1000 transitions
(49 MB at 128 px), plus 36 bytes of pose and force per frame. :meth:`ImageDemos.save` writes one compressed
``.npz`` (the endoscope images compress well); :func:`cached_demo_images` keeps one per dataset and camera
setting in the cache, beside the cohort.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from .._io import cache_dir, json_default, savez
from .demos import DatasetError, Demos, disjoint_episode_ids

PROPRIO_KEYS = ("pose", "force")  # the user observation's numbers beside the image, in the order stored
IMAGE_CACHE_FORMAT = 1
TIP_TOLERANCE_M = 1e-9  # re-simulated vs stored tip (the same code on the same machine gives 0)
FORCE_TOLERANCE_N = 1e-6


@dataclass(frozen=True)
class ImageDemos:
    """Flattened image transitions over episodes: frames once each, transitions indexing them."""

    images: np.ndarray  # (M, H, W, C) uint8 RGB (or float32 depth), M = sum over episodes of (T + 1)
    proprio: np.ndarray  # (M, 9) float32: pose (cm, rad) then force (N), per frame
    obs_frame: np.ndarray  # (N,) int64: the frame of s
    next_frame: np.ndarray  # (N,) int64: the frame of s'
    actions: np.ndarray  # (N, 5) float32
    rewards: np.ndarray  # (N,) float64
    terminations: np.ndarray  # (N,) bool
    truncations: np.ndarray  # (N,) bool
    episode_ids: np.ndarray  # (N,) int64
    metadata: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.rewards)

    @property
    def nbytes(self) -> int:
        return int(sum(getattr(self, f).nbytes for f in _ARRAYS))

    def save(self, path: str | Path) -> Path:
        return savez(path, metadata_json=np.array(json.dumps(self.metadata, default=json_default)),
                     **{f: getattr(self, f) for f in _ARRAYS})

    @classmethod
    def load(cls, path: str | Path) -> ImageDemos:
        try:
            with np.load(path, allow_pickle=False) as z:
                return cls(**{f: z[f] for f in _ARRAYS}, metadata=json.loads(str(z["metadata_json"])))
        except (OSError, KeyError, ValueError) as exc:
            raise DatasetError(f"{path}: not a readable image demo file ({type(exc).__name__})") from None


_ARRAYS = ("images", "proprio", "obs_frame", "next_frame", "actions", "rewards", "terminations", "truncations",
           "episode_ids")


def concat_image_demos(parts: Sequence[ImageDemos], metadata: dict[str, Any] | None = None) -> ImageDemos:
    """Several image demo sets as one (e.g. every anatomy's of a bank cohort): frames and transitions in order,
    each part's frame indices moved past the frames before it and its episode ids past the ids before it (so no
    two parts' episodes share an id: n-step windows and episode ends stay within their episode)."""
    if not parts:
        raise DatasetError("no image demonstrations to join")
    frames = np.cumsum([0] + [len(p.images) for p in parts[:-1]])
    cat = np.concatenate
    return ImageDemos(
        images=cat([p.images for p in parts]), proprio=cat([p.proprio for p in parts]),
        obs_frame=cat([p.obs_frame + f for p, f in zip(parts, frames, strict=True)]),
        next_frame=cat([p.next_frame + f for p, f in zip(parts, frames, strict=True)]),
        actions=cat([p.actions for p in parts]), rewards=cat([p.rewards for p in parts]),
        terminations=cat([p.terminations for p in parts]), truncations=cat([p.truncations for p in parts]),
        episode_ids=cat(disjoint_episode_ids([p.episode_ids for p in parts])),
        metadata=metadata if metadata is not None else {"parts": [p.metadata for p in parts]})


def user_env_for(demos: Demos, image_px: int = 64, camera_image: str = "rgb"):
    """The dataset's env (anatomy, config, reward weights, backend) in the user observation mode, with the
    camera's observation image of ``image_px`` pixels (the camera changes no physics)."""
    from ..envs.settings import env_from_settings

    settings = json.loads(json.dumps(demos.env_settings))
    settings.setdefault("env_config", {}).update(camera_observation_px=int(image_px), camera_image=camera_image)
    settings["observation_mode"] = "user"
    return env_from_settings(settings)


def render_demo_images(demos: Demos, *, image_px: int = 64, camera_image: str = "rgb",
                       episodes: Sequence[int] | None = None,
                       progress: Callable[[int, int], None] | None = None) -> ImageDemos:
    """Re-simulate the episodes (indices into ``demos``; default all) in the user env and keep every
    observation; :class:`DatasetError` naming the episode and step where the replay departs from the record."""
    env = user_env_for(demos, image_px, camera_image)
    chosen = list(range(len(demos))) if episodes is None else [int(i) for i in episodes]
    images, proprio, obs_f, next_f, eps = [], [], [], [], []
    offset, max_tip, max_force = 0, 0.0, 0.0
    try:
        for k, index in enumerate(chosen):
            ep = demos[index]
            if ep.seed is None:
                raise DatasetError(f"{demos.path}: episode {ep.id} has no seed; it cannot be replayed")
            obs, _ = env.reset(seed=ep.seed)
            frames = [obs]
            for t, action in enumerate(ep.actions):
                obs, reward, terminated, truncated, _ = env.step(action)
                frames.append(obs)
                if (reward != ep.rewards[t] or terminated != ep.terminations[t]
                        or truncated != ep.truncations[t]):
                    raise DatasetError(f"{demos.path}: episode {ep.id} does not replay: step {t} gives reward "
                                       f"{reward!r} ({'terminated' if terminated else 'running'}), recorded "
                                       f"{ep.rewards[t]!r}; the physics changed since it was recorded "
                                       f"(regenerate the dataset)")
            tip, force = _compare(env.unwrapped.trajectory or env.unwrapped.current_trajectory(), ep, demos.path)
            max_tip, max_force = max(max_tip, tip), max(max_force, force)
            images.append(np.stack([f["image"] for f in frames]))
            proprio.append(np.stack([np.concatenate([f[key] for key in PROPRIO_KEYS]) for f in frames]))
            n = ep.n_steps
            obs_f.append(offset + np.arange(n))
            next_f.append(offset + 1 + np.arange(n))
            offset += n + 1
            eps.append(ep)
            if progress is not None:
                progress(k + 1, len(chosen))
    finally:
        env.close()
    cat = np.concatenate
    return ImageDemos(
        images=cat(images) if images else np.zeros((0, image_px, image_px, 3), np.uint8),
        proprio=(cat(proprio) if proprio else np.zeros((0, 9))).astype(np.float32),
        obs_frame=cat(obs_f).astype(np.int64) if obs_f else np.zeros(0, np.int64),
        next_frame=cat(next_f).astype(np.int64) if next_f else np.zeros(0, np.int64),
        actions=cat([e.actions for e in eps]).astype(np.float32) if eps else np.zeros((0, 5), np.float32),
        rewards=cat([e.rewards for e in eps]) if eps else np.zeros(0),
        terminations=cat([e.terminations for e in eps]) if eps else np.zeros(0, bool),
        truncations=cat([e.truncations for e in eps]) if eps else np.zeros(0, bool),
        episode_ids=cat([np.full(e.n_steps, e.id, np.int64) for e in eps]) if eps else np.zeros(0, np.int64),
        metadata={"source": str(demos.path), "dataset_id": demos.dataset_id, "episodes": [e.id for e in eps],
                  "image_px": image_px, "camera_image": camera_image, "max_tip_deviation_m": max_tip,
                  "max_force_deviation_N": max_force, "hysteroguide_version": __version__})


def _compare(replayed, ep, path) -> tuple[float, float]:
    """Largest |tip| and |force| differences between the replayed and the stored trajectory (checked)."""
    stored = ep.load_trajectory()
    if replayed.n_steps != stored.n_steps or replayed.outcome != stored.outcome:
        raise DatasetError(f"{path}: episode {ep.id} replays to {replayed.n_steps} physics steps "
                           f"({replayed.outcome}), recorded {stored.n_steps} ({stored.outcome})")
    tip = float(np.max(np.abs(replayed.tip_m - stored.tip_m), initial=0.0))
    force = float(np.max(np.abs(replayed.force_n - stored.force_n), initial=0.0))
    if tip > TIP_TOLERANCE_M or force > FORCE_TOLERANCE_N:
        raise DatasetError(f"{path}: episode {ep.id} does not replay: the tip departs by {tip:.3g} m and the force "
                           f"by {force:.3g} N from the stored trajectory (regenerate the dataset)")
    return tip, force


def cached_demo_images(demos: Demos, *, image_px: int = 64, camera_image: str = "rgb",
                       episodes: Sequence[int] | None = None,
                       progress: Callable[[int, int], None] | None = None) -> ImageDemos:
    """:func:`render_demo_images`, made once per (dataset, episodes, camera) into the cache and reused."""
    chosen = list(range(len(demos))) if episodes is None else [int(i) for i in episodes]
    key = hashlib.sha256(json.dumps({
        "source": str(Path(demos.path).resolve()), "dataset_id": demos.dataset_id, "v": __version__,
        "format": IMAGE_CACHE_FORMAT, "image_px": image_px, "camera_image": camera_image,
        "env": demos.env_settings, "episodes": [[demos[i].id, demos[i].seed, demos[i].n_steps,
                                                 demos[i].total_reward] for i in chosen]},
        sort_keys=True, default=json_default).encode()).hexdigest()[:16]
    path = cache_dir() / "demo-images" / f"images-{key}.npz"
    if path.is_file():
        try:
            return ImageDemos.load(path)
        except DatasetError:
            pass  # a damaged cache entry: made again
    images = render_demo_images(demos, image_px=image_px, camera_image=camera_image, episodes=chosen,
                                progress=progress)
    path.parent.mkdir(parents=True, exist_ok=True)
    images.save(path)
    return images
