"""Parallel rollouts (issue 17): expert trials and evaluation episodes as Ray tasks or in a process pool give the
serial run's episodes, and ``--address`` without Ray is a one-line error."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from hysteroguide.agents.networks import TanhGaussianPolicy
from hysteroguide.agents.policy import load_policy, save_policy
from hysteroguide.cli import app
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.config import EnvConfig
from hysteroguide.envs.rollout import run_episode
from hysteroguide.envs.settings import env_from_settings, env_settings
from hysteroguide.evaluation.run import evaluate_policy
from hysteroguide.experiments import _ray
from hysteroguide.experiments.rollouts import ray_mapper
from hysteroguide.experts.trials import run_cohort

runner = CliRunner()
SMALL = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
         "--set", "target_visual_faces=4000"]
EPISODES, EVAL_SEED, COHORT_SEED = 4, 3, 5


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def table(data) -> str:
    """JSON text of metrics, NaN included (exact floats: the shortest repr that round-trips)."""
    return json.dumps(data, sort_keys=True, default=float)


def assert_same_trajectory(a, b) -> None:
    assert a.outcome == b.outcome and a.metadata == b.metadata
    for name, arr in a.arrays().items():
        np.testing.assert_array_equal(arr, b.arrays()[name], err_msg=name)


def assert_same_evaluation(a, b) -> None:
    assert a.seeds == b.seeds
    for oa, ob in zip(a.outcomes, b.outcomes, strict=True):
        assert (oa.total_reward, oa.n_steps, oa.outcome) == (ob.total_reward, ob.n_steps, ob.outcome)
        assert_same_trajectory(oa.trajectory, ob.trajectory)
    for ma, mb in zip(a.metrics, b.metrics, strict=True):
        np.testing.assert_equal(ma.as_dict(), mb.as_dict())  # exactly, NaN (t_e of a failure) equal to NaN


def follower(gain: float = 5.0) -> TanhGaussianPolicy:
    """An actor set by hand: translate along the observed target vector (obs 6:9), plus small fixed weights; it
    presses on the canal (F_max ~9 N) and reaches the cavity in ~54 steps on the small anatomy."""
    torch.manual_seed(0)
    net = TanhGaussianPolicy(12, 5, (16, 16))
    with torch.no_grad():
        l1, l2, head = net.trunk[0], net.trunk[2], net.head
        for layer in (l1, l2, head):
            layer.weight.mul_(0.05)
            layer.bias.zero_()
        l1.weight[:6] = 0.0
        l2.weight[:6] = 0.0
        l2.weight[:6, :6] = torch.eye(6)
        head.weight[:3] = 0.0
        for j in range(3):  # relu(+x) and relu(-x) units carry the target vector through
            l1.weight[2 * j, 6 + j], l1.weight[2 * j + 1, 6 + j] = 1.0, -1.0
            head.weight[j, 2 * j], head.weight[j, 2 * j + 1] = gain, -gain
    return net


@pytest.fixture(scope="module")
def policy_file(small_params, tmp_path_factory):
    """The :func:`follower` actor for a 3 s episode limit on the small anatomy."""
    env = CervicalPassageEnv(small_params, config=EnvConfig(max_episode_time_s=3.0))
    path = tmp_path_factory.mktemp("policy") / "policy.pt"
    return save_policy(path, follower(), obs_dim=12, act_dim=5, hidden_sizes=(16, 16), log_std_bounds=(-20.0, 2.0),
                       env_settings=env_settings(env))


@pytest.fixture(scope="module")
def serial_eval(policy_file):
    pol = load_policy(policy_file)
    return evaluate_policy(pol, env_from_settings(pol.env_settings), EPISODES, seed=EVAL_SEED)


@pytest.fixture(scope="module")
def serial_cohort(small_params):
    return run_cohort(small_params, 1, 2, COHORT_SEED, workers=1)


@pytest.fixture(scope="module")
def ray_instance():
    if not _ray.ray_available():
        pytest.skip("Ray is not installed (the ray extra): the Ray rollouts are not tested")
    with _ray.connect("local", num_cpus=2) as conn:
        yield conn


def test_a_fresh_env_gives_the_same_episode_as_a_reused_one(policy_file, serial_eval):
    """Each episode starts with a seeded reset: the last serial episode (its env had run three before) again on
    a new env."""
    pol = load_policy(policy_file)
    assert len({o.total_reward for o in serial_eval.outcomes}) == EPISODES  # the seeds differ ...
    assert all(o.max_force_n > 1.0 for o in serial_eval.outcomes)  # ... and the tissue is deformed
    fresh = run_episode(env_from_settings(pol.env_settings), pol, serial_eval.seeds[-1])
    assert fresh.total_reward == serial_eval.outcomes[-1].total_reward
    assert_same_trajectory(fresh.trajectory, serial_eval.outcomes[-1].trajectory)


def test_play_on_a_process_pool_equals_the_serial_run(policy_file, serial_eval, tmp_path):
    """Runs before Ray is started in this process (the pool forks it)."""
    res = invoke("play", "--policy", policy_file, "--episodes", EPISODES, "--seed", EVAL_SEED, "--workers", 2,
                 "--json", tmp_path / "p.json")
    assert res.exit_code == 0, res.output
    assert table(json.loads((tmp_path / "p.json").read_text())["episodes"]) == table(serial_eval.episodes_table())


def test_address_without_ray_is_a_one_line_error(policy_file, tmp_path, monkeypatch):
    def missing():
        raise _ray.RayUnavailable(f"Ray is not installed (ray): {_ray.INSTALL_HINT}")

    monkeypatch.setattr(_ray, "ray_module", missing)
    for args in (["demos", "generate", "--experts", 1, "--trials", 1, "--out", tmp_path / "d"],
                 ["evaluate", "--policy", policy_file, "--out", tmp_path / "e"],
                 ["play", "--policy", policy_file, "--workers", 2]):
        res = invoke(*args, "--address", "local", *SMALL)
        assert res.exit_code == 2, res.output
        assert len(res.output.strip().splitlines()) == 1 and "pip install 'hysteroguide[ray]'" in res.output
    assert not (tmp_path / "d").exists() and not (tmp_path / "e").exists()
    res = invoke("play", "--policy", policy_file, "--workers", 2, "--video", tmp_path / "v.gif")
    assert res.exit_code == 2 and "--video" in res.output


def test_cohort_on_ray_equals_the_serial_cohort(ray_instance, small_params, serial_cohort):
    finished = []
    parallel = run_cohort(small_params, 1, 2, COHORT_SEED, mapper=ray_mapper(2), progress=finished.append)
    assert len(finished) == 2 and len(parallel) == len(serial_cohort) == 2
    for a, b in zip(serial_cohort, parallel, strict=True):
        assert a.metadata == b.metadata and a.seed == b.seed
        for name in ("observations", "actions", "rewards", "terminations", "truncations"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
        assert_same_trajectory(a.trajectory, b.trajectory)


def test_demos_generate_on_ray_writes_the_serial_cohort(ray_instance, serial_cohort, tmp_path):
    from hysteroguide.datasets import load_demos

    out = tmp_path / "demos"
    res = invoke("demos", "generate", "--experts", 1, "--trials", 2, "--seed", COHORT_SEED, "--out", out,
                 "--address", "local", "--workers", 2, *SMALL)
    assert res.exit_code == 0, res.output
    demos = load_demos(out)
    assert len(demos) == 2
    for stored, ep in zip(demos, serial_cohort, strict=True):
        assert stored.seed == ep.seed and stored.metadata["trial"] == ep.metadata["trial"]
        np.testing.assert_array_equal(stored.actions, ep.actions.astype(stored.actions.dtype))
        np.testing.assert_array_equal(stored.rewards, ep.rewards)


def test_evaluation_on_ray_equals_the_serial_evaluation(ray_instance, policy_file, serial_eval):
    pol = load_policy(policy_file)
    ticks = []
    parallel = evaluate_policy(pol, env_from_settings(pol.env_settings), EPISODES, seed=EVAL_SEED,
                               mapper=ray_mapper(2), progress=lambda i, o: ticks.append(i))
    assert ticks == list(range(1, EPISODES + 1))
    assert_same_evaluation(serial_eval, parallel)
    assert table(parallel.summary()) == table(serial_eval.summary())


def test_evaluate_cli_on_ray_writes_the_serial_episodes(ray_instance, policy_file, serial_eval, tmp_path):
    res = invoke("evaluate", "--policy", policy_file, "--out", tmp_path / "ev", "--episodes", EPISODES,
                 "--seed", EVAL_SEED, "--address", "local", "--workers", 2)
    assert res.exit_code == 0, res.output
    assert table(json.loads((tmp_path / "ev" / "episodes.json").read_text())) == table(serial_eval.episodes_table())


def test_instructor_study_on_ray_gives_the_serial_attempts(ray_instance, small_demos, policy_file, tmp_path):
    """`instructor evaluate --address`: the novices' attempts as Ray tasks equal those of one local process."""
    root, _ = small_demos
    rows = {}
    for name, extra in (("serial", ["--workers", 1]), ("ray", ["--address", "local", "--workers", 2])):
        res = invoke("instructor", "evaluate", "--out", tmp_path / name, "--novices", 1, "--policy", policy_file,
                     "--experts", root, "--trial-limit-s", 0.7, *extra)
        assert res.exit_code == 0, res.output
        data = json.loads((tmp_path / name / "results.json").read_text())
        rows[name] = data["attempts"]
    assert len(rows["serial"]) == 6 and table(rows["ray"]) == table(rows["serial"])
