"""The anatomy bank: named, versioned splits of anatomies drawn from :class:`AnatomyDistribution`, meshed once.

A :class:`BankSpec` (name, version, split sizes, test quotas, the distribution and the base parameters) fixes
every split completely:

- **Seeds.** Split ``s`` of bank ``name`` version ``v`` draws candidate ``i`` from its own generator,
  ``SeedSequence(sha256("name/v/s"), spawn_key=(i,))``, so the splits are independent streams, candidate ``i``
  never depends on how many others were drawn, and the same spec always gives the same bank. No two splits share
  an anatomy (:func:`check_disjoint` compares their meshes' cache keys; the tests run it).
- **train / validation**: candidates 0, 1, 2, ... in order.
- **test** (frozen, stratified): quotas per stratum (``test_quotas``: 30 % easy, 40 % medium, 30 % hard, rounded
  by largest remainder) and minimum shares of flagged anatomies (``test_minimums``: 10 % retroflexed, 10 %
  stenotic, 4 % both; rounded down). Rule: walk the candidate stream in order and take a candidate that advances
  an unmet minimum while its stratum's quota has room, until the minimums are met; then walk the stream again
  from the start and take every candidate not yet taken whose stratum's quota has room, until all are full.
  Entries are listed in stream order.
- **Meshing** happens in worker processes (``workers``, default min(2, CPUs); 1 meshes in this process), each
  anatomy with :func:`~hysteroguide.anatomy.build_anatomy` into the mesh cache. A mesh that fails (a gmsh error,
  any exception of the mesher) is reported through the progress callback and replaced by the next unused
  candidate of the same split's stream (test: the next with the same stratum and flags, so the quotas hold);
  the failed one is recorded under ``replaced`` in the manifest, never dropped silently. More than
  ``max(5, size // 5)`` failures stop the build with a :class:`BankError`.
- **Manifest.** The built split is written to ``cache_dir()/banks/<name>-v<version>-<spec hash>/<split>.json``
  (the same record the CLI writes as ``bank.json``); :func:`load_bank` reads it and loads the meshes from the
  cache, remeshing any that are missing or corrupt.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Executor, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .._io import cache_dir, write_json
from .difficulty import STRATA, Difficulty, difficulty
from .distribution import AnatomyDistribution
from .model import _CACHE_VERSION, Anatomy, _cache_key, build_anatomy
from .params import AnatomyError, AnatomyParams

SPLITS = ("train", "validation", "test")
_MAX_CANDIDATES = 20000  # the test selection gives up after this many draws (a quota no draw can fill)
MESH_TIMEOUT_S = 120.0  # a default-resolution mesh takes ~5-10 s here; gmsh that runs 10x longer has hung [E]
_POLL_S = 1.0  # how often the driver checks for meshes past the timeout

ProgressCallback = Callable[[int, int, "str | None"], None]
"""``progress(done, total, message)``: after every mesh; ``message`` says what failed and what replaced it."""


class BankError(AnatomyError):
    """A bank split cannot be built or loaded (unknown split, too many meshing failures, not built yet)."""


@dataclass(frozen=True)
class BankSpec:
    """Everything that fixes a bank: name and version (the seeds), sizes, the test rule, the distribution."""

    name: str = "hysteroguide-anatomies"
    version: int = 1
    train_size: int = 200
    validation_size: int = 20
    test_size: int = 50
    test_quotas: tuple[tuple[str, float], ...] = (("easy", 0.3), ("medium", 0.4), ("hard", 0.3))
    test_minimums: tuple[tuple[str, float], ...] = (
        ("retroflexed", 0.10), ("stenotic", 0.10), ("retroflexed_and_stenotic", 0.04))
    distribution: AnatomyDistribution = field(default_factory=AnatomyDistribution)
    base: AnatomyParams = field(default_factory=AnatomyParams)

    def __post_init__(self) -> None:
        for split in SPLITS:
            n = getattr(self, f"{split}_size")
            if isinstance(n, bool) or not isinstance(n, int) or n < 1:
                raise BankError(f"{split}_size={n!r} must be a positive integer")
        if sorted(k for k, _ in self.test_quotas) != sorted(STRATA) or not math.isclose(
                sum(v for _, v in self.test_quotas), 1.0):
            raise BankError(f"test_quotas must give each of {', '.join(STRATA)} a share, summing to 1")

    def size(self, split: str) -> int:
        return int(getattr(self, f"{_check_split(split)}_size"))

    def with_size(self, split: str, size: int) -> BankSpec:
        return dataclasses.replace(self, **{f"{_check_split(split)}_size": size})

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @property
    def tag(self) -> str:
        """``name-vN-hash``: the hash covers the whole spec and the meshing's version, so an edited distribution
        or meshing (which may accept a draw that failed before) never reuses a manifest."""
        blob = json.dumps({**self.to_dict(), "meshing": _CACHE_VERSION}, sort_keys=True).encode()
        return f"{self.name}-v{self.version}-{hashlib.sha256(blob).hexdigest()[:10]}"

    def seed(self, split: str) -> int:
        """The entropy of a split's stream: the first 16 bytes of sha256("name/version/split")."""
        digest = hashlib.sha256(f"{self.name}/{self.version}/{_check_split(split)}".encode()).digest()
        return int.from_bytes(digest[:16], "big")


DEFAULT_BANK = BankSpec()


def _check_split(split: str) -> str:
    if split not in SPLITS:
        raise BankError(f"unknown split {split!r}: choose one of {', '.join(SPLITS)}")
    return split


@dataclass(frozen=True)
class BankEntry:
    """One anatomy of a split: its position, the stream candidate it came from, parameters and difficulty."""

    index: int
    draw: int
    params: AnatomyParams
    difficulty: Difficulty
    mesh: dict[str, int] = field(default_factory=dict)  # the Anatomy's summary once meshed

    @property
    def mesh_key(self) -> str:
        return _cache_key(self.params)

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "draw": self.draw, "mesh_key": self.mesh_key,
                "difficulty": self.difficulty.to_dict(), "mesh": self.mesh, "params": self.params.to_dict()}


@dataclass(frozen=True)
class Replacement:
    """A candidate whose mesh failed, and the candidate that took its place."""

    index: int
    draw: int
    error: str
    replaced_by_draw: int
    params: AnatomyParams

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "draw": self.draw, "error": self.error,
                "replaced_by_draw": self.replaced_by_draw, "params": self.params.to_dict()}


@dataclass(frozen=True)
class BankSplit:
    """A built split: its entries (meshed, in the cache) and the failed meshes they replaced."""

    spec: BankSpec
    split: str
    entries: tuple[BankEntry, ...]
    replaced: tuple[Replacement, ...] = ()
    meshing: dict[str, Any] = field(default_factory=dict)

    def strata(self) -> dict[str, int]:
        return {s: sum(e.difficulty.stratum == s for e in self.entries) for s in STRATA}

    def flags(self) -> dict[str, int]:
        d = [e.difficulty for e in self.entries]
        return {"retroflexed": sum(x.retroflexed for x in d), "stenotic": sum(x.stenotic for x in d),
                "retroflexed_and_stenotic": sum(x.retroflexed and x.stenotic for x in d),
                "retroverted": sum(x.retroverted for x in d)}

    def to_dict(self) -> dict[str, Any]:
        """The ``bank.json`` record: the spec, the rules in words, every anatomy and every replaced one."""
        from . import difficulty as difficulty_module

        return {
            "bank": self.spec.name, "version": self.spec.version, "tag": self.spec.tag, "split": self.split,
            "size": len(self.entries), "seed_entropy": str(self.spec.seed(self.split)),
            "strata": self.strata(), "flags": self.flags(),
            "rules": {
                "selection": ("test: stratified by quotas and flag minimums (anatomy/bank.py)"
                              if self.split == "test" else f"{self.split}: stream candidates 0, 1, 2, ... in order"),
                "difficulty": {"weights": difficulty_module.WEIGHTS, "easy_below": difficulty_module.EASY_BELOW,
                               "hard_from": difficulty_module.HARD_FROM,
                               "scope_diameter_mm": difficulty_module.SCOPE_DIAMETER_MM},
                "replacement": "a failed mesh is replaced by the next unused candidate of the same stream"
                               + (" with the same stratum and flags" if self.split == "test" else ""),
            },
            "distribution": self.spec.distribution.describe(),
            "meshing": self.meshing,
            "anatomies": [e.to_dict() for e in self.entries],
            "replaced": [r.to_dict() for r in self.replaced],
            "spec": self.spec.to_dict(),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any], spec: BankSpec, source: str) -> BankSplit:
        try:
            entries = []
            for e in data["anatomies"]:
                params = AnatomyParams.from_dict(e["params"], source=source)
                entries.append(BankEntry(int(e["index"]), int(e["draw"]), params, difficulty(params),
                                         dict(e.get("mesh", {}))))
            replaced = tuple(Replacement(int(r["index"]), int(r["draw"]), str(r["error"]),
                                         int(r["replaced_by_draw"]), AnatomyParams.from_dict(r["params"]))
                             for r in data.get("replaced", []))
            return cls(spec, str(data["split"]), tuple(entries), replaced, dict(data.get("meshing", {})))
        except (KeyError, TypeError, ValueError) as exc:
            raise BankError(f"{source}: not a bank manifest ({exc})") from None


# --- drawing (no meshing) ----------------------------------------------------------------------------------------
class _Stream:
    """Candidate ``i`` of a split: the distribution sampled with its own generator (random access, memoised)."""

    def __init__(self, spec: BankSpec, split: str) -> None:
        self.spec, self.entropy = spec, spec.seed(split)
        self._cache: dict[int, tuple[AnatomyParams, Difficulty]] = {}

    def __getitem__(self, i: int) -> tuple[AnatomyParams, Difficulty]:
        if i not in self._cache:
            rng = np.random.default_rng(np.random.SeedSequence(self.entropy, spawn_key=(i,)))
            params = self.spec.distribution.sample(rng, self.spec.base)
            self._cache[i] = (params, difficulty(params))
        return self._cache[i]


def _largest_remainder(shares: dict[str, float], n: int) -> dict[str, int]:
    raw = {k: v * n for k, v in shares.items()}
    counts = {k: math.floor(v) for k, v in raw.items()}
    for k in sorted(raw, key=lambda k: (-(raw[k] - counts[k]), list(shares).index(k)))[: n - sum(counts.values())]:
        counts[k] += 1
    return counts


def _flag_keys(d: Difficulty) -> set[str]:
    keys = {k for k, on in (("retroflexed", d.retroflexed), ("stenotic", d.stenotic)) if on}
    if d.retroflexed and d.stenotic:
        keys.add("retroflexed_and_stenotic")
    return keys


def _select_test(stream: _Stream, spec: BankSpec, n: int) -> list[int]:
    quota = _largest_remainder(dict(spec.test_quotas), n)
    need = {k: math.floor(v * n) for k, v in spec.test_minimums}
    taken: list[int] = []
    used = set()

    def room(d: Difficulty) -> bool:
        return quota[d.stratum] > 0

    def take(i: int, d: Difficulty) -> None:
        taken.append(i)
        used.add(i)
        quota[d.stratum] -= 1
        for k in _flag_keys(d):
            need[k] = need.get(k, 0) - 1

    i = 0
    while any(v > 0 for v in need.values()):
        if i >= _MAX_CANDIDATES:
            raise BankError(f"test split: flag minimums {need} not met in {_MAX_CANDIDATES} candidates")
        _, d = stream[i]
        if room(d) and any(need.get(k, 0) > 0 for k in _flag_keys(d)):
            take(i, d)
        i += 1
    i = 0
    while sum(quota.values()) > 0:
        if i >= _MAX_CANDIDATES:
            raise BankError(f"test split: stratum quotas {quota} not filled in {_MAX_CANDIDATES} candidates")
        if i not in used:
            _, d = stream[i]
            if room(d):
                take(i, d)
        i += 1
    return sorted(taken)


def plan_split(split: str, spec: BankSpec = DEFAULT_BANK) -> list[BankEntry]:
    """The split's anatomies as drawn (before meshing, without replacements): cheap, deterministic."""
    stream, n = _Stream(spec, split), spec.size(split)
    draws = _select_test(stream, spec, n) if split == "test" else list(range(n))
    return [BankEntry(k, i, *stream[i]) for k, i in enumerate(draws)]


def check_disjoint(spec: BankSpec = DEFAULT_BANK, splits: dict[str, list[BankEntry]] | None = None) -> None:
    """Raise :class:`BankError` if two splits (planned, or those given) share an anatomy (the same mesh)."""
    splits = splits or {s: plan_split(s, spec) for s in SPLITS}
    seen: dict[str, str] = {}
    for split, entries in splits.items():
        for e in entries:
            other = seen.setdefault(e.mesh_key, split)
            if other != split:
                raise BankError(f"splits {other!r} and {split!r} share an anatomy (mesh {e.mesh_key})")


# --- meshing -----------------------------------------------------------------------------------------------------
def _mesh(params: AnatomyParams) -> dict[str, int]:
    """Worker job: mesh into the cache, return the Anatomy's summary (module-level, so a pool can pickle it)."""
    return build_anatomy(params).summary()


class _InlineExecutor(Executor):
    """Runs each job at submit time in this process (``workers=1``): the same driver, no pool."""

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:  # noqa: BLE001 - reported as a failed mesh by the driver
            future.set_exception(exc)
        return future


def _terminate(pool: Executor) -> None:
    """Kill a process pool's workers now (concurrent.futures has no public way to stop a running task)."""
    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        proc.terminate()
        proc.join(5)
    pool.shutdown(wait=False, cancel_futures=True)


def default_workers() -> int:
    return max(1, min(2, os.cpu_count() or 1))


def manifest_path(split: str, spec: BankSpec = DEFAULT_BANK) -> Path:
    return cache_dir() / "banks" / spec.tag / f"{_check_split(split)}.json"


def build_split(split: str, spec: BankSpec = DEFAULT_BANK, *, workers: int | None = None,
                progress: ProgressCallback | None = None, mesh_timeout_s: float | None = MESH_TIMEOUT_S) -> BankSplit:
    """Mesh every anatomy of ``split`` (cached ones load at once), replacing failed meshes; write the manifest.

    A mesh that takes longer than ``mesh_timeout_s`` counts as failed (gmsh can hang on a geometry): the worker
    pool is terminated and restarted, the others in flight are meshed again. ``workers=1`` meshes in this process,
    where no timeout can be enforced.
    """
    planned = plan_split(split, spec)
    others = {s: plan_split(s, spec) for s in SPLITS if s != split}
    check_disjoint(spec, {split: planned, **others})
    stream = _Stream(spec, split)
    n = len(planned)
    workers = default_workers() if workers is None or workers < 1 else workers
    limit = max(5, n // 5)
    used = {e.draw for e in planned}
    failed_draws: set[int] = set()
    replaced: list[Replacement] = []
    done: dict[int, BankEntry] = {}
    cached = sum((cache_dir() / f"anatomy-{e.mesh_key}.npz").exists() for e in planned)
    t0 = time.perf_counter()

    def next_candidate(failed: BankEntry) -> int:
        key = (failed.difficulty.stratum, _flag_keys(failed.difficulty))
        i = 0 if split == "test" else max(used) + 1
        while i < _MAX_CANDIDATES + n:
            if i not in used and i not in failed_draws:
                if split != "test" or (stream[i][1].stratum, _flag_keys(stream[i][1])) == key:
                    return i
            i += 1
        raise BankError(f"{split}: no replacement candidate for anatomy #{failed.index}")

    def failed(entry: BankEntry, error: str) -> str:
        """Record a failed mesh, queue its replacement first; the message for the progress callback."""
        failed_draws.add(entry.draw)
        if len(replaced) >= limit:
            raise BankError(f"{split}: more than {limit} meshes failed; last: anatomy #{entry.index} "
                            f"(draw {entry.draw}): {error}")
        i = next_candidate(entry)
        used.add(i)
        replaced.append(Replacement(entry.index, entry.draw, error, i, entry.params))
        queue.insert(0, BankEntry(entry.index, i, *stream[i]))
        return f"anatomy #{entry.index} (draw {entry.draw}) failed to mesh: {error}; replaced by draw {i}"

    def new_executor() -> Executor:
        return _InlineExecutor() if workers == 1 else ProcessPoolExecutor(max_workers=min(workers, n))

    queue = list(planned)  # jobs not yet submitted; at most `workers` in flight, so progress is live
    running: dict[Future, tuple[BankEntry, float]] = {}
    executor = new_executor()
    try:
        while queue or running:
            while queue and len(running) < workers:
                job = queue.pop(0)
                running[executor.submit(_mesh, job.params)] = (job, time.perf_counter())
            finished, _ = wait(running, timeout=_POLL_S if mesh_timeout_s else None, return_when=FIRST_COMPLETED)
            now = time.perf_counter()
            late = [f for f, (_, t) in running.items() if mesh_timeout_s and now - t > mesh_timeout_s]
            if not finished and late:  # gmsh can hang on a geometry: kill the pool, replace, restart the rest
                _terminate(executor)
                for future, (entry, _) in list(running.items()):
                    del running[future]
                    if future in late:
                        message = failed(entry, f"TimeoutError: meshing took over {mesh_timeout_s:g} s")
                        if progress is not None:
                            progress(len(done), n, message)
                    else:
                        queue.insert(0, entry)
                executor = new_executor()
                continue
            for future in finished:
                entry, _ = running.pop(future)
                message = None
                try:
                    done[entry.index] = dataclasses.replace(entry, mesh=future.result())
                except BrokenProcessPool:
                    raise BankError(f"{split}: a meshing worker died (a gmsh crash?) while meshing anatomy "
                                    f"#{entry.index} (draw {entry.draw}); workers=1 meshes in this process") from None
                except Exception as exc:  # noqa: BLE001 - any mesher failure is reported and replaced
                    message = failed(entry, f"{type(exc).__name__}: {exc}".strip())
                if progress is not None:
                    progress(len(done), n, message)
    finally:
        if running:
            _terminate(executor)
        executor.shutdown(wait=True)
    result = BankSplit(spec, split, tuple(done[k] for k in range(n)), tuple(replaced),
                       {"workers": workers, "wall_s": round(time.perf_counter() - t0, 2),
                        "already_cached": cached, "meshed": n - cached + len(replaced)})
    write_json(manifest_path(split, spec), result.to_dict())
    return result


# --- loading -----------------------------------------------------------------------------------------------------
def read_split(split: str, spec: BankSpec = DEFAULT_BANK) -> BankSplit:
    """The manifest of a built split (parameters, difficulty, replacements; no meshes)."""
    path = manifest_path(split, spec)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise BankError(f"the {split} split of bank {spec.tag} is not built yet: run "
                        f"'hysteroguide anatomy bank --split {split} --out DIR'") from None
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise BankError(f"{path}: unreadable bank manifest ({exc}); delete it and build the split again") from None
    return BankSplit.from_dict(data, spec, str(path))


def iter_bank(split: str, spec: BankSpec = DEFAULT_BANK) -> Iterator[tuple[BankEntry, Anatomy]]:
    """Each entry of a built split with its Anatomy, loaded one at a time from the mesh cache."""
    for entry in read_split(split, spec).entries:
        yield entry, build_anatomy(entry.params)


def load_bank(split: str, spec: BankSpec = DEFAULT_BANK) -> list[Anatomy]:
    """The anatomies of a built split, from the mesh cache (a missing or corrupt mesh is rebuilt, never used)."""
    return [anatomy for _, anatomy in iter_bank(split, spec)]
