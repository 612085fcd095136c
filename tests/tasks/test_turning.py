"""LEFT TURN and RIGHT TURN (paper sections 4.2, 4.3): heading, fitness formula, and no pay
for a body that turns or topples without its muscles."""

from __future__ import annotations

import math

import creatures
import numpy as np
import pytest

from esp.tasks.evaluate import EvalRequest, evaluate_genome
from esp.tasks.turning import TurnParams, heading_angles, reference_axis, turn_fitness


def yaw_quats(angles):
    return np.stack([np.cos(angles / 2), 0 * angles, 0 * angles, np.sin(angles / 2)], 1)


def test_heading_follows_counter_clockwise_rotation_over_several_turns():
    angles = np.linspace(0.0, 5 * math.pi, 200)
    psi = heading_angles(yaw_quats(angles), 0)
    assert np.allclose(psi, angles)


def _mul(a, b):
    w = a[:, 0] * b[:, 0] - np.sum(a[:, 1:] * b[:, 1:], axis=1)
    v = a[:, :1] * b[:, 1:] + b[:, :1] * a[:, 1:] + np.cross(a[:, 1:], b[:, 1:])
    return np.concatenate([w[:, None], v], axis=1)


def test_a_root_rearing_through_the_vertical_has_not_turned():
    # Facing +x, the root pitches up about its y axis past the vertical and on to its
    # back: its x axis now points at -x, but it turned nothing about the vertical.
    pitch = np.linspace(0.0, -0.9 * math.pi, 60)
    q = np.stack([np.cos(pitch / 2), 0 * pitch, np.sin(pitch / 2), 0 * pitch], 1)
    assert np.allclose(heading_angles(q, 0), 0.0, atol=1e-9)
    # ... and a yaw while it stands on end (the axis pointing up) still counts.
    yaw = np.linspace(0.0, math.pi / 3, 60)
    up = np.tile([math.cos(-math.pi / 4), 0.0, math.sin(-math.pi / 4), 0.0], (60, 1))
    psi = heading_angles(_mul(yaw_quats(yaw), up), 0)
    assert psi[-1] == pytest.approx(math.pi / 3, abs=1e-6)


def test_a_tilted_root_heads_where_its_axis_points():
    # 40 degrees nose-down, then yawing: the axis is flat enough, so psi is its heading.
    yaw = np.linspace(0.0, 3 * math.pi, 150)
    tilt = np.tile([math.cos(math.radians(20)), 0.0, math.sin(math.radians(20)), 0.0],
                   (150, 1))
    assert np.allclose(heading_angles(_mul(yaw_quats(yaw), tilt), 0), yaw)


def test_a_root_lying_on_its_side_uses_its_more_horizontal_axis():
    # 90 degrees about y: the root's x axis points down, its y axis stays horizontal.
    q = np.array([math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0])
    assert reference_axis(q) == 1


def test_fitness_rewards_rate_in_the_right_direction_and_position_keeping():
    p = TurnParams(duration=10.0, max_rate=0.5, drift_tolerance=0.5)
    assert turn_fitness(5.0, 0.0, 0.0, 10.0, p) == pytest.approx(1.0)
    assert turn_fitness(2.5, 0.0, 0.0, 10.0, p) == pytest.approx(0.5)
    assert turn_fitness(-3.0, 0.0, 0.0, 10.0, p) == 0.0
    assert turn_fitness(5.0, 5.0, 0.0, 10.0, p) == 0.0  # the twin turned as much
    assert turn_fitness(5.0, 0.0, 0.5, 10.0, p) == pytest.approx(0.5)


@pytest.mark.parametrize("task", ["left_turn", "right_turn"])
@pytest.mark.parametrize("make", [creatures.rigid_box, creatures.tall_pole])
def test_a_body_without_working_muscles_earns_nothing(task, make):
    ev = evaluate_genome(make(), EvalRequest(task=task, params={"duration": 1.5}))
    assert ev.failure is None
    assert ev.fitness == 0.0


def test_a_lead_in_walks_each_floor_with_forward_locomotion_before_the_turn():
    # the turn then starts from wherever FORWARD LOCOMOTION's walk left the body, as it
    # does when TURN TO LIGHT or MOVE TO LIGHT hands over to it
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.method.control import drive_nodes
    from esp.tasks.evaluate import prepare, run_scenario

    genome = load_genome(Path(__file__).parents[2] / "zoo" / "turns.json")
    params = {"duration": 3.0, "settle": 1.0, "friction_spread": 0.4, "lead_in": 1.0}
    request = EvalRequest(task="left_turn", params=params)
    task, parsed, scenarios, built, brain = prepare(genome, request)
    # the first floor from standing, the last after the whole lead-in
    assert [s.settle for s in scenarios] == pytest.approx([1.0, 1.5, 2.0])
    forward = next(k.sigma for k in genome.skills if k.name == "FORWARD LOCOMOTION")
    assert scenarios[0].settle_drive is None
    assert all(s.settle_drive[forward] == 1.0 and sum(s.settle_drive.values()) == 1.0
               for s in scenarios[1:])
    walked = run_scenario(built, brain, scenarios[2], drive=drive_nodes(genome,
                                                                       {"LEFT TURN": 1.0}))
    still = run_scenario(built, brain, prepare(genome, EvalRequest(
        task="left_turn", params={**params, "lead_in": 0.0}))[2][0],
        drive=drive_nodes(genome, {"LEFT TURN": 1.0}))
    length = float(built.plan.body_length)
    assert math.hypot(*walked.settled_com[:2]) > 0.5 * length   # it walked first
    assert math.hypot(*still.settled_com[:2]) < 0.2 * length
    assert evaluate_genome(genome, request, drive=drive_nodes(
        genome, {"LEFT TURN": 1.0})).failure is None
