"""Creatures for the method tests: random ones and ones a short real evolution made."""

from __future__ import annotations

from functools import cache

import numpy as np

from esp.evolve.executors import SerialExecutor
from esp.evolve.loop import evolve
from esp.evolve.settings import EvolutionSettings
from esp.genome.codec import genome_from_dict
from esp.genome.random import random_genome
from esp.genome.sync import phenotype_refs

SHORT = {"duration": 0.6, "settle": 0.2}


@cache
def evolved():
    """The champion of a tiny real FORWARD LOCOMOTION evolution (8 x 3)."""
    settings = EvolutionSettings(task="forward", task_params=SHORT, population=8,
                                 generations=3, seed=5, workers=1)
    result = evolve(settings, executor=SerialExecutor())
    return genome_from_dict(result.champion.genome)


def with_muscles(seed: int):
    """A random genome that has at least one muscle (tries seeds from `seed` on)."""
    while True:
        g = random_genome(np.random.default_rng(seed))
        if phenotype_refs(g)[0]:
            return g
        seed += 1000
