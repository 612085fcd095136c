"""Random approach networks (esp.genome.approach): eyes, wiring, behaviour, generation 0."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from wiring import eye_side, new_eyes, node_outputs, sigma_id

from esp.evolve.population import Variation, built_frame, initial_population
from esp.evolve.settings import EvolutionSettings
from esp.genome import approach
from esp.genome.approach import random_approach_network
from esp.genome.codec import genome_from_dict, genome_to_dict, load_genome, validate
from esp.genome.limits import DEFAULT_LIMITS
from esp.genome.mutate import Permissions
from esp.genome.steer import eye_directions
from esp.method.control import evaluate_driven
from esp.method.encapsulate import encapsulate
from esp.tasks.evaluate import EvalRequest

ZOO = Path(__file__).parents[2] / "zoo"
STEERER = load_genome(ZOO / "seed2-steer.json")  # TURN TO LIGHT from a steering network
USES = ("TURN TO LIGHT", "FORWARD LOCOMOTION")   # steer, walk


def _approaching(genome, seed):
    frame = built_frame(genome, DEFAULT_LIMITS)
    return random_approach_network(np.random.default_rng(seed), genome, USES, frame), frame


def _band(genome, grown):
    old = {n.id for n in genome.brain}
    return next(n.params["level"] for n in grown.brain
                if n.id not in old and n.type == "threshold" and n.params["level"] > 0.1)


@pytest.mark.parametrize("seed", range(6))
def test_two_mirrored_forward_eyes_and_only_the_two_sigmas_rewired(seed):
    grown, (rotation, heading, _) = _approaching(STEERER, seed)
    validate(grown)
    assert grown.skills == STEERER.skills and grown.muscles == STEERER.muscles
    eyes = new_eyes(STEERER, grown)
    assert len(eyes) == 2 and all(p.segment == STEERER.root for p in eyes)
    left, right = (eye_side(p, rotation, heading) for p in eyes)
    lo, hi = approach.SIDE_RANGE
    assert lo <= left <= hi and right == pytest.approx(-left)
    old = {n.id: n for n in STEERER.brain}
    changed = sorted(n.id for n in grown.brain if n.id in old and n != old[n.id])
    assert changed == sorted(sigma_id(STEERER, s) for s in USES)


@pytest.mark.parametrize("seed", range(6))
def test_it_walks_while_the_light_is_ahead_and_steers_otherwise(seed):
    grown, _ = _approaching(STEERER, seed)
    eyes = new_eyes(STEERER, grown)
    band = _band(STEERER, grown)

    # what the network sends each sigma (the creature's own skills send theirs too)
    sent = [next(grown.brain[k] for k in range(len(grown.brain))
                 if grown.brain[k].id == sigma_id(grown, s)).inputs[-1] for s in USES]

    def runs(left, right):
        return node_outputs(grown, eyes, (left, right), sent)

    assert runs(0.5, 0.5) == (0.0, 1.0)                     # ahead: walk
    assert runs(0.8, 0.1) == (1.0, 0.0) == runs(0.1, 0.8)   # off to a side: steer
    assert runs(0.0, 0.0) == (1.0, 0.0)                     # out of sight: steer
    # the bearing does not depend on how bright the light is: the same ratio of
    # readings, far (dim) or near (bright), gives the same choice
    ratio = (1.0 + 0.8 * band) / (1.0 - 0.8 * band)         # |l - r| / (l + r) = 0.8 band
    assert runs(0.05 * ratio, 0.05) == runs(0.15 * ratio, 0.15) == (0.0, 1.0)
    ratio = (1.0 + 1.2 * band) / (1.0 - 1.2 * band)
    assert runs(0.05 * ratio, 0.05) == runs(0.15 * ratio, 0.15) == (1.0, 0.0)


def test_a_creature_without_both_skills_is_left_as_it_is():
    frame = built_frame(STEERER, DEFAULT_LIMITS)
    rng = np.random.default_rng(0)
    assert random_approach_network(rng, STEERER, ("TURN TO LIGHT", "STRIKE"), frame) == \
        STEERER


def test_an_approach_network_walks_to_the_light_where_both_skills_at_once_do_not():
    # real physics, MOVE TO LIGHT's training lights: eyes at +-30 degrees, bearing
    # threshold 0.45 (docs/results.md), against both used skills driven at 1 together
    request = EvalRequest(task="move_to_light", params={"duration": 12.0, "settle": 1.0,
                                                        "reach_by": 0.7})
    frame = built_frame(STEERER, DEFAULT_LIMITS)
    grown = None
    for seed in range(50):
        g = random_approach_network(np.random.default_rng(seed), STEERER, USES, frame)
        if abs(_band(STEERER, g) - 0.45) < 0.05:
            grown = g
            break
    assert grown is not None
    eyes = new_eyes(STEERER, grown)
    rotation, heading, axis = frame
    at_30 = eye_directions(np.random.default_rng(0), np.asarray(rotation), heading, axis,
                           (30.0, 30.0))
    aimed = {p.id: replace(p, direction=d) for p, d in zip(eyes, at_30, strict=True)}
    grown = replace(grown, photoreceptors=tuple(aimed.get(p.id, p)
                                                for p in grown.photoreceptors))
    together = evaluate_driven(STEERER, request, {s: 1.0 for s in USES}).fitness
    moving = evaluate_driven(encapsulate(grown, "MOVE TO LIGHT"), request,
                             {"MOVE TO LIGHT": 1.0}).fitness
    assert moving > together + 0.3


def test_approach_networks_take_their_share_of_generation_zero():
    seed = genome_to_dict(STEERER)
    settings = EvolutionSettings(population=11, steering_networks=0.2,
                                 approach_networks=0.3)
    eyes = Permissions(body=False, muscles=False, photoreceptors=True, uses=USES)
    population = initial_population(settings, Variation(permissions=eyes), [seed])
    origins = [i.origin for i in population]
    assert origins == ["seed"] + ["mutation"] * 5 + ["approach"] * 3 + ["steer"] * 2
    assert all(len(i.genome["photoreceptors"]) == len(seed["photoreceptors"]) + 2
               for i in population if i.origin == "approach")
    blind = Permissions(body=False, muscles=False, photoreceptors=False, uses=USES)
    origins = [i.origin for i in initial_population(settings, Variation(permissions=blind),
                                                    [seed])]
    assert origins == ["seed"] + ["mutation"] * 10


def test_the_stage_settings_put_approach_eyes_behind_for_walking_away():
    # RETREAT's approach networks look back: a light straight behind is seen by both
    # eyes alike and the creature walks on, anywhere else it turns away
    seed = genome_to_dict(STEERER)
    settings = EvolutionSettings(population=5, approach_networks=0.5,
                                 approach_side_min=140.0, approach_side_max=140.0)
    eyes = Permissions(body=False, muscles=False, photoreceptors=True, uses=USES)
    variation = Variation(permissions=eyes).with_settings(settings)
    rotation, heading, _ = built_frame(STEERER, DEFAULT_LIMITS)
    grown = [genome_from_dict(i.genome, "<test>")
             for i in initial_population(settings, variation, [seed])
             if i.origin == "approach"]
    assert len(grown) == 2
    for g in grown:
        sides = sorted(eye_side(p, rotation, heading) for p in new_eyes(STEERER, g))
        assert sides == pytest.approx([-140.0, 140.0])
