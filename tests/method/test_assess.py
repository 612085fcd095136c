"""`esp assess` end to end (held-out assessment, docs/assess.md): on a tiny real syllabus
run and on the hand-designed light seeker, the table and the JSON agree with each other
and with the criteria; held-out scenarios are not the training ones; bad input exits 2."""

from __future__ import annotations

import json
import re
import shutil
import sqlite3
from pathlib import Path

import pytest

from esp.cli import main
from esp.method.assess import (
    CRITERIA,
    SWEEP_BEARINGS,
    SWEEP_DISTANCES,
    SWEEP_FRICTIONS,
    SWEEP_TASKS,
    heldout_scenarios,
    paper_tasks,
    sweep_scenarios,
)
from esp.tasks.registry import get_task, task_names

ZOO = Path(__file__).resolve().parents[2] / "zoo"
TINY_SYLLABUS = """
name = "tiny"
pandemonium = []
[defaults]
population = 4
generations = 1
[[skill]]
name = "FORWARD LOCOMOTION"
task = "forward"
params = { duration = 0.5, settle = 0.2 }
[[skill]]
name = "TURN TO LIGHT"
task = "turn_to_light"
uses = []
allow = { photoreceptors = true }
params = { duration = 0.5, settle = 0.2 }
"""


def check_consistent(report: dict, printed: str) -> None:
    for s in report["skills"]:
        assert s["criterion"] == CRITERIA[s["task"]].text
        assert s["successes"] == sum(r["success"] for r in s["results"]) or \
            s["task"] == "fight_or_flight"
        assert s["success_rate"] == pytest.approx(s["successes"] / s["trials"])
        mean = sum(r["score"] for r in s["results"]) / len(s["results"])
        assert s["mean_score"] == pytest.approx(mean)
        assert s["skill"] in printed and f"{100 * s['success_rate']:.0f}%" in printed
        assert s["criterion"] in printed


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("assess")
    syllabus = folder / "tiny.toml"
    syllabus.write_text(TINY_SYLLABUS)
    out = folder / "run"
    assert main(["evolve", "--syllabus", str(syllabus), "--out", str(out),
                 "--workers", "1"]) == 0
    return out


def test_assess_a_finished_run_prints_a_table_and_writes_matching_json(tiny_run, tmp_path,
                                                                       capsys):
    capsys.readouterr()
    out = tmp_path / "report.json"
    assert main(["assess", str(tiny_run), "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    report = json.loads(out.read_text())
    assert [s["skill"] for s in report["skills"]] == ["FORWARD LOCOMOTION", "TURN TO LIGHT"]
    assert [s["task"] for s in report["skills"]] == ["forward", "turn_to_light"]
    assert report["skills"][1]["trials"] == 12  # 6 held-out headings at 2 distances
    check_consistent(report, printed)


def test_a_stage_of_an_unfinished_run_is_assessed_with_the_figures_judged(tiny_run, tmp_path,
                                                                         capsys):
    run = tmp_path / "run"
    shutil.copytree(tiny_run, run)
    (run / "final.json").unlink()  # as a run still in its later stages leaves it
    assert main(["assess", str(run)]) == 2
    assert "has not finished" in capsys.readouterr().err
    out = tmp_path / "stage.json"
    assert main(["assess", str(run), "--stage", "FORWARD LOCOMOTION", "--scenarios",
                 "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    report = json.loads(out.read_text())
    assert report["stage"] == "FORWARD LOCOMOTION"
    assert [s["skill"] for s in report["skills"]] == ["FORWARD LOCOMOTION"]
    check_consistent(report, printed)
    for s in report["skills"]:
        for r in s["results"]:
            assert CRITERIA[s["task"]].test(r["figures"]) == r["success"]
            assert r["scenario"] in printed
            assert f"body_lengths_per_second {r['figures']['body_lengths_per_second']:.2f}" \
                in printed
    stage = "stage_id = (select id from stages where name = 'TURN TO LIGHT')"
    with sqlite3.connect(run / "run.db") as db:  # TURN TO LIGHT as while it still runs
        db.execute(f"delete from champions where kind <> 'best' and {stage}")
    assert main(["assess", str(run), "--stage", "TURN TO LIGHT", "--only", "TURN TO LIGHT",
                 "--json", str(out)]) == 0
    assert "the best so far of 'TURN TO LIGHT' (generation 0" in capsys.readouterr().out
    assert [s["skill"] for s in json.loads(out.read_text())["skills"]] == ["TURN TO LIGHT"]
    # Any attempt's champion, whether or not it went on, encapsulated as the runner does.
    assert main(["assess", str(run), "--stage", "TURN TO LIGHT", "--attempt", "1", "--only",
                 "TURN TO LIGHT", "--json", str(out)]) == 0
    assert "the champion of 'TURN TO LIGHT' (generation 0" in capsys.readouterr().out
    with sqlite3.connect(run / "run.db") as db:  # ... and before its first generation
        db.execute(f"delete from champions where {stage}")
    assert main(["assess", str(run), "--stage", "TURN TO LIGHT"]) == 2
    assert "has not begun; learned so far: FORWARD LOCOMOTION" in capsys.readouterr().err


def test_a_generation_of_an_attempt_is_assessed_as_its_fittest_individual(tiny_run, tmp_path,
                                                                         capsys):
    from esp.method.assess import assess_skill
    from esp.method.runner import (
        champion_request,
        encapsulated_champion,
        plan_from_dict,
        stage_settings,
    )
    from esp.store.db import RunStore

    out = tmp_path / "generation.json"
    assert main(["assess", str(tiny_run), "--stage", "TURN TO LIGHT", "--attempt", "1",
                 "--generation", "0", "--only", "TURN TO LIGHT", "--json", str(out)]) == 0
    assert "the fittest individual of 'TURN TO LIGHT' (generation 0" in capsys.readouterr().out
    # the same creature built by hand: generation 0's fittest row, encapsulated
    with RunStore.open(tiny_run, write=False) as store:
        plan = plan_from_dict(store.settings(), str(tiny_run))
        (sid,) = [s["id"] for s in store.stages() if s["name"] == "TURN TO LIGHT"]
        fittest = max(store.individuals(sid, 0), key=lambda r: (r.fitness, -r.index))
    skill = plan.syllabus.skills[1]
    genome = encapsulated_champion(fittest.genome, skill, plan.syllabus,
                                   champion_request(stage_settings(plan, 1, 1), 0))
    (row,) = json.loads(out.read_text())["skills"]
    assert row == json.loads(json.dumps(assess_skill(genome, "TURN TO LIGHT", skill.task,
                                                     skill.params, 1)))


def test_two_workers_give_the_report_one_gives(tiny_run, tmp_path):
    one, two = tmp_path / "one.json", tmp_path / "two.json"
    assert main(["assess", str(tiny_run), "--json", str(one)]) == 0
    assert main(["assess", str(tiny_run), "--workers", "2", "--json", str(two)]) == 0
    a, b = (json.loads(p.read_text()) for p in (one, two))
    assert len(a["skills"]) == 2 and a["skills"] == b["skills"]


def test_a_skill_whose_worker_dies_is_a_recorded_failure_and_the_others_are_assessed(
        tiny_run, monkeypatch):
    import ctypes

    import esp.method.assess as assess_module
    from esp.evolve.executors import ProcessExecutor
    from esp.genome.codec import load_genome
    from esp.method.collect import finished_plan

    real = assess_module.assess_skill

    def segfault_on_the_light(genome, skill, *rest):
        if skill == "TURN TO LIGHT":
            ctypes.string_at(0)  # a real segmentation fault in the worker
        return real(genome, skill, *rest)

    monkeypatch.setattr(assess_module, "assess_skill", segfault_on_the_light)
    known = {k.name: (k.task, dict(k.params)) for k in finished_plan(tiny_run).syllabus.skills}
    # fork: the workers run this test's patched module
    with ProcessExecutor(2, start_method="fork") as executor:
        report = assess_module.assess(load_genome(tiny_run / "final.json"), known,
                                      executor=executor)
    walk, light = report["skills"]
    assert walk["skill"] == "FORWARD LOCOMOTION" and walk["failure"] is None
    assert walk["trials"] == 4
    assert light["skill"] == "TURN TO LIGHT" and light["failure"] and light["trials"] == 0


def test_only_the_named_skills_are_assessed(tiny_run, tmp_path, capsys):
    out = tmp_path / "only.json"
    assert main(["assess", str(tiny_run), "--only", "TURN TO LIGHT", "--json", str(out)]) == 0
    report = json.loads(out.read_text())
    assert [s["skill"] for s in report["skills"]] == ["TURN TO LIGHT"]
    for r in report["skills"][0]["results"]:
        assert CRITERIA["turn_to_light"].test(r["figures"]) == r["success"]
    check_consistent(report, capsys.readouterr().out)


def test_assess_the_light_seeker_as_a_move_to_light_skill(tmp_path, capsys):
    out = tmp_path / "seeker.json"
    assert main(["assess", str(ZOO / "light_seeker.json"), "--skill",
                 "seek_light=move_to_light", "--param", "duration=2", "--json",
                 str(out)]) == 0
    printed = capsys.readouterr().out
    report = json.loads(out.read_text())
    (skill,) = report["skills"]
    assert skill["task"] == "move_to_light" and skill["failure"] is None
    assert skill["trials"] == 12 and skill["params"] == {"duration": 2.0}
    assert any(r["scenario"].startswith("moving light") for r in skill["results"])
    check_consistent(report, printed)


def test_same_seed_same_report_and_another_seed_moves_the_lights(tmp_path):
    a, b, c = (tmp_path / f"{k}.json" for k in "abc")
    base = ["assess", str(ZOO / "light_seeker.json"), "--skill", "seek_light=turn_to_light",
            "--param", "duration=0.5"]
    assert main([*base, "--json", str(a)]) == 0
    assert main([*base, "--json", str(b)]) == 0
    assert main([*base, "--seed", "2", "--json", str(c)]) == 0
    ra, rb, rc = (json.loads(p.read_text()) for p in (a, b, c))
    assert ra["skills"] == rb["skills"]
    names = [r["scenario"] for r in ra["skills"][0]["results"]]
    assert names != [r["scenario"] for r in rc["skills"][0]["results"]]


@pytest.mark.parametrize("task", task_names())
def test_held_out_scenarios_are_none_of_the_training_ones(task):
    params = get_task(task).Params()
    training = {s.name for s in get_task(task).scenarios(params, None)}
    held = heldout_scenarios(task, params, seed=1)
    assert held and not training & {s.name for s in held}
    if task == "fight_or_flight":
        kinds = [s.scene.targets[0].kind for s in held]
        assert kinds == ["disc", "stack"] * (len(held) // 2)


@pytest.mark.parametrize("task", SWEEP_TASKS)
def test_the_sweep_meets_every_bearing_at_every_distance_and_no_training_scene(task):
    params = get_task(task).Params()
    training = {s.name for s in get_task(task).scenarios(params, None)}
    sweep = sweep_scenarios(task, params)
    lit = [s for s in sweep if s.name.startswith(("sweep", "disc", "stack"))]
    kinds = 2 if task == "fight_or_flight" else 1
    assert len(lit) == SWEEP_BEARINGS * len(SWEEP_DISTANCES) * kinds
    places = {(round(s.info["angle"], 3), round(s.info["distance"], 3)) for s in lit}
    assert len(places) == SWEEP_BEARINGS * len(SWEEP_DISTANCES)
    assert not training & {s.name for s in sweep}
    assert [s.name for s in sweep] == [s.name for s in sweep_scenarios(task, params, 2)]
    if task == "fight_or_flight":
        assert [s.scene.targets[0].kind for s in lit] == ["disc", "stack"] * (len(lit) // 2)


@pytest.mark.parametrize("skill", ["FORWARD LOCOMOTION", "LEFT TURN", "STRIKE"])
def test_the_body_sweep_lays_every_held_out_trial_on_every_sweep_floor(skill):
    # The paper syllabus's parameters: a turn's and a STRIKE's walks as held out, on
    # floors from the held-out set's slipperiest to its grippiest.
    task, params = paper_tasks()[skill]
    parsed = get_task(task).parse_params(dict(params))
    held, sweep = heldout_scenarios(task, parsed, 1), sweep_scenarios(task, parsed, 1)
    per_floor = len(held) // 4
    assert len(sweep) == per_floor * len(SWEEP_FRICTIONS) > len(held)
    floors = [s.scene.floor_friction for s in sweep]
    assert sorted(set(floors)) == list(SWEEP_FRICTIONS)
    assert min(floors) == min(s.scene.floor_friction for s in held)
    assert max(floors) == max(s.scene.floor_friction for s in held)
    assert all(floors.count(f) == per_floor for f in SWEEP_FRICTIONS)
    def walks(scenarios):
        return {w for s in scenarios for w in re.findall(r"walked [0-9.]+ s", s.name)}

    if task == "forward":
        assert not walks(sweep)
    elif task == "strike":  # the walks as long as ATTACK's approach, as held out
        long = {w for w in walks(held) if float(w.split()[1]) >= 2.5}
        assert len(long) == 4 and long <= walks(sweep)
    else:
        assert walks(sweep) == walks(held) and len(walks(held)) == 4
    assert [repr(s) for s in sweep] == [repr(s) for s in sweep_scenarios(task, parsed, 2)]


def test_assess_with_the_sweep_reports_and_prints_it(tmp_path, capsys):
    out = tmp_path / "sweep.json"
    assert main(["assess", str(ZOO / "light_seeker.json"), "--skill",
                 "seek_light=move_to_light", "--param", "duration=0.5", "--sweep",
                 "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    report = json.loads(out.read_text())
    assert report["sweep"] is True and printed.startswith("sweep:")
    (skill,) = report["skills"]
    assert skill["trials"] == SWEEP_BEARINGS * len(SWEEP_DISTANCES) + 2  # + moving lights
    check_consistent(report, printed)


@pytest.mark.parametrize("argv,words", [
    (["assess", "NOPE.json"], "NOPE.json"),
    (["assess", "SEEKER", "--skill", "seek_light=flying"], "unknown task"),
    (["assess", "SEEKER", "--stage", "STRIKE"], "not from a genome file"),
    (["assess", "SEEKER", "--only", "STRIKE"], "has not learned 'STRIKE'"),
    (["assess", "SEEKER", "--workers", "0"], "workers"),
    (["assess", "RUN", "--stage", "FLY"], "no skill 'FLY'"),
    (["assess", "RUN", "--stage", "STRIKE"], "no skill 'STRIKE'"),
    (["assess", "RUN", "--attempt", "1"], "give --stage too"),
    (["assess", "RUN", "--stage", "TURN TO LIGHT", "--attempt", "3"], "no attempt 3"),
    (["assess", "RUN", "--stage", "TURN TO LIGHT", "--generation", "0"], "give --attempt too"),
    (["assess", "RUN", "--stage", "TURN TO LIGHT", "--attempt", "1", "--generation", "5"],
     "no generation 5"),
])
def test_bad_assess_input_exits_2_and_writes_nothing(tiny_run, tmp_path, capsys, argv,
                                                     words):
    out = tmp_path / "r.json"
    named = {"SEEKER": str(ZOO / "light_seeker.json"), "RUN": str(tiny_run)}
    argv = [named.get(a, a) for a in argv]
    assert main([*argv, "--json", str(out)]) == 2
    assert words in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("argv,paper", [
    ([], True), (["--out", "R", "--seed", "3", "--workers", "1"], True),
    (["--task", "forward"], False), (["--population", "4"], False),
    (["--param", "duration=1"], False), (["--syllabus", "turns"], False)])
def test_evolve_with_no_task_or_setting_means_the_paper_syllabus(argv, paper):
    from esp.cli import build_parser
    from esp.commands.method import runs_paper

    assert runs_paper(build_parser().parse_args(["evolve", *argv])) is paper


def test_the_paper_syllabus_learns_all_ten_skills_in_order(tmp_path):
    out = tmp_path / "paper"
    assert main(["evolve", "--syllabus", "paper", "--out", str(out), "--population", "3",
                 "--generations", "1", "--workers", "1", "--param", "duration=0.3",
                 "--param", "settle=0.1"]) == 0
    final = json.loads((out / "final.json").read_text())
    assert [k["name"] for k in final["skills"]] == [
        "FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN", "TURN TO LIGHT", "MOVE TO LIGHT",
        "STRIKE", "ATTACK", "TURN FROM LIGHT", "RETREAT", "FIGHT OR FLIGHT"]
    assert [list(g) for g in final["pandemonium"]] == [
        ["LEFT TURN", "RIGHT TURN"], ["TURN TO LIGHT", "TURN FROM LIGHT"],
        ["MOVE TO LIGHT", "STRIKE"], ["ATTACK", "RETREAT"]]


@pytest.mark.parametrize("task", ["turn_to_light", "turn_from_light"])
@pytest.mark.parametrize("seconds, final, success", [
    (1.5, 10.0, True),     # turned onto the heading and kept it
    (0.0, 40.0, False),    # started aimed and turned off it
    (2.0, 150.0, False),   # swept past the heading (a spin)
    (6.0, 10.0, False),    # aimed, but too late
    (None, 35.0, False)])  # never aimed
def test_an_orientation_success_is_aimed_in_time_and_still_aimed_at_the_end(
        task, seconds, final, success):
    figures = {"seconds_to_aim": seconds, "final_error_deg": final}
    assert CRITERIA[task].test(figures) is success

