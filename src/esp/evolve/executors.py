"""Executors: how a generation's evaluations are spread over workers (paper section 2.1).

An executor maps a plain, picklable function over a list and returns results in input
order. Evaluation results depend only on their inputs, so every executor gives the same
run. A cluster backend (Ray) is one more class with the same two methods.
"""

from __future__ import annotations

import ctypes
import math
import multiprocessing
import os
import signal
import sys
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Protocol


class Executor(Protocol):
    """Maps `fn` over `items`, results in input order."""

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]: ...

    def close(self) -> None: ...


class SerialExecutor:
    """Everything in this process, one item after another (tests, debugging)."""

    workers = 1

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        return [fn(item) for item in items]

    def close(self) -> None:
        pass

    def __enter__(self) -> SerialExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_PR_SET_PDEATHSIG = 1


def _init_worker() -> None:
    # Ctrl-C goes to the whole process group; only the driver should react to it.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # A driver killed outright (SIGKILL, OOM) must not leave workers burning the cores:
    # on Linux ask the kernel to end this worker when its parent goes.
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
        except (OSError, AttributeError):
            pass


def default_workers() -> int:
    """All cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


class ProcessExecutor:
    """A pool of local worker processes (forkserver: no inherited MuJoCo or lock state).

    Items go out in chunks of about len(items) / (4 * workers) so per-task overhead stays
    small while the load still balances over slow and fast evaluations.
    """

    def __init__(self, workers: int | None = None, *, start_method: str = "forkserver"):
        self.workers = workers or default_workers()
        context = multiprocessing.get_context(start_method)
        self._pool = ProcessPoolExecutor(
            max_workers=self.workers, mp_context=context, initializer=_init_worker)

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        items = list(items)
        if not items:
            return []
        chunk = max(1, math.ceil(len(items) / (4 * self.workers)))
        return list(self._pool.map(fn, items, chunksize=chunk))

    def close(self) -> None:
        """Stop the workers now, also in the middle of a map (Ctrl-C): a waiting shutdown
        can hang once an interrupt has broken into the pool's bookkeeping, and an
        unfinished generation is never recorded anyway."""
        processes = list(getattr(self._pool, "_processes", {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(timeout=5)

    def __enter__(self) -> ProcessExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def make_executor(workers: int | None) -> Executor:
    """Serial for one worker (no process start-up cost), else a process pool."""
    n = workers or default_workers()
    return SerialExecutor() if n == 1 else ProcessExecutor(n)
