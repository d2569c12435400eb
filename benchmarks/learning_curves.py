"""Plot the learning curves (episode reward, rolling success) of several training runs in one figure.

    python benchmarks/learning_curves.py LABEL=RUN_DIR [LABEL=RUN_DIR ...] --out docs/learning-curves.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hysteroguide.agents import read_metrics
from hysteroguide.report.figures import reward_curve


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="LABEL=RUN_DIR (a folder with metrics.jsonl)")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--window", type=int, default=10)
    args = ap.parse_args()
    runs = {}
    for item in args.runs:
        label, sep, path = item.partition("=")
        if not sep or not (Path(path) / "metrics.jsonl").is_file():
            print(f"error: {item!r} must be LABEL=RUN_DIR with RUN_DIR/metrics.jsonl", file=sys.stderr)
            return 2
        runs[label] = read_metrics(path)
    reward_curve(runs, args.out, title="Episode reward during training (seed 0, default anatomy)",
                 window=args.window)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
