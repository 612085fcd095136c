"""Executors: how a generation's evaluations are spread over workers (paper section 2.1).

An executor maps a plain, picklable function over a list and returns results in input
order. Evaluation results depend only on their inputs, so every executor gives the same
run. The cluster backend (esp.evolve.ray_executor) is one more class with the same two
methods.

A worker that dies (segfault, out-of-memory kill) never ends a run: the unfinished items
are run again once; if a worker dies again, each item still unfinished is run alone, and
an item whose worker dies alone comes back as `Lost(reason)`, which the loop records as a
failed evaluation.
"""

from __future__ import annotations

import ctypes
import math
import multiprocessing
import os
import select
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Protocol


@dataclass(frozen=True)
class Lost:
    """Stands in for the result of an item whose worker process died on it, even when it
    ran alone: `reason` says how the worker ended."""

    reason: str


def apply_chunk(fn: Callable[[Any], Any], chunk: list[Any]) -> list[Any]:
    """`fn` over one batch, in the worker (one task per batch keeps per-task cost small)."""
    return [fn(item) for item in chunk]


def chunk_size(count: int, workers: int) -> int:
    """About four batches per worker: small per-task overhead, still good load balance."""
    return max(1, math.ceil(count / (4 * workers)))


class Executor(Protocol):
    """Maps `fn` over `items`, results in input order; an item whose worker died even
    when run alone gives a `Lost` in its place."""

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


def _init_worker(driver: int) -> None:
    # Ctrl-C goes to the whole process group; only the driver should react to it.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # A driver killed outright (SIGKILL, OOM) must not leave workers burning the cores.
    # A forkserver worker's parent is the fork server, which lives as long as any worker
    # does (each holds its pipe), so watch the driver itself, not the parent.
    threading.Thread(target=_exit_with, args=(driver,), daemon=True).start()
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
        except (OSError, AttributeError):
            pass


def _exit_with(driver: int) -> None:
    """Ends this worker as soon as process `driver` has ended."""
    try:
        fd = os.pidfd_open(driver)
    except (AttributeError, OSError):
        fd = None
    if fd is not None:
        select.select([fd], [], [])
    else:
        while True:
            time.sleep(1.0)
            try:
                os.kill(driver, 0)
            except ProcessLookupError:
                break
            except PermissionError:
                continue
    os._exit(1)


def default_workers() -> int:
    """All cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


class ProcessExecutor:
    """A pool of local worker processes (forkserver: no inherited MuJoCo or lock state).

    Items go out in batches of about len(items) / (4 * workers) so per-task overhead stays
    small while the load still balances over slow and fast evaluations. A worker death
    breaks a ProcessPoolExecutor for good, so the pool is then replaced (see the module
    docstring for the retry rule).
    """

    def __init__(self, workers: int | None = None, *, start_method: str = "forkserver"):
        self.workers = workers or default_workers()
        self._context = multiprocessing.get_context(start_method)
        self.restarts = 0
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(max_workers=self.workers, mp_context=self._context,
                                   initializer=_init_worker, initargs=(os.getpid(),))

    def _restart(self) -> None:
        self.close()
        self._pool = self._new_pool()
        self.restarts += 1

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]:
        items = list(items)
        results: list[Any] = [_PENDING] * len(items)
        todo = list(range(len(items)))
        # The first round and its one retry run in batches.
        for _ in range(2):
            todo, _reason = self._round(fn, items, todo, results,
                                        chunk_size(len(todo), self.workers))
            if not todo:
                return results
            self._restart()
        # Two deaths: run each unfinished item alone, so a death is its own item's.
        for i in todo:
            left, reason = self._round(fn, items, [i], results, 1)
            if left:
                results[i] = Lost(f"worker process died: {reason}")
                self._restart()
        return results

    def _round(self, fn: Callable[[Any], Any], items: list[Any], todo: list[int],
               results: list[Any], chunk: int) -> tuple[list[int], str]:
        """Run `todo` into `results`; the indices left unfinished by a worker death."""
        groups = [todo[k:k + chunk] for k in range(0, len(todo), chunk)]
        futures = [(self._pool.submit(apply_chunk, fn, [items[i] for i in group]), group)
                   for group in groups]
        broken = False
        for future, group in futures:
            try:
                out = future.result()
            except BrokenProcessPool:
                broken = True
                continue
            for i, result in zip(group, out, strict=True):
                results[i] = result
        if not broken:
            return [], ""
        return [i for i in todo if results[i] is _PENDING], self._death_reason()

    def _death_reason(self) -> str:
        # The pool terminates the survivors with SIGTERM after a death; report the other.
        codes = [p.exitcode for p in (getattr(self._pool, "_processes", None) or {}).values()]
        codes = [c for c in codes if c not in (None, 0)]
        culprit = next((c for c in codes if c != -signal.SIGTERM), codes[0] if codes else None)
        if culprit is None:
            return "ended abruptly"
        if culprit < 0:
            name = signal.Signals(-culprit).name
            hint = " (out of memory?)" if culprit == -signal.SIGKILL else ""
            return f"killed by {name}{hint}"
        return f"exited with status {culprit}"

    def close(self) -> None:
        """Stop the workers now, also in the middle of a map (Ctrl-C): a waiting shutdown
        can hang once an interrupt has broken into the pool's bookkeeping, and an
        unfinished generation is never recorded anyway."""
        processes = list((getattr(self._pool, "_processes", None) or {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(timeout=5)

    def __enter__(self) -> ProcessExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_PENDING = object()


def make_executor(workers: int | None, kind: str = "process",
                  address: str | None = None) -> Executor:
    """The executor `kind` names (esp.evolve.settings.EXECUTORS). 'process' is serial for
    one worker (no process start-up cost); 'ray' joins `address` (or starts Ray here)."""
    if kind == "ray":
        from esp.evolve.ray_executor import RayExecutor

        return RayExecutor(address)
    n = workers or default_workers()
    return SerialExecutor() if kind == "serial" or n == 1 else ProcessExecutor(n)
