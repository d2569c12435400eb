"""Running expert trials through the environment: one episode per (expert, trial), seeded independently."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from ..anatomy import AnatomyParams
from ..datasets import EpisodeRecorder, RecordedEpisode
from ..envs.cervical_passage import CervicalPassageEnv
from ..envs.config import EnvConfig
from .cohort import EXPERTS
from .motion import ExpertPolicy

# the experts by median trial time on the default anatomy (hesitant 64.7 s, cautious 35.9 s, tremulous 20.2 s,
# steady 16.4 s, brisk 11.8 s: README cohort table)
LONGEST_FIRST = ("hesitant", "cautious", "tremulous", "steady", "brisk")
EXPERT_TRIAL_LIMIT_S = 120.0  # experts are not bound by the agent's 20 s (paper: 18.98 ± 19.31 s) [E]

Mapper = Callable[[Callable[..., Any], list[tuple[Any, ...]]], Iterable[tuple[int, Any]]]
"""``mapper(fn, jobs)`` runs ``fn(*job)`` for every job somewhere (Ray tasks, a process pool) and yields
``(job index, result)`` as each one finishes, in any order. ``fn`` is a module-level function (picklable)."""


def trial_seed(seed: int, expert_index: int, trial: int) -> int:
    """Env reset seed of one trial: independent of how trials are spread over workers."""
    return int(np.random.SeedSequence([seed, expert_index, trial]).generate_state(1)[0])


def expert_config() -> EnvConfig:
    return EnvConfig(max_episode_time_s=EXPERT_TRIAL_LIMIT_S)


def run_trial(env: CervicalPassageEnv, expert_index: int, trial: int, seed: int) -> RecordedEpisode:
    """One expert trial through the env (recorded: every transition is a valid env transition)."""
    style = EXPERTS[expert_index]
    policy = ExpertPolicy(env.anatomy, style, env.config, max_trial_s=env.config.max_episode_time_s)
    s = trial_seed(seed, expert_index, trial)
    policy.reset(np.random.default_rng(s))
    recorder = EpisodeRecorder(env, metadata={"expert": style.name, "trial": trial, "cohort_seed": seed,
                                              "trial_limit_s": env.config.max_episode_time_s})
    obs, _ = recorder.reset(seed=s)
    while True:
        obs, _, terminated, truncated, _ = recorder.step(policy(obs))
        if terminated or truncated:
            break
    episode = recorder.episodes[-1]
    if episode.trajectory is not None:
        episode.trajectory.metadata.update(episode.metadata)
    return episode


_worker_env: CervicalPassageEnv | None = None


def _worker_trial(params: AnatomyParams, expert_index: int, trial: int, seed: int) -> RecordedEpisode:
    global _worker_env
    if _worker_env is None or _worker_env.base_anatomy != params:
        _worker_env = CervicalPassageEnv(params, config=expert_config())
    return run_trial(_worker_env, expert_index, trial, seed)


def run_cohort(params: AnatomyParams, n_experts: int, n_trials: int, seed: int, *, workers: int | None = None,
               progress: Callable[[RecordedEpisode], None] | None = None,
               mapper: Mapper | None = None) -> list[RecordedEpisode]:
    """All trials, in (expert, trial) order; ``workers`` processes (default: one per core, at most 2), or the
    trials handed to ``mapper`` (then ``workers`` is not used). The seeds are per trial, so every way of running
    them gives the same episodes."""
    if not 1 <= n_experts <= len(EXPERTS):
        raise ValueError(f"n_experts={n_experts} must be in [1, {len(EXPERTS)}]")
    if n_trials < 1:
        raise ValueError(f"n_trials={n_trials} must be >= 1")
    jobs = [(e, t) for e in range(n_experts) for t in range(n_trials)]
    workers = workers or min(2, os.cpu_count() or 1, len(jobs))
    # longest trials first, so the workers finish together (results are re-sorted; seeds are per trial)
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    jobs_by_length = sorted(jobs, key=lambda job: rank.get(EXPERTS[job[0]].name, len(rank)))
    results: list[RecordedEpisode] = []
    if mapper is not None:
        finished: Iterable[RecordedEpisode] = (res for _, res in mapper(_worker_trial, [(params, e, t, seed)
                                                                                        for e, t in jobs_by_length]))
    else:
        finished = _map(jobs_by_length, params, seed, workers)
    for res in finished:
        results.append(res)
        if progress is not None:
            progress(res)
    order = {job: i for i, job in enumerate(jobs)}
    names = [e.name for e in EXPERTS]
    return sorted(results, key=lambda r: order[(names.index(r.metadata["expert"]), r.metadata["trial"])])


def _map(jobs: list[tuple[int, int]], params: AnatomyParams, seed: int, workers: int) -> Iterator[RecordedEpisode]:
    if workers <= 1:
        for e, t in jobs:
            yield _worker_trial(params, e, t, seed)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(_worker_trial, params, e, t, seed) for e, t in jobs]
        for f in futures:
            yield f.result()
