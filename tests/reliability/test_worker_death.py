"""A process-pool worker that dies (segfault, SIGKILL as from the OOM killer) never ends
a run: the lost work is retried once, an item that kills its worker every time becomes a
recorded failure with its reason, and the run goes on to the same results otherwise."""

from __future__ import annotations

import json
from functools import partial

import faults
from faults import stored_results

from esp.evolve.executors import Lost, ProcessExecutor, SerialExecutor
from esp.evolve.loop import evolve
from esp.evolve.settings import EvolutionSettings
from esp.store.db import RunStore

SETTINGS = EvolutionSettings(population=6, generations=2, elite=1, seed=11,
                             task_params={"duration": 0.3})


def square_or_die(x: int) -> int:
    if x == 3:
        faults.segfault()
    return x * x


def run_into(folder, executor, **kw):
    with RunStore.create(folder, {}) as store:
        return evolve(SETTINGS, executor=executor, store=store, **kw)


def test_an_item_that_always_kills_its_worker_comes_back_lost_and_the_rest_finish():
    with ProcessExecutor(2) as pool:
        out = pool.map(square_or_die, range(8))
        # The pool works again afterwards.
        again = pool.map(square_or_die, [5, 6])
    assert out[:3] == [0, 1, 4] and out[4:] == [16, 25, 36, 49]
    assert isinstance(out[3], Lost) and out[3].reason.startswith("worker process died")
    # A segfaulting worker reported "exited with status 255" on one CI machine, no signal.
    assert "SIGSEGV" in out[3].reason or "exited with status" in out[3].reason
    assert again == [25, 36]


def test_a_worker_segfault_costs_one_retry_and_changes_no_result(tmp_path):
    run_into(tmp_path / "serial", SerialExecutor())
    marker = tmp_path / "segfault-once"
    marker.touch()
    with ProcessExecutor(2) as pool:
        run_into(tmp_path / "pool", pool, evaluate_fn=partial(faults.segfault_once, str(marker)))
        restarts = pool.restarts
    assert not marker.exists()  # the fault really happened
    assert restarts == 1
    assert stored_results(tmp_path / "pool") == stored_results(tmp_path / "serial")


def test_a_genome_that_always_kills_its_worker_is_a_recorded_failure(tmp_path):
    run_into(tmp_path / "serial", SerialExecutor())
    with RunStore.open(tmp_path / "serial", write=False) as store:
        clean = store.individuals(store.stages()[0]["id"], 0)
    victim = json.dumps(clean[2].genome, sort_keys=True)
    with ProcessExecutor(2) as pool:
        result = run_into(tmp_path / "pool", pool,
                          evaluate_fn=partial(faults.dies_on, victim, "sigkill"))
    assert result.finished
    with RunStore.open(tmp_path / "pool", write=False) as store:
        stage = store.stages()[0]["id"]
        first = store.individuals(stage, 0)
        assert store.last_generation(stage) == SETTINGS.generations - 1
    assert first[2].fitness == 0.0
    assert "worker process died: killed by SIGKILL" in first[2].failure
    # Every other individual of generation 0 scored exactly as without the fault.
    assert [r.fitness for i, r in enumerate(first) if i != 2] == \
        [r.fitness for i, r in enumerate(clean) if i != 2]
