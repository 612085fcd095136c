"""Evaluation throughput: evaluations per second with 1 and with 2 worker processes.

The same batch of genomes (random creatures, each evaluated on FORWARD LOCOMOTION) is
mapped through `ProcessExecutor(1)` and `ProcessExecutor(2)` in one run, so the ratio
`parallel_speedup` compares like with like on a shared, noisy machine (target >= 1.8
on 2 cores). Pool start-up is excluded: each pool is warmed on one small batch first.
"""

from __future__ import annotations

import os
import time

import numpy as np

from esp.evolve.executors import ProcessExecutor
from esp.genome.codec import genome_to_dict
from esp.genome.random import random_genome
from esp.tasks.evaluate import EvalRequest, evaluate

REQUEST = EvalRequest(task="forward", params={"duration": 4.0})


def _evaluate_one(genome_json: dict) -> float:
    return evaluate(genome_json, REQUEST).fitness


def _batch(count: int, seed: int) -> list[dict]:
    return [genome_to_dict(random_genome(np.random.default_rng([seed, i])))
            for i in range(count)]


def run_eval_bench(count: int = 64, workers: tuple[int, ...] = (1, 2), seed: int = 0) -> dict:
    """Evaluations per second for each worker count, and the speed-up of the largest."""
    genomes = _batch(count, seed)
    figures: dict = {"evaluations": count, "cpu_count": os.cpu_count(),
                     "task": REQUEST.task, "duration_s": REQUEST.params["duration"]}
    fitness_by_workers = {}
    for n in workers:
        with ProcessExecutor(n) as pool:
            pool.map(_evaluate_one, genomes[: 2 * n])
            start = time.perf_counter()
            fitness_by_workers[n] = pool.map(_evaluate_one, genomes)
            seconds = time.perf_counter() - start
        figures[f"evals_per_s_{n}_workers"] = count / seconds
    base = figures[f"evals_per_s_{workers[0]}_workers"]
    figures["parallel_speedup"] = figures[f"evals_per_s_{workers[-1]}_workers"] / base
    # Same genomes, same fitness, whatever the worker count.
    figures["identical_results"] = all(f == fitness_by_workers[workers[0]]
                                       for f in fitness_by_workers.values())
    return figures
