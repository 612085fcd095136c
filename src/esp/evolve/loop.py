"""The generational loop (paper section 2.1), with shaping and a resumable record.

`evolve` runs one stage: generation 0 (random, or from seed genomes), then breeding and
evaluation until `generations`, until the best fitness reaches `target_fitness`, or until
it has not risen for `stall_generations`. With a store, each generation is written in one
transaction once it is evaluated, and a stage that already has generations continues
after the last complete one: a resumed run gives exactly the results of an uninterrupted
one. The ESP runner calls `evolve` once per stage with its own seed genomes, Variation
(permissions) and stage name.
"""

from __future__ import annotations

import json
import math
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import partial
from typing import Any

from esp.errors import RunError
from esp.evolve.executors import Executor, Lost
from esp.evolve.population import (
    Individual,
    Variation,
    diversity,
    eval_seed,
    generation_seed,
    initial_population,
    next_generation,
    validation_seed,
)
from esp.evolve.selection import elite_indices
from esp.evolve.settings import RUNTIME_ONLY, EvolutionSettings, settings_to_dict
from esp.store.db import GenerationRow, IndividualRow, RunStore, kill_point
from esp.tasks.evaluate import EvalRequest, Evaluation, evaluate

EvaluateFn = Callable[[dict, EvalRequest], Evaluation]

# Under scenario variation (or validate_angle): the stage champion is the best mean of
# this many of the last generation's best over the task's own scenes and
# validation_draws - 1 fresh draws (_validated).
VALIDATION_CANDIDATES = 5


@dataclass(frozen=True, kw_only=True)
class EvolutionResult:
    """How a stage ended. `finished` is False when it stopped early on `stop_after`."""

    champion: Individual
    champion_generation: int
    population: tuple[Individual, ...]
    history: tuple[GenerationRow, ...]
    reached_target: bool
    finished: bool


def check_task(settings: EvolutionSettings, source: str = "<settings>") -> None:
    """Refuse an unknown task or bad task parameters (every shaping stage) before a run."""
    from esp.tasks.registry import get_task

    task = get_task(settings.task, source)
    task.parse_params(settings.params_at(0), source)
    for stage in settings.shaping:
        task.parse_params(settings.params_at(stage.from_generation), source)


def call_evaluate(fn: EvaluateFn, item: tuple[dict, EvalRequest]) -> Evaluation:
    """fn(genome, request) for one (genome, request) pair: what executors map over."""
    return fn(*item)


def score_of(result: Evaluation | Lost) -> float:
    """An evaluation's fitness as a comparable number: 0 for a lost worker or a
    non-finite score."""
    if isinstance(result, Lost) or not math.isfinite(result.fitness):
        return 0.0
    return float(result.fitness)


def _key(params: dict) -> str:
    return json.dumps(params, sort_keys=True)


def evolve(settings: EvolutionSettings, *, executor: Executor,
           evaluate_fn: EvaluateFn = evaluate, store: RunStore | None = None,
           stage: str = "evolve", variation: Variation | None = None,
           seeds: Sequence[dict] | None = None, stop_after: int | None = None,
           on_generation: Callable[[GenerationRow], Any] | None = None,
           accept: Callable[[dict], bool] | None = None) -> EvolutionResult:
    """Run (or continue) one stage of evolution.

    evaluate_fn: a picklable function (genome JSON, EvalRequest) -> Evaluation.
    seeds: genome documents for generation 0 (default: random genomes).
    stop_after: stop once this many generations are recorded (the stage stays open and
      `evolve` with the same arguments continues it).
    on_generation: called with each new generation's statistics (progress display).
    accept: with it, reaching the fitness target ends the stage only if it also accepts
      the generation's champion genome (an ESP skill's success_before_stop).
    """
    variation = (variation or Variation()).with_settings(settings)
    request_seed = eval_seed(settings.seed)
    stage_id = store.stage(stage, settings_to_dict(settings)) if store else None
    if store is not None:
        _check_same_settings(store, stage, settings)
    history: list[GenerationRow] = []
    population: list[Individual] = []
    start = 0
    if store is not None:
        last = store.last_generation(stage_id)
        if last is not None:
            history = store.generations(stage_id)
            population = [_from_row(r) for r in store.individuals(stage_id, last)]
            start = last + 1
    prev_params = history[-1].task_params if history else None

    # Under scenario variation a generation's best met one draw of scenes: the target
    # counts only once the pick that draw crowns (_validated) meets it too. Validations
    # by generation, so each is run once (and again, identically, on resume).
    checked: dict[int, tuple[int, float]] = {}

    def validated() -> tuple[int, float]:
        if len(history) - 1 not in checked:
            checked[len(history) - 1] = _validated(settings, population, executor,
                                                   evaluate_fn, history[-1].task_params)
        return checked[len(history) - 1]

    accepted: dict[int, bool] = {}

    def target_met() -> bool:
        if not _reached(settings, history):
            return False
        if any(settings.variation) and validated()[1] < settings.target_fitness:
            return False
        return accept is None or champion_accepted()

    def champion_accepted() -> bool:
        # the champion the stage would end with: with validation, the validated pick
        if len(history) - 1 not in accepted:
            best = validated()[0] if any(settings.variation) or any(settings.validation) \
                else elite_indices([p.fitness for p in population], 1)[0]
            accepted[len(history) - 1] = bool(accept(population[best].genome))
        return accepted[len(history) - 1]

    def done(gen_count: int) -> bool:
        reached = target_met() or _stalled(settings, history)
        return reached or gen_count >= settings.generations

    generation = start
    while not done(generation) and (stop_after is None or generation < stop_after):
        began = time.perf_counter()
        if generation == 0:
            candidates = initial_population(settings, variation, seeds)
        else:
            candidates = next_generation(population, settings, variation, generation)
        params = settings.params_at(generation)
        varied = any(settings.variation)
        # An elite keeps its fitness only if the fitness it has means the same thing:
        # the same parameters and, under variation, never (its scenes were other ones).
        same = not varied and prev_params is not None and _key(prev_params) == _key(params)
        todo = [i for i, c in enumerate(candidates) if not (c.origin == "elite" and same)]
        request = EvalRequest(task=settings.task, params=params,
                              seed=generation_seed(settings.seed, generation) if varied
                              else request_seed, variation=settings.variation)
        eval_began = time.perf_counter()
        results = executor.map(partial(call_evaluate, evaluate_fn),
                               [(candidates[i].genome, request) for i in todo])
        eval_time = time.perf_counter() - eval_began
        kill_point("evaluated")
        for i, res in zip(todo, results, strict=True):
            if isinstance(res, Lost):
                # Its worker died even when it ran alone: a recorded failure, not a crash.
                res = Evaluation(0.0, res.reason, {})
            fitness, failure = float(res.fitness), res.failure
            # A non-finite score is a failure, never a good fitness.
            if not math.isfinite(fitness):
                fitness, failure = 0.0, failure or f"non-finite fitness {fitness}"
            candidates[i] = replace(candidates[i], fitness=fitness, failure=failure,
                                    evaluated=True)
        population = candidates
        stats = _stats(generation, params, population, len(todo), eval_time,
                       time.perf_counter() - began)
        history.append(stats)
        if store is not None:
            rows = [_to_row(i, ind) for i, ind in enumerate(population)]
            best = elite_indices([p.fitness for p in population], 1)[0]
            store.write_generation(stage_id, stats, rows, rows[best])
            kill_point("recorded")
        if on_generation is not None:
            on_generation(stats)
        prev_params = params
        generation += 1

    finished = done(generation)
    best = elite_indices([p.fitness for p in population], 1)[0]
    champion = population[best]
    reached = (finished and target_met()) if any(settings.variation) else target_met()
    if finished and any(settings.validation) and population:
        if store is not None and _finished_before(store, stage_id):
            _, row = store.champion(stage_id, "best")  # validated when the stage finished
            champion = replace(population[row.index], fitness=row.fitness)
        else:
            best, score = validated() if any(settings.variation) else _validated(
                settings, population, executor, evaluate_fn, history[-1].task_params)
            champion = replace(population[best], fitness=score)
            if store is not None:
                store.set_champion(stage_id, "best", generation - 1, best, champion.genome,
                                   score)
    if store is not None and finished:
        store.finish_stage(stage_id)
    return EvolutionResult(champion=champion, champion_generation=generation - 1,
                           population=tuple(population), history=tuple(history),
                           reached_target=reached, finished=finished)


def _validated(settings: EvolutionSettings, population: Sequence[Individual],
               executor: Executor, evaluate_fn: EvaluateFn, params: dict) -> tuple[int, float]:
    """(index, mean fitness) of the stage's champion under scenario variation, or
    validation draws (EvolutionSettings.validation).

    The last generation's best met one draw of scenes, and a lucky draw crowns a lucky
    creature (seed 3's MOVE TO LIGHT: 0.534 on its draw, 0.072 on the task's own
    scenes); on fixed scenes the best can be the one fitted closest to them (seed 1's
    FIGHT OR FLIGHT: 0.572 on its four directions, none of eight held out). So the
    VALIDATION_CANDIDATES best of the last generation are each evaluated on the task's
    own scenes and `validation_draws` - 1 fresh draws, and the highest mean wins (ties:
    the better ranked)."""
    ranked = elite_indices([p.fitness for p in population],
                           min(VALIDATION_CANDIDATES, len(population)))
    requests = [EvalRequest(task=settings.task, params=params, seed=eval_seed(settings.seed))]
    requests += [EvalRequest(task=settings.task, params=params,
                             seed=validation_seed(settings.seed, d),
                             variation=settings.validation)
                 for d in range(1, settings.validation_draws)]
    results = executor.map(partial(call_evaluate, evaluate_fn),
                           [(population[i].genome, r) for i in ranked for r in requests])
    scores = [score_of(r) for r in results]
    means = [statistics.fmean(scores[k * len(requests):(k + 1) * len(requests)])
             for k in range(len(ranked))]
    pick = max(range(len(ranked)), key=lambda k: (means[k], -k))
    return ranked[pick], means[pick]


def _finished_before(store: RunStore, stage_id: int) -> bool:
    return any(s["id"] == stage_id and s["finished"] for s in store.stages())


def _check_same_settings(store: RunStore, stage: str, settings: EvolutionSettings) -> None:
    # Continuing a stage with other settings would silently mix two different runs.
    recorded = next(s["settings"] for s in store.stages() if s["name"] == stage)
    now = settings_to_dict(settings)
    # A setting added since the stage began is missing from its record; the stage ran
    # with what is now that setting's default.
    defaults = settings_to_dict(EvolutionSettings())
    for name in sorted(set(recorded) | set(now)):
        was = recorded.get(name, defaults.get(name))
        if name not in RUNTIME_ONLY and was != now.get(name):
            raise RunError(f"{store.folder}: stage '{stage}' was started with {name} = "
                           f"{was!r}, not {now.get(name)!r}")


def _reached(settings: EvolutionSettings, history: Sequence[GenerationRow]) -> bool:
    """The target counts only under the task's final parameters: a fitness earned while
    shaping eases the task is not the task's."""
    target = settings.target_fitness
    if target is None or not history:
        return False
    final = _final_params(settings)
    return _key(history[-1].task_params) == _key(final) and history[-1].best >= target


def _stalled(settings: EvolutionSettings, history: Sequence[GenerationRow]) -> bool:
    """The best has not risen for `stall_generations` generations of the final task: a
    population stuck on one solution rarely leaves it (seed 2's TURN TO LIGHT sat at
    0.317 from generation 12 to 45), and a fresh attempt costs no more than the rest."""
    n = settings.stall_generations
    final = _key(_final_params(settings))
    tail = [h.best for h in history if _key(h.task_params) == final]
    return n > 0 and len(tail) > n and max(tail[-n:]) <= tail[-n - 1]


def _final_params(settings: EvolutionSettings) -> dict:
    return settings.params_at(max([settings.generations, *(
        s.from_generation for s in settings.shaping)]))


def _stats(generation: int, params: dict, population: Sequence[Individual], evaluations: int,
           eval_time: float, wall: float) -> GenerationRow:
    fitness = [p.fitness for p in population]
    return GenerationRow(
        generation=generation, task_params=dict(params), best=max(fitness),
        mean=statistics.fmean(fitness), median=statistics.median(fitness),
        diversity=diversity([p.genome for p in population]),
        failures=sum(p.failure is not None for p in population), evaluations=evaluations,
        evals_per_second=evaluations / eval_time if eval_time > 0 else 0.0, wall_time=wall)


def _to_row(index: int, ind: Individual) -> IndividualRow:
    return IndividualRow(index=index, genome=ind.genome, fitness=ind.fitness,
                         failure=ind.failure, origin=ind.origin, parents=ind.parents,
                         evaluated=ind.evaluated)


def _from_row(row: IndividualRow) -> Individual:
    return Individual(genome=row.genome, origin=row.origin, parents=row.parents,
                      fitness=row.fitness, failure=row.failure, evaluated=row.evaluated)
