"""The run store: one SQLite database per run folder (RUN/run.db).

WAL journal mode with synchronous=FULL: a committed generation survives a crash or power
loss, and a generation is written in one transaction, so it is wholly recorded or absent.
Only one process may write a run: the writer holds an exclusive fcntl lock on RUN/lock for
as long as the store is open. Readers (`esp show`) open the database read-only.
A new database is built as run.db.new and renamed into place, so run.db is never
half-made; a folder holding only such leftovers of a killed creation counts as empty.
Crash tests choose kill moments with `kill_point` (see there).
The store knows nothing of evolution; it takes and returns plain rows.
"""

from __future__ import annotations

import fcntl
import json
import math
import os
import signal
import sqlite3
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from esp.errors import RunError
from esp.store.schema import SCHEMA_VERSION, TABLES

DB_NAME = "run.db"
LOCK_NAME = "lock"
NEW_DB_NAME = "run.db.new"
KILL_ENV = "ESP_KILL_AT"

_kill_counts: dict[str, int] = {}


def kill_point(name: str) -> None:
    """Crash-test hook: with ESP_KILL_AT="NAME:N" (several comma-separated) in the
    environment, the N-th time (from 1) this process reaches point NAME it kills itself
    with SIGKILL, as a power cut or the OOM killer would. Without the variable: nothing."""
    spec = os.environ.get(KILL_ENV)
    if not spec:
        return
    _kill_counts[name] = count = _kill_counts.get(name, 0) + 1
    for item in spec.split(","):
        point, _, nth = item.partition(":")
        if point == name and nth.strip() == str(count):
            os.kill(os.getpid(), signal.SIGKILL)


@dataclass(frozen=True, kw_only=True)
class IndividualRow:
    """One evaluated (or kept) individual of a generation."""

    index: int
    genome: dict
    fitness: float
    failure: str | None
    origin: str
    parents: tuple[int, ...] = ()
    evaluated: bool = True


@dataclass(frozen=True, kw_only=True)
class GenerationRow:
    """Statistics of one generation (fitness figures are over the whole population)."""

    generation: int
    task_params: dict
    best: float
    mean: float
    median: float
    diversity: float
    failures: int
    evaluations: int
    evals_per_second: float
    wall_time: float


def _dumps(value: Any) -> str:
    # sort_keys: the same document always gives the same text (byte-comparable runs).
    return json.dumps(value, sort_keys=True, allow_nan=False)


class RunStore:
    """An open run database. Use `create` for a new run, `open` for an existing one."""

    def __init__(self, folder: Path, conn: sqlite3.Connection, lock_fd: int | None):
        self.folder = folder
        self._conn = conn
        self._lock_fd = lock_fd

    # -- opening ---------------------------------------------------------------------
    @classmethod
    def create(cls, folder: str | Path, settings: dict, kind: str = "evolve") -> RunStore:
        """A new run in `folder` (created if missing; refused if it holds anything).
        kind: what made the run ("evolve"; the ESP runner uses its own), for `esp resume`."""
        folder = Path(folder)
        # A creation killed before run.db appeared leaves only these: start afresh.
        leftovers = {LOCK_NAME, *(NEW_DB_NAME + end for end in ("", "-journal", "-wal", "-shm"))}
        if folder.exists() and (not folder.is_dir()
                                or any(p.name not in leftovers for p in folder.iterdir())):
            raise RunError(f"{folder}: folder exists and is not empty; choose another --out")
        folder.mkdir(parents=True, exist_ok=True)
        lock_fd = _lock(folder)
        # Build the database under another name and rename it into place: run.db exists
        # only once it is complete, whenever the process is killed.
        new = folder / NEW_DB_NAME
        for name in leftovers - {LOCK_NAME}:
            (folder / name).unlink(missing_ok=True)
        conn = sqlite3.connect(new)
        with conn:
            for statement in TABLES.split(";"):
                if statement.strip():
                    conn.execute(statement)
            conn.executemany("INSERT INTO meta (key, value) VALUES (?, ?)", [
                ("schema_version", str(SCHEMA_VERSION)),
                ("kind", kind),
                ("settings", _dumps(settings)),
            ])
        conn.close()
        _fsync(new)
        os.replace(new, folder / DB_NAME)
        _fsync(folder)
        conn = _connect(folder / DB_NAME)
        return cls(folder, conn, lock_fd)

    @classmethod
    def open(cls, folder: str | Path, *, write: bool) -> RunStore:
        """An existing run; `write=True` takes the writer lock (refused if taken)."""
        folder = Path(folder)
        path = folder / DB_NAME
        if not path.is_file():
            raise RunError(f"{folder}: not a run folder (no {DB_NAME})")
        lock_fd = _lock(folder) if write else None
        try:
            if write:
                conn = _connect(path)
            else:
                conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
            version = conn.execute(
                "SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
        except sqlite3.DatabaseError as err:
            _unlock(lock_fd)
            raise RunError(f"{path}: not a readable run database ({err})") from None
        if version is None or int(version[0]) != SCHEMA_VERSION:
            _unlock(lock_fd)
            found = None if version is None else version[0]
            raise RunError(f"{path}: schema version {found}, this esp reads {SCHEMA_VERSION}")
        return cls(folder, conn, lock_fd)

    def close(self) -> None:
        self._conn.close()
        _unlock(self._lock_fd)
        self._lock_fd = None

    def __enter__(self) -> RunStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- run and stages ----------------------------------------------------------------
    def kind(self) -> str:
        """What made the run ("evolve", or the ESP runner's kind)."""
        return self._conn.execute("SELECT value FROM meta WHERE key = 'kind'").fetchone()[0]

    def settings(self) -> dict:
        """The resolved settings the run was created with (or amended to)."""
        row = self._conn.execute("SELECT value FROM meta WHERE key = 'settings'").fetchone()
        return json.loads(row[0])

    def replace_settings(self, settings: dict) -> None:
        """Store amended settings (esp.method.amend: the stages a run has not begun)."""
        with self._conn:
            self._conn.execute("UPDATE meta SET value = ? WHERE key = 'settings'",
                               (_dumps(settings),))

    def stage(self, name: str, settings: dict) -> int:
        """The id of stage `name`, adding it (after the existing ones) if new."""
        row = self._conn.execute("SELECT id FROM stages WHERE name = ?", (name,)).fetchone()
        if row is not None:
            return int(row[0])
        with self._conn:
            (count,) = self._conn.execute("SELECT COUNT(*) FROM stages").fetchone()
            cur = self._conn.execute(
                "INSERT INTO stages (name, position, settings) VALUES (?, ?, ?)",
                (name, count, _dumps(settings)))
        return int(cur.lastrowid)

    def stages(self) -> list[dict]:
        """Every stage: id, name, position, settings, finished (in run order)."""
        rows = self._conn.execute(
            "SELECT id, name, position, settings, finished FROM stages ORDER BY position")
        return [{"id": r[0], "name": r[1], "position": r[2], "settings": json.loads(r[3]),
                 "finished": bool(r[4])} for r in rows]

    def finish_stage(self, stage_id: int) -> None:
        with self._conn:
            self._conn.execute("UPDATE stages SET finished = 1 WHERE id = ?", (stage_id,))
            kill_point("db.finish_stage")

    # -- generations -------------------------------------------------------------------
    def write_generation(self, stage_id: int, stats: GenerationRow,
                         individuals: list[IndividualRow], champion: IndividualRow) -> None:
        """Record one generation, its individuals and the stage's champion atomically."""
        with self._conn:
            self._conn.execute(
                "INSERT INTO generations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (stage_id, stats.generation, _dumps(stats.task_params), stats.best,
                 stats.mean, stats.median, stats.diversity, stats.failures,
                 stats.evaluations, stats.evals_per_second, stats.wall_time))
            for ind in individuals:
                self._conn.execute(
                    "INSERT INTO individuals VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (stage_id, stats.generation, ind.index, _dumps(ind.genome),
                     _finite(ind.fitness), ind.failure, ind.origin,
                     _dumps(list(ind.parents)), int(ind.evaluated)))
            kill_point("db.write")
            self._conn.execute(
                "INSERT OR REPLACE INTO champions VALUES (?, 'best', ?, ?, ?, ?)",
                (stage_id, stats.generation, champion.index, _dumps(champion.genome),
                 _finite(champion.fitness)))

    def set_champion(self, stage_id: int, kind: str, generation: int, index: int,
                     genome: dict, fitness: float) -> None:
        """Record another champion of a stage (e.g. the ESP runner's encapsulated one)."""
        with self._conn:
            self._conn.execute("INSERT OR REPLACE INTO champions VALUES (?, ?, ?, ?, ?, ?)",
                               (stage_id, kind, generation, index, _dumps(genome),
                                _finite(fitness)))

    def last_generation(self, stage_id: int) -> int | None:
        """The last completely recorded generation of a stage, or None."""
        (last,) = self._conn.execute(
            "SELECT MAX(generation) FROM generations WHERE stage_id = ?", (stage_id,)
        ).fetchone()
        return None if last is None else int(last)

    def generations(self, stage_id: int) -> list[GenerationRow]:
        rows = self._conn.execute(
            "SELECT generation, task_params, best, mean, median, diversity, failures, "
            "evaluations, evals_per_second, wall_time FROM generations "
            "WHERE stage_id = ? ORDER BY generation", (stage_id,))
        return [GenerationRow(generation=r[0], task_params=json.loads(r[1]), best=r[2],
                              mean=r[3], median=r[4], diversity=r[5], failures=r[6],
                              evaluations=r[7], evals_per_second=r[8], wall_time=r[9])
                for r in rows]

    def individuals(self, stage_id: int, generation: int) -> list[IndividualRow]:
        rows = self._conn.execute(
            "SELECT idx, genome, fitness, failure, origin, parents, evaluated "
            "FROM individuals WHERE stage_id = ? AND generation = ? ORDER BY idx",
            (stage_id, generation))
        return [IndividualRow(index=r[0], genome=json.loads(r[1]), fitness=r[2],
                              failure=r[3], origin=r[4], parents=tuple(json.loads(r[5])),
                              evaluated=bool(r[6])) for r in rows]

    def champion(self, stage_id: int, kind: str = "best") -> tuple[int, IndividualRow] | None:
        """(generation, individual) of a stage's champion, or None before generation 0."""
        r = self._conn.execute(
            "SELECT generation, idx, genome, fitness FROM champions "
            "WHERE stage_id = ? AND kind = ?", (stage_id, kind)).fetchone()
        if r is None:
            return None
        return int(r[0]), IndividualRow(index=r[1], genome=json.loads(r[2]), fitness=r[3],
                                        failure=None, origin="champion")

    def count_rows(self, table: str) -> int:
        """Rows in one table (for checks and summaries)."""
        if table not in ("stages", "generations", "individuals", "champions"):
            raise ValueError(table)
        return int(self._conn.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0])


def _finite(x: float) -> float:
    return float(x) if math.isfinite(x) else 0.0


def _connect(path: Path) -> sqlite3.Connection:
    conn = sqlite3.connect(path, isolation_level="DEFERRED")
    conn.execute("PRAGMA journal_mode = WAL")
    conn.execute("PRAGMA synchronous = FULL")
    conn.execute("PRAGMA foreign_keys = ON")
    return conn


def _fsync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _lock(folder: Path) -> int:
    fd = os.open(folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.read(fd, 64).decode(errors="replace").strip()
        os.close(fd)
        who = f"process {holder}" if holder else "another process"
        raise RunError(f"{folder}: run is in use by {who}; "
                       "wait for it to finish or stop it first") from None
    os.ftruncate(fd, 0)
    os.write(fd, str(os.getpid()).encode())
    return fd


def _unlock(fd: int | None) -> None:
    if fd is not None:
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
