"""Demonstration datasets: Minari compatibility, replay, crash safety and corrupt files (real small-anatomy runs)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hysteroguide.datasets import (
    DEFAULT_DATASET_ID,
    DatasetError,
    DemoDataset,
    EpisodeRecorder,
    RecordedEpisode,
    dataset_dir,
    load_demos,
)
from hysteroguide.envs.cervical_passage import CervicalPassageEnv
from hysteroguide.envs.scripted import CentrelinePolicy
from hysteroguide.trajectory import Trajectory

minari = pytest.importorskip("minari")
pytest.importorskip("h5py")

SEEDS = (11, 12)


def run_episode(env, policy, seed=None):
    obs, _ = env.reset(seed=seed)
    while True:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            return info


@pytest.fixture(scope="module")
def env(small_params):
    e = CervicalPassageEnv(small_params)
    yield e
    e.close()


@pytest.fixture(scope="module")
def recorded(env, tmp_path_factory):
    """Two CentrelinePolicy episodes recorded into a fresh dataset."""
    root = tmp_path_factory.mktemp("demos")
    ds = DemoDataset.create(root, env, algorithm_name="CentrelinePolicy")
    rec = ds.recorder(env, metadata={"expert": "centreline"})
    policy = CentrelinePolicy(env.unwrapped.anatomy)
    for trial, seed in enumerate(SEEDS):
        rec.episode_metadata["trial"] = trial
        run_episode(rec, policy, seed)
    assert rec.results == [[0], [1]]
    return root, ds


def test_minari_loads_the_dataset(recorded, monkeypatch):
    root, _ = recorded
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    assert DEFAULT_DATASET_ID in minari.list_local_datasets()
    data = minari.load_dataset(DEFAULT_DATASET_ID)
    assert data.total_episodes == 2
    meta = data.storage.metadata
    assert meta["author"] == {"hysteroguide synthetic cohort"}
    assert meta["max_episode_time_s"] == 20.0 and meta["max_episode_steps"] == 600
    assert data.spec.env_spec is not None and data.spec.env_spec.id == "hysteroguide/CervicalPassage-v0"
    assert "description" in meta
    demos = load_demos(root)
    assert len(demos) == 2
    for ep, demo in zip(data.iterate_episodes(), demos, strict=True):
        t = len(ep.rewards)
        assert t > 100
        assert ep.observations.shape == (t + 1, 12) and ep.actions.shape == (t, 5)
        assert ep.terminations.shape == ep.truncations.shape == (t,)
        np.testing.assert_array_equal(demo.observations, ep.observations)
        np.testing.assert_array_equal(demo.actions, ep.actions)
        np.testing.assert_array_equal(demo.rewards, ep.rewards)
        assert demo.outcome == "success" and bool(demo.terminations[-1])
        assert demo.infos["outcome"][-1] == "success" and len(demo.infos["checkpoint_index"]) == t + 1
    assert [m["seed"] for m in data.storage.get_episode_metadata([0, 1])] == list(SEEDS)
    assert [d.seed for d in demos] == list(SEEDS)
    assert [d.metadata for d in demos] == [{"expert": "centreline", "trial": 0}, {"expert": "centreline", "trial": 1}]
    tr = demos.transitions()
    n = demos.total_steps
    assert tr.observations.shape == tr.next_observations.shape == (n, 12) and tr.actions.shape == (n, 5)
    assert tr.rewards.shape == tr.terminations.shape == (n,) and int(tr.terminations.sum()) == 2
    np.testing.assert_array_equal(tr.next_observations[: demos[0].n_steps], demos[0].observations[1:])


def test_trajectories_match_episodes(recorded):
    root, _ = recorded
    demos = load_demos(root)
    for demo in demos:
        assert demo.trajectory_path == dataset_dir(root) / "trajectories" / f"episode_{demo.id:06d}.npz"
        traj = Trajectory.load(demo.trajectory_path)
        assert traj.outcome == demo.outcome
        assert traj.n_steps == 5 * demo.n_steps
        assert len(traj.actions) == demo.n_steps
        np.testing.assert_allclose(traj.actions, demo.actions, atol=0)
        assert traj.metadata["seed"] == demo.seed
        assert traj.metadata["dataset"]["episode_id"] == demo.id
    assert len(demos.trajectories()) == 2


def test_every_transition_replays(recorded, small_params):
    root, _ = recorded
    demos = load_demos(root)
    env = demos.make_env()
    assert env.base_anatomy == small_params
    for demo in demos:
        obs, _ = env.reset(seed=demo.seed)
        np.testing.assert_array_equal(obs, demo.observations[0])
        for t, action in enumerate(demo.actions):
            obs, reward, terminated, truncated, _ = env.step(action)
            np.testing.assert_array_equal(obs, demo.observations[t + 1], err_msg=f"episode {demo.id} step {t}")
            assert reward == demo.rewards[t]
            assert (terminated, truncated) == (demo.terminations[t], demo.truncations[t])
    env.close()


class Boom(RuntimeError):
    pass


def test_crash_mid_episode_leaves_a_readable_dataset(recorded, env, tmp_path, monkeypatch):
    import shutil

    root, _ = recorded
    shutil.copytree(root, tmp_path, dirs_exist_ok=True)  # the 2 episodes recorded above
    rec = DemoDataset(tmp_path).recorder(env)
    policy = CentrelinePolicy(env.unwrapped.anatomy)
    steps = {"n": 0}

    def crashing_policy(obs):
        steps["n"] += 1
        if steps["n"] == 50:
            raise Boom("policy crashed")
        return policy(obs)

    with pytest.raises(Boom):
        run_episode(rec, crashing_policy, 99)  # the 3rd episode
    assert rec.recording  # the partial episode is only in memory, and dropped on close
    rec.close()
    assert rec.n_dropped == 1 and not rec.recording and rec.results == []
    demos = load_demos(tmp_path)
    assert len(demos) == 2 and [d.seed for d in demos] == list(SEEDS)
    assert sorted(p.name for p in (dataset_dir(tmp_path) / "trajectories").iterdir()) == [
        "episode_000000.npz", "episode_000001.npz"]
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    assert minari.load_dataset(DEFAULT_DATASET_ID).total_episodes == 2
    leftovers = [p.name for p in dataset_dir(tmp_path).parent.iterdir() if p.name.startswith(".") and p.is_dir()]
    assert leftovers == []


def test_exception_out_of_step_drops_the_episode(env):
    sink: list[RecordedEpisode] = []
    rec = EpisodeRecorder(env, sink)
    rec.reset(seed=1)
    rec.step(np.zeros(5, dtype=np.float32))
    with pytest.raises(ValueError, match="NaN"):
        rec.step(np.full(5, np.nan, dtype=np.float32))
    assert not rec.recording and rec.n_dropped == 1 and sink == []


def test_failed_append_leaves_the_dataset_unchanged(recorded, env, tmp_path, monkeypatch):
    import shutil

    root, _ = recorded
    copy = tmp_path / "copy"
    shutil.copytree(root, copy)
    ds = DemoDataset(copy)
    demo = load_demos(copy)[0]
    episode = RecordedEpisode(seed=demo.seed, observations=demo.observations, actions=demo.actions,
                              rewards=demo.rewards, terminations=demo.terminations, truncations=demo.truncations)
    from hysteroguide.datasets import store

    def crash(*args, **kwargs):
        raise Boom("crash while writing")

    monkeypatch.setattr(store, "write_json", crash)  # dies after the HDF5 append, before the index is written
    with pytest.raises(Boom):
        ds.append(episode)
    monkeypatch.undo()
    assert len(load_demos(copy)) == 2
    assert ds.append([episode, episode]) == [2, 3]
    demos = load_demos(copy)
    assert len(demos) == 4 and demos[3].trajectory_path is None
    np.testing.assert_array_equal(demos[3].observations, demo.observations)


def test_truncated_data_file_is_named(recorded, tmp_path):
    import shutil

    root, _ = recorded
    copy = tmp_path / "copy"
    shutil.copytree(root, copy)
    h5 = dataset_dir(copy) / "data" / "main_data.hdf5"
    size = h5.stat().st_size
    with open(h5, "r+b") as fh:
        fh.truncate(size // 2)
    with pytest.raises(DatasetError) as err:
        load_demos(copy)
    msg = str(err.value)
    assert str(h5) in msg and "\n" not in msg


@pytest.mark.parametrize("victim", ["data/metadata.json", "episodes.json"])
def test_missing_or_corrupt_metadata_is_named(recorded, tmp_path, victim):
    import shutil

    root, _ = recorded
    copy = tmp_path / "copy"
    shutil.copytree(root, copy)
    file = dataset_dir(copy) / victim
    file.unlink()
    with pytest.raises(DatasetError, match="missing") as err:
        load_demos(copy)
    assert str(file) in str(err.value) and "\n" not in str(err.value)
    file.write_text('{"truncated": ')
    with pytest.raises(DatasetError, match="corrupt") as err:
        load_demos(copy)
    assert str(file) in str(err.value)


def test_bad_trajectory_and_missing_dataset(recorded, env, tmp_path):
    import shutil

    root, _ = recorded
    with pytest.raises(DatasetError, match="folder not found"):
        load_demos(tmp_path / "nothing")
    copy = tmp_path / "copy"
    shutil.copytree(root, copy)
    traj = dataset_dir(copy) / "trajectories" / "episode_000001.npz"
    traj.write_bytes(traj.read_bytes()[:100])
    demos = load_demos(copy)
    with pytest.raises(DatasetError) as err:
        demos[1].load_trajectory()
    assert str(traj) in str(err.value)
    traj.unlink()
    with pytest.raises(DatasetError, match="missing trajectory"):
        load_demos(copy)
    with pytest.raises(DatasetError, match="already exists"):
        DemoDataset.create(copy, env)
    index = json.loads((dataset_dir(copy) / "episodes.json").read_text())
    assert [e["outcome"] for e in index["episodes"]] == ["success", "success"]


def test_swap_without_renameat2_and_recovery(recorded, tmp_path, monkeypatch):
    import shutil

    from hysteroguide.datasets import _generations

    root, _ = recorded
    shutil.copytree(root, tmp_path, dirs_exist_ok=True)
    live = dataset_dir(tmp_path)
    demo = load_demos(tmp_path)[0]
    episode = RecordedEpisode(seed=demo.seed, observations=demo.observations, actions=demo.actions,
                              rewards=demo.rewards, terminations=demo.terminations, truncations=demo.truncations,
                              metadata={"note": "copy"})
    monkeypatch.setattr(_generations, "exchange", lambda a, b: False)  # the two-rename fallback
    assert DemoDataset(tmp_path).append(episode) == [2]
    assert len(load_demos(tmp_path)) == 3
    # a writer that died between the fallback's two renames: the live folder is gone, the old one is beside it
    live.rename(live.with_name(".experts-v0.old-dead"))
    (live.with_name(".experts-v0.tmp-dead") / "data").mkdir(parents=True)
    with pytest.raises(DatasetError, match="folder not found"):
        load_demos(tmp_path)
    assert len(DemoDataset(tmp_path)) == 3  # opening for writing rolls back to the last committed dataset
    assert load_demos(tmp_path)[2].metadata == {"note": "copy"}
    assert [p.name for p in live.parent.iterdir() if p.is_dir()] == ["experts-v0"]


def test_relabelled_rewards_equal_a_run_with_those_weights(recorded, small_params):
    """Relabelling from the recorded terms gives exactly the rewards the env pays with other weights (a sweep
    over the reward coefficients learns from relabelled demos)."""
    import dataclasses

    from hysteroguide.envs.config import RewardWeights

    root, _ = recorded
    demos = load_demos(root)
    same = demos.transitions(reward_weights=dataclasses.asdict(RewardWeights()))
    np.testing.assert_array_equal(same.rewards, demos.transitions().rewards)
    w = RewardWeights(checkpoint=50.0, force=8.0, time=0.025, distance=1.6)
    env = CervicalPassageEnv(small_params, reward_weights=w)
    policy = CentrelinePolicy(env.anatomy)
    rewards = []
    obs, _ = env.reset(seed=SEEDS[0])
    while True:
        obs, r, terminated, truncated, _ = env.step(policy(obs))
        rewards.append(r)
        if terminated or truncated:
            break
    new = demos.transitions(reward_weights=dataclasses.asdict(w))
    first = new.rewards[new.episode_ids == demos[0].id]
    np.testing.assert_allclose(first, rewards, rtol=1e-12, atol=1e-12)
    assert not np.allclose(first, same.rewards[same.episode_ids == demos[0].id])
    with pytest.raises(DatasetError, match="weights"):
        demos.transitions(reward_weights={"force": 1.0})


def test_a_relative_root_works(env, tmp_path, monkeypatch):
    """Minari mis-joined a relative data path ('demos generate --out demos' failed with a doubled path)."""
    monkeypatch.chdir(tmp_path)
    ds = DemoDataset.create("rel", env, algorithm_name="CentrelinePolicy")
    run_episode(ds.recorder(env), CentrelinePolicy(env.unwrapped.anatomy), 3)
    assert len(load_demos("rel")) == 1 and dataset_dir("rel").is_absolute()
