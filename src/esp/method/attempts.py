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

A skill with `target_success` asks more of an attempt than its fitness target: its
champion must also pass that share of the common set's trials by the assessment's own
success criterion (esp.method.assess.CRITERIA), or the next attempt runs. A stage's
fitness is a mean of graded scores, and a champion can earn its target by doing part
of every scene well enough: seed 1's ATTACK met its 0.5 and struck within a body length
in 17 of 27 held-out scenes. The share is kept as the attempt's "checked" champion.
When no attempt passes both, the highest share goes on (then the highest mean, then the
earlier attempt).
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from functools import partial

from esp.evolve.loop import EvolutionResult, call_evaluate, score_of
from esp.evolve.population import eval_seed, validation_seed
from esp.evolve.settings import EvolutionSettings
from esp.method.assess import CRITERIA, success_rate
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


def common_set_figures(store: RunStore, stage_id: int, settings: EvolutionSettings,
                       executor, evaluate_fn: Callable[[dict, EvalRequest], Evaluation],
                       need_success: bool) -> tuple[float, float | None]:
    """(mean score, success share or None) of the attempt's "best" champion on the
    common set (`settings` as for choice_requests), read back from its "compared" and
    "checked" champions when a run already measured them; the share is measured only
    when `need_success` (None for a task without a success criterion)."""
    compared = store.champion(stage_id, "compared")
    checked = store.champion(stage_id, "checked")
    criterion = CRITERIA.get(settings.task)
    if compared is not None and (checked is not None or not need_success or not criterion):
        return compared[1].fitness, checked[1].fitness if checked is not None else None
    generation, best = store.champion(stage_id, "best")
    found = executor.map(partial(call_evaluate, evaluate_fn),
                         [(best.genome, r) for r in choice_requests(settings)])
    mean = statistics.fmean(score_of(r) for r in found)
    store.set_champion(stage_id, "compared", generation, best.index, best.genome, mean)
    if criterion is None:
        return mean, None
    share = statistics.fmean(success_rate(settings.task, r) for r in found)
    store.set_champion(stage_id, "checked", generation, best.index, best.genome, share)
    return mean, share


def passes_check(result: EvolutionResult, target_success: float | None, figures) -> bool:
    """Whether an attempt reached its target: its fitness target, and with
    `target_success` that share of the common set's trials (`figures` gives
    common_set_figures' pair on demand)."""
    if not result.reached_target:
        return False
    if target_success is None:
        return True
    share = figures()[1]
    return share is None or share >= target_success


def chosen_attempt(results: Sequence[tuple[int, EvolutionResult]], *, store: RunStore,
                   stage_ids: dict[int, int], settings: EvolutionSettings, executor,
                   evaluate_fn: Callable[[dict, EvalRequest], Evaluation],
                   target_success: float | None = None) -> int:
    """The attempt that goes on (module docstring). `stage_ids` maps each attempt to its
    stage row, `settings` as for choice_requests."""
    def figures(a):
        return common_set_figures(store, stage_ids[a], settings, executor, evaluate_fn,
                                  target_success is not None)

    for a, r in results:
        if passes_check(r, target_success, partial(figures, a)):
            return a
    if len(results) == 1:
        return results[0][0]
    scores = {a: figures(a) for a, _ in results}
    if target_success is None:
        return max(scores, key=lambda a: (scores[a][0], -a))
    return max(scores, key=lambda a: (scores[a][1] or 0.0, scores[a][0], -a))
