"""The training loop: demonstrations first, then episodes with updates on a schedule, checkpoints, resume.

A run folder holds::

    config.toml        the resolved TrainConfig
    metrics.jsonl      one JSON row per episode (namespaces rollout/, train/, eval/, time/) and one for pretraining
    tensorboard/       the same scalars as TensorBoard events (x axis: episode)
    checkpoint.pt      the latest checkpoint (networks, optimiser, replay buffer, every RNG state, counters)
    policy.pt          the actor to use (see :mod:`.policy`): with periodic evaluation (``eval_every``), the one
                       that scored best on it -- success rate, then mean return; the latest of equals --
                       otherwise the final one; with the critic of the same moment and the agent states it had
                       been trained on (the instructor's critic opinion reads them)
    last_policy.pt     the final actor and critic (written when evaluation selected an earlier one)

Every file is written atomically. A checkpoint is written every ``checkpoint_every`` episodes and at the end; a
run killed at any moment resumes from the last one (losing at most one checkpoint interval), and because every
episode is reset with a seed derived from (seed, episode) and all other randomness lives in saved generators,
training N episodes, stopping and resuming to M gives exactly the parameters of training M in one go.
"""

from __future__ import annotations

import copy
import json
import math
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch

from .._io import read_jsonl, write_text, write_with
from ..datasets import ImageDemos, Transitions
from ..envs.rollout import run_episode
from ..envs.settings import env_settings
from .buffers import Batch, ImageTransitionBuffer, NStepWriter, TransitionBuffer, recorded_n_step
from .config import TrainConfig, config_from_dict, config_to_dict, config_to_toml
from .pixels import image_agent
from .policy import critic_state, critic_weights, read_versioned, save_policy
from .sac import SAC

CHECKPOINT_FORMAT = "hysteroguide-checkpoint"
CHECKPOINT_VERSION = 1
CONFIG_FILE, METRICS_FILE, CHECKPOINT_FILE, POLICY_FILE, LAST_POLICY_FILE, TB_DIR = (
    "config.toml", "metrics.jsonl", "checkpoint.pt", "policy.pt", "last_policy.pt", "tensorboard")
SUCCESS_WINDOW = 20  # episodes in the rolling success rate
EVAL_SEED_BASE = 2**30  # evaluation episodes use seeds apart from any training episode's


class TrainingError(ValueError):
    """A run folder, checkpoint or demo dataset that cannot be used; the message names the file."""


def episode_seed(seed: int, episode: int) -> int:
    """Reset seed of training episode ``episode`` of a run seeded ``seed``."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0])


@dataclass(frozen=True)
class TrainResult:
    run_dir: Path
    episodes: int
    env_steps: int
    updates: int
    elapsed_s: float
    success_rate_last: float
    policy_path: Path
    stopped_early: bool = False


class BatchSchedule:
    """Where each update's batch comes from.

    ``demo_fraction`` > 0: every batch mixed, that fraction from the demos. Otherwise, when ``replay_per_expert``
    = k > 0 and demos exist, the cycle of k replay batches then 1 expert batch (the paper: 4 : 1); else replay.
    """

    def __init__(self, demo_fraction: float, replay_per_expert: int, has_demos: bool) -> None:
        self.demo_fraction = demo_fraction if has_demos else 0.0
        self.k = replay_per_expert if has_demos else 0
        self.position = 0

    def next_source(self) -> str:
        if self.demo_fraction > 0:
            return "mixed"
        if self.k == 0:
            return "replay"
        source = "expert" if self.position == self.k else "replay"
        self.position = (self.position + 1) % (self.k + 1)
        return source


class Trainer:
    """Runs (or resumes) one training run in ``run_dir``; see the module doc for what it writes."""

    def __init__(self, config: TrainConfig, run_dir: str | Path, env: gym.Env, *,
                 demos: Transitions | ImageDemos | None = None,
                 eval_env: gym.Env | None = None, resume: bool = False,
                 on_episode: Callable[[dict[str, Any]], None] | None = None,
                 on_pretrain: Callable[[int, int], None] | None = None, tensorboard: bool = True,
                 should_stop: Callable[[], bool] | None = None) -> None:
        self.run_dir = Path(run_dir)
        self.env = env
        self.eval_env = eval_env or env  # evaluating between episodes on the training env changes nothing: every
        # training episode starts with a seeded reset
        self.on_episode, self.on_pretrain = on_episode, on_pretrain
        # asked between episodes (e.g. a sweep's wall-clock budget): True checkpoints and ends the run there, as
        # if its episodes were done (a budget in seconds makes the number of episodes machine-dependent)
        self.should_stop = should_stop
        checkpoint = self._open_run_dir(resume)
        if checkpoint is not None:
            stored = config_from_dict(checkpoint["config"])
            if stored.replace(**{"schedule.episodes": config.schedule.episodes}) != config:
                raise TrainingError(f"{self.run_dir / CHECKPOINT_FILE}: the run was started with another "
                                    f"configuration (see {self.run_dir / CONFIG_FILE}); only the number of "
                                    f"episodes may change on resume")
        self.config = config
        c, s = config.sac, config.schedule
        if s.uses_demos and (demos is None or len(demos.rewards) == 0):
            raise TrainingError("this schedule learns from demonstrations: pass a demo dataset (--demos DIR)")
        self.demos: TransitionBuffer | ImageTransitionBuffer | None
        self.replay: TransitionBuffer | ImageTransitionBuffer
        if c.observation == "user":  # image, pose, force: the CNN encoder and uint8 image buffers
            self.agent, self.demos, self.replay = image_agent(env, config, demos, TrainingError)
        else:
            obs_dim = int(np.prod(env.observation_space.shape))
            act_dim = int(np.prod(env.action_space.shape))
            if demos is not None and (demos.observations.shape[1:] != (obs_dim,)
                                      or demos.actions.shape[1:] != (act_dim,)):
                raise TrainingError(f"the demo dataset's observations {demos.observations.shape[1:]} / actions "
                                    f"{demos.actions.shape[1:]} do not fit the environment ({obs_dim},) / "
                                    f"({act_dim},)")
            self.agent = SAC(obs_dim, act_dim, c, seed=s.seed)
            self.demos = (TransitionBuffer.from_arrays(*_demo_arrays(demos, c.n_step, c.gamma))
                          if demos is not None and s.uses_demos else None)
            self.replay = TransitionBuffer(s.buffer_size, obs_dim, act_dim)
        self.n_step = NStepWriter(c.n_step, c.gamma)  # empty between episodes, so checkpoints need not hold it
        self.sampler = torch.Generator().manual_seed(s.seed + 2)
        self.schedule = BatchSchedule(s.demo_fraction, s.replay_per_expert, self.demos is not None)
        self.episode = 0
        self.env_steps = 0
        self.counts = {"replay": 0, "expert": 0, "mixed": 0}
        self.pretrained = False
        self.elapsed_s = 0.0
        self.recent: deque[float] = deque(maxlen=SUCCESS_WINDOW)
        self.best: dict[str, Any] | None = None  # {"score": [success, return], "episode", "policy", "critic",
        # "env_steps"} (the last two absent in checkpoints from before issue 10)
        self.eval_history: list[float] = []  # success rate of each periodic evaluation
        self.stopped_early = False
        if checkpoint is not None:
            self._restore(checkpoint)
        write_text(self.run_dir / CONFIG_FILE, config_to_toml(config))
        self.writer = None
        if tensorboard:
            from torch.utils.tensorboard import SummaryWriter

            self.writer = SummaryWriter(str(self.run_dir / TB_DIR),
                                        purge_step=self.episode + 1 if checkpoint is not None else None)

    # --- the loop -----------------------------------------------------------------------------------------
    def run(self) -> TrainResult:
        s = self.config.schedule
        t_start = time.perf_counter() - self.elapsed_s
        try:
            if not self.pretrained:
                self._pretrain()
                self.pretrained = True
                self.elapsed_s = time.perf_counter() - t_start
                self._checkpoint()
            while self.episode < s.episodes and not self.stopped_early:
                if self.should_stop is not None and self.should_stop():
                    self._checkpoint()
                    break
                row = self._episode()
                self.elapsed_s = time.perf_counter() - t_start
                row["time/elapsed_s"] = self.elapsed_s
                if s.eval_every and self.episode % s.eval_every == 0:
                    te = time.perf_counter()
                    row.update(self.evaluate(s.eval_episodes))
                    row["time/eval_s"] = time.perf_counter() - te
                    self._keep_if_best(row)
                    self.eval_history.append(row["eval/success_rate"])
                    k = s.stop_after_perfect_evals
                    if k and len(self.eval_history) >= k and min(self.eval_history[-k:]) >= 1.0:
                        self.stopped_early = True
                        row["train/stopped_early"] = 1
                if self.on_episode is not None:
                    self.on_episode(row)
                self._log(row)
                if self.episode % s.checkpoint_every == 0 or self.episode == s.episodes or self.stopped_early:
                    self._checkpoint()
            policy_path = self.save_policy(self.run_dir / POLICY_FILE)
            if self.best is not None and self.best["episode"] != self.episode:
                self.save_policy(self.run_dir / LAST_POLICY_FILE)
                self.save_policy(policy_path, self.best["policy"], self.best["episode"], self.best.get("critic"),
                                 self.best.get("env_steps"), self.best.get("encoder"))
        finally:
            if self.writer is not None:
                self.writer.close()
        rate = float(np.mean(self.recent)) if self.recent else 0.0
        return TrainResult(self.run_dir, self.episode, self.env_steps, self.agent.n_updates, self.elapsed_s, rate,
                           policy_path, self.stopped_early)

    def _pretrain(self) -> None:
        n = self.config.schedule.pretrain_updates
        if n == 0 or self.demos is None:
            return
        t0 = time.perf_counter()
        sums: dict[str, float] = {}
        for i in range(n):
            losses = self.agent.update(self.demos.sample(self.config.sac.batch_size, self.sampler).as_demo())
            for k, v in losses.items():
                sums[k] = sums.get(k, 0.0) + float(v)
            if self.on_pretrain is not None and ((i + 1) % 100 == 0 or i + 1 == n):
                self.on_pretrain(i + 1, n)
        dt = time.perf_counter() - t0
        row = {"episode": 0, "phase": "pretrain", "train/updates": n,
               **{f"train/{k}": v / n for k, v in sums.items()}, "time/pretrain_s": dt,
               "time/updates_per_s": n / max(dt, 1e-9)}
        self._log(row)

    def _episode(self) -> dict[str, Any]:
        s, sac = self.config.schedule, self.config.sac
        env, agent = self.env, self.agent
        t0 = time.perf_counter()
        obs, info = env.reset(seed=episode_seed(s.seed, self.episode))
        total, n, updates = 0.0, 0, 0
        sums: dict[str, torch.Tensor] = {}
        update_time = 0.0
        progress = (info.get("checkpoint_index", 0), info.get("time_s", 0.0))  # the last new checkpoint, and when
        stalled = False
        while True:
            action = agent.act(obs)
            next_obs, reward, terminated, truncated, info = env.step(action)
            if s.stall_limit_s > 0 and not (terminated or truncated):
                if info["checkpoint_index"] > progress[0]:
                    progress = (info["checkpoint_index"], info["time_s"])
                stalled = info["time_s"] - progress[1] >= s.stall_limit_s - 1e-9
            for row in self.n_step.push(obs, action, reward - s.stall_penalty if stalled else reward, next_obs,
                                        terminated or stalled, terminated or truncated or stalled):
                self.replay.add(*row)
            obs = next_obs
            total += float(reward)
            n += 1
            self.env_steps += 1
            if len(self.replay) >= s.learning_starts and self.env_steps % s.update_every == 0:
                tu = time.perf_counter()
                for _ in range(s.updates_per_round):
                    losses = agent.update(self._batch(sac.batch_size))
                    for k, v in losses.items():
                        sums[k] = sums[k] + v if k in sums else v
                    updates += 1
                update_time += time.perf_counter() - tu
            if terminated or truncated or stalled:
                break
        self.episode += 1
        u = env.unwrapped
        traj = u.trajectory if u.trajectory is not None else u.current_trajectory()
        outcome = "stalled" if stalled else info.get("outcome")
        success = outcome == "success"
        self.recent.append(float(success))
        dt = time.perf_counter() - t0
        force = traj.force_magnitude_n
        row: dict[str, Any] = {
            "episode": self.episode, "env_steps": self.env_steps,
            "rollout/return": total, "rollout/length": n, "rollout/outcome": outcome,
            "rollout/success": float(success), "rollout/success_rate_20": float(np.mean(self.recent)),
            "rollout/max_force_N": float(force.max()) if len(force) else 0.0,
            "rollout/time_s": float(info.get("time_s", 0.0)), "rollout/checkpoints": int(info["checkpoint_index"]),
            "train/updates": self.agent.n_updates, "train/replay_updates": self.counts["replay"],
            "train/expert_updates": self.counts["expert"], "train/mixed_updates": self.counts["mixed"],
            "train/alpha": agent.alpha,
            **{f"train/{k}": float(v) / updates for k, v in sums.items()},
            "time/episode_s": dt, "time/env_steps_per_s": n / max(dt - update_time, 1e-9),
        }
        if updates:
            row["time/updates_per_s"] = updates / max(update_time, 1e-9)
        if getattr(u, "anatomy_choice", None) is not None:  # training over a bank split: which of its anatomies
            row["rollout/anatomy"] = int(u.anatomy_choice)
        return row

    def _batch(self, n: int) -> Batch:
        source = self.schedule.next_source()
        self.counts[source] += 1
        if source == "expert":
            return self.demos.sample(n, self.sampler).as_demo()
        if source == "mixed":
            nd = int(round(n * self.schedule.demo_fraction))
            return Batch.cat(self.demos.sample(nd, self.sampler).as_demo(),
                             self.replay.sample(n - nd, self.sampler).as_demo(False))
        return self.replay.sample(n, self.sampler).as_demo(False)

    def evaluate(self, episodes: int) -> dict[str, float]:
        """Deterministic episodes on the evaluation env (seeds apart from training); eval/ metrics."""
        outs = [run_episode(self.eval_env, lambda o: self.agent.act(o, deterministic=True), EVAL_SEED_BASE + i)
                for i in range(episodes)]
        return {"eval/success_rate": float(np.mean([o.success for o in outs])),
                "eval/return_mean": float(np.mean([o.total_reward for o in outs])),
                "eval/max_force_N": float(np.median([o.max_force_n for o in outs])),
                "eval/time_s": float(np.median([o.trajectory.time_s[-1] for o in outs]))}

    def _keep_if_best(self, row: dict[str, Any]) -> None:
        score = [row["eval/success_rate"], row["eval/return_mean"]]
        if self.best is None or score >= self.best["score"]:
            self.best = {"score": score, "episode": self.episode,
                         "policy": {k: v.detach().clone() for k, v in self.agent.policy.state_dict().items()},
                         "critic": critic_weights(self.agent), "env_steps": self.env_steps}
            if self.agent.encoder is not None:  # the actor acts through the encoder of the same moment
                self.best["encoder"] = {k: v.detach().clone() for k, v in self.agent.encoder.state_dict().items()}
        row["eval/best_episode"] = self.best["episode"]

    def save_policy(self, path: str | Path, weights: dict[str, torch.Tensor] | None = None,
                    episode: int | None = None, critic: dict[str, Any] | None = None,
                    env_steps: int | None = None, encoder_weights: dict[str, torch.Tensor] | None = None) -> Path:
        """The current actor and critic (or ``weights`` and ``critic`` from ``episode``, when the agent had taken
        ``env_steps``) as a policy file. The critic's agent states are the replay buffer's observations up to that
        moment (exactly those while the buffer has not wrapped; otherwise the buffer as it is). A selected actor
        from a checkpoint older than issue 10 has no stored critic: it is saved without one. An image agent's
        actor is saved with its encoder (``encoder_weights`` with ``weights``) and without a critic."""
        c = self.config.sac
        net, encoder = self.agent.policy, self.agent.encoder
        entry = None
        if encoder is not None:  # no critic entry: the instructor's critic reads the paper state
            if encoder_weights is not None:
                encoder = copy.deepcopy(encoder)
                encoder.load_state_dict(encoder_weights)
        elif weights is None:
            entry = critic_state(self.agent, self.replay.obs[:len(self.replay)])
        elif critic is not None:
            n = len(self.replay)
            if env_steps is not None and self.env_steps <= self.replay.capacity:
                n = min(n, int(env_steps))
            entry = critic_state(self.agent, self.replay.obs[:n], weights=critic)
        if weights is not None:
            net = copy.deepcopy(net)
            net.load_state_dict(weights)
        return save_policy(path, net, obs_dim=self.agent.obs_dim, act_dim=self.agent.act_dim,
                           hidden_sizes=c.hidden_sizes, log_std_bounds=(c.log_std_min, c.log_std_max),
                           env_settings=env_settings(self.env),
                           info={"preset": self.config.preset, "episode": self.episode if episode is None else
                                 episode, "episodes_trained": self.episode, "seed": self.config.schedule.seed,
                                 "env_steps": self.env_steps, "updates": self.agent.n_updates,
                                 "selected_by_evaluation": weights is not None}, critic=entry, encoder=encoder)

    # --- files --------------------------------------------------------------------------------------------
    def _open_run_dir(self, resume: bool) -> dict[str, Any] | None:
        d = self.run_dir
        if d.exists() and not d.is_dir():
            raise TrainingError(f"{d}: exists and is not a folder")
        ckpt = d / CHECKPOINT_FILE
        if resume:
            if not ckpt.is_file():
                raise TrainingError(f"{ckpt}: no checkpoint to resume from")
            return load_checkpoint(ckpt)
        if d.exists() and any(d.iterdir()):
            raise TrainingError(f"{d}: the folder is not empty (pass --resume to continue the run in it, or "
                                f"choose a new --out)")
        d.mkdir(parents=True, exist_ok=True)
        return None

    def _checkpoint(self) -> None:
        state = {"format": CHECKPOINT_FORMAT, "version": CHECKPOINT_VERSION, "config": config_to_dict(self.config),
                 "episode": self.episode, "env_steps": self.env_steps, "counts": dict(self.counts),
                 "schedule_position": self.schedule.position, "pretrained": self.pretrained,
                 "elapsed_s": self.elapsed_s, "recent": list(self.recent), "agent": self.agent.state_dict(),
                 "replay": self.replay.state_dict(), "sampler": self.sampler.get_state(), "best": self.best,
                 "eval_history": list(self.eval_history), "stopped_early": self.stopped_early}
        write_with(self.run_dir / CHECKPOINT_FILE, lambda p: torch.save(state, p))

    def _restore(self, ck: dict[str, Any]) -> None:
        path = self.run_dir / CHECKPOINT_FILE
        try:
            self.agent.load_state_dict(ck["agent"])
            self.replay.load_state_dict(ck["replay"])
            self.sampler.set_state(ck["sampler"])
            self.episode, self.env_steps = int(ck["episode"]), int(ck["env_steps"])
            self.counts = {k: int(v) for k, v in ck["counts"].items()}
            self.schedule.position = int(ck["schedule_position"])
            self.pretrained = bool(ck["pretrained"])
            self.elapsed_s = float(ck["elapsed_s"])
            self.recent.extend(float(x) for x in ck["recent"])
            self.best = ck.get("best")
            self.eval_history = [float(x) for x in ck.get("eval_history", [])]
            self.stopped_early = bool(ck.get("stopped_early", False))
        except (KeyError, RuntimeError, ValueError, TypeError) as exc:
            raise TrainingError(f"{path}: damaged checkpoint ({type(exc).__name__}: "
                                f"{str(exc).splitlines()[0] if str(exc) else ''})") from None
        # drop what was logged after the checkpoint (a killed run); TensorBoard purges the same steps
        metrics = self.run_dir / METRICS_FILE
        if metrics.is_file():
            kept = [line for line in metrics.read_text().splitlines()
                    if line.strip() and _row_episode(line) <= self.episode]
            write_text(metrics, "".join(f"{line}\n" for line in kept))

    def _log(self, row: dict[str, Any]) -> None:
        with open(self.run_dir / METRICS_FILE, "a") as fh:
            fh.write(json.dumps(row) + "\n")
            fh.flush()
        if self.writer is not None:
            for k, v in row.items():
                if "/" in k and isinstance(v, int | float) and not isinstance(v, bool):
                    self.writer.add_scalar(k, v, row["episode"])
            self.writer.flush()


def _demo_arrays(demos: Transitions, n: int, gamma: float) -> tuple[np.ndarray, ...]:
    """The demo transitions as the buffer stores them: one-step, or n-step within each recorded episode."""
    return recorded_n_step((demos.observations, demos.actions, demos.rewards, demos.next_observations,
                            demos.terminations), demos, n, gamma)


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    ck = read_versioned(path, CHECKPOINT_FORMAT, CHECKPOINT_VERSION, "checkpoint", TrainingError)
    try:
        config_from_dict(ck["config"])
    except Exception as exc:
        raise TrainingError(f"{path}: the stored configuration is not valid ({exc})") from None
    return ck


def read_metrics(run_dir: str | Path) -> list[dict[str, Any]]:
    """The rows of a run's ``metrics.jsonl`` (a torn last line, from a killed run, is skipped)."""
    return read_jsonl(Path(run_dir) / METRICS_FILE)


def _row_episode(line: str) -> float:
    try:
        return float(json.loads(line).get("episode", 0))
    except (json.JSONDecodeError, AttributeError):
        return math.inf  # a torn line: dropped
