"""Start the trainer: resources from files or the cache, and a uvicorn server that says when it is ready.

``build_resources`` loads (or, the first time, makes) what every session shares: the anatomy (meshed once and
cached), the agent's policy (``evaluation.defaults.default_policy``: the fast preset trained on the default
expert cohort, cached) and the expert cohort (``experts.generate.default_demos``, cached), plus the critic's
opinion when the policy carries its critic (research view only unless validated). ``serve`` runs uvicorn and
calls ``on_ready(url)`` once the socket is bound (the contract: one line
``hysteroguide trainer: http://127.0.0.1:P/?token=TOKEN``).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..anatomy import AnatomyParams
from .config import TrainerConfig
from .server import create_app
from .session import Resources

Report = Callable[[str, dict[str, Any]], None]


def build_resources(params: AnatomyParams, config: TrainerConfig, *, policy: Path | None = None,
                    experts: Path | None = None, progress: Report | None = None) -> Resources:
    """Everything a session needs; raises ``ValueError`` (policy, cohort) or ``RuntimeError`` (meshing) with a
    message naming the file."""
    import torch

    from ..agents.policy import PolicyError, load_critic, load_policy
    from ..anatomy import build_anatomy
    from ..evaluation.defaults import default_policy
    from ..experts.generate import default_demos
    from ..instructor import ExpertCohort
    from ..instructor.critic import CriticOpinion

    torch.set_num_threads(1)
    report = progress or (lambda stage, info: None)
    report("anatomy", {})
    anatomy = build_anatomy(params)
    if experts is None:
        experts = default_demos(params, progress=lambda ep: report("cohort", {"expert": ep.metadata.get("expert"),
                                                                             "trial": ep.metadata.get("trial")}))
    cohort = ExpertCohort.from_demos(experts)
    if policy is None:
        policy = default_policy(params, progress=report)
    agent = load_policy(policy)
    if (agent.obs_dim, agent.act_dim) != (12, 5):
        raise PolicyError(f"{policy}: trained for observations ({agent.obs_dim},) and actions ({agent.act_dim},); "
                          "the trainer's env has the paper's (12,) and (5,)")
    try:
        critic = CriticOpinion.from_demos(load_critic(policy), cohort, experts)
    except (PolicyError, ValueError) as exc:
        report("note", {"text": f"no critic opinion in the research view: {exc}"})
        critic = None
    return Resources(anatomy=anatomy, policy=agent, cohort=cohort, config=config, critic=critic)


class _Server:
    """uvicorn's server, which tells when its socket is bound (and on which port, for ``--port 0``)."""

    def __init__(self, app, config: TrainerConfig, on_ready: Callable[[str], None]) -> None:
        import uvicorn

        class _Uvicorn(uvicorn.Server):
            async def startup(self, sockets=None):
                await super().startup(sockets)
                if self.started:
                    port = self.servers[0].sockets[0].getsockname()[1] if self.servers else config.port
                    on_ready(trainer_url(config, port))

        self.server = _Uvicorn(uvicorn.Config(app, host=config.host, port=config.port, log_level="warning",
                                              ws_max_size=64 * 1024, lifespan="off", access_log=False))

    def run(self) -> None:
        asyncio.run(self.server.serve())


def trainer_url(config: TrainerConfig, port: int) -> str:
    host = "127.0.0.1" if config.host in ("127.0.0.1", "0.0.0.0", "localhost") else config.host
    return f"http://{host}:{port}/?token={config.token}"


def serve(resources: Resources, on_ready: Callable[[str], None]) -> None:
    """Serve the trainer until interrupted (Ctrl-C)."""
    _Server(create_app(resources), resources.config, on_ready).run()
