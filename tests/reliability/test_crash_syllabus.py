"""Never lose a syllabus run: `esp evolve --syllabus` killed with SIGKILL between stages,
after a stage's creature is picked and during encapsulation, then `esp resume`d, ends with
exactly the final creature of an uninterrupted run."""

from __future__ import annotations

import signal

import pytest
from crash import run

ARGS = ["--syllabus", "turns", "--population", 4, "--generations", 2, "--workers", 1,
        "--seed", 3, "--param", "duration=0.6", "--param", "settle=0.3"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("reference") / "run"
    done = run("evolve", "--out", folder, *ARGS)
    assert done.returncode == 0, done.stderr
    return (folder / "final.json").read_bytes()


@pytest.mark.parametrize("kill_at", ["method.picked:1", "method.encapsulated:2",
                                     "method.between_stages:1", "method.between_stages:2"])
def test_kill_during_the_method_then_resume_gives_the_uninterrupted_creature(
        tmp_path, reference, kill_at):
    folder = tmp_path / "run"
    killed = run("evolve", "--out", folder, *ARGS, kill_at=kill_at)
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    assert not (folder / "final.json").exists()
    resumed = run("resume", folder)
    assert resumed.returncode == 0, resumed.stderr
    assert (folder / "final.json").read_bytes() == reference
