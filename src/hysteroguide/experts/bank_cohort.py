"""The synthetic expert cohort on every anatomy of a bank split: one dataset per anatomy and, per difficulty stratum,
how often the experts pass.

The experts know the anatomy as a clinician does (their motion model follows its centreline), so a canal they do
not pass in any trial is taken as impassable at this tissue model, not as a bad expert. The rule, applied by the
report and stated in it: an anatomy is **impassable** when none of its expert trials reaches the cavity; such
anatomies are listed, never silently dropped, and a per-stratum comparison with an agent leaves them out.

Every trial is seeded as in :func:`~.trials.run_cohort` (the same (expert, trial) seeds on every anatomy), so a
rerun gives the same episodes; all (anatomy, expert, trial) jobs share one pool (or ``mapper``), in anatomy order
so that each worker keeps its env for the anatomy's next trial.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..anatomy import AnatomyParams
from ..datasets import (
    DEFAULT_DATASET_ID,
    DatasetError,
    DemoDataset,
    Demos,
    RecordedEpisode,
    Transitions,
    disjoint_episode_ids,
    load_demos,
)
from ..envs.cervical_passage import CervicalPassageEnv
from .cohort import EXPERTS
from .generate import cohort_report
from .trials import Mapper, _worker_trial, expert_config

if TYPE_CHECKING:
    import numpy as np

REPORT_FILE = "bank_cohort.json"


def run_bank_cohort(anatomies: Sequence[AnatomyParams], n_experts: int, n_trials: int, seed: int, *,
                    workers: int | None = None, mapper: Mapper | None = None,
                    progress: Callable[[int, RecordedEpisode], None] | None = None) -> list[list[RecordedEpisode]]:
    """Per anatomy, its trials in (expert, trial) order; ``progress(anatomy index, episode)`` as each ends."""
    if not 1 <= n_experts <= len(EXPERTS):
        raise ValueError(f"n_experts={n_experts} must be in [1, {len(EXPERTS)}]")
    jobs = [(a, e, t) for a in range(len(anatomies)) for e in range(n_experts) for t in range(n_trials)]
    args = [(anatomies[a], e, t, seed) for a, e, t in jobs]
    out: list[dict[tuple[int, int], RecordedEpisode]] = [{} for _ in anatomies]
    for i, res in _run(args, workers or min(2, os.cpu_count() or 1), mapper):
        a, e, t = jobs[i]
        out[a][(e, t)] = res
        if progress is not None:
            progress(a, res)
    return [[d[k] for k in sorted(d)] for d in out]


def _run(args: list[tuple[Any, ...]], workers: int, mapper: Mapper | None) -> Iterator[tuple[int, RecordedEpisode]]:
    if mapper is not None:
        yield from mapper(_worker_trial, args)
    elif workers <= 1:
        for i, a in enumerate(args):
            yield i, _worker_trial(*a)
    else:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            running = {pool.submit(_worker_trial, *a): i for i, a in enumerate(args)}
            while running:
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for f in done:
                    yield running.pop(f), f.result()


def write_bank_cohort(root: str | Path, labels: Sequence[dict[str, Any]], anatomies: Sequence[AnatomyParams],
                      episodes: Sequence[Sequence[RecordedEpisode]]) -> dict[str, Any]:
    """One dataset per anatomy (``root/anatomy_NNN``) and the report: per anatomy and per stratum the experts'
    success rate and metrics; the impassable anatomies (see the module doc)."""
    root = Path(root)
    rows = []
    for label, params, eps in zip(labels, anatomies, episodes, strict=True):
        env = CervicalPassageEnv(params, config=expert_config())
        ds = DemoDataset.create(root / f"anatomy_{label['index']:03d}", env, dataset_id=DEFAULT_DATASET_ID,
                                description="Synthetic expert cohort (hysteroguide) on one anatomy of the bank; "
                                            "not recorded from clinicians.")
        ds.append(list(eps))
        env.close()
        rep = cohort_report(list(eps))["cohort"]
        rows.append({**label, "n_trials": len(eps), "success_rate": rep["success_rate"],
                     "impassable": not any(ep.outcome == "success" for ep in eps),
                     **{k: rep[k]["median"] for k in ("max_force_N", "integral_force_Ns", "execution_time_s",
                                                       "force_fft")}})
    strata: dict[str, Any] = {}
    for stratum in ("easy", "medium", "hard"):
        mine = [r for r in rows if r["stratum"] == stratum]
        if mine:
            strata[stratum] = {"n_anatomies": len(mine), "impassable": sum(r["impassable"] for r in mine),
                               "success_rate": sum(r["success_rate"] * r["n_trials"] for r in mine)
                               / sum(r["n_trials"] for r in mine)}
    return {"rule": "impassable: no expert trial on the anatomy reaches the cavity; listed, and left out of a "
                    "per-stratum comparison with an agent",
            "n_anatomies": len(rows), "per_stratum": strata, "per_anatomy": rows,
            "impassable": [r["index"] for r in rows if r["impassable"]]}


def is_bank_cohort(root: str | Path) -> bool:
    """Whether ``root`` is a ``demos generate --split`` folder (its report beside one dataset per anatomy)."""
    return (Path(root) / REPORT_FILE).is_file()


def read_report(root: str | Path) -> dict[str, Any]:
    """A bank cohort's report (``root/bank_cohort.json``); a missing or unreadable one is a one-line
    :class:`DatasetError`."""
    import json

    path = Path(root) / REPORT_FILE
    try:
        report = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise DatasetError(f"{path}: not a bank cohort ('demos generate --split ... --out {root}'): {exc}") from None
    if not isinstance(report, dict):
        raise DatasetError(f"{path}: not a bank cohort report (a JSON object expected)")
    return report


def _anatomy_indices(root: Path) -> list[int]:
    """The anatomies of a bank cohort, in the report's order (a one-line :class:`DatasetError` otherwise)."""
    report = read_report(root)
    try:
        indices = [int(row["index"]) for row in report["per_anatomy"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise DatasetError(f"{root / REPORT_FILE}: not a bank cohort report ({exc})") from None
    if not indices:
        raise DatasetError(f"{root / REPORT_FILE}: the cohort holds no anatomy")
    return indices


def bank_cohort_images(root: str | Path, *, image_px: int = 64, camera_image: str = "rgb",
                       progress: Callable[[int, int], None] | None = None):
    """Every anatomy's dataset of a bank cohort replayed through the endoscope camera on its own anatomy
    (:func:`~hysteroguide.datasets.cached_demo_images`: made once per dataset into the cache), joined in anatomy
    order as one :class:`~hysteroguide.datasets.ImageDemos` with the episode ids kept apart: what the user
    observation (``--preset fast-user``) learns from with ``train --anatomies ... --demos`` = such a folder.
    ``progress(done, total)`` counts anatomies."""
    from ..datasets import cached_demo_images, concat_image_demos

    root = Path(root)
    indices = _anatomy_indices(root)
    parts = []
    for k, i in enumerate(indices):
        parts.append(cached_demo_images(load_demos(root / f"anatomy_{i:03d}"), image_px=image_px,
                                        camera_image=camera_image))
        if progress is not None:
            progress(k + 1, len(indices))
    return concat_image_demos(parts, {"source": str(root), "anatomies": indices, "image_px": image_px,
                                      "camera_image": camera_image,
                                      "episodes": sum(len(p.metadata.get("episodes", [])) for p in parts)})


def bank_cohort_transitions(root: str | Path, extend: Callable[[np.ndarray, Demos], np.ndarray] | None = None
                            ) -> Transitions:
    """The transitions of every anatomy's dataset of a bank cohort, in anatomy order, as one set (episode ids made
    unique across the datasets): what ``train --anatomies`` learns from with ``--demos`` = such a folder.
    ``extend(states, demos)``, when given, maps each dataset's observations and next observations (e.g. to a
    larger state computed from them and that dataset's anatomy)."""
    import numpy as np

    root = Path(root)
    parts = []
    for i in _anatomy_indices(root):
        demos = load_demos(root / f"anatomy_{i:03d}")
        t = demos.transitions()
        if extend is not None:
            t = dataclasses.replace(t, observations=extend(t.observations, demos),
                                    next_observations=extend(t.next_observations, demos))
        parts.append(t)
    return Transitions(*(np.concatenate([getattr(p, f) for p in parts]) for f in (
        "observations", "actions", "rewards", "next_observations", "terminations", "truncations")),
        episode_ids=np.concatenate(disjoint_episode_ids([p.episode_ids for p in parts])))
