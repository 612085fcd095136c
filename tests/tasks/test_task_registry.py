"""Every registered task (paper section 4): a creature that does nothing scores 0, the
same request gives the same result, and every parameter is documented."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import creatures
import pytest

from esp.genome.codec import load_genome
from esp.method.assess import PAPER_TASKS
from esp.tasks.evaluate import EvalRequest, evaluate_genome, prepare, run_scenario
from esp.tasks.registry import get_task, task_names
from esp.tasks.twins import run_twins


@pytest.mark.parametrize("name", task_names())
def test_a_creature_that_does_nothing_scores_zero(name):
    ev = evaluate_genome(creatures.rigid_box(), EvalRequest(task=name,
                                                           params={"duration": 1.0}))
    assert ev.failure is None
    assert ev.fitness == 0.0
    assert ev.details["scenarios"]


@pytest.mark.parametrize("name", task_names())
def test_same_request_same_result(name):
    request = EvalRequest(task=name, params={"duration": 0.6, "settle": 0.3}, seed=3)
    a = evaluate_genome(creatures.paddler(), request)
    b = evaluate_genome(creatures.paddler(), request)
    assert a == b


@pytest.mark.parametrize("name", task_names())
def test_every_parameter_is_named_in_the_params_docstring(name):
    params = get_task(name).Params
    for f in dataclasses.fields(params):
        assert f.name in (params.__doc__ or ""), f.name


# The paper syllabus's final creature, each skill held on in turn: runs that score well,
# runs that score nothing, impacts, approaches and retreats.
FINAL = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "paper-s1" / "final.json")
SKILL_OF_TASK = {task: skill for skill, task in PAPER_TASKS.items()}
SKIPPING = {"turn_to_light", "move_to_light", "attack", "turn_from_light", "retreat"}


@pytest.mark.parametrize("name", sorted(PAPER_TASKS.values()))
def test_a_run_whose_twins_are_skipped_scores_what_it_would_with_them(name):
    # needs_twins may only say no where the twins cannot change the score.
    request = EvalRequest(task=name, params={"duration": 4.0})
    task, params, scenarios, built, brain = prepare(FINAL, request)
    sigma = {s.name: s.sigma for s in FINAL.skills}[SKILL_OF_TASK[name]]
    skipped = 0
    for scenario in scenarios:
        result = run_scenario(built, brain, scenario, drive={sigma: 1.0})
        twins = run_twins(task.twins, FINAL, request, scenario, built, brain, result,
                          run_scenario)
        with_twins = task.score(params, scenario, result, built, twins)[0]
        if not task.needs_twins(params, scenario, result):
            skipped += 1
            assert task.score(params, scenario, result, built, {})[0] == with_twins
    if name in SKIPPING:
        assert skipped, "this creature has runs that earn nothing: their twins are skipped"
