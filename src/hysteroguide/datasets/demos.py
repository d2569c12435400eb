"""Reading demonstration datasets: the layout on disk, the loaded records (:class:`Demos`, :class:`DemoEpisode`,
:class:`Transitions`) and :func:`load_demos`, which checks every file against the others and names the one at
fault. The writer, which builds each generation of a dataset atomically, is :mod:`hysteroguide.datasets.store`;
see its module doc for the layout and the atomicity.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from ..trajectory import Trajectory, TrajectoryError
from . import _generations as _gen

REWARD_TERMS = ("checkpoint", "force", "time", "distance")  # RewardWeights' fields; info keys reward_<name>

DEFAULT_DATASET_ID = "hysteroguide/cervical-passage/experts-v0"
INDEX_FILE = "episodes.json"
TRAJECTORY_DIR = "trajectories"
DATA_DIR = "data"
METADATA_FILE = "metadata.json"  # Minari's
HDF5_FILE = "main_data.hdf5"  # Minari's HDF5 storage
NAMESPACE_FILE = "namespace_metadata.json"  # Minari's
INDEX_FORMAT = "hysteroguide-demos/1"


class DatasetError(ValueError):
    """A demonstration dataset is missing, corrupt, truncated or inconsistent (the message names the file)."""


# --- records ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class DemoEpisode:
    """One stored episode as numpy arrays; ``observations`` has one row more than ``actions``."""

    id: int
    seed: int | None
    observations: np.ndarray  # (T+1, 12) float32
    actions: np.ndarray  # (T, 5) float32
    rewards: np.ndarray  # (T,) float64
    terminations: np.ndarray  # (T,) bool
    truncations: np.ndarray  # (T,) bool
    infos: dict[str, Any]  # each T+1 entries (reset info first); strings as lists of str
    outcome: str
    metadata: dict[str, Any]
    trajectory_path: Path | None

    @property
    def n_steps(self) -> int:
        return len(self.actions)

    @property
    def total_reward(self) -> float:
        return float(np.sum(self.rewards))

    def load_trajectory(self) -> Trajectory:
        if self.trajectory_path is None:
            raise DatasetError(f"episode {self.id} has no trajectory file")
        try:
            return Trajectory.load(self.trajectory_path)
        except TrajectoryError as exc:
            raise DatasetError(_one_line(exc)) from None


@dataclass(frozen=True)
class Transitions:
    """Flattened (s, a, r, s', terminated) over all episodes, for RL replay buffers."""

    observations: np.ndarray  # (N, 12)
    actions: np.ndarray  # (N, 5)
    rewards: np.ndarray  # (N,)
    next_observations: np.ndarray  # (N, 12)
    terminations: np.ndarray  # (N,) bool: s' is terminal (no bootstrapping)
    truncations: np.ndarray  # (N,) bool: the episode was cut after this step (bootstrap from s')
    episode_ids: np.ndarray  # (N,) int

    def __len__(self) -> int:
        return len(self.rewards)


def disjoint_episode_ids(parts: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Each part's episode ids moved past every id of the parts before it, so that sets joined in order share no
    episode (n-step windows and episode ends stay within their own episode)."""
    offsets = np.cumsum([0] + [int(ids.max()) + 1 if len(ids) else 0 for ids in parts[:-1]])
    return [np.asarray(ids) + off for ids, off in zip(parts, offsets, strict=True)]


class Demos(Sequence[DemoEpisode]):
    """A loaded dataset: its episodes, dataset metadata, transitions and trajectories."""

    def __init__(self, path: Path, dataset_id: str, metadata: dict[str, Any], episodes: list[DemoEpisode]) -> None:
        self.path = path
        self.dataset_id = dataset_id
        self.metadata = metadata
        self.episodes: tuple[DemoEpisode, ...] = tuple(episodes)

    def __len__(self) -> int:
        return len(self.episodes)

    def __getitem__(self, index):  # type: ignore[override]
        return self.episodes[index]

    def __iter__(self) -> Iterator[DemoEpisode]:
        return iter(self.episodes)

    def __repr__(self) -> str:
        return f"Demos({self.dataset_id!r}, {len(self)} episodes, {self.total_steps} steps, path={str(self.path)!r})"

    @property
    def total_steps(self) -> int:
        return sum(ep.n_steps for ep in self.episodes)

    @property
    def env_settings(self) -> dict[str, Any]:
        return dict(self.metadata.get("env_settings") or {})

    def transitions(self, reward_weights: Mapping[str, float] | None = None) -> Transitions:
        """The flattened transitions; with ``reward_weights`` (the env's ``RewardWeights`` as a mapping: checkpoint,
        force, time, distance) the rewards are relabelled from the four recorded reward terms, scaled from the
        weights the dataset was recorded with -- what a sweep over the reward coefficients learns from."""
        obs_shape = tuple(self.metadata.get("observation_shape", ()))
        act_shape = tuple(self.metadata.get("action_shape", ()))
        eps = self.episodes
        rewards = [ep.rewards for ep in eps]
        if reward_weights is not None:
            rewards = [self._relabelled(ep, reward_weights) for ep in eps]

        def cat(arrays: list[np.ndarray], shape: tuple[int, ...], dtype: Any) -> np.ndarray:
            return np.concatenate(arrays) if arrays else np.zeros((0, *shape), dtype=dtype)

        return Transitions(
            observations=cat([ep.observations[:-1] for ep in eps], obs_shape, np.float32),
            actions=cat([ep.actions for ep in eps], act_shape, np.float32),
            rewards=cat(rewards, (), np.float64),
            next_observations=cat([ep.observations[1:] for ep in eps], obs_shape, np.float32),
            terminations=cat([ep.terminations for ep in eps], (), bool),
            truncations=cat([ep.truncations for ep in eps], (), bool),
            episode_ids=cat([np.full(ep.n_steps, ep.id, dtype=np.int64) for ep in eps], (), np.int64),
        )

    def _relabelled(self, ep: DemoEpisode, weights: Mapping[str, float]) -> np.ndarray:
        recorded = dict(self.env_settings.get("reward_weights") or {})
        if set(weights) != set(REWARD_TERMS) or set(recorded) != set(REWARD_TERMS):
            raise DatasetError(f"{self.path}: reward relabelling needs the weights {', '.join(REWARD_TERMS)} "
                               f"(recorded: {', '.join(sorted(recorded)) or 'none'})")
        out = np.zeros(ep.n_steps)
        for name in REWARD_TERMS:
            key = f"reward_{name}"
            if key not in ep.infos:
                raise DatasetError(f"{self.path}: episode {ep.id} has no recorded term {key!r} to relabel")
            term = np.asarray(ep.infos[key], dtype=np.float64)[1:]  # [0] is the reset's
            if recorded[name] == 0:
                if weights[name] != 0:
                    raise DatasetError(f"{self.path}: the reward term {name!r} was recorded with weight 0; it cannot "
                                       f"be relabelled to {weights[name]}")
                continue
            out += term * (float(weights[name]) / float(recorded[name]))
        return out

    def trajectories(self) -> list[Trajectory]:
        return [ep.load_trajectory() for ep in self.episodes]

    def minari(self):
        """The same data as a :class:`minari.MinariDataset`."""
        from minari import MinariDataset

        return MinariDataset(self.path / DATA_DIR)

    def make_env(self, **overrides: Any):
        """A :class:`CervicalPassageEnv` with the recorded anatomy, config, reward weights and backend."""
        from ..envs.settings import env_from_settings

        return env_from_settings(self.env_settings, **overrides)


def dataset_dir(root: str | os.PathLike, dataset_id: str = DEFAULT_DATASET_ID) -> Path:
    """The dataset's folder under ``root`` (where Minari looks for it with ``MINARI_DATASETS_PATH=root``)."""
    from minari.dataset.minari_dataset import parse_dataset_id

    try:
        parse_dataset_id(dataset_id)
    except ValueError as exc:
        raise DatasetError(_one_line(exc)) from None
    return Path(root).absolute() / dataset_id  # Minari mis-joins a relative data path (a doubled prefix)


# --- reading ------------------------------------------------------------------------------------------------
def load_demos(root: str | os.PathLike, dataset_id: str = DEFAULT_DATASET_ID) -> Demos:
    """Read a dataset written by :class:`DemoDataset`; :class:`DatasetError` names the file at fault."""
    path = dataset_dir(root, dataset_id)
    with _gen.lock(path, shared=True):
        return _read(path, dataset_id)


def _read(path: Path, dataset_id: str, check_from: int | None = None) -> Demos:
    meta = _read_metadata(path, dataset_id)
    index = _read_index(path)
    h5_file = path / DATA_DIR / HDF5_FILE
    n = int(meta.get("total_episodes", -1))
    records = index["episodes"]
    if len(records) != n:
        raise DatasetError(f"{path / INDEX_FILE}: lists {len(records)} episodes, "
                           f"{path / DATA_DIR / METADATA_FILE} says {n}")
    if not h5_file.is_file():
        raise DatasetError(f"{h5_file}: missing dataset data file")
    h5py = _h5py()
    try:
        with h5py.File(h5_file, "r") as f:
            groups = len(f.keys())
    except Exception as exc:  # noqa: BLE001 - h5py raises OSError, KeyError, RuntimeError...
        raise DatasetError(f"{h5_file}: corrupt or truncated HDF5 file ({_one_line(exc)})") from None
    if groups != n:
        raise DatasetError(f"{h5_file}: holds {groups} episodes, {path / DATA_DIR / METADATA_FILE} says {n}")
    try:
        from minari import MinariDataset

        data = list(MinariDataset(path / DATA_DIR).iterate_episodes())
    except Exception as exc:  # noqa: BLE001
        raise DatasetError(f"{h5_file}: unreadable Minari data ({type(exc).__name__}: {_one_line(exc)})") from None
    obs_shape = tuple(meta["observation_space"].shape or ())
    act_shape = tuple(meta["action_space"].shape or ())
    episodes = []
    for rec, ep in zip(records, data, strict=True):
        i = int(ep.id)
        obs = np.asarray(ep.observations)
        act = np.asarray(ep.actions)
        t = len(ep.rewards)
        if obs.shape != (t + 1, *obs_shape) or act.shape != (t, *act_shape) or len(ep.terminations) != t \
                or len(ep.truncations) != t:
            raise DatasetError(f"{h5_file}: episode_{i} has observations {obs.shape}, actions {act.shape}, "
                               f"{t} rewards")
        if not isinstance(rec, dict) or rec.get("id") != i or rec.get("n_steps") != t:
            raise DatasetError(f"{path / INDEX_FILE}: entry {i} does not match episode_{i} of {h5_file}")
        traj = None
        if rec.get("trajectory"):
            traj = path / rec["trajectory"]
            if not traj.is_file():
                raise DatasetError(f"{traj}: missing trajectory file of episode {i}")
            if check_from is not None and i >= check_from:  # a writer verifying what it added
                try:
                    Trajectory.load(traj)
                except TrajectoryError as exc:
                    raise DatasetError(_one_line(exc)) from None
        episodes.append(DemoEpisode(
            id=i, seed=rec.get("seed"), observations=obs, actions=act,
            rewards=np.asarray(ep.rewards, dtype=np.float64), terminations=np.asarray(ep.terminations, dtype=bool),
            truncations=np.asarray(ep.truncations, dtype=bool), infos=_decode_infos(ep.infos or {}),
            outcome=str(rec.get("outcome", "")), metadata=dict(rec.get("metadata") or {}), trajectory_path=traj))
    public_meta = {k: v for k, v in meta.items() if k not in ("observation_space", "action_space")}
    return Demos(path, dataset_id, public_meta, episodes)


def _read_json(file: Path, what: str) -> Any:
    try:
        text = file.read_text()
    except FileNotFoundError:
        raise DatasetError(f"{file}: missing {what} file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{file}: unreadable {what} file ({_one_line(exc)})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise DatasetError(f"{file}: corrupt {what} file ({_one_line(exc)})") from None


def _read_metadata(path: Path, dataset_id: str) -> dict[str, Any]:
    if not path.is_dir():
        raise DatasetError(f"{path}: no dataset {dataset_id!r} (folder not found)")
    file = path / DATA_DIR / METADATA_FILE
    meta = _read_json(file, "dataset metadata")
    if not isinstance(meta, dict):
        raise DatasetError(f"{file}: not a Minari metadata file")
    missing = [k for k in ("dataset_id", "total_episodes", "data_format", "observation_space", "action_space",
                           "minari_version") if k not in meta]
    if missing:
        raise DatasetError(f"{file}: not a Minari metadata file (missing {', '.join(missing)})")
    if meta["dataset_id"] != dataset_id:
        raise DatasetError(f"{file}: holds dataset {meta['dataset_id']!r}, expected {dataset_id!r}")
    if meta["data_format"] != "hdf5":
        raise DatasetError(f"{file}: data format {meta['data_format']!r}, expected 'hdf5'")
    meta["observation_space"] = _deserialize_space(meta, "observation_space", path)
    meta["action_space"] = _deserialize_space(meta, "action_space", path)
    return meta


def _deserialize_space(meta: dict[str, Any], key: str, path: Path) -> gym.spaces.Space:
    value = meta[key]
    if isinstance(value, gym.spaces.Space):
        return value
    from minari.serialization import deserialize_space

    try:
        return deserialize_space(value)
    except Exception as exc:  # noqa: BLE001
        raise DatasetError(f"{path / DATA_DIR / METADATA_FILE}: bad {key} ({_one_line(exc)})") from None


def _read_index(path: Path) -> dict[str, Any]:
    file = path / INDEX_FILE
    index = _read_json(file, "episode index")
    if not isinstance(index, dict) or index.get("format") != INDEX_FORMAT or not isinstance(index.get("episodes"),
                                                                                            list):
        raise DatasetError(f"{file}: not a {INDEX_FORMAT} episode index")
    return index


def _decode_infos(infos: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in infos.items():
        if isinstance(value, dict):
            out[key] = _decode_infos(value)
            continue
        arr = np.asarray(value)
        if arr.dtype.kind in "OSU":
            out[key] = [v.decode() if isinstance(v, bytes) else str(v) for v in arr.tolist()]
        else:
            out[key] = arr
    return out


def _h5py():
    try:
        import h5py
    except ImportError:  # pragma: no cover
        raise DatasetError('demonstration datasets need h5py: pip install "minari[hdf5]"') from None
    return h5py


def _one_line(exc: BaseException | str) -> str:
    return " ".join(str(exc).split())



__all__ = [
    "DEFAULT_DATASET_ID", "DatasetError", "DemoEpisode", "Demos", "Transitions", "dataset_dir",
    "disjoint_episode_ids", "load_demos",
]
