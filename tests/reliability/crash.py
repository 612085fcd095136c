"""Crash harness: run `esp` in a real process, SIGKILL it at a chosen or random moment,
and check what a kill may leave behind.

Kill moments are chosen two ways. `ESP_KILL_AT="POINT:N"` makes the process kill itself
the N-th time it reaches a named point (esp.store.db.kill_point): "evaluated" (a
generation evaluated, not yet written), "db.write" (inside the generation's
transaction), "recorded" (between generations), "db.finish_stage" (inside the stage's
closing transaction). Points added elsewhere (e.g. between the ESP runner's stages, during
encapsulation) are used by name, with no change here. `kill_after` kills at a random
wall-clock moment instead, whatever the process is doing.
"""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path


def esp_args(*args) -> list[str]:
    return [sys.executable, "-m", "esp.cli", *map(str, args)]


def run(*args, kill_at: str | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
    """`esp ARGS` to the end; with `kill_at` it is expected to die at that point."""
    env = dict(os.environ)
    env.pop("ESP_KILL_AT", None)
    if kill_at:
        env["ESP_KILL_AT"] = kill_at
    return subprocess.run(esp_args(*args), capture_output=True, text=True, env=env,
                          timeout=timeout)


def children_of(pid: int) -> set[int]:
    """Every live descendant of `pid` (from /proc)."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            fields = stat.rsplit(")", 1)[1].split()
            if fields[0] != "Z":
                parents[int(entry.name)] = int(fields[1])
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier}
        found |= frontier
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def kill_after(args: list, delay: float) -> tuple[int | None, set[int]]:
    """Start `esp ARGS`, SIGKILL it after `delay` seconds unless it ended first. Returns
    its exit status (None if it was killed) and the processes it had started."""
    env = {k: v for k, v in os.environ.items() if k != "ESP_KILL_AT"}
    proc = subprocess.Popen(esp_args(*args), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, env=env)
    try:
        proc.wait(timeout=delay)
        return proc.returncode, set()
    except subprocess.TimeoutExpired:
        pass
    workers = children_of(proc.pid)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    return None, workers


def wait_gone(pids: set[int], limit: float = 20.0) -> set[int]:
    """The processes among `pids` still alive after up to `limit` seconds."""
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        left = {p for p in pids if alive(p)}
        if not left:
            return left
        time.sleep(0.05)
    return {p for p in pids if alive(p)}


def check_consistent(folder: Path, population: int) -> int:
    """What a kill may leave: whole generations only, each with all its individuals, the
    champion row of the latest one. Returns the number of recorded generations."""
    db = folder / "run.db"
    if not db.exists():
        return 0
    conn = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        gens = conn.execute("SELECT stage_id, generation FROM generations").fetchall()
        for stage, gen in gens:
            (count,) = conn.execute("SELECT COUNT(*) FROM individuals WHERE stage_id = ? "
                                    "AND generation = ?", (stage, gen)).fetchone()
            assert count == population, f"generation {gen}: {count} of {population} rows"
        orphans = conn.execute("SELECT COUNT(*) FROM individuals i WHERE NOT EXISTS ("
                               "SELECT 1 FROM generations g WHERE g.stage_id = i.stage_id "
                               "AND g.generation = i.generation)").fetchone()[0]
        assert orphans == 0, "individuals of an unrecorded generation"
        for stage, last in conn.execute("SELECT stage_id, MAX(generation) FROM generations "
                                        "GROUP BY stage_id").fetchall():
            champ = conn.execute("SELECT generation FROM champions WHERE stage_id = ? AND "
                                 "kind = 'best'", (stage,)).fetchone()
            assert champ == (last,), f"stage {stage}: champion of {champ}, last {last}"
    finally:
        conn.close()
    return len(gens)


def continue_run(folder: Path, evolve_args: list) -> list:
    """The command a user runs after a crash: resume, or start again if the run was
    killed before its database existed."""
    if (folder / "run.db").exists():
        return ["resume", folder]
    return ["evolve", "--out", folder, *evolve_args]
