"""Physics that fails, end to end: a creature flung past the speed cap is scored as
failed, its reason lands in the run database, the run goes on, and it never counts as a
good fitness; a seed genome past the expression caps is refused before anything is
written."""

from __future__ import annotations

import sys
from pathlib import Path

import faults
import pytest

from esp.errors import InputError
from esp.evolve.executors import ProcessExecutor, SerialExecutor
from esp.evolve.loop import evolve
from esp.evolve.settings import EvolutionSettings
from esp.genome.codec import genome_to_dict
from esp.store.db import RunStore

sys.path.insert(0, str(Path(__file__).parents[1] / "tasks"))
import creatures  # noqa: E402


def _past_the_caps() -> dict:
    # The paddler's paddle attached to itself and repeated 1000 times: far past the caps.
    doc = genome_to_dict(creatures.paddler())
    doc["segments"][1]["recursive_limit"] = 1000
    doc["joints"].append({**doc["joints"][0], "id": 99, "parent": 2, "child": 2})
    return doc


def test_failed_physics_is_recorded_with_its_reason_and_the_run_goes_on(tmp_path):
    wild = genome_to_dict(creatures.paddler(frequency=4.0))
    settings = EvolutionSettings(population=4, generations=2, elite=1, seed=3,
                                 task_params={"duration": 2.0})
    with RunStore.create(tmp_path / "run", {}) as store, ProcessExecutor(2) as pool:
        result = evolve(settings, executor=pool, store=store, seeds=[wild],
                        evaluate_fn=faults.evaluate_amplified)
        stage = store.stages()[0]["id"]
        first = store.individuals(stage, 0)
        stats = store.generations(stage)
        rows = first + store.individuals(stage, 1)
    assert result.finished and len(stats) == 2
    assert first[0].origin == "seed" and first[0].genome == wild
    assert first[0].fitness == 0.0 and "speed cap" in first[0].failure
    assert stats[0].failures >= 1
    # A failure never scores: every failed individual has fitness 0.
    assert all(r.fitness == 0.0 for r in rows if r.failure)
    assert result.champion.fitness == max(r.fitness for r in rows[-4:])


def test_a_seed_genome_past_the_caps_is_refused_before_anything_is_recorded(tmp_path):
    settings = EvolutionSettings(population=3, generations=1, elite=1, seed=3,
                                 task_params={"duration": 0.3})
    with RunStore.create(tmp_path / "run", {}) as store:
        with pytest.raises(InputError, match="recursive_limit"):
            evolve(settings, executor=SerialExecutor(), store=store, seeds=[_past_the_caps()])
        assert store.count_rows("generations") == 0
