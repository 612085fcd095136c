"""Print the closed-loop step benchmark (esp.bench.run_bench); --json for machines."""

from __future__ import annotations

import argparse
import json

from esp.bench import run_bench


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args()
    figures = run_bench(steps=args.steps)
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    c = figures["creature"]
    print(f"creature: {c['segments']} segments, {c['muscles']} muscles, "
          f"{c['photoreceptors']} photoreceptors, {c['brain_nodes']} brain nodes")
    print(f"raw MuJoCo stepping   {figures['raw_steps_per_s']:10.0f} steps/s")
    print(f"closed loop (native)  {figures['loop_steps_per_s']:10.0f} steps/s")
    print(f"step_ratio            {figures['step_ratio']:10.3f}")
    print(f"closed loop (python)  {figures['python_steps_per_s']:10.0f} steps/s "
          f"(ratio {figures['python_step_ratio']:.2f})")


if __name__ == "__main__":
    main()
