"""`TrainerConfig`: where the web trainer listens, what it accepts from a page, and where it writes.

Every limit a client meets is here, so the security tests and the docs read one place.
"""

from __future__ import annotations

import math
import secrets
from dataclasses import dataclass, field
from pathlib import Path

LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1")


def new_token() -> str:
    """A random session token (128 bits, URL-safe)."""
    return secrets.token_urlsafe(16)


@dataclass(frozen=True)
class TrainerConfig:
    data_dir: Path  # trainee attempts (one Minari dataset per trainee) and their assessments; nothing else is written
    host: str = "127.0.0.1"  # loopback by default (house rule); 0.0.0.0 only when the user asks, with a warning
    port: int = 8000  # 0: any free port (the printed URL names the one bound)
    token: str = field(default_factory=new_token)
    max_message_bytes: int = 4096  # a client message above this closes its connection (code 1009)
    max_messages_per_s: float = 200.0  # per connection, token bucket (60 Hz input + acks at 50 Hz is ~110/s)
    burst_messages: int = 100
    max_active_trials: int = 2  # trials simulated at once (each holds a core in real time); more are refused
    send_window: int = 2  # frames sent and not yet acknowledged (the worker acks on receipt; stack-notes.md)
    input_timeout_s: float = 0.5  # no input message for this long: the command falls back to zero (dead man)
    max_trainee_name: int = 40

    def __post_init__(self) -> None:
        object.__setattr__(self, "data_dir", Path(self.data_dir))
        if not isinstance(self.port, int) or not 0 <= self.port <= 65535:
            raise ValueError(f"port={self.port!r} must be an integer in 0..65535")
        if not self.token or len(self.token) < 16:
            raise ValueError("token must be at least 16 characters")
        for name in ("max_message_bytes", "burst_messages", "max_active_trials", "send_window", "max_trainee_name"):
            if not isinstance(getattr(self, name), int) or getattr(self, name) < 1:
                raise ValueError(f"TrainerConfig.{name}={getattr(self, name)!r} must be an integer >= 1")
        for name in ("max_messages_per_s", "input_timeout_s"):
            v = getattr(self, name)
            if not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
                raise ValueError(f"TrainerConfig.{name}={v!r} must be a finite number > 0")

    @property
    def loopback(self) -> bool:
        return self.host in LOOPBACK_HOSTS

    def host_allowed(self, host_header: str | None) -> bool:
        """Whether a request's ``Host`` header names this server: on loopback only a loopback name (a page from
        another site that re-points its DNS name at 127.0.0.1 is refused: DNS rebinding); bound to another
        address, any name (the token and the same-origin check still hold)."""
        if not host_header:
            return False
        name = host_header.rsplit(":", 1)[0] if not host_header.startswith("[") else host_header.split("]")[0] + "]"
        if self.loopback:
            return name in ("127.0.0.1", "localhost", "[::1]")
        return True
