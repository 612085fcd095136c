"""The locomotion direction and its reference axis (esp.method.control.locomotion_frame),
from frames made by hand: a walker whose root swings as its gait starts, and a roller."""

from __future__ import annotations

import math

import numpy as np
import pytest

from esp.errors import InputError
from esp.genome.codec import genome_from_dict, genome_to_dict, load_genome
from esp.method.control import locomotion_frame


def yaw(angle):
    return np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


def about_y(angle):
    return np.array([math.cos(angle / 2), 0.0, math.sin(angle / 2), 0.0])


def times_and_path(speed=0.5, heading=0.5236, seconds=6.0, dt=0.05):  # 30 degrees
    t = np.arange(0.0, seconds + 1e-9, dt)
    com = np.zeros((len(t), 3))
    com[:, 0] = speed * t * math.cos(heading)
    com[:, 1] = speed * t * math.sin(heading)
    return t, com


def test_a_walker_is_measured_over_its_whole_walk_not_its_pose_at_the_start():
    # Travelling at 30 degrees, the root yaws from 10 to 100 degrees in the first
    # measured second and keeps 100 after: travel is -70 degrees from its x axis (taken
    # at the start it would be +20, and every light would stand 90 degrees off).
    t, com = times_and_path()
    root = np.array([yaw(math.radians(10 + 90 * min(1.0, x / 1.0))) for x in t])
    direction, axis = locomotion_frame(t, com, root, settle=0.0)
    assert axis == 0
    assert math.degrees(math.atan2(direction[1], direction[0])) == pytest.approx(-70.0, abs=8)
    steady = np.array([yaw(math.radians(10)) for _ in t])
    direction, _ = locomotion_frame(t, com, steady, settle=0.0)
    assert math.degrees(math.atan2(direction[1], direction[0])) == pytest.approx(20.0, abs=0.01)


def test_a_roller_steers_by_its_axle():
    # Rolling along +x about its own y axis (the axle, pointing along world +y): its x
    # axis turns over and over, its y axis keeps its heading, 90 degrees left of travel.
    t, com = times_and_path(heading=0.0)
    root = np.array([about_y(4.0 * x) for x in t])
    direction, axis = locomotion_frame(t, com, root, settle=0.0)
    assert axis == 1
    assert math.degrees(math.atan2(direction[1], direction[0])) == pytest.approx(-90.0)


def test_no_travel_no_direction():
    t, com = times_and_path(speed=0.0)
    assert locomotion_frame(t, com, np.array([yaw(0.0) for _ in t]), settle=0.0) is None


def test_the_axis_is_kept_in_the_genome_file(tmp_path):
    from pathlib import Path

    zoo = Path(__file__).parents[2] / "zoo"
    doc = genome_to_dict(load_genome(zoo / "turns.json"))
    assert "locomotion_axis" not in doc  # x, the usual case, is left out
    doc["locomotion_axis"] = 1
    assert genome_from_dict(doc).locomotion_axis == 1
    assert genome_to_dict(genome_from_dict(doc))["locomotion_axis"] == 1
    doc["locomotion_axis"] = 2
    with pytest.raises(InputError, match="locomotion_axis"):
        genome_from_dict(doc)
