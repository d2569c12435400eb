"""The critic's opinion: the trained agent's advantage of the person's action, normalised against the expert cohort,
with an out-of-distribution gate (``shared/reference/instructor-evidence.md`` §4.4, "Secondary: the critic score").

For a step with observation s and the person's action a (both as the env sees them):

- **advantage** A = Q̂(s, a) − Q̂(s, μ(s)), Q̂ = min_k Q_k over the critic's members (min(Q₁, Q₂) for the twin
  critics of the ``fast`` preset) and μ(s) the deterministic action of the actor trained with this critic (§4.4).
  A = 0 when the person does what the agent would; it is in the reward's units (a soft return, §2.2: it carries
  the reward designer's values -- time is penalised -- and not the experts').
- **z**: the percentile (0-100) of A among the advantages of the expert cohort's own steps (their recorded
  actions) in the same canal-depth bin -- the expert reference's 2 mm bins (:class:`~.reference.ExpertReference`),
  widened to neighbouring bins below ``min_bin_samples`` as the expert-band score is (§4.4).
- **OOD gate** ("no opinion", §4.4 and §2.1: Q is unreliable on state-action pairs absent from its training data,
  Fujimoto et al. 2019), on when either
  - the distance from s to the nearest agent-or-expert state (observations normalised by that data's per-feature
    mean and SD; a k-d tree, ``scipy.spatial.cKDTree``) exceeds the P99 of the same distance measured on that data
    itself, or
  - the critics' disagreement |Q₁ − Q₂| at (s, a) exceeds its P99 on the expert cohort's steps.

The agent states are the agent's own replay-buffer observations saved with the critic
(:class:`~hysteroguide.agents.policy.PolicyCritic`); the expert states and actions are the cohort's demonstration
transitions.

Departures from §4.4, and why:

- *The data's own P99 is measured leave-episodes-out*: each reference state's distance to the nearest state of
  the other episodes (``distance_folds`` folds: expert trials by episode, the agent's buffer in contiguous blocks,
  which keep its episodes together). In-sample, a state's nearest neighbour is its own trial's previous step at
  30 Hz, so that P99 would be the step length and gate nearly every state of a new attempt, expert or not.
- *One critic* (the paper's variant: one Q with V): Q̂ = Q₁ and the disagreement gate does not exist; ``gates``
  says so. With more than two members the disagreement is their range (max − min).
- The soft-baseline alternative of §4.4 (mean of Q̂ − α log π over 16 samples) is not used: the deterministic
  baseline is what the direction cue shows and needs no random draws (guidance stays deterministic).
- The critic sees privileged state (§2.3): the target vector to the next checkpoint is in the observation.

Whether the opinion may be shown to trainees is decided by the validation tests of §4.4
(``benchmarks/critic_validation.py``): :class:`CriticValidation` reads its results file, and the opinion counts as
validated only when every test passed *for this critic* (the file names the critic's weight fingerprint). By
default the opinion reads the checkout's committed results, ``docs/critic-validation.json`` (absent from an
installed wheel: then it is not validated); pass ``validation=`` another file's verdict, or None for never.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from ..agents.policy import PolicyCritic
from ..anatomy import Anatomy
from ..envs.cervical_passage import CM
from .cohort import ExpertCohort
from .reference import MIN_BIN_SAMPLES, ExpertReference

PROJECT_CHUNK = 2048  # points per call of the centreline projection (it builds a points x 600 table)
VALIDATION_FILE = Path(__file__).resolve().parents[3] / "docs" / "critic-validation.json"  # in a checkout
_DEFAULT = "default"


@dataclass(frozen=True)
class CriticConfig:
    distance_percentile: float = 99.0  # gate when farther from the agent/expert states than their own P99 (§4.4) [E]
    disagreement_percentile: float = 99.0  # gate when |Q1 - Q2| exceeds its P99 on expert steps (§4.4) [E]
    distance_folds: int = 10  # leave-episodes-out folds for the data's own distances (see the module doc) [E]
    min_bin_samples: int = MIN_BIN_SAMPLES  # expert advantages per depth bin before pooling neighbours, as the
    # expert-band score (reference.py) [E]
    std_floor: float = 1e-6  # features with a smaller SD in the reference data (roll, always 0) are left out

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v <= 0:
                raise ValueError(f"CriticConfig.{f.name}={v!r} must be a finite number > 0")
        for name in ("distance_percentile", "disagreement_percentile"):
            if not 0 < getattr(self, name) < 100:
                raise ValueError(f"CriticConfig.{name}={getattr(self, name)} must be in (0, 100)")
        if not isinstance(self.distance_folds, int) or self.distance_folds < 2:
            raise ValueError(f"CriticConfig.distance_folds={self.distance_folds!r} must be an integer >= 2")
        if not isinstance(self.min_bin_samples, int):
            raise ValueError(f"CriticConfig.min_bin_samples={self.min_bin_samples!r} must be an integer")


@dataclass(frozen=True)
class CriticStep:
    """The critic's opinion of one step. ``gated``: "no opinion" (the page shows it grey); ``advantage`` and ``z``
    are still given (the research view shows them), ``reason`` says which gate fired."""

    advantage: float  # A = Q^(s, a_person) - Q^(s, mu(s)), reward units
    z: float  # percentile of A among the expert cohort's steps at this depth, 0-100
    gated: bool
    reason: str | None
    distance: float  # normalised distance to the nearest agent-or-expert state
    disagreement: float  # |Q1 - Q2| at (s, a_person) (0 with one critic)


@dataclass(frozen=True)
class CriticBatch:
    """The opinion of many steps at once (the validation's and the benchmarks' form), one entry per step."""

    advantage: np.ndarray
    z: np.ndarray
    distance: np.ndarray
    disagreement: np.ndarray
    far: np.ndarray  # bool: the distance gate fired
    disagree: np.ndarray  # bool: the disagreement gate fired
    depth_mm: np.ndarray

    @property
    def gated(self) -> np.ndarray:
        return self.far | self.disagree


@dataclass(frozen=True)
class CriticValidation:
    """What ``benchmarks/critic_validation.py --json FILE`` concluded: every §4.4 test passed or not, for which
    critic (its weight fingerprint)."""

    passed: bool
    fingerprint: str
    tests: dict[str, bool]
    path: str = ""

    @classmethod
    def read(cls, path: str | Path) -> CriticValidation:
        path = Path(path)
        try:
            data = json.loads(path.read_text())
            tests = {str(k): bool(v["passed"]) for k, v in data["tests"].items()}
            return cls(bool(data["passed"]) and all(tests.values()) and len(tests) == 5,
                       str(data["critic_fingerprint"]), tests, str(path))
        except FileNotFoundError:
            raise ValueError(f"{path}: critic validation results not found") from None
        except (OSError, json.JSONDecodeError, KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f"{path}: not a critic validation results file ({type(exc).__name__})") from None

    def applies_to(self, critic: PolicyCritic) -> bool:
        return self.fingerprint == critic.fingerprint()

    @classmethod
    def committed(cls) -> CriticValidation | None:
        """The checkout's ``docs/critic-validation.json``, or None when there is none (or it is unreadable)."""
        try:
            return cls.read(VALIDATION_FILE)
        except ValueError:
            return None


def depth_of(anatomy: Anatomy, obs: np.ndarray) -> np.ndarray:
    """Canal depth (mm, arc length along the centreline) of the tip of each observation."""
    tip = np.asarray(obs, dtype=np.float64).reshape(-1, obs.shape[-1])[:, :3] * CM
    out = np.empty(len(tip))
    for i in range(0, len(tip), PROJECT_CHUNK):
        out[i:i + PROJECT_CHUNK] = anatomy.geometry.project(tip[i:i + PROJECT_CHUNK])[0] * 1e3
    return out


class CriticOpinion:
    """The critic's opinion of a person's steps (see the module doc), from a critic and the expert cohort.

    ``expert_obs`` / ``expert_actions`` / ``expert_episodes``: the cohort's demonstration transitions (one row per
    step; the episode id of each). ``validation``: the validation verdict (default: the checkout's committed
    one, see the module doc), or None (never validated).
    """

    def __init__(self, critic: PolicyCritic, anatomy: Anatomy, reference: ExpertReference, expert_obs: np.ndarray,
                 expert_actions: np.ndarray, expert_episodes: np.ndarray, *, config: CriticConfig | None = None,
                 validation: CriticValidation | None | str = _DEFAULT) -> None:
        self.critic = critic
        self.anatomy = anatomy
        self.config = c = config or CriticConfig()
        obs = np.asarray(expert_obs, dtype=np.float32)
        act = np.clip(np.asarray(expert_actions, dtype=np.float32), -1.0, 1.0)
        episodes = np.asarray(expert_episodes).reshape(-1)
        if len(obs) == 0 or len(obs) != len(act) or len(obs) != len(episodes):
            raise ValueError(f"the expert transitions must be non-empty and of equal length (observations "
                             f"{len(obs)}, actions {len(act)}, episode ids {len(episodes)})")
        self.edges_mm = np.asarray(reference.edges_mm, dtype=float)
        # the experts' own advantages, per depth bin
        adv, spread = self._advantage(obs, act)
        self.expert_advantage = adv
        self.expert_episodes = episodes
        self.expert_bins = self._bins(depth_of(anatomy, obs))
        self._pooled = [self._pool(b, None) for b in range(len(self.edges_mm) - 1)]
        # the disagreement gate
        self.gates = ("distance", "disagreement") if critic.members >= 2 else ("distance",)
        self.disagreement_threshold = (float(np.percentile(spread, c.disagreement_percentile))
                                       if critic.members >= 2 else math.inf)
        # the distance gate: normalised observations of the agent and expert states
        agent = np.asarray(critic.agent_states, dtype=np.float64).reshape(-1, obs.shape[1])
        states = np.concatenate([agent, obs.astype(np.float64)])
        self._mean = states.mean(0)
        sd = states.std(0)
        self._keep = sd > c.std_floor
        self._scale = np.where(self._keep, sd, 1.0)
        x = self._normalise(states)
        k = c.distance_folds
        agent_fold = (np.arange(len(agent)) * k) // max(len(agent), 1)
        expert_fold = np.unique(episodes, return_inverse=True)[1].reshape(-1) % k
        folds = np.concatenate([agent_fold, expert_fold])
        own = np.full(len(x), np.nan)
        for f in np.unique(folds):
            inside = folds == f
            if inside.all():
                break
            own[inside] = cKDTree(x[~inside]).query(x[inside], k=1)[0]
        if np.isnan(own).any():
            raise ValueError("the critic's opinion needs agent or expert states from at least two episodes")
        self.reference_distances = own
        self.distance_threshold = float(np.percentile(own, c.distance_percentile))
        self._tree = cKDTree(x)
        self.n_agent_states, self.n_expert_states = len(agent), len(obs)
        if isinstance(validation, str):  # the default: the committed verdict
            validation = CriticValidation.committed()
        self.validation = validation
        self.validated = bool(validation is not None and validation.passed and validation.applies_to(critic))

    @classmethod
    def from_demos(cls, critic: PolicyCritic, cohort: ExpertCohort, demos_root: str | Path, *,
                   config: CriticConfig | None = None,
                   validation: CriticValidation | None | str = _DEFAULT) -> CriticOpinion:
        """The opinion against the cohort of a demonstration dataset folder (the one ``cohort`` was read from)."""
        from ..datasets import load_demos

        tr = load_demos(demos_root).transitions()
        return cls(critic, cohort.anatomy, cohort.reference, tr.observations, tr.actions, tr.episode_ids,
                   config=config, validation=validation)

    # --- the pieces ------------------------------------------------------------------------------------------
    def _advantage(self, obs: np.ndarray, act: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A = Q^(s, a) - Q^(s, mu(s)) and the members' spread at (s, a), in one forward pass of the critic."""
        n = len(obs)
        mu = self.critic.mu(obs)
        q = self.critic.q_values(np.concatenate([obs, obs]), np.concatenate([act, mu]))  # (members, 2n)
        q_hat = q.min(0)
        spread = q[:, :n].max(0) - q[:, :n].min(0)
        return q_hat[:n] - q_hat[n:], spread

    def _bins(self, depth_mm: np.ndarray) -> np.ndarray:
        return np.clip(np.digitize(depth_mm, self.edges_mm) - 1, 0, len(self.edges_mm) - 2)

    def _pool(self, b: int, exclude_episode: int | None) -> np.ndarray:
        """The expert advantages of bin ``b``, widened symmetrically until ``min_bin_samples`` (sorted)."""
        bins, adv = self.expert_bins, self.expert_advantage
        if exclude_episode is not None:
            keep = self.expert_episodes != exclude_episode
            bins, adv = bins[keep], adv[keep]
        nb = len(self.edges_mm) - 1
        for width in range(nb):
            lo, hi = max(0, b - width), min(nb, b + width + 1)
            inside = (bins >= lo) & (bins < hi)
            if inside.sum() >= self.config.min_bin_samples or (lo == 0 and hi == nb):
                return np.sort(adv[inside])
        return np.sort(adv)

    def _normalise(self, obs: np.ndarray) -> np.ndarray:
        return ((np.asarray(obs, dtype=np.float64) - self._mean) / self._scale)[:, self._keep]

    def expert_percentile(self, advantage: np.ndarray, depth_mm: np.ndarray,
                          exclude_episode: int | None = None) -> np.ndarray:
        """Percentile (0-100) of each advantage among the expert steps in its depth bin; ``exclude_episode``
        leaves one expert trial out of the reference (to score that trial as a new attempt)."""
        a = np.asarray(advantage, dtype=float).reshape(-1)
        bins = self._bins(np.asarray(depth_mm, dtype=float).reshape(-1))
        z = np.empty(len(a))
        for b in np.unique(bins):
            ref = self._pooled[b] if exclude_episode is None else self._pool(int(b), exclude_episode)
            sel = bins == b
            z[sel] = (100.0 * np.searchsorted(ref, a[sel], side="right") / len(ref)) if len(ref) else 50.0
        return z

    # --- the opinion -----------------------------------------------------------------------------------------
    def evaluate(self, obs: np.ndarray, actions: np.ndarray, depth_mm: np.ndarray | None = None, *,
                 exclude_episode: int | None = None) -> CriticBatch:
        """The opinion of every step (observations (N, 12), the person's actions (N, 5))."""
        o = np.asarray(obs, dtype=np.float32).reshape(-1, self._mean.shape[0])
        a = np.clip(np.asarray(actions, dtype=np.float32).reshape(len(o), -1), -1.0, 1.0)
        depth = depth_of(self.anatomy, o) if depth_mm is None else np.asarray(depth_mm, dtype=float).reshape(-1)
        adv, spread = self._advantage(o, a)
        z = self.expert_percentile(adv, depth, exclude_episode)
        dist = self._tree.query(self._normalise(o), k=1)[0]
        return CriticBatch(adv, z, dist, spread, dist > self.distance_threshold, spread > self.disagreement_threshold,
                           depth)

    def step(self, obs: np.ndarray, action: np.ndarray, depth_mm: float | None = None) -> CriticStep:
        """The opinion of one step (the instructor calls this every env step)."""
        b = self.evaluate(obs, action, None if depth_mm is None else np.array([depth_mm]))
        reason = None
        if b.far[0]:
            reason = (f"state {b.distance[0]:.2f} from the nearest agent or expert state > their own "
                      f"P{self.config.distance_percentile:g} {self.distance_threshold:.2f}")
        elif b.disagree[0]:
            reason = (f"critics disagree: |Q1 - Q2| = {b.disagreement[0]:.2f} > "
                      f"P{self.config.disagreement_percentile:g} {self.disagreement_threshold:.2f} on expert steps")
        return CriticStep(float(b.advantage[0]), float(b.z[0]), reason is not None, reason, float(b.distance[0]),
                          float(b.disagreement[0]))

    def summary(self) -> dict[str, object]:
        """The gate thresholds and data sizes (for results files and the research view)."""
        return {"critic_source": self.critic.source, "critic_fingerprint": self.critic.fingerprint(),
                "members": self.critic.members, "gates": list(self.gates),
                "distance_threshold": self.distance_threshold,
                "disagreement_threshold": self.disagreement_threshold, "agent_states": self.n_agent_states,
                "expert_states": self.n_expert_states, "validated": self.validated}

