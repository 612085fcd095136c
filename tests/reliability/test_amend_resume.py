"""`esp resume RUN --syllabus FILE`: a syllabus run interrupted after its first stage goes
on with another syllabus for the stages it has not begun; a syllabus that would change a
begun stage is refused, naming the file and the skill, and the run is left as it was."""

from __future__ import annotations

import json
import signal
import sqlite3
from importlib import resources

import pytest
from crash import run

ARGS = ["--syllabus", "turns", "--population", 4, "--generations", 2, "--workers", 1,
        "--seed", 3, "--param", "duration=0.6", "--param", "settle=0.3"]
TURNS = resources.files("esp.syllabi").joinpath("turns.toml").read_text("utf-8")


def stored_settings(folder) -> dict:
    with sqlite3.connect(folder / "run.db") as conn:
        (value,) = conn.execute("SELECT value FROM meta WHERE key = 'settings'").fetchone()
    return json.loads(value)


def stage_settings(folder, name: str) -> dict:
    with sqlite3.connect(folder / "run.db") as conn:
        (value,) = conn.execute("SELECT settings FROM stages WHERE name = ?",
                                (name,)).fetchone()
    return json.loads(value)


@pytest.fixture
def after_first_stage(tmp_path):
    folder = tmp_path / "run"
    killed = run("evolve", "--out", folder, *ARGS, kill_at="method.between_stages:1")
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    return folder


def with_right_turn_elite(text: str, elite: int) -> str:
    old = 'evolution = { generations = 40, target_fitness = 0.4 }\n'
    assert text.endswith(old)
    return text[:-len(old)] + f'evolution = {{ generations = 40, target_fitness = 0.4, ' \
                              f'elite = {elite} }}\n'


def test_the_stages_not_begun_follow_the_new_syllabus(after_first_stage, tmp_path):
    amended = tmp_path / "turns-amended.toml"
    amended.write_text(with_right_turn_elite(TURNS, 1))
    done = run("resume", after_first_stage, "--syllabus", amended)
    assert done.returncode == 0, done.stderr
    assert (after_first_stage / "final.json").exists()
    assert stage_settings(after_first_stage, "RIGHT TURN")["elite"] == 1
    assert stage_settings(after_first_stage, "LEFT TURN")["elite"] == 3
    (record,) = stored_settings(after_first_stage)["amendments"]
    assert record["source"] == str(amended) and record["after"] == ["FORWARD LOCOMOTION"]
    assert record["content"] != record["was_content"]


@pytest.mark.parametrize("new, field", [
    ("evolution = { target_fitness = 0.5 }", "evolution"),
    # a key the run's own plan does not have at all
    ("evolution = { target_fitness = 0.4 }\ntarget_success = 0.8", "target_success")])
def test_a_syllabus_that_changes_a_begun_stage_is_refused_and_nothing_changes(
        after_first_stage, tmp_path, new, field):
    before = stored_settings(after_first_stage)
    changed = tmp_path / "turns-changed.toml"
    changed.write_text(TURNS.replace("evolution = { target_fitness = 0.4 }", new, 1))
    refused = run("resume", after_first_stage, "--syllabus", changed)
    assert refused.returncode == 2
    assert str(changed) in refused.stderr and "FORWARD LOCOMOTION" in refused.stderr
    assert field in refused.stderr and "the run has begun this stage" in refused.stderr
    assert stored_settings(after_first_stage) == before
    assert not (after_first_stage / "final.json").exists()


def test_a_finished_run_goes_on_with_skills_added_after_its_last(tmp_path):
    folder = tmp_path / "run"
    assert run("evolve", "--out", folder, *ARGS).returncode == 0
    longer = tmp_path / "turns-and-light.toml"
    longer.write_text(TURNS + '[[skill]]\nname = "TURN TO LIGHT"\ntask = "turn_to_light"\n'
                      'uses = ["LEFT TURN", "RIGHT TURN"]\n'
                      'allow = { photoreceptors = true }\n')
    done = run("resume", folder, "--syllabus", longer)
    assert done.returncode == 0, done.stderr
    final = json.loads((folder / "final.json").read_text())
    assert [k["name"] for k in final["skills"]] == ["FORWARD LOCOMOTION", "LEFT TURN",
                                                    "RIGHT TURN", "TURN TO LIGHT"]


def test_a_plain_evolution_run_takes_no_syllabus(tmp_path):
    folder = tmp_path / "plain"
    killed = run("evolve", "--task", "forward", "--out", folder, "--population", 4,
                 "--generations", 3, "--workers", 1, "--param", "duration=0.5",
                 kill_at="recorded:1")
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    refused = run("resume", folder, "--syllabus", "turns")
    assert refused.returncode == 2 and "plain evolution run" in refused.stderr


def with_forward_attempts(text: str, attempts: int) -> str:
    old = 'name = "FORWARD LOCOMOTION"\ntask = "forward"\nattempts = 2\n'
    assert old in text
    return text.replace(old, old.replace("attempts = 2", f"attempts = {attempts}"))


def test_a_begun_stage_not_yet_picked_may_take_more_attempts(tmp_path):
    folder = tmp_path / "run"
    killed = run("evolve", "--out", folder, *ARGS, kill_at="recorded:1")
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    more = tmp_path / "turns-three.toml"
    more.write_text(with_forward_attempts(TURNS, 3))
    done = run("resume", folder, "--syllabus", more)
    assert done.returncode == 0, done.stderr
    with sqlite3.connect(folder / "run.db") as conn:
        names = [r[0] for r in conn.execute("SELECT name FROM stages ORDER BY position")]
    # 2 generations of 0.6 s never walk to the target 0.4: every attempt runs
    assert names[:3] == ["FORWARD LOCOMOTION", "FORWARD LOCOMOTION (attempt 2)",
                         "FORWARD LOCOMOTION (attempt 3)"]


@pytest.mark.parametrize("attempts", [3, 1])
def test_a_picked_stage_keeps_its_attempts(after_first_stage, tmp_path, attempts):
    before = stored_settings(after_first_stage)
    changed = tmp_path / "turns-attempts.toml"
    changed.write_text(with_forward_attempts(TURNS, attempts))
    refused = run("resume", after_first_stage, "--syllabus", changed)
    assert refused.returncode == 2
    assert str(changed) in refused.stderr and "FORWARD LOCOMOTION" in refused.stderr
    assert "it may only take more" in refused.stderr
    assert stored_settings(after_first_stage) == before
