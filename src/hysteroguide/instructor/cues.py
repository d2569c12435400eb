"""The stateful pieces of the instructor's cues: the force zone with hysteresis, the bandwidth-gated direction
cue, and the message board with its priorities and rate limits (§4.2–4.3 of
``shared/reference/instructor-evidence.md``). Each is fed once per policy step with the env time."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import InstructorConfig

ZONES = ("green", "amber", "red", "stop")
PRIORITY = {"safety": 0, "force": 1, "speed": 2, "direction": 3, "encouragement": 4}


class ForceZone:
    """green / amber / red / stop from |F| with hysteresis: a zone is entered at once when its threshold is
    reached (amber from green only once |F| has stayed at or above the green threshold for ``amber_entry_s``:
    bandwidth feedback), and left (one level down) only after ``zone_release_s`` below ``zone_release_fraction``
    of it."""

    def __init__(self, config: InstructorConfig) -> None:
        self.config = config
        self.reset()

    def reset(self) -> None:
        self.level = 0
        self._below_since: float | None = None
        self._above_since: float | None = None  # green -> amber: since when |F| has been above green
        self.entered_at = 0.0

    def thresholds(self, green_max_n: float) -> tuple[float, float, float]:
        c = self.config
        return (min(max(green_max_n, c.green_min_n), c.amber_max_n), c.amber_max_n, c.red_max_n)

    def update(self, t: float, force_n: float, green_max_n: float) -> str:
        up = self.thresholds(green_max_n)  # force at or above up[k] means level >= k + 1
        target = sum(force_n >= u for u in up)
        if self.level == 0 and target == 1 and self.config.amber_entry_s > 0:  # bandwidth: amber after a dwell
            if self._above_since is None:
                self._above_since = t
            if t - self._above_since < self.config.amber_entry_s - 1e-9:
                return ZONES[0]
        if target == 0:
            self._above_since = None
        if target > self.level:
            self.level, self._below_since, self.entered_at, self._above_since = target, None, t, None
        elif target < self.level:
            if force_n < self.config.zone_release_fraction * up[self.level - 1]:
                if self._below_since is None:
                    self._below_since = t
                if t - self._below_since >= self.config.zone_release_s - 1e-9:
                    self.level, self._below_since, self.entered_at = self.level - 1, None, t
            else:
                self._below_since = None
        else:
            self._below_since = None
        return ZONES[self.level]


def scope_frame(axis: np.ndarray) -> np.ndarray:
    """Rows (right, up, forward) of the endoscope frame: forward along the scope, up the world's anterior
    (+z) direction made orthogonal to it (roll ≡ 0, the image's 12 o'clock anterior), right = forward × up: the
    screen's right and up and the viewing direction (a left-handed triple, as screen space is)."""
    f = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    ref = np.array([0.0, 0.0, 1.0]) if abs(f[2]) < 0.95 else np.array([-1.0, 0.0, 0.0])
    u = ref - (ref @ f) * f
    u /= np.linalg.norm(u)
    # f x u written out (np.cross's own arithmetic, without its ~100 µs of overhead a policy step)
    r = np.array([f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]])
    return np.stack([r, u, f])


@dataclass(frozen=True)
class DirectionCue:
    shown: bool
    image: tuple[float, float]  # unit arrow in the image plane (right, up); (0, 0) without a lateral part
    axial: str  # "advance", "hold" or "withdraw"
    vector_scope: tuple[float, float, float]  # the agent's unit direction in (right, up, forward)
    error_deg: float  # angle between the trainee's motion and the agent's


class DirectionFilter:
    """The agent's motion direction (never its speed), low-passed, against the trainee's; shown only when off by
    more than ``direction_angle_deg`` for more than ``direction_min_s`` (bandwidth feedback)."""

    def __init__(self, config: InstructorConfig) -> None:
        self.config = config
        self.reset()

    def reset(self) -> None:
        self._dir: np.ndarray | None = None
        self._off_since: float | None = None

    def update(self, t: float, dt: float, agent_world: np.ndarray, human_world: np.ndarray,
               axis: np.ndarray) -> DirectionCue:
        c = self.config
        a = np.asarray(agent_world, dtype=float)
        n = float(np.linalg.norm(a))
        a = a / n if n > 1e-9 else np.zeros(3)
        if self._dir is None:
            self._dir = a
        else:
            k = 1.0 - math.exp(-dt / c.direction_lowpass_s) if c.direction_lowpass_s > 0 else 1.0
            self._dir = self._dir + k * (a - self._dir)
        d = self._dir
        dn = float(np.linalg.norm(d))
        d = d / dn if dn > 1e-9 else np.zeros(3)
        h = np.asarray(human_world, dtype=float)
        hn = float(np.linalg.norm(h))
        if dn <= 1e-9:
            err = 0.0
        elif hn <= 1e-9:
            err = 90.0  # not moving while the agent would: off by a right angle
        else:
            err = math.degrees(math.acos(float(np.clip(d @ h / hn, -1.0, 1.0))))
        if err > c.direction_angle_deg:
            self._off_since = t if self._off_since is None else self._off_since
        else:
            self._off_since = None
        shown = self._off_since is not None and t - self._off_since >= c.direction_min_s - 1e-9
        v = scope_frame(axis) @ d
        lat = float(np.hypot(v[0], v[1]))
        image = (float(v[0] / lat), float(v[1] / lat)) if lat > 1e-6 else (0.0, 0.0)
        axial = "hold" if abs(v[2]) < c.hold_fraction else ("advance" if v[2] > 0 else "withdraw")
        return DirectionCue(bool(shown), image, axial, (float(v[0]), float(v[1]), float(v[2])), float(err))


MESSAGES = {
    "stop_withdraw": ("stop — withdraw", "safety"),
    "ease_off": ("ease off", "force"),
    "slow_down": ("slow down", "speed"),
    "pause_os": ("pause at the internal os", "speed"),
    "advance": ("you can advance", "encouragement"),
}


@dataclass(frozen=True)
class Message:
    key: str  # one of MESSAGES
    text: str
    rule: str  # the rule that fired it, in words
    since_s: float  # when it was shown


class MessageBoard:
    """At most one message on screen; at most one new message per ``message_interval_s`` unless a higher
    priority one fires; the same message at most ``message_max_repeats`` times per trial."""

    def __init__(self, config: InstructorConfig) -> None:
        self.config = config
        self.reset()

    def reset(self) -> None:
        self.current: Message | None = None
        self.counts: dict[str, int] = {}

    def offer(self, t: float, candidates: list[tuple[str, str]]) -> tuple[Message | None, bool]:
        """``candidates``: (key, rule) of every rule that fires now. Returns the message on screen and whether it
        is new this step."""
        c = self.config
        cur = self.current
        if cur is not None and t - cur.since_s >= c.message_interval_s - 1e-9:
            self.current = cur = None  # a message stays up for one interval
        allowed = [(k, r) for k, r in candidates if self.counts.get(k, 0) < c.message_max_repeats]
        if not allowed:
            return cur, False
        key, rule = min(allowed, key=lambda kr: PRIORITY[MESSAGES[kr[0]][1]])
        if cur is not None and (cur.key == key or PRIORITY[MESSAGES[key][1]] >= PRIORITY[MESSAGES[cur.key][1]]):
            return cur, False  # rate limit: only a more urgent message replaces the one on screen
        self.current = Message(key, MESSAGES[key][0], rule, t)
        self.counts[key] = self.counts.get(key, 0) + 1
        return self.current, True
