"""Is the critic calibrated? The critic's Q(s, a) on the agent's own recent episodes beside the discounted return
that those episodes really earned (issue 13: why the paper preset does not learn).

    python benchmarks/q_calibration.py RUN [RUN ...] [--episodes 50] [--json FILE]

Each RUN is a training run folder (its ``checkpoint.pt``); the last ``--episodes`` whole episodes of its replay
buffer are scored by :func:`hysteroguide.experiments.calibration.calibrate` (exact returns for episodes that
terminated; time-limited ones bootstrapped with the critic's own target, reported apart). Prints, per run and
outcome kind, the mean Q(s_t, a_t) (min over the critics), the mean G_t, their difference (the bias) and Q at the
first step beside G_0. No environment is stepped: this reads what the run stored.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--episodes", type=int, default=50, help="the last N whole episodes in each replay buffer")
    ap.add_argument("--demos", type=Path, default=None, help="also score the critic on this expert dataset "
                    "(its recorded rewards, as training reads them), e.g. the default cohort's folder")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    from hysteroguide.experiments.calibration import CalibrationError, calibrate

    try:
        demos = None
        if args.demos is not None:
            from hysteroguide.datasets import DatasetError, load_demos

            try:
                demos = load_demos(args.demos).transitions()  # a training run learns from the recorded rewards
            except (DatasetError, OSError) as exc:
                raise CalibrationError(f"--demos {args.demos}: {exc}") from None
        out = [calibrate(r, args.episodes, demos) for r in args.runs]
    except CalibrationError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"{'run':<28} {'ep':>5} {'kind':<11} {'n':>4} {'mean Q':>9} {'mean G':>9} {'bias':>9} "
          f"{'Q(s0)':>9} {'G0':>9}")
    for s in out:
        for kind, k in s["kinds"].items():
            print(f"{Path(s['run']).name[:28]:<28} {s['episode']:>5} {kind:<11} {k['episodes']:>4} {k['q_mean']:>9.1f} "
                  f"{k['g_mean']:>9.1f} {k['bias']:>+9.1f} {k['q0_median']:>9.1f} {k['g0_median']:>9.1f}")
    if args.json:
        from hysteroguide._io import write_json

        write_json(args.json, out)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
