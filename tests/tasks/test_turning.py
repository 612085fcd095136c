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
