"""Time saved by skipping twin rollouts that cannot change a score (Task.needs_twins).

The paper syllabus's final creature (zoo/paper-s1/final.json) is evaluated on each of
the light and target tasks with that task's skill held on, once rolling out every twin
and once only the twins the task asks for, in one run. Both must give the same fitness;
the ratio of the two times is the saving on that task.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from esp.genome.codec import load_genome
from esp.method.assess import PAPER_TASKS
from esp.tasks.evaluate import EvalRequest, evaluate_genome

FINAL = Path(__file__).resolve().parents[1] / "zoo" / "paper-s1" / "final.json"


def _timed(genome, request, sigma, always_twins):
    start = time.perf_counter()
    result = evaluate_genome(genome, request, drive={sigma: 1.0}, always_twins=always_twins)
    return result.fitness, time.perf_counter() - start


def run(tasks: list[str]) -> dict:
    genome = load_genome(FINAL)
    sigma_of = {s.name: s.sigma for s in genome.skills}
    figures = {}
    for skill, task in PAPER_TASKS.items():
        if task not in tasks:
            continue
        request = EvalRequest(task=task)
        full, t_full = _timed(genome, request, sigma_of[skill], True)
        lean, t_lean = _timed(genome, request, sigma_of[skill], False)
        figures[task] = {"fitness": lean, "identical": full == lean,
                         "seconds_all_twins": round(t_full, 2),
                         "seconds_needed_twins": round(t_lean, 2),
                         "speedup": round(t_full / t_lean, 2)}
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--tasks", nargs="*", default=["turn_to_light", "move_to_light",
                        "attack", "turn_from_light", "retreat", "fight_or_flight"])
    args = parser.parse_args()
    print(json.dumps(run(args.tasks), indent=2))


if __name__ == "__main__":
    main()
