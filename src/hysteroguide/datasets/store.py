"""Demonstration datasets: a Minari dataset plus the :class:`Trajectory` of every episode, appended atomically.

Layout under a root folder ``DIR`` (the folder ``MINARI_DATASETS_PATH`` points at), for the dataset id
``hysteroguide/cervical-passage/experts-v0``::

    DIR/hysteroguide/namespace_metadata.json                     Minari namespace markers ({})
    DIR/hysteroguide/cervical-passage/namespace_metadata.json
    DIR/hysteroguide/cervical-passage/experts-v0/                 the dataset (one unit, replaced atomically)
        data/metadata.json, data/main_data.hdf5                   the Minari dataset (HDF5 format)
        episodes.json                                             per-episode index: seed, outcome, steps, metadata
        trajectories/episode_000007.npz                           each episode's Trajectory (150 Hz physics record)

so that ``MINARI_DATASETS_PATH=DIR minari.load_dataset("hysteroguide/cervical-passage/experts-v0")`` works and
:func:`load_demos` reads the same data as numpy arrays.

Atomic appends (copy-on-write): an append, under an exclusive lock (``.experts-v0.lock`` beside the dataset), builds
the next generation of the whole dataset folder in a hidden sibling ``.experts-v0.tmp-*`` (``data/`` is copied, the
immutable trajectory files are hard-linked), appends the episodes there through Minari's own storage API, writes
their trajectories and the index, reads it all back to verify it, fsyncs it, and then swaps it with the live folder
in one ``renameat2(RENAME_EXCHANGE)`` (Linux; elsewhere two renames, rolled back by the next writer if a crash falls
between them; the locks and swaps are :mod:`hysteroguide.datasets._generations`). The live dataset is never written
in place, so a crash at any point leaves either the old or the new dataset, never a partial episode; leftovers of a
crashed writer are removed by the next one. The cost is a copy of ``data/`` per append: pass several episodes to one
:meth:`DemoDataset.append` to batch. Readers take a shared lock while they read, and read everything but the
trajectories eagerly.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .. import __version__
from .._io import json_default, write_json
from ..envs.settings import env_settings
from ..trajectory import Trajectory, TrajectoryError
from . import _generations as _gen
from .recorder import DEFAULT_INFO_KEYS, EpisodeRecorder, RecordedEpisode

REWARD_TERMS = ("checkpoint", "force", "time", "distance")  # RewardWeights' fields; info keys reward_<name>

DEFAULT_DATASET_ID = "hysteroguide/cervical-passage/experts-v0"
AUTHOR = "hysteroguide synthetic cohort"
DEFAULT_DESCRIPTION = (
    "Demonstrations of the passage of the cervical canal in office hysteroscopy on the hysteroguide soft-tissue "
    "simulator (hysteroguide/CervicalPassage-v0): 12-float observation (tip position cm, orientation rad, target "
    "vector cm, contact force N), 5-float action (tip increments and pitch/yaw increments in [-1, 1]) at 30 Hz. "
    "Each episode's reset seed is kept for replay, and its 150 Hz Trajectory is stored beside the Minari data."
)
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


# --- the writer ---------------------------------------------------------------------------------------------
class DemoDataset:
    """An existing dataset folder, open for appending (see the module doc for the layout and atomicity).

    Opening it also finishes the clean-up after a writer that crashed (under the writers' lock).
    """

    def __init__(self, root: str | os.PathLike, dataset_id: str = DEFAULT_DATASET_ID) -> None:
        self.root = Path(root)
        self.dataset_id = dataset_id
        self.path = dataset_dir(root, dataset_id)
        if not self.path.parent.is_dir():
            raise DatasetError(f"{self.path}: no dataset {dataset_id!r} (folder not found)")
        with _gen.lock(self.path):
            _gen.recover(self.path)
            meta = _read_metadata(self.path, dataset_id)
        self.observation_space = _deserialize_space(meta, "observation_space", self.path)
        self.action_space = _deserialize_space(meta, "action_space", self.path)

    @classmethod
    def create(cls, root: str | os.PathLike, env: gym.Env, *, dataset_id: str = DEFAULT_DATASET_ID,
               description: str | None = None, algorithm_name: str | None = None, author: str = AUTHOR,
               author_email: str | None = None, code_permalink: str | None = None,
               exist_ok: bool = False) -> DemoDataset:
        """Create an empty dataset for episodes of ``env``; ``exist_ok`` opens an existing one (same spaces)."""
        import minari
        from minari.dataset.minari_storage import MinariStorage

        path = dataset_dir(root, dataset_id)
        with _gen.lock(path):
            _gen.recover(path)
            if path.exists():
                if not exist_ok:
                    raise DatasetError(f"{path}: a dataset already exists (pass exist_ok=True to append to it)")
                ds = cls(root, dataset_id)
                if ds.observation_space != env.observation_space or ds.action_space != env.action_space:
                    raise DatasetError(f"{path / DATA_DIR / METADATA_FILE}: the dataset's spaces differ from env's")
                return ds
            settings = env_settings(env)
            config = settings.get("env_config", {})
            spec = _env_spec(env)
            metadata: dict[str, Any] = {
                "dataset_id": dataset_id,
                "author": {author},
                "description": description or DEFAULT_DESCRIPTION,
                "minari_version": minari.__version__,
                "hysteroguide_version": __version__,
                "env_settings": settings,
                "max_episode_time_s": config.get("max_episode_time_s"),
                "max_episode_steps": spec.max_episode_steps if spec is not None else None,
                "observation_shape": list(env.observation_space.shape or ()),
                "action_shape": list(env.action_space.shape or ()),
                "index_file": INDEX_FILE,
                "trajectories_dir": TRAJECTORY_DIR,
            }
            for key, value in (("algorithm_name", algorithm_name), ("code_permalink", code_permalink)):
                if value is not None:
                    metadata[key] = value
            if author_email is not None:
                metadata["author_email"] = {author_email}
            tmp = _gen.sibling(path, "tmp")
            try:
                tmp.mkdir()
                storage = MinariStorage.new(tmp / DATA_DIR, observation_space=env.observation_space,
                                            action_space=env.action_space, env_spec=spec, data_format="hdf5")
                _h5py().File(tmp / DATA_DIR / HDF5_FILE, "w").close()  # a valid, empty HDF5 file
                storage.update_metadata(metadata)
                (tmp / TRAJECTORY_DIR).mkdir()
                write_json(tmp / INDEX_FILE, {"format": INDEX_FORMAT, "dataset_id": dataset_id, "episodes": []})
                _read(tmp, dataset_id)
                _gen.fsync_tree(tmp)
                os.rename(tmp, path)
                _gen.fsync_dir(path.parent)
            finally:
                if tmp.exists():
                    shutil.rmtree(tmp, ignore_errors=True)
            _write_namespace_markers(Path(root), dataset_id)
        return cls(root, dataset_id)

    def __len__(self) -> int:
        with _gen.lock(self.path, shared=True):
            return len(_read_index(self.path)["episodes"])

    def __repr__(self) -> str:
        return f"DemoDataset({str(self.root)!r}, {self.dataset_id!r})"

    def load(self) -> Demos:
        return load_demos(self.root, self.dataset_id)

    def recorder(self, env: gym.Env, *, metadata: dict[str, Any] | None = None,
                 info_keys: Sequence[str] | None = DEFAULT_INFO_KEYS) -> EpisodeRecorder:
        """An :class:`EpisodeRecorder` around ``env`` appending each finished episode here."""
        return EpisodeRecorder(env, self, metadata=metadata, info_keys=info_keys)

    def append(self, episodes: RecordedEpisode | Iterable[RecordedEpisode]) -> list[int]:
        """Append whole episodes in one atomic transaction; returns their episode ids."""
        from minari.data_collector.episode_buffer import EpisodeBuffer
        from minari.dataset.minari_storage import MinariStorage

        episodes = [episodes] if isinstance(episodes, RecordedEpisode) else list(episodes)
        if not episodes:
            return []
        for ep in episodes:
            self._check_episode(ep)
        with _gen.lock(self.path):
            _gen.recover(self.path)
            index = _read_index(self.path)
            n0 = len(index["episodes"])
            ids = list(range(n0, n0 + len(episodes)))
            tmp = _gen.sibling(self.path, "tmp")
            try:
                _gen.copy_generation(self.path, tmp, DATA_DIR)
                storage = MinariStorage.read(tmp / DATA_DIR)
                if storage.total_episodes != n0:
                    raise DatasetError(f"{self.path / DATA_DIR / METADATA_FILE}: {storage.total_episodes} episodes, "
                                       f"{self.path / INDEX_FILE} lists {n0}")
                storage.update_episodes([
                    EpisodeBuffer(id=i, seed=ep.seed, observations=self._obs(ep.observations),
                                  actions=self._act(ep.actions), rewards=np.asarray(ep.rewards, dtype=np.float64),
                                  terminations=np.asarray(ep.terminations, dtype=bool),
                                  truncations=np.asarray(ep.truncations, dtype=bool), infos=dict(ep.infos))
                    for i, ep in zip(ids, episodes, strict=True)])
                records = []
                for i, ep in zip(ids, episodes, strict=True):
                    rel = None
                    if ep.trajectory is not None:
                        rel = f"{TRAJECTORY_DIR}/episode_{i:06d}.npz"
                        meta = {**ep.trajectory.metadata,
                                "dataset": {"dataset_id": self.dataset_id, "episode_id": i, **ep.metadata}}
                        dataclasses.replace(ep.trajectory, metadata=meta).save(tmp / rel)
                    record = {"id": i, "seed": ep.seed, "n_steps": ep.n_steps, "outcome": ep.outcome,
                              "total_reward": ep.total_reward, "trajectory": rel, "metadata": ep.metadata}
                    if ep.options is not None:
                        record["options"] = ep.options
                    records.append(json.loads(json.dumps(record, default=json_default)))
                storage.update_episode_metadata(
                    [{"outcome": r["outcome"], "n_steps": r["n_steps"], "total_reward": r["total_reward"],
                      "trajectory": r["trajectory"] or "", "metadata_json": json.dumps(r["metadata"])}
                     for r in records], ids)
                index["episodes"].extend(records)
                write_json(tmp / INDEX_FILE, index)
                _read(tmp, self.dataset_id, check_from=n0)  # verify before it goes live
                _gen.fsync_tree(tmp)
                old = _gen.swap(tmp, self.path)
                shutil.rmtree(old, ignore_errors=True)
            finally:
                if tmp.exists():
                    shutil.rmtree(tmp, ignore_errors=True)
        return ids

    __call__ = append

    # --- helpers --------------------------------------------------------------------------------------------
    def _obs(self, obs: np.ndarray) -> np.ndarray:
        return np.asarray(obs, dtype=self.observation_space.dtype)

    def _act(self, act: np.ndarray) -> np.ndarray:
        return np.asarray(act, dtype=self.action_space.dtype)

    def _check_episode(self, ep: RecordedEpisode) -> None:
        if not isinstance(ep, RecordedEpisode):
            raise TypeError(f"expected a RecordedEpisode, got {type(ep).__name__}")
        obs_shape, act_shape = self.observation_space.shape, self.action_space.shape
        if np.shape(ep.observations)[1:] != obs_shape or np.shape(ep.actions)[1:] != act_shape:
            raise ValueError(f"episode shapes {np.shape(ep.observations)}/{np.shape(ep.actions)} do not fit the "
                             f"dataset's observation {obs_shape} / action {act_shape} spaces")


def create_dataset(root: str | os.PathLike, env: gym.Env, **kwargs: Any) -> DemoDataset:
    """Shorthand for :meth:`DemoDataset.create`."""
    return DemoDataset.create(root, env, **kwargs)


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


# --- env description ----------------------------------------------------------------------------------------
def _env_spec(env: gym.Env):
    """The env's own spec if it survives JSON, else the registered ``hysteroguide/CervicalPassage-v0`` spec.

    A spec whose kwargs hold an ``AnatomyParams`` comes back from JSON as a dict, which the env refuses; then the
    registered spec (with the env's ``max_episode_steps``) is stored and the exact settings are in the dataset
    metadata's ``env_settings`` (see :meth:`Demos.make_env`).
    """
    from gymnasium.envs.registration import EnvSpec

    from ..envs import ENV_ID
    from ..envs.cervical_passage import CervicalPassageEnv

    spec = env.spec if env.spec is not None else env.unwrapped.spec
    if spec is not None:
        try:
            if EnvSpec.from_json(spec.to_json()) == spec:  # kwargs survive JSON: recover_environment() works
                return spec
        except (TypeError, ValueError, gym.error.Error):
            pass
    if isinstance(env.unwrapped, CervicalPassageEnv) and ENV_ID in gym.registry:
        base = gym.spec(ENV_ID)
        return dataclasses.replace(base, max_episode_steps=spec.max_episode_steps) if spec is not None else base
    return None


# --- files, locks and generations ---------------------------------------------------------------------------
def _h5py():
    try:
        import h5py
    except ImportError:  # pragma: no cover
        raise DatasetError('demonstration datasets need h5py: pip install "minari[hdf5]"') from None
    return h5py


def _one_line(exc: BaseException | str) -> str:
    return " ".join(str(exc).split())


def _write_namespace_markers(root: Path, dataset_id: str) -> None:
    """Minari's ``namespace_metadata.json`` in each namespace folder, as ``minari.create_namespace`` would."""
    parts = dataset_id.split("/")[:-1]
    for k in range(1, len(parts) + 1):
        marker = root.joinpath(*parts[:k], NAMESPACE_FILE)
        if not marker.exists():
            write_json(marker, {})


__all__ = [
    "AUTHOR", "DEFAULT_DATASET_ID", "DatasetError", "DemoDataset", "DemoEpisode", "Demos", "Transitions",
    "create_dataset", "dataset_dir", "load_demos",
]
