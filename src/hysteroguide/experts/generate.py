"""Generate the synthetic expert cohort into a demonstration dataset, and compare it with the paper's experts."""

from __future__ import annotations

import dataclasses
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
from ..datasets import DEFAULT_DATASET_ID, DemoDataset, RecordedEpisode, dataset_dir, load_demos
from ..envs.cervical_passage import CervicalPassageEnv
from ..metrics import attempt_metrics, paper_summary
from ..physics.tissue import TissueModel
from .cohort import EXPERTS
from .trials import Mapper, expert_config, run_cohort

COHORT_CACHE_FORMAT = 5  # bumped when the env's rewards or observations change (2: the last checkpoint; 3: the
# env config, hence the tissue model, in the key; 4: the experts' traits and the tissue model's parameters too;
# 5: the last checkpoint judged with success at the end of a control step)

PAPER_EXPERTS = {  # seed paper, Results: medians ± SD of 5 clinicians x 5 trials
    "max_force_N": (1.32, 0.79),
    "execution_time_s": (18.98, 19.31),
    "integral_force_Ns": (14.29, 11.59),
    "force_fft": (826.84, 1672.70),
}


def cohort_report(episodes: list[RecordedEpisode] | list) -> dict[str, Any]:
    """``cohort`` (median/SD of the paper's four metrics, success rate) and ``per_expert`` from trajectories."""
    by_expert: dict[str, list] = {}
    all_metrics = []
    for ep in episodes:
        traj = ep.trajectory if hasattr(ep, "trajectory") and ep.trajectory is not None else ep.load_trajectory()
        m = attempt_metrics(traj)
        all_metrics.append(m)
        by_expert.setdefault(str(ep.metadata.get("expert", "?")), []).append(m)

    return {
        "cohort": paper_summary(all_metrics),
        "per_expert": [{"expert": name, **paper_summary(ms)} for name, ms in by_expert.items()],
        "paper_experts": {k: {"median": v[0], "sd": v[1]} for k, v in PAPER_EXPERTS.items()},
    }


def generate_demos(out: str | Path, *, n_experts: int = 5, n_trials: int = 5, seed: int = 0,
                   anatomy: AnatomyParams | None = None, workers: int | None = None,
                   progress: Callable[[RecordedEpisode], None] | None = None,
                   mapper: Mapper | None = None) -> dict[str, Any]:
    """Run the cohort and write it as one dataset (all trials appended in one atomic step); ``mapper`` runs the
    trials elsewhere (see :func:`~.trials.run_cohort`)."""
    params = anatomy or AnatomyParams()
    episodes = run_cohort(params, n_experts, n_trials, seed, workers=workers, progress=progress, mapper=mapper)
    env = CervicalPassageEnv(params, config=expert_config())
    dataset = DemoDataset.create(out, env, dataset_id=DEFAULT_DATASET_ID,
                                 description="Synthetic expert cohort (hysteroguide): minimum-jerk submovements, "
                                             "tremor, pauses and force regulation; not recorded from clinicians.")
    dataset.append(episodes)
    report = cohort_report(episodes)
    report.update({"dataset_id": DEFAULT_DATASET_ID, "n_episodes": len(episodes), "seed": seed,
                   "trial_limit_s": env.config.max_episode_time_s})
    return report


def demos_report(root: str | Path) -> dict[str, Any]:
    demos = load_demos(root)
    return cohort_report(list(demos))


def default_demos(anatomy: AnatomyParams | None = None, *, seed: int = 0, workers: int | None = None,
                  progress: Callable[[RecordedEpisode], None] | None = None) -> Path:
    """The full cohort (5 experts x 5 trials) for ``anatomy``, generated once into the cache and reused.

    It is generated into a temporary folder and renamed into place, so an interrupted generation leaves nothing
    half-made behind.
    """
    params = anatomy or AnatomyParams()
    root = default_demos_root(params, seed)
    if dataset_dir(root, DEFAULT_DATASET_ID).is_dir():
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=root.parent, prefix=f".{root.name}."))
    try:
        report = generate_demos(tmp, seed=seed, anatomy=params, workers=workers, progress=progress)
        write_json(tmp / "cohort.json", report)
        try:
            os.rename(tmp, root)
        except OSError:  # another process finished first: use theirs
            if not dataset_dir(root, DEFAULT_DATASET_ID).is_dir():
                raise
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return root


def default_demos_root(anatomy: AnatomyParams, seed: int = 0) -> Path:
    """The cache folder of :func:`default_demos` for this anatomy and cohort seed."""
    key = hashlib.sha256(json.dumps({"anatomy": anatomy.to_dict(), "seed": seed, "v": __version__,
                                     "format": COHORT_CACHE_FORMAT, "env": expert_config().key_dict(),  # no camera
                                     "experts": [dataclasses.asdict(e) for e in EXPERTS],
                                     "tissue": repr(TissueModel.named(expert_config().tissue))},
                                    sort_keys=True).encode()).hexdigest()[:16]
    return cache_dir() / "demos" / f"cohort-{key}"
