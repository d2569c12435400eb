"""The websocket protocol between the trainer page (its Web Worker) and the server.

**Client → server**: JSON text messages, each at most ``TrainerConfig.max_message_bytes``, validated here with
pydantic (unknown fields, wrong types, NaN/inf and out-of-range values are refused; the connection is then closed
with code 1008 and the reason, and nothing reaches the physics):

- ``start``: ``trainee`` (1-40 characters), ``cues`` (``schedule`` or a cue set), ``input`` (``keyboard`` or
  ``gamepad``), ``view`` (``trainee`` or ``research``), ``optics_deg`` (0 or 30): start a new trial (an unfinished
  one is abandoned, not recorded);
- ``input``: ``axes``, 5 numbers in [-1, 1] (advance, right, up, tilt up, turn right; scope frame), ``seq``,
  ``t_ms`` (the page's wall clock at the key or stick event): the person's command, held until the next one;
- ``pause`` / ``resume`` / ``stop``: pause the clock, resume it, abandon the trial;
- ``ack``: ``seq``: the worker received frame ``seq`` (flow control: at most ``send_window`` unacknowledged).

**Server → client**: JSON text messages (``welcome``, ``trial_started``, ``trial_end`` with the assessment and
the session summary, ``error``) and binary **frames**, little-endian:

| bytes | content |
|---|---|
| 0-3 | magic ``HGF1`` |
| 4-7 | uint32 n: length of the header |
| 8 .. 8+n | UTF-8 JSON header, padded with spaces to a multiple of 4 (time, pose, force, checkpoint, guidance) |
| 8+n .. | float32 × 3 × V: the deformed visual surface's vertex positions (m, world frame) |
"""

from __future__ import annotations

import json
import math
import struct
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

FRAME_MAGIC = b"HGF1"
CUE_CHOICES = ("schedule", "all", "bandwidth", "force_only", "none")


class ProtocolError(ValueError):
    """A client message that is not valid; the text says what is wrong (it is the close reason)."""


class _Msg(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, strict=True)


Axis = Annotated[float, Field(ge=-1.0, le=1.0, allow_inf_nan=False)]


class StartMsg(_Msg):
    type: Literal["start"]
    trainee: Annotated[str, Field(min_length=1, max_length=40)]
    cues: Literal["schedule", "all", "bandwidth", "force_only", "none"] = "schedule"
    input: Literal["keyboard", "gamepad"] = "keyboard"
    view: Literal["trainee", "research"] = "trainee"
    optics_deg: Literal[0, 30] = 0


class InputMsg(_Msg):
    type: Literal["input"]
    axes: Annotated[list[Axis], Field(min_length=5, max_length=5)]
    seq: Annotated[int, Field(ge=0, le=2**53)]
    t_ms: Annotated[float, Field(ge=0.0)] = 0.0


class ControlMsg(_Msg):
    type: Literal["pause", "resume", "stop"]


class AckMsg(_Msg):
    type: Literal["ack"]
    seq: Annotated[int, Field(ge=0, le=2**53)]


ClientMessage = Annotated[StartMsg | InputMsg | ControlMsg | AckMsg, Field(discriminator="type")]
_ADAPTER: TypeAdapter = TypeAdapter(ClientMessage)


def parse_client_message(text: str | bytes, max_bytes: int) -> StartMsg | InputMsg | ControlMsg | AckMsg:
    """One validated client message, or :class:`ProtocolError` naming the field and what is allowed."""
    raw = text.encode() if isinstance(text, str) else bytes(text)
    if len(raw) > max_bytes:
        raise ProtocolError(f"message of {len(raw)} bytes is over the limit of {max_bytes}")
    try:
        data = json.loads(raw)
    except (ValueError, UnicodeDecodeError):
        raise ProtocolError("message is not valid JSON") from None
    if not isinstance(data, dict) or "type" not in data:
        raise ProtocolError("message must be a JSON object with a 'type'")
    try:
        return _ADAPTER.validate_python(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        where = ".".join(str(p) for p in err.get("loc", ())) or "message"
        raise ProtocolError(f"{where}: {err.get('msg', 'invalid')}"[:120]) from None


def _finite(value):
    """JSON-safe copy of a header value: NaN/inf become None (JSON has no NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    if isinstance(value, np.generic):
        return _finite(value.item())
    return value


def encode_frame(header: dict, positions: np.ndarray) -> bytes:
    """A binary frame: magic, header length, the padded JSON header, then float32 vertex positions."""
    body = json.dumps(_finite(header), separators=(",", ":"), allow_nan=False).encode()
    body += b" " * (-len(body) % 4)
    pos = np.ascontiguousarray(positions, dtype="<f4")
    return FRAME_MAGIC + struct.pack("<I", len(body)) + body + pos.tobytes()


def decode_frame(frame: bytes) -> tuple[dict, np.ndarray]:
    """Inverse of :func:`encode_frame` (the tests' and the load benchmark's client)."""
    if frame[:4] != FRAME_MAGIC:
        raise ProtocolError("not a hysteroguide frame")
    (n,) = struct.unpack_from("<I", frame, 4)
    header = json.loads(frame[8:8 + n])
    return header, np.frombuffer(frame, dtype="<f4", offset=8 + n).reshape(-1, 3)


def json_message(kind: str, **fields) -> str:
    return json.dumps(_finite({"type": kind, **fields}), separators=(",", ":"), allow_nan=False)
