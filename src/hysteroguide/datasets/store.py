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
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .. import __version__
from .._io import json_default, write_json
from ..envs.settings import env_settings
from . import _generations as _gen
from .demos import (
    DATA_DIR,
    DEFAULT_DATASET_ID,
    HDF5_FILE,
    INDEX_FILE,
    INDEX_FORMAT,
    METADATA_FILE,
    NAMESPACE_FILE,
    TRAJECTORY_DIR,
    DatasetError,
    Demos,
    _deserialize_space,
    _h5py,
    _read,
    _read_index,
    _read_metadata,
    dataset_dir,
    load_demos,
)
from .recorder import DEFAULT_INFO_KEYS, EpisodeRecorder, RecordedEpisode

AUTHOR = "hysteroguide synthetic cohort"
DEFAULT_DESCRIPTION = (
    "Demonstrations of the passage of the cervical canal in office hysteroscopy on the hysteroguide soft-tissue "
    "simulator (hysteroguide/CervicalPassage-v0): 12-float observation (tip position cm, orientation rad, target "
    "vector cm, contact force N), 5-float action (tip increments and pitch/yaw increments in [-1, 1]) at 30 Hz. "
    "Each episode's reset seed is kept for replay, and its 150 Hz Trajectory is stored beside the Minari data."
)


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



def _write_namespace_markers(root: Path, dataset_id: str) -> None:
    """Minari's ``namespace_metadata.json`` in each namespace folder, as ``minari.create_namespace`` would."""
    parts = dataset_id.split("/")[:-1]
    for k in range(1, len(parts) + 1):
        marker = root.joinpath(*parts[:k], NAMESPACE_FILE)
        if not marker.exists():
            write_json(marker, {})



__all__ = ["AUTHOR", "DemoDataset", "create_dataset"]
