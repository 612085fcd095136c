"""The method's commands end to end through `esp.cli.main`: a tiny `--syllabus turns` run,
resume, skill-level traces with scene files, syllabus show, the tutorial's plugin, and
bad input that exits non-zero leaving nothing on disk."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from esp.cli import main

TINY = ["--population", "4", "--generations", "2", "--workers", "1",
        "--param", "duration=0.5", "--param", "settle=0.2"]
EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples"


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "turns"
    assert main(["evolve", "--syllabus", "turns", "--out", str(out), *TINY]) == 0
    return out


def test_syllabus_run_writes_the_final_creature_and_resume_says_it_is_done(finished, capsys):
    final = json.loads((finished / "final.json").read_text())
    assert [k["name"] for k in final["skills"]] == ["FORWARD LOCOMOTION", "LEFT TURN",
                                                    "RIGHT TURN"]
    assert main(["resume", str(finished)]) == 0
    assert "syllabus finished" in capsys.readouterr().out


def test_trace_drives_one_skill_in_a_scene_file(finished, tmp_path):
    scene = tmp_path / "scene.toml"
    scene.write_text('duration = 0.5\nsettle = 0.1\n[start]\nyaw = 90.0\n'
                     '[[lights]]\nposition = [1.0, 0.0, 0.3]\n')
    out = tmp_path / "t.json"
    assert main(["trace", str(finished / "final.json"), "--drive", "LEFT TURN=1",
                 "--scene", str(scene), "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["meta"]["drive"] == {"LEFT TURN": 1.0}
    assert len(doc["static"]["lights"]) == 1
    assert doc["frames"][-1]["t"] == pytest.approx(0.55, abs=0.06)
    assert {f["winners"][0] for f in doc["frames"]} <= {"LEFT TURN", None}


@pytest.mark.parametrize("argv,words", [
    (["--drive", "FLYING=1"], "no skill of that name"),
    (["--scene", "SCENE"], "start.yaw"),
])
def test_bad_trace_input_exits_2_and_writes_nothing(finished, tmp_path, capsys, argv, words):
    scene = tmp_path / "bad.json"
    scene.write_text(json.dumps({"schema": 1, "start": {"yaw": "north"}}))
    argv = [str(scene) if a == "SCENE" else a for a in argv]
    out = tmp_path / "t.json"
    assert main(["trace", str(finished / "final.json"), *argv, "--out", str(out)]) == 2
    assert words in capsys.readouterr().err
    assert not out.exists()


def test_a_bad_syllabus_exits_2_and_creates_no_run_folder(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[[skill]]\nname = "A"\ntask = "forward"\nuses = ["B"]\n')
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", str(bad), "--out", str(out), *TINY]) == 2
    assert "skill 'A'.uses" in capsys.readouterr().err
    assert not out.exists()


def test_syllabus_show_prints_the_graph_and_writes_svg(tmp_path, capsys):
    svg = tmp_path / "g.svg"
    assert main(["syllabus", "show", "turns", "--svg", str(svg)]) == 0
    assert "LEFT TURN <-> RIGHT TURN" in capsys.readouterr().out
    assert svg.read_text().startswith("<svg")


def test_the_tutorial_plugin_adds_a_skill_end_to_end(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(EXAMPLES))
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", str(EXAMPLES / "stand_tall.toml"),
                 "--plugin", "stand_tall", "--out", str(out), *TINY]) == 0
    final = json.loads((out / "final.json").read_text())
    assert [k["name"] for k in final["skills"]] == ["FORWARD LOCOMOTION", "STAND TALL"]
    assert "stand_tall" in sys.modules


def test_a_syllabus_can_start_from_a_chosen_creature(tmp_path):
    # Paper 4.1: a FORWARD LOCOMOTION result was chosen, then taught the later skills.
    import sqlite3

    from esp.genome.codec import genome_to_dict, load_genome

    start = EXAMPLES.parents[1] / "zoo" / "light_seeker.json"
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", "turns", "--start", str(start), "--out", str(out),
                 *TINY]) == 0
    con = sqlite3.connect(out / "run.db")
    first = con.execute("select genome from individuals where stage_id = 1 and "
                        "generation = 0 and idx = 0").fetchone()[0]
    con.close()
    assert json.loads(first) == json.loads(json.dumps(genome_to_dict(load_genome(start))))


def test_start_without_a_syllabus_is_refused(tmp_path, capsys):
    start = EXAMPLES.parents[1] / "zoo" / "light_seeker.json"
    assert main(["evolve", "--task", "forward", "--start", str(start),
                 "--out", str(tmp_path / "run")]) == 2
    assert "start" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


THREE = """
[[skill]]
name = "FORWARD LOCOMOTION"
task = "forward"
[[skill]]
name = "{second}"
task = "left_turn"
[[skill]]
name = "{third}"
task = "right_turn"
"""


def test_a_start_creature_that_knows_the_first_skills_skips_their_stages(finished, tmp_path,
                                                                        capsys):
    syllabus = tmp_path / "four.toml"
    syllabus.write_text(THREE.format(second="LEFT TURN", third="RIGHT TURN") + """
[[skill]]
name = "TURN TO LIGHT"
task = "turn_to_light"
uses = ["LEFT TURN", "RIGHT TURN"]
""")
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", str(syllabus), "--start",
                 str(finished / "final.json"), "--out", str(out), *TINY]) == 0
    import sqlite3

    con = sqlite3.connect(out / "run.db")
    stages = [name for (name,) in con.execute("select name from stages order by id")]
    con.close()
    assert stages == ["TURN TO LIGHT"]
    # `esp show --brief` names the start creature by what it knows, not its whole genome,
    # and sums each stage up in one line, champions included
    capsys.readouterr()
    assert main(["show", str(out), "--brief"]) == 0
    shown = capsys.readouterr().out
    assert "start = a creature: " in shown and "skills FORWARD LOCOMOTION, LEFT TURN, " \
        "RIGHT TURN" in shown and '"brain"' not in shown
    assert "syllabus = syllabus 'four': FORWARD LOCOMOTION, LEFT TURN, RIGHT TURN, " \
        "TURN TO LIGHT" in shown
    (line,) = [s for s in shown.splitlines() if s.startswith("TURN TO LIGHT ")]
    assert "2/2" in line and "finished" in line and "encapsulated" in line
    assert "gen        best" not in shown
    known = json.loads((finished / "final.json").read_text())["skills"]
    final = json.loads((out / "final.json").read_text())["skills"]
    assert final[:3] == known and final[3]["name"] == "TURN TO LIGHT"
    # Collected, the three skills it came with have the start creature as champion.
    zoo = tmp_path / "zoo"
    assert main(["collect", str(out), "--out", str(zoo)]) == 0
    stages = json.loads((zoo / "assess.json").read_text())["stages"]
    assert [s["chosen"] for s in stages] == ["start creature"] * 3 + ["TURN TO LIGHT"]
    assert [len(s["attempts"]) for s in stages] == [0, 0, 0, 1]
    text = (zoo / "README.md").read_text()
    assert "| 0 (start) | - |" in text and "came with the run's start creature" in text
    # With the start creature's own run collected, those stages are that run's.
    earlier = tmp_path / "zoo-earlier"
    assert main(["collect", str(finished), "--out", str(earlier)]) == 0
    both = tmp_path / "zoo-both"
    assert main(["collect", str(out), "--out", str(both), "--earlier", str(earlier)]) == 0
    stages = json.loads((both / "assess.json").read_text())["stages"]
    first = json.loads((earlier / "assess.json").read_text())["stages"]
    assert all(s["attempts"] for s in stages)
    assert [s["attempts"] for s in stages[:3]] == [s["attempts"] for s in first]
    for name in ("01-forward-locomotion.json", "02-left-turn.json", "03-right-turn.json"):
        assert (both / name).read_text() == (earlier / name).read_text()
    assert "came with the run's start creature" not in (both / "README.md").read_text()
    # A folder the start creature did not come from is refused, and nothing is written.
    (earlier / "03-right-turn.json").write_text((earlier / "02-left-turn.json").read_text())
    refused = tmp_path / "zoo-refused"
    assert main(["collect", str(out), "--out", str(refused), "--earlier", str(earlier)]) == 2
    assert "start creature" in capsys.readouterr().err and not refused.exists()


@pytest.mark.parametrize("second, third, says", [
    ("RIGHT TURN", "LEFT TURN", "learned its first skills, in order"),
    ("LEFT TURN", "RIGHT TURN", "already knows every skill")])
def test_a_start_creature_whose_skills_do_not_lead_the_syllabus_is_refused(
        finished, tmp_path, capsys, second, third, says):
    syllabus = tmp_path / "three.toml"
    syllabus.write_text(THREE.format(second=second, third=third))
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", str(syllabus), "--start",
                 str(finished / "final.json"), "--out", str(out), *TINY]) == 2
    assert says in capsys.readouterr().err
    assert not out.exists()


def test_collect_writes_each_stage_champion_the_final_creature_and_their_assessment(
        finished, tmp_path, capsys):
    out = tmp_path / "zoo" / "turns"
    assert main(["collect", str(finished), "--out", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["01-forward-locomotion.json", "02-left-turn.json", "03-right-turn.json",
                     "README.md", "assess.json", "final.json"]
    assert (out / "final.json").read_text() == (finished / "final.json").read_text()
    second = json.loads((out / "02-left-turn.json").read_text())
    assert [k["name"] for k in second["skills"]] == ["FORWARD LOCOMOTION", "LEFT TURN"]
    report = json.loads((out / "assess.json").read_text())
    own = [s["assessment"]["skill"] for s in report["stages"]]
    assert own == ["FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN"]
    # a skill behaves alike in its stage's champion and in the final creature
    final = {s["skill"]: s for s in report["final"]["skills"]}
    for s in report["stages"]:
        assert s["assessment"]["results"] == final[s["skill"]]["results"]
    text = (out / "README.md").read_text()
    assert "| 2 [02-left-turn.json](02-left-turn.json) | LEFT TURN |" in text
    assert "start creature" not in text  # every stage evolved in this run
    # Scored again with the same code: the same figures.
    assert main(["collect", str(out), "--rescore"]) == 0
    again = json.loads((out / "assess.json").read_text())
    assert again["stages"] == report["stages"] and again["final"] == report["final"]


def test_collect_with_the_sweep_reports_the_final_creature_on_it(finished, tmp_path):
    out = tmp_path / "zoo" / "turns"
    assert main(["collect", str(finished), "--out", str(out), "--sweep", "--workers",
                 "2"]) == 0
    report = json.loads((out / "assess.json").read_text())
    # the body skills' sweep lays their held-out trials on 12 floors, the held-out set's
    # slipperiest and grippiest among them: those trials' figures the same, over two
    # workers
    assert report["sweep"]["sweep"] is True
    for swept, held in zip(report["sweep"]["skills"], report["final"]["skills"],
                           strict=True):
        assert swept["trials"] == 3 * held["trials"]
        by_name = {r["scenario"]: r for r in swept["results"]}
        shared = [r for r in held["results"] if r["scenario"] in by_name]
        assert len(shared) == held["trials"] // 2
        assert all(by_name[r["scenario"]] == r for r in shared)
    assert "on the sweep (`esp assess --sweep`)" in (out / "README.md").read_text()
    assert main(["collect", str(out), "--rescore"]) == 0
    assert json.loads((out / "assess.json").read_text())["sweep"] == report["sweep"]


def test_collect_refuses_a_run_that_has_not_finished(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["evolve", "--syllabus", "turns", "--out", str(out), *TINY,
                 "--pick", "ask"]) == 0
    assert main(["collect", str(out), "--out", str(tmp_path / "zoo")]) == 2
    assert "final.json" in capsys.readouterr().err
    assert not (tmp_path / "zoo").exists()


def test_collect_so_far_writes_the_stages_a_paused_run_has_learned(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["evolve", "--syllabus", "turns", "--out", str(run), *TINY,
                 "--pick", "ask"]) == 0
    zoo = tmp_path / "zoo"
    # nothing learned yet: refused, nothing written
    assert main(["collect", str(run), "--out", str(zoo), "--so-far"]) == 2
    assert "'FORWARD LOCOMOTION' has no encapsulated champion" in capsys.readouterr().err
    assert not zoo.exists()
    assert main(["pick", str(run), "--stage", "FORWARD LOCOMOTION", "--candidate", "1"]) == 0
    assert main(["resume", str(run)]) == 0  # it learns FORWARD, then waits in LEFT TURN
    assert main(["collect", str(run), "--out", str(zoo), "--so-far"]) == 0
    assert sorted(p.name for p in zoo.iterdir()) == [
        "01-forward-locomotion.json", "README.md", "assess.json", "final.json"]
    assert (zoo / "final.json").read_text() == (zoo / "01-forward-locomotion.json").read_text()
    report = json.loads((zoo / "assess.json").read_text())
    assert report["so_far"] == {"learned": 1, "skills": 3}
    assert [s["skill"] for s in report["final"]["skills"]] == ["FORWARD LOCOMOTION"]
    assert "the first 1 of its 3 skills" in (zoo / "README.md").read_text()
    # the line goes on from it in another run: FORWARD LOCOMOTION is taken as learned
    assert main(["evolve", "--syllabus", "turns", "--start", str(zoo / "final.json"),
                 "--out", str(tmp_path / "on"), *TINY]) == 0
    final = json.loads((tmp_path / "on" / "final.json").read_text())
    assert [k["name"] for k in final["skills"]] == ["FORWARD LOCOMOTION", "LEFT TURN",
                                                    "RIGHT TURN"]
