"""Never lose a run: `esp evolve` killed with SIGKILL at named points (inside the
database write, between evaluation and write, between generations, while closing the
stage) and at random moments, then `esp resume`d, ends with exactly the results of an
uninterrupted run; a kill never leaves a half-written generation nor worker processes
behind; a second writer is refused; Ctrl-C stops cleanly and says how to resume."""

from __future__ import annotations

import random
import signal
import subprocess
import time

import pytest
from crash import (
    check_consistent,
    children_of,
    continue_run,
    esp_args,
    kill_after,
    run,
    wait_gone,
)
from faults import stored_results

POPULATION = 4
GENERATIONS = 4
ARGS = ["--population", POPULATION, "--generations", GENERATIONS, "--seed", 2, "--elite", 1,
        "--param", "duration=0.5"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("reference") / "run"
    done = run("evolve", "--out", folder, "--workers", 1, *ARGS)
    assert done.returncode == 0, done.stderr
    return stored_results(folder), (folder / "champion.json").read_bytes()


def assert_same_as(reference, folder):
    assert stored_results(folder) == reference[0]
    assert (folder / "champion.json").read_bytes() == reference[1]


@pytest.mark.parametrize("kill_at", ["evaluated:1", "evaluated:3", "db.write:1", "db.write:3",
                                     "recorded:2", "db.finish_stage:1"])
def test_kill_at_a_named_point_then_resume_gives_the_uninterrupted_result(
        tmp_path, reference, kill_at):
    folder = tmp_path / "run"
    killed = run("evolve", "--out", folder, "--workers", 1, *ARGS, kill_at=kill_at)
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    recorded = check_consistent(folder, POPULATION)
    point, nth = kill_at.split(":")
    # A kill inside a transaction loses exactly that transaction, nothing before it.
    expected = {"evaluated": int(nth) - 1, "db.write": int(nth) - 1, "recorded": int(nth),
                "db.finish_stage": GENERATIONS}[point]
    assert recorded == expected
    resumed = run("resume", folder)
    assert resumed.returncode == 0, resumed.stderr
    assert_same_as(reference, folder)


@pytest.fixture(scope="module")
def two_worker_seconds(tmp_path_factory) -> float:
    """Wall time of the uninterrupted run on two workers, measured on this machine now,
    so random kill moments fall inside a run however fast or loaded the machine is."""
    folder = tmp_path_factory.mktemp("timed") / "run"
    start = time.monotonic()
    done = run("evolve", "--out", folder, "--workers", 2, *ARGS)
    assert done.returncode == 0, done.stderr
    return time.monotonic() - start


def random_kills(tmp_path, reference, run_seconds: float, trials: int, seed: int) -> int:
    """Each trial: a run on two worker processes killed at a random moment, its resume
    killed at another, then resumed to the end. Returns the kills that hit a live run."""
    rng = random.Random(seed)
    hits = 0
    for trial in range(trials):
        folder = tmp_path / f"run{trial}"
        evolve_args = ["--workers", 2, *ARGS]
        command = ["evolve", "--out", folder, *evolve_args]
        for attempt in range(2):
            # The first kill lands well within the run's measured length (measured on a
            # shared machine, so a later run may go faster); the resume's kill may miss
            # a resume with little left to do, which is counted, not failed.
            latest = 0.6 if attempt == 0 else 0.8
            status, workers = kill_after(command, rng.uniform(0.05, latest) * run_seconds)
            if status is not None:
                assert status == 0
                break
            hits += 1
            # Workers die with their driver (PR_SET_PDEATHSIG), none keeps running.
            assert wait_gone(workers) == set()
            check_consistent(folder, POPULATION)
            command = continue_run(folder, evolve_args)
        finished = subprocess.run(esp_args(*continue_run(folder, evolve_args)),
                                  capture_output=True, text=True,
                                  timeout=300)
        assert finished.returncode == 0, finished.stderr
        assert_same_as(reference, folder)
    return hits


def test_kills_at_random_moments_then_resume_give_the_uninterrupted_result(
        tmp_path, reference, two_worker_seconds):
    assert random_kills(tmp_path, reference, two_worker_seconds, trials=4, seed=1) >= 4


@pytest.mark.slow
def test_many_kills_at_random_moments_lose_nothing(tmp_path, reference, two_worker_seconds):
    assert random_kills(tmp_path, reference, two_worker_seconds, trials=30, seed=7) >= 30


def test_second_writer_is_refused_and_ctrl_c_says_how_to_resume(tmp_path):
    folder = tmp_path / "run"
    proc = subprocess.Popen(esp_args("evolve", "--out", folder, "--workers", 2,
                                     "--population", 4, "--generations", 500,
                                     "--param", "duration=0.5"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            # a suite started in the background (`cmd &`) ignores SIGINT,
                            # and a child would inherit that: it must hear Ctrl-C
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 60
        while check_consistent(folder, 4) < 1 and time.monotonic() < deadline:
            time.sleep(0.1)
        assert check_consistent(folder, 4) >= 1
        before = stored_results(folder)
        for args in (["resume", folder], ["evolve", "--out", folder, "--workers", 1]):
            second = run(*args)
            assert second.returncode == 2
            assert len(second.stderr.strip().splitlines()) == 1
        assert f"in use by process {proc.pid}" in run("resume", folder).stderr
        workers = children_of(proc.pid)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130
    assert f"esp resume {folder}" in err
    assert wait_gone(workers) == set()
    # The refused commands changed nothing: what was recorded then is still there.
    assert stored_results(folder)[0][:len(before[0])] == before[0]
