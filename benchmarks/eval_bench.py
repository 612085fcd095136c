"""Print evaluations per second with 1 and 2 worker processes (esp.bench_evals)."""

from __future__ import annotations

import argparse
import json

from esp.bench_evals import run_eval_bench


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--count", type=int, default=64, help="genomes in the batch")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args()
    figures = run_eval_bench(count=args.count)
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    for key, value in figures.items():
        print(f"{key:28s} {value:.2f}" if isinstance(value, float) else f"{key:28s} {value}")


if __name__ == "__main__":
    main()
