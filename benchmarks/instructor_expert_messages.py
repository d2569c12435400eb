"""How often the instructor would talk to the experts themselves: every expert trial of the cohort replayed
through the instructor (``hysteroguide.instructor.replay``), for settings side by side.

    python benchmarks/instructor_expert_messages.py [--vary NAME=V1,V2,...] [--policy FILE] [--experts DEMOS]
                                                    [--json FILE]

A message that the experts hear in most of their trials tells a trainee nothing about expertise: it is the rule's
false alarm. This calibrates a message rule on the experts alone, before any novice is looked at (the instructor
study then measures what the setting does to novices, on the tuning seeds). Each ``--vary`` value
(``FIELD`` of ``InstructorConfig``, e.g. ``--vary slow_dwell_s=0,0.3,0.5``; repeatable) is one setting with
everything else at its default; the first row is the default. Printed per setting: the messages of each kind
per expert trial (median, mean, max) over the whole cohort. Note that the experts are also the reference the
rules compare with, so this is an in-sample false-alarm rate (each trial is part of its own reference: a lower
bound). Defaults: the cached default agent (the direction cue and "you can advance" need it) and cohort.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import time
from collections import Counter
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.datasets import DatasetError, load_demos  # noqa: E402
from hysteroguide.evaluation.defaults import default_policy_path  # noqa: E402
from hysteroguide.experts.generate import default_demos_root  # noqa: E402
from hysteroguide.instructor import CohortError, ExpertCohort, Instructor, InstructorConfig, replay  # noqa: E402
from hysteroguide.instructor.cues import MESSAGES  # noqa: E402

MESSAGE_KEYS = tuple(MESSAGES)


def _fail(message: str) -> None:
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def _settings(specs: list[str]) -> list[tuple[str, float | None, InstructorConfig]]:
    """(parameter, value, config) of every setting, the default first; a bad --vary exits 2 before any work."""
    fields = {f.name for f in dataclasses.fields(InstructorConfig)}
    out: list[tuple[str, float | None, InstructorConfig]] = [("default", None, InstructorConfig())]
    for spec in specs:
        name, _, values = spec.partition("=")
        if name not in fields:
            _fail(f"--vary {spec!r}: {name!r} is not a field of InstructorConfig")
        try:
            out += [(name, float(v), InstructorConfig(**{name: float(v)})) for v in values.split(",")]
        except ValueError as exc:
            _fail(f"--vary {spec!r}: {exc}" if "InstructorConfig" in str(exc)
                  else f"--vary {spec!r}: the values must be comma-separated numbers")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--vary", action="append", default=[])
    ap.add_argument("--policy", type=Path, default=None)
    ap.add_argument("--experts", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    settings = _settings(args.vary)
    import torch

    from hysteroguide.agents import load_policy

    torch.set_num_threads(1)
    experts = args.experts or default_demos_root(AnatomyParams())
    policy_path = args.policy or default_policy_path(AnatomyParams())
    if not Path(policy_path).is_file():
        _fail(f"{policy_path}: no policy file (train one, or run 'hysteroguide instructor evaluate' once)")
    agent = load_policy(policy_path)
    try:
        cohort = ExpertCohort.from_demos(experts)
        episodes = list(load_demos(experts))
    except (CohortError, DatasetError) as exc:
        _fail(f"--experts {experts}: {exc}")
    rows = []
    print(f"expert trials: {len(episodes)} ({experts}); agent {policy_path}")
    print(f"{'setting':>24} " + " ".join(f"{k:>20}" for k in MESSAGE_KEYS) + "  (median / mean / max a trial)")
    for name, value, config in settings:
        coach = Instructor(agent, cohort, config)
        t0 = time.perf_counter()
        counts = [Counter(s.key for s in replay(coach, ep.observations, ep.actions)) for ep in episodes]
        per_key = {k: [c.get(k, 0) for c in counts] for k in MESSAGE_KEYS}
        row = {"parameter": name, "value": value, "trials": len(episodes), "wall_s": time.perf_counter() - t0,
               "messages": {k: {"median": float(np.median(v)), "mean": float(np.mean(v)), "max": int(max(v)),
                                "per_trial": v} for k, v in per_key.items()}}
        rows.append(row)
        label = "default" if value is None else f"{name}={value:g}"
        print(f"{label:>24} " + " ".join(
            f"{row['messages'][k]['median']:>6g} / {row['messages'][k]['mean']:>5.2f} / {row['messages'][k]['max']:>2d}"
            for k in MESSAGE_KEYS))
    if args.json:
        write_json(args.json, {"experts": str(experts), "policy": str(policy_path), "rows": rows})
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
