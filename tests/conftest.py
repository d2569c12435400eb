"""Shared fixtures: anatomies are meshed once per session into a private cache folder."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("HYSTEROGUIDE_CACHE", os.path.join(os.path.dirname(__file__), "..", ".cache", "tests"))
os.environ.setdefault("MPLBACKEND", "Agg")

from hysteroguide.anatomy import AnatomyParams, build_anatomy  # noqa: E402

SMALL_PARAMS = AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)


@pytest.fixture(scope="session")
def default_anatomy():
    return build_anatomy(AnatomyParams())


@pytest.fixture(scope="session")
def small_anatomy():
    """~500 tetrahedra and coarser surfaces: the same anatomy, fast enough for many runs."""
    return build_anatomy(SMALL_PARAMS)


@pytest.fixture(scope="session")
def small_params():
    return SMALL_PARAMS


@pytest.fixture(scope="session")
def small_demos(small_params, tmp_path_factory):
    """A demo dataset of two scripted (CentrelinePolicy) episodes on the small anatomy: (root, Demos)."""
    from hysteroguide.datasets import DemoDataset, load_demos
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv
    from hysteroguide.envs.rollout import run_episode
    from hysteroguide.envs.scripted import CentrelinePolicy

    root = tmp_path_factory.mktemp("small-demos")
    env = CervicalPassageEnv(small_params)
    rec = DemoDataset.create(root, env, algorithm_name="CentrelinePolicy").recorder(env)
    policy = CentrelinePolicy(env.anatomy)
    for seed in (1, 2):
        run_episode(rec, policy, seed)
    return root, load_demos(root)


@pytest.fixture(scope="session")
def gl():
    """The process's GL context; the tests that render skip (with the reason) only where EGL is unavailable."""
    from hysteroguide.render import RenderUnavailable, context

    try:
        return context.gl_context()
    except RenderUnavailable as exc:
        pytest.skip(f"EGL is unavailable here: {exc}")
