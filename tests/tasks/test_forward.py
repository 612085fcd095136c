"""FORWARD LOCOMOTION: the paper's fitness formula, and that known exploits score low."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import creatures
import pytest

from esp.genome.codec import genome_to_dict, load_genome
from esp.tasks.evaluate import EvalRequest, evaluate, evaluate_genome
from esp.tasks.locomotion import ForwardParams, forward_fitness

FORWARD = EvalRequest(task="forward", params={"duration": 4.0})


def zoo_walk_figures(**params) -> dict:
    """zoo/forward's figures on a 3-s FORWARD LOCOMOTION trial with these params."""
    walker = load_genome(Path(__file__).parents[2] / "zoo" / "forward.json")
    ev = evaluate_genome(walker, EvalRequest(task="forward", params={"duration": 3.0,
                                                                     **params}))
    assert ev.failure is None, ev.failure
    return ev.details["scenarios"][0]


def speed_of(evaluation) -> float:
    assert evaluation.failure is None, evaluation.failure
    return evaluation.details["scenarios"][0]["speed"]


def test_fitness_puts_speed_first_and_efficiency_second():
    p = ForwardParams()
    slow_efficient = forward_fitness(0.10, 0.99, p.step, p.max_speed)
    fast_wasteful = forward_fitness(0.10 + p.step, 0.0, p.step, p.max_speed)
    assert fast_wasteful > slow_efficient
    same_step_better = forward_fitness(0.11, 0.9, p.step, p.max_speed)
    same_step_worse = forward_fitness(0.11, 0.1, p.step, p.max_speed)
    assert same_step_better > same_step_worse


def test_fitness_caps_speed_at_max_speed():
    p = ForwardParams()
    assert forward_fitness(100.0, 1.0, p.step, p.max_speed) == forward_fitness(
        p.max_speed, 1.0, p.step, p.max_speed)
    assert forward_fitness(0.0, 0.0, p.step, p.max_speed) == 0.0


def test_a_rigid_body_without_moving_parts_does_not_travel():
    ev = evaluate_genome(creatures.rigid_box(), FORWARD)
    assert speed_of(ev) < 0.005
    assert ev.fitness < 0.01


def test_falling_over_at_the_start_is_not_paid_for():
    ev = evaluate_genome(creatures.tall_pole(), FORWARD)
    assert speed_of(ev) < 0.03


def test_interpenetrating_segments_release_no_energy():
    ev = evaluate_genome(creatures.overlapping_twins(), FORWARD)
    assert speed_of(ev) < 0.005


def test_muscles_across_a_fixed_joint_move_nothing():
    ev = evaluate_genome(creatures.paddler(joint_type="fixed"), FORWARD)
    assert speed_of(ev) < 0.005


def test_limbs_flung_at_absurd_speed_are_a_failure_not_a_fitness():
    # Far stronger than any valid genome may be: the paddle is flung, the rollout fails.
    wild = creatures.paddler(strength=5e7, frequency=4.0)
    ev = evaluate_genome(wild, FORWARD)
    assert ev.failure is not None
    assert ev.fitness == 0.0


def test_degenerate_segment_sizes_are_rejected_with_a_reason():
    genome = creatures.rigid_box()
    tiny = dataclasses.replace(genome, segments=(dataclasses.replace(
        genome.segments[0], size=(0.001, 0.1, 0.05)),))
    ev = evaluate(genome_to_dict(tiny), FORWARD)
    assert ev.fitness == 0.0
    assert "size" in ev.failure


def test_the_same_request_gives_the_same_evaluation():
    genome = genome_to_dict(creatures.paddler())
    assert evaluate(genome, FORWARD) == evaluate(genome, FORWARD)


@pytest.mark.parametrize("params", [{"duration": -1.0}, {"speed": 1.0}, {"step": float("nan")}])
def test_bad_task_parameters_are_a_clear_failure(params):
    ev = evaluate(genome_to_dict(creatures.rigid_box()), EvalRequest(task="forward", params=params))
    assert ev.fitness == 0.0 and ev.failure


def test_the_cached_passive_twin_is_the_one_a_fresh_rollout_gives():
    from esp.tasks import twins

    first = creatures.paddler(frequency=1.0)
    second = creatures.paddler(frequency=3.0)  # same body, other brain
    twins._SLACK_CACHE.clear()
    evaluate_genome(first, FORWARD)
    from_cache = evaluate_genome(second, FORWARD)
    twins._SLACK_CACHE.clear()
    fresh = evaluate_genome(second, FORWARD)
    assert from_cache == fresh
    assert from_cache.details["scenarios"][0]["passive_speed"] >= 0.0


def test_a_body_held_in_one_posture_earns_nothing_whatever_it_does():
    # Constant drive: the statue twin is the creature itself, so nothing it does while
    # holding that posture (toppling, creeping, rolling) counts as locomotion.
    held = creatures.paddler(frequency=2.0)
    brain = tuple(dataclasses.replace(n, type="constant", params={"value": 0.8})
                  if n.type == "sinusoidal" else n for n in held.brain)
    ev = evaluate_genome(dataclasses.replace(held, brain=brain), FORWARD)
    assert ev.failure is None
    assert speed_of(ev) == 0.0


def test_a_friction_spread_trains_on_three_floors_and_scores_their_mean():
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.tasks.registry import training_frictions

    genome = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "forward.json")
    one = evaluate_genome(genome, FORWARD)
    three = evaluate_genome(genome, dataclasses.replace(
        FORWARD, params={**FORWARD.params, "friction_spread": 0.4}))
    assert training_frictions(0.4) == (1.0, 0.714, 1.4)
    rows = three.details["scenarios"]
    assert [r["scenario"] for r in rows] == ["flat", "floor friction 0.714", "floor friction 1.4"]
    # The friction-1 floor is the one floor of the plain task; the others are other physics.
    assert rows[0]["score"] == one.fitness > 0
    assert rows[2]["score"] != rows[0]["score"]
    assert three.fitness == pytest.approx(sum(r["score"] for r in rows) / 3)


def test_five_floors_add_two_between_and_a_bad_count_names_the_field():
    from esp.errors import InputError
    from esp.tasks.registry import flat_ground, get_task, training_frictions

    assert training_frictions(0.4, 5) == (1.0, 0.714, 0.845, 1.183, 1.4)
    params = get_task("right_turn").parse_params({"friction_spread": 0.4, "floors": 5})
    assert [s.scene.floor_friction for s in flat_ground(params)] == [1.0, 0.714, 0.845,
                                                                      1.183, 1.4]
    for bad in (4, 1, 2.5):
        with pytest.raises(InputError, match="floors"):
            get_task("forward").parse_params({"friction_spread": 0.4, "floors": bad},
                                             "syllabus.toml")


def test_max_press_scales_a_hard_stepping_gait_by_its_hardest_step():
    # zoo/forward walks pressing more than 1.5 body weights over 50 ms: max_press 1.5
    # scales its score by 1.5 / peak; a cap above the peak changes nothing.
    def run(max_press):
        return zoo_walk_figures(max_press=max_press)

    plain, soft = run(0.0), run(1.5)
    loose = run(plain["peak_body_weights"] + 0.1)
    assert plain["score"] > 0.2 and plain["peak_body_weights"] > 1.5
    assert soft["peak_body_weights"] == plain["peak_body_weights"]
    assert soft["score"] == pytest.approx(plain["score"] * 1.5 / plain["peak_body_weights"])
    assert loose["score"] == plain["score"]


def test_unit_length_pays_a_long_body_in_its_own_lengths_and_a_short_one_in_metres():
    # zoo/forward's body: with unit_length under its length, speed is paid in body
    # lengths per second; with unit_length over it, in lengths of unit_length metres.
    def run(unit_length):
        return zoo_walk_figures(unit_length=unit_length)

    metres = run(0.0)
    speed, per_length = metres["speed"], metres["body_lengths_per_second"]
    length = speed / per_length
    own, long_unit = run(length / 2), run(length * 2)
    p = ForwardParams()
    assert metres["paid_speed"] == speed and speed > 3 * p.step
    assert own["paid_speed"] == pytest.approx(per_length)
    assert long_unit["paid_speed"] == pytest.approx(speed / (length * 2))
    assert own["score"] == pytest.approx(forward_fitness(
        per_length, own["efficiency"], p.step, p.max_speed))
    assert long_unit["score"] == pytest.approx(forward_fitness(
        speed / (length * 2), long_unit["efficiency"], p.step, p.max_speed))
    assert long_unit["score"] < own["score"]
