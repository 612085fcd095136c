"""Adjacent segments collide, yet a joint between two flush boxes can still turn: the
joint gap grows with the child's width, so the body's own shape limits the swing."""

from __future__ import annotations

import math

import mujoco
import numpy as np
from body_genomes import box, edge

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.genome.types import Genome, Muscle
from esp.sim.world import Scene


def _hinged_boxes() -> Genome:
    top = Muscle(id=4, joint=3, parent_point=(0.6, 0.0, 1.0), child_point=(0.0, 1.0, 0.0),
                 strength=3000.0)
    return Genome(root=1, segments=(box(1, (0.15, 0.1, 0.05)), box(2, (0.1, 0.05, 0.08))),
                  joints=(edge(3, 1, 2, orientation=(math.pi / 2, 0.0, 0.0)),), muscles=(top,))


def test_a_box_child_flush_on_a_box_parent_swings_until_its_shape_stops_it():
    built = build_model(express(_hinged_boxes()), Scene())
    m = built.model
    m.opt.gravity[:] = 0.0  # only the muscle and the two shapes act on the joint
    d = mujoco.MjData(m)
    hinge = m.joint("joint1").qposadr[0]
    d.ctrl[built.actuators[0]] = 1.0
    deepest = 0.0
    for _ in range(400):
        mujoco.mj_step(m, d)
        for c in d.contact[: d.ncon]:
            deepest = min(deepest, c.dist)
    angle = abs(d.qpos[hinge])
    assert math.radians(15) < angle < math.radians(80)
    # It stops because the shapes meet (soft contact gives a little), not by passing
    # through each other.
    assert deepest > -0.02
    assert np.isfinite(d.qpos).all()
