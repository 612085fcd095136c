"""Random switch networks (esp.genome.switch): wiring, behaviour and generation 0."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from esp.brain.compile import compile_brain
from esp.brain.reference import ReferenceBrain
from esp.evolve.population import Variation, built_frame, initial_population
from esp.evolve.settings import EvolutionSettings
from esp.genome.codec import genome_from_dict, genome_to_dict, load_genome, validate
from esp.genome.limits import DEFAULT_LIMITS
from esp.genome.mutate import Permissions
from esp.genome.switch import random_switch_network
from esp.genome.sync import phenotype_refs

CREATURE = load_genome(Path(__file__).parents[2] / "zoo" / "paper-s3" / "09-retreat.json")
PAIR = ("ATTACK", "RETREAT")


def _sigma(genome, name):
    return next(k.sigma for k in genome.skills if k.name == name)


def _run(genome, readings):
    """Outputs of the two skills' sigma nodes after each brain step, every eye reading
    the given value at that step."""
    muscles, receptors = phenotype_refs(genome)
    spec = compile_brain(genome, muscles, receptors)
    brain = ReferenceBrain(spec, 0.005)
    rows = [spec.row(_sigma(genome, name)) for name in PAIR]
    out = []
    for step, value in enumerate(readings):
        new = brain.step(step, [0.5] * len(muscles), [value] * len(receptors))
        out.append(tuple(new[r] for r in rows))
    return out


@pytest.mark.parametrize("seed", range(6))
def test_a_switch_feeds_one_used_skill_and_its_complement_the_other(seed):
    switched = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR)
    validate(switched)
    assert switched.skills == CREATURE.skills and switched.muscles == CREATURE.muscles
    old = {n.id: n for n in CREATURE.brain}
    new = {n.id: n for n in switched.brain if n.id not in old}
    changed = [n for n in switched.brain if n.id in old and n != old[n.id]]
    # only the two sigma nodes change, each by one more input from the new nodes
    assert sorted(n.id for n in changed) == sorted(_sigma(CREATURE, s) for s in PAIR)
    for n in changed:
        assert n.inputs[:-1] == old[n.id].inputs and n.inputs[-1] in new
    types = sorted(n.type for n in new.values())
    assert types in (["complement", "threshold"], ["complement", "sum", "threshold"],
                     ["complement", "photoreceptor", "threshold"],
                     ["complement", "photoreceptor", "sum", "threshold"])
    assert random_switch_network(np.random.default_rng(seed), CREATURE, PAIR) == switched


@pytest.mark.parametrize("seed", range(6))
def test_the_eye_chooses_the_skill_and_a_latch_holds_the_choice(seed):
    switched = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR)
    latched = any(n.type == "sum" and n.id in n.inputs for n in switched.brain)
    dark, bright = 0.0, 1.0  # under and over any level the switch draws
    # each node but the sigma nodes takes one brain step: a few steps per phase
    out = _run(switched, [dark] * 6 + [bright] * 6 + [dark] * 6)
    before, during, after = out[5], out[11], out[17]
    assert sorted(before) == [0.0, 1.0]  # one skill runs, pandemonium silences the other
    assert during == before[::-1]  # seeing the light hands over to the other skill
    assert after == (during if latched else before)
    assert {True, False} == {
        any(n.type == "sum" and n.id in n.inputs
            for n in random_switch_network(np.random.default_rng(s), CREATURE, PAIR).brain)
        for s in range(6)}


def test_a_creature_without_both_skills_is_left_as_it_is():
    assert random_switch_network(np.random.default_rng(0), CREATURE,
                                 ("ATTACK", "FIGHT OR FLIGHT")) == CREATURE


def test_switch_networks_give_part_of_generation_zero_a_switch_on_the_seed():
    seed = genome_to_dict(CREATURE)
    settings = EvolutionSettings(population=11, fresh_networks=0.2, switch_networks=0.3)
    variation = Variation(permissions=Permissions(body=False, muscles=False, uses=PAIR))
    origins = [i.origin for i in initial_population(settings, variation, [seed])]
    assert origins == ["seed"] + ["mutation"] * 5 + ["switch"] * 3 + ["fresh"] * 2
    # a stage that does not use exactly two skills gets mutants instead
    other = Variation(permissions=Permissions(body=False, muscles=False, uses=("ATTACK",)))
    origins = [i.origin for i in initial_population(settings, other, [seed])]
    assert origins == ["seed"] + ["mutation"] * 8 + ["fresh"] * 2


def _pitch(rotation, direction) -> float:
    """Degrees above the horizontal of a root-frame direction in the built pose."""
    world = rotation @ np.asarray(direction)
    return float(np.degrees(np.arcsin(world[2] / np.linalg.norm(world))))


@pytest.mark.parametrize("seed", range(4))
def test_a_pitched_switch_grows_a_new_eye_at_that_pitch_and_a_level_in_range(seed):
    rotation = built_frame(CREATURE, DEFAULT_LIMITS)[0]
    switched = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR,
                                     eye_pitch=(-75.0, -45.0, rotation), levels=(0.7, 0.9))
    validate(switched)
    new_eyes = [p for p in switched.photoreceptors if p not in CREATURE.photoreceptors]
    assert len(new_eyes) == 1
    assert -75.0 - 1e-6 <= _pitch(rotation, new_eyes[0].direction) <= -45.0 + 1e-6
    level = next(n.params["level"] for n in switched.brain
                 if n.type == "threshold" and n.id not in {m.id for m in CREATURE.brain})
    assert 0.7 <= level <= 0.9


def _heading(rotation, direction) -> float:
    """World angle in degrees of a root-frame direction's horizontal part, built pose."""
    world = rotation @ np.asarray(direction)
    return float(np.degrees(np.arctan2(world[1], world[0])))


def _readings(genome, lit):
    """Outputs of the two skills' sigma nodes after 6 brain steps, the eyes whose node
    ids are in `lit` reading 1, every other eye 0."""
    muscles, receptors = phenotype_refs(genome)
    spec = compile_brain(genome, muscles, receptors)
    brain = ReferenceBrain(spec, 0.005)
    refs = {n.ref for n in genome.brain if n.id in lit}
    values = [1.0 if r in refs else 0.0 for r in receptors]
    rows = [spec.row(_sigma(genome, name)) for name in PAIR]
    for step in range(6):
        new = brain.step(step, [0.5] * len(muscles), values)
    return tuple(new[r] for r in rows)


@pytest.mark.parametrize("seed", range(4))
def test_a_paired_switch_has_two_mirrored_eyes_and_either_one_switches(seed):
    rotation, heading, _ = built_frame(CREATURE, DEFAULT_LIMITS)
    switched = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR,
                                     eye_pitch=(-50.0, -40.0, rotation),
                                     eye_sides=(45.0, 60.0, heading), levels=(0.8, 0.9))
    validate(switched)
    new_eyes = [p for p in switched.photoreceptors if p not in CREATURE.photoreceptors]
    assert len(new_eyes) == 2
    pitches = [_pitch(rotation, e.direction) for e in new_eyes]
    assert -50.0 - 1e-6 <= pitches[0] <= -40.0 + 1e-6
    assert pitches[1] == pytest.approx(pitches[0])
    sides = [(_heading(rotation, e.direction) - np.degrees(heading) + 180.0) % 360.0 - 180.0
             for e in new_eyes]
    assert 45.0 - 1e-6 <= sides[0] <= 60.0 + 1e-6 and sides[1] == pytest.approx(-sides[0])
    eye_nodes = [n.id for n in switched.brain if n.type == "photoreceptor"
                 and n.ref.gene in {e.id for e in new_eyes}]
    dark = _readings(switched, set())
    assert sorted(dark) == [0.0, 1.0]
    for eye in eye_nodes:  # either eye alone hands over to the other skill
        assert _readings(switched, {eye}) == dark[::-1]
    # the creature's own eyes do not
    assert _readings(switched, {n.id for n in CREATURE.brain
                                if n.type == "photoreceptor"}) == dark


@pytest.mark.parametrize("sides, new_eyes", [((None, None), 1), ((45.0, 60.0), 2)])
def test_a_stage_asking_for_pitched_switch_eyes_gets_them_in_generation_zero(sides, new_eyes):
    seed = genome_to_dict(CREATURE)
    settings = EvolutionSettings(population=7, switch_networks=0.5, switch_eye_pitch_min=-70.0,
                                 switch_eye_pitch_max=-50.0, switch_eye_side_min=sides[0],
                                 switch_eye_side_max=sides[1], switch_level_min=0.8,
                                 switch_level_max=0.9)
    variation = Variation(permissions=Permissions(body=False, muscles=False, uses=PAIR))
    rotation = built_frame(CREATURE, DEFAULT_LIMITS)[0]
    grown = [i for i in initial_population(settings, variation.with_settings(settings), [seed])
             if i.origin == "switch"]
    assert len(grown) == 3
    for individual in grown:
        eyes = individual.genome["photoreceptors"][len(CREATURE.photoreceptors):]
        assert len(eyes) == new_eyes
        for eye in eyes:
            assert -70.0 - 1e-6 <= _pitch(rotation, eye["direction"]) <= -50.0 + 1e-6


@pytest.mark.parametrize("seed", range(6))
def test_a_switch_can_be_asked_to_latch_and_hand_over_to_the_second_skill(seed):
    switched = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR,
                                     latched=1.0, to_second=1.0)
    assert any(n.type == "sum" and n.id in n.inputs for n in switched.brain)
    out = _run(switched, [0.0] * 6 + [1.0] * 6 + [0.0] * 6)
    assert out[5] == (1.0, 0.0)  # ATTACK until the eye fires,
    assert out[11] == out[17] == (0.0, 1.0)  # then RETREAT, held
    # the other way round, never latched
    other = random_switch_network(np.random.default_rng(seed), CREATURE, PAIR,
                                  latched=0.0, to_second=0.0)
    assert not any(n.type == "sum" and n.id in n.inputs for n in other.brain)
    out = _run(other, [0.0] * 6 + [1.0] * 6 + [0.0] * 6)
    assert out[5] == out[17] == (0.0, 1.0) and out[11] == (1.0, 0.0)


def test_a_stage_asking_for_latched_ordered_switches_gets_them_in_generation_zero():
    from esp.errors import InputError
    from esp.evolve.settings import settings_from_dict

    seed = genome_to_dict(CREATURE)
    settings = EvolutionSettings(population=9, switch_networks=0.5, switch_latched=1.0,
                                 switch_to_second=1.0)
    variation = Variation(permissions=Permissions(body=False, muscles=False, uses=PAIR)
                          ).with_settings(settings)
    switched = [genome_from_dict(i.genome) for i in initial_population(settings, variation,
                                                                       [seed])
                if i.origin == "switch"]
    assert len(switched) == 4
    for g in switched:
        out = _run(g, [0.0] * 6 + [1.0] * 6 + [0.0] * 6)
        assert out[5] == (1.0, 0.0) and out[17] == (0.0, 1.0)
    for key in ("switch_latched", "switch_to_second"):
        with pytest.raises(InputError, match=rf"s\.toml.*{key}.*chance in \[0, 1\]"):
            settings_from_dict({key: 1.5}, "s.toml")
