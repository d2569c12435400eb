"""A sweep: every trial of a :class:`SweepSpec` as a Ray Tune trial, locally or on a cluster, resumable.

The sweep folder ``DIR`` is Ray Tune's experiment folder (``tuner.pkl``, ``experiment_state-*.json``), and each
trial's Tune folder ``DIR/<trial id>/`` (``params.json``, ``result.json``, ``progress.csv``) also holds the trial
itself (:mod:`.trial`: ``trial.json``, ``final.json`` and the training run folder ``run/``). Beside them:

- ``sweep.toml``  the sweep file as given (a resume must be given the same file: ``Tuner.restore`` is for
  resuming an unchanged spec only);
- ``sweep.json``  every trial (``config``, ``seed``, ``status``, its final metrics), the per-point summary (median,
  mean, bootstrap 95 % CI and interquartile mean over seeds) and the best point;
- ``sweep.csv``   one row per trial;
- ``sensitivity.png`` (each metric against each swept parameter: seeds as points, medians as lines, the bootstrap
  95 % band of the mean shaded) and, with two grid parameters, ``heatmap.png``;
- in a one-at-a-time sweep, ``sweep.json``'s ``sensitivity`` (:func:`.stats.one_at_a_time`: which parameter
  changes which metric, with permutation tests and confidence intervals) and the same as a table,
  ``sensitivity.md``.

A sweep is finished when every trial has its ``final.json`` -- not when Tune returns: an interrupted ``fit()``
returns normally (stack-notes.md). ``--resume`` restores Tune's experiment when its state is in ``DIR``; a folder
that holds only the trials' own files (Tune's state left behind, say, on another machine) resumes too: a new
Tune run over the trials without a ``final.json``. So a sweep can be carried between machines or sessions as its
``sweep.toml`` and its finished trials' folders. On a cluster, ``DIR`` must be on a file system every node sees
(NFS), as Ray Tune requires of a local ``storage_path`` across nodes.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import threading
import time
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._io import write_json, write_text
from . import _ray
from .spec import LEARNING_METRICS, TRIAL_METRICS, SweepError, SweepSpec, TrialSpec
from .stats import one_at_a_time, seed_stats, sensitivity_table
from .trial import RUN_DIR, learning_metrics, read_final, run_trial

SWEEP_FILE, SWEEP_JSON, SWEEP_CSV, SENSITIVITY_MD = "sweep.toml", "sweep.json", "sweep.csv", "sensitivity.md"
SWEEP_FORMAT = 1
STATUSES = ("finished", "error", "unfinished")


@dataclass(frozen=True)
class SweepResult:
    out: Path
    trials: list[dict[str, Any]]
    summary: dict[str, Any]
    wall_s: float

    @property
    def complete(self) -> bool:
        return bool(self.summary["complete"])

    @property
    def n_finished(self) -> int:
        return sum(t["status"] == "finished" for t in self.trials)


def _tune_trial(config: dict[str, Any]) -> None:
    """The Ray Tune function trainable: one trial, its episodes reported as they come, its final metrics last."""
    spec = dict(config["spec"])
    root = Path(spec.pop("root"))
    trial = TrialSpec.from_dict(spec)

    def forward(row: dict[str, Any]) -> None:
        _ray.report({k: v for k, v in row.items() if isinstance(v, int | float) and not isinstance(v, bool)})

    final = run_trial(trial, root / trial.id, report=forward, where={"ray_node": _ray.node_id()})
    _ray.report({**final["metrics"], "trial/finished": 1, "trial/episodes": final["episodes"]})


OPTUNA_SCORE = "sweep/score"  # what an Optuna trial reports last: the mean of the metric over its seeds


def _tune_point(config: dict[str, Any]) -> None:
    """The Ray Tune function trainable of an Optuna search: one proposed point, every seed in turn (a folder
    ``o-<trial id>/s<seed>`` each), then the mean of the ranked metric over them."""
    from .spec import parse_sweep

    spec = parse_sweep(config["sweep"], source=config["source"])
    values = {key: config[safe] for safe, key in config["names"].items()}
    root, folder = Path(config["root"]), f"o-{_ray.trial_id()}"
    scores = []
    for seed in spec.seeds:
        trial = dataclasses.replace(spec.trial(-1, values, seed), id=f"{folder}/s{seed}")
        final = run_trial(trial, root / trial.id, where={"ray_node": _ray.node_id()})
        scores.append(final["metrics"][spec.metric])
    defined = [x for x in scores if x is not None]
    _ray.report({OPTUNA_SCORE: float(np.mean(defined)) if defined else float("nan"), "trial/finished": 1})


def _optuna_space(spec: SweepSpec) -> tuple[dict[str, tuple], dict[str, str]]:
    space, names = {}, {}
    for i, (key, v) in enumerate(spec.parameters.items()):
        safe = f"p{i}"  # Tune flattens nested keys on '/', Optuna names on '.': plain names, mapped back
        names[safe] = key
        if isinstance(v, tuple):
            space[safe] = ("choice", list(v))
        elif v.integer:
            space[safe] = ("lograndint" if v.log else "randint", v.low, v.high)
        else:
            space[safe] = ("loguniform" if v.log else "uniform", v.low, v.high)
    return space, names


def optuna_trials(out: Path, spec: SweepSpec) -> list[TrialSpec]:
    """The trials an Optuna search has started so far (from their ``trial.json``), points numbered in the order
    they began."""
    from .trial import TRIAL_FILE

    folders = sorted((p for p in out.glob("o-*") if p.is_dir()),
                     key=lambda p: min((q.stat().st_mtime_ns for q in p.glob(f"s*/{TRIAL_FILE}")), default=0))
    trials = []
    for point, folder in enumerate(folders):
        for seed in spec.seeds:
            path = folder / f"s{seed}" / TRIAL_FILE
            if path.is_file():
                trials.append(dataclasses.replace(TrialSpec.from_dict(json.loads(path.read_text())), point=point))
    return trials


def check_out(out: Path, spec_text: str, resume: bool) -> None:
    """Refuse a folder that would lose work: a new sweep needs an empty (or absent) folder; a resume needs the
    folder of a sweep started with the same file."""
    stored = out / SWEEP_FILE
    if resume:
        if not stored.is_file():
            raise SweepError(f"--out {out}: no sweep to resume ({SWEEP_FILE} is missing)")
        if not same_sweep(stored.read_text(), spec_text):
            raise SweepError(f"--out {out}: the sweep there was started with another file ({stored}); a resume "
                             f"needs the same file -- start a new sweep in a new folder to change it")
    elif out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise SweepError(f"--out {out}: already holds files; pass --resume to continue that sweep or choose a new "
                         f"folder")


SMOKE_TEST_MARKER = "# --smoke-test\n"  # the first line of a stored sweep file that ran with --smoke-test


def same_sweep(a: str, b: str) -> bool:
    """Whether two sweep files describe the same sweep: the same text, or the same TOML content with the same
    ``--smoke-test`` marker (a comment or layout edited since the start does not stop a resume)."""
    if a == b:
        return True
    try:
        return (a.startswith(SMOKE_TEST_MARKER) == b.startswith(SMOKE_TEST_MARKER)
                and tomllib.loads(a) == tomllib.loads(b))
    except tomllib.TOMLDecodeError:
        return False


def prepare(trials: list[TrialSpec], progress: Callable[[str, int, int], None] | None = None) -> None:
    """Mesh every anatomy and generate every default expert cohort the trials need, once, before any trial
    starts (so parallel trials never mesh or generate the same thing twice)."""
    from ..anatomy import build_anatomy
    from ..experts.generate import default_demos, default_demos_root

    anatomies = {json_key(t.anatomy): t for t in trials}
    for i, t in enumerate(anatomies.values()):
        build_anatomy(t.anatomy_params())
        if progress is not None:
            progress("meshing anatomies", i + 1, len(anatomies))
    cohorts = {json_key(t.anatomy): t for t in trials if t.demos is None and t.train_config().schedule.uses_demos}
    for t in cohorts.values():
        params = t.anatomy_params()
        if not default_demos_root(params).exists():
            n = [0]

            def tick(_episode, n=n) -> None:
                n[0] += 1
                if progress is not None:
                    progress("expert cohort (once per anatomy)", n[0], 25)

            default_demos(params, progress=tick)


def json_key(d: dict[str, Any]) -> str:
    return json.dumps(d, sort_keys=True)


def run_sweep(spec: SweepSpec, spec_text: str, out: str | Path, *, address: str | None = None,
              max_concurrent: int | None = None, resume: bool = False,
              progress: Callable[[str, int, int], None] | None = None) -> SweepResult:
    """Run (or resume) the sweep into ``out``; returns every trial's status and metrics (also written)."""
    out = Path(out).resolve()
    check_out(out, spec_text, resume)
    optuna = spec.search == "optuna"
    trials = spec.trials() if not optuna else []
    if optuna:  # the first point's anatomy and cohort; a proposal with another anatomy meshes it in its trial
        prepare([spec.trial(0, {k: (v[0] if isinstance(v, tuple) else v.low) for k, v in spec.parameters.items()},
                            spec.seeds[0])], progress)
    else:
        prepare(trials, progress)
    out.mkdir(parents=True, exist_ok=True)
    if not resume:
        write_text(out / SWEEP_FILE, spec_text)
    t0 = time.perf_counter()
    pending = [t for t in trials if read_final(out / t.id) is None]
    if not optuna and not pending:  # every trial has its final.json (a finished sweep resumed): results only
        return write_results(spec, out, trials, wall_s=0.0, ray={"address": None, "cpus": 0,
                                                                 "max_concurrent": max_concurrent})
    with _ray.connect(address) as connection:
        watcher = _Watcher(out, spec, trials, progress)
        watcher.start()
        try:
            if optuna:
                space, names = _optuna_space(spec)
                _ray.run_tune_search(_tune_point, space, {"names": names, "sweep": spec.to_dict(),
                                                          "source": spec.source, "root": str(out)},
                                     experiment_dir=str(out), metric=OPTUNA_SCORE, mode=spec.mode,
                                     samples=spec.samples, seed=spec.sampler_seed, max_concurrent=max_concurrent,
                                     resume=resume)
            else:
                # Tune's own state when it is there (Tuner.restore); without it (the folder was copied without
                # Ray's files, e.g. from another machine) a new Tune run over the trials without a final.json
                restore = resume and _ray.can_restore(str(out))
                configs = [{**t.as_dict(), "root": str(out)} for t in pending]
                _ray.run_tune(_tune_trial, configs, experiment_dir=str(out), dirname=lambda c: c["id"],
                              max_concurrent=max_concurrent, resume=restore)
        finally:
            watcher.stop()
        cpus = connection.cpus
    wall_s = time.perf_counter() - t0
    if optuna:
        trials = optuna_trials(out, spec)
    return write_results(spec, out, trials, wall_s=wall_s,
                         ray={"address": connection.address, "cpus": cpus, "max_concurrent": max_concurrent})


def summarise_sweep(spec: SweepSpec, spec_text: str, out: str | Path) -> SweepResult:
    """The results of what has finished in the sweep folder ``out`` (``--resume --summarise-only``): nothing runs
    and no Ray starts; ``sweep.json``, ``sweep.csv`` and the figures are rewritten."""
    out = Path(out).resolve()
    check_out(out, spec_text, True)
    trials = spec.trials() if spec.search != "optuna" else optuna_trials(out, spec)
    return write_results(spec, out, trials, wall_s=0.0, ray={"address": None, "cpus": 0, "max_concurrent": None})


class _Watcher:
    """Calls ``progress("trials", finished, total)`` as trials write their ``final.json`` (a thread polling the
    folder: nothing of it is pickled into Tune's state)."""

    def __init__(self, out: Path, spec: SweepSpec, trials: list[TrialSpec],
                 progress: Callable[[str, int, int], None] | None) -> None:
        self.out, self.spec, self.trials, self.progress = out, spec, trials, progress
        self.total = len(trials) or spec.samples * len(spec.seeds)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self) -> None:
        if self.progress is not None:
            self._thread.start()

    def _done(self) -> int:
        trials = self.trials or optuna_trials(self.out, self.spec)
        return sum(read_final(self.out / t.id) is not None for t in trials)

    def _run(self) -> None:
        while True:
            self.progress("trials", self._done(), self.total)
            if self._stop.wait(1.0):
                return

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join()
            self.progress("trials", self._done(), self.total)


def trial_rows(out: Path, trials: list[TrialSpec]) -> list[dict[str, Any]]:
    rows = []
    for t in trials:
        final = read_final(out / t.id)
        if final is not None:
            status = "finished"
        elif (out / t.id / "error.txt").is_file() or (out / t.id / "error.pkl").is_file():
            status = "error"
        else:
            status = "unfinished"
        metrics = dict((final or {}).get("metrics", {}))
        if final is not None:  # how it learned, from its own training log
            metrics.update(learning_metrics(out / t.id / RUN_DIR))
        row: dict[str, Any] = {"id": t.id, "point": t.point, "seed": t.seed, "config": t.values, "status": status,
                               "metrics": metrics}
        for key in ("episodes", "env_steps", "updates", "train_s", "trial_s", "stopped_early", "budget_stopped",
                    "host", "ray_node"):
            row[key] = (final or {}).get(key)
        if status == "error":
            row["error"] = _error_line(out / t.id)
        rows.append(row)
    return rows


def _error_line(trial_dir: Path) -> str:
    path = trial_dir / "error.txt"
    if not path.is_file():
        return "the trial failed (see its folder)"
    lines = [line for line in path.read_text(errors="replace").splitlines() if line.strip()]
    return lines[-1][:300] if lines else "the trial failed (see error.txt)"


def point_summary(spec: SweepSpec, rows: list[dict[str, Any]], seed: int = 0) -> list[dict[str, Any]]:
    """Per point, over its finished seeds: each metric's median, mean, interquartile mean and a bootstrap 95 % CI
    of the mean (2000 resamples, seeded)."""
    rng = np.random.default_rng(seed)
    out = []
    for point in sorted({r["point"] for r in rows}):
        mine = [r for r in rows if r["point"] == point]
        done = [r for r in mine if r["status"] == "finished"]
        entry: dict[str, Any] = {"point": point, "config": mine[0]["config"], "n_seeds": len(mine),
                                 "n_finished": len(done), "metrics": {}}
        for m in (*TRIAL_METRICS, *LEARNING_METRICS):
            x = np.array([r["metrics"][m] for r in done if r["metrics"].get(m) is not None], dtype=float)
            entry["metrics"][m] = seed_stats(x, rng) if len(x) else None  # None: no seed had the metric defined
        out.append(entry)
    return out


def write_results(spec: SweepSpec, out: Path, trials: list[TrialSpec], *, wall_s: float,
                  ray: dict[str, Any]) -> SweepResult:
    rows = trial_rows(out, trials)
    points = point_summary(spec, rows)
    scored = [p for p in points if p["metrics"][spec.metric] is not None]
    best = None
    if scored:
        sign = 1.0 if spec.mode == "max" else -1.0
        best = max(scored, key=lambda p: sign * p["metrics"][spec.metric]["median"])
    n_trials = len(rows) if spec.search != "optuna" else spec.samples * len(spec.seeds)
    n_finished = sum(r["status"] == "finished" for r in rows)
    summary = {"format": SWEEP_FORMAT, "spec": spec.to_dict(), "fingerprint": spec.fingerprint(),
               "metric": spec.metric, "mode": spec.mode, "n_trials": n_trials, "n_finished": n_finished,
               "complete": n_finished == n_trials, "wall_s": wall_s, "ray": ray,
               "trials": rows, "points": points, "best": best}
    from .plots import LABELS, LEARNING_SHOWN, SHOWN, heatmap, sensitivity

    if spec.search == "one-at-a-time" and spec.parameters:
        summary["sensitivity"] = one_at_a_time(spec.baseline(), list(spec.parameters), rows,
                                               list(dict.fromkeys([spec.metric, *SHOWN, *LEARNING_SHOWN])))
    write_json(out / SWEEP_JSON, summary)
    write_text(out / SWEEP_CSV, _csv(spec, rows))
    if "sensitivity" in summary:
        write_text(out / SENSITIVITY_MD, _sensitivity_md(spec, summary, LABELS))

    if any(r["status"] == "finished" for r in rows) and spec.parameters:
        sensitivity(spec, rows, out / "sensitivity.png")
        if len(spec.grid_axes) == 2 and not spec.ranges and spec.search == "grid":
            heatmap(spec, rows, out / "heatmap.png")
    return SweepResult(out, rows, summary, wall_s)


def _sensitivity_md(spec: SweepSpec, summary: dict[str, Any], labels: dict[str, str]) -> str:
    s = summary["sensitivity"]
    return (f"# Sensitivity: {spec.preset} preset, {spec.episodes} episodes per trial, seeds {list(spec.seeds)}\n\n"
            f"{summary['n_finished']} of {summary['n_trials']} trials finished. One parameter moved at a time, the "
            f"others at the base point. Per value: the mean over seeds of each trial's evaluation "
            f"({spec.eval_episodes} deterministic episodes) and, for the training rows, of its training log (the share "
            f"of training episodes that passed; the episodes it trained: the stopping rule's episode, or the budget of "
            f"{spec.episodes} where the rule never fired). Test: {s['method']}; family-wise α = {s['alpha']}.\n\n"
            + sensitivity_table(s, labels))


def _csv(spec: SweepSpec, rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    params = list(spec.parameters)
    w = csv.writer(buf, lineterminator="\n")
    metrics = (*TRIAL_METRICS, *LEARNING_METRICS)
    w.writerow(["id", "point", "seed", *params, "status", *metrics, "episodes", "trial_s", "budget_stopped"])
    for r in rows:
        w.writerow([r["id"], r["point"], r["seed"], *(r["config"].get(p) for p in params), r["status"],
                    *(r["metrics"].get(m, "") for m in metrics), r["episodes"] if r["episodes"] is not None
                    else "", "" if r["trial_s"] is None else f"{r['trial_s']:.2f}",
                    "" if r["budget_stopped"] is None else r["budget_stopped"]])
    return buf.getvalue()
