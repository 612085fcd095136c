"""A small hand-made creature settles stably on the floor (esp.body end to end)."""

from __future__ import annotations

import mujoco
import numpy as np
from body_genomes import three_segment_crawler

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.body.physics import PhysicsSettings
from esp.sim.world import Scene


def test_three_segment_two_muscle_creature_settles_on_the_floor_for_two_seconds():
    physics = PhysicsSettings()
    plan = express(three_segment_crawler())
    assert len(plan.segments) == 3 and len(plan.muscles) == 2
    built = build_model(plan, Scene(), physics)
    m, data = built.model, mujoco.MjData(built.model)
    mujoco.mj_forward(m, data)
    data.ctrl[:] = 0.5
    steps = int(round(2.0 / physics.timestep))
    for _ in range(steps):
        mujoco.mj_step(m, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert all(int(w.number) == 0 for w in data.warning)
    # At rest on the floor: slow, and neither sunk in nor hovering.
    assert np.linalg.norm(data.qvel[:3]) < 0.02
    assert data.ncon > 0
    bottom = min(data.contact[i].dist for i in range(data.ncon))
    assert bottom > -0.005
    root_half_height = 0.025
    assert abs(data.qpos[2] - root_half_height) < 0.01
