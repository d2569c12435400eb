"""The trainer's FastAPI app: the page, its scene, the reports, and one websocket per trainee session.

Security (a training tool on a hospital or home machine):
- every route but ``GET /healthz`` needs the server's token (``?token=`` in the URL the command prints; the page
  then carries it as an HttpOnly, SameSite=Strict cookie for its own files);
- a request whose ``Host`` is not this server's loopback name is refused (DNS rebinding); the websocket also
  needs ``Origin`` = this server (a page from another site cannot open it even with the token);
- static files come only from the package's ``static`` folder, reports only from the data folder, by names that
  match a strict pattern: a path with ``..`` or a separator is a 404;
- client messages are validated (:mod:`.protocol`), size- and rate-limited per connection; a bad one closes
  that connection with the reason and never reaches the physics.
"""

from __future__ import annotations

import asyncio
import base64
import re
import secrets
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from fastapi import FastAPI, Request, WebSocket, WebSocketDisconnect
from fastapi.responses import FileResponse, HTMLResponse, Response

from ..physics import ScopeParams
from .protocol import AckMsg, ControlMsg, InputMsg, ProtocolError, StartMsg, json_message, parse_client_message
from .session import Resources, TraineeSession

STATIC_DIR = Path(__file__).parent / "static"
_STATIC_NAME = re.compile(r"^[A-Za-z0-9_-][A-Za-z0-9._-]{0,80}$")
_TRAINEE_NAME = re.compile(r"^[A-Za-z0-9_-]{1,40}$")
_TRIAL_NAME = re.compile(r"^trial-\d{3,6}$")
_REPORT_FILES = {"assessment.html": "text/html", "timeline.png": "image/png", "metrics.png": "image/png"}
_MEDIA = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".png": "image/png",
          ".svg": "image/svg+xml", ".json": "application/json"}
TOKEN_COOKIE = "hg_token"


@dataclass
class _Bucket:
    """Token bucket: ``rate`` messages per second, bursts of ``burst``."""

    rate: float
    burst: float
    level: float = 0.0
    at: float = 0.0

    def take(self) -> bool:
        now = time.monotonic()
        self.level = min(self.burst, self.level + (now - self.at) * self.rate) if self.at else self.burst
        self.at = now
        if self.level < 1.0:
            return False
        self.level -= 1.0
        return True


class _Outbox:
    """The server side of the send window: text messages in order, and only the newest frame while
    ``window`` frames are unacknowledged (older ones are dropped, never queued)."""

    def __init__(self, ws: WebSocket, window: int, stats) -> None:
        self.ws, self.window, self.stats = ws, window, stats
        self.texts: deque[str] = deque()
        self.frame: bytes | None = None
        self.in_flight = 0
        self.event = asyncio.Event()

    def put_text(self, text: str) -> None:
        self.texts.append(text)
        self.event.set()

    def put_frame(self, data: bytes) -> None:
        if self.frame is not None:
            self.stats.frames_dropped += 1
        self.frame = data
        self.event.set()

    def ack(self) -> None:
        self.in_flight = max(0, self.in_flight - 1)
        self.event.set()

    async def run(self) -> None:
        while True:
            await self.event.wait()
            self.event.clear()
            while self.texts:
                await self.ws.send_text(self.texts.popleft())
            if self.frame is not None and self.in_flight < self.window:
                data, self.frame = self.frame, None
                self.in_flight += 1
                await self.ws.send_bytes(data)
                self.stats.frames_sent += 1


def _b64(a: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode()


def scene_payload(resources: Resources) -> dict[str, Any]:
    """What the page needs once: the visual surface (rest vertices, triangles, lumen flags), the centreline,
    the checkpoints, the scope, and the thresholds it draws."""
    anatomy = resources.anatomy
    geo = anatomy.geometry
    s = np.linspace(0.0, float(anatomy.checkpoint_arclength_m[-1]), 80)
    vis = anatomy.visual
    ic = resources.instructor_config
    return {
        "n_vertices": int(len(vis.vertices)), "n_triangles": int(len(vis.triangles)),
        "vertices_f32": _b64(vis.vertices, "<f4"), "triangles_u32": _b64(vis.triangles, "<u4"),
        "inner_u8": _b64(anatomy.visual_is_inner, "u1"),
        "centreline": geo.point(s).tolist(), "checkpoints": np.asarray(anatomy.checkpoints).tolist(),
        "external_os": np.asarray(anatomy.external_os).tolist(),
        "internal_os_mm": float(geo.canal_length_m * 1e3),
        "scope_radius_m": ScopeParams().radius_m, "scope_length_m": ScopeParams().shaft_length_m,
        "zones_n": {"amber": ic.amber_max_n, "red": ic.red_max_n},
        "failure_n": resources.env_config.unsafe_force_n,
        "limit_s": resources.env_config.max_episode_time_s,
        "send_window": resources.config.send_window,
    }


def create_app(resources: Resources) -> FastAPI:
    """The trainer app for ``resources`` (its config holds the token, the limits and the data folder)."""
    config = resources.config
    app = FastAPI(title="hysteroguide trainer", docs_url=None, redoc_url=None, openapi_url=None)
    sessions: set[TraineeSession] = set()
    app.state.sessions = sessions
    scene_cache: dict[str, bytes] = {}

    def token_ok(request_or_ws) -> bool:
        supplied = request_or_ws.query_params.get("token") or request_or_ws.cookies.get(TOKEN_COOKIE) or ""
        return secrets.compare_digest(supplied.encode(), config.token.encode())

    @app.middleware("http")
    async def _guard(request: Request, call_next):
        if not config.host_allowed(request.headers.get("host")):
            return Response("host not allowed", status_code=400, media_type="text/plain")
        if request.url.path != "/healthz" and not token_ok(request):
            return Response("missing or wrong token: open the URL that 'hysteroguide trainer' printed",
                            status_code=401, media_type="text/plain")
        response = await call_next(request)
        response.headers["X-Content-Type-Options"] = "nosniff"
        response.headers["Referrer-Policy"] = "no-referrer"
        return response

    @app.get("/healthz")
    async def healthz():
        return {"status": "ok", "sessions": len(sessions)}

    @app.get("/")
    async def index(request: Request):
        html = (STATIC_DIR / "index.html").read_text()
        host = request.headers.get("host", "")
        response = HTMLResponse(html, headers={
            "Cache-Control": "no-store",
            "Content-Security-Policy": f"default-src 'self'; img-src 'self' data:; style-src 'self' 'unsafe-inline'; "
                                       f"connect-src 'self' ws://{host}; worker-src 'self'; frame-ancestors 'none'"})
        if request.query_params.get("token"):
            response.set_cookie(TOKEN_COOKIE, config.token, httponly=True, samesite="strict")
        return response

    @app.get("/static/{name}")
    async def static(name: str):
        path = STATIC_DIR / name
        if not _STATIC_NAME.match(name) or not path.is_file() or path.resolve().parent != STATIC_DIR.resolve():
            return Response("not found", status_code=404, media_type="text/plain")
        return FileResponse(path, media_type=_MEDIA.get(path.suffix, "application/octet-stream"))

    @app.get("/api/scene")
    async def scene():
        if "json" not in scene_cache:
            import json

            scene_cache["json"] = json.dumps(scene_payload(resources)).encode()
        return Response(scene_cache["json"], media_type="application/json")

    @app.get("/api/stats")
    async def stats():
        return {"sessions": [s.stats.to_dict() for s in list(sessions)],
                "active_trials": sum(1 for s in list(sessions) if s.loop is not None),
                "device": resources.device.status() if resources.device is not None else None}

    @app.get("/reports/{trainee}/{trial}/{name}")
    async def report(trainee: str, trial: str, name: str):
        if not (_TRAINEE_NAME.match(trainee) and _TRIAL_NAME.match(trial) and name in _REPORT_FILES):
            return Response("not found", status_code=404, media_type="text/plain")
        root = config.data_dir.resolve()
        path = (config.data_dir / trainee / "assessments" / trial / name).resolve()
        if not path.is_relative_to(root) or not path.is_file():
            return Response("not found", status_code=404, media_type="text/plain")
        return FileResponse(path, media_type=_REPORT_FILES[name])

    @app.websocket("/ws")
    async def ws(websocket: WebSocket):
        host = websocket.headers.get("host")
        origin = websocket.headers.get("origin")
        if not config.host_allowed(host) or not token_ok(websocket) or origin not in (f"http://{host}",
                                                                                     f"https://{host}"):
            await websocket.close(code=1008, reason="refused: wrong token, host or origin")
            return
        await websocket.accept()
        loop = asyncio.get_running_loop()

        def threadsafe(fn):
            def call(arg):
                try:
                    loop.call_soon_threadsafe(fn, arg)
                except RuntimeError:  # the event loop has closed (server shutting down)
                    pass
            return call

        session = TraineeSession(resources, send_text=lambda t: None, send_frame=lambda b: None)
        outbox = _Outbox(websocket, config.send_window, session.stats)
        session._send_text, session._send_frame = threadsafe(outbox.put_text), threadsafe(outbox.put_frame)
        sessions.add(session)
        sender = asyncio.create_task(outbox.run())
        bucket = _Bucket(config.max_messages_per_s, config.burst_messages)
        outbox.put_text(json_message("welcome", limits={"max_message_bytes": config.max_message_bytes,
                                                        "max_messages_per_s": config.max_messages_per_s},
                                     device=resources.device.status() if resources.device is not None else None))
        reason = None
        try:
            while True:
                msg = await websocket.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                data = msg.get("text") if msg.get("text") is not None else msg.get("bytes")
                session.stats.messages += 1
                if not bucket.take():
                    reason = (1008, f"rate limit: more than {config.max_messages_per_s:g} messages/s")
                    break
                try:
                    m = parse_client_message(data or b"", config.max_message_bytes)
                except ProtocolError as exc:
                    reason = (1009 if "over the limit" in str(exc) else 1008, str(exc))
                    break
                try:
                    if isinstance(m, AckMsg):
                        outbox.ack()
                    elif isinstance(m, InputMsg):
                        session.on_input(m)
                    elif isinstance(m, StartMsg):
                        outbox.in_flight = 0
                        session.on_start(m)
                    elif isinstance(m, ControlMsg):
                        session.on_control(m)
                except Exception as exc:  # noqa: BLE001 - a message that cannot be served is said, not fatal
                    outbox.put_text(json_message("error", message=f"{type(exc).__name__}: {exc}"[:200]))
        except WebSocketDisconnect:
            pass
        except Exception:  # noqa: BLE001 - whatever the client did, the server stays up
            reason = reason or (1011, "server error on this connection")
        finally:
            session.close()
            sessions.discard(session)
            sender.cancel()
            if reason is not None:
                try:
                    await websocket.close(code=reason[0], reason=reason[1][:120])
                except Exception:  # noqa: BLE001 - already closed
                    pass

    return app
