"""Demonstration datasets: record any policy's episodes into a Minari dataset plus their Trajectories.

>>> ds = DemoDataset.create(DIR, env)                    # DIR/hysteroguide/cervical-passage/experts-v0/
>>> rec = ds.recorder(env, metadata={"expert": "E1"})    # appends each finished episode atomically
>>> demos = load_demos(DIR)                              # numpy episodes, transitions(), trajectories()
>>> images = cached_demo_images(demos, image_px=64)      # replayed through the camera (the user observation)

``MINARI_DATASETS_PATH=DIR`` makes ``minari.load_dataset("hysteroguide/cervical-passage/experts-v0")`` read it.
Needs h5py (``pip install "minari[hdf5]"``).
"""

from __future__ import annotations

from .demos import (
    DEFAULT_DATASET_ID,
    DatasetError,
    DemoEpisode,
    Demos,
    Transitions,
    dataset_dir,
    disjoint_episode_ids,
    load_demos,
)
from .images import ImageDemos, cached_demo_images, concat_image_demos, render_demo_images
from .recorder import DEFAULT_INFO_KEYS, EpisodeRecorder, RecordedEpisode
from .store import AUTHOR, DemoDataset, create_dataset

__all__ = [
    "AUTHOR",
    "DEFAULT_DATASET_ID",
    "DEFAULT_INFO_KEYS",
    "DatasetError",
    "DemoDataset",
    "DemoEpisode",
    "Demos",
    "EpisodeRecorder",
    "ImageDemos",
    "RecordedEpisode",
    "Transitions",
    "cached_demo_images",
    "concat_image_demos",
    "create_dataset",
    "dataset_dir",
    "disjoint_episode_ids",
    "load_demos",
    "render_demo_images",
]
