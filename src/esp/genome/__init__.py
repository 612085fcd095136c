"""The genome (paper section 2): types, file format, limits and evolutionary operators."""

from esp.genome.codec import (
    dumps,
    genome_from_dict,
    genome_to_dict,
    load_genome,
    loads,
    save_genome,
    validate,
)
from esp.genome.crossover import crossover, graft
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits
from esp.genome.mutate import MutationRates, Permissions, mutate
from esp.genome.random import random_genome
from esp.genome.sync import collect_garbage, in_sync, normalize, sync_special_nodes
from esp.genome.types import (
    SCHEMA_VERSION,
    BrainNode,
    Genome,
    Joint,
    Muscle,
    Photoreceptor,
    Ref,
    Segment,
    Skill,
)

__all__ = [
    "DEFAULT_LIMITS", "SCHEMA_VERSION", "BrainNode", "Genome", "Joint", "MorphologyLimits",
    "Muscle", "MutationRates", "Permissions", "Photoreceptor", "Ref", "Segment", "Skill",
    "collect_garbage", "crossover", "dumps", "genome_from_dict", "genome_to_dict", "graft",
    "in_sync", "load_genome", "loads", "mutate", "normalize", "random_genome", "save_genome",
    "sync_special_nodes", "validate",
]
