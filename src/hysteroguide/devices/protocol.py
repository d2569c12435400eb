"""The haptic bridge's wire format: two fixed-size little-endian UDP datagrams, pose in and force out.

A device (or its driver loop) sends the hand's pose; the bridge answers with the force to render. Every datagram
starts with the same 12-byte header::

    offset size  type     field
    0      4     bytes    magic   b"HGHB"
    4      1     uint8    version 1
    5      1     uint8    kind    1 = POSE (device -> bridge), 2 = FORCE (bridge -> device)
    6      2     uint16   flags   POSE: 0; FORCE: the FLAG_* bits below
    8      4     uint32   seq     the sender's own sequence number, +1 per datagram (wraps at 2**32)

POSE (76 bytes): header, then ``t_device_s`` (float64, the device's own clock, echoed back so the device can
measure the round trip), the handle position (3 x float64, m, device frame) and its orientation as a unit
quaternion (w, x, y, z; float64; the scope axis is the quaternion's image of the device frame's +x).

FORCE (56 bytes): header, then ``ack_seq`` (uint32, the newest POSE the force was computed from), the echoed
``t_device_s`` of that POSE (float64), the force to render on the handle (3 x float64, N, device frame) and the
physics time of the snapshot the force came from (float64, s).

The device frame (:mod:`.mapping`): origin at the home pose 20 mm before the external os, +x along the vaginal
approach (advance), +y the patient's left-right axis, +z completing a right-handed frame. Datagrams that are not
exactly one of these, or that hold non-finite numbers, are dropped by the bridge and counted (see
:class:`~.loop.ForceLoop`); nothing in a datagram can make the bridge raise.
"""

from __future__ import annotations

import math
import struct
from typing import NamedTuple

MAGIC = b"HGHB"
VERSION = 1
KIND_POSE = 1
KIND_FORCE = 2

FLAG_CONTACT = 1 << 0  # the scope touches tissue in the snapshot
FLAG_STALE_POSE = 1 << 1  # no fresh pose within the timeout: the force is zero
FLAG_CLAMPED = 1 << 2  # the force was limited to the device maximum
FLAG_STALE_PHYSICS = 1 << 3  # the physics has not published within its timeout: the force is zero
FLAG_TISSUE_FAILURE = 1 << 4  # the tissue failed (perforation / false passage) in this run
FLAG_UNSTABLE = 1 << 5  # the physics went unstable and stopped: the force is zero
FLAG_ENGAGING = 1 << 6  # the force is still ramping up after a (re)connection

_HEADER = struct.Struct("<4sBBHI")
_POSE = struct.Struct("<4sBBHId3d4d")
_FORCE = struct.Struct("<4sBBHIId3dd")
HEADER_SIZE = _HEADER.size  # 12
POSE_SIZE = _POSE.size  # 76
FORCE_SIZE = _FORCE.size  # 56
SEQ_MODULO = 1 << 32


class ProtocolError(ValueError):
    """A datagram that is not a valid packet of this protocol (the message says why)."""


class PosePacket(NamedTuple):
    seq: int
    t_device_s: float
    position_m: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]  # (w, x, y, z), normalised by decode_pose


class ForcePacket(NamedTuple):
    seq: int
    flags: int
    ack_seq: int
    t_device_s: float
    force_n: tuple[float, float, float]
    physics_time_s: float


def encode_pose(seq: int, t_device_s: float, position_m, quaternion) -> bytes:
    """The POSE datagram (``position_m`` in the device frame, ``quaternion`` as w, x, y, z)."""
    return _POSE.pack(MAGIC, VERSION, KIND_POSE, 0, seq % SEQ_MODULO, float(t_device_s),
                      *(float(v) for v in position_m), *(float(v) for v in quaternion))


def decode_pose(data: bytes) -> PosePacket:
    """Parse a POSE datagram; raises :class:`ProtocolError` for anything else (wrong size, magic, version,
    kind, non-finite values, a quaternion far from unit length)."""
    if len(data) != POSE_SIZE:
        raise ProtocolError(f"POSE must be {POSE_SIZE} bytes, got {len(data)}")
    magic, version, kind, _flags, seq, t, px, py, pz, qw, qx, qy, qz = _POSE.unpack(data)
    _check_header(magic, version, kind, KIND_POSE)
    values = (t, px, py, pz, qw, qx, qy, qz)
    if not all(math.isfinite(v) for v in values):
        raise ProtocolError("POSE holds a non-finite number")
    norm = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
    if not 0.5 <= norm <= 2.0:
        raise ProtocolError(f"POSE quaternion has norm {norm:.3g}; a unit quaternion (w, x, y, z) is expected")
    return PosePacket(seq, t, (px, py, pz), (qw / norm, qx / norm, qy / norm, qz / norm))


def encode_force(seq: int, flags: int, ack_seq: int, t_device_s: float, force_n, physics_time_s: float) -> bytes:
    """The FORCE datagram (``force_n`` in the device frame)."""
    return _FORCE.pack(MAGIC, VERSION, KIND_FORCE, flags, seq % SEQ_MODULO, ack_seq % SEQ_MODULO,
                       float(t_device_s), *(float(v) for v in force_n), float(physics_time_s))


def decode_force(data: bytes) -> ForcePacket:
    """Parse a FORCE datagram (what a device driver does with the bridge's answer)."""
    if len(data) != FORCE_SIZE:
        raise ProtocolError(f"FORCE must be {FORCE_SIZE} bytes, got {len(data)}")
    magic, version, kind, flags, seq, ack, t, fx, fy, fz, tp = _FORCE.unpack(data)
    _check_header(magic, version, kind, KIND_FORCE)
    return ForcePacket(seq, flags, ack, t, (fx, fy, fz), tp)


def seq_newer(a: int, b: int) -> bool:
    """Whether sequence number ``a`` comes after ``b`` in 32-bit serial-number arithmetic (RFC 1982): a sender
    that wraps from 2**32 - 1 to 0 is still in order."""
    d = (a - b) % SEQ_MODULO
    return 0 < d < SEQ_MODULO // 2


def _check_header(magic: bytes, version: int, kind: int, expected_kind: int) -> None:
    if magic != MAGIC:
        raise ProtocolError(f"bad magic {magic!r}, expected {MAGIC!r}")
    if version != VERSION:
        raise ProtocolError(f"protocol version {version}, this bridge speaks {VERSION}")
    if kind != expected_kind:
        raise ProtocolError(f"packet kind {kind}, expected {expected_kind}")
