"""One evaluation: genome JSON in, fitness out. This is the only function executors call.

Plain data crosses the process boundary both ways (a genome as a JSON dict, a small
frozen request, an Evaluation), so the serial loop, the process pool and a cluster
backend all map exactly this function. The genome is expressed and compiled once; each
of the task's scenarios then resets the same MuJoCo data (paper section 2.1: fitness is
evaluated in physical simulation; a failure is a scored, recorded failure).
"""

from __future__ import annotations

import weakref
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from esp.errors import EspError
from esp.genome.codec import genome_from_dict
from esp.genome.expand import DEFAULT_MAX_SEGMENTS
from esp.tasks.twins import run_twins
from esp.tasks.variation import vary_scenarios

# Per built model, the same body built for other scene layouts (FIGHT OR FLIGHT's disc and
# stack scenes, ATTACK's dark scene); dropped with the model.
_LAYOUTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


@dataclass(frozen=True, kw_only=True)
class EvalRequest:
    """What to evaluate a genome on: a registered task, its parameters, and the seed its
    scenarios draw from (same request, same result). variation: (degrees, distance
    ratio, lead-in seconds, friction ratio) by which the task's own scenes are turned,
    scaled, their walks made longer and their floors made slipperier or grippier, drawn
    from the seed (esp.tasks.variation; zeros leave them as the task made them)."""

    task: str
    params: Mapping[str, Any] = field(default_factory=dict)
    seed: int = 0
    max_segments: int = DEFAULT_MAX_SEGMENTS
    variation: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Evaluation:
    """fitness: 0.0 when failed. failure: the reason, or None. details: per-scenario
    scores and figures (JSON-able)."""

    fitness: float
    failure: str | None
    details: dict


def prepare(genome, request: EvalRequest, scenarios=None):
    """Express, build and compile a genome for a task: (task, params, scenarios, built,
    brain), `built` for the first scenario's scene (`built_for` gives the others).
    `scenarios` replaces the task's own (held-out tests). Raises EspError for a genome
    that cannot become a creature."""
    from esp.body.express import express
    from esp.body.mjcf import build_model
    from esp.brain.compile import compile_brain
    from esp.tasks.registry import get_task

    task = get_task(request.task)
    params = task.parse_params(dict(request.params))
    rng = np.random.default_rng(np.random.SeedSequence([request.seed, 0x5CE2]))
    if scenarios is None:
        scenarios = task.scenarios(params, rng)
        if any(request.variation):
            varied = np.random.default_rng(np.random.SeedSequence([request.seed, 0x7A21]))
            scenarios = vary_scenarios(scenarios, varied, *request.variation)
    plan = express(genome, request.max_segments)
    scenarios = list(task.adapt(params, list(scenarios), genome, plan))
    built = build_model(plan, scenarios[0].scene)
    brain = compile_brain(genome, [m.ref for m in plan.muscles], [r.ref for r in plan.receptors])
    return task, params, scenarios, built, brain


def built_for(built, scenario, cache: dict | None = None):
    """A model for `scenario`: `built` itself when the scene layout (free lights, target
    kinds, floor) is the same, else the same body built for that scene (cached by layout
    in `cache`); positions of lights and targets are set per rollout."""
    from esp.body.mjcf import build_model

    layout = scenario.scene.layout()
    if layout == built.scene.layout():
        return built
    cache = {} if cache is None else cache
    if layout not in cache:
        cache[layout] = build_model(built.plan, scenario.scene, built.physics)
    return cache[layout]


def run_scenario(built, brain, scenario, *, record_every: int = 10, drive=None,
                 backend: str = "native"):
    """Roll out one scenario on an already built creature (rebuilt for the scenario's
    scene layout when it differs)."""
    from esp.sim.rollout import RolloutConfig, rollout

    if hasattr(built, "plan"):
        built = built_for(built, scenario, _LAYOUTS.setdefault(built, {}))
    weight = 0.0
    if scenario.impact_ratio > 0:
        gravity = float(np.linalg.norm(built.model.opt.gravity))
        weight = float(built.model.body_subtreemass[built.root_body]) * gravity

    config = RolloutConfig(
        duration=scenario.duration,
        settle=scenario.settle,
        record_every=record_every,
        drive=dict(drive or {}),
        light_paths=scenario.light_paths or None,
        impact_force=scenario.impact_ratio * weight,
        facing=scenario.facing,
        settle_drive=scenario.settle_drive,
        settle_until=scenario.settle_until,
    )
    return rollout(built, brain, scenario.scene, config, backend=backend)


def evaluate(genome_json: dict, request: EvalRequest) -> Evaluation:
    """Fitness of one genome on one task; never raises for a bad genome or bad physics."""
    try:
        genome = genome_from_dict(genome_json)
    except EspError as err:
        return Evaluation(0.0, f"invalid genome: {err}", {})
    return evaluate_genome(genome, request)


def evaluate_genome(genome, request: EvalRequest, *, drive=None, scenarios=None,
                    always_twins: bool = False) -> Evaluation:
    """Fitness of an already decoded genome (see `evaluate`). drive: brain node id ->
    value held every step (skill sigma nodes); scenarios: replace the task's own;
    always_twins: roll out the twins even where the task says they cannot matter."""
    try:
        task, params, scenarios, built, brain = prepare(genome, request, scenarios)
    except EspError as err:
        return Evaluation(0.0, f"not expressible: {err}", {})
    scores: list[float] = []
    figures: list[dict] = []
    for scenario in scenarios:
        result = run_scenario(built, brain, scenario, drive=drive)
        if result.failure:
            return Evaluation(0.0, f"{scenario.name}: {result.failure}",
                              {"scenario": scenario.name})
        needed = always_twins or task.needs_twins(params, scenario, result)
        names = task.twins if needed else ()
        twins = run_twins(names, genome, request, scenario, built, brain, result, run_scenario)
        for name, twin in twins.items():
            if twin.failure:
                return Evaluation(0.0, f"{scenario.name} ({name} twin): {twin.failure}",
                                  {"scenario": scenario.name})
        score, info = task.score(params, scenario, result, built, twins)
        scores.append(float(score))
        figures.append({"scenario": scenario.name, "score": float(score), **info})
    return Evaluation(float(task.combine(params, scores)), None, {"scenarios": figures})
