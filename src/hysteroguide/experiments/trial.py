"""One sweep trial: an ordinary training run (the :class:`~hysteroguide.agents.Trainer` that ``hysteroguide train``
runs), then a deterministic evaluation of its policy, written as ``final.json``.

A trial is a pure function of its :class:`TrialSpec` (every episode reset is seeded and all other randomness lives
in saved generators, see :mod:`hysteroguide.agents.trainer`): run here, in a Ray worker or resumed after an
interruption, the same spec gives the same ``final.json`` numbers -- except when a wall-clock budget
(``minutes``) ends it, which is machine-dependent and recorded as ``budget_stopped``.

Its folder (``run_dir``) holds the training run (``config.toml``, ``metrics.jsonl``, ``checkpoint.pt``,
``policy.pt``, ``tensorboard/``), ``trial.json`` (the spec) and, once finished, ``final.json``. A trial whose
folder already holds ``final.json`` is not run again; one with a checkpoint resumes from it.
"""

from __future__ import annotations

import json
import math
import shutil
import socket
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .._io import write_json
from .spec import LEARNING_METRICS, TRIAL_METRICS, TrialSpec

FINAL_FILE, TRIAL_FILE, RUN_DIR = "final.json", "trial.json", "run"


def read_final(trial_dir: str | Path) -> dict[str, Any] | None:
    """The finished trial's ``final.json`` (None when it has not finished)."""
    path = Path(trial_dir) / FINAL_FILE
    try:
        data = json.loads(path.read_text())
    except (FileNotFoundError, json.JSONDecodeError):
        return None
    return data if isinstance(data, dict) and set(TRIAL_METRICS) <= set(data.get("metrics", {})) else None


def final_metrics(evaluation: Any) -> dict[str, float]:
    """The trial metrics (TRIAL_METRICS) of an :class:`~hysteroguide.evaluation.Evaluation`: success rate, mean
    return and the medians of the paper's four metrics over the evaluation episodes (None where undefined)."""
    s = evaluation.summary()
    out = {"eval/success_rate": s["success_rate"], "eval/mean_return": s["mean_return"],
           "eval/max_force_N": s["max_force_N"]["median"], "eval/integral_force_Ns": s["integral_force_Ns"]["median"],
           "eval/execution_time_s": s["execution_time_s"]["median"], "eval/force_fft": s["force_fft"]["median"]}
    # None where a metric is undefined (t_e of an evaluation without a success): flagged, never a number
    return {k: float(v) if v is not None and math.isfinite(v) else None for k, v in out.items()}


def learning_metrics(run_dir: str | Path) -> dict[str, float | None]:
    """:data:`~.spec.LEARNING_METRICS` from a training run's ``metrics.jsonl`` (None where it holds no episode)."""
    from ..agents.trainer import METRICS_FILE, read_metrics

    rows = read_metrics(run_dir) if (Path(run_dir) / METRICS_FILE).is_file() else []
    episodes = [r for r in rows if "rollout/success" in r]
    if not episodes:
        return dict.fromkeys(LEARNING_METRICS)
    n = len(episodes)
    return {"train/success_rate": sum(float(r["rollout/success"]) for r in episodes) / n,
            "train/time_limit_rate": sum(r.get("rollout/outcome") == "time_limit" for r in episodes) / n,
            "train/episodes": float(max(int(r["episode"]) for r in episodes))}


def run_trial(trial: TrialSpec, trial_dir: str | Path, *, report: Callable[[dict[str, Any]], None] | None = None,
              where: dict[str, Any] | None = None) -> dict[str, Any]:
    """Train and evaluate ``trial`` in ``trial_dir``; returns (and writes) the ``final.json`` content.

    ``report(row)`` gets each episode's metrics row (a sweep forwards it to Ray Tune); ``where`` (e.g. the Ray
    node) is recorded in ``final.json`` as it is.
    """
    import torch

    from ..agents import Trainer
    from ..agents.policy import load_policy
    from ..agents.trainer import CHECKPOINT_FILE, POLICY_FILE
    from ..anatomy import build_anatomy
    from ..datasets import load_demos
    from ..envs.settings import env_from_settings
    from ..evaluation import evaluate_policy

    torch.set_num_threads(1)
    trial_dir = Path(trial_dir)
    done = read_final(trial_dir)
    if done is not None:
        return done
    run_dir = trial_dir / RUN_DIR
    resume = (run_dir / CHECKPOINT_FILE).is_file()
    if run_dir.exists() and not resume:
        shutil.rmtree(run_dir)  # the sweep's own run, interrupted before its first checkpoint
    trial_dir.mkdir(parents=True, exist_ok=True)
    write_json(trial_dir / TRIAL_FILE, trial.as_dict())
    t0 = time.perf_counter()
    build_anatomy(trial.anatomy_params())
    env = env_from_settings(trial.env_settings())
    cfg = trial.train_config()
    demos = None
    if cfg.schedule.uses_demos:
        demos = load_demos(trial.demos or default_cohort(trial)).transitions(reward_weights=trial.reward)
    deadline = None if trial.minutes is None else time.monotonic() + 60.0 * trial.minutes
    stopped = {"budget": False}

    def out_of_time() -> bool:
        stopped["budget"] = deadline is not None and time.monotonic() >= deadline
        return stopped["budget"]

    trainer = Trainer(cfg, run_dir, env, demos=demos, resume=resume, on_episode=report, should_stop=out_of_time,
                      tensorboard=True)
    result = trainer.run()
    policy = load_policy(run_dir / POLICY_FILE)
    evaluation = evaluate_policy(policy, env, trial.eval_episodes, seed=trial.seed)
    final = {"id": trial.id, "point": trial.point, "seed": trial.seed, "values": trial.values,
             "metrics": final_metrics(evaluation), "episodes": result.episodes, "env_steps": result.env_steps,
             "updates": result.updates, "train_s": result.elapsed_s, "stopped_early": result.stopped_early,
             "budget_stopped": stopped["budget"], "trial_s": time.perf_counter() - t0,
             "host": socket.gethostname(), **(where or {})}
    write_json(trial_dir / FINAL_FILE, final)
    return final


def default_cohort(trial: TrialSpec) -> Path:
    """The anatomy's synthetic expert cohort (generated once into the cache; a sweep makes it before any trial)."""
    from ..experts.generate import default_demos

    return default_demos(trial.anatomy_params())
