"""The 1 kHz force loop of the haptic bridge, as a state machine with no socket and no clock of its own.

``ForceLoop.on_datagram(data, addr, now)`` takes what arrived; ``ForceLoop.tick(now, snapshot)`` returns the FORCE
datagram of this tick and to whom to send it. :mod:`.bridge` drives it from a socket and a clock; the tests drive
it with made-up times, so every rule below is checked without the network.

**The force rendered between physics steps is the virtual-coupling force** (Colgate, Stanley & Brown 1995,
"Issues in the haptic display of tool use", IROS; the scheme of the seed paper's omega.7 on SOFA): the hand is
joined to the simulated scope by the coupling spring of :class:`~hysteroguide.physics.ScopeParams`, so the force
on the hand is ``k_c (c_tool - c_hand)``, equal to the tissue's force on the scope at rest. The physics publishes
the scope's centre and velocity every step (150 Hz); at each 1 kHz tick the loop extrapolates the scope by its
velocity over the time since that snapshot (at most ``extrapolate_max_s``) and uses the newest hand pose. The
device loop therefore never waits for the FEM: pushing into tissue stiffens at once (the scope's velocity into
the wall is zero), sliding along the canal keeps a steady force (the scope moves with the hand), free space
renders almost nothing. What it cannot know between two steps is a *new* contact: that arrives with the next
snapshot, at most one physics step (6.7 ms) late. No damping is rendered (a driver may add its own).

**Safety rules** (a device must never push on stale data): zero force when the newest pose is older than
``pose_timeout_s`` or the newest snapshot older than ``physics_timeout_s``, or after the physics went unstable;
the force ramps from zero over ``engage_s`` after every (re)connection and every new scene
(:attr:`Snapshot.scene`: the web trainer's next trial, whose scope starts elsewhere); its magnitude is clamped to
``max_force_n`` (direction kept). **Robustness**: a datagram that is malformed, older than the newest pose
(out of order), from a second address while a client is active, or beyond the token-bucket rate (a flood) is
dropped and counted in :class:`LoopCounters`; no datagram can raise.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np

from ..physics import ScopeParams, ScopePose
from .mapping import DeviceMapping
from .protocol import (
    FLAG_CLAMPED,
    FLAG_CONTACT,
    FLAG_ENGAGING,
    FLAG_STALE_PHYSICS,
    FLAG_STALE_POSE,
    FLAG_TISSUE_FAILURE,
    FLAG_UNSTABLE,
    ProtocolError,
    decode_pose,
    encode_force,
    seq_newer,
)


@dataclass(frozen=True)
class BridgeConfig:
    """Everything the bridge's loop and safety rules depend on (seconds, N, Hz)."""

    loop_rate_hz: float = 1000.0  # haptic rendering ~1 kHz (Colgate & Brown 1994; Salisbury et al. 2004) [S]
    max_force_n: float = 12.0  # omega.7 continuous force, vendor datasheet (quoted, not re-measured) [V]
    pose_timeout_s: float = 0.05  # 50 ticks without a pose: the hand's data is stale, render zero [E]
    physics_timeout_s: float = 0.1  # 15 physics steps without a snapshot: render zero [E]
    client_timeout_s: float = 1.0  # after this long without a pose another address may take over [E]
    engage_s: float = 0.5  # force ramp after a (re)connection, no kick on the hand [E]
    extrapolate_max_s: float = 2.0 / 150.0  # extrapolate the scope at most two physics steps [E]
    flood_rate_hz: float = 4000.0  # token bucket: sustained datagrams/s accepted (4x a 1 kHz device) [E]
    flood_burst: int = 256  # ...and the burst above it: a bridge starved for 0.25 s drains its backlog [E]
    motion_scale: float = 1.0  # hand motion -> scope motion [E]
    workspace_radius_m: float = 0.1  # omega.7 translation workspace ~ 160 x 110 mm, datasheet [V]
    max_command_speed_m_s: float = 0.03  # the scope follows the hand at most this fast: the env's action limit
    # (EnvConfig.max_translation_mm_s 30), which no agent or expert exceeds [E]
    max_command_rotation_deg_s: float = 30.0  # ...and turns at most this fast: 2x the env's 15 deg/s [E]

    def __post_init__(self) -> None:
        for name in ("loop_rate_hz", "max_force_n", "pose_timeout_s", "physics_timeout_s", "client_timeout_s",
                     "extrapolate_max_s", "flood_rate_hz", "motion_scale", "workspace_radius_m",
                     "max_command_speed_m_s", "max_command_rotation_deg_s"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise ValueError(f"BridgeConfig.{name}={v!r} must be a positive number")
        if not (math.isfinite(self.engage_s) and self.engage_s >= 0):
            raise ValueError(f"BridgeConfig.engage_s={self.engage_s!r} must be >= 0")
        if not 100.0 <= self.loop_rate_hz <= 10_000.0:
            raise ValueError(f"BridgeConfig.loop_rate_hz={self.loop_rate_hz} must be in [100, 10000] Hz")
        if self.flood_burst < 1:
            raise ValueError(f"BridgeConfig.flood_burst={self.flood_burst} must be >= 1")


class Snapshot(NamedTuple):
    """What the physics publishes after every step (world frame, SI)."""

    seq: int  # steps since the physics started
    wall_time_s: float  # time.monotonic() when it was published
    physics_time_s: float
    centre_m: np.ndarray  # (3,) the scope's reference point (centre of the distal hemisphere)
    velocity_m_s: np.ndarray  # (3,)
    axis: np.ndarray  # (3,)
    tissue_force_n: np.ndarray  # (3,) the tissue's force on the scope
    n_contacts: int
    failed: bool  # a tissue failure fired in this run
    unstable: bool
    step_cpu_s: float = 0.0  # CPU time the physics spent in its steps so far
    scene: int = 0  # which scene the state belongs to (the web trainer: its trial); a new one ramps the force again


@dataclass
class LoopCounters:
    received: int = 0
    accepted: int = 0  # valid poses taken as the newest
    malformed: int = 0
    out_of_order: int = 0
    foreign: int = 0  # from another address while a client is active
    flood: int = 0  # beyond the token bucket, not even parsed
    superseded: int = 0  # valid, but a newer one arrived before any tick used it
    sent: int = 0
    stale_pose_ticks: int = 0
    stale_physics_ticks: int = 0
    clamped_ticks: int = 0
    engagements: int = 0
    scenes: int = 0  # new scenes under a connected hand (each ramps the force from zero again)

    @property
    def dropped(self) -> int:
        return self.malformed + self.out_of_order + self.foreign + self.flood

    def as_dict(self) -> dict[str, int]:
        return {**asdict(self), "dropped": self.dropped}


class ForceLoop:
    def __init__(self, mapping: DeviceMapping, scope: ScopeParams | None = None,
                 config: BridgeConfig | None = None) -> None:
        self.mapping = mapping
        self.scope = scope or ScopeParams()
        self.config = config or BridgeConfig()
        self.counters = LoopCounters()
        self.client: tuple | None = None
        self.engagement = 0  # +1 per (re)connection; the physics resets the scene on a new client
        self._seq_out = 0
        self._pose_seq: int | None = None
        self._pose_t_device = 0.0
        self._pose_rx = -math.inf
        self._pose_used = True
        self._command: ScopePose | None = None
        self._hand_centre = (0.0, 0.0, 0.0)
        self.pose_version = 0  # +1 per accepted pose: the bridge rewrites the physics command only then
        self._engaged_at = 0.0
        self._scene = 0
        self._tokens = float(self.config.flood_burst)
        self._tokens_at: float | None = None
        self.last_force_n = np.zeros(3)
        self.last_flags = 0

    # --- input ------------------------------------------------------------------------------------------
    def on_datagram(self, data: bytes, addr: tuple, now: float) -> None:
        """Take one datagram that arrived at ``now`` (monotonic s). Never raises."""
        c = self.counters
        c.received += 1
        if not self._take_token(now):
            c.flood += 1
            return
        try:
            pose = decode_pose(data)
        except ProtocolError:  # (decode_pose checks the size first: nothing else can come out of it)
            c.malformed += 1
            return
        active = self.client is not None and now - self._pose_rx <= self.config.client_timeout_s
        if active and addr != self.client:
            c.foreign += 1
            return
        reconnect = not active or now - self._pose_rx > self.config.pose_timeout_s
        if not reconnect and self._pose_seq is not None and not seq_newer(pose.seq, self._pose_seq):
            c.out_of_order += 1
            return
        try:
            command = self.mapping.to_world(pose.position_m, pose.quaternion)
        except ValueError:
            c.malformed += 1
            return
        if not self._pose_used:
            c.superseded += 1
        if reconnect:
            if not active or addr != self.client:
                self.engagement += 1
            self.client = addr
            self._engaged_at = now
            c.engagements += 1
        c.accepted += 1
        self._pose_seq, self._pose_t_device, self._pose_rx = pose.seq, pose.t_device_s, now
        self._command, self._pose_used = command, False
        r = self.scope.radius_m
        self._hand_centre = tuple(float(t - r * a) for t, a in zip(command.tip_position, command.axis, strict=True))
        self.pose_version += 1

    def _take_token(self, now: float) -> bool:
        cfg = self.config
        if self._tokens_at is not None:
            self._tokens = min(float(cfg.flood_burst), self._tokens + (now - self._tokens_at) * cfg.flood_rate_hz)
        self._tokens_at = now
        if self._tokens < 1.0:
            return False
        self._tokens -= 1.0
        return True

    def command(self, now: float) -> ScopePose | None:
        """The scope pose the physics should follow now (None before the first pose or after the client left)."""
        if self._command is None or now - self._pose_rx > self.config.client_timeout_s:
            return None
        return self._command

    # --- output -----------------------------------------------------------------------------------------
    def force(self, now: float, snap: Snapshot | None) -> tuple[np.ndarray, int]:
        """The force on the hand (device frame, N) at ``now`` and the FORCE flags."""
        cfg, c = self.config, self.counters
        flags = 0
        pose_stale = self._command is None or now - self._pose_rx > cfg.pose_timeout_s
        if pose_stale:  # flagged whatever else zeroes the force: every flag says a condition that holds
            flags |= FLAG_STALE_POSE
        if snap is not None:
            if snap.n_contacts > 0:
                flags |= FLAG_CONTACT
            if snap.failed:
                flags |= FLAG_TISSUE_FAILURE
        if snap is not None and snap.unstable:
            return np.zeros(3), flags | FLAG_UNSTABLE | FLAG_STALE_PHYSICS
        if snap is None or now - snap.wall_time_s > cfg.physics_timeout_s:
            c.stale_physics_ticks += 1
            return np.zeros(3), flags | FLAG_STALE_PHYSICS
        if snap.scene != self._scene:  # the scene was reset under the hand (a new trial): no kick, ramp again
            self._scene = snap.scene
            self._engaged_at = now
            c.scenes += 1
        if pose_stale:
            c.stale_pose_ticks += 1
            return np.zeros(3), flags
        tau = min(max(now - snap.wall_time_s, 0.0), cfg.extrapolate_max_s)
        k, (hx, hy, hz) = self.scope.coupling_stiffness_n_m, self._hand_centre
        x, v = snap.centre_m, snap.velocity_m_s
        world = (k * (float(x[0]) + tau * float(v[0]) - hx), k * (float(x[1]) + tau * float(v[1]) - hy),
                 k * (float(x[2]) + tau * float(v[2]) - hz))
        rows = self.mapping.rows
        f = [rows[0][i] * world[0] + rows[1][i] * world[1] + rows[2][i] * world[2] for i in range(3)]  # M^T F
        if cfg.engage_s > 0 and now - self._engaged_at < cfg.engage_s:
            ramp = max(now - self._engaged_at, 0.0) / cfg.engage_s
            f = [ramp * x for x in f]
            flags |= FLAG_ENGAGING
        mag = math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
        if mag > cfg.max_force_n:
            f = [x * (cfg.max_force_n / mag) for x in f]
            flags |= FLAG_CLAMPED
            c.clamped_ticks += 1
        return np.array(f), flags

    def tick(self, now: float, snap: Snapshot | None) -> tuple[bytes, tuple] | None:
        """This tick's FORCE datagram and its destination (None while no client is known)."""
        if self.client is None or now - self._pose_rx > self.config.client_timeout_s:
            return None  # no client, or it left: stop sending
        f, flags = self.force(now, snap)
        self._pose_used = True
        self.last_force_n, self.last_flags = f, flags
        packet = encode_force(self._seq_out, flags, self._pose_seq or 0, self._pose_t_device, f,
                              snap.physics_time_s if snap is not None else 0.0)
        self._seq_out += 1
        self.counters.sent += 1
        return packet, self.client
