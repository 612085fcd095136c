"""Property-based fuzzing: the genome decoder, expression, mutation and crossover, fed
random JSON-like structures and damaged valid genomes, never raise anything but the
documented esp errors (InputError from the decoder, ExpressionError from expression).
A fast profile runs by default; the thorough one (many thousands of cases) is slow."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from esp.body.express import express
from esp.errors import ExpressionError, InputError
from esp.genome.codec import genome_from_dict, genome_to_dict, loads
from esp.genome.crossover import crossover, graft
from esp.genome.mutate import mutate
from esp.genome.random import random_genome

FAST = settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
THOROUGH = settings(max_examples=5000, deadline=None, suppress_health_check=list(HealthCheck))

scalars = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8))
json_like = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=5), st.dictionaries(st.text(max_size=10), inner, max_size=5)),
    max_leaves=30)
KEYS = ["schema", "root", "segments", "joints", "muscles", "photoreceptors", "brain", "id",
        "shape", "size", "parent", "child", "type", "inputs", "params", "ref", "skills",
        "recursive_limit", "scale", "strength", "locked", "pandemonium"]


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _paths(value, (*prefix, i))


@st.composite
def damaged_genomes(draw):
    """A valid genome document with a few values replaced, deleted or added."""
    doc = genome_to_dict(random_genome(np.random.default_rng(draw(st.integers(0, 2**32)))))
    for _ in range(draw(st.integers(1, 4))):
        paths = [p for p in _paths(doc) if p]
        path = draw(st.sampled_from(paths))
        parent = doc
        for key in path[:-1]:
            parent = parent[key]
        action = draw(st.sampled_from(["replace", "delete", "add", "copy"]))
        if action == "replace":
            parent[path[-1]] = draw(json_like)
        elif action == "delete":
            del parent[path[-1]]
        elif action == "add" and isinstance(parent, dict):
            parent[draw(st.sampled_from(KEYS))] = draw(json_like)
        elif action == "copy" and isinstance(parent, list):
            # Duplicated elements: repeated ids, extra references.
            parent.append(copy.deepcopy(parent[path[-1]]))
    return doc


def decode_and_use(doc, seed: int) -> None:
    """Decode; whatever decodes must also express, mutate and cross without surprises."""
    try:
        genome = genome_from_dict(doc, "<fuzz>")
    except InputError as err:
        assert err.source == "<fuzz>" and err.reason
        return
    rng = np.random.default_rng(seed)
    try:
        express(genome)
    except ExpressionError:
        pass
    child = mutate(genome, rng)
    crossover(child, genome, rng)
    graft(genome, child, rng)


@FAST
@given(doc=json_like, seed=st.integers(0, 2**32))
def test_random_json_structures_only_raise_input_errors(doc, seed):
    decode_and_use(doc, seed)


@FAST
@given(doc=damaged_genomes(), seed=st.integers(0, 2**32))
def test_damaged_valid_genomes_only_raise_documented_errors(doc, seed):
    decode_and_use(doc, seed)


@FAST
@given(text=st.text(max_size=200))
def test_arbitrary_text_only_raises_input_errors(text):
    with pytest.raises(InputError):
        loads(text + "}", "<fuzz>")


@FAST
@given(doc=damaged_genomes(), cut=st.floats(0.0, 1.0, exclude_max=True))
def test_truncated_genome_text_is_an_input_error(doc, cut):
    text = json.dumps(doc)
    with pytest.raises(InputError):
        loads(text[: int(len(text) * cut)], "<fuzz>")


@pytest.mark.slow
@THOROUGH
@given(doc=st.one_of(json_like, damaged_genomes()), seed=st.integers(0, 2**32))
def test_thousands_of_hostile_genomes_only_raise_documented_errors(doc, seed):
    decode_and_use(doc, seed)
