"""The generational loop with the real forward task: elitism, shaping, early stop, seed
genomes, identical results on every executor, and resume equal to an uninterrupted run."""

import json
import sqlite3
from pathlib import Path

import numpy as np
import pytest

from esp.errors import RunError
from esp.evolve.executors import ProcessExecutor, SerialExecutor
from esp.evolve.loop import _stalled, evolve
from esp.evolve.population import (
    Variation,
    diversity,
    eval_seed,
    initial_population,
    validation_seed,
)
from esp.evolve.settings import EvolutionSettings, ShapingStage
from esp.store.db import GenerationRow, RunStore
from esp.tasks.evaluate import EvalRequest, evaluate

# A fine speed step, so the short rollouts still give fitness that differs.
SETTINGS = EvolutionSettings(population=6, generations=3, elite=2, seed=1,
                             task_params={"duration": 0.5, "step": 0.0005},
                             crossover_rate=0.3, graft_rate=0.2)


def results(folder):
    """Everything a run decided (timings left out), as stored."""
    conn = sqlite3.connect(folder / "run.db")
    try:
        inds = conn.execute("SELECT generation, idx, genome, fitness, failure, origin, "
                            "parents, evaluated FROM individuals ORDER BY generation, idx"
                            ).fetchall()
        gens = conn.execute("SELECT generation, task_params, best, mean, median, diversity, "
                            "failures, evaluations FROM generations ORDER BY generation"
                            ).fetchall()
        champ = conn.execute("SELECT generation, idx, genome, fitness FROM champions"
                             ).fetchall()
    finally:
        conn.close()
    return inds, gens, champ


def run_into(folder, executor, settings=SETTINGS, **kw):
    with RunStore.create(folder, {}) as store:
        return evolve(settings, executor=executor, store=store, **kw)


def test_elites_are_kept_unchanged_with_their_fitness(tmp_path):
    result = run_into(tmp_path / "run", SerialExecutor())
    with RunStore.open(tmp_path / "run", write=False) as store:
        for g in range(1, 3):
            before = store.individuals(1, g - 1)
            now = store.individuals(1, g)
            ranked = sorted(before, key=lambda r: (-r.fitness, r.index))[:2]
            for kept, best in zip(now[:2], ranked, strict=True):
                assert kept.origin == "elite" and kept.parents == (best.index,)
                assert kept.genome == best.genome and kept.fitness == best.fitness
                assert not kept.evaluated
            assert all(r.evaluated and r.origin != "elite" for r in now[2:])
    bests = [h.best for h in result.history]
    assert bests == sorted(bests)
    assert result.champion.fitness == bests[-1]


def test_shaping_change_re_evaluates_elites(tmp_path):
    shaped = EvolutionSettings(**{**SETTINGS.__dict__, "shaping": (
        ShapingStage(from_generation=1, params={"duration": 0.6}),)})
    result = run_into(tmp_path / "run", SerialExecutor(), shaped)
    assert [h.task_params["duration"] for h in result.history] == [0.5, 0.6, 0.6]
    with RunStore.open(tmp_path / "run", write=False) as store:
        assert all(r.evaluated for r in store.individuals(1, 1))
        assert not any(r.evaluated for r in store.individuals(1, 2)[:2])
    assert [h.evaluations for h in result.history] == [6, 6, 4]


def test_target_fitness_stops_the_stage_early(tmp_path):
    easy = EvolutionSettings(**{**SETTINGS.__dict__, "target_fitness": 0.0})
    result = run_into(tmp_path / "run", SerialExecutor(), easy)
    assert result.reached_target and result.finished
    assert len(result.history) == 1
    with RunStore.open(tmp_path / "run", write=False) as store:
        assert store.stages()[0]["finished"]


def test_a_target_met_ends_the_stage_only_once_accept_takes_its_champion(tmp_path):
    easy = EvolutionSettings(**{**SETTINGS.__dict__, "target_fitness": 0.0})
    seen = []

    def after_two(genome):  # refuses the champions of generations 0 and 1
        seen.append(genome)
        return len(seen) > 2

    result = run_into(tmp_path / "run", SerialExecutor(), easy, accept=after_two)
    assert result.reached_target and len(result.history) == 3
    with RunStore.open(tmp_path / "run", write=False) as store:
        bests = [store.champion(1, "best")[1].genome]
    assert seen[-1] == bests[0] == result.champion.genome
    refused = run_into(tmp_path / "never", SerialExecutor(), easy, accept=lambda g: False)
    assert len(refused.history) == SETTINGS.generations and not refused.reached_target
    # with validation, the champion judged is the validated pick the stage ends with
    # (run seed 3: generation 0's fittest is not its validated pick)
    checked = EvolutionSettings(**{**easy.__dict__, "validate_friction": 0.25, "seed": 3,
                                   "task_params": {"duration": 1.0, "step": 0.0005}})
    judged = []
    validated = run_into(tmp_path / "validated", SerialExecutor(), checked,
                         accept=lambda g: judged.append(g) or True)
    assert len(validated.history) == 1 and judged == [validated.champion.genome]
    fittest = max(validated.population, key=lambda i: i.fitness)
    assert fittest.genome != validated.champion.genome


def test_a_target_met_while_shaping_eases_the_task_does_not_end_the_stage(tmp_path):
    shaped = EvolutionSettings(**{**SETTINGS.__dict__, "target_fitness": 0.0, "shaping": (
        ShapingStage(from_generation=2, params={"duration": 0.6}),)})
    result = run_into(tmp_path / "run", SerialExecutor(), shaped)
    # every generation meets 0.0; the first under the final parameters is generation 2
    assert result.reached_target and len(result.history) == 3
    assert result.history[-1].task_params["duration"] == 0.6


def _rows(bests, params_of=lambda g: {}):
    return [GenerationRow(generation=g, task_params={**SETTINGS.task_params, **params_of(g)},
                          best=b, mean=b, median=b, diversity=0.0, failures=0, evaluations=1,
                          evals_per_second=1.0, wall_time=0.0) for g, b in enumerate(bests)]


def test_a_stage_stalls_only_after_n_generations_without_a_rise_on_the_final_task():
    stall = EvolutionSettings(**{**SETTINGS.__dict__, "generations": 20,
                                 "stall_generations": 3})
    assert not _stalled(stall, _rows([0.1, 0.2, 0.2, 0.2]))
    assert _stalled(stall, _rows([0.1, 0.2, 0.2, 0.2, 0.2]))
    assert not _stalled(stall, _rows([0.1, 0.2, 0.2, 0.2, 0.3]))
    never = EvolutionSettings(**{**stall.__dict__, "stall_generations": 0})
    assert not _stalled(never, _rows([0.2] * 10))
    # generations under shaping's eased task do not count
    shaped = EvolutionSettings(**{**stall.__dict__, "shaping": (
        ShapingStage(from_generation=4, params={"duration": 0.6}),)})
    eased = _rows([0.5] * 6, lambda g: {"duration": 0.5 if g < 4 else 0.6})
    assert not _stalled(shaped, eased)
    assert _stalled(shaped, eased + _rows([0.5] * 2, lambda g: {"duration": 0.6}))


def test_a_stalled_stage_ends_finished_without_its_target(tmp_path):
    stall = EvolutionSettings(**{**SETTINGS.__dict__, "generations": 12,
                                 "stall_generations": 1, "target_fitness": 100.0})
    result = run_into(tmp_path / "run", SerialExecutor(), stall)
    bests = [h.best for h in result.history]
    assert result.finished and not result.reached_target
    # it ran on while each generation beat the one before, and not one generation more
    assert all(b > a for a, b in zip(bests[:-2], bests[1:-1], strict=True))
    assert len(bests) == 12 or bests[-1] == bests[-2]
    with RunStore.open(tmp_path / "run", write=False) as store:
        assert store.stages()[0]["finished"]


def test_seed_genomes_start_generation_zero():
    seed = Variation().random(np.random.default_rng(11))
    settings = EvolutionSettings(**{**SETTINGS.__dict__, "generations": 1})
    result = evolve(settings, executor=SerialExecutor(), seeds=[seed])
    first, *rest = result.population
    assert first.origin == "seed" and first.genome == seed
    assert all(p.origin == "mutation" and p.parents == (0,) for p in rest)


def test_fresh_networks_give_part_of_generation_zero_a_new_network_on_the_seed():
    from esp.genome.codec import genome_from_dict

    seed = Variation().random(np.random.default_rng(11))
    plain = initial_population(SETTINGS, Variation(), [seed])
    settings = EvolutionSettings(**{**SETTINGS.__dict__, "fresh_networks": 0.5,
                                    "population": 11})
    population = initial_population(settings, Variation(), [seed])
    origins = [p.origin for p in population]
    assert origins == ["seed"] + ["mutation"] * 5 + ["fresh"] * 5
    before = genome_from_dict(seed).brain
    for ind in population[6:]:
        assert ind.parents == (0,)
        brain = genome_from_dict(ind.genome).brain
        # the seed's own nodes are still there, only muscles were rewired; new nodes follow
        assert [n.id for n in brain[:len(before)]] == [n.id for n in before]
        assert len(brain) > len(before)
    assert len({repr(p.genome["brain"]) for p in population[6:]}) == 5  # all different
    # without the option nothing changes
    assert [p.origin for p in plain] == ["seed"] + ["mutation"] * (SETTINGS.population - 1)


def test_same_results_with_serial_one_and_two_worker_processes(tmp_path):
    run_into(tmp_path / "serial", SerialExecutor())
    with ProcessExecutor(1) as one:
        run_into(tmp_path / "one", one)
    with ProcessExecutor(2) as two:
        run_into(tmp_path / "two", two)
    serial = results(tmp_path / "serial")
    assert len(serial[0]) == 18
    # Real evaluations happened: not every individual failed or scored the same.
    assert len({row[3] for row in serial[0]}) > 3
    assert results(tmp_path / "one") == serial
    assert results(tmp_path / "two") == serial


def test_resumed_run_equals_uninterrupted_run(tmp_path):
    run_into(tmp_path / "whole", SerialExecutor())
    partial = run_into(tmp_path / "cut", SerialExecutor(), stop_after=1)
    assert not partial.finished and len(partial.history) == 1
    with RunStore.open(tmp_path / "cut", write=True) as store:
        resumed = evolve(SETTINGS, executor=SerialExecutor(), store=store)
    assert resumed.finished
    assert results(tmp_path / "cut") == results(tmp_path / "whole")


def test_diversity_is_zero_for_clones_and_grows_with_differences():
    g = Variation().random(np.random.default_rng(2))
    assert diversity([g, g, g]) == 0.0
    bigger = {**g, "brain": g["brain"] + g["brain"][:1]}
    assert diversity([g, bigger]) > 0.0


def test_continuing_a_stage_with_other_settings_is_refused(tmp_path):
    run_into(tmp_path / "run", SerialExecutor(), stop_after=1)
    other = EvolutionSettings(**{**SETTINGS.__dict__, "seed": 6, "workers": 2})
    with RunStore.open(tmp_path / "run", write=True) as store:
        with pytest.raises(RunError, match="seed"):
            evolve(other, executor=SerialExecutor(), store=store)
        assert store.last_generation(1) == 0
        # Another worker count is fine: it never changes results.
        evolve(EvolutionSettings(**{**SETTINGS.__dict__, "workers": 2}),
               executor=SerialExecutor(), store=store)
        assert store.last_generation(1) == 2


def test_a_wider_first_draw_fills_generation_0_only(tmp_path):
    wide = EvolutionSettings(**{**SETTINGS.__dict__, "initial_factor": 3})
    result = run_into(tmp_path / "run", SerialExecutor(), wide)
    assert [h.evaluations for h in result.history][:2] == [18, 6 - wide.elite]
    with RunStore.open(tmp_path / "run", write=False) as store:
        first = store.individuals(1, 0)
        second = store.individuals(1, 1)
    assert len(first) == 18 and len(second) == 6
    # The elites of generation 1 are the best of the wide draw.
    best = sorted(first, key=lambda r: -r.fitness)[: wide.elite]
    assert [r.genome for r in second[: wide.elite]] == [r.genome for r in best]


def test_no_offspring_grows_a_body_where_the_stage_forbids_body_changes():
    from esp.evolve.population import Variation
    from esp.genome.codec import genome_from_dict
    from esp.genome.mutate import Permissions

    locked = Variation(permissions=Permissions(body=False, muscles=False,
                                               photoreceptors=False))
    free = Variation()
    rng = np.random.default_rng(4)
    grew = 0
    for k in range(30):
        a = free.random(np.random.default_rng([k, 1]))
        b = free.random(np.random.default_rng([k, 2]))
        body = genome_from_dict(a).segments, genome_from_dict(a).joints
        for how in ("graft", "crossover"):
            child = genome_from_dict(locked.cross(a, b, rng, how))
            assert (child.segments, child.joints) == body
        grown = genome_from_dict(free.cross(a, b, rng, "graft"))
        grew += len(grown.segments) > len(body[0])
    assert grew > 0  # grafting does grow bodies where it is allowed


SEEKER = json.loads((Path(__file__).parents[2] / "zoo" / "light_seeker.json").read_text())
VARIED = EvolutionSettings(task="turn_to_light", population=4, generations=3, elite=1,
                           seed=2, task_params={"duration": 1.0, "settle": 0.2},
                           vary_angle=30.0, vary_distance=0.3)


def test_under_variation_each_generation_meets_new_scenes_and_elites_are_re_evaluated(
        tmp_path):
    run_into(tmp_path / "serial", SerialExecutor(), VARIED, seeds=[SEEKER])
    with RunStore.open(tmp_path / "serial", write=False) as store:
        for g in (1, 2):
            elite = store.individuals(1, g)[0]
            parent = store.individuals(1, g - 1)[elite.parents[0]]
            assert elite.origin == "elite" and elite.evaluated
            # the same genome on this generation's scenes scores otherwise
            assert elite.genome == parent.genome and elite.fitness != parent.fitness
    with ProcessExecutor(2) as two:
        run_into(tmp_path / "two", two, VARIED, seeds=[SEEKER])
    assert results(tmp_path / "two") == results(tmp_path / "serial")


# Fixed scenes, champion picked on validation draws turned and scaled as VARIED's are.
VALIDATED = EvolutionSettings(**{**VARIED.__dict__, "vary_angle": 0.0, "vary_distance": 0.0,
                                 "validate_angle": 30.0, "validate_distance": 0.3})


# Varied scenes, validated on floors of other frictions too.
ON_FLOORS = EvolutionSettings(**{**VARIED.__dict__, "validate_friction": 0.4})
# Varied scenes, each candidate validated on its own scenes and four fresh draws.
MORE_DRAWS = EvolutionSettings(**{**VARIED.__dict__, "validation_draws": 5})


def test_validation_draws_vary_the_floors_by_validate_friction_on_top_of_the_variation():
    assert VARIED.validation == (30.0, 0.3, 0.0, 0.0)
    assert ON_FLOORS.validation == (30.0, 0.3, 0.0, 0.4)
    assert VALIDATED.validation == (30.0, 0.3, 0.0, 0.0)
    turns = EvolutionSettings(task="left_turn", vary_lead_in=2.0, validate_friction=0.25)
    assert turns.validation == (0.0, 0.0, 2.0, 0.25)
    assert EvolutionSettings(task="forward", validate_friction=0.25).validation == (
        0.0, 0.0, 0.0, 0.25)


@pytest.mark.parametrize("settings", [VARIED, VALIDATED, ON_FLOORS, MORE_DRAWS],
                         ids=["varied", "fixed scenes", "other floors", "five draws"])
def test_a_stage_s_champion_is_the_best_mean_over_validation_draws(tmp_path, settings):
    result = run_into(tmp_path / "run", SerialExecutor(), settings, seeds=[SEEKER])
    last = result.population
    ranked = sorted(range(len(last)), key=lambda i: (-last[i].fitness, i))
    params = result.history[-1].task_params
    requests = [EvalRequest(task=settings.task, params=params, seed=eval_seed(settings.seed))] + [
        EvalRequest(task=settings.task, params=params, seed=validation_seed(settings.seed, d),
                    variation=settings.validation) for d in range(1, settings.validation_draws)]
    means = {i: np.mean([evaluate(last[i].genome, r).fitness for r in requests])
             for i in ranked}
    pick = max(ranked, key=lambda i: (means[i], -ranked.index(i)))
    assert result.champion.genome == last[pick].genome
    assert result.champion.fitness == pytest.approx(means[pick])
    with RunStore.open(tmp_path / "run", write=False) as store:
        generation, row = store.champion(1, "best")
        assert generation == settings.generations - 1 and row.index == pick
        assert row.fitness == pytest.approx(means[pick])
    # Continuing the finished stage (the ESP runner does, on resume) reads the pick back.
    with RunStore.open(tmp_path / "run", write=True) as store:
        again = evolve(settings, executor=SerialExecutor(), store=store, seeds=[SEEKER])
    assert again.champion == result.champion


def test_a_stage_recorded_before_a_setting_existed_continues_with_its_default(tmp_path):
    run_into(tmp_path / "run", SerialExecutor(), stop_after=1)
    db = sqlite3.connect(tmp_path / "run" / "run.db")
    with db:
        (raw,) = db.execute("SELECT settings FROM stages WHERE id = 1").fetchone()
        old = {k: v for k, v in json.loads(raw).items() if k not in ("vary_angle", "vary_distance")}
        db.execute("UPDATE stages SET settings = ? WHERE id = 1", (json.dumps(old),))
    db.close()
    with RunStore.open(tmp_path / "run", write=True) as store:
        evolve(SETTINGS, executor=SerialExecutor(), store=store)
        assert store.last_generation(1) == 2
        with pytest.raises(RunError, match="vary_angle"):
            evolve(EvolutionSettings(**{**SETTINGS.__dict__, "vary_angle": 10.0}),
                   executor=SerialExecutor(), store=store)


def test_under_variation_a_target_met_on_one_draw_counts_only_once_validated(tmp_path):
    # a generation's best met its own draw of scenes; the stage ends only when the
    # champion that draw would crown also meets the target on the validation scenes
    for seed in range(2, 12):  # a run seed whose generation 0 had a lucky draw
        settings = EvolutionSettings(**{**VARIED.__dict__, "seed": seed})
        first = run_into(tmp_path / f"one-{seed}", SerialExecutor(),
                         EvolutionSettings(**{**settings.__dict__, "generations": 1}),
                         seeds=[SEEKER])
        drawn, validated = first.history[0].best, first.champion.fitness
        if validated < drawn:
            break
    assert validated < drawn
    between = (drawn + validated) / 2
    result = run_into(tmp_path / "between", SerialExecutor(),
                      EvolutionSettings(**{**settings.__dict__, "target_fitness": between}),
                      seeds=[SEEKER])
    assert len(result.history) > 1  # generation 0's draw alone does not end it
    assert result.reached_target == (result.champion.fitness >= between)
    easy = run_into(tmp_path / "easy", SerialExecutor(),
                    EvolutionSettings(**{**settings.__dict__, "target_fitness": validated}),
                    seeds=[SEEKER])
    assert len(easy.history) == 1 and easy.reached_target
    assert easy.champion.fitness == pytest.approx(validated)
