"""Property tests: every genome operator returns a valid, synced genome within the cap and
leaves locked parts bit-identical (Sims 1994 operators, paper sections 2.1 and 3.2)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from esp.genome.codec import genome_from_dict, genome_to_dict
from esp.genome.crossover import crossover, graft
from esp.genome.expand import expand
from esp.genome.limits import DEFAULT_LIMITS, grown_brain_nodes
from esp.genome.mutate import MutationRates, Permissions, locked_parts, mutate
from esp.genome.random import random_genome
from esp.genome.sync import in_sync
from esp.genome.types import Genome

HEAVY = MutationRates(parameter=0.3, flip=0.2, add_node=0.8, remove_node=0.5, add_wire=0.6,
                      remove_wire=0.5, rewire=0.6, add_muscle=0.5, remove_muscle=0.4,
                      add_photoreceptor=0.5, remove_photoreceptor=0.4, add_segment=0.5,
                      remove_segment=0.4, add_edge=0.4, remove_edge=0.4, recursive_limit=0.5)


def lock_some(g: Genome, rng: np.random.Generator, p: float) -> Genome:
    def maybe(items):
        return tuple(replace(e, locked=True) if rng.random() < p else e for e in items)

    return replace(g, segments=maybe(g.segments), joints=maybe(g.joints),
                   muscles=maybe(g.muscles), photoreceptors=maybe(g.photoreceptors),
                   brain=maybe(g.brain))


@st.composite
def genomes(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    g = random_genome(rng)
    for _ in range(draw(st.integers(0, 4))):
        if rng.random() < 0.7:
            g = mutate(g, rng, HEAVY)
        else:
            g = crossover(g, random_genome(rng), rng) if rng.random() < 0.5 else graft(
                g, random_genome(rng), rng)
    return lock_some(g, rng, draw(st.sampled_from([0.0, 0.2, 0.6])))


def assert_valid(g: Genome) -> None:
    assert genome_from_dict(genome_to_dict(g)) == g
    assert len(expand(g, DEFAULT_LIMITS.max_segments)) <= DEFAULT_LIMITS.max_segments
    assert in_sync(g)
    assert grown_brain_nodes(g.brain) <= DEFAULT_LIMITS.max_brain_nodes


def assert_locks_kept(before: Genome, after: Genome) -> None:
    kept = locked_parts(after)
    for key, element in locked_parts(before).items():
        assert kept.get(key) == element, f"locked {key} changed"


OPERATORS = {
    "mutate": lambda g, rng: mutate(g, rng, HEAVY),
    "mutate_body_locked": lambda g, rng: mutate(
        g, rng, HEAVY, Permissions(body=False, muscles=False, photoreceptors=False)),
    "crossover": lambda g, rng: crossover(g, random_genome(rng), rng),
    "graft": lambda g, rng: graft(g, random_genome(rng), rng),
}


@pytest.mark.parametrize("name", sorted(OPERATORS))
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(g=genomes(), seed=st.integers(0, 2**32 - 1))
def test_operator_returns_valid_genome_and_keeps_locked_parts(name, g, seed):
    child = OPERATORS[name](g, np.random.default_rng(seed))
    assert_valid(child)
    assert_locks_kept(g, child)


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_genome_is_valid_and_every_effector_has_a_driver(seed):
    g = random_genome(np.random.default_rng(seed))
    assert_valid(g)
    effectors = [n for n in g.brain if n.type == "muscle"]
    assert effectors and all(len(n.inputs) == 1 for n in effectors)
    internal = [n for n in g.brain if n.ref is None]
    assert 5 <= len(internal) <= 25
    assert 2 <= len(g.segments) <= 6


def test_same_generator_state_gives_same_child():
    g = random_genome(np.random.default_rng(3))
    a = mutate(g, np.random.default_rng(11), HEAVY)
    b = mutate(g, np.random.default_rng(11), HEAVY)
    assert a == b
    assert crossover(g, a, np.random.default_rng(5)) == crossover(g, a, np.random.default_rng(5))


def test_mutation_changes_genomes_and_grows_bodies_over_time():
    rng = np.random.default_rng(0)
    g = random_genome(rng)
    changed = sum(mutate(g, np.random.default_rng(s)) != g for s in range(20))
    assert changed >= 15
    sizes = {len(mutate(g, np.random.default_rng(s), HEAVY).segments) for s in range(30)}
    assert len(sizes) >= 2


def test_body_permission_off_leaves_morphology_untouched():
    g = random_genome(np.random.default_rng(8))
    off = Permissions(body=False, muscles=False, photoreceptors=False)
    for s in range(20):
        child = mutate(g, np.random.default_rng(s), HEAVY, off)
        assert (child.segments, child.joints, child.muscles, child.photoreceptors) == (
            g.segments, g.joints, g.muscles, g.photoreceptors)


def test_graft_attaches_a_branch_of_the_second_parent():
    rng = np.random.default_rng(1)
    grew = 0
    for _ in range(20):
        a, b = random_genome(rng), random_genome(rng)
        child = graft(a, b, rng)
        grew += len(child.segments) > len(a.segments)
    assert grew >= 10


@pytest.mark.slow
@settings(max_examples=3000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(g=genomes(), seed=st.integers(0, 2**32 - 1), name=st.sampled_from(sorted(OPERATORS)))
def test_operators_hold_their_invariants_over_thousands_of_genomes(g, seed, name):
    child = OPERATORS[name](g, np.random.default_rng(seed))
    assert_valid(child)
    assert_locks_kept(g, child)
