"""Evaluations on a Ray cluster (paper section 2.1: a generation's evaluations are
independent, so they spread over any number of machines).

Install with `pip install esp-creatures[ray]`. Every node needs the same esp installed;
the driver alone writes the run database (SQLite's WAL needs one host), workers only
return results. A generation goes out as a few tasks per CPU, each a batch of genome
documents: per-task overhead stays small and each genome travels once, with all its
scenarios run where it lands. The evaluation function (holding the request) is put in
the object store once per generation.

A worker or node that dies costs its task one automatic retry (Ray's `max_retries`);
a batch lost twice is split and each item run alone once more, and an item whose worker
dies even then comes back as `Lost(reason)`, a recorded failure, like the process pool.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from typing import Any

from esp.errors import RunError
from esp.evolve.executors import Lost, apply_chunk, chunk_size

RETRIES = 1


def _ray():
    try:
        import ray
    except ImportError:
        raise RunError("executor 'ray' needs Ray: pip install 'esp-creatures[ray]'") from None
    return ray


class RayExecutor:
    """Maps over a Ray cluster: joins `address` (HOST:PORT of a running head node), else
    RAY_ADDRESS, else starts a Ray instance on this machine. If Ray is already
    initialised in this process (tests, notebooks), that connection is used and left open.
    """

    def __init__(self, address: str | None = None):
        ray = self._raym = _ray()
        self._owns = False
        if not ray.is_initialized():
            try:
                ray.init(address=address or os.environ.get("RAY_ADDRESS"),
                         include_dashboard=False, log_to_driver=False,
                         logging_level="WARNING")
            except (ConnectionError, ValueError, RuntimeError) as err:
                raise RunError(f"cannot join Ray cluster {address or '(local)'}: "
                               f"{err}") from None
            self._owns = True
        self._task = ray.remote(max_retries=RETRIES, retry_exceptions=False,
                                num_cpus=1)(apply_chunk)
        self._alone = ray.remote(max_retries=0, retry_exceptions=False, num_cpus=1)(apply_chunk)
        self._pending: list = []

    @property
    def workers(self) -> int:
        """CPUs in the cluster now (nodes may come and go)."""
        return max(1, int(self._raym.cluster_resources().get("CPU", 1)))

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        ray = self._raym
        items = list(items)
        if not items:
            return []
        fn_ref = ray.put(fn)
        chunk = chunk_size(len(items), self.workers)
        groups = [list(range(k, min(k + chunk, len(items)))) for k in range(0, len(items), chunk)]
        refs = [self._task.remote(fn_ref, [items[i] for i in g]) for g in groups]
        self._pending = refs
        results: list[Any] = [None] * len(items)
        lost: list[int] = []
        for ref, group in zip(refs, groups, strict=True):
            out = self._get(ref)
            if isinstance(out, Lost):
                lost.extend(group)
                continue
            for i, result in zip(group, out, strict=True):
                results[i] = result
        # A batch lost twice: each of its items alone, so a death is its own item's.
        alone = [self._alone.remote(fn_ref, [items[i]]) for i in lost]
        self._pending = alone
        for i, ref in zip(lost, alone, strict=True):
            out = self._get(ref)
            results[i] = out if isinstance(out, Lost) else out[0]
        self._pending = []
        return results

    def _get(self, ref) -> list[Any] | Lost:
        exceptions = self._raym.exceptions
        try:
            return self._raym.get(ref)
        except exceptions.RayTaskError as err:
            # The function itself raised: a bug, not a lost worker; raise it here.
            raise err.as_instanceof_cause() from None
        except exceptions.RayError as err:
            reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
            return Lost(f"Ray worker lost ({type(err).__name__}): {reason}"[:500])

    def close(self) -> None:
        """Cancel unfinished tasks (Ctrl-C) and leave Ray if this executor joined it."""
        for ref in self._pending:
            try:
                self._raym.cancel(ref, force=True)
            except Exception:  # noqa: BLE001 - a task already finished or gone is fine
                pass
        self._pending = []
        if self._owns and self._raym.is_initialized():
            self._raym.shutdown()
            self._owns = False

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
