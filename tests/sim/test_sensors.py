"""Photoreceptor and muscle-length signals (docs/architecture.md formulas), both paths."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from handmade import chain_model

from esp.brain.compile import compile_brain
from esp.genome.types import Genome, Segment
from esp.sim.rollout import RolloutConfig, index_by_names, rollout
from esp.sim.sensors import muscle_length_signal, photoreceptor_signal
from esp.sim.world import Light, Scene

EYE = (0, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0))  # on seg0's +x face, facing +x
Z = 0.06  # creature height in the hand-made model


def _signal(light, segments=1, obstacle=None, strength=1.0):
    m = chain_model(segments=segments, lights=(light,), eyes=(EYE,), obstacle=obstacle)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    ix = index_by_names(m)
    return photoreceptor_signal(m, d, int(ix.receptor_sites[0]), [d.xpos[ix.light_bodies[0]]],
                                [strength], ix.falloff), ix.falloff


@pytest.mark.parametrize("distance", [0.2, 1.0, 3.0])
def test_photoreceptor_falls_off_with_distance(distance):
    value, falloff = _signal((0.1 + distance, 0.0, Z))
    assert value == pytest.approx(1.0 / (1.0 + (distance / falloff) ** 2), rel=1e-12)


def test_photoreceptor_scales_with_cosine_and_is_zero_behind():
    r = 1.0
    side, falloff = _signal((0.1 + r * math.cos(math.pi / 3), r * math.sin(math.pi / 3), Z))
    assert side == pytest.approx(0.5 / (1.0 + (r / falloff) ** 2), rel=1e-9)
    behind, _ = _signal((-2.0, 0.0, Z))
    assert behind == 0.0


def test_photoreceptor_scales_with_strength_and_clips_to_one():
    weak, falloff = _signal((1.1, 0.0, Z), strength=0.5)
    assert weak == pytest.approx(0.5 / (1.0 + (1.0 / falloff) ** 2), rel=1e-12)
    strong, _ = _signal((1.1, 0.0, Z), strength=50.0)
    assert strong == 1.0


def test_box_between_eye_and_light_blocks_it():
    clear, _ = _signal((1.1, 0.0, Z))
    blocked, _ = _signal((1.1, 0.0, Z), obstacle=(0.6, 0.0, Z))
    beside, _ = _signal((1.1, 0.0, Z), obstacle=(0.6, 1.0, Z))
    assert clear > 0.0 and blocked == 0.0 and beside == pytest.approx(clear)


def test_box_beyond_the_light_does_not_block_it():
    clear, _ = _signal((1.1, 0.0, Z))
    past, _ = _signal((1.1, 0.0, Z), obstacle=(1.5, 0.0, Z))
    assert past == pytest.approx(clear)


def test_creatures_own_other_segment_blocks_light_but_its_own_segment_does_not():
    # seg1 sits right in front of the eye on seg0 in a two-segment chain
    alone, _ = _signal((2.0, 0.0, Z), segments=1)
    shaded, _ = _signal((2.0, 0.0, Z), segments=2)
    assert alone > 0.0 and shaded == 0.0


@pytest.mark.parametrize("ratio,expected", [(0.5, 0.0), (1.0, 0.5), (1.5, 1.0), (0.25, 0.0),
                                            (2.0, 1.0), (1.2, 0.7)])
def test_muscle_length_signal_is_normalised_to_rest_length(ratio, expected):
    assert muscle_length_signal(ratio * 0.08, 0.08) == pytest.approx(expected)


@pytest.mark.parametrize("backend", ["python", "native"])
def test_rollout_reports_sensor_values_at_the_start_pose(backend):
    light = (1.1, 0.0, Z)
    m = chain_model(segments=2, lights=(light,), eyes=((1, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)),))
    ix = index_by_names(m)
    genome = Genome(root=1, segments=(Segment(id=1, shape="box", size=(0.1, 0.05, 0.05),
                                              density=500.0, friction=1.0),))
    result = rollout(ix, compile_brain(genome, [], []),
                     Scene(lights=(Light(position=light, strength=1.0),)),
                     RolloutConfig(duration=0.05, settle=0.0, record_every=1), backend=backend)
    eye_x = float(result.xpos[0, 1, 0]) + 0.1
    d = light[0] - eye_x
    assert result.receptor_signals[0, 0] == pytest.approx(1.0 / (1.0 + (d / ix.falloff) ** 2),
                                                          rel=1e-9)
    # muscles start at their rest length: signal 0.5
    assert np.allclose(result.muscle_signals[0], 0.5)
    assert result.light_positions[0, 0].tolist() == pytest.approx(list(light))
