"""Which attempt at a skill goes on.

The first attempt that reaches its target goes on. When every attempt misses, their
champions are compared, and not on the fitness each stage recorded: under scenario
variation or validation that is a mean over draws of scenes seeded by the attempt, so
two attempts were measured on different scenes and the higher figure is partly the
kinder draw (seed 1's STRIKE on five floors: attempt 2 recorded 0.702 against 0.696;
on this common set, 35 scenes, it scored 0.651 against 0.742 and struck in 20 where
attempt 1 struck in 29, and held-out it struck on 3 of 8 floors and walks against 8).
So every attempt's champion is scored again on one common set: the task's own scenes
and CHOICE_DRAWS draws of the stage's validation variation (its scenario variation, or
validate_angle and validate_distance, with floors varied by validate_friction), seeded
by the run and the skill but not the attempt, with the task parameters the stage ends
on (after shaping).
The highest mean goes on (ties: the earlier attempt). Each score is kept as the
attempt's "compared" champion, so a resumed run reads it rather than running it again.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from functools import partial

from esp.evolve.loop import EvolutionResult, call_evaluate, score_of
from esp.evolve.population import eval_seed, validation_seed
from esp.evolve.settings import EvolutionSettings
from esp.store.db import RunStore
from esp.tasks.evaluate import EvalRequest, Evaluation

CHOICE_DRAWS = 6


def choice_requests(settings: EvolutionSettings) -> list[EvalRequest]:
    """The common set the attempts are compared on; `settings` are the skill's with the
    seed that no attempt has (esp.method.runner.stage_settings with attempt 0)."""
    params = settings.params_at(settings.generations - 1)
    own = EvalRequest(task=settings.task, params=params, seed=eval_seed(settings.seed))
    if not any(settings.validation):
        return [own]
    return [own] + [EvalRequest(task=settings.task, params=params,
                                seed=validation_seed(settings.seed, d),
                                variation=settings.validation)
                    for d in range(1, CHOICE_DRAWS + 1)]


def chosen_attempt(results: Sequence[tuple[int, EvolutionResult]], *, store: RunStore,
                   stage_ids: dict[int, int], settings: EvolutionSettings, executor,
                   evaluate_fn: Callable[[dict, EvalRequest], Evaluation]) -> int:
    """The attempt that goes on (module docstring). `stage_ids` maps each attempt to its
    stage row, `settings` as for choice_requests."""
    for a, r in results:
        if r.reached_target:
            return a
    if len(results) == 1:
        return results[0][0]
    scores = {}
    for a, _ in results:
        kept = store.champion(stage_ids[a], "compared")
        if kept is not None:
            scores[a] = kept[1].fitness
            continue
        generation, best = store.champion(stage_ids[a], "best")
        found = executor.map(partial(call_evaluate, evaluate_fn),
                             [(best.genome, r) for r in choice_requests(settings)])
        scores[a] = statistics.fmean(score_of(r) for r in found)
        store.set_champion(stage_ids[a], "compared", generation, best.index, best.genome,
                           scores[a])
    return max(scores, key=lambda a: (scores[a], -a))
