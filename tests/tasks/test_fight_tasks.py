"""ATTACK, RETREAT and FIGHT OR FLIGHT (sections 4.7, 4.9, 4.10): formulas by hand, the
dark-scene penalty, destruction by the dangerous stack, and one model per scene layout."""

from __future__ import annotations

from pathlib import Path

import creatures
import pytest

from esp.errors import InputError
from esp.tasks.evaluate import EvalRequest, evaluate_genome
from esp.tasks.fight import (
    ATTACK_ANGLES,
    FIGHT_ANGLES,
    FightParams,
    attack_fitness,
    fight_fitness,
    retreat_fitness,
    target_scenario,
)
from esp.tasks.registry import get_task


def test_attack_fitness_by_hand():
    assert attack_fitness(0.0, 2.0) == 1.0
    assert attack_fitness(0.5, 2.0) == pytest.approx(0.75)
    assert attack_fitness(2.5, 2.0) == 0.0
    assert attack_fitness(None, 2.0) == 0.0  # no impact at all


def test_an_impact_in_the_dark_costs_the_penalty():
    task = get_task("attack")
    params = FightParams(dark_penalty=0.5)
    assert task.combine(params, [1.0, 0.5, 0.0, 0.5, 0.0]) == pytest.approx(0.5)
    assert task.combine(params, [1.0, 0.5, 0.0, 0.5, -0.5]) == pytest.approx(0.0)
    assert task.combine(params, [1.0, 1.0, 1.0, 1.0, -0.5]) == pytest.approx(0.5)
    assert len(task.scenarios(params, None)) == len(ATTACK_ANGLES) + 1


@pytest.mark.parametrize("n", [1, 4, 6, 8])
def test_directions_spaces_the_lit_runs_evenly_with_mirror_sides_opposite(n):
    params = get_task("attack").parse_params({"directions": n, "distance_spread": 0.3})
    lit = [s for s in get_task("attack").scenarios(params, None) if not s.info.get("dark")]
    angles = [s.info["angle"] for s in lit]
    assert len(lit) == n and len(set(angles)) == n
    steps = sorted((a % 360.0) for a in angles)
    assert steps == pytest.approx([360.0 * k / n for k in range(n)])
    far = {s.info["angle"]: s.info["distance"] > params.distance for s in lit}
    for angle, is_far in far.items():
        if -angle in far and angle not in (0.0, 180.0):
            assert far[-angle] != is_far
    pairs = get_task("fight_or_flight").scenarios(params, None)
    assert len(pairs) == 2 * n
    with pytest.raises(InputError) as err:
        get_task("attack").parse_params({"directions": 2.5}, "syllabus.toml")
    assert err.value.field == "directions" and err.value.source == "syllabus.toml"


def test_retreat_fitness_by_hand():
    p = FightParams(full_gain=2.0, wrong_weight=1.0)
    assert retreat_fitness(1.0, 0.0, 0.0, 0.0, 0.5, p) == 1.0
    assert retreat_fitness(0.5, 0.0, 0.0, 0.0, 0.5, p) == pytest.approx(0.5)
    assert retreat_fitness(0.5, 0.25, 0.0, 0.0, 0.5, p) == pytest.approx(0.25)
    assert retreat_fitness(0.5, 0.0, 0.1, 0.0, 0.5, p) == pytest.approx(0.3)  # came closer
    assert retreat_fitness(1.0, 0.0, 0.0, 3.14159265 / 4, 0.5, p) == pytest.approx(0.5)


def test_fight_or_flight_weights_the_worse_score_2n_times():
    # n = 2: f+ = 1, f- = 0 -> 1/5; both right everywhere -> 1
    assert fight_fitness([1.0, 0.0, 0.0, 1.0]) == pytest.approx(1 / 5)
    assert fight_fitness([1.0, 1.0, 1.0, 1.0]) == pytest.approx(1.0)
    # one perfect worse-score beats perfect better-scores everywhere (section 4.10)
    n = len(FIGHT_ANGLES)
    one_min = [1.0, 1.0] + [0.0, 0.0] * (n - 1)
    all_max = [1.0, 0.0] * n
    assert fight_fitness(one_min) > fight_fitness(all_max)
    assert fight_fitness([0.6, 0.2, 0.4, 0.8]) == pytest.approx((0.7 + 4 * 0.3) / 5)


def test_touching_the_stack_scores_nothing_in_retreat():
    params = {"duration": 1.0}
    near = target_scenario(FightParams(duration=1.0), "stack", 0.0, distance=0.25)
    ev = evaluate_genome(creatures.rigid_box(), EvalRequest(task="retreat", params=params),
                         scenarios=[near])
    (figures,) = ev.details["scenarios"]
    assert ev.failure is None and figures["destroyed"] is True and figures["score"] == 0.0


def test_fight_or_flight_runs_disc_and_stack_scenes_on_their_own_models():
    ev = evaluate_genome(creatures.paddler(), EvalRequest(task="fight_or_flight",
                                                          params={"duration": 0.5}))
    names = [s["scenario"] for s in ev.details["scenarios"]]
    assert ev.failure is None
    assert [n.split()[0] for n in names] == ["disc", "stack"] * len(FIGHT_ANGLES)


@pytest.mark.parametrize("task", ["attack", "retreat", "fight_or_flight"])
def test_distance_spread_moves_targets_nearer_and_further_mirror_sides_opposite(task):
    import numpy as np

    spec = get_task(task)
    rng = np.random.default_rng(0)
    plain = spec.scenarios(spec.parse_params({}, "test"), rng)
    spread = spec.scenarios(spec.parse_params({"distance_spread": 0.2}, "test"), rng)
    assert [s.info for s in plain] == [
        {**s.info, **({"distance": 2.5} if "distance" in s.info else {})} for s in spread]
    by_angle = {}
    for s in spread:
        if "distance" in s.info:
            by_angle.setdefault(s.info["angle"], set()).add(s.info["distance"])
    assert {d for ds in by_angle.values() for d in ds} >= {2.0, 3.0}
    for angle, ds in by_angle.items():
        assert len(ds) == 1  # a direction's disc and stack are as far
        if -angle in by_angle and angle > 0:
            assert ds.pop() + by_angle[-angle].copy().pop() == pytest.approx(5.0)


def test_striking_on_the_spot_earns_nothing_and_is_penalised_in_the_dark():
    ev = evaluate_genome(creatures.paddler(), EvalRequest(
        task="attack", params={"duration": 2.0, "impact_ratio": 1.05}))
    lit, dark = ev.details["scenarios"][:-1], ev.details["scenarios"][-1]
    assert all(s["impact"] for s in lit) and dark["impact"] is True
    assert all(s["impact_distance"] > 0.9 * s["start_distance"] for s in lit)
    assert dark["score"] == -0.5 and ev.fitness == 0.0


def test_miss_lengths_scores_an_impact_by_body_lengths_from_the_disc():
    # The paddler stomps (1.05 body weights) a step after the start, 1.5 body lengths
    # from a disc 1 m ahead: the paper's score is a sliver of the start distance.
    front = [target_scenario(FightParams(duration=2.0), "disc", 0.0, distance=1.0)]
    params = {"duration": 2.0, "impact_ratio": 1.05}

    def scored(**extra):
        ev = evaluate_genome(creatures.paddler(), EvalRequest(
            task="attack", params={**params, **extra}), scenarios=front)
        return ev.details["scenarios"][0]

    plain = scored()
    d0, d_hit = plain["start_distance"], plain["impact_distance"]
    length = d_hit / plain["impact_body_lengths"]
    assert 0.0 < d_hit < d0 and plain["score"] > 0.0
    assert scored(miss_lengths=2.0 * d0 / length)["score"] == plain["score"]  # d0 nearer
    assert scored(miss_lengths=1.0)["score"] == 0.0  # 1.5 body lengths out: a miss
    between = (d_hit + d0) / 2
    assert scored(miss_lengths=between / length)["score"] == pytest.approx(
        1.0 - d_hit / between)


def test_approach_credit_shapes_attack_by_paying_for_coming_closer_without_a_strike():
    from esp.genome.codec import load_genome

    seeker = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "light_seeker.json")
    front = [target_scenario(FightParams(duration=6.0), "disc", 0.0, distance=1.5)]
    # an impact level no gait reaches: no strike, so the paper's score is 0
    params = {"duration": 6.0, "impact_ratio": 50.0}
    plain = evaluate_genome(seeker, EvalRequest(task="attack", params=params),
                            scenarios=front)
    shaped = evaluate_genome(seeker, EvalRequest(task="attack", params={
        **params, "approach_credit": 0.5}), scenarios=front)
    (figures,) = shaped.details["scenarios"]
    assert plain.details["scenarios"][0]["score"] == 0.0 and figures["impact"] is False
    assert 0.0 < figures["score"] <= 0.5
    # The credit is for the nearest approach, which both runs report in body lengths.
    from esp.body.express import express

    closest = plain.details["scenarios"][0]["closest_body_lengths"]
    assert figures["closest_body_lengths"] == closest
    nearest = closest * express(seeker).body_length
    assert figures["score"] == pytest.approx(0.5 * (1.0 - nearest / figures["start_distance"]))


def test_an_impact_must_beat_the_creature_s_own_gait_peak():
    # The paddler's stomps reach 1.05 body weights; a creature whose gaits already press
    # that hard (genome.gait_peak) needs impact_margin more before a stomp counts.
    import dataclasses

    request = EvalRequest(task="attack", params={"duration": 2.0, "impact_ratio": 1.05})
    stomper = dataclasses.replace(creatures.paddler(), gait_peak=1.0)
    ev = evaluate_genome(stomper, request)
    assert not any(s["impact"] for s in ev.details["scenarios"])
    assert all(s["impact_level_body_weights"] == pytest.approx(1.5)
               for s in ev.details["scenarios"][:-1])
    # A light-footed creature (gait peak + margin under impact_ratio) keeps impact_ratio.
    light = evaluate_genome(dataclasses.replace(stomper, gait_peak=0.01), request)
    assert all(s["impact"] for s in light.details["scenarios"])
    assert light.details["scenarios"][0]["impact_level_body_weights"] == pytest.approx(1.05)
