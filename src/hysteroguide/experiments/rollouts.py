"""Parallel rollouts: the episodes of ``demos generate``, ``evaluate`` and ``play`` as Ray tasks or in a pool.

A rollout task is the same module-level function a serial run calls (:func:`~hysteroguide.experts.trials.
_worker_trial`, :func:`~hysteroguide.evaluation.run.evaluation_episode`), one CPU each, keeping its env for the
worker's next episode; every episode starts with its own seeded reset, so the results equal the serial run's.
The foundations take the parallelism as a :data:`~hysteroguide.experts.trials.Mapper` and never import this
room; the CLI builds one here with :func:`rollout_mapper`.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from typing import Any

from ..experts.trials import Mapper
from . import _ray


def ray_mapper(workers: int = 0) -> Mapper:
    """A mapper running each job as a Ray task (one CPU) on the Ray instance this process is connected to
    (:func:`._ray.connect` first); at most ``workers`` tasks in flight (0: as many as the scheduler runs)."""

    def mapper(fn: Callable[..., Any], jobs: list[tuple[Any, ...]]) -> Iterator[tuple[int, Any]]:
        task = _ray.remote(fn, num_cpus=1)
        limit = workers if workers > 0 else len(jobs)
        queue = iter(enumerate(jobs))
        running: dict[Any, int] = {}

        def submit() -> None:
            nxt = next(queue, None)
            if nxt is not None:
                running[task.remote(*nxt[1])] = nxt[0]

        for _ in range(limit):
            submit()
        while running:
            ref, _ = _ray.wait_one(list(running))
            i = running.pop(ref)
            result = _ray.get(ref)
            submit()
            yield i, result

    return mapper


def pool_mapper(workers: int) -> Mapper:
    """A mapper running the jobs in a pool of ``workers`` processes (no Ray needed)."""

    def mapper(fn: Callable[..., Any], jobs: list[tuple[Any, ...]]) -> Iterator[tuple[int, Any]]:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            running: dict[Future, int] = {pool.submit(fn, *job): i for i, job in enumerate(jobs)}
            while running:
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for f in done:
                    yield running.pop(f), f.result()

    return mapper


@contextmanager
def rollout_mapper(address: str | None, workers: int) -> Iterator[Mapper | None]:
    """The mapper for ``--address``/``--workers``: with an address, Ray tasks on that instance (``"local"``
    starts a loopback-only one with ``workers`` CPUs, default all cores; it is shut down on exit); without one, a
    pool of ``workers`` processes when ``workers`` > 1, else None (run in this process).
    :class:`._ray.RayUnavailable` when an address is given and Ray is not installed or not reachable."""
    if address is None:
        yield pool_mapper(workers) if workers > 1 else None
        return
    with _ray.connect(address, num_cpus=(workers or os.cpu_count() or 1) if address == "local" else None):
        yield ray_mapper(workers)
