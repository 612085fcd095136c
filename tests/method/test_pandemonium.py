"""Pandemonium between encapsulated skills (paper section 3.3), at the method level: the
most active member keeps control, the others are silenced entirely, ties go to the skill
listed first, nobody holds control when all are at 0, and traces name the winner."""

from __future__ import annotations

import method_creatures as mc
import numpy as np
import pytest

from esp.genome.mutate import MutationRates, Permissions, mutate
from esp.method.control import drive_nodes, trace_document
from esp.method.encapsulate import encapsulate
from esp.tasks.evaluate import EvalRequest, prepare, run_scenario

REQUEST = EvalRequest(task="forward", params={"duration": 0.5, "settle": 0.1})


@pytest.fixture(scope="module")
def two_skills():
    a = encapsulate(mc.evolved(), "A", [["A", "B"]])
    grown = mutate(a, np.random.default_rng(1), MutationRates(add_node=1.0, add_wire=1.0),
                   Permissions(body=False, muscles=False, photoreceptors=False))
    return encapsulate(grown, "B", [["A", "B"]])


def rollout(genome, drive):
    _, _, scenarios, built, brain = prepare(genome, REQUEST)
    return run_scenario(built, brain, scenarios[0], drive=drive_nodes(genome, drive),
                        record_every=1)


@pytest.mark.parametrize("drive,alone,winner", [
    ({"A": 0.7, "B": 0.3}, {"A": 0.7, "B": 0.0}, 0),
    ({"A": 0.2, "B": 0.9}, {"A": 0.0, "B": 0.9}, 1),
    ({"A": 0.5, "B": 0.5}, {"A": 0.5, "B": 0.0}, 0),  # tie: first listed wins
])
def test_the_most_active_skill_acts_alone(two_skills, drive, alone, winner):
    both, only = rollout(two_skills, drive), rollout(two_skills, alone)
    assert both.failure is None
    assert np.array_equal(both.controls, only.controls)
    assert np.array_equal(both.xpos, only.xpos)
    assert set(both.winners[:, 0].tolist()) == {winner}


def test_nobody_holds_control_when_every_member_is_zero(two_skills):
    run = rollout(two_skills, {"A": 0.0, "B": 0.0})
    assert set(run.winners[:, 0].tolist()) == {-1}
    assert not run.controls.any()


def test_traces_name_the_skill_in_control_each_frame(two_skills):
    doc = trace_document(two_skills, REQUEST, {"A": 0.4, "B": 0.8})
    assert doc["static"]["pandemonium"] == [["A", "B"]]
    assert {f["winners"][0] for f in doc["frames"]} == {"B"}
    idle = trace_document(two_skills, REQUEST, {"A": 0.0, "B": 0.0})
    assert {f["winners"][0] for f in idle["frames"]} == {None}
