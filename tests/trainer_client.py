"""A trainee's side of a whole trial over the trainer's websocket, shared by the trainer tests."""

from __future__ import annotations

import json
import time

from hysteroguide.app.protocol import decode_frame


def run_trial(ws, trainee, axes=(1.0, 0.0, 0.0, 0.0, 0.0), timeout_s=120.0):
    """Start a trial and hold the page's keys at ``axes`` until it ends, acknowledging every frame: the frames
    (header, positions, monotonic time received) and the text messages."""
    ws.send_text(json.dumps({"type": "start", "trainee": trainee, "cues": "all"}))
    frames, texts, seq = [], [], 0
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        m = ws.receive()
        if m.get("text") is not None:
            d = json.loads(m["text"])
            texts.append(d)
            if d["type"] in ("trial_end", "error"):
                return frames, texts
            continue
        header, pos = decode_frame(m["bytes"])
        frames.append((header, pos, time.monotonic()))
        seq += 1
        ws.send_text(json.dumps({"type": "ack", "seq": header["seq"]}))
        ws.send_text(json.dumps({"type": "input", "axes": list(axes), "seq": seq, "t_ms": time.time() * 1e3}))
    raise AssertionError("the trial did not end")
