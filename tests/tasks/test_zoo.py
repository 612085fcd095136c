"""The zoo's creatures still do what their files say, under today's code and physics."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pytest

from esp.genome.codec import load_genome
from esp.sim.platform import physics_platform
from esp.tasks.evaluate import EvalRequest, evaluate_genome

ZOO = Path(__file__).resolve().parents[2] / "zoo"
RECORDED = tomllib.loads((ZOO / "platform.toml").read_text())
# Exact figures hold on the physics they were recorded with (esp.sim.platform); on other
# physics only what a watcher would see is checked.
EXACT = all(RECORDED[k] == v for k, v in physics_platform().items())


def same_figure(got: float, recorded: float) -> bool:
    return got == pytest.approx(recorded, rel=1e-9) if EXACT else True


def test_the_zoo_records_the_physics_of_its_figures():
    assert set(physics_platform()) <= set(RECORDED)


def meta(name: str) -> dict:
    return json.loads((ZOO / f"{name}.meta.json").read_text())


@pytest.mark.parametrize("path", sorted(ZOO.glob("*.json")), ids=lambda p: p.name)
def test_every_zoo_creature_loads_and_says_where_it_came_from(path):
    if path.name.endswith(".meta.json"):
        pytest.skip("a metadata file")
    load_genome(path)
    info = meta(path.stem)
    assert info["origin"] in ("evolved", "hand-designed")
    if info["origin"] == "evolved":
        assert info["command"].startswith("esp ")


def test_the_evolved_walker_covers_a_body_length_per_second_over_ten_seconds():
    genome = load_genome(ZOO / "forward.json")
    ev = evaluate_genome(genome, EvalRequest(task="forward"))
    assert ev.failure is None
    figures = ev.details["scenarios"][0]
    # Measured over 10 s after settling, its twins' travel already subtracted.
    assert figures["body_lengths_per_second"] >= 1.0
    assert same_figure(ev.fitness, meta("forward")["fitness"])


@pytest.mark.parametrize("task,skill,check", [
    ("forward", "FORWARD LOCOMOTION", lambda d: d["body_lengths_per_second"] >= 1.0),
    ("left_turn", "LEFT TURN", lambda d: d["rotation"] > 3.14 and d["drift_body_lengths"] < 1),
    ("right_turn", "RIGHT TURN", lambda d: d["rotation"] > 3.14 and d["drift_body_lengths"] < 1),
])
def test_the_turns_creature_does_each_skill_alone(task, skill, check):
    # rotation is already signed for the task: positive is the asked-for direction.
    from esp.method.control import evaluate_driven

    genome = load_genome(ZOO / "turns.json")
    ev = evaluate_driven(genome, EvalRequest(task=task), {skill: 1.0})
    assert ev.failure is None
    assert check(ev.details["scenarios"][0])
    assert same_figure(ev.fitness, meta("turns")["skills"][skill]["fitness"])


def test_the_seed1_fighter_still_fights_or_flees():
    from esp.method.control import evaluate_driven

    genome = load_genome(ZOO / "seed1-fight.json")
    skill = meta("seed1-fight")["skills"]["FIGHT OR FLIGHT"]
    ev = evaluate_driven(genome, EvalRequest(task=skill["task"], params=skill["params"]),
                         {"FIGHT OR FLIGHT": 1.0})
    assert ev.failure is None and [k.name for k in genome.skills][-1] == "FIGHT OR FLIGHT"
    # Not compared exactly: two machines that agree on every other zoo figure (same
    # MuJoCo, same CPU maker, both backends alike on each) part on this one, 0.476 and
    # 0.368 (2026-12-20): a run that chaos amplifies what the fingerprint does not see.
    # What a watcher would see is checked instead: most discs struck, a stack fled.
    discs = [s["score"] for s in ev.details["scenarios"] if s["scenario"].startswith("disc")]
    stacks = [s["score"] for s in ev.details["scenarios"] if s["scenario"].startswith("stack")]
    assert sum(d > 0.5 for d in discs) >= 3 and max(stacks) > 0.3
    assert ev.fitness > 0.25



@pytest.mark.parametrize(("name", "skill", "least", "trials"), [
    # TURN TO LIGHT from a steering network (esp.genome.steer): aimed within 5 s and
    # still aimed at the end, on lights training never used
    ("seed2-steer", "TURN TO LIGHT", 10, 12),
    # MOVE TO LIGHT from an approach network (esp.genome.approach)
    ("seed2-approach", "MOVE TO LIGHT", 8, 12),
    # TURN FROM LIGHT from a steering network whose eyes look behind
    ("seed2-away", "TURN FROM LIGHT", 11, 14),
    ("seed1-away", "TURN FROM LIGHT", 10, 14),
    # turns learned from walks of every length: every held-out floor, after walks too
    ("seed1-walkturns", "RIGHT TURN", 7, 8),
    ("seed1-walkturns", "MOVE TO LIGHT", 7, 12),
    # seed 8's nine skills, ATTACK after a STRIKE with a 2-s window: 8 of 9 at
    # assessment seed 1, RETREAT 14 of 14
    ("seed8-retreat", "ATTACK", 7, 9),
    ("seed8-retreat", "RETREAT", 13, 14),
])
def test_a_ready_made_network_creature_scores_as_recorded_and_passes_held_out(
        name, skill, least, trials):
    from esp.method.assess import assess_skill
    from esp.method.control import evaluate_driven

    genome = load_genome(ZOO / f"{name}.json")
    recorded = meta(name)["skills"][skill]
    ev = evaluate_driven(genome, EvalRequest(task=recorded["task"],
                                             params=recorded["params"]), {skill: 1.0})
    assert ev.failure is None and same_figure(ev.fitness, recorded["fitness"])
    held = assess_skill(genome, skill, recorded["task"], recorded["params"], 1)
    assert held["successes"] >= least and held["trials"] == trials


COLLECTED = sorted(p.parent for p in ZOO.glob("*/assess.json"))


def judged(result: dict) -> tuple:
    """A held-out result as the criterion judged it (its figures aside)."""
    return result["scenario"], result["success"]


@pytest.mark.parametrize("folder", COLLECTED, ids=lambda p: p.name)
def test_a_collected_run_still_scores_and_assesses_as_recorded(folder):
    # Written by `esp collect`: each stage champion knows the skills up to its own, and
    # today's code gives its recorded encapsulated fitness and held-out successes.
    from esp.method.assess import assess_skill
    from esp.method.control import evaluate_driven

    report = json.loads((folder / "assess.json").read_text())
    names = [s["skill"] for s in report["stages"]]
    # "start creature", or "start creature (zoo/LINE)" for one an earlier line came with
    given = sum(s["chosen"].startswith("start creature") for s in report["stages"])
    for n, stage in enumerate(report["stages"], 1):
        genome = load_genome(folder / stage["file"])  # a start creature knows all it had
        assert [k.name for k in genome.skills] == names[:max(n, given)]
    last = report["stages"][-1]
    final = load_genome(folder / "final.json")
    assert final == load_genome(folder / last["file"])
    ev = evaluate_driven(final, EvalRequest(task=last["task"], params=last["params"]),
                         {last["skill"]: 1.0})
    assert ev.failure is None and same_figure(ev.fitness, last["fitness"])
    again = assess_skill(final, last["skill"], last["task"], last["params"], report["seed"])
    assert [r["scenario"] for r in again["results"]] == \
        [r["scenario"] for r in last["assessment"]["results"]]
    if EXACT:
        assert [judged(r) for r in again["results"]] == \
            [judged(r) for r in last["assessment"]["results"]]
        # Scores agree to rounding: another CPU may differ in the last bits.
        assert all(same_figure(r["score"], was["score"])
                   for r, was in zip(again["results"], last["assessment"]["results"],
                                     strict=True))
