"""Every registered task (paper section 4): a creature that does nothing scores 0, the
same request gives the same result, and every parameter is documented."""

from __future__ import annotations

import dataclasses

import creatures
import pytest

from esp.tasks.evaluate import EvalRequest, evaluate_genome
from esp.tasks.registry import get_task, task_names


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
