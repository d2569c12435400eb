"""The image side of the agent: observations of the user env as tensors, the CNN encoder and DrQ's random shift.

The user observation (:mod:`hysteroguide.envs.observations`) is a ``Dict`` of the endoscope ``image`` (H, W, C),
the ``pose`` (6) and the ``force`` (3). The agent holds it as a :class:`PixelObs`: the image in its stored dtype
(uint8 for RGB: 4x smaller than float32, converted per batch) and the 9 proprioceptive numbers.

:class:`PixelEncoder` follows the encoder of SAC-AE (Yarats et al. 2019, "Improving Sample Efficiency in
Model-free Reinforcement Learning from Images") as DrQ uses it (Kostrikov, Yarats & Fergus 2020, "Image
Augmentation Is All You Need", arXiv:2004.13649): 3x3 convolutions with ReLU, a linear projection, LayerNorm and
tanh. It is smaller than theirs (3 layers of 16-32 channels, strides 2, instead of 4 layers of 32 channels, the
last three of stride 1), because it trains on one CPU core: at 64 px it costs about 2 M multiply-adds per image
(SAC-AE's: about 25 M). The features are concatenated with the pose and the force after the conv trunk. As in
SAC-AE and DrQ the encoder belongs to the critic: only the critic's loss trains it, the actor reads its output
detached; as in DrQ-v2 (Yarats et al. 2021, "Mastering Visual Continuous Control") there is no target encoder:
the target critic reads the online encoder's features of s' without gradient, which halves the encoder's
passes per update (see :meth:`~hysteroguide.agents.SAC.update_modern`).

:func:`random_shift` is DrQ's augmentation: pad the image by ``pad`` pixels replicating its border, then crop a
random H x W window -- a translation by up to +-``pad`` pixels (DrQ: pad 4 at 84 px). It is done by indexing with
clamped coordinates, which is the same as replicate padding and cropping, on uint8 images, with a seeded
generator.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch
from torch import nn

from ..datasets.images import PROPRIO_KEYS  # pose then force: concatenated in this order after the conv trunk


class PixelObs(NamedTuple):
    """A batch of user observations: ``image`` (B, H, W, C) in the stored dtype, ``proprio`` (B, 9) float32."""

    image: torch.Tensor
    proprio: torch.Tensor

    def __len__(self) -> int:
        return self.proprio.shape[0]

    def __getitem__(self, index):  # type: ignore[override]
        if isinstance(index, int):  # keep NamedTuple's field access by position
            return tuple.__getitem__(self, index)
        return PixelObs(self.image[index], self.proprio[index])

    @staticmethod
    def cat(a: PixelObs, b: PixelObs) -> PixelObs:
        return PixelObs(torch.cat([a.image, b.image]), torch.cat([a.proprio, b.proprio]))


def proprio_of(obs: dict[str, np.ndarray]) -> np.ndarray:
    """The 9 numbers of a user observation beside its image: pose (cm, rad) then force (N)."""
    return np.concatenate([np.asarray(obs[k], dtype=np.float32).reshape(-1) for k in PROPRIO_KEYS])


def proprio_dim(space) -> int:
    """How many proprio numbers a user observation space (a ``gymnasium.spaces.Dict``) has beside its image."""
    return int(sum(np.prod(space[k].shape) for k in PROPRIO_KEYS))


def pool_image(image: np.ndarray, k: int) -> np.ndarray:
    """``image`` (..., H, W, C) averaged over k x k blocks: (..., H/k, W/k, C) in the same dtype (uint8 rounded to
    the nearest level). A box filter before the subsampling, so no pixel's value is dropped (an anti-aliased
    downsample; rendering at the small size instead would alias the canal's edges). ``k = 1`` returns it as is."""
    if k == 1:
        return image
    *lead, h, w, c = image.shape
    if h % k or w % k:
        raise ValueError(f"an image of {h} x {w} px cannot be pooled over {k} x {k} blocks")
    blocks = image.reshape(*lead, h // k, k, w // k, k, c).astype(np.float32).mean(axis=(-4, -2))
    return np.rint(blocks).astype(np.uint8) if image.dtype == np.uint8 else blocks.astype(image.dtype)


def pixel_obs(obs: dict[str, np.ndarray], pool: int = 1) -> PixelObs:
    """One user observation as a batch of one (its image pooled over ``pool`` x ``pool`` blocks)."""
    return PixelObs(torch.as_tensor(np.ascontiguousarray(pool_image(obs["image"], pool))).unsqueeze(0),
                    torch.as_tensor(proprio_of(obs)).unsqueeze(0))


def shift_images(images: torch.Tensor, dy: torch.Tensor, dx: torch.Tensor) -> torch.Tensor:
    """Translate each image of (B, H, W, C) by (dy[b], dx[b]) pixels, the border replicated into what comes in:
    ``out[b, i, j] = images[b, clamp(i + dy[b]), clamp(j + dx[b])]``, i.e. replicate padding then a crop whose
    corner is offset by (dy, dx) from the centred one (|dy|, |dx| <= pad)."""
    b, h, w = images.shape[:3]
    pad = int(max(dy.abs().max(), dx.abs().max())) if b else 0
    rows = torch.arange(-pad, h + pad).clamp_(0, h - 1)
    cols = torch.arange(-pad, w + pad).clamp_(0, w - 1)
    padded = images.index_select(1, rows).index_select(2, cols)  # replicate padding, once for the batch
    out = torch.empty_like(images)
    for k, (y, x) in enumerate(zip((dy + pad).tolist(), (dx + pad).tolist(), strict=True)):
        out[k] = padded[k, y:y + h, x:x + w]  # one slice copy per image: much faster than a gather
    return out


def random_shift(images: torch.Tensor, pad: int, generator: torch.Generator) -> torch.Tensor:
    """DrQ's random shift: every image translated by its own integer offset, uniform in [-pad, pad] on each
    axis, with replicate padding (Kostrikov et al. 2020, section 3.1)."""
    if pad == 0:
        return images
    offsets = torch.randint(-pad, pad + 1, (2, images.shape[0]), generator=generator)
    return shift_images(images, offsets[0], offsets[1])


class PixelEncoder(nn.Module):
    """Image (B, H/pool, W/pool, C) + proprio (B, P) -> features (B, ``feature_dim`` + P).

    conv 3x3 stride 2 (16) -> conv 3x3 stride 2 (32) -> conv 3x3 stride 2 (32), ReLU after each, then
    Linear -> LayerNorm -> tanh to ``feature_dim`` (SAC-AE's head), then the proprio numbers appended unchanged.
    Pixels are scaled by ``1 / image_scale`` (255 for uint8 RGB; the far plane for depth in metres).
    ``image_shape`` is the env's image (H, W, C); with ``pool`` > 1 the encoder reads it averaged over pool x pool
    blocks (:func:`pool_image`, done by :meth:`observe` and by the buffers, once per observation), and
    ``input_shape`` is that pooled shape.
    """

    def __init__(self, image_shape: tuple[int, int, int], proprio_dim: int, feature_dim: int = 50,
                 image_scale: float = 255.0, pool: int = 1) -> None:
        super().__init__()
        h, w, c = image_shape
        if pool < 1 or h % pool or w % pool:
            raise ValueError(f"pool={pool} must be a positive divisor of the image's {h} x {w} px")
        self.image_shape, self.proprio_dim, self.feature_dim = tuple(image_shape), proprio_dim, feature_dim
        self.image_scale, self.pool = float(image_scale), int(pool)
        self.input_shape = (h // pool, w // pool, c)
        h, w = self.input_shape[:2]
        self.convs = nn.Sequential(nn.Conv2d(c, 16, 3, stride=2), nn.ReLU(), nn.Conv2d(16, 32, 3, stride=2),
                                   nn.ReLU(), nn.Conv2d(32, 32, 3, stride=2), nn.ReLU(), nn.Flatten())
        with torch.no_grad():
            flat = self.convs(torch.zeros(1, c, h, w)).shape[1]
        self.head = nn.Sequential(nn.Linear(flat, feature_dim), nn.LayerNorm(feature_dim), nn.Tanh())

    @property
    def out_dim(self) -> int:
        return self.feature_dim + self.proprio_dim

    def observe(self, obs: dict[str, np.ndarray]) -> PixelObs:
        """One user observation of the env, as this encoder reads it (a batch of one, the image pooled)."""
        return pixel_obs(obs, self.pool)

    def forward(self, obs: PixelObs) -> torch.Tensor:
        x = obs.image.permute(0, 3, 1, 2).contiguous().to(torch.float32).div_(self.image_scale)  # NHWC -> NCHW
        return torch.cat([self.head(self.convs(x)), obs.proprio], dim=-1)

    def spec(self) -> dict:
        """What rebuilds this encoder (stored in policy files)."""
        return {"image_shape": list(self.image_shape), "proprio_dim": self.proprio_dim,
                "feature_dim": self.feature_dim, "image_scale": self.image_scale, "pool": self.pool}

    @classmethod
    def from_spec(cls, spec: dict) -> PixelEncoder:
        return cls(tuple(int(v) for v in spec["image_shape"]), int(spec["proprio_dim"]), int(spec["feature_dim"]),
                   float(spec["image_scale"]), int(spec.get("pool", 1)))  # files before image_pool: 1


def augment(obs: PixelObs, pad: int, generator: torch.Generator) -> PixelObs:
    """``obs`` with DrQ's random shift applied to its images (the proprio numbers unchanged)."""
    return PixelObs(random_shift(obs.image, pad, generator), obs.proprio)


__all__ = ["PROPRIO_KEYS", "PixelEncoder", "PixelObs", "augment", "pixel_obs", "pool_image", "proprio_dim",
           "proprio_of", "random_shift", "shift_images"]
