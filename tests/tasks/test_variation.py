"""Scenario variation (esp.tasks.variation): each scene turned and scaled within its
bounds, pairs kept together, lead-in walks made longer, empty scenes and held-out
scenarios untouched, and an evaluation a pure function of its request."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from esp.genome.codec import load_genome
from esp.tasks.evaluate import EvalRequest, evaluate_genome, prepare
from esp.tasks.registry import get_task
from esp.tasks.variation import vary_scenarios

SEEKER = load_genome(Path(__file__).parents[2] / "zoo" / "light_seeker.json")


def task_scenarios(name: str, **params):
    task = get_task(name)
    return task.scenarios(task.parse_params(params), np.random.default_rng(0))


def polar_of(xy):
    return math.degrees(math.atan2(xy[1], xy[0])), math.hypot(xy[0], xy[1])


def test_lights_and_paths_turn_and_scale_within_bounds():
    base = task_scenarios("move_to_light")
    varied = vary_scenarios(base, np.random.default_rng(3), 20.0, 0.25)
    assert len(varied) == len(base)
    turns = []
    for b, v in zip(base, varied, strict=True):
        a0, d0 = polar_of(b.scene.lights[0].position)
        a1, d1 = polar_of(v.scene.lights[0].position)
        turn = (a1 - a0 + 180.0) % 360.0 - 180.0
        assert abs(turn) <= 20.0 and 0.75 * d0 <= d1 <= 1.25 * d0
        assert v.scene.lights[0].position[2] == b.scene.lights[0].position[2]  # height kept
        assert v.info["varied_angle"] == pytest.approx(turn)
        assert v.info["varied_scale"] == pytest.approx(d1 / d0)
        turns.append(turn)
        for bp, vp in zip(b.light_paths, v.light_paths, strict=True):
            if bp is None:
                assert vp is None
                continue
            for (t0, q0), (t1, q1) in zip(bp, vp, strict=True):
                assert t0 == t1
                assert math.hypot(*q1[:2]) == pytest.approx(math.hypot(*q0[:2]) * d1 / d0)
    assert len({round(t, 6) for t in turns}) == len(turns)  # one draw per scene
    # the moving light has a path, and it moved with its scene
    assert any(p is not None for v in varied for p in v.light_paths)


def test_a_direction_s_disc_and_stack_share_a_draw_and_the_dark_scene_stays():
    fight = vary_scenarios(task_scenarios("fight_or_flight"), np.random.default_rng(5),
                           30.0, 0.3)
    for disc, stack in zip(fight[::2], fight[1::2], strict=True):
        assert disc.scene.targets[0].kind == "disc" and stack.scene.targets[0].kind == "stack"
        assert disc.scene.targets[0].position == stack.scene.targets[0].position
    attack = task_scenarios("attack")
    varied = vary_scenarios(attack, np.random.default_rng(5), 30.0, 0.3)
    assert varied[-1] is attack[-1] and not attack[-1].scene.targets  # the dark scene
    assert all(v.scene.targets[0].position != b.scene.targets[0].position
               for b, v in zip(attack[:-1], varied[:-1], strict=True))


def test_requests_vary_their_scenes_by_seed_and_never_given_scenarios():
    def lights(request, scenarios=None):
        return [s.scene.lights[0].position for s in prepare(SEEKER, request, scenarios)[2]]

    plain = EvalRequest(task="turn_to_light", seed=1)
    varied = EvalRequest(task="turn_to_light", seed=1, variation=(25.0, 0.2))
    other = EvalRequest(task="turn_to_light", seed=2, variation=(25.0, 0.2))
    assert lights(varied) == lights(varied)
    assert lights(varied) != lights(plain) and lights(varied) != lights(other)
    given = task_scenarios("turn_to_light")
    assert lights(varied, given) == lights(plain, given)
    # the fitness is a pure function of the request, and the scenes change it
    fit = [evaluate_genome(SEEKER, r).fitness for r in (varied, varied, other)]
    assert fit[0] == fit[1] and fit[0] != fit[2]


def test_lead_in_walks_grow_by_their_own_draw_and_nothing_else_moves():
    base = task_scenarios("strike", friction_spread=0.4, lead_in=0.6)
    varied = vary_scenarios(base, np.random.default_rng(4), 0.0, 0.0, 3.0)
    extra = [v.info["varied_lead_in"] for v in varied]
    assert all(0.0 <= e <= 3.0 for e in extra) and len(set(extra)) == len(extra)
    for b, v, e in zip(base, varied, extra, strict=True):
        assert v.settle == pytest.approx(b.settle + e)  # measured from the walk's end
        assert v.info["lead_in"] == pytest.approx(b.info["lead_in"] + e)
        assert v.duration == b.duration and v.scene == b.scene
    # a strike from standing has no walk to lengthen
    standing = task_scenarios("strike", friction_spread=0.4)
    assert vary_scenarios(standing, np.random.default_rng(4), 0.0, 0.0, 3.0) == standing
    # light scenes draw exactly as without a lead-in variation
    lights = task_scenarios("move_to_light")
    assert vary_scenarios(lights, np.random.default_rng(3), 20.0, 0.25, 3.0) == \
        vary_scenarios(lights, np.random.default_rng(3), 20.0, 0.25)
    # through a request: its seed decides the walks
    request = EvalRequest(task="strike", seed=1, variation=(0.0, 0.0, 3.0),
                          params={"friction_spread": 0.4, "lead_in": 0.6})
    walks = [s.settle for s in prepare(SEEKER, request)[2]]
    assert walks == [s.settle for s in prepare(SEEKER, request)[2]]
    other = EvalRequest(task="strike", seed=2, variation=(0.0, 0.0, 3.0),
                        params={"friction_spread": 0.4, "lead_in": 0.6})
    assert walks != [s.settle for s in prepare(SEEKER, other)[2]]


def test_floor_variation_changes_each_floor_by_its_own_factor_within_the_range():
    base = task_scenarios("forward", friction_spread=0.4)
    varied = vary_scenarios(base, np.random.default_rng(7), 0.0, 0.0, 0.0, 0.5)
    factors = [v.info["varied_friction"] for v in varied]
    assert all(1 / 1.5 <= f <= 1.5 for f in factors) and len(set(factors)) == len(base)
    for b, v, f in zip(base, varied, factors, strict=True):
        assert v.scene.floor_friction == pytest.approx(b.scene.floor_friction * f)
        assert v.duration == b.duration and v.settle == b.settle
    # the same generator draws the same floors; without it nothing changes
    again = vary_scenarios(base, np.random.default_rng(7), 0.0, 0.0, 0.0, 0.5)
    assert [v.scene for v in again] == [v.scene for v in varied]
    assert vary_scenarios(base, np.random.default_rng(7), 0.0, 0.0, 0.0, 0.0) == base
    # through a request: its seed decides the floors
    request = EvalRequest(task="forward", seed=1, variation=(0.0, 0.0, 0.0, 0.5),
                          params={"friction_spread": 0.4})
    floors = [s.scene.floor_friction for s in prepare(SEEKER, request)[2]]
    assert floors == [s.scene.floor_friction for s in prepare(SEEKER, request)[2]]
    other = EvalRequest(task="forward", seed=2, variation=(0.0, 0.0, 0.0, 0.5),
                        params={"friction_spread": 0.4})
    assert floors != [s.scene.floor_friction for s in prepare(SEEKER, other)[2]]
