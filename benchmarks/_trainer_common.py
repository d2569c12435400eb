"""What the trainer benchmarks share: resources (the default anatomy from the cache, or a small one with a
scripted cohort), and the server in a thread on 127.0.0.1, on a free port."""

from __future__ import annotations

import threading
import time
from pathlib import Path

from hysteroguide.anatomy import AnatomyParams, build_anatomy

SMALL = AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)


def small_demos(root: Path) -> Path:
    """Two scripted (CentrelinePolicy) passages on the small anatomy, as a demo dataset (a stand-in cohort)."""
    from hysteroguide.datasets import DemoDataset
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.rollout import run_episode
    from hysteroguide.envs.scripted import CentrelinePolicy

    if not root.exists():
        env = CervicalPassageEnv(SMALL)
        rec = DemoDataset.create(root, env, algorithm_name="CentrelinePolicy").recorder(env)
        for seed in (1, 2):
            run_episode(rec, CentrelinePolicy(env.anatomy), seed)
    return root


def resources(config, *, small: bool, work: Path):
    """``small``: the small anatomy, the scripted agent and cohort; else the default anatomy with the cached
    default agent and cohort (``hysteroguide trainer`` makes them once)."""
    from hysteroguide.app import Resources
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    if small:
        anatomy = build_anatomy(SMALL)
        cohort = ExpertCohort.from_demos(small_demos(work / "small-demos"))
        return Resources(anatomy=anatomy, policy=CentrelinePolicy(anatomy), cohort=cohort, config=config)
    from hysteroguide.app.serve import build_resources
    from hysteroguide.evaluation.defaults import default_policy_path
    from hysteroguide.experts.generate import default_demos_root

    params = AnatomyParams()
    if not default_policy_path(params).is_file() or not default_demos_root(params).exists():
        raise SystemExit("the default agent or cohort is not cached yet: run 'hysteroguide trainer' once, or pass "
                         "--small")
    return build_resources(params, config)


def serve_in_thread(res):
    """Start the trainer's server in a thread; returns (app, url, stop)."""
    from hysteroguide.app import create_app
    from hysteroguide.app.serve import _Server

    app = create_app(res)
    urls: list[str] = []
    srv = _Server(app, res.config, urls.append)
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    t0 = time.monotonic()
    while not urls and time.monotonic() - t0 < 60:
        time.sleep(0.05)
    if not urls:
        raise SystemExit("the server did not start")

    def stop() -> None:
        srv.server.should_exit = True
        thread.join(timeout=10)

    return app, urls[0], stop
