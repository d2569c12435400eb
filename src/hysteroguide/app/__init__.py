"""The web trainer: a person passes the canal in a browser, with the endoscope view, force feedback and the
instructor's cues (``hysteroguide trainer``).

- :mod:`.config` — :class:`TrainerConfig` (host, port, token, limits, data folder);
- :mod:`.protocol` — the websocket messages and the binary frame format;
- :mod:`.trial` — one trial: the person's scope-frame command → env step → guidance → frame;
- :mod:`.session` — a connection's session, its real-time loop thread and the env pool;
- :mod:`.server` — the FastAPI app (routes, token, Host/Origin checks, send window);
- :mod:`.serve` — resources from the cache and the uvicorn server that prints the URL when it is ready;
- ``static/`` — the page (index.html, style.css and the esbuild bundle of ``web/src``, committed so no install
  needs npm; ``make web`` rebuilds it from ``web/package-lock.json``).

Nothing in the package imports this room.
"""

from .config import TrainerConfig
from .server import create_app
from .session import Resources

__all__ = ["Resources", "TrainerConfig", "create_app"]
