"""Evaluation functions that break the worker running them, for the fault tests.

Each wraps the real `evaluate`; the fault is real too: a segmentation fault (a read of
address 0) or SIGKILL, as the out-of-memory killer sends. A marker file makes a fault
happen once: the worker that removes it (atomically) is the one that dies.
"""

from __future__ import annotations

import ctypes
import dataclasses
import json
import os
import signal
import sqlite3

from esp.genome.codec import genome_from_dict
from esp.tasks.evaluate import evaluate, evaluate_genome


def segfault() -> None:
    ctypes.string_at(0)


def _claim(marker: str) -> bool:
    try:
        os.unlink(marker)
    except FileNotFoundError:
        return False
    return True


def segfault_once(marker: str, genome: dict, request) -> object:
    """Segfaults the first worker to run while `marker` exists, then evaluates normally."""
    if _claim(marker):
        segfault()
    return evaluate(genome, request)


def sigkill_once(marker: str, genome: dict, request) -> object:
    """SIGKILLs the first worker to run while `marker` exists."""
    if _claim(marker):
        os.kill(os.getpid(), signal.SIGKILL)
    return evaluate(genome, request)


def dies_on(target: str, how: str, genome: dict, request) -> object:
    """Kills its worker every time it is given the genome whose JSON text is `target`."""
    if json.dumps(genome, sort_keys=True) == target:
        if how == "segfault":
            segfault()
        os.kill(os.getpid(), signal.SIGKILL)
    return evaluate(genome, request)


def evaluate_amplified(genome: dict, request) -> object:
    """The real evaluation of a genome whose muscles are made 20000 times stronger than
    it says: far past the legal cap, strong enough to fling a limb past the speed cap."""
    g = genome_from_dict(genome)
    g = dataclasses.replace(g, muscles=tuple(dataclasses.replace(m, strength=m.strength * 2e4)
                                             for m in g.muscles))
    return evaluate_genome(g, request)


def stored_results(folder) -> tuple:
    """Everything a run decided (timings left out), as stored: individuals, generation
    statistics, champions and stage states."""
    conn = sqlite3.connect(f"file:{folder}/run.db?mode=ro", uri=True)
    try:
        inds = conn.execute("SELECT stage_id, generation, idx, genome, fitness, failure, "
                            "origin, parents, evaluated FROM individuals "
                            "ORDER BY stage_id, generation, idx").fetchall()
        gens = conn.execute("SELECT stage_id, generation, task_params, best, mean, median, "
                            "diversity, failures, evaluations FROM generations "
                            "ORDER BY stage_id, generation").fetchall()
        champ = conn.execute("SELECT * FROM champions ORDER BY stage_id, kind").fetchall()
        stages = conn.execute("SELECT name, position, finished FROM stages "
                              "ORDER BY position").fetchall()
    finally:
        conn.close()
    return inds, gens, champ, stages
