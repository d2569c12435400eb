"""What the trainer benchmarks share: resources (the default anatomy from the cache, or a small one with a
scripted cohort), and the server in a thread on 127.0.0.1, on a free port."""

from __future__ import annotations

import threading
import time
from pathlib import Path

from hysteroguide.anatomy import AnatomyParams, build_anatomy

SMALL = AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)


def small_demos(root: Path, params: AnatomyParams = SMALL) -> Path:
    """Two scripted (CentrelinePolicy) passages on ``params`` (default: the small anatomy), as a demo dataset (a
    stand-in cohort)."""
    from hysteroguide.datasets import DemoDataset
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.rollout import run_episode
    from hysteroguide.envs.scripted import CentrelinePolicy

    if not root.exists():
        env = CervicalPassageEnv(params)
        rec = DemoDataset.create(root, env, algorithm_name="CentrelinePolicy").recorder(env)
        for seed in (1, 2):
            run_episode(rec, CentrelinePolicy(env.anatomy), seed)
    return root


def resources(config, *, small: bool, work: Path):
    """(resources, what they are). ``small``: the small anatomy with a scripted agent and a scripted stand-in
    cohort. Else the default anatomy with the cached default agent and cohort (``hysteroguide trainer`` makes
    them once), or, while those are not cached, the same scripted stand-ins on the default anatomy (the server's
    and the page's costs do not depend on the agent)."""
    from hysteroguide.app import Resources
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    params = SMALL if small else AnatomyParams()
    if not small:
        from hysteroguide.app.serve import build_resources
        from hysteroguide.evaluation.defaults import default_policy_path
        from hysteroguide.experts.generate import default_demos_root

        if default_policy_path(params).is_file() and default_demos_root(params).exists():
            return build_resources(params, config), "default anatomy, cached agent and cohort"
    anatomy = build_anatomy(params)
    cohort = ExpertCohort.from_demos(small_demos(work / "stand-in-demos", params))
    what = f"{'small' if small else 'default'} anatomy, scripted agent and stand-in cohort"
    return Resources(anatomy=anatomy, policy=CentrelinePolicy(anatomy), cohort=cohort, config=config), what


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
