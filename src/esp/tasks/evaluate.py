"""One evaluation: genome JSON in, fitness out. This is the only function executors call.

Plain data crosses the process boundary both ways (a genome as a JSON dict, a small
frozen request, an Evaluation), so the serial loop, the process pool and a cluster
backend all map exactly this function. The genome is expressed and compiled once; each
of the task's scenarios then resets the same MuJoCo data (paper section 2.1: fitness is
evaluated in physical simulation; a failure is a scored, recorded failure).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from esp.errors import EspError
from esp.genome.codec import genome_from_dict
from esp.genome.expand import DEFAULT_MAX_SEGMENTS
from esp.tasks.twins import run_twins


@dataclass(frozen=True, kw_only=True)
class EvalRequest:
    """What to evaluate a genome on: a registered task, its parameters, and the seed its
    scenarios draw from (same request, same result)."""

    task: str
    params: Mapping[str, Any] = field(default_factory=dict)
    seed: int = 0
    max_segments: int = DEFAULT_MAX_SEGMENTS


@dataclass(frozen=True)
class Evaluation:
    """fitness: 0.0 when failed. failure: the reason, or None. details: per-scenario
    scores and figures (JSON-able)."""

    fitness: float
    failure: str | None
    details: dict


def prepare(genome, request: EvalRequest):
    """Express, build and compile a genome for a task: (task, params, scenarios, built,
    brain). Raises EspError for a genome that cannot become a creature."""
    from esp.body.express import express
    from esp.body.mjcf import build_model
    from esp.brain.compile import compile_brain
    from esp.tasks.registry import get_task

    task = get_task(request.task)
    params = task.parse_params(dict(request.params))
    rng = np.random.default_rng(np.random.SeedSequence([request.seed, 0x5CE2]))
    scenarios = list(task.scenarios(params, rng))
    plan = express(genome, request.max_segments)
    built = build_model(plan, scenarios[0].scene)
    brain = compile_brain(genome, [m.ref for m in plan.muscles], [r.ref for r in plan.receptors])
    return task, params, scenarios, built, brain


def run_scenario(built, brain, scenario, *, record_every: int = 10, drive=None,
                 backend: str = "native"):
    """Roll out one scenario on an already built creature."""
    from esp.sim.rollout import RolloutConfig, rollout

    config = RolloutConfig(
        duration=scenario.duration,
        settle=scenario.settle,
        record_every=record_every,
        drive=dict(drive or {}),
        light_paths=scenario.light_paths or None,
    )
    return rollout(built, brain, scenario.scene, config, backend=backend)


def evaluate(genome_json: dict, request: EvalRequest) -> Evaluation:
    """Fitness of one genome on one task; never raises for a bad genome or bad physics."""
    try:
        genome = genome_from_dict(genome_json)
    except EspError as err:
        return Evaluation(0.0, f"invalid genome: {err}", {})
    return evaluate_genome(genome, request)


def evaluate_genome(genome, request: EvalRequest) -> Evaluation:
    """Fitness of an already decoded genome (see `evaluate`)."""
    try:
        task, params, scenarios, built, brain = prepare(genome, request)
    except EspError as err:
        return Evaluation(0.0, f"not expressible: {err}", {})
    scores: list[float] = []
    figures: list[dict] = []
    for scenario in scenarios:
        result = run_scenario(built, brain, scenario)
        if result.failure:
            return Evaluation(0.0, f"{scenario.name}: {result.failure}",
                              {"scenario": scenario.name})
        names = task.twins if task.needs_twins(params, scenario, result) else ()
        twins = run_twins(names, genome, request, scenario, built, brain, result, run_scenario)
        for name, twin in twins.items():
            if twin.failure:
                return Evaluation(0.0, f"{scenario.name} ({name} twin): {twin.failure}",
                                  {"scenario": scenario.name})
        score, info = task.score(params, scenario, result, built, twins)
        scores.append(float(score))
        figures.append({"scenario": scenario.name, "score": float(score), **info})
    return Evaluation(float(task.combine(params, scores)), None, {"scenarios": figures})
