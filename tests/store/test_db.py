"""The run store: atomic generations, one writer, refusals that change nothing."""

import fcntl
import sqlite3

import pytest

from esp.errors import RunError
from esp.store.db import GenerationRow, IndividualRow, RunStore


def stats(generation):
    return GenerationRow(generation=generation, task_params={"duration": 1.0}, best=1.0,
                         mean=0.5, median=0.5, diversity=2.0, failures=0, evaluations=2,
                         evals_per_second=10.0, wall_time=0.2)


def ind(index, fitness=0.5):
    return IndividualRow(index=index, genome={"schema": 1, "segments": [index]},
                         fitness=fitness, failure=None, origin="random")


def test_generation_round_trips(tmp_path):
    with RunStore.create(tmp_path / "run", {"population": 2}) as store:
        sid = store.stage("evolve", {"population": 2})
        rows = [ind(0, 0.25), IndividualRow(index=1, genome={"a": [1.5]}, fitness=0.75,
                                            failure="diverged", origin="graft",
                                            parents=(0, 1))]
        store.write_generation(sid, stats(0), rows, rows[1])
        assert store.individuals(sid, 0) == rows
        assert store.generations(sid) == [stats(0)]
        assert store.champion(sid)[1].fitness == 0.75
        assert store.last_generation(sid) == 0
        assert store.settings() == {"population": 2}


def test_interrupted_generation_leaves_no_rows(tmp_path):
    with RunStore.create(tmp_path / "run", {}) as store:
        sid = store.stage("evolve", {})
        store.write_generation(sid, stats(0), [ind(0)], ind(0))
        # The second individual repeats index 0: the insert fails mid-transaction.
        with pytest.raises(sqlite3.IntegrityError):
            store.write_generation(sid, stats(1), [ind(0), ind(0)], ind(0))
        assert store.last_generation(sid) == 0
        assert store.individuals(sid, 1) == []
        assert store.count_rows("individuals") == 1
        assert store.champion(sid)[0] == 0


def test_second_writer_is_refused(tmp_path):
    with RunStore.create(tmp_path / "run", {}):
        with pytest.raises(RunError, match="in use"):
            RunStore.open(tmp_path / "run", write=True)
        # Readers are never refused.
        RunStore.open(tmp_path / "run", write=False).close()
    RunStore.open(tmp_path / "run", write=True).close()


def test_existing_non_empty_folder_is_refused_and_untouched(tmp_path):
    folder = tmp_path / "taken"
    folder.mkdir()
    (folder / "notes.txt").write_text("keep")
    with pytest.raises(RunError, match="not empty"):
        RunStore.create(folder, {})
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]


def test_database_uses_wal_and_foreign_keys(tmp_path):
    with RunStore.create(tmp_path / "run", {}) as store:
        assert store._conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert store._conn.execute("PRAGMA foreign_keys").fetchone()[0] == 1
        sid = store.stage("evolve", {})
        # An individual of a generation that was never written breaks a foreign key.
        with pytest.raises(sqlite3.IntegrityError):
            with store._conn:
                store._conn.execute(
                    "INSERT INTO individuals VALUES (?, 5, 0, '{}', 0, NULL, 'random', "
                    "'[]', 1)", (sid,))


def test_folder_without_database_is_not_a_run(tmp_path):
    with pytest.raises(RunError, match="not a run folder"):
        RunStore.open(tmp_path, write=False)


def test_other_schema_version_is_refused(tmp_path):
    RunStore.create(tmp_path / "run", {}).close()
    conn = sqlite3.connect(tmp_path / "run" / "run.db")
    with conn:
        conn.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
    conn.close()
    with pytest.raises(RunError, match="schema version 99"):
        RunStore.open(tmp_path / "run", write=True)
    # The refused writer released its lock.
    with open(tmp_path / "run" / "lock", "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)


def test_stages_keep_their_order(tmp_path):
    with RunStore.create(tmp_path / "run", {}) as store:
        a = store.stage("forward", {"generations": 3})
        b = store.stage("left turn", {"generations": 4})
        assert store.stage("forward", {}) == a
        store.finish_stage(a)
        names = [(s["name"], s["finished"]) for s in store.stages()]
        assert names == [("forward", True), ("left turn", False)]
        assert b != a
