"""The default trained policy: the ``fast`` SAC preset on the default expert cohort, trained once into the cache.

``default_policy(anatomy, seed)`` returns ``cache_dir()/policies/<key>/policy.pt``, training it the first time:
the cohort comes from :func:`hysteroguide.experts.generate.default_demos` (itself cached), the run is the same
``Trainer(preset("fast") with schedule.seed=seed, env, demos=cohort transitions)`` that ``hysteroguide train``
and ``hysteroguide reproduce --preset quick`` run, into a temporary folder renamed into place when it is done, so
an interrupted training leaves nothing half-made behind (the web trainer and ``hysteroguide instructor
evaluate`` only ever see a finished run). The key hashes the anatomy, the seed, the package version, the
cohort's cache folder and the resolved training configuration, so a change to any of them trains anew.

On this 2-core machine a fresh cache costs the cohort (~10 min) plus the training (~20 min, README "The agent")
when the machine is otherwise idle; shared with other work it takes several times longer.

``default_likeness(cohort)`` is the expert-likeness classifier of a cohort against the simulated novices'
uncued trials, fitted once and cached where ``assess`` finds it.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .. import __version__
from .._io import cache_dir, write_json
from ..anatomy import AnatomyParams

DEFAULT_PRESET = "fast"
POLICY_FILE = "policy.pt"
POLICY_CACHE_FORMAT = 2  # bumped when what a cached run holds changes (2: trained on the env whose last
# checkpoint is judged with success at the end of a control step)

Progress = Callable[[str, dict[str, Any]], None]
"""``progress(stage, info)``: ``stage`` is "cohort" (info: the finished expert trial's ``expert``, ``trial``,
``outcome``), "pretrain" (``done``, ``total``) or "episode" (the trainer's metrics row, with ``episode`` and
``total``)."""


def _training_config(seed: int):
    from ..agents import preset

    return preset(DEFAULT_PRESET).replace(**{"schedule.seed": seed})


def default_policy_path(anatomy: AnatomyParams | None = None, seed: int = 0) -> Path:
    """Where :func:`default_policy` keeps the policy of ``anatomy`` and ``seed`` (it may not exist yet)."""
    from ..agents.config import config_to_dict
    from ..envs.config import EnvConfig
    from ..experts.generate import default_demos_root

    params = anatomy or AnatomyParams()
    key = hashlib.sha256(json.dumps({
        "anatomy": params.to_dict(), "seed": seed, "v": __version__, "format": POLICY_CACHE_FORMAT,
        "demos": default_demos_root(params).name, "config": config_to_dict(_training_config(seed)),
        "env": EnvConfig().key_dict(),  # the camera fields stay out: they change no physics (issue 15)
    }, sort_keys=True, default=str).encode()).hexdigest()[:16]
    return cache_dir() / "policies" / f"{DEFAULT_PRESET}-{key}" / POLICY_FILE


def default_policy(anatomy: AnatomyParams | None = None, seed: int = 0, *,
                   progress: Progress | None = None) -> Path:
    """The cached ``policy.pt`` of the fast preset trained on the default cohort; trained once when missing."""
    params = anatomy or AnatomyParams()
    path = default_policy_path(params, seed)
    if path.is_file():
        return path
    import torch

    from ..agents import Trainer
    from ..datasets import load_demos
    from ..envs.cervical_passage import CervicalPassageEnv
    from ..experts.generate import default_demos

    torch.set_num_threads(1)
    report = progress or (lambda stage, info: None)
    demos_root = default_demos(params, progress=lambda ep: report("cohort", {
        "expert": ep.metadata.get("expert"), "trial": ep.metadata.get("trial"), "outcome": ep.outcome}))
    cfg = _training_config(seed)
    run = path.parent
    run.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=run.parent, prefix=f".{run.name}."))
    try:
        env = CervicalPassageEnv(params)
        total = cfg.schedule.episodes
        result = Trainer(cfg, tmp, env, demos=load_demos(demos_root).transitions(), tensorboard=False,
                         on_pretrain=lambda i, n: report("pretrain", {"done": i, "total": n}),
                         on_episode=lambda row: report("episode", {**row, "total": total})).run()
        _finish(tmp, path, params, seed, demos_root, result)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return path


def _finish(tmp: Path, path: Path, params: AnatomyParams, seed: int, demos_root: Path, result) -> None:
    """Write the provenance into the finished run ``tmp`` and rename it into place (atomically)."""
    write_json(tmp / "provenance.json", {
        "preset": DEFAULT_PRESET, "seed": seed, "anatomy": params.to_dict(), "demos": str(demos_root),
        "hysteroguide_version": __version__, "episodes": result.episodes, "env_steps": result.env_steps,
        "updates": result.updates, "elapsed_s": result.elapsed_s, "stopped_early": result.stopped_early,
        "success_rate_last_20": result.success_rate_last})
    try:
        os.rename(tmp, path.parent)
    except OSError:  # another process finished first: use theirs
        if not path.is_file():
            raise


def publish_default_policy(run_dir: str | Path, config, demos_root: Path, result,
                           anatomy: AnatomyParams | None = None, seed: int = 0) -> Path | None:
    """Put a finished training run into :func:`default_policy`'s cache when it *is* that run (the fast preset with
    ``schedule.seed=seed`` on the default cohort of ``anatomy``), so ``hysteroguide reproduce --preset quick`` and
    the web trainer share one agent instead of training it twice. Returns the cached ``policy.pt``, or ``None`` when
    the run is another one (nothing is written then). The run folder is copied (without its TensorBoard logs)."""
    from ..agents.config import config_to_dict
    from ..experts.generate import default_demos_root

    params = anatomy or AnatomyParams()
    if (config_to_dict(config) != config_to_dict(_training_config(seed))
            or Path(demos_root).resolve() != default_demos_root(params).resolve()):
        return None
    path = default_policy_path(params, seed)
    if path.is_file():
        return path
    path.parent.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=path.parent.parent, prefix=f".{path.parent.name}."))
    try:
        shutil.copytree(run_dir, tmp, ignore=shutil.ignore_patterns("tensorboard"), dirs_exist_ok=True)
        _finish(tmp, path, params, seed, Path(demos_root), result)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return path


LIKENESS_NOVICE_TRIALS = 2  # per tuned novice style: 8 novice trials against the cohort's 25 [E]


def default_likeness(cohort=None, *, anatomy: AnatomyParams | None = None,
                     trials_per_style: int = LIKENESS_NOVICE_TRIALS, progress=None):
    """The expert-likeness classifier of ``cohort`` (default: the default expert cohort of ``anatomy``) against the
    simulated novices' uncued trials (tuned styles only; cached per trial), fitted once and cached where
    :func:`hysteroguide.instructor.likeness.cached_likeness` finds it (so ``assess`` uses it)."""
    import numpy as np

    from ..experts.novice import NOVICE_STYLES, cached_novice_trials
    from ..instructor import ExpertCohort
    from ..instructor.likeness import LikenessClassifier, cached_likeness, cohort_key, likeness_cache_path

    if cohort is None:
        from ..experts.generate import default_demos

        cohort = ExpertCohort.from_demos(default_demos(anatomy or AnatomyParams()))
    found = cached_likeness(cohort)
    if found is not None and found.n_novices == trials_per_style * len(NOVICE_STYLES):
        return found
    novices = cached_novice_trials(cohort.anatomy.params, trials_per_style, progress=progress)
    clf = LikenessClassifier.fit(cohort.anatomy, list(cohort.trajectories), novices, np.random.default_rng(0),
                                 cohort_key=cohort_key(cohort))
    clf.save(likeness_cache_path(cohort))
    return clf
