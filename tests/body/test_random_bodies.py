"""Random valid genomes always become stable MuJoCo creatures (esp.body on esp.genome.random)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from body_genomes import ten_segment_creature

from esp.body.express import express
from esp.body.mjcf import PENETRATION_TOLERANCE, build_model
from esp.body.physics import PhysicsSettings
from esp.genome.random import random_genome
from esp.sim.world import Scene


def test_reference_creature_has_ten_segments_eight_muscles_four_receptors():
    plan = express(ten_segment_creature())
    built = build_model(plan, Scene())
    assert (len(plan.segments), len(plan.muscles), len(plan.receptors)) == (10, 8, 4)
    assert (built.model.nu, built.model.ntendon) == (8, 8)
    assert built.model.nbody == 1 + 10


@pytest.mark.parametrize("seed", range(8))
def test_random_creature_builds_without_deep_contact_and_stays_stable_when_driven(seed):
    physics = PhysicsSettings()
    plan = express(random_genome(np.random.default_rng(seed)))
    built = build_model(plan, Scene(), physics)
    m, data = built.model, mujoco.MjData(built.model)
    mujoco.mj_forward(m, data)
    assert all(c.dist >= -PENETRATION_TOLERANCE for c in data.contact[: data.ncon])
    for j, muscle in enumerate(plan.muscles):
        assert np.isclose(data.ten_length[built.tendons[j]], muscle.rest_length, rtol=1e-9)
    phases = np.arange(m.nu)
    fastest = 0.0
    for k in range(200):  # 1 s of full-range oscillating activation
        data.ctrl[:] = 0.5 + 0.5 * np.sin(2 * np.pi * 2 * k * physics.timestep + phases)
        mujoco.mj_step(m, data)
        fastest = max(fastest, float(np.abs(data.cvel[1:, 3:]).max()))
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert sum(int(w.number) for w in data.warning) == 0
    assert fastest < physics.speed_cap
