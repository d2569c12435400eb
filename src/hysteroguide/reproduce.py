"""The main job: expert cohort -> training -> evaluation -> comparison -> report, in one call.

``hysteroguide reproduce --preset quick --out DIR`` (and ``make demo``) runs it. DIR receives::

    train/           the training run (config.toml, metrics.jsonl, tensorboard/, checkpoint.pt, policy.pt)
    eval/            the agent's evaluation episodes (trajectories/, episodes.json, summary.json)
    figures/         boxplots.png, force_profiles.png, reward_curve.png
    results.json     agent and expert summaries, Mann-Whitney tests, wins, the paper's figures, timings
    report.html      everything above in one self-contained page

The default cohort (5 experts x 5 trials, seed 0) is generated once into the cache and reused; other cohort
sizes are generated into DIR/demos.
"""

from __future__ import annotations

import dataclasses
import datetime
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import __version__
from ._io import write_json
from .anatomy import AnatomyParams

Stage = Callable[[str, int | None], Callable[[int, str], None]]  # (name, total) -> update(completed, text)


@dataclass(frozen=True)
class ReproducePreset:
    """One way to run the whole pipeline."""

    name: str
    train_preset: str  # an agents preset: "fast" or "paper"
    train_overrides: dict[str, Any] = field(default_factory=dict)
    eval_episodes: int = 50  # the paper: 50 agent episodes
    n_experts: int = 5  # the paper: 5 experts x 5 trials
    n_trials: int = 5
    description: str = ""


REPRODUCE_PRESETS = {
    "quick": ReproducePreset("quick", "fast", description="fast preset (modern SAC, at most 100 episodes), 50 "
                                                          "evaluation episodes: 35-90 min on 2 cores with the "
                                                          "cohort cached (measured), plus the cohort once"),
    "paper": ReproducePreset("paper", "paper", description="the paper's learning process (1000 episodes): hours"),
    "tiny": ReproducePreset("tiny", "fast", {"schedule.episodes": 2, "schedule.pretrain_updates": 20,
                                             "schedule.learning_starts": 32, "sac.batch_size": 32,
                                             "schedule.buffer_size": 20_000, "schedule.checkpoint_every": 1},
                            eval_episodes=2, n_experts=1, n_trials=2,
                            description="smoke test of the pipeline: minutes, meaningless numbers"),
}


class ReproduceError(ValueError):
    """Bad input to the pipeline (the message names it)."""


def reproduce(out: str | Path, preset: str = "quick", *, anatomy: AnatomyParams | None = None, seed: int = 0,
              stage: Stage | None = None) -> dict[str, Any]:
    """Run the pipeline into ``out`` (which must not hold files yet); returns the contents of results.json."""
    import torch

    from .agents import Trainer, load_policy, read_metrics
    from .agents import preset as train_preset
    from .datasets import load_demos
    from .envs.cervical_passage import CervicalPassageEnv
    from .evaluation import compare_cohorts, evaluate_policy
    from .experts.generate import default_demos, generate_demos
    from .metrics import attempt_metrics
    from .report.figures import force_profiles, metric_boxplots, reward_curve
    from .report.html import write_report

    if preset not in REPRODUCE_PRESETS:
        raise ReproduceError(f"preset {preset!r} is not known; allowed: {', '.join(REPRODUCE_PRESETS)}")
    p = REPRODUCE_PRESETS[preset]
    out = Path(out)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise ReproduceError(f"{out}: already holds files; choose a new folder (nothing was changed)")
    out.mkdir(parents=True, exist_ok=True)
    params = anatomy or AnatomyParams()
    stage = stage or (lambda name, total: (lambda done, text="": None))
    torch.set_num_threads(1)
    timings: dict[str, float] = {}
    t_all = time.perf_counter()

    # 1. the expert cohort
    t0 = time.perf_counter()
    tick = stage("expert cohort", p.n_experts * p.n_trials)
    count = [0]

    def on_trial(ep) -> None:
        count[0] += 1
        tick(count[0], f"{ep.metadata.get('expert')} #{ep.metadata.get('trial')}: {ep.outcome}")

    if (p.n_experts, p.n_trials) == (5, 5):
        demos_root = default_demos(params, progress=on_trial)
    else:
        demos_root = out / "demos"
        generate_demos(demos_root, n_experts=p.n_experts, n_trials=p.n_trials, anatomy=params, progress=on_trial)
    tick(p.n_experts * p.n_trials, "done")
    demos = load_demos(demos_root)
    timings["expert_cohort_s"] = time.perf_counter() - t0

    # 2. training
    t0 = time.perf_counter()
    cfg = train_preset(p.train_preset).replace(**{"schedule.seed": seed, **p.train_overrides})
    tick = stage("training episodes", cfg.schedule.episodes)
    env = CervicalPassageEnv(params)

    def on_episode(r: dict) -> None:
        tick(r["episode"], f"return {r['rollout/return']:.0f}, success(20) "
                           f"{100 * r['rollout/success_rate_20']:.0f} %")

    result = Trainer(cfg, out / "train", env, demos=demos.transitions(), on_episode=on_episode).run()
    timings["training_s"] = time.perf_counter() - t0
    # the quick preset's run on the default cohort is the web trainer's default agent for this anatomy: cache it for
    # the trainer too (publish_default_policy leaves any other run alone). The CLI always passes the anatomy, so
    # this must not depend on ``anatomy`` being None (it did, and `make demo` never published: found 2026-12-18).
    from .evaluation.defaults import publish_default_policy

    published = publish_default_policy(out / "train", cfg, demos_root, result, params, seed)

    # 3. evaluation (deterministic policy, episodes seeded apart from training)
    t0 = time.perf_counter()
    policy = load_policy(result.policy_path)
    tick = stage("evaluation episodes", p.eval_episodes)
    ev = evaluate_policy(policy, env, p.eval_episodes, seed=seed, progress=lambda i, o: tick(i, o.outcome))
    ev.save(out / "eval")
    timings["evaluation_s"] = time.perf_counter() - t0

    # 4. comparison, figures, report
    t0 = time.perf_counter()
    expert_trajs = demos.trajectories()
    expert_metrics = [attempt_metrics(t) for t in expert_trajs]
    results = compare_cohorts(ev.metrics, expert_metrics)
    figures = out / "figures"
    values = {who: {k: [getattr(m, k) for m in ms] for k in ("max_force_N", "integral_force_Ns", "force_fft",
                                                                "execution_time_s")}
              for who, ms in (("agent", ev.metrics), ("experts", expert_metrics))}
    figs = {"boxplots": metric_boxplots(values["agent"], values["experts"], figures / "boxplots.png",
                                        {k: v["p_value"] for k, v in results["comparison"].items()})}
    rng = np.random.default_rng(seed)
    ia = sorted(rng.choice(len(ev.outcomes), size=min(3, len(ev.outcomes)), replace=False).tolist())
    ie = sorted(rng.choice(len(expert_trajs), size=min(3, len(expert_trajs)), replace=False).tolist())
    figs["force_profiles"] = force_profiles(
        [(ev.outcomes[i].trajectory.time_s, ev.outcomes[i].trajectory.force_n) for i in ia],
        [(expert_trajs[i].time_s, expert_trajs[i].force_n) for i in ie], figures / "force_profiles.png",
        [f"episode {i}" for i in ia],
        [f"{demos[i].metadata.get('expert', 'expert')} trial {demos[i].metadata.get('trial', i)}" for i in ie])
    figs["reward_curve"] = reward_curve(read_metrics(out / "train"), figures / "reward_curve.png",
                                        title=f"SAC ({cfg.preset} preset): episode reward during training")
    timings["report_s"] = time.perf_counter() - t0
    timings["total_s"] = time.perf_counter() - t_all
    results.update({
        "preset": preset, "train_preset": cfg.preset, "seed": seed, "hysteroguide_version": __version__,
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "anatomy": dataclasses.asdict(params), "demos": str(demos_root), "training": {
            "episodes": result.episodes, "env_steps": result.env_steps, "updates": result.updates,
            "success_rate_last_20": result.success_rate_last},
        "timings": timings, "default_agent": str(published) if published is not None else None,
    })
    write_json(out / "results.json", results)
    info = {"preset": f"{preset} (agent: {cfg.preset} preset, {result.episodes} training episodes)",
            "seed": seed, "expert cohort": f"{len(demos)} trials, {demos_root}",
            "training": f"{result.env_steps} env steps, {result.updates} updates, {timings['training_s'] / 60:.1f} min",
            "evaluation": f"{p.eval_episodes} deterministic episodes, {timings['evaluation_s'] / 60:.1f} min",
            "total wall time": f"{timings['total_s'] / 60:.1f} min", "hysteroguide": __version__,
            "date": results["date"]}
    write_report(out / "report.html", results, figs, info)
    return results
