"""The instructor's evaluation on simulated novices: paired arms on the same novice seeds (§4.6 of
``shared/reference/instructor-evidence.md``), the expert cohort as reference.

Every novice (a style of :mod:`hysteroguide.experts.novice` and a seed) makes one attempt in every arm —
``none``, ``direction``, ``force``, ``full``, ``sham``, ``oracle`` (:mod:`.follower`) — from the same env start
with the same hand (the novice's generator and the follower's generator are seeded per novice, identically in
every arm; common random numbers). Arms are compared with the paired no-cue attempt of the same novice:

- ``median_pct``: the median over novices of 100 (x_arm − x_none) / x_none (negative = lower), ``ci95`` its
  percentile bootstrap over novices (2000 resamples), ``p`` the two-sided Wilcoxon signed-rank test of
  x_arm − x_none, ``rank_biserial`` the matched-pairs rank-biserial correlation (W+ − W−)/(W+ + W−);
- t_e only over novices who succeeded in both attempts (a failed attempt has none); the force metrics over all
  (the statistics: :mod:`.instructor_stats`).

**Seeds.** Novice ``i`` of a study seeded ``S`` has the reset seed :func:`~hysteroguide.experts.novice.novice_seed`
(S, index) with index = ``TUNE_INDEX_START + i`` (0, 1, …) for *tuning* runs (``held_out=False``, the four tuned
styles only) and ``HELD_OUT_INDEX_START + i`` (1 000 000, 1 000 001, …) for the *reported* held-out runs (all
five styles in turn, the held-out style included). The two ranges never meet for fewer than 10⁶ novices.

The study runs in worker processes (default 2, one torch thread each); each job is one novice in one arm (the
no-cue and the sham attempt of a novice form one job, since the sham replays the no-cue trial's light). Jobs are
handed out novice by novice, so a study that is stopped holds complete novices first; since novice ``i`` is the
same in a study of any size, ``--resume`` with another ``--novices`` reuses them (a 20-novice study stopped after
12 gives the 12-novice study's attempts, and can be taken on to 20 later).
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections import Counter
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..anatomy import AnatomyParams
from ..experts.novice import NOVICE_TRIAL_LIMIT_S
from ..experts.trials import Mapper
from ..instructor.config import InstructorConfig
from ..metrics import PAPER_METRICS, attempt_metrics
from ..provenance import environment
from .follower import ARMS, SHAM_DESIGN, CueFollower, FollowerConfig
from .instructor_stats import BOOTSTRAP_RESAMPLES, finite_median, goals, summarise

DEFAULT_NOVICES = 20  # the default study (hysteroguide instructor evaluate with no options)
TUNE_INDEX_START = 0
HELD_OUT_INDEX_START = 1_000_000
STOP_FORCE_N = 3.0  # §4.7 "time above 3 N −50 %": the amber/red boundary (InstructorConfig.amber_max_n) [E]
SCRIPTED_AGENT = "centreline"  # --policy centreline: the scripted pure-pursuit policy as the direction source
JOB_ARMS = (("none", "sham"), ("direction",), ("force",), ("full",), ("oracle",))  # one job each, per novice



class StudyError(ValueError):
    """Bad input to the study (the message names it)."""


@dataclass(frozen=True)
class StudyConfig:
    """One instructor study."""

    n_novices: int = DEFAULT_NOVICES
    seed: int = 0
    held_out: bool = True  # report on the held-out seeds and styles; False: the tuning seeds (tuned styles only)
    arms: tuple[str, ...] = ARMS
    follower: FollowerConfig = field(default_factory=FollowerConfig)
    instructor: InstructorConfig = field(default_factory=InstructorConfig)  # the instructor's settings (tuning)
    workers: int = 2
    bootstrap_resamples: int = BOOTSTRAP_RESAMPLES
    trial_limit_s: float = NOVICE_TRIAL_LIMIT_S  # shorter only for smoke runs (attempts then end in time_limit)

    def __post_init__(self) -> None:
        if not isinstance(self.n_novices, int) or not 1 <= self.n_novices < HELD_OUT_INDEX_START:
            raise StudyError(f"n_novices={self.n_novices!r} must be an integer in [1, {HELD_OUT_INDEX_START - 1}]")
        if not set(self.arms) <= set(ARMS) or "none" not in self.arms:
            raise StudyError(f"arms={self.arms!r} must be among {', '.join(ARMS)} and include 'none'")
        if not (isinstance(self.trial_limit_s, int | float) and 0 < self.trial_limit_s <= 3600):
            raise StudyError(f"trial_limit_s={self.trial_limit_s!r} must be in (0, 3600] s")
        if not isinstance(self.workers, int) or self.workers < 1:
            raise StudyError(f"workers={self.workers!r} must be an integer >= 1")

    def novices(self) -> list[tuple[int, str, int]]:
        """(index, style name, reset seed) of every novice of the study."""
        from ..experts.novice import ALL_NOVICE_STYLES, NOVICE_STYLES, novice_seed

        styles = ALL_NOVICE_STYLES if self.held_out else NOVICE_STYLES
        start = HELD_OUT_INDEX_START if self.held_out else TUNE_INDEX_START
        return [(start + i, styles[i % len(styles)].name, novice_seed(self.seed, start + i))
                for i in range(self.n_novices)]


# --- one attempt -------------------------------------------------------------------------------------------------
@dataclass
class _Worker:
    env: Any
    instructor: Any
    agent: Any
    anatomy_params: AnatomyParams


_worker: _Worker | None = None


def _init_worker(params: AnatomyParams, policy_path: str, demos_root: str, trial_limit_s: float,
                 instructor_config: InstructorConfig | None = None) -> None:
    global _worker
    import torch

    from ..agents import load_policy
    from ..envs.cervical_passage import CervicalPassageEnv
    from ..experts.novice import novice_config
    from ..instructor import ExpertCohort, Instructor

    torch.set_num_threads(1)
    env = CervicalPassageEnv(params, config=dataclasses.replace(novice_config(), max_episode_time_s=trial_limit_s))
    if policy_path == SCRIPTED_AGENT:
        from ..envs.scripted import CentrelinePolicy

        agent = CentrelinePolicy(env.anatomy)
    else:
        agent = load_policy(policy_path)
        agent.check_env(env)
    cohort = ExpertCohort.from_demos(demos_root)
    _worker = _Worker(env, Instructor(agent, cohort, instructor_config), agent, params)


def _follower_rng(seed: int, index: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, index, 0xF011]))


def run_arm(env, instructor, agent, style: str, novice_seed: int, follower_seed: int, study_seed: int, arm: str,
            config: FollowerConfig, sham_source=None) -> tuple[Any, CueFollower]:
    """One novice attempt in one arm: its Trajectory and the follower (its cue events, silent record)."""
    from ..experts.novice import run_novice_trial

    holder: dict[str, CueFollower] = {}

    def controller(novice):
        f = CueFollower(novice, arm, _follower_rng(study_seed, follower_seed), instructor=instructor
                        if arm != "oracle" else None, agent=agent, config=config, sham_source=sham_source)
        holder["f"] = f
        return f

    traj = run_novice_trial(env, style, novice_seed, controller=controller)
    return traj, holder["f"]


def _attempt_row(traj, follower: CueFollower, arm: str) -> dict[str, Any]:
    m = attempt_metrics(traj)
    f = np.linalg.norm(traj.force_n, axis=1)
    dt = float(np.median(np.diff(traj.time_s))) if traj.n_steps > 1 else 0.0
    duration = float(traj.time_s[-1] - traj.time_s[0]) if traj.n_steps > 1 else 0.0
    events = follower.events
    messages = [e for e in events if e["kind"] not in ("arrow", "light")]
    return {"arm": arm, "outcome": traj.outcome, "success": bool(m.success),
            **{k: getattr(m, k) for k in PAPER_METRICS},
            "time_above_3n_s": float(np.sum(f > STOP_FORCE_N) * dt), "duration_s": duration,
            "idle_time_s": m.idle_time_s, "path_length_mm": m.path_length_mm,
            "cue_episodes": len(events), "complied": int(sum(e["complied"] for e in events)),
            "messages": len(messages), "messages_by_key": dict(sorted(Counter(e["kind"] for e in messages).items())),
            "arrow_episodes": sum(e["kind"] == "arrow" for e in events),
            "light_episodes": sum(e["kind"] == "light" for e in events)}


_worker_init: tuple | None = None


def _job_task(init: tuple, job: tuple) -> list[dict[str, Any]]:
    """One job where the worker is set up on first use (a Ray task, say): the same attempts as in the pool."""
    global _worker_init
    if _worker is None or _worker_init != init:
        _init_worker(*init)
        _worker_init = init
    return _job(*job)


def _job(index: int, style: str, novice_seed: int, study_seed: int, arms: tuple[str, ...],
         config: FollowerConfig) -> list[dict[str, Any]]:
    w = _worker
    assert w is not None, "worker not initialised"
    rows, silent = [], None
    for arm in arms:
        traj, fol = run_arm(w.env, w.instructor, w.agent, style, novice_seed, index, study_seed, arm, config,
                            sham_source=silent)
        if arm == "none":
            silent = fol.silent_record()
        rows.append({"index": index, "style": style, "seed": novice_seed, **_attempt_row(traj, fol, arm)})
    return rows


def _attempt_line(row: dict[str, Any]) -> str:
    import json

    from .._io import json_default

    return json.dumps(row, default=json_default) + "\n"


def _log_rows(path: str | Path | None, rows: list[dict[str, Any]]) -> None:
    if path is None:
        return
    with open(path, "a") as fh:  # appended, one line per attempt (a log, not a result: results.json is atomic)
        fh.writelines(_attempt_line(r) for r in rows)


# --- the study -------------------------------------------------------------------------------------------------------
def run_study(config: StudyConfig, *, policy_path: str | Path, demos_root: str | Path,
              anatomy: AnatomyParams | None = None,
              progress: Callable[[int, int, dict[str, Any]], None] | None = None,
              attempts_log: str | Path | None = None, mapper: Mapper | None = None,
              done_rows: Sequence[dict[str, Any]] = (), run_missing: bool = True) -> dict[str, Any]:
    """Run every (novice, arm) attempt and return the contents of results.json (with ``attempts``: every row).
    ``attempts_log``: a JSON-lines file that receives every attempt's row as soon as it is done (a long study
    interrupted keeps what it measured). ``mapper`` (e.g. Ray tasks, :mod:`hysteroguide.experiments.rollouts`)
    runs the jobs instead of ``config.workers`` local processes; every attempt is seeded, so the rows are the
    same. ``done_rows``: rows of this same study measured before (an interrupted run's log, :func:`read_attempts`):
    a job whose every attempt is among them is not run again. ``run_missing=False``: nothing is run; the results are
    those of the measured attempts, and the attempts not measured are listed under ``missing`` (an arm's figures
    are then over the novices it has)."""
    from ..datasets import load_demos

    params = anatomy or AnatomyParams()
    t0 = time.perf_counter()
    novices = config.novices()
    wanted = {(i, a) for i, _, _ in novices for a in config.arms}
    previous = {(r["index"], r["arm"]): r for r in done_rows if (r["index"], r["arm"]) in wanted}
    jobs = []
    for index, style, seed in novices:
        for group in JOB_ARMS:
            arms = tuple(a for a in group if a in config.arms)
            if arms and not all((index, a) in previous for a in arms):
                jobs.append((index, style, seed, config.seed, arms, config.follower))
    missing = []
    if not run_missing:
        missing = [{"index": i, "arm": a} for i, _, _ in novices for a in config.arms if (i, a) not in previous]
        jobs = []
    for j in jobs:  # a job that runs again replaces whatever part of it was measured before (the same rows)
        for a in j[4]:
            previous.pop((j[0], a), None)
    total = len(previous) + sum(len(j[4]) for j in jobs)
    rows: list[dict[str, Any]] = list(previous.values())
    done = len(rows)
    workers = min(config.workers, max(len(jobs), 1), os.cpu_count() or 1)
    init = (params, str(policy_path), str(demos_root), float(config.trial_limit_s), config.instructor)
    if mapper is not None:
        workers = 0  # whatever the mapper runs on
        for _, res in mapper(_job_task, [(init, j) for j in jobs]):
            _log_rows(attempts_log, res)
            rows.extend(res)
            done += len(res)
            if progress is not None:
                progress(done, total, res[-1])
    elif not jobs:  # every attempt measured before, or --summarise-only: no worker to start
        pass
    elif workers <= 1:
        _init_worker(*init)
        results = (_job(*j) for j in jobs)
        for res in results:
            _log_rows(attempts_log, res)
            rows.extend(res)
            done += len(res)
            if progress is not None:
                progress(done, total, res[-1])
    else:
        with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=init) as pool:
            futures = [pool.submit(_job, *j) for j in jobs]
            from concurrent.futures import as_completed

            for fut in as_completed(futures):
                res = fut.result()
                _log_rows(attempts_log, res)
                rows.extend(res)
                done += len(res)
                if progress is not None:
                    progress(done, total, res[-1])
    rows.sort(key=lambda r: (r["index"], config.arms.index(r["arm"])))
    experts = [attempt_metrics(t) for t in load_demos(demos_root).trajectories()]
    arms = summarise(rows, experts, config)
    by_style: dict[str, dict[str, Any]] = {}
    for style in sorted({r["style"] for r in rows}):
        sub = [r for r in rows if r["style"] == style]
        by_style[style] = {arm: {"n": sum(r["arm"] == arm for r in sub),
                                 "median": {k: finite_median([r[k] for r in sub if r["arm"] == arm])
                                            for k in PAPER_METRICS}}
                           for arm in config.arms}
    return {
        "arms": arms,
        "goals": goals(arms),
        "n_novices": config.n_novices,
        "seeds": [s for _, _, s in novices],
        "novices": [{"index": i, "style": st, "seed": s} for i, st, s in novices],
        "held_out": config.held_out,
        "seed_ranges": {"tune_index_start": TUNE_INDEX_START, "held_out_index_start": HELD_OUT_INDEX_START,
                        "index": f"novice_seed(study seed, index); index = "
                                 f"{HELD_OUT_INDEX_START if config.held_out else TUNE_INDEX_START} + i"},
        "per_style": by_style,
        "study_seed": config.seed,
        "trial_limit_s": config.trial_limit_s,
        "follower": dataclasses.asdict(config.follower),
        "instructor": dataclasses.asdict(config.instructor),
        "policy": str(policy_path),
        "experts": str(demos_root),
        "anatomy": params.to_dict(),
        "attempts": rows,
        "expert_values": {k: [float(getattr(m, k)) for m in experts] for k in PAPER_METRICS},
        "missing": missing,
        "timings": {"total_s": time.perf_counter() - t0, "workers": workers, "resumed_attempts": len(previous)},
        "environment": environment(),  # the stack and machine the attempts of this run were measured with
    }


def study_identity(config: StudyConfig, policy_path: str | Path, demos_root: str | Path,
                   anatomy: AnatomyParams) -> dict[str, Any]:
    """What makes two runs the same study (``DIR/study.json``; ``--resume`` refuses another): the configuration
    except the worker count and the number of novices (novice ``i`` is the same in a study of any size), the
    policy file's bytes (sha256), the expert dataset and the anatomy."""
    import hashlib

    cfg = dataclasses.asdict(config)
    cfg.pop("workers")
    cfg.pop("n_novices")  # the instructor's settings stay: a study started with other ones is not resumed
    policy = str(policy_path)
    digest = hashlib.sha256(Path(policy).read_bytes()).hexdigest() if Path(policy).is_file() else None
    return {"config": cfg, "policy": policy, "policy_sha256": digest, "experts": str(Path(demos_root).resolve()),
            "anatomy": anatomy.to_dict(), "sham_design": SHAM_DESIGN}


def read_attempts(path: str | Path, *, repair: bool = False) -> list[dict[str, Any]]:
    """The rows of an attempts log (JSON lines); a torn last line (the run stopped while writing it) is skipped.
    ``repair``: the log is rewritten (atomically) with its whole rows only, so that rows appended after it are
    not swallowed by the torn line."""
    from .._io import read_jsonl, write_text

    rows = [r for r in read_jsonl(path) if isinstance(r, dict) and {"index", "arm"} <= set(r)]
    if repair:
        write_text(path, "".join(_attempt_line(r) for r in rows))
    return rows
