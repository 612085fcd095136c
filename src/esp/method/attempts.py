"""Which attempt at a skill goes on.

The first attempt that reaches its target goes on. When every attempt misses, their
champions are compared, and not on the fitness each stage recorded: under scenario
variation or validation that is a mean over draws of scenes seeded by the attempt, so
two attempts were measured on different scenes and the higher figure is partly the
kinder draw (seed 1's STRIKE on five floors: attempt 2 recorded 0.702 against 0.696;
on this common set, 35 scenes, it scored 0.651 against 0.742 and struck in 20 where
attempt 1 struck in 29, and held-out it struck on 3 of 8 floors and walks against 8).
So every attempt's champion is scored again on one common set: the task's own scenes
and `choice_draws` draws (6 unless the skill says) of the stage's validation variation
(its scenario variation, or validate_angle and validate_distance, with floors varied by
validate_friction), seeded by the run and the skill but not the attempt, with the task
parameters the stage ends on (after shaping).
The highest mean goes on (ties: the earlier attempt). Each score is kept as the
attempt's "compared" champion, so a resumed run reads it rather than running it again.

A skill with `target_success` asks more of an attempt than its fitness target: its
champion must also pass that share of the common set's trials by the assessment's own
success criterion (esp.method.assess.CRITERIA), or the next attempt runs; one that
passes every such trial ends the stage even below its fitness target, since no later
attempt could rank above it (seed 8's RIGHT TURN attempt 1 passed 21 of 21, validated
0.457 against the target 0.7; its attempt 2 ran 32 minutes to pass 20 of 21, and
attempt 1 went on, as it did in two of seed 7's STRIKE stages). A stage's
fitness is a mean of graded scores, and a champion can earn its target by doing part
of every scene well enough: seed 1's ATTACK met its 0.5 and struck within a body length
in 17 of 27 held-out scenes. The share is kept as the attempt's "checked" champion.
When no attempt passes both, the highest share goes on (then the highest mean, then the
earlier attempt).

A skill with `hall_of_fame = N` takes each attempt's champion from a wider field than
the loop's last generation: the best of each of the attempt's last N generations under
the task's final parameters (after shaping), with the loop's champion, each scored on
the attempt's own scenes and `choice_draws` fresh draws of its validation variation
(seeded by the attempt, so not the common set the check and the comparison use). The
highest share passed by the assessment's criterion wins (then the highest mean; ties:
the loop's champion, then the later generation). Under scenario variation a
generation's best met one draw, and the last generation can be a poor one: the bests
of seed 7's last 25 ATTACK generations passed 5 to 31 of the 49-scene sweep, and their
shares of the common set followed it (0.2 for the two at 5, 0.60 to 0.71 for those at
27 to 31). The winner is kept as the attempt's "fame" champion (its figure is the
share, or the mean for a task with no criterion) and stands for the attempt from then
on.

A skill with `success_before_stop` does not let its fitness target end an attempt
early unless the generation's champion also passes `target_success` of the common set,
the check's own trials: an attempt that meets its fitness target with a champion that
would fail the check evolves on rather than ending for the next attempt to start from
nothing (seed 14's FORWARD met 0.8 in generation 25, the first of full-length trials,
and walked 2 of 4 held-out floors). An attempt so ended keeps the champion it accepted,
not a hall-of-fame pick made on other draws (seed 14's: 0.897 of the common set). On
the attempt's own draws instead, seed 14's generation-31 champion passed 0.923 of them
and 0.821 of the common set, so that attempt ended and failed its check all the same.

A skill with `ceiling_check` only chooses between the skills it uses (it may wire no
muscle and no muscle sigma node), so on a trial they fail alone it cannot succeed:
FIGHT OR FLIGHT strikes no disc its ATTACK misses. Its check then asks target_success
or, where the skills it uses pass fewer of the common set's trials, as many as they
pass: each scene run from the start by each used skill alone at 1, a scene passed if
one of them passes it (its ceiling). Seed 8's ATTACK, alone, struck 38 of FIGHT OR
FLIGHT's 52 common discs (0.731) where it struck 20 of its 24 held-out ones: asking
0.8 there kept every attempt evolving for its 50 generations for a share no switch
could reach.
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Callable, Sequence
from functools import partial

from esp.evolve.loop import EvolutionResult, call_evaluate, score_of
from esp.evolve.population import eval_seed, validation_seed
from esp.evolve.settings import EvolutionSettings
from esp.method.assess import CRITERIA, success_rate, trial_successes
from esp.store.db import IndividualRow, RunStore
from esp.tasks.evaluate import EvalRequest, Evaluation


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
                    for d in range(1, settings.choice_draws + 1)]


def attempt_champion(store: RunStore, stage_id: int) -> tuple[int, IndividualRow] | None:
    """(generation, row) of the attempt's champion: its "fame" pick if it has one, else
    the loop's "best"."""
    return store.champion(stage_id, "fame") or store.champion(stage_id, "best")


def generation_best(store: RunStore, stage_id: int, generation: int) -> IndividualRow | None:
    """The fittest individual of one generation of a stage (ties: the lower index);
    None if the stage has not recorded that generation."""
    rows = store.individuals(stage_id, generation)
    return max(rows, key=lambda r: (r.fitness, -r.index)) if rows else None


def fame_candidates(store: RunStore, stage_id: int, settings: EvolutionSettings,
                    generations: int) -> list[tuple[int, IndividualRow]]:
    """(generation, row): the loop's champion, then the best of each of the last
    `generations` generations under the final task parameters, newest first, each
    genome once."""
    final = json.dumps(settings.params_at(settings.generations - 1), sort_keys=True)
    history = [h for h in store.generations(stage_id)
               if json.dumps(h.task_params, sort_keys=True) == final][-generations:]
    found = [store.champion(stage_id, "best")]
    found += [(h.generation, generation_best(store, stage_id, h.generation))
              for h in reversed(history)]
    out, seen = [], set()
    for generation, row in found:
        key = json.dumps(row.genome, sort_keys=True)
        if key not in seen:
            seen.add(key)
            out.append((generation, row))
    return out


def draws_figures(genomes: Sequence[dict], settings: EvolutionSettings, executor,
                  evaluate_fn: Callable[[dict, EvalRequest], Evaluation]
                  ) -> tuple[list[float], list[float]]:
    """(means, shares) of each genome on choice_requests(settings): an attempt's own
    draws with its own settings, the common set with those of attempt 0; a task without
    a success criterion has its means for shares."""
    requests = choice_requests(settings)
    found = executor.map(partial(call_evaluate, evaluate_fn),
                         [(g, r) for g in genomes for r in requests])
    n = len(requests)
    runs = [found[k * n:(k + 1) * n] for k in range(len(genomes))]
    means = [statistics.fmean(score_of(r) for r in rs) for rs in runs]
    shares = ([statistics.fmean(success_rate(settings.task, r) for r in rs) for rs in runs]
              if settings.task in CRITERIA else means)
    return means, shares


def uses_ceiling(genome: dict, settings: EvolutionSettings, executor,
                 alone: Sequence[Callable[[dict, EvalRequest], Evaluation]]) -> float:
    """The share of the common set (`settings` as for choice_requests) that `genome`
    passes with the best of its used skills on each scene (module docstring); `alone`
    evaluates it with one used skill held at 1, one function per used skill."""
    criterion = CRITERIA[settings.task]
    requests = choice_requests(settings)
    found = [executor.map(partial(call_evaluate, fn), [(genome, r) for r in requests])
             for fn in alone]
    shares = []
    for k in range(len(requests)):
        verdicts = [_scene_verdicts(criterion, runs[k]) for runs in found]
        scenes = max(len(v) for v in verdicts)
        # a failed evaluation passes none of its scenes
        best = [any(v[s] for v in verdicts if v) for s in range(scenes)]
        trials = trial_successes(settings.task, best)
        shares.append(sum(trials) / len(trials) if trials else 0.0)
    return statistics.fmean(shares)


def _scene_verdicts(criterion, ev) -> list[bool]:
    if not isinstance(ev, Evaluation) or ev.failure:
        return []
    return [bool(criterion.test(r)) for r in ev.details.get("scenarios", [])]


def success_check(common: EvolutionSettings, executor,
                  evaluate_fn: Callable[[dict, EvalRequest], Evaluation],
                  target_success: float) -> Callable[[dict], bool]:
    """A skill's success_before_stop: whether a genome passes `target_success` of the
    common set (`common` as for choice_requests), the set the attempt's check is made
    on, for `evolve`'s accept."""
    def accept(genome: dict) -> bool:
        return draws_figures([genome], common, executor, evaluate_fn)[1][0] \
            >= target_success
    return accept


def fame_champion(store: RunStore, stage_id: int, settings: EvolutionSettings, executor,
                  evaluate_fn: Callable[[dict, EvalRequest], Evaluation],
                  generations: int) -> tuple[int, IndividualRow]:
    """The attempt's "fame" champion (module docstring), measured once and kept;
    `settings` are the attempt's own."""
    kept = store.champion(stage_id, "fame")
    if kept is not None:
        return kept
    candidates = fame_candidates(store, stage_id, settings, generations)
    # the attempt's seed: its own draws
    means, shares = draws_figures([row.genome for _, row in candidates], settings,
                                  executor, evaluate_fn)
    k = max(range(len(candidates)), key=lambda k: (shares[k], means[k], -k))
    generation, row = candidates[k]
    store.set_champion(stage_id, "fame", generation, row.index, row.genome, shares[k])
    return store.champion(stage_id, "fame")


def common_set_figures(store: RunStore, stage_id: int, settings: EvolutionSettings,
                       executor, evaluate_fn: Callable[[dict, EvalRequest], Evaluation],
                       need_success: bool) -> tuple[float, float | None]:
    """(mean score, success share or None) of the attempt's champion on the
    common set (`settings` as for choice_requests), read back from its "compared" and
    "checked" champions when a run already measured them; the share is measured only
    when `need_success` (None for a task without a success criterion)."""
    compared = store.champion(stage_id, "compared")
    checked = store.champion(stage_id, "checked")
    criterion = CRITERIA.get(settings.task)
    if compared is not None and (checked is not None or not need_success or not criterion):
        return compared[1].fitness, checked[1].fitness if checked is not None else None
    generation, best = attempt_champion(store, stage_id)
    (mean,), (share,) = draws_figures([best.genome], settings, executor, evaluate_fn)
    store.set_champion(stage_id, "compared", generation, best.index, best.genome, mean)
    if criterion is None:
        return mean, None
    store.set_champion(stage_id, "checked", generation, best.index, best.genome, share)
    return mean, share


def passes_check(reached_target: bool, target_success: float | None, figures) -> bool:
    """Whether an attempt reached its target: its fitness target, and with
    `target_success` that share of the common set's trials (`figures` gives
    common_set_figures' pair on demand). With `target_success`, a champion that passes
    every trial of the common set ends the stage even below its fitness target: attempts
    are ranked by that share first, so no later one could go on ahead of it."""
    if target_success is None:
        return reached_target
    share = figures()[1]
    if share is None:
        return reached_target
    return share >= 1.0 or (reached_target and share >= target_success)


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
        if passes_check(r.reached_target, target_success, partial(figures, a)):
            return a
    if len(results) == 1:
        return results[0][0]
    scores = {a: figures(a) for a, _ in results}
    if target_success is None:
        return max(scores, key=lambda a: (scores[a][0], -a))
    return max(scores, key=lambda a: (scores[a][1] or 0.0, scores[a][0], -a))
