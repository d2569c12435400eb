"""A simulated novice who sees the instructor's cues and reacts to them: the cue-following model of
``shared/reference/instructor-evidence.md`` §4.6.

:class:`CueFollower` wraps a :class:`~hysteroguide.experts.novice.NovicePolicy` (the novice's own hand, tremor and
noise included) and is called like a policy, ``action = follower(obs, info)``, once per env step. Each step it
takes the novice's action, adds the part of any cue response under way, computes the instructor's
:class:`~hysteroguide.instructor.Guidance` for the executed action (what the screen shows at this step) and
schedules its reactions to what became visible:

Each element, with its source (the §4.6 table unless said; [S] stated, [D] derived, [E] estimate):

- **latency**: lognormal from cue onset, median 250 ms (arrow, light), 500 ms (text), σ = 0.21 — 5-95 %
  200-400 ms [S], σ = ln(400/200)/(2·1.645) [D];
- **compliance**: a cue episode is acted on with probability p = 0.5 (JLO 2018 cue usage [S]; swept in §4.6);
  **habituation**: p × 0.8 from the 6th episode of the same cue in a trial on [E];
- **gain**: g = 0.5 of the suggested correction is executed (cursor-jump correction 42-65 % [S]);
- **arrow**: a minimum-jerk submovement of 0.3-0.5 s along the cue's direction *as shown at onset* (stale by
  the latency), as long as the novice's own speed × its duration, blended a = (1−g)·a_novice + g·a_cue on the
  translation while it lasts; the novice's tremor and noise continue in a_novice; an "advance" arrow also ends
  a wait (the novice starts its next submovement) [E], the motor model of ``experts/motion.py``; afterwards the
  part of the displacement along the canal is absorbed into the novice's plan and the lateral part returns to
  the novice's own aim over about 1 s [E] (without this, corrections would pile up in the world frame);
- **misreading**: 5 % of arrows followed mirror-imaged in the image plane [E];
- **amber / red light**, "ease off": the push set-point moves a fraction g of the way down to the force felt at
  onset, never below the instructor's green floor 0.5 N ("amber: the novice lowers its push set-point by g")
  [E]; while the light the novice sees is green again (or, without a light, while no message is on screen) the
  lowered part relaxes back with a time constant of 1 s [E] (a person eases off at amber and pushes as before
  once it is green: without it every amber episode lowered the push for good, each lowered push set off more
  back-offs, and the light made the novices slower and their force integral larger, the 2026-12-17 two-novice
  run in ``docs/instructor-study/README.md``); **STOP light**, "stop — withdraw": halt and withdraw 1 mm [E]
  (each with probability p);
- "slow down": the coming submovements' speed × (1 − g/2); "pause at the internal os": a 1 s pause (the
  instructor counts ≥ 0.3 s as one); "you can advance": ends the wait [E];
- **load cost**: aim noise (tremor and drift) × 1.1 while a text message is on screen (cognitive load +10 %
  [S]);
- **input**: gamepad analogue; keyboard bang-bang per axis (±1 or 0: a key is held while the wanted
  displacement runs ahead of the executed one by half a step) [E].

The guidance is in the scope (endoscope) frame (:func:`~hysteroguide.instructor.cues.scope_frame`: right, up,
forward); the follower maps the arrow back to the world frame with the scope axis *at onset* and from there to
the env action's translation increments.

**Sham and oracle** (§4.6 arms E and F):

- ``sham``: a *yoked* negative control -- the cues a silent instructor computed during the paired no-cue trial,
  shown at times that carry no information:
  - arrows at random times (a Poisson process at the rate of the paired trial's arrow episodes), each showing one
    of that trial's arrows (its scope-frame vector; the recorded arrows in a random order, cycled if the process
    draws more);
  - the force light replaying the paired trial's light *episodes* (each maximal run of non-green zones, kept
    whole) in a random order, separated by its green gaps in a random order; green after it ends;
  - no messages.

  It replaced (2026-12-24) arrows uniform on the sphere and a light shuffled in 1 s blocks. Half of those arrows
  pointed backwards, which no instructor arrow does, so a trainee could tell them from real ones. The blocks cut
  the paired trial's light episodes into pieces, and each piece was a new onset. In the default study that sham
  showed 7-63 light episodes a trial, against 2-13 for the full instructor on the same novices
  (``docs/instructor-study/uniform-sham/``). A negative control should hold everything but the information: the same
  arrows, the same light episodes and the same time in each zone, only not when they apply.
- ``oracle``: no cue episodes: every step the agent's deterministic action on the observation one latency ago
  (one lognormal draw per trial) blended with the novice's, a = (1−g)·a_novice + g·a_agent (all five
  components). Compliance does not apply (it is the upper bound of following). With g = 1 and zero latency it is
  the agent's own passage.

All randomness comes from the generator passed in; the novice's hand has its own.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..envs.cervical_passage import axis_from_angles
from ..experts.motion import min_jerk
from ..experts.novice import NovicePolicy
from ..instructor import Guidance, Instructor
from ..instructor.cues import scope_frame

ARMS = ("none", "direction", "force", "full", "sham", "oracle")
INPUTS = ("gamepad", "keyboard")
SHAM_DESIGN = "yoked"  # the sham's design (see the module doc): part of a study's identity, so --resume refuses
# a study whose sham was another (the uniform-arrow, block-shuffled sham before 2026-12-24)
ARM_CUES = {  # what the follower may see in each arm: (arrow, light, messages)
    "none": (False, False, False), "direction": (True, False, False), "force": (False, True, False),
    "full": (True, True, True), "sham": (True, True, False), "oracle": (False, False, False),
}


@dataclass(frozen=True)
class FollowerConfig:
    """The cue-following model's parameters (§4.6); units in the names."""

    latency_median_s: float = 0.25  # arrow, light, tone: median 250 ms (simple RT 190-231 ms [S]) [E]
    text_latency_median_s: float = 0.5  # text: median 500 ms (recognition RT 420-630 ms [S]) [E]
    latency_sigma: float = 0.21  # lognormal σ: 5-95 % of 200-400 ms → ln(2)/(2·1.645) [D]
    compliance: float = 0.5  # p: a cue episode is acted on (swept 0.25-1 in §4.6) [E]
    gain: float = 0.5  # g: fraction of the suggested correction executed (0.4-0.65 [S]) [E]
    submovement_min_s: float = 0.3  # the response is a minimum-jerk submovement of 0.3-0.5 s [E]
    submovement_max_s: float = 0.5
    mirror_probability: float = 0.05  # arrows followed mirror-imaged in the image plane [E]
    habituation_after: int = 5  # compliance × habituation_factor from the 6th episode of a cue on [E]
    habituation_factor: float = 0.8
    text_noise_gain: float = 1.1  # aim noise +10 % while text is on screen (cognitive load +10 % [S]) [E]
    withdraw_mm: float = 1.0  # STOP: halt and withdraw 1 mm [E]
    halt_s: float = 0.5  # ...and stay halted this long before the novice's own plan resumes [E]
    set_point_floor_n: float = 0.5  # the lowered set-point never goes below the instructor's green floor [E]
    set_point_recovery_s: float = 1.0  # the lowered part of the set-point relaxes back with this time constant
    # while the light is green (0: it never relaxes, the model before 2026-12-21) [E]
    os_pause_s: float = 1.0  # "pause at the internal os": a 1 s pause [E]
    offset_return_s: float = 1.0  # the lateral part of a followed arrow fades back to the novice's own aim over
    # about a second (its plan is along the canal; the part along the canal is kept: the plan moves on) [E]
    input: str = "gamepad"  # "gamepad" (analogue) or "keyboard" (bang-bang), §4.6 input quantisation

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "input":
                if v not in INPUTS:
                    raise ValueError(f"FollowerConfig.input={v!r} must be one of {', '.join(INPUTS)}")
                continue
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0:
                raise ValueError(f"FollowerConfig.{f.name}={v!r} must be a finite number >= 0")
        for name in ("compliance", "gain", "mirror_probability", "habituation_factor"):
            if getattr(self, name) > 1:
                raise ValueError(f"FollowerConfig.{name}={getattr(self, name)} must be in [0, 1]")
        if self.submovement_min_s > self.submovement_max_s or self.submovement_min_s <= 0:
            raise ValueError(f"FollowerConfig submovement range [{self.submovement_min_s}, "
                             f"{self.submovement_max_s}] s must be increasing and > 0")


@dataclass(frozen=True)
class SilentRecord:
    """What a silent instructor saw during a no-cue trial: its zone each step, and the arrow episodes (onset, and
    the arrow's scope-frame vector at onset)."""

    zones: tuple[str, ...]
    arrow_onsets_s: tuple[float, ...]
    duration_s: float
    arrow_vectors: tuple[tuple[float, float, float], ...] = ()

    def __post_init__(self) -> None:
        if self.arrow_vectors and len(self.arrow_vectors) != len(self.arrow_onsets_s):
            raise ValueError(f"SilentRecord: {len(self.arrow_vectors)} arrow vectors for "
                             f"{len(self.arrow_onsets_s)} onsets")


def shuffle_light_episodes(zones: Sequence[str], rng: np.random.Generator) -> list[str]:
    """The zone sequence with its light episodes (maximal runs of non-green zones, each kept whole) in a random
    order, and its green gaps (the leading and trailing ones included, empty ones too) in another: the same time
    in each zone, the same episodes, no more onsets of light (two episodes may meet where an empty gap falls
    between them, and merge)."""
    gaps: list[list[str]] = []
    episodes: list[list[str]] = []
    run: list[str] = []
    green = True
    for z in zones:
        if (z == "green") != green:
            (gaps if green else episodes).append(run)
            run, green = [], z == "green"
        run.append(z)
    (gaps if green else episodes).append(run)
    if not green:
        gaps.append([])
    gaps = [gaps[i] for i in rng.permutation(len(gaps))]
    episodes = [episodes[i] for i in rng.permutation(len(episodes))]
    out = list(gaps[0])
    for ep, gap in zip(episodes, gaps[1:], strict=True):
        out += ep + gap
    return out


@dataclass
class _Pending:
    due_s: float
    kind: str  # "arrow", "light", a message key
    payload: dict[str, Any]


@dataclass
class _Submovement:
    t0: float
    duration_s: float
    direction_world: np.ndarray  # unit
    length_m: float


class CueFollower:
    """A novice reacting to the cues of ``instructor`` in one study arm; call :meth:`__call__` every env step.

    ``instructor`` may be ``None`` only in the ``oracle`` and ``none`` arms (then nothing is recorded).
    ``agent`` is the trained policy (obs → action): needed by ``oracle``. ``sham_source`` (the paired no-cue
    trial's :class:`SilentRecord`) is needed by ``sham``.
    """

    def __init__(self, novice: NovicePolicy, arm: str, rng: np.random.Generator, *,
                 instructor: Instructor | None = None, agent: Callable[[np.ndarray], np.ndarray] | None = None,
                 config: FollowerConfig | None = None, sham_source: SilentRecord | None = None) -> None:
        if arm not in ARMS:
            raise ValueError(f"arm={arm!r} must be one of {', '.join(ARMS)}")
        if arm == "oracle" and agent is None:
            raise ValueError("the oracle arm needs the agent's policy")
        if arm == "sham" and sham_source is None:
            raise ValueError("the sham arm needs the paired no-cue trial's SilentRecord")
        if arm not in ("none", "oracle") and instructor is None:
            raise ValueError(f"the {arm!r} arm needs an instructor")
        self.novice, self.arm, self.rng = novice, arm, rng
        self.instructor, self.agent = instructor, agent
        self.config = c = config or FollowerConfig()
        self.sees_arrow, self.sees_light, self.sees_text = ARM_CUES[arm]
        self.dt = novice.dt
        self._step_m = novice._step_m
        self._speed_m_s = novice.style.speed_mm_s * 1e-3
        if instructor is not None:
            instructor.reset(cues="all")
        self.pending: list[_Pending] = []
        self.active: _Submovement | None = None
        self.counts: dict[str, int] = {}
        self.events: list[dict[str, Any]] = []  # every cue episode: onset, kind, latency, complied
        self._zone_seen = "green"
        self.set_point_lowered_n = 0.0  # how far cues have lowered the novice's push set-point, not yet relaxed
        self._arrow_busy_until = -1.0
        self._message_since: float | None = None
        self._residual = np.zeros(5)
        self.offset_m = np.zeros(3)  # executed translation minus the novice's own (what cues moved, not absorbed)
        self.zones: list[str] = []
        self._gate_was_off = True
        self.arrow_onsets: list[float] = []
        self.arrow_vectors: list[tuple[float, float, float]] = []
        self._sham: dict[str, Any] | None = None
        if arm == "sham":
            self._sham = self._sham_plan(sham_source)
        self._oracle_latency_steps = 0
        self._obs_history: deque[np.ndarray] = deque()
        if arm == "oracle":
            lat = self.draw_latency(c.latency_median_s)
            self._oracle_latency_steps = int(round(lat / self.dt))
            self._obs_history = deque(maxlen=self._oracle_latency_steps + 1)

    # --- randomness ------------------------------------------------------------------------------------------
    def draw_latency(self, median_s: float) -> float:
        if median_s <= 0:
            return 0.0
        return float(median_s * math.exp(self.config.latency_sigma * self.rng.standard_normal()))

    def _complies(self, kind: str) -> bool:
        n = self.counts.get(kind, 0) + 1
        self.counts[kind] = n
        p = self.config.compliance * (self.config.habituation_factor if n > self.config.habituation_after else 1.0)
        return bool(self.rng.random() < p)

    def _sham_plan(self, source: SilentRecord) -> dict[str, Any]:
        if source.arrow_onsets_s and not source.arrow_vectors:
            raise ValueError("the sham arm needs the paired trial's arrow vectors (SilentRecord.arrow_vectors)")
        zones = shuffle_light_episodes(source.zones, self.rng)
        rate = len(source.arrow_onsets_s) / source.duration_s if source.duration_s > 0 else 0.0
        arrows = [tuple(source.arrow_vectors[i]) for i in self.rng.permutation(len(source.arrow_vectors))]
        return {"zones": zones, "rate_hz": rate, "next_arrow_s": self._next_poisson(0.0, rate), "arrows": arrows,
                "shown": 0}

    def sham_zone(self, step: int) -> str:
        """The sham light at control step ``step``: the paired no-cue trial's zones, its light episodes shuffled,
        then green once they are used up. (It cycled them before 2026-12-18: a sham trial longer than its no-cue
        pair then saw the amber episodes again and again, each lowering the follower's push, and both sham
        novices of the two-novice run hit the 300 s limit, docs/instructor-study/README.md; a negative control
        must not show more light than its pair held.)"""
        zs = self._sham["zones"]
        return zs[step] if 0 <= step < len(zs) else "green"

    def _next_poisson(self, t: float, rate: float) -> float:
        return t + float(self.rng.exponential(1.0 / rate)) if rate > 0 else math.inf

    # --- one step --------------------------------------------------------------------------------------------
    def __call__(self, obs: np.ndarray, info: dict) -> np.ndarray:
        c = self.config
        t = self.novice.time_s
        o = np.asarray(obs, dtype=np.float64)
        # reactions that fall due now act on the novice's plan before it acts
        for p in [p for p in self.pending if p.due_s <= t + 1e-9]:
            self.pending.remove(p)
            self._execute(p, t, o)
        a_nov = np.asarray(self.novice(obs), dtype=np.float64)
        a = a_nov.copy()
        if self.arm == "oracle":
            self._obs_history.append(np.asarray(obs, dtype=np.float32))
            stale = self._obs_history[0]
            a_agent = np.asarray(self.agent(stale), dtype=np.float64)
            a = (1.0 - c.gain) * a_nov + c.gain * a_agent
        else:
            if self.active is not None:
                s = self.active
                u0 = (t - s.t0) / s.duration_s
                u1 = (t + self.dt - s.t0) / s.duration_s
                if u0 >= 1.0:
                    self.active = None
                    self._absorb(o)
                else:
                    step = s.length_m * (min_jerk(u1) - min_jerk(u0)) * s.direction_world
                    a_cue = step / self._step_m
                    a[:3] = (1.0 - c.gain) * a_nov[:3] + c.gain * a_cue
            if self.active is None and c.offset_return_s > 0:  # the novice's habitual aim returns
                a[:3] -= self.offset_m * min(1.0, self.dt / c.offset_return_s) / self._step_m
            a = np.clip(a, -1.0, 1.0)
            self.offset_m = self.offset_m + (a[:3] - a_nov[:3]) * self._step_m
        a = self._quantise(np.clip(a, -1.0, 1.0))
        if self.instructor is not None:
            g = self.instructor.step(o, info, a)
            self._record(g)
            self._see(g, t, o)
        return a.astype(np.float32)

    def _absorb(self, obs: np.ndarray) -> None:
        """At the end of a cue submovement the novice accepts its part along the canal (its plan moves on by it);
        the lateral rest returns to the novice's habitual aim over ``offset_return_s``."""
        geo = self.novice.anatomy.geometry
        tip = np.asarray(obs[:3], dtype=float) * 1e-2
        s, _ = geo.project(tip.reshape(1, 3))
        tangent = geo.tangent(np.clip(s, 0.0, None))[0]
        ds = float(self.offset_m @ tangent)
        self.novice.absorb_shift(ds, ds * tangent)
        self.offset_m = self.offset_m - ds * tangent

    def _quantise(self, a: np.ndarray) -> np.ndarray:
        if self.config.input == "gamepad":
            return a
        want = self._residual + a
        out = np.where(want >= 0.5, 1.0, np.where(want <= -0.5, -1.0, 0.0))
        self._residual = want - out
        return out

    def _record(self, g: Guidance) -> None:
        self.zones.append(g.zone)
        if g.direction.shown and self._gate_was_off:  # an arrow episode: the bandwidth gate opened
            self.arrow_onsets.append(g.time_s)
            self.arrow_vectors.append(tuple(float(v) for v in g.direction.vector_scope))
        self._gate_was_off = not g.direction.shown

    # --- what the novice sees, and the reactions it schedules -------------------------------------------------
    def _see(self, g: Guidance, t: float, obs: np.ndarray) -> None:
        c = self.config
        axis = axis_from_angles(float(obs[4]), float(obs[5]))
        force = float(np.linalg.norm(obs[9:12]))
        # the force light
        zone = None
        if self.sees_light:
            if self._sham is not None:
                zone = self.sham_zone(len(self.zones) - 1)
            else:
                zone = g.zone
            order = {"green": 0, "amber": 1, "red": 2, "stop": 3}
            if order[zone] > order[self._zone_seen]:  # a light episode: the light stepped up
                self._schedule("light", t, c.latency_median_s, {"zone": zone, "force_n": force})
            self._zone_seen = zone
        # the arrow
        if self.sees_arrow and t >= self._arrow_busy_until and not any(p.kind == "arrow" for p in self.pending):
            vec = None
            if self._sham is not None:
                if t >= self._sham["next_arrow_s"]:
                    arrows = self._sham["arrows"]
                    vec = np.asarray(arrows[self._sham["shown"] % len(arrows)], dtype=float)
                    self._sham["shown"] += 1
                    self._sham["next_arrow_s"] = self._next_poisson(t, self._sham["rate_hz"])
            elif g.show_direction and g.direction.shown:
                vec = np.asarray(g.direction.vector_scope, dtype=float)
            if vec is not None and float(np.linalg.norm(vec)) > 1e-9:
                mirrored = bool(self.rng.random() < c.mirror_probability)
                if mirrored:
                    vec = np.array([-vec[0], -vec[1], vec[2]])
                world = scope_frame(axis).T @ vec  # rows of scope_frame are (right, up, forward) in world
                axial = "hold" if abs(vec[2]) < self._hold_fraction() else ("advance" if vec[2] > 0 else "withdraw")
                self._schedule("arrow", t, c.latency_median_s, {"world": world / np.linalg.norm(world),
                                                                "axial": axial, "mirrored": mirrored})
        # the messages
        on = False
        if self.sees_text:
            on = g.show_message and g.message is not None
            if on and g.message_new:
                self._schedule(g.message.key, t, c.text_latency_median_s, {"force_n": force})
            self.novice.set_noise_gain(c.text_noise_gain if on else 1.0)
        calm = self._zone_seen == "green" if self.sees_light else not on
        if calm and self.set_point_lowered_n > 0 and c.set_point_recovery_s > 0:
            self._relax_set_point(self.set_point_lowered_n * min(1.0, self.dt / c.set_point_recovery_s))

    def _hold_fraction(self) -> float:
        return self.instructor.config.hold_fraction if self.instructor is not None else 0.3

    def _schedule(self, kind: str, t: float, median_s: float, payload: dict[str, Any]) -> None:
        latency = self.draw_latency(median_s)
        complied = self._complies(kind)
        self.events.append({"t_s": t, "kind": kind, "latency_s": latency, "complied": complied,
                            **{k: v for k, v in payload.items() if k != "world"}})
        if kind == "arrow":
            self._arrow_busy_until = t + latency + self.config.submovement_max_s
        if complied:
            self.pending.append(_Pending(t + latency, kind, payload))

    def _execute(self, p: _Pending, t: float, obs: np.ndarray) -> None:
        c, nov = self.config, self.novice
        kind = p.kind
        if kind == "arrow":
            dur = float(self.rng.uniform(c.submovement_min_s, c.submovement_max_s))
            self.active = _Submovement(t, dur, p.payload["world"], self._speed_m_s * dur)
            if p.payload["axial"] == "advance":
                nov.resume()
        elif kind == "light":
            if p.payload["zone"] == "stop":
                nov.halt_and_withdraw(c.withdraw_mm * 1e-3, c.halt_s)
            else:
                self._lower_set_point(p.payload["force_n"])
        elif kind == "stop_withdraw":
            nov.halt_and_withdraw(c.withdraw_mm * 1e-3, c.halt_s)
        elif kind == "ease_off":
            self._lower_set_point(p.payload["force_n"])
        elif kind == "slow_down":
            nov.slow_down(1.0 - 0.5 * c.gain)
        elif kind == "pause_os":
            nov.pause(c.os_pause_s)
        elif kind == "advance":
            nov.resume()

    def _lower_set_point(self, force_n: float) -> None:
        before = self.novice.set_point_n
        self.novice.lower_set_point(max(force_n, self.config.set_point_floor_n), self.config.gain)
        self.set_point_lowered_n += before - self.novice.set_point_n

    def _relax_set_point(self, by_n: float) -> None:
        self.novice.raise_set_point(by_n)
        self.set_point_lowered_n -= by_n

    def silent_record(self) -> SilentRecord:
        return SilentRecord(tuple(self.zones), tuple(self.arrow_onsets), len(self.zones) * self.dt,
                            tuple(self.arrow_vectors))


def latency_stats(latencies: Sequence[float]) -> dict[str, float]:
    """Median and 5-95 % of a sample of latencies (s)."""
    x = np.asarray(latencies, dtype=float)
    return {"median_s": float(np.median(x)), "p05_s": float(np.percentile(x, 5)),
            "p95_s": float(np.percentile(x, 95)), "n": len(x)}


__all__ = ["ARMS", "ARM_CUES", "SHAM_DESIGN", "CueFollower", "FollowerConfig", "SilentRecord", "latency_stats",
           "shuffle_light_episodes"]
