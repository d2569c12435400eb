"""A policy on every anatomy of a bank split: N starts per anatomy, the success rate and the paper's four metrics
per difficulty stratum (easy / medium / hard) and per anatomy.

Each anatomy's episodes are :func:`~hysteroguide.evaluation.evaluate_policy` on the policy's env with that anatomy,
seeded by (seed, anatomy index), so a rerun (or the same anatomy in another order) gives the same episodes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..anatomy.bank import BankEntry
from ..anatomy.difficulty import STRATA
from ..metrics import paper_summary
from .run import Evaluation, evaluate_policy


def anatomy_seed(seed: int, index: int) -> int:
    """The evaluation seed of the anatomy at ``index`` of a split in a bank evaluation seeded ``seed``."""
    return int(np.random.SeedSequence([seed, index]).generate_state(1)[0] % (2**31))


def entry_env(settings: dict[str, Any], entry: BankEntry):
    """The env of a policy's ``settings`` on one bank ``entry``'s anatomy (any anatomy randomisation dropped)."""
    from ..envs.settings import env_from_settings

    base = {k: v for k, v in settings.items() if k not in ("randomization", "anatomy_choices")}
    return env_from_settings({**base, "anatomy": entry.params.to_dict()})


def evaluate_on_bank(policy: Callable[[np.ndarray], np.ndarray], settings: dict[str, Any],
                     entries: Sequence[BankEntry], episodes: int, *, seed: int = 0,
                     progress: Callable[[int, int], None] | None = None,
                     mapper: Any = None) -> tuple[dict[str, Any], list[Evaluation]]:
    """(summary, one Evaluation per entry). ``settings``: the policy's env settings (its anatomy is replaced by
    each entry's, any anatomy randomisation dropped). ``progress(episodes done, total)``."""
    if episodes < 1:
        raise ValueError(f"episodes={episodes} must be >= 1 per anatomy")
    evaluations, rows = [], []
    total, done = episodes * len(entries), 0
    for entry in entries:
        env = entry_env(settings, entry)

        def tick(i: int, _outcome, offset=done) -> None:
            if progress is not None:
                progress(offset + i, total)

        ev = evaluate_policy(policy, env, episodes, seed=anatomy_seed(seed, entry.index), progress=tick,
                             mapper=mapper)
        env.close()
        done += episodes
        evaluations.append(ev)
        s = ev.summary()
        rows.append({"index": entry.index, "stratum": entry.difficulty.stratum, "score": entry.difficulty.score,
                     "retroflexed": entry.difficulty.retroflexed, "stenotic": entry.difficulty.stenotic,
                     "flexion_angle_deg": entry.params.flexion_angle_deg, "success_rate": s["success_rate"],
                     **{k: s[k]["median"] for k in ("max_force_N", "integral_force_Ns", "execution_time_s",
                                                     "force_fft")},
                     **episode_endings(ev)})
    per_stratum = {}
    for stratum in STRATA:
        mine = [ev for ev, e in zip(evaluations, entries, strict=True) if e.difficulty.stratum == stratum]
        if mine:
            per_stratum[stratum] = {"n_anatomies": len(mine),
                                    **paper_summary([m for ev in mine for m in ev.metrics])}
    summary = {"n_anatomies": len(entries), "episodes_per_anatomy": episodes, "seed": seed,
               "overall": paper_summary([m for ev in evaluations for m in ev.metrics]),
               "per_stratum": per_stratum, "per_anatomy": rows}
    return summary, evaluations


def episode_endings(ev: Evaluation) -> dict[str, Any]:
    """How an anatomy's episodes ended: ``outcomes`` (count per outcome) and ``checkpoints_reached`` (per episode,
    of ``n_checkpoints``; the last lies in the cavity), so a failure says where along the path it came."""
    counts: dict[str, int] = {}
    for o in ev.outcomes:
        counts[o.outcome] = counts.get(o.outcome, 0) + 1
    reached = [int(o.trajectory.checkpoint_index[-1]) if len(o.trajectory.checkpoint_index) else 0
               for o in ev.outcomes]
    n = ev.outcomes[0].trajectory.metadata.get("anatomy", {}).get("n_checkpoints") if ev.outcomes else None
    return {"outcomes": dict(sorted(counts.items())), "checkpoints_reached": reached, "n_checkpoints": n}


def compare_on_bank(entries: Sequence[BankEntry], evaluations: Sequence[Evaluation], experts_root: str | Path
                    ) -> dict[str, Any]:
    """Per stratum, the agent's attempts against the expert cohort's on the same anatomies (``demos generate
    --split``: ``experts_root/anatomy_NNN`` and ``bank_cohort.json``), leaving out the anatomies that report
    calls impassable (no expert trial reached the cavity) -- named in the result, never dropped silently."""
    from ..datasets import load_demos
    from ..experts.bank_cohort import REPORT_FILE, read_report
    from ..metrics import attempt_metrics
    from .compare import compare_cohorts

    root = Path(experts_root)
    report_path = root / REPORT_FILE
    report = read_report(root)
    impassable = set(report.get("impassable", []))
    have = {row["index"] for row in report.get("per_anatomy", [])}
    missing = sorted(e.index for e in entries if e.index not in have)
    if missing:
        raise ValueError(f"{report_path}: the cohort has no trials on anatomies {missing} of this split")
    out: dict[str, Any] = {"experts": str(root), "left_out_impassable": sorted(impassable), "per_stratum": {}}
    for stratum in STRATA:
        mine = [(e, ev) for e, ev in zip(entries, evaluations, strict=True)
                if e.difficulty.stratum == stratum and e.index not in impassable]
        if not mine:
            continue
        agent = [m for _, ev in mine for m in ev.metrics]
        experts = [attempt_metrics(t) for e, _ in mine
                   for t in load_demos(root / f"anatomy_{e.index:03d}").trajectories()]
        out["per_stratum"][stratum] = {"n_anatomies": len(mine), **compare_cohorts(agent, experts)}
    return out


def bank_results(summary: dict[str, Any], comparison: dict[str, Any] | None) -> dict[str, Any]:
    """The contract's ``results.json`` from :func:`evaluate_on_bank`'s summary and :func:`compare_on_bank`'s
    comparison: ``agent`` (success and the four metrics over the split), ``strata.<name>`` (``n_anatomies``,
    ``success_rate``, ``agent``; with experts also ``experts``, ``wins`` and the per-metric ``comparison``, on the
    stratum's anatomies less the impassable ones) and ``left_out_impassable``."""
    from ..metrics.attempt import PAPER_METRICS

    def four(block: dict[str, Any]) -> dict[str, Any]:
        return {k: block[k] for k in PAPER_METRICS}

    overall = summary["overall"]
    strata: dict[str, Any] = {}
    for name, block in summary["per_stratum"].items():
        strata[name] = {"n_anatomies": block["n_anatomies"], "success_rate": block["success_rate"],
                        "agent": four(block)}
        versus = (comparison or {}).get("per_stratum", {}).get(name)
        if versus is not None:
            strata[name].update({"n_anatomies_compared": versus["n_anatomies"], "experts": four(versus["experts"]),
                                 "experts_success_rate": versus["experts"]["success_rate"],
                                 "wins": versus["wins"], "comparison": versus["comparison"]})
    return {"n_anatomies": summary["n_anatomies"], "episodes_per_anatomy": summary["episodes_per_anatomy"],
            "seed": summary["seed"],
            "agent": {"success_rate": overall["success_rate"], "n_trials": overall["n_trials"], **four(overall)},
            "strata": strata,
            "experts": None if comparison is None else comparison["experts"],
            "left_out_impassable": [] if comparison is None else comparison["left_out_impassable"]}
