"""Is a critic calibrated? Its Q(s, a) on the agent's own recent episodes beside the discounted return those
episodes really earned (issue 13: why the paper preset did not learn).

:func:`calibrate` reads a run's ``checkpoint.pt`` (the networks and the replay buffer at the last checkpoint),
cuts the replay buffer into episodes (:func:`episodes_of`: a terminal flag, or a next observation that is not the
following step's observation, i.e. a time limit) and scores the last ``n_episodes``. For an episode that
terminated, the return-to-go G_t = sum_k gamma^k r_(t+k) (:func:`returns_to_go`) is exact; for one cut by the time
limit its tail is bootstrapped with the critic's own target value of the last next state (V_target for the paper's
variant, min Q_target at the policy's mean action for the modern one), so that G_t is not independent of the
critic and is reported apart. No environment is stepped.

The bias is Q - G averaged over steps: the overestimation that TD3 (Fujimoto et al. 2018) and SAC's two
Q-functions (Haarnoja et al. 2018, §4.2) are built against shows as a positive bias.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np


class CalibrationError(ValueError):
    """A run folder that cannot be scored (no or a damaged checkpoint, a replay buffer that wrapped around)."""


def episodes_of(obs: np.ndarray, next_obs: np.ndarray, done: np.ndarray) -> list[tuple[int, int, bool]]:
    """(start, stop, terminated) of each episode in a replay buffer written in order (no wrap-around). The last
    row ends an episode: the trainer checkpoints between episodes."""
    out, start = [], 0
    for i in range(len(obs)):
        last = i == len(obs) - 1
        if last or bool(done[i]) or not np.array_equal(next_obs[i], obs[i + 1]):
            out.append((start, i + 1, bool(done[i])))
            start = i + 1
    return out


def returns_to_go(rew: np.ndarray, gamma: float, tail: float = 0.0) -> np.ndarray:
    """G_t = r_t + gamma r_(t+1) + ... + gamma^(T-t) tail for each t of one episode."""
    g, out = float(tail), np.empty(len(rew))
    for t in range(len(rew) - 1, -1, -1):
        g = float(rew[t]) + gamma * g
        out[t] = g
    return out


def _score(agent, obs, act, rew, nxt, segments, gamma: float) -> dict[str, list[dict[str, float]]]:
    import torch

    rows: dict[str, list[dict[str, float]]] = {"terminated": [], "time_limit": []}
    with torch.no_grad():
        for a, b, term in segments:
            q = agent.q(torch.as_tensor(obs[a:b]), torch.as_tensor(act[a:b])).min(0).values.numpy()
            tail = 0.0
            if not term:
                last = torch.as_tensor(nxt[b - 1:b])
                tail = float(agent.target(last)[0]) if agent.v is not None else \
                    float(agent.target(last, agent.policy.deterministic(last)).min(0).values[0])
            g = returns_to_go(rew[a:b], gamma, tail)
            rows["terminated" if term else "time_limit"].append(
                {"steps": b - a, "q_mean": float(q.mean()), "g_mean": float(g.mean()), "q0": float(q[0]),
                 "g0": float(g[0]), "return": float(rew[a:b].sum())})
    return rows


def _summary(rs: list[dict[str, float]]) -> dict[str, float]:
    w = np.array([r["steps"] for r in rs], float)
    qm, gm = np.array([r["q_mean"] for r in rs]), np.array([r["g_mean"] for r in rs])
    return {"episodes": len(rs), "q_mean": float(np.average(qm, weights=w)), "g_mean": float(np.average(gm, weights=w)),
            "bias": float(np.average(qm - gm, weights=w)),
            "q0_median": float(np.median([r["q0"] for r in rs])), "g0_median": float(np.median([r["g0"] for r in rs])),
            "return_median": float(np.median([r["return"] for r in rs]))}


def calibrate(run: str | Path, n_episodes: int = 50, demos: Any = None) -> dict[str, Any]:
    """The critic of ``run``'s last checkpoint against the returns of its last ``n_episodes`` whole episodes, by
    how they ended (``kinds["terminated"]``, ``kinds["time_limit"]``); with ``demos`` (a
    :class:`~hysteroguide.datasets.demos.Transitions` with the rewards the run learned from) also on the expert episodes
    (``kinds["experts"]``: every one, terminated or not)."""
    from ..agents import SAC, TrainingError, load_checkpoint
    from ..agents.config import config_from_dict

    run = Path(run)
    path = run / "checkpoint.pt"
    if not path.is_file():
        raise CalibrationError(f"{path}: no checkpoint (a training run folder is needed)")
    if n_episodes < 1:
        raise CalibrationError(f"n_episodes={n_episodes} must be at least 1")
    try:
        ck = load_checkpoint(path)
    except TrainingError as exc:  # a damaged or foreign file: one line, as the other bad inputs
        raise CalibrationError(str(exc)) from None
    cfg = config_from_dict(ck["config"])
    if cfg.sac.observation != "paper":
        raise CalibrationError(f"{path}: sac.observation={cfg.sac.observation!r}; only the paper state is scored")
    rb = ck["replay"]
    if int(rb["size"]) >= int(rb["capacity"]):
        raise CalibrationError(f"{path}: the replay buffer has wrapped around; its episodes cannot be cut in order")
    obs, act, nxt = rb["obs"].numpy(), rb["act"].numpy(), rb["next_obs"].numpy()
    rew, done = rb["rew"].numpy().astype(float), rb["done"].numpy().astype(bool)
    agent = SAC(obs.shape[1], act.shape[1], cfg.sac, seed=0)
    agent.load_state_dict(ck["agent"])
    gamma = cfg.sac.gamma
    rows = _score(agent, obs, act, rew, nxt, episodes_of(obs, nxt, done)[-n_episodes:], gamma)
    out: dict[str, Any] = {"run": str(run), "episode": int(ck["episode"]), "variant": cfg.sac.variant,
                           "n_critics": cfg.sac.n_critics, "layer_norm": cfg.sac.layer_norm, "gamma": gamma,
                           "kinds": {kind: _summary(rs) for kind, rs in rows.items() if rs}}
    if demos is not None:
        ids = np.asarray(demos.episode_ids)
        cuts = np.flatnonzero(np.diff(ids)) + 1
        starts, stops = np.r_[0, cuts], np.r_[cuts, len(ids)]
        segs = [(int(a), int(b), bool(demos.terminations[b - 1])) for a, b in zip(starts, stops, strict=True)]
        d = _score(agent, demos.observations.astype(np.float32), demos.actions.astype(np.float32),
                   np.asarray(demos.rewards, float), demos.next_observations.astype(np.float32), segs, gamma)
        out["kinds"]["experts"] = _summary(d["terminated"] + d["time_limit"])
    return out


__all__ = ["CalibrationError", "calibrate", "episodes_of", "returns_to_go"]
