"""The Ray executor on a real two-node Ray cluster on this machine (one CPU per node):
bit-identical results with the serial, process-pool and Ray executors; a Ray worker
killed mid-generation loses no evaluation; a genome that kills its worker every time is a
recorded failure; the CLI's --executor ray --address, also to resume a run begun
elsewhere."""

from __future__ import annotations

import json
import subprocess
import sys
from functools import partial
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")
from ray.cluster_utils import Cluster  # noqa: E402

from esp.evolve.executors import ProcessExecutor, SerialExecutor  # noqa: E402
from esp.evolve.loop import evolve  # noqa: E402
from esp.evolve.ray_executor import RayExecutor  # noqa: E402
from esp.evolve.settings import EvolutionSettings  # noqa: E402
from esp.store.db import RunStore  # noqa: E402

sys.path.insert(0, str(Path(__file__).parents[1] / "reliability"))
import faults  # noqa: E402
from faults import stored_results  # noqa: E402

pytestmark = pytest.mark.ray

SETTINGS = EvolutionSettings(population=6, generations=2, elite=1, seed=11,
                             task_params={"duration": 0.3})


@pytest.fixture(scope="module")
def cluster():
    cluster = Cluster(initialize_head=True,
                      head_node_args={"num_cpus": 1, "include_dashboard": False})
    cluster.add_node(num_cpus=1)
    cluster.wait_for_nodes()
    ray.init(address=cluster.address, log_to_driver=False)
    # The fault functions live in a test module that Ray workers cannot import.
    ray.cloudpickle.register_pickle_by_value(faults)
    yield cluster
    ray.shutdown()
    cluster.shutdown()


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("serial") / "run"
    run_into(folder, SerialExecutor())
    return folder


def run_into(folder, executor, **kw):
    with RunStore.create(folder, {}) as store:
        return evolve(SETTINGS, executor=executor, store=store, **kw)


def test_the_cluster_has_two_nodes(cluster):
    assert len([n for n in ray.nodes() if n["Alive"]]) == 2
    assert RayExecutor().workers == 2


def test_serial_process_pool_and_ray_store_identical_results(cluster, serial_run, tmp_path):
    with ProcessExecutor(2) as pool:
        run_into(tmp_path / "pool", pool)
    with RayExecutor() as executor:
        run_into(tmp_path / "ray", executor)
    serial = stored_results(serial_run)
    assert len({row[4] for row in serial[0]}) > 2  # real, varied evaluations
    assert stored_results(tmp_path / "pool") == serial
    assert stored_results(tmp_path / "ray") == serial


def test_a_ray_worker_killed_mid_generation_loses_no_evaluation(cluster, serial_run,
                                                                 tmp_path):
    marker = tmp_path / "kill-once"

    def arm(stats):
        # Generation 0 is recorded: the next evaluation, in generation 1, kills its worker.
        if stats.generation == 0:
            marker.touch()

    with RayExecutor() as executor:
        run_into(tmp_path / "ray", executor, on_generation=arm,
                 evaluate_fn=partial(faults.sigkill_once, str(marker)))
    assert not marker.exists()  # a worker really was killed
    assert stored_results(tmp_path / "ray") == stored_results(serial_run)


def test_a_genome_that_always_kills_its_ray_worker_is_a_recorded_failure(
        cluster, serial_run, tmp_path):
    with RunStore.open(serial_run, write=False) as store:
        clean = store.individuals(store.stages()[0]["id"], 0)
    victim = json.dumps(clean[4].genome, sort_keys=True)
    with RayExecutor() as executor:
        result = run_into(tmp_path / "ray", executor,
                          evaluate_fn=partial(faults.dies_on, victim, "sigkill"))
    assert result.finished
    with RunStore.open(tmp_path / "ray", write=False) as store:
        first = store.individuals(store.stages()[0]["id"], 0)
    assert first[4].fitness == 0.0 and "Ray worker lost" in first[4].failure
    assert [r.fitness for r in first[:4]] == [r.fitness for r in clean[:4]]


def esp(*args):
    return subprocess.run([sys.executable, "-m", "esp.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=300)


def test_cli_evolves_and_resumes_on_the_cluster_with_the_serial_result(cluster, tmp_path):
    tiny = ["--population", 4, "--generations", 3, "--seed", 4, "--param", "duration=0.3"]
    assert esp("evolve", "--out", tmp_path / "serial", "--executor", "serial",
               *tiny).returncode == 0
    on_ray = esp("evolve", "--out", tmp_path / "ray", "--executor", "ray", "--address",
                 cluster.address, *tiny)
    assert on_ray.returncode == 0, on_ray.stderr
    assert stored_results(tmp_path / "ray") == stored_results(tmp_path / "serial")
    # Begun with worker processes, killed after one generation, resumed on Ray.
    cut = subprocess.run([sys.executable, "-m", "esp.cli", "evolve", "--out",
                          tmp_path / "mixed", "--workers", "2", *map(str, tiny)],
                         env={**__import__("os").environ, "ESP_KILL_AT": "recorded:1"},
                         capture_output=True, text=True, timeout=300)
    assert cut.returncode == -9
    resumed = esp("resume", tmp_path / "mixed", "--executor", "ray", "--address",
                  cluster.address)
    assert resumed.returncode == 0, resumed.stderr
    assert stored_results(tmp_path / "mixed") == stored_results(tmp_path / "serial")
