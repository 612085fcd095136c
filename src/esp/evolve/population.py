"""Populations and breeding (paper section 2.1): elitism, selection, crossover, grafting
and mutation, generation by generation.

Individuals carry their genome as a JSON document, the form that is evaluated, stored
and resumed, so an interrupted and resumed run breeds from exactly the same data as an
uninterrupted one. Every random choice comes from a Generator made from
SeedSequence([seed, generation, index, purpose]): no result depends on worker count or
on the order in which evaluations finish.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from esp.evolve.selection import elite_indices, select
from esp.evolve.settings import SEEDED_NETWORKS, EvolutionSettings
from esp.genome.approach import SIDE_RANGE as APPROACH_SIDES
from esp.genome.approach import random_approach_network
from esp.genome.codec import genome_from_dict, genome_to_dict
from esp.genome.crossover import crossover, graft
from esp.genome.limits import MorphologyLimits
from esp.genome.mutate import MutationRates, Permissions, mutate
from esp.genome.random import random_genome, random_skill_network
from esp.genome.steer import SIDE_RANGE as STEERING_SIDES
from esp.genome.steer import random_steering_network
from esp.genome.switch import LATCH_PROBABILITY as SWITCH_LATCHED
from esp.genome.switch import LEVEL_RANGE as SWITCH_LEVELS
from esp.genome.switch import random_switch_network

# The `purpose` entry of every SeedSequence, so streams never overlap.
PURPOSE_INIT = 0
PURPOSE_BREED = 1
PURPOSE_EVAL = 2
PURPOSE_VALIDATE = 3

ORIGINS = ("random", "seed", "fresh", "switch", "steer", "approach", "elite", "mutation",
           "crossover", "graft")


def rng_for(seed: int, generation: int, index: int, purpose: int) -> np.random.Generator:
    """The Generator for one individual's one purpose."""
    return np.random.default_rng(np.random.SeedSequence([seed, generation, index, purpose]))


def eval_seed(seed: int) -> int:
    """Seed of the task's scenarios: one per run, so a genome's fitness is a pure function
    of the genome and the task parameters (which is why an elite can keep its fitness)."""
    return int(np.random.SeedSequence([seed, PURPOSE_EVAL]).generate_state(1)[0])


def generation_seed(seed: int, generation: int) -> int:
    """Seed of one generation's scenarios under scenario variation (esp.tasks.variation):
    every individual of the generation meets the same scenes, the next generation others."""
    return int(np.random.SeedSequence([seed, generation, PURPOSE_EVAL]).generate_state(1)[0])


def validation_seed(seed: int, draw: int) -> int:
    """Seed of one draw of scenes a finished stage's champion is picked on under
    variation or validate_angle (never a generation's own)."""
    return int(np.random.SeedSequence([seed, draw, PURPOSE_VALIDATE]).generate_state(1)[0])


@dataclass(frozen=True, kw_only=True)
class Individual:
    """One member of a generation.

    parents: indices into the previous generation (for generation 0 made from seed
      genomes: indices into the seed list). evaluated: False when an elite kept the
      fitness it had, because the task parameters did not change.
    """

    genome: dict
    origin: str
    parents: tuple[int, ...] = ()
    fitness: float = 0.0
    failure: str | None = None
    evaluated: bool = True


@dataclass(frozen=True, kw_only=True)
class Variation:
    """The genome operators with their settings, working on genome JSON documents.
    The ESP runner passes its own Permissions (what a stage may change)."""

    rates: MutationRates = field(default_factory=MutationRates)
    permissions: Permissions = field(default_factory=Permissions)
    limits: MorphologyLimits = field(default_factory=MorphologyLimits)
    steering_sides: tuple[float, float] = STEERING_SIDES  # degrees, for Variation.steer
    approach_sides: tuple[float, float] = APPROACH_SIDES  # degrees, Variation.approach
    # degrees above the horizontal of a switch network's new eye (None: any direction),
    # and its threshold's range, for Variation.switch
    switch_pitch: tuple[float, float] | None = None
    # degrees either side of the locomotion heading of a switch's two eyes (None: one)
    switch_sides: tuple[float, float] | None = None
    switch_levels: tuple[float, float] = SWITCH_LEVELS
    switch_latched: float = SWITCH_LATCHED  # chance of a latch
    switch_to_second: float = 0.5  # chance the eye turns on the second used skill

    def with_settings(self, settings: EvolutionSettings) -> Variation:
        """These operators with a stage's mutation rates, steering and approach eye
        sides and switch eye pitch and levels."""
        pitch = (settings.switch_eye_pitch_min, settings.switch_eye_pitch_max)
        sides = (settings.switch_eye_side_min, settings.switch_eye_side_max)
        return replace(self, rates=settings.mutation,
                       steering_sides=(settings.steering_side_min,
                                       settings.steering_side_max),
                       approach_sides=(settings.approach_side_min,
                                       settings.approach_side_max),
                       switch_pitch=None if pitch[0] is None else pitch,
                       switch_sides=None if sides[0] is None else sides,
                       switch_levels=(settings.switch_level_min, settings.switch_level_max),
                       switch_latched=settings.switch_latched,
                       switch_to_second=settings.switch_to_second)

    def random(self, rng: np.random.Generator) -> dict:
        return _plain(genome_to_dict(random_genome(rng, limits=self.limits)))

    def fresh(self, genome: dict, rng: np.random.Generator) -> dict:
        """The genome with a random network of new nodes driving its muscles."""
        return _plain(genome_to_dict(random_skill_network(rng, _decode(genome),
                                                          limits=self.limits)))

    @property
    def can_switch(self) -> bool:
        """Whether the stage uses exactly two skills, for a switch to choose between."""
        return len(self.permissions.uses) == 2

    def switch(self, genome: dict, rng: np.random.Generator) -> dict:
        """The genome with a random switch between the two skills the stage uses."""
        g = _decode(genome)
        pitch = sides = None
        if self.switch_pitch is not None:
            rotation, heading, _ = built_frame(g, self.limits)
            pitch = (*self.switch_pitch, rotation)
            if self.switch_sides is not None:
                sides = (*self.switch_sides, heading)
        g = random_switch_network(rng, g, tuple(self.permissions.uses), limits=self.limits,
                                  new_eyes=self.permissions.photoreceptors,
                                  eye_pitch=pitch, eye_sides=sides,
                                  levels=self.switch_levels,
                                  latched=self.switch_latched,
                                  to_second=self.switch_to_second)
        return _plain(genome_to_dict(g))

    @property
    def can_steer(self) -> bool:
        """Whether the stage uses two skills and may grow the eyes a steering network
        needs."""
        return self.can_switch and self.permissions.photoreceptors

    def steer(self, genome: dict, rng: np.random.Generator) -> dict:
        """The genome with a random steering network between the two skills the stage
        uses."""
        g = _decode(genome)
        g = random_steering_network(rng, g, tuple(self.permissions.uses),
                                    built_frame(g, self.limits), limits=self.limits,
                                    sides=self.steering_sides)
        return _plain(genome_to_dict(g))

    def approach(self, genome: dict, rng: np.random.Generator) -> dict:
        """The genome with a random approach network between the two skills the stage
        uses (the first steers, the second walks)."""
        g = _decode(genome)
        g = random_approach_network(rng, g, tuple(self.permissions.uses),
                                    built_frame(g, self.limits), limits=self.limits,
                                    sides=self.approach_sides)
        return _plain(genome_to_dict(g))

    def mutate(self, genome: dict, rng: np.random.Generator) -> dict:
        g = mutate(_decode(genome), rng, rates=self.rates, permissions=self.permissions,
                   limits=self.limits)
        return _plain(genome_to_dict(g))

    def cross(self, a: dict, b: dict, rng: np.random.Generator, how: str) -> dict:
        """Crossover or graft, then mutation. A graft attaches new segments and joints, so
        where the stage forbids body changes (the ESP method after its first skill) the
        child is a mutant of `a` alone: a grown body would break every learned skill."""
        parent = _decode(a)
        perms = self.permissions
        if how == "graft" and not perms.body:
            child = parent
        else:
            op = crossover if how == "crossover" else graft
            child = op(parent, _decode(b), rng)
            # Crossover keeps a's graph and ids, so what the stage may not change is
            # simply a's again.
            if how == "crossover":
                child = replace(
                    child,
                    segments=child.segments if perms.body else parent.segments,
                    joints=child.joints if perms.body else parent.joints,
                    muscles=child.muscles if perms.muscles else parent.muscles,
                    photoreceptors=(child.photoreceptors if perms.photoreceptors
                                    else parent.photoreceptors))
        g = mutate(child, rng, rates=self.rates, permissions=self.permissions,
                   limits=self.limits)
        return _plain(genome_to_dict(g))


def built_frame(genome, limits: MorphologyLimits) -> tuple[np.ndarray, float, int]:
    """(root rotation matrix, world angle of the locomotion heading, locomotion axis) in
    the creature's built pose: where a steering network's eyes go."""
    from esp.body.express import express
    from esp.tasks.light import locomotion_angle, locomotion_axis, start_heading

    plan = express(genome, limits=limits)
    axis = locomotion_axis(genome)
    return (np.asarray(plan.segments[0].rotation_matrix),
            start_heading(plan, axis) + locomotion_angle(genome), axis)


def _decode(genome: dict):
    return genome_from_dict(genome, "<population>")


def _plain(doc: dict) -> dict:
    # The exact JSON round trip the store applies: tuples become lists, keys become text.
    return json.loads(json.dumps(doc, sort_keys=True))


# Each EvolutionSettings.SEEDED_NETWORKS share: (origin, Variation method, Variation
# property saying whether the stage can use it; None: every stage can).
_NETWORK_KINDS = {"fresh_networks": ("fresh", "fresh", None),
                  "switch_networks": ("switch", "switch", "can_switch"),
                  "steering_networks": ("steer", "steer", "can_steer"),
                  "approach_networks": ("approach", "approach", "can_steer")}


def initial_population(settings: EvolutionSettings, variation: Variation,
                       seeds: Sequence[dict] | None = None) -> list[Individual]:
    """Generation 0: random genomes (`population * initial_factor` of them: most random
    creatures cannot move at all, so a wider first draw gives selection more to start
    from), or the given seed genomes followed by mutants of them (seed i % len(seeds))
    up to the population size, with shares of those instead a seed given a ready-made
    network, laid out from the end in SEEDED_NETWORKS order: the last `fresh_networks`
    a random network of new nodes (Variation.fresh), the `switch_networks` before them
    a random switch between its two used skills (Variation.switch), the
    `steering_networks` before those a random steering network between them
    (Variation.steer), the `approach_networks` before those a random approach network
    (Variation.approach). In a stage that cannot use a kind (it does not use two
    skills, or may not grow eyes) those places hold mutants."""
    out: list[Individual] = []
    size = settings.population if seeds else settings.population * settings.initial_factor
    grown = size - len(seeds or ())
    starts, end = [], size
    for name in SEEDED_NETWORKS:
        end -= round(getattr(settings, name) * grown)
        starts.append((end, name))
    for index in range(size):
        rng = rng_for(settings.seed, 0, index, PURPOSE_INIT)
        if not seeds:
            out.append(Individual(genome=variation.random(rng), origin="random"))
            continue
        if index < len(seeds):
            out.append(Individual(genome=_plain(seeds[index]), origin="seed",
                                  parents=(index,)))
            continue
        k = index % len(seeds)
        kind = next((name for start, name in starts if index >= start), None)
        origin, method, usable = _NETWORK_KINDS[kind] if kind else ("mutation", "mutate", None)
        if usable is not None and not getattr(variation, usable):
            origin, method = "mutation", "mutate"
        genome = getattr(variation, method)(_plain(seeds[k]), rng)
        out.append(Individual(genome=genome, origin=origin, parents=(k,)))
    return out


def next_generation(previous: Sequence[Individual], settings: EvolutionSettings,
                    variation: Variation, generation: int) -> list[Individual]:
    """Breed generation `generation` from the evaluated `previous` one: the `elite` best
    unchanged (fitness kept), the rest offspring of selected parents."""
    fitness = [p.fitness for p in previous]
    elites = elite_indices(fitness, settings.elite)
    out = [Individual(genome=previous[i].genome, origin="elite", parents=(i,),
                      fitness=previous[i].fitness, failure=previous[i].failure,
                      evaluated=False) for i in elites]
    for index in range(len(out), settings.population):
        rng = rng_for(settings.seed, generation, index, PURPOSE_BREED)
        u = rng.random()
        if u < settings.crossover_rate + settings.graft_rate:
            how = "crossover" if u < settings.crossover_rate else "graft"
            a, b = select(fitness, settings.selection, rng, count=2,
                          survivors=settings.survivors)
            genome = variation.cross(previous[a].genome, previous[b].genome, rng, how)
            out.append(Individual(genome=genome, origin=how, parents=(a, b)))
        else:
            (a,) = select(fitness, settings.selection, rng, count=1,
                          survivors=settings.survivors)
            out.append(Individual(genome=variation.mutate(previous[a].genome, rng),
                                  origin="mutation", parents=(a,)))
    return out


def structure(genome: dict) -> np.ndarray:
    """Structural counts of a genome document: the length of every top-level list
    (segments, joints, muscles, photoreceptors, brain, ...) plus the number of brain wires."""
    counts = [len(v) for _, v in sorted(genome.items()) if isinstance(v, list)]
    wires = sum(len(n.get("inputs", [])) for n in genome.get("brain", [])
                if isinstance(n, dict))
    return np.asarray([*counts, wires], dtype=np.float64)


def diversity(genomes: Sequence[dict]) -> float:
    """Mean pairwise L1 distance between structural count vectors: on average, by how
    many segments, joints, muscles, receptors, brain nodes and wires two members differ.
    0 for a population of one shape."""
    vectors = [structure(g) for g in genomes]
    width = max(len(v) for v in vectors)
    m = np.stack([np.pad(v, (0, width - len(v))) for v in vectors])
    n = len(m)
    if n < 2:
        return 0.0
    total = np.abs(m[:, None, :] - m[None, :, :]).sum()
    return float(total / (n * (n - 1)))
