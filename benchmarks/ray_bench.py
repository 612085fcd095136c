"""Evaluations per second on the process pool (1 and 2 workers) and on a local two-node
Ray cluster (one CPU per node, as in tests/cluster), plus the Ray per-task overhead.

Per-task overhead: the wall time of a map of N empty tasks, divided by N (each a task
round trip through the cluster: scheduling, argument and result transfer). Needs the
ray extra. Prints JSON; the figures are quoted in docs/scaling.md.
"""

from __future__ import annotations

import json
import os
import time

from esp.bench_evals import _batch, _evaluate_one, run_eval_bench


def _nothing(x):
    return x


def main(count: int = 64) -> dict:
    import ray
    from ray.cluster_utils import Cluster

    from esp.evolve.ray_executor import RayExecutor

    figures = {"process_pool": run_eval_bench(count)}
    cluster = Cluster(initialize_head=True,
                      head_node_args={"num_cpus": 1, "include_dashboard": False})
    cluster.add_node(num_cpus=1)
    cluster.wait_for_nodes()
    ray.init(address=cluster.address, log_to_driver=False)
    try:
        genomes = _batch(count, 0)
        with RayExecutor() as executor:
            executor.map(_evaluate_one, genomes[:4])
            start = time.perf_counter()
            executor.map(_evaluate_one, genomes)
            figures["ray_2_nodes_evals_per_s"] = count / (time.perf_counter() - start)
            # One item per task: what each task costs beyond its work.
            tasks = 200
            single = ray.remote(num_cpus=1)(_nothing)
            ray.get([single.remote(i) for i in range(8)])
            start = time.perf_counter()
            ray.get([single.remote(i) for i in range(tasks)])
            figures["ray_task_overhead_ms"] = 1000 * (time.perf_counter() - start) / tasks
    finally:
        ray.shutdown()
        cluster.shutdown()
    figures["cpu_count"] = os.cpu_count()
    return figures


if __name__ == "__main__":
    print(json.dumps(main(), indent=2, sort_keys=True))
