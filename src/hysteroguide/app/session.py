"""A trainee's session on one websocket: trials in real time on a pooled env, in their own thread.

The physics never runs in the event loop: a :class:`RealTimeLoop` thread steps the :class:`~.trial.Trial` at the
env's control rate (30 Hz, 150 physics steps per simulated second) against the wall clock, and hands each frame
to the event loop through a thread-safe callback, which keeps only the newest (the send window is the server's
side of the worker's flow control). A loop that falls behind does not try to catch up (the trial runs slower
than real time and the header's ``rt`` says so). Anything that goes wrong inside a trial ends that trial with a
message, never the server. With a haptic device (:mod:`.device`, ``Resources.device``) the trial that holds it
follows the device's hand while it is fresh and publishes the physics' state for its force loop.
"""

from __future__ import annotations

import re
import secrets
import threading
import time
from collections import deque
from collections.abc import Callable
from contextlib import nullcontext
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._io import write_json
from ..anatomy import Anatomy, AnatomyParams
from ..datasets import DemoDataset
from ..envs.cervical_passage import CervicalPassageEnv
from ..envs.config import EnvConfig
from ..instructor import ExpertCohort, FadingSchedule, Instructor, InstructorConfig, assess
from .config import TrainerConfig
from .protocol import ControlMsg, InputMsg, StartMsg, encode_frame, json_message
from .trial import Trial, TrialResult

TRAINEE_LIMIT_S = 120.0  # a trainee's time limit: the synthetic experts' (experts.trials.EXPERT_TRIAL_LIMIT_S;
# paper: experts 18.98 ± 19.31 s) [E]
TRAINEE_DATASET_ID = "hysteroguide/cervical-passage/trainee-v0"
_NAME_RE = re.compile(r"[^A-Za-z0-9_-]+")
_REPORT_LOCK = threading.Lock()  # matplotlib's figure code is not thread-safe


def trainee_folder_name(name: str, max_len: int = 40) -> str:
    """A file-system-safe folder name for a trainee: letters, digits, ``_`` and ``-`` only, never empty, never
    a dot-path (``../x`` becomes ``x``)."""
    cleaned = _NAME_RE.sub("_", name.strip()).strip("_-")[:max_len]
    return cleaned or "trainee"


class EnvPool:
    """At most ``size`` envs on the trainer's anatomy, made on first use and reused by later trials."""

    def __init__(self, params: AnatomyParams, config: EnvConfig, size: int) -> None:
        self.params, self.config, self.size = params, config, size
        self._free: list[CervicalPassageEnv] = []
        self._made = 0
        self._lock = threading.Lock()

    def acquire(self, timeout_s: float = 0.0) -> CervicalPassageEnv | None:
        """A free env (made if fewer than ``size`` exist), waiting up to ``timeout_s``; ``None`` if all are busy."""
        deadline = time.monotonic() + timeout_s
        while True:
            with self._lock:
                if self._free:
                    return self._free.pop()
                if self._made < self.size:
                    self._made += 1
                    break
            if time.monotonic() >= deadline:
                return None
            time.sleep(0.05)
        try:
            return CervicalPassageEnv(self.params, config=self.config)
        except BaseException:
            with self._lock:
                self._made -= 1
            raise

    def release(self, env: CervicalPassageEnv) -> None:
        with self._lock:
            self._free.append(env)


@dataclass
class Resources:
    """What every session shares (read-only): the anatomy, the agent, the expert cohort and the env pool."""

    anatomy: Anatomy
    policy: Callable[[np.ndarray], np.ndarray]
    cohort: ExpertCohort
    config: TrainerConfig
    env_config: EnvConfig = field(default_factory=lambda: EnvConfig(max_episode_time_s=TRAINEE_LIMIT_S))
    instructor_config: InstructorConfig = field(default_factory=InstructorConfig)
    schedule: FadingSchedule = field(default_factory=FadingSchedule)
    pool: EnvPool | None = None
    critic: Any = None  # instructor.critic.CriticOpinion, or None (then the research view has no critic)
    device: Any = None  # app.device.TrainerDevice (started), or None: no haptic device, keyboard / gamepad only

    def __post_init__(self) -> None:
        if self.pool is None:
            self.pool = EnvPool(self.anatomy.params, self.env_config, self.config.max_active_trials)


@dataclass
class SessionStats:
    latency_ms: deque = field(default_factory=lambda: deque(maxlen=2000))  # input message: page event -> here
    step_ms: deque = field(default_factory=lambda: deque(maxlen=2000))  # env step + guidance, per frame
    frame_ms: deque = field(default_factory=lambda: deque(maxlen=2000))  # surface mapping + frame encoding
    frames_made: int = 0
    frames_sent: int = 0
    frames_dropped: int = 0
    overruns: int = 0
    messages: int = 0
    device_steps: int = 0  # control steps driven by the haptic device
    keyboard_steps: int = 0  # ... by the keyboard / gamepad
    device: dict[str, Any] | None = None  # the device's status at the newest frame (None: no device option)

    def to_dict(self) -> dict[str, Any]:
        lat = np.asarray(self.latency_ms, dtype=float)

        def pct(q: float) -> float | None:
            return float(np.percentile(lat, q)) if lat.size else None

        def dist(values: deque) -> dict[str, float | None]:
            v = np.asarray(values, dtype=float)
            return {"p50": float(np.percentile(v, 50)) if v.size else None,
                    "p95": float(np.percentile(v, 95)) if v.size else None}

        return {"input_latency_ms": {"n": int(lat.size), "p50": pct(50), "p95": pct(95), "max": pct(100)},
                "server_step_ms": dist(self.step_ms), "server_frame_ms": dist(self.frame_ms),
                "frames_made": self.frames_made, "frames_sent": self.frames_sent,
                "frames_dropped": self.frames_dropped, "overruns": self.overruns, "messages": self.messages,
                "device_steps": self.device_steps, "keyboard_steps": self.keyboard_steps, "device": self.device}


class RealTimeLoop(threading.Thread):
    """One trial from start to end in its own thread: take an env from the pool, record and begin the trial,
    then step it at its control rate against the wall clock until it ends, is stopped or fails; the env goes
    back to the pool whatever happens."""

    def __init__(self, session: TraineeSession, start: StartMsg) -> None:
        super().__init__(daemon=True, name="trial")
        self.session, self.start_msg = session, start
        self.trial: Trial | None = None
        self.stop_event = threading.Event()
        self.running = threading.Event()
        self.running.set()
        self.sim_time = 0.0
        self.wall_time = 0.0

    def run(self) -> None:
        s = self.session
        env = s.res.pool.acquire(timeout_s=2.0)
        if env is None:
            s.send_text(json_message("error", message=f"the trainer is busy: {s.res.config.max_active_trials} "
                                                      "trials are running; try again in a minute"))
            return
        device = s.res.device
        scene = device.claim(self) if device is not None else None  # None: no device, or another trial holds it
        try:
            trial = s.make_trial(env, self.start_msg, device_port=device.port if scene is not None else None)
            header, pos = trial.begin(secrets.randbits(31))
            if self.stop_event.is_set():
                return
            self.trial = trial
            s.trial_started(self, trial)
            from .device import SnapshotTap

            with SnapshotTap(env, device, scene) if scene is not None else nullcontext():
                s.publish_frame(encode_frame(self._with_device(header), pos))
                self._loop(trial, env.dt, device if scene is not None else None)
            if trial.done and not self.stop_event.is_set():
                s.trial_finished(trial)
        except Exception as exc:  # noqa: BLE001 - a trial that fails ends with a message, never the server
            s.trial_failed(self, f"the simulation stopped: {type(exc).__name__}: {exc}"[:200])
        finally:
            if device is not None:
                device.release(self)
            s.res.pool.release(env)

    def _with_device(self, header: dict[str, Any]) -> dict[str, Any]:
        """The device's status in the frame header; ``driving``: this frame's step followed the device."""
        device = self.session.res.device
        if device is not None:
            status = device.status(self)
            status["driving"] = header.get("input") == "device"
            header["device"] = self.session.stats.device = status
        return header

    def _loop(self, trial: Trial, dt: float, device: Any = None) -> None:
        """Step until the trial ends or is stopped; ``device`` (held by this trial) drives while it is fresh,
        the page's keys / gamepad otherwise."""
        s = self.session
        next_t = last = time.monotonic()
        while not self.stop_event.is_set():
            if not self.running.is_set():
                self.running.wait(0.1)
                next_t = last = time.monotonic()
                continue
            t0 = time.perf_counter()
            target = device.target() if device is not None else None
            header, pos = trial.step(s.current_axes(), target)
            if target is not None:
                s.stats.device_steps += 1
            else:
                s.stats.keyboard_steps += 1
            self._with_device(header)
            now = time.monotonic()
            self.wall_time += now - last
            last = now
            self.sim_time = header["t"]
            header["rt"] = round(self.sim_time / self.wall_time, 3) if self.wall_time > 0 else 1.0
            frame = encode_frame(header, pos)
            s.stats.step_ms.append(trial.step_cost_ms)  # env step + guidance
            s.stats.frame_ms.append(1e3 * (time.perf_counter() - t0) - trial.step_cost_ms)  # mapping + encoding
            s.publish_frame(frame)
            if trial.done:
                return
            next_t += dt
            delay = next_t - time.monotonic()
            if delay > 0:
                self.stop_event.wait(delay)
            elif delay < -0.1:  # more than 3 frames behind: do not catch up, run slower than real time
                s.stats.overruns += 1
                next_t = time.monotonic()


class TraineeSession:
    """The state of one connection: who trains, their trials so far, and the trial running now."""

    def __init__(self, resources: Resources, send_text: Callable[[str], None],
                 send_frame: Callable[[bytes], None]) -> None:
        self.res = resources
        self._send_text, self._send_frame = send_text, send_frame
        self.stats = SessionStats()
        self.trainee: str | None = None
        self.summary: list[dict[str, Any]] = []
        self.loop: RealTimeLoop | None = None
        self._axes = np.zeros(5)
        self._axes_at = 0.0
        self._lock = threading.Lock()
        self.closed = False

    # --- from the page (event loop) -------------------------------------------------------------------------
    def on_input(self, msg: InputMsg) -> None:
        now_ms = time.time() * 1e3
        if msg.t_ms > 0 and now_ms - msg.t_ms < 60_000:
            self.stats.latency_ms.append(max(0.0, now_ms - msg.t_ms))
        with self._lock:
            self._axes = np.asarray(msg.axes, dtype=float)
            self._axes_at = time.monotonic()

    def on_control(self, msg: ControlMsg) -> None:
        if self.loop is None:
            return
        if msg.type == "pause":
            self.loop.running.clear()
        elif msg.type == "resume":
            self.loop.running.set()
        else:
            self._abandon()
            self.send_text(json_message("trial_stopped"))

    def on_start(self, msg: StartMsg) -> None:
        """Start a trial (the work happens in its thread: the event loop never waits for the physics)."""
        self._abandon()
        with self._lock:
            self._axes = np.zeros(5)
        self.loop = RealTimeLoop(self, msg)
        self.loop.start()

    def close(self) -> None:
        """The page went away: stop the trial (unrecorded); its thread gives the env back."""
        self.closed = True
        self._abandon()

    # --- from the loop thread -------------------------------------------------------------------------------
    def current_axes(self) -> np.ndarray:
        with self._lock:
            if time.monotonic() - self._axes_at > self.res.config.input_timeout_s:
                return np.zeros(5)  # no word from the page: hold still (a dropped connection never drives)
            return self._axes.copy()

    def make_trial(self, env: CervicalPassageEnv, msg: StartMsg, device_port: int | None = None) -> Trial:
        folder = trainee_folder_name(msg.trainee, self.res.config.max_trainee_name)
        root = self.res.config.data_dir / folder
        number = len(list((root / "assessments").glob("trial-*"))) + 1 if root.exists() else 1
        cues = self.res.schedule.cues_for_trial(number) if msg.cues == "schedule" else msg.cues
        dataset = DemoDataset.create(root, env, dataset_id=TRAINEE_DATASET_ID, exist_ok=True, author=folder,
                                     description=f"attempts of trainee {folder} in the hysteroguide web trainer "
                                     "(a person, not the synthetic cohort)", algorithm_name="human")
        instructor = Instructor(self.res.policy, self.res.cohort, self.res.instructor_config,
                                env_config=self.res.env_config, critic=self.res.critic,
                                research_view=msg.view == "research")
        self.trainee = folder
        trial = Trial(env, instructor, number=number, cues=cues, sink=dataset, view=msg.view,
                      ghost_policy=self.res.policy,
                      metadata={"trainee": folder, "trial": number, "cues": cues, "input": msg.input,
                                "optics_deg": msg.optics_deg, "source": "web trainer",
                                "device": f"haptic, udp 127.0.0.1:{device_port}" if device_port else None})
        trial.trainee = folder
        return trial

    def trial_started(self, loop: RealTimeLoop, trial: Trial) -> None:
        self.send_text(json_message("trial_started", trial=trial.number, cues=trial.cues, trainee=self.trainee,
                                    probe=trial.cues == "none", limit_s=self.res.env_config.max_episode_time_s,
                                    view=trial.view))

    def send_text(self, text: str) -> None:
        if not self.closed:
            self._send_text(text)

    def publish_frame(self, data: bytes) -> None:
        self.stats.frames_made += 1
        self._send_frame(data)

    def trial_failed(self, loop: RealTimeLoop, message: str) -> None:
        if loop is self.loop:
            self.loop = None
        number = loop.trial.number if loop.trial is not None else None
        self.send_text(json_message("trial_end", trial=number, outcome="error", error=message, summary=self.summary))

    def trial_finished(self, trial: Trial) -> None:
        result = self._report(trial)
        if result.error is None and result.assessment is not None:
            a = result.assessment
            self.summary.append({
                "trial": trial.number, "cues": trial.cues, "probe": trial.cues == "none", "outcome": result.outcome,
                **{k: a["metrics"][k]["value"] for k in ("max_force_N", "integral_force_Ns", "execution_time_s")},
                "mean_score": float(np.mean(a["series"]["score"])) if a["series"].get("score") else None,
            })
        if self.loop is not None and self.loop.trial is trial:
            self.loop = None
        self.send_text(json_message("trial_end", trial=trial.number, outcome=result.outcome, error=result.error,
                                     assessment=_page_assessment(result.assessment), files=result.files,
                                     summary=self.summary))

    def _report(self, trial: Trial) -> TrialResult:
        traj = trial.trajectory()
        if traj is None:
            return TrialResult(None, trial.outcome, "the trial ended without a record")
        try:
            with _REPORT_LOCK:
                from ..report.assessment import write_assessment_page

                a = assess(traj, self.res.cohort).to_dict()
                root = self.res.config.data_dir / trial.trainee / "assessments"
                while (root / f"trial-{trial.number:03d}").exists():  # never overwrite an earlier report
                    trial.number += 1
                folder = root / f"trial-{trial.number:03d}"
                write_json(folder / "assessment.json", a)
                write_assessment_page(a, folder, title=f"{trial.trainee}: trial {trial.number}")
            rel = f"{trial.trainee}/trial-{trial.number:03d}"
            return TrialResult(traj, trial.outcome, assessment=a, files={"assessment_html": f"/reports/{rel}/"
                                                                                           "assessment.html"})
        except Exception as exc:  # noqa: BLE001 - a report that fails is said, the session goes on
            return TrialResult(traj, trial.outcome, f"the assessment failed: {type(exc).__name__}: {exc}"[:200])

    def _abandon(self) -> None:
        """Stop the running trial, if any, without waiting: its thread ends at its next step and the
        recorder drops the unfinished episode (nothing of it is written)."""
        loop, self.loop = self.loop, None
        if loop is not None:
            loop.stop_event.set()
            loop.running.set()


def _page_assessment(a: dict[str, Any] | None) -> dict[str, Any] | None:
    """The assessment without its long series, which the page does not draw (the HTML report has them)."""
    if a is None:
        return None
    series = a.get("series", {})
    keep = {k: v for k, v in a.items() if k != "series"}
    n = len(series.get("t", []))
    stride = max(1, n // 300)
    keep["series"] = {k: list(v)[::stride] for k, v in series.items()}
    return keep

