"""``hysteroguide train``: a SAC agent on the cervical passage, pretrained on expert demos."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..anatomy import AnatomyParams
from ._common import (
    AnatomyOpt,
    OutOpt,
    SetOpt,
    build,
    console,
    fail,
    load_params,
    progress_bar,
    read_bank_split,
    training_bar,
)


def train(
    out: OutOpt,
    preset: Annotated[str, typer.Option(help="Learning process: paper (the seed paper's), fast (modern) or "
                                                     "fast-user (fast on the endoscope image, pose, force).")] = "fast",
    episodes: Annotated[int | None, typer.Option(help="Training episodes (default: the preset's).")] = None,
    seed: Annotated[int, typer.Option(help="Run seed (weights, exploration, episode starts).")] = 0,
    demos: Annotated[Path | None, typer.Option(help="Demo dataset folder ('demos generate --out'), or with "
                                                    "--anatomies a bank cohort ('demos generate --split'); default: "
                                                    "the synthetic cohort, generated once and cached.")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the run in --out from its checkpoint.")] = False,
    config: Annotated[Path | None, typer.Option(help="TOML file with \\[sac] and \\[schedule] tables.")] = None,
    option: Annotated[list[str] | None, typer.Option("--option", help="Override one setting, e.g. --option "
                                                    "schedule.eval_every=10 (repeatable).")] = None,
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    anatomies: Annotated[str | None, typer.Option(help="Train over a split of the anatomy bank (train, validation "
                                                       "or test; built with 'hysteroguide anatomy bank'): each "
                                                       "episode on one of its anatomies, drawn at reset. --set "
                                                       "names the bank's mesh fields, as when it was built.")]
    = None,
    eval_anatomies: Annotated[str | None, typer.Option(help="Evaluate (and keep the best policy) over this split of "
                                                            "the anatomy bank instead of the training env, e.g. "
                                                            "--anatomies train --eval-anatomies validation.")]
    = None,
    bank_size: Annotated[int | None, typer.Option(hidden=True, help="The split's size when built with --size.")]
    = None,
) -> None:
    """Train a SAC agent on the cervical passage (pretraining on expert demos, then its own episodes)."""
    import torch

    from ..agents import ConfigError, Trainer, TrainingError, config_from_toml, load_checkpoint
    from ..agents import preset as get_preset
    from ..agents.config import config_from_dict

    torch.set_num_threads(1)
    try:
        if resume:
            from ..agents.trainer import CHECKPOINT_FILE

            try:
                cfg = config_from_dict(load_checkpoint(out / CHECKPOINT_FILE)["config"])
            except TrainingError as exc:
                fail(str(exc))
            if episodes is not None:
                cfg = cfg.replace(**{"schedule.episodes": episodes})
        else:
            cfg = config_from_toml(config) if config is not None else get_preset(preset)
            changes = {"schedule.seed": seed, **({"schedule.episodes": episodes} if episodes is not None else {})}
            for item in option or []:
                key, sep, raw = item.partition("=")
                if not sep:
                    raise ConfigError(f"--option {item!r} must look like section.field=value")
                changes[key.strip()] = _parse_value(raw)
            cfg = cfg.replace(**changes)
    except ConfigError as exc:
        fail(str(exc))
    randomization = None
    if anatomies is not None:
        if anatomy is not None:
            fail("--anatomies and --anatomy: give one (a bank split, or one anatomy)")
        randomization = _bank_randomization("--anatomies", anatomies, set_, bank_size)
        params = randomization.choices[0]
    else:
        params = load_params(anatomy, set_)
    eval_randomization = (None if eval_anatomies is None
                          else _bank_randomization("--eval-anatomies", eval_anatomies, set_, bank_size))
    if eval_randomization is not None and not cfg.schedule.eval_every:
        fail("--eval-anatomies: the schedule evaluates never (schedule.eval_every = 0); set --option "
             "schedule.eval_every=N")
    if not resume and out.exists() and (not out.is_dir() or any(out.iterdir())):
        fail(f"--out {out}: already holds files; pass --resume to continue that run or choose a new folder")
    # over a bank, the demonstrations are the default anatomy's cohort, or --demos: one dataset or a bank cohort
    # ('demos generate --split': every anatomy's trials); the observation is relative to each canal, so either applies
    demo_params = AnatomyParams() if anatomies is not None else params
    user = cfg.sac.observation == "user"
    transitions, demos_root = (_demos_for(demos, demo_params, cfg.sac.image_px if user else None)
                               if cfg.schedule.uses_demos else (None, None))
    build(params)
    from ..envs.cervical_passage import CervicalPassageEnv
    from ..envs.config import EnvConfig

    def make_env(r):
        if user:  # the endoscope image, pose and force (issue 15); randomised starts from the env's reset noise
            return CervicalPassageEnv(params, config=EnvConfig(camera_observation_px=cfg.sac.image_px),
                                      randomization=r, observation_mode="user")
        return CervicalPassageEnv(params, randomization=r)

    env = make_env(randomization)
    eval_env = None
    if eval_randomization is not None:
        eval_env = make_env(eval_randomization)
        console.print(f"evaluating every {cfg.schedule.eval_every} episodes on {cfg.schedule.eval_episodes} starts "
                      f"over {eval_randomization.source} (give the same --eval-anatomies on --resume)")
    s = cfg.schedule
    with training_bar() as bar:
        pre = bar.add_task("pretraining on demos", total=s.pretrain_updates, stats="")
        task = bar.add_task("episodes", total=s.episodes, stats="")

        def on_episode(r: dict) -> None:
            ev = f"  eval {100 * r['eval/success_rate']:.0f} %" if "eval/success_rate" in r else ""
            bar.update(task, completed=r["episode"], stats=(
                f"return {r['rollout/return']:7.1f}  success(20) {100 * r['rollout/success_rate_20']:3.0f} %  "
                f"Fmax {r['rollout/max_force_N']:.2f} N  {r['rollout/outcome']}{ev}"))

        try:
            trainer = Trainer(cfg, out, env, demos=transitions, eval_env=eval_env, resume=resume,
                              on_episode=on_episode, on_pretrain=lambda i, n: bar.update(pre, completed=i))
        except TrainingError as exc:
            bar.stop()
            fail(str(exc))
        bar.update(task, completed=trainer.episode)
        if trainer.pretrained:
            bar.update(pre, completed=s.pretrain_updates)
        result = trainer.run()
    from ..agents import read_metrics
    from ..report.figures import reward_curve

    reward_curve(read_metrics(out), out / "reward_curve.png", title=f"SAC ({cfg.preset} preset): episode reward")
    if result.stopped_early:
        console.print(f"stopped after {result.episodes} episodes: {s.stop_after_perfect_evals} evaluations in a row "
                      f"succeeded on every start")
    console.print(f"{result.episodes} episodes, {result.env_steps} env steps, {result.updates} updates in "
                  f"{result.elapsed_s / 60:.1f} min; success over the last {min(20, result.episodes)} episodes "
                  f"{100 * result.success_rate_last:.0f} %")
    if demos_root is not None:
        console.print(f"demos: {demos_root}")
    console.print(f"wrote {out}/policy.pt, metrics.jsonl, reward_curve.png, tensorboard/, checkpoint.pt")


def _bank_randomization(opt: str, split: str, set_: list[str] | None, size: int | None):
    """The env's randomisation over a built split of the anatomy bank (a one-line error naming ``opt`` when it is
    not built)."""
    from ..envs.config import AnatomyRandomization

    spec, built = read_bank_split(opt, split, set_, size)
    return AnatomyRandomization.from_bank([e.params for e in built.entries], f"{spec.tag} {split}")


def _demos_for(demos: Path | None, params: AnatomyParams, image_px: int | None = None):
    """Transitions of ``--demos DIR``, or of the default cohort (generated once into the cache, with progress);
    with ``image_px`` (the user observation) the same episodes replayed through the camera (made once, cached)."""
    from ..datasets import DatasetError, cached_demo_images, load_demos

    if demos is None:
        from ..experts.generate import default_demos, default_demos_root

        root = default_demos_root(params)
        if not root.exists():
            console.print(f"No --demos given: generating the default expert cohort once into {root} …")
            build(params)
            with progress_bar() as bar:
                task = bar.add_task("expert trials", total=25)
                root = default_demos(params, progress=lambda ep: bar.update(task, advance=1))
        demos = root
    try:
        from ..experts.bank_cohort import bank_cohort_transitions, is_bank_cohort

        if is_bank_cohort(demos):  # a 'demos generate --split' folder: every anatomy's trials as one set
            if image_px is None:
                return bank_cohort_transitions(demos), demos
            from ..experts.bank_cohort import bank_cohort_images

            with progress_bar() as bar:  # each anatomy's trials replayed through the camera on it (cached)
                task = bar.add_task("demos through the camera (anatomies)", total=None)
                return bank_cohort_images(demos, image_px=image_px, progress=lambda i, n: bar.update(
                    task, completed=i, total=n)), demos
        loaded = load_demos(demos)
        if image_px is None:
            return loaded.transitions(), demos
        with progress_bar() as bar:
            task = bar.add_task("demos through the camera", total=len(loaded))
            return cached_demo_images(loaded, image_px=image_px,
                                      progress=lambda i, n: bar.update(task, completed=i)), demos
    except DatasetError as exc:
        fail(str(exc))


def _parse_value(raw: str):
    import tomllib

    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        return raw.strip()
