"""Random steering networks (esp.genome.steer): eyes, wiring, behaviour, generation 0."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from wiring import eye_side, new_eyes, sigma_id, sigma_outputs

from esp.evolve.population import Variation, built_frame, initial_population
from esp.evolve.settings import EvolutionSettings
from esp.genome.codec import genome_from_dict, genome_to_dict, load_genome, validate
from esp.genome.limits import DEFAULT_LIMITS
from esp.genome.mutate import Permissions
from esp.genome.steer import random_steering_network
from esp.tasks.evaluate import EvalRequest, evaluate_genome

ZOO = Path(__file__).parents[2] / "zoo"
WALKER = load_genome(ZOO / "paper-s2" / "03-right-turn.json")  # root x keeps its heading
ROLLER = load_genome(ZOO / "paper-s3" / "03-right-turn.json")  # rolls about root y
TURNS = ("LEFT TURN", "RIGHT TURN")


def _steered(genome, seed):
    frame = built_frame(genome, DEFAULT_LIMITS)
    return random_steering_network(np.random.default_rng(seed), genome, TURNS, frame), frame


def _sigmas(genome, eyes, readings):
    return sigma_outputs(genome, eyes, readings, TURNS)


@pytest.mark.parametrize("seed", range(6))
def test_two_mirrored_eyes_on_the_root_and_only_the_turns_rewired(seed):
    steered, (rotation, heading, _) = _steered(WALKER, seed)
    validate(steered)
    assert steered.skills == WALKER.skills and steered.muscles == WALKER.muscles
    eyes = new_eyes(WALKER, steered)
    assert len(eyes) == 2 and all(p.segment == WALKER.root for p in eyes)
    world = [rotation @ np.asarray(p.direction) for p in eyes]
    angles = [math.atan2(w[1], w[0]) - heading for w in world]
    left, right = (math.remainder(a, math.tau) for a in angles)
    assert left > 0.0 and right == pytest.approx(-left) and world[0][2] == \
        pytest.approx(world[1][2])
    old = {n.id: n for n in WALKER.brain}
    changed = sorted(n.id for n in steered.brain if n.id in old and n != old[n.id])
    assert changed == sorted(sigma_id(WALKER, s) for s in TURNS)
    assert random_steering_network(np.random.default_rng(seed), WALKER, TURNS,
                                   built_frame(WALKER, DEFAULT_LIMITS)) == steered


@pytest.mark.parametrize("seed", range(8))
def test_the_brighter_side_turns_one_way_the_other_the_other_way_level_stops(seed):
    steered, _ = _steered(WALKER, seed)
    eyes = new_eyes(WALKER, steered)
    left = _sigmas(steered, eyes, (0.6, 0.2))
    right = _sigmas(steered, eyes, (0.2, 0.6))
    assert sorted(left) == [0.0, 1.0] and right == left[::-1]
    assert _sigmas(steered, eyes, (0.4, 0.4)) == (0.0, 0.0)  # aimed: no turn
    searching = any(n.type == "complement" for n in steered.brain
                    if n.id not in {m.id for m in WALKER.brain})
    blind = _sigmas(steered, eyes, (0.0, 0.0))
    assert sorted(blind) == ([0.0, 1.0] if searching else [0.0, 0.0])


def test_a_roller_gets_its_eyes_on_the_axle_ends():
    steered, (rotation, heading, axis) = _steered(ROLLER, 0)
    assert axis == 1
    eyes = new_eyes(ROLLER, steered)
    assert [tuple(p.direction) for p in eyes] in ([(0.0, 1.0, 0.0), (0.0, -1.0, 0.0)],
                                                    [(0.0, -1.0, 0.0), (0.0, 1.0, 0.0)])
    w = rotation @ np.asarray(eyes[0].direction)  # the left eye is on the heading's left
    assert math.cos(heading) * w[1] - math.sin(heading) * w[0] > 0.0


def test_a_creature_without_both_turns_is_left_as_it_is():
    frame = built_frame(WALKER, DEFAULT_LIMITS)
    rng = np.random.default_rng(0)
    assert random_steering_network(rng, WALKER, ("LEFT TURN", "STRIKE"), frame) == WALKER


def test_a_network_steering_towards_the_light_turns_the_creature_to_it():
    # real physics: the first networks wired left eye -> LEFT TURN, on TURN TO LIGHT
    request = EvalRequest(task="turn_to_light", params={"duration": 8.0, "settle": 1.0})
    bare = evaluate_genome(WALKER, request).fitness
    scores = []
    for seed in range(12):
        steered, _ = _steered(WALKER, seed)
        eyes = new_eyes(WALKER, steered)
        if _sigmas(steered, eyes, (0.6, 0.2))[0] == 1.0:
            scores.append(evaluate_genome(steered, request).fitness)
        if len(scores) == 2:
            break
    assert len(scores) == 2 and min(scores) > bare + 0.2


def test_steering_networks_take_their_share_of_generation_zero():
    seed = genome_to_dict(WALKER)
    settings = EvolutionSettings(population=11, fresh_networks=0.2, switch_networks=0.1,
                                 steering_networks=0.2)
    eyes = Permissions(body=False, muscles=False, photoreceptors=True, uses=TURNS)
    population = initial_population(settings, Variation(permissions=eyes), [seed])
    origins = [i.origin for i in population]
    assert origins == ["seed"] + ["mutation"] * 5 + ["steer"] * 2 + ["switch"] + ["fresh"] * 2
    assert all(len(i.genome["photoreceptors"]) == len(seed["photoreceptors"]) + 2
               for i in population if i.origin == "steer")
    # a stage that may not grow eyes gets mutants instead
    blind = Permissions(body=False, muscles=False, photoreceptors=False, uses=TURNS)
    origins = [i.origin for i in initial_population(settings, Variation(permissions=blind),
                                                    [seed])]
    assert origins == ["seed"] + ["mutation"] * 7 + ["switch"] + ["fresh"] * 2


@pytest.mark.parametrize("sides", [(100.0, 160.0), (140.0, 140.0)])
def test_steering_eyes_can_look_behind(sides):
    # TURN FROM LIGHT holds a light straight behind only with eyes that see it there
    frame = built_frame(WALKER, DEFAULT_LIMITS)
    rotation, heading, _ = frame
    for seed in range(4):
        steered = random_steering_network(np.random.default_rng(seed), WALKER, TURNS, frame,
                                          sides=sides)
        side, other = (eye_side(p, rotation, heading) for p in new_eyes(WALKER, steered))
        assert sides[0] - 1e-6 <= side <= sides[1] + 1e-6
        assert other == pytest.approx(-side)


def test_the_stage_settings_choose_where_steering_eyes_look():
    seed = genome_to_dict(WALKER)
    settings = EvolutionSettings(population=4, steering_networks=0.75,
                                 steering_side_min=150.0, steering_side_max=150.0)
    eyes = Permissions(body=False, muscles=False, photoreceptors=True, uses=TURNS)
    variation = Variation(permissions=eyes).with_settings(settings)
    rotation, heading, _ = built_frame(WALKER, DEFAULT_LIMITS)
    steered = [i for i in initial_population(settings, variation, [seed])
               if i.origin == "steer"]
    assert len(steered) == 2
    for individual in steered:
        grown = genome_from_dict(individual.genome, "<test>")
        assert abs(eye_side(new_eyes(WALKER, grown)[0], rotation, heading)) == \
            pytest.approx(150.0)
