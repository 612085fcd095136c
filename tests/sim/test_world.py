"""The scene: floor and lights as plain data, and how they reach the model (esp.sim.world)."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.genome.types import Genome, Segment
from esp.sim.world import Light, Scene


def _ball() -> Genome:
    return Genome(
        root=1,
        segments=(Segment(id=1, shape="sphere", size=(0.05, 0, 0), density=1000.0, friction=0.5),),
    )


def test_default_scene_has_no_lights_and_unit_floor_friction():
    scene = Scene()
    assert scene.lights == () and scene.floor_friction == 1.0
    assert Light(position=(0.0, 0.0, 1.0)).strength == 1.0


def test_scene_and_light_are_frozen_keyword_only_data():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Scene().floor_friction = 2.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        Light((0.0, 0.0, 1.0))  # type: ignore[misc]


def test_floor_friction_and_lights_reach_the_model():
    scene = Scene(lights=(Light(position=(2.0, -1.0, 0.5), strength=0.7),), floor_friction=0.3)
    built = build_model(express(_ball()), scene)
    m = built.model
    assert np.isclose(m.geom_friction[built.floor_geom][0], 0.3)
    assert m.geom_type[built.floor_geom] == mujoco.mjtGeom.mjGEOM_PLANE
    data = mujoco.MjData(m)
    mujoco.mj_forward(m, data)
    assert np.allclose(data.mocap_pos[built.light_mocap[0]], (2.0, -1.0, 0.5))
    assert m.nmocap == 1
