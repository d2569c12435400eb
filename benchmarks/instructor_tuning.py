"""Tuning the instructor, and the follower model's sensitivity, on the tuning seeds: settings side by side.

    python benchmarks/instructor_tuning.py [--novices 10] [--amber-entry 0,0.5,1] [--vary NAME=V1,V2,...]
                                           [--arms none,force,full] [--policy FILE] [--experts DEMOS]
                                           [--workers 2] [--json FILE]

One setting at a time: each value of ``--amber-entry`` (``InstructorConfig.amber_entry_s``: amber only after |F|
has stayed above green that long) and of every ``--vary`` (``instructor.FIELD`` of ``InstructorConfig`` or
``follower.FIELD`` of ``FollowerConfig``, e.g. ``--vary follower.compliance=0.25,0.5,0.75``; repeatable) is one
instructor study on the *tuning* novices (indices 0.., the tuned styles; never the held-out seeds the goals are
reported on), with everything else at its default. The no-cue attempts depend on neither (no cue is shown, so
the follower has nothing to respond to), so they are run once and paired with every setting. Printed per setting
and arm: the paired median change of F_i and t_e against no cues (with the bootstrap 95 % CI), F_max, success and
the light episodes per attempt. Defaults: the cached default agent and expert cohort (``hysteroguide instructor
evaluate`` makes them).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import sys
from collections import Counter
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.evaluation.defaults import default_policy_path  # noqa: E402
from hysteroguide.evaluation.follower import FollowerConfig  # noqa: E402
from hysteroguide.evaluation.instructor_study import StudyConfig, StudyError, run_study  # noqa: E402
from hysteroguide.experts.generate import default_demos_root  # noqa: E402
from hysteroguide.instructor.config import InstructorConfig  # noqa: E402


def _fail(message: str) -> None:
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def _values(text: str, name: str) -> list[float]:
    try:
        out = [float(v) for v in text.split(",")]
    except ValueError:
        _fail(f"{name} {text!r} must be comma-separated numbers")
    if any(v < 0 for v in out):
        _fail(f"{name} {text!r} must be >= 0")
    return out


def _settings(args) -> list[tuple[str, float]]:
    """(parameter, value) of every study, in order, from --amber-entry and --vary."""
    out = [("instructor.amber_entry_s", v) for v in _values(args.amber_entry, "--amber-entry")] \
        if args.amber_entry else []
    known = {"instructor": {f.name for f in dataclasses.fields(InstructorConfig)},
             "follower": {f.name for f in dataclasses.fields(FollowerConfig) if f.name != "input"}}
    for spec in args.vary:
        name, _, values = spec.partition("=")
        room, _, field = name.partition(".")
        if field not in known.get(room, ()):
            _fail(f"--vary {spec!r}: the name must be instructor.FIELD or follower.FIELD (numeric), "
                     "e.g. follower.compliance=0.25,0.5")
        out += [(name, v) for v in _values(values, f"--vary {name}")]
    if not out:
        _fail("nothing to compare: give --amber-entry or --vary")
    return out


def _configs(parameter: str, value: float) -> tuple[InstructorConfig, FollowerConfig]:
    room, _, field = parameter.partition(".")
    kind = type(getattr(InstructorConfig() if room == "instructor" else FollowerConfig(), field))
    v = kind(value) if kind is int else value
    try:
        if room == "instructor":
            return InstructorConfig(**{field: v}), FollowerConfig()
        return InstructorConfig(), FollowerConfig(**{field: v})
    except (TypeError, ValueError) as exc:
        _fail(f"{parameter}={value:g}: {exc}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--novices", type=int, default=10)
    ap.add_argument("--amber-entry", default=None)
    ap.add_argument("--vary", action="append", default=[])
    ap.add_argument("--arms", default="none,force,full")
    ap.add_argument("--policy", type=Path, default=None)
    ap.add_argument("--experts", type=Path, default=None)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    settings = _settings(args)
    params = AnatomyParams()
    policy = args.policy or default_policy_path(params)
    experts = args.experts or default_demos_root(params)
    for path, name in ((policy, "--policy"), (experts, "--experts")):
        if not Path(path).exists():
            _fail(f"{name} {path} does not exist (hysteroguide instructor evaluate makes the defaults)")
    if args.json is not None and (args.json.is_dir() or not args.json.parent.is_dir()):
        _fail(f"--json {args.json}: must be a file in an existing folder")
    arms = tuple(a.strip() for a in args.arms.split(","))
    if "none" not in arms:
        arms = ("none", *arms)
    studies = []  # every one built (and so checked) before any runs
    for parameter, value in settings:
        instructor, follower = _configs(parameter, value)
        try:
            studies.append(StudyConfig(n_novices=args.novices, held_out=False, arms=arms, workers=args.workers,
                                       instructor=instructor, follower=follower))
        except StudyError as exc:
            _fail(f"{exc} (--novices, --arms, --workers)")
    none_rows: list[dict] = []
    table = []
    for (parameter, value), config in zip(settings, studies, strict=True):
        label = f"{parameter}={value:g}"
        res = run_study(config, policy_path=policy, demos_root=experts, anatomy=params, done_rows=none_rows,
                        progress=lambda done, total, row, s=label: print(f"\r  {s}: {done}/{total}", end="",
                                                                         flush=True))
        print()
        none_rows = [r for r in res["attempts"] if r["arm"] == "none"]
        for arm in arms:
            if arm == "none":
                continue
            block = res["arms"][arm]
            rows = [r for r in res["attempts"] if r["arm"] == arm]
            ch = block["change_vs_none"]
            table.append({"parameter": parameter, "value": value, "arm": arm, "n": block["n"],
                          "success_rate": block["success_rate"],
                          "F_i_change_pct": ch["integral_force_Ns"]["median_pct"],
                          "F_i_ci95": ch["integral_force_Ns"]["ci95"],
                          "t_e_change_pct": ch["execution_time_s"]["median_pct"],
                          "t_e_ci95": ch["execution_time_s"]["ci95"],
                          "F_max_change_pct": ch["max_force_N"]["median_pct"],
                          "light_episodes_median": statistics.median(r["light_episodes"] for r in rows),
                          "messages_by_key": dict(sorted(sum((Counter(r["messages_by_key"]) for r in rows),
                                                             Counter()).items())),
                          "wall_s": res["timings"]["total_s"]})
    print(f"\ntuning novices: {args.novices} (indices 0-{args.novices - 1}); policy {policy}")
    print(f"{'setting':>32} {'arm':>9} {'n':>3} {'success':>7} {'F_i vs none':>22} {'t_e vs none':>22} "
          f"{'F_max':>7} {'lights':>6}")
    for r in table:
        fi, te = r["F_i_ci95"], r["t_e_ci95"]
        print(f"{r['parameter'] + '=' + format(r['value'], 'g'):>32} {r['arm']:>9} {r['n']:>3} "
              f"{r['success_rate']:>7.0%} {r['F_i_change_pct']:>+6.0f} % [{fi[0]:+.0f}, {fi[1]:+.0f}] "
              f"{r['t_e_change_pct']:>+6.0f} % [{te[0]:+.0f}, {te[1]:+.0f}] {r['F_max_change_pct']:>+6.0f}% "
              f"{r['light_episodes_median']:>6g}")
    if args.json is not None:
        write_json(args.json, {"novices": args.novices, "held_out": False, "policy": str(policy),
                               "experts": str(experts), "rows": table, "none": none_rows})
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
