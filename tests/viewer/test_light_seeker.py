"""zoo/light_seeker.json, the hand-designed Braitenberg creature, really steers to light
(in plain MuJoCo rollouts, and in the viewer's live session)."""

from __future__ import annotations

import json
import math

import pytest
from viewer_support import ZOO

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.brain.compile import compile_brain
from esp.genome.codec import load_genome
from esp.sim.rollout import RolloutConfig, rollout
from esp.sim.world import Light, Scene

GENOME = load_genome(ZOO / "light_seeker.json")


def heading_change(light, drive=None, seconds=6.0) -> float:
    plan = express(GENOME)
    scene = Scene(lights=(Light(position=light),))
    built = build_model(plan, scene)
    brain = compile_brain(GENOME, [m.ref for m in plan.muscles], [r.ref for r in plan.receptors])
    result = rollout(built, brain, scene, RolloutConfig(duration=seconds, settle=0.3,
                                                        drive=drive or {}))
    assert result.failure is None
    w, x, y, z = result.root_quat[-1]
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def test_it_is_labelled_hand_designed():
    meta = json.loads((ZOO / "light_seeker.meta.json").read_text())
    assert meta["origin"] == "hand-designed" and meta["evolved"] is False


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_it_turns_towards_a_light_on_either_side(side):
    turned = heading_change((0.3, 2.0 * side, 0.2))
    assert turned * side > 0.5  # radians towards the light within 6 s


def test_holding_its_skill_at_zero_stops_it():
    sigma = GENOME.skills[0].sigma
    assert abs(heading_change((0.3, 2.0, 0.2), drive={sigma: 0.0})) < 0.05


def test_the_live_session_follows_a_moved_light():
    from esp.viewer.live import LiveSession

    session = LiveSession(GENOME)
    session.set_light(0, 0.3, -2.0)
    session.advance(4.0)
    w, x, y, z = session.frame()["segments"][0][3:]
    assert math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) < -0.3
    assert session.frame()["winners"] == ["seek_light"]
