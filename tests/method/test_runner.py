"""The stage-by-stage runner (paper sections 3 and 4): stages in order on real SQLite and
MuJoCo, champions before and after encapsulation, retries, resume mid-stage, human pick."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from esp.evolve.executors import SerialExecutor
from esp.genome.codec import load_genome
from esp.method.attempts import choice_requests
from esp.method.runner import (
    RunPlan,
    create_run,
    pick,
    run_syllabus,
    stage_name,
    stage_settings,
)
from esp.method.syllabus import load_syllabus
from esp.store.db import RunStore
from esp.tasks.evaluate import evaluate

TINY = {"population": 4, "generations": 2, "workers": 1,
        "task_params": {"duration": 0.5, "settle": 0.2}}


def plan(**kw):
    return RunPlan(syllabus=load_syllabus("turns"), overrides={**TINY, **kw.pop("o", {})}, **kw)


def run(folder, p, stop_after_generations=None):
    seen = []

    def on_generation(row):
        seen.append(row)
        if stop_after_generations is not None and len(seen) >= stop_after_generations:
            raise KeyboardInterrupt

    store = create_run(folder, p) if not (folder / "run.db").exists() else \
        RunStore.open(folder, write=True)
    try:
        return run_syllabus(store, p, executor=SerialExecutor(), on_generation=on_generation)
    except KeyboardInterrupt:
        return None
    finally:
        store.close()


def test_a_run_learns_every_skill_in_order_and_records_each_stage(tmp_path):
    out = run(tmp_path / "run", plan(o={"target_fitness": None}))
    assert out.status == "finished"
    final = load_genome(out.final)
    assert [k.name for k in final.skills] == ["FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN"]
    assert final.pandemonium == (("LEFT TURN", "RIGHT TURN"),)
    with RunStore.open(tmp_path / "run", write=False) as store:
        assert store.kind() == "esp"
        stages = store.stages()
        assert [s["name"] for s in stages] == ["FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN"]
        assert [s["settings"]["task"] for s in stages] == ["forward", "left_turn", "right_turn"]
        for s in stages:
            assert s["finished"] and len(store.generations(s["id"])) == 2
            picked = store.champion(s["id"], "picked")[1]
            enc = store.champion(s["id"], "encapsulated")[1]
            assert not picked.genome["skills"] or len(picked.genome["skills"]) < \
                len(enc.genome["skills"])
            # What was selected is what is kept: the encapsulated creature, its sigma at
            # 1, scores exactly what the stage's evolution measured (no latency, and the
            # turns' pandemonium group was already in force while they were learned).
            assert enc.fitness == picked.fitness
        assert len({s["settings"]["seed"] for s in stages}) == 3


def test_a_missed_target_is_retried_and_the_best_attempt_goes_on(tmp_path):
    out = run(tmp_path / "run", plan(o={"target_fitness": 5.0}))
    assert out.status == "finished"
    with RunStore.open(tmp_path / "run", write=False) as store:
        names = [s["name"] for s in store.stages()]
    assert names == [stage_name(k, a) for k in ("FORWARD LOCOMOTION", "LEFT TURN",
                                                 "RIGHT TURN") for a in (1, 2)]


def test_attempts_that_all_miss_are_compared_on_one_common_set_of_scenes(tmp_path):
    p = plan(o={"target_fitness": 5.0, "validate_angle": 30.0})
    run(tmp_path / "run", p)
    with RunStore.open(tmp_path / "run", write=False) as store:
        ids = {s["name"]: s["id"] for s in store.stages()}
        first, second = ids["FORWARD LOCOMOTION"], ids["FORWARD LOCOMOTION (attempt 2)"]
        compared = {a: store.champion(i, "compared")[1] for a, i in ((1, first), (2, second))}
        picked = store.champion(first, "picked") or store.champion(second, "picked")
        best = {a: store.champion(i, "best")[1] for a, i in ((1, first), (2, second))}
    # the set: the task's own scenes and choice_draws validation draws, seeded alike for
    # both attempts (the skill's attempt-0 seed), not each attempt's own validation
    requests = choice_requests(stage_settings(p, 0, 0))
    assert len(requests) == 1 + stage_settings(p, 0, 0).choice_draws == 7
    more = choice_requests(replace(stage_settings(p, 0, 0), choice_draws=10))
    assert len(more) == 11 and [r.seed for r in more[:7]] == [r.seed for r in requests]
    assert len({r.seed for r in requests}) == len(requests)
    assert all(r.variation == (30.0, 0.0, 0.0, 0.0) for r in requests[1:])
    for a in (1, 2):
        assert compared[a].genome == best[a].genome
        again = [evaluate(best[a].genome, r).fitness for r in requests]
        assert compared[a].fitness == pytest.approx(sum(again) / len(again), abs=1e-12)
    winner = max((1, 2), key=lambda a: (compared[a].fitness, -a))
    assert picked[1].genome == best[winner].genome


def test_resume_mid_stage_gives_exactly_the_uninterrupted_result(tmp_path):
    p = plan(o={"target_fitness": None})
    whole = run(tmp_path / "whole", p)
    assert run(tmp_path / "cut", p, stop_after_generations=3) is None
    with RunStore.open(tmp_path / "cut", write=False) as store:
        assert [s["finished"] for s in store.stages()] == [True, False]
    resumed = run(tmp_path / "cut", p)
    assert resumed.status == "finished"
    assert whole.final.read_text() == resumed.final.read_text()


def test_pick_ask_pauses_offers_candidates_and_goes_on_with_the_choice(tmp_path):
    folder = tmp_path / "run"
    p = plan(o={"target_fitness": None}, pick="ask", candidates=2)
    first = run(folder, p)
    assert first.status == "paused" and first.waiting == "FORWARD LOCOMOTION"
    listing = json.loads((folder / "picks" / "forward-locomotion" / "candidates.json")
                         .read_text())
    assert [c["candidate"] for c in listing["candidates"]] == [0, 1]
    trace = json.loads((folder / "picks" / "forward-locomotion" / "trace-1.json").read_text())
    assert trace["schema"] == 1 and trace["frames"]
    with RunStore.open(folder, write=True) as store:
        with pytest.raises(Exception, match="no candidate 7"):
            pick(store, p, "FORWARD LOCOMOTION", 7)
        chosen = pick(store, p, "FORWARD LOCOMOTION", 1)
        sid = store.stages()[0]["id"]
        assert store.champion(sid, "picked")[1].index == chosen["index"]
    second = run(folder, p)
    assert second.status == "paused" and second.waiting == "LEFT TURN"


def test_a_skill_in_a_pandemonium_group_is_learned_with_the_group_in_force():
    import dataclasses

    import method_creatures as mc

    from esp.brain.compile import compile_brain
    from esp.genome.codec import genome_to_dict
    from esp.genome.sync import phenotype_refs
    from esp.genome.types import BrainNode
    from esp.method.control import drive_nodes
    from esp.method.encapsulate import encapsulate
    from esp.method.runner import PandemoniumEvaluate, stage_evaluate
    from esp.tasks.evaluate import EvalRequest, evaluate_genome

    groups = (("LEFT TURN", "RIGHT TURN"),)
    left = encapsulate(mc.with_muscles(3), "LEFT TURN", groups)
    # A RIGHT TURN candidate that leans on its rival: it drives LEFT TURN's sigma fully.
    one = BrainNode(id=left.next_id(), type="constant", params={"value": 1.0})
    sigma = left.skills[0].sigma
    brain = tuple(dataclasses.replace(n, inputs=(*n.inputs, one.id)) if n.id == sigma else n
                  for n in left.brain) + (one,)
    candidate = dataclasses.replace(left, brain=brain)
    syllabus = load_syllabus("turns")
    skill = next(k for k in syllabus.skills if k.name == "RIGHT TURN")
    fn = stage_evaluate(skill, syllabus, ())
    assert isinstance(fn, PandemoniumEvaluate)
    request = EvalRequest(task="right_turn", params={"duration": 1.0, "settle": 0.2})
    kept = encapsulate(candidate, "RIGHT TURN", groups)
    assert compile_brain(kept, *phenotype_refs(kept)).n_groups == 1
    # The stage scores the candidate exactly as the creature it would keep.
    assert fn(genome_to_dict(candidate), request) == evaluate_genome(
        kept, request, drive=drive_nodes(kept, {"RIGHT TURN": 1.0}))
    # The first skill competes in no group and is evaluated as it is.
    first = next(k for k in syllabus.skills if k.name == "FORWARD LOCOMOTION")
    assert not isinstance(stage_evaluate(first, syllabus, ()), PandemoniumEvaluate)


def test_the_strike_stage_starts_from_a_creature_whose_gait_peak_is_measured():
    from pathlib import Path

    from esp.genome.codec import genome_to_dict
    from esp.method.control import measure_gait_peak
    from esp.method.runner import _rivals, _users, _with_gait_peak, stage_settings

    plan = RunPlan(syllabus=load_syllabus("paper"))
    strike = next(i for i, k in enumerate(plan.syllabus.skills) if k.task == "strike")
    settings = stage_settings(plan, strike, 1)
    zoo = Path(__file__).resolve().parents[2] / "zoo" / "paper-s1"
    walker = load_genome(zoo / "05-move-to-light.json")  # five skills, before STRIKE
    doc = _with_gait_peak(genome_to_dict(walker), settings)
    peak = doc["gait_peak"]
    # the hardest any of its five skills presses, on STRIKE's three floors
    assert peak == measure_gait_peak(walker, settings.params_at(0))
    assert peak > 1.0
    # ... walked on for the same time whatever the stage's lead-in (GAIT_LEAD_IN)
    assert measure_gait_peak(walker, {**settings.params_at(0), "lead_in": 6.0}) == peak
    assert _with_gait_peak(doc, settings) == doc  # measured once; a resumed run keeps it
    # The paper syllabus measures the gait a strike must stand out from: MOVE TO LIGHT's,
    # STRIKE's pandemonium rival, the approach ATTACK makes.
    assert _rivals(plan.syllabus, "STRIKE") == ("MOVE TO LIGHT",)
    approach = _with_gait_peak(genome_to_dict(walker), settings, ("MOVE TO LIGHT",))
    assert 1.0 < approach["gait_peak"] <= peak
    # ... in ATTACK's scenes as well as in the dark: an approach may walk harder at a disc.
    users = _users(plan, "STRIKE")
    assert [task for task, _ in users] == ["attack"]
    at_disc = _with_gait_peak(genome_to_dict(walker), settings, ("MOVE TO LIGHT",), users)
    assert at_disc["gait_peak"] == max(approach["gait_peak"], measure_gait_peak(
        walker, settings.params_at(0), 0, ("MOVE TO LIGHT",), users))
    assert at_disc["gait_peak"] >= approach["gait_peak"]
    # ... with discs all round it, not only at ATTACK's four (esp.method.control)
    from esp.method.control import GAIT_DIRECTIONS, _every_direction
    assert _every_direction("attack", users[0][1])["directions"] == GAIT_DIRECTIONS
    assert _every_direction("strike", settings.params_at(0)) == settings.params_at(0)


def test_a_press_within_a_body_length_of_the_target_is_no_part_of_the_gait():
    from pathlib import Path

    from esp.method.control import _approach_press, drive_nodes
    from esp.tasks.evaluate import EvalRequest, prepare, run_scenario
    from esp.tasks.fight import target_scenario
    from esp.tasks.registry import get_task

    # ATTACK counts a strong press within a body length of the disc as a hit, so only
    # the approach's presses further out set the level a strike must clear.
    walker = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "paper-s1"
                         / "05-move-to-light.json")
    raw = {"duration": 4.0, "settle": 0.5}
    params = get_task("attack").parse_params(dict(raw))
    presses = {}
    for distance in (0.0, 8.0):
        scene = target_scenario(params, "disc", 0.0, distance=distance)
        _, _, _, built, brain = prepare(walker, EvalRequest(task="attack", params=raw),
                                        [scene])
        result = run_scenario(built, brain, scene,
                              drive=drive_nodes(walker, {"MOVE TO LIGHT": 1.0}))
        presses[distance] = (_approach_press(result, scene, built), result.max_floor_force)
    on_disc, far = presses[0.0], presses[8.0]
    assert on_disc[1] > 0 and on_disc[0] == 0.0  # walking on the disc all along
    assert far[0] == far[1]  # never near it: every press counts


def test_what_follows_the_arrival_at_the_target_is_no_part_of_the_gait():
    from pathlib import Path

    import numpy as np

    from esp.method.control import _approach_press, drive_nodes
    from esp.tasks.evaluate import EvalRequest, prepare, run_scenario
    from esp.tasks.fight import edge_distance, target_scenario
    from esp.tasks.light import measured
    from esp.tasks.registry import get_task

    # Walking straight on (FORWARD alone), the creature crosses a disc 2.5 m ahead and
    # walks on for several body lengths: only the presses before it first came within a
    # body length of the disc's edge count.
    walker = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "paper-s1"
                         / "05-move-to-light.json")
    raw = {"duration": 8.0, "settle": 0.5}
    scene = target_scenario(get_task("attack").parse_params(dict(raw)), "disc", 0.0,
                            distance=2.5)
    _, _, _, built, brain = prepare(walker, EvalRequest(task="attack", params=raw), [scene])
    result = run_scenario(built, brain, scene,
                          drive=drive_nodes(walker, {"FORWARD LOCOMOTION": 1.0}))
    length = float(built.plan.body_length)
    near = np.array([edge_distance(c, scene, result) <= length for c in result.com])
    start = measured(result, scene.settle)
    arrival = start + int(np.argmax(near[start:]))
    assert near[arrival] and arrival > start  # an approach, then the arrival
    assert not near[-1]  # ... and it walked on, away from the disc
    approach = _approach_press(result, scene, built)
    assert approach == max(result.floor_peak[start:arrival])
    # it pressed harder once past the disc, more than a body length from it
    assert max(result.floor_peak[arrival:][~near[arrival:]]) > approach


def test_a_stage_with_copies_starts_from_the_creature_and_from_its_copy(tmp_path):
    import dataclasses
    import sqlite3

    syllabus = load_syllabus("turns")
    right = dataclasses.replace(syllabus.skills[2], copies=("FORWARD LOCOMOTION",))
    p = RunPlan(syllabus=dataclasses.replace(syllabus, skills=syllabus.skills[:2] + (right,)),
                overrides={**TINY, "target_fitness": None})
    assert run(tmp_path / "run", p).status == "finished"
    con = sqlite3.connect(tmp_path / "run" / "run.db")
    seeds = [json.loads(g) for (g,) in con.execute(
        "select i.genome from individuals i join stages s on s.id = i.stage_id where "
        "s.name = 'RIGHT TURN' and i.generation = 0 and i.origin = 'seed' order by i.idx")]
    before = json.loads(con.execute(
        "select c.genome from champions c join stages s on s.id = c.stage_id where "
        "s.name = 'LEFT TURN' and c.kind = 'encapsulated'").fetchone()[0])
    con.close()
    assert len(seeds) == 2 and seeds[0] == before
    forward = next(k for k in before["skills"] if k["name"] == "FORWARD LOCOMOTION")
    own = [n for n in forward["nodes"] if next(
        b for b in before["brain"] if b["id"] == n)["type"] != "gate"]
    assert len(seeds[1]["brain"]) == len(before["brain"]) + len(own)


def _forward_only(target_success):
    import dataclasses

    turns = load_syllabus("turns")
    first = dataclasses.replace(turns.skills[0], target_success=target_success)
    return dataclasses.replace(turns, skills=(first,), pandemonium=())


def test_an_attempt_that_meets_its_fitness_but_fails_the_criterion_is_tried_again(tmp_path):
    from esp.method.assess import success_rate

    # Every attempt meets the fitness target 0; the random walkers of a tiny run pass
    # none of the criterion's trials (a body length per second), so asking for all of
    # them runs the second attempt, and the better share goes on.
    p = RunPlan(syllabus=_forward_only(1.0), overrides={**TINY, "target_fitness": 0.0,
                                                         "validate_friction": 0.25})
    assert run(tmp_path / "strict", p).status == "finished"
    with RunStore.open(tmp_path / "strict", write=False) as store:
        ids = {s["name"]: s["id"] for s in store.stages()}
        assert list(ids) == ["FORWARD LOCOMOTION", "FORWARD LOCOMOTION (attempt 2)"]
        checked = {n: store.champion(i, "checked")[1] for n, i in ids.items()}
        compared = {n: store.champion(i, "compared")[1] for n, i in ids.items()}
        best = {n: store.champion(i, "best")[1] for n, i in ids.items()}
        picked = [store.champion(i, "picked") for i in ids.values()]
    assert checked["FORWARD LOCOMOTION"].fitness < 1.0
    requests = choice_requests(stage_settings(p, 0, 0))
    for n in ids:
        found = [evaluate(best[n].genome, r) for r in requests]
        assert checked[n].fitness == pytest.approx(
            sum(success_rate("forward", e) for e in found) / len(found), abs=1e-12)
        assert compared[n].fitness == pytest.approx(
            sum(e.fitness for e in found) / len(found), abs=1e-12)
    winner = max(ids, key=lambda n: (checked[n].fitness, compared[n].fitness,
                                     n == "FORWARD LOCOMOTION"))
    went_on = next(c for c in picked if c is not None)[1]
    assert went_on.genome == best[winner].genome
    # Without target_success the first attempt meeting its fitness goes on at once.
    lenient = RunPlan(syllabus=_forward_only(None), overrides=p.overrides)
    run(tmp_path / "lenient", lenient)
    with RunStore.open(tmp_path / "lenient", write=False) as store:
        assert [s["name"] for s in store.stages()] == ["FORWARD LOCOMOTION"]
        assert store.champion(store.stages()[0]["id"], "checked") is None


def test_success_before_stop_evolves_on_past_a_fitness_target_met_below_the_share(tmp_path):
    import dataclasses

    from esp.errors import InputError
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    # As above, every generation meets the fitness target 0 and no champion passes the
    # criterion's trials: the attempt runs its whole budget instead of ending at once.
    strict = _forward_only(1.0)
    skill = dataclasses.replace(strict.skills[0], success_before_stop=True, attempts=1)
    syllabus = dataclasses.replace(strict, skills=(skill,))
    p = RunPlan(syllabus=syllabus, overrides={**TINY, "generations": 3, "target_fitness": 0.0,
                                              "validate_friction": 0.25})
    assert run(tmp_path / "on", p).status == "finished"
    with RunStore.open(tmp_path / "on", write=False) as store:
        (stage,) = store.stages()
        assert len(store.generations(stage["id"])) == 3
        assert store.champion(stage["id"], "checked")[1].fitness < 1.0
    doc = syllabus_to_dict(syllabus)
    assert syllabus_from_dict(doc, "x.toml").skills[0].success_before_stop is True
    assert "success_before_stop" not in syllabus_to_dict(strict)["skill"][0]
    doc["skill"][0]["success_before_stop"] = 1
    with pytest.raises(InputError, match=r"x\.toml.*success_before_stop.*true or false"):
        syllabus_from_dict(doc, "x.toml")
    doc["skill"][0]["success_before_stop"] = True
    del doc["skill"][0]["target_success"]
    with pytest.raises(InputError, match=r"x\.toml.*success_before_stop.*target_success"):
        syllabus_from_dict(doc, "x.toml")


def test_an_attempt_success_before_stop_ended_keeps_the_champion_it_accepted(tmp_path):
    import dataclasses

    # zoo/forward.json walks over a body length per second on most floors, so a champion
    # of generation 0 (it and its mutants) passes half of the common set's trials.
    zoo = Path(__file__).resolve().parents[2] / "zoo"
    start = json.loads((zoo / "forward.json").read_text())
    strict = _forward_only(0.5)
    skill = dataclasses.replace(strict.skills[0], success_before_stop=True, attempts=1,
                                hall_of_fame=3)
    p = RunPlan(syllabus=dataclasses.replace(strict, skills=(skill,)), start=start,
                overrides={**TINY, "generations": 4, "target_fitness": 0.0,
                           "validate_friction": 0.25,
                           "task_params": {"duration": 3.0, "settle": 0.5}})
    assert run(tmp_path / "kept", p).status == "finished"
    with RunStore.open(tmp_path / "kept", write=False) as store:
        (stage,) = store.stages()
        sid = stage["id"]
        assert len(store.generations(sid)) == 1  # accepted in generation 0
        assert store.champion(sid, "fame") is None
        best, picked = store.champion(sid, "best")[1], store.champion(sid, "picked")[1]
        checked = store.champion(sid, "checked")[1]
    assert picked.genome == best.genome and checked.genome == best.genome
    assert checked.fitness >= 0.5


def test_a_champion_passing_every_common_trial_ends_the_stage_below_its_fitness_target():
    from esp.method.attempts import passes_check

    asked = []

    def figures(share):
        return lambda: asked.append(share) or (0.3, share)

    # Attempts are ranked by the share first: at 1.0 none later could go on ahead.
    assert passes_check(False, 0.8, figures(1.0))
    assert not passes_check(False, 0.8, figures(20 / 21))
    assert passes_check(True, 0.8, figures(0.8))
    assert not passes_check(True, 0.8, figures(0.75))
    assert not passes_check(False, 0.8, figures(None))  # a task without a criterion
    assert passes_check(True, 0.8, figures(None))
    # Without target_success only the fitness counts, and nothing is measured.
    assert not passes_check(False, None, figures(1.0))
    assert passes_check(True, None, figures(1.0))
    assert len(asked) == 6


def test_target_success_is_a_share_of_trials():
    from esp.errors import InputError
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    doc = syllabus_to_dict(_forward_only(0.8))
    assert doc["skill"][0]["target_success"] == 0.8
    assert syllabus_from_dict(doc, "x.toml").skills[0].target_success == 0.8
    assert "target_success" not in syllabus_to_dict(_forward_only(None))["skill"][0]
    for bad in (0, 1.5, "most", True):
        doc["skill"][0]["target_success"] = bad
        with pytest.raises(InputError, match=r"x\.toml.*target_success.*share of trials"):
            syllabus_from_dict(doc, "x.toml")


def test_hall_of_fame_takes_the_champion_from_the_last_generations_bests(tmp_path,
                                                                        capsys):
    import dataclasses

    from esp.method.assess import success_rate
    from esp.method.attempts import fame_candidates

    syllabus = _forward_only(None)
    skill = dataclasses.replace(syllabus.skills[0], hall_of_fame=3, attempts=1)
    p = RunPlan(syllabus=dataclasses.replace(syllabus, skills=(skill,)),
                overrides={**TINY, "generations": 4, "target_fitness": None,
                           "validate_friction": 0.25})
    assert run(tmp_path / "fame", p).status == "finished"
    with RunStore.open(tmp_path / "fame", write=False) as store:
        (sid,) = [s["id"] for s in store.stages()]
        settings = stage_settings(p, 0, 1)
        candidates = fame_candidates(store, sid, settings, 3)
        fame = store.champion(sid, "fame")
        picked = store.champion(sid, "picked")
        loop_best = store.champion(sid, "best")
    # The loop's champion, then generations 3, 2, 1's bests, each genome once.
    assert candidates[0][1].genome == loop_best[1].genome
    assert [g for g, _ in candidates[1:]] == sorted({g for g, _ in candidates[1:]},
                                                    reverse=True)
    assert {g for g, _ in candidates[1:]} <= {1, 2, 3} and len(candidates) >= 2
    requests = choice_requests(settings)  # the attempt's own draws, not the common set
    assert requests != choice_requests(stage_settings(p, 0, 0))
    figures = []
    for _, row in candidates:
        found = [evaluate(row.genome, r) for r in requests]
        figures.append((sum(success_rate("forward", e) for e in found) / len(found),
                        sum(e.fitness for e in found) / len(found)))
    k = max(range(len(candidates)), key=lambda k: (*figures[k], -k))
    assert (fame[0], fame[1].genome) == (candidates[k][0], candidates[k][1].genome)
    assert fame[1].fitness == pytest.approx(figures[k][0], abs=1e-12)
    assert picked[1].genome == fame[1].genome  # the fame champion is the one that goes on
    from esp.cli import main

    capsys.readouterr()
    assert main(["show", str(tmp_path / "fame"), "--brief"]) == 0
    assert f"fame {fame[1].fitness:.3f} (generation {fame[0]})" in capsys.readouterr().out
    # Without the key the loop's champion goes on and no fame champion is kept.
    plain = RunPlan(syllabus=dataclasses.replace(syllabus, skills=(
        dataclasses.replace(skill, hall_of_fame=None),)), overrides=p.overrides)
    run(tmp_path / "plain", plain)
    with RunStore.open(tmp_path / "plain", write=False) as store:
        (sid,) = [s["id"] for s in store.stages()]
        assert store.champion(sid, "fame") is None
        assert store.champion(sid, "picked")[1].genome == store.champion(sid, "best")[1].genome


def test_hall_of_fame_is_a_number_of_generations():
    import dataclasses

    from esp.errors import InputError
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    syllabus = _forward_only(None)
    doc = syllabus_to_dict(dataclasses.replace(syllabus, skills=(
        dataclasses.replace(syllabus.skills[0], hall_of_fame=25),)))
    assert syllabus_from_dict(doc, "x.toml").skills[0].hall_of_fame == 25
    assert "hall_of_fame" not in syllabus_to_dict(syllabus)["skill"][0]
    for bad in (0, 2.5, "all", True):
        doc["skill"][0]["hall_of_fame"] = bad
        with pytest.raises(InputError, match=r"x\.toml.*hall_of_fame.*generations"):
            syllabus_from_dict(doc, "x.toml")


def test_restart_on_takeover_is_a_syllabus_flag_kept_with_the_learned_skill():
    import dataclasses

    import method_creatures as mc

    from esp.errors import InputError
    from esp.genome.codec import genome_from_dict, genome_to_dict
    from esp.method.runner import PandemoniumEvaluate, encapsulated_champion, stage_evaluate
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict
    from esp.tasks.evaluate import EvalRequest

    syllabus = _forward_only(None)
    skill = dataclasses.replace(syllabus.skills[0], restart_on_takeover=True)
    doc = syllabus_to_dict(dataclasses.replace(syllabus, skills=(skill,)))
    assert syllabus_from_dict(doc, "x.toml").skills[0].restart_on_takeover is True
    assert "restart_on_takeover" not in syllabus_to_dict(syllabus)["skill"][0]
    doc["skill"][0]["restart_on_takeover"] = "yes"
    with pytest.raises(InputError, match=r"x\.toml.*restart_on_takeover.*true or false"):
        syllabus_from_dict(doc, "x.toml")
    # learned encapsulated, so the restart is in force while the skill evolves
    evaluate_fn = stage_evaluate(skill, syllabus, ())
    assert isinstance(evaluate_fn, PandemoniumEvaluate) and evaluate_fn.restart_on_takeover
    assert not isinstance(stage_evaluate(syllabus.skills[0], syllabus, ()), PandemoniumEvaluate)
    # recorded with the skill, through the genome file and back; left out when off
    request = EvalRequest(task="forward", params={"duration": 1.0}, seed=0)
    doc_in = genome_to_dict(mc.evolved())
    on = encapsulated_champion(doc_in, skill, syllabus, request)
    off = encapsulated_champion(doc_in, syllabus.skills[0], syllabus, request)
    assert genome_from_dict(genome_to_dict(on)).skills[-1].restart_on_takeover is True
    assert "restart_on_takeover" not in genome_to_dict(off)["skills"][-1]
    bad = genome_to_dict(on)
    bad["skills"][-1]["restart_on_takeover"] = 1
    with pytest.raises(InputError, match=r"skills\[0\]\.restart_on_takeover"):
        genome_from_dict(bad, "g.json")


def _chooser(uses, **skill):
    """zoo/turns.json's syllabus with a fourth skill that only chooses between `uses`."""
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    doc = syllabus_to_dict(load_syllabus("turns"))
    doc["skill"].append({"name": "CHOOSE", "task": "left_turn", "uses": list(uses),
                         "target_success": 1.0, "success_before_stop": True,
                         "ceiling_check": True, "attempts": 2,
                         "allow": {"muscles": False, "muscle_sigmas": False}, **skill})
    return syllabus_from_dict(doc, "choose.toml")


def _turns_start():
    zoo = Path(__file__).resolve().parents[2] / "zoo"
    return json.loads((zoo / "turns.json").read_text())


CHOOSE = {**TINY, "generations": 3, "target_fitness": 0.0, "validate_friction": 0.25,
          "task_params": {"duration": 6.0, "settle": 0.2}}


def test_ceiling_check_asks_no_more_than_the_used_skills_pass_alone(tmp_path):
    from esp.method.assess import CRITERIA
    from esp.method.control import evaluate_driven
    from esp.method.runner import stage_target_success

    # Within 6 s zoo/turns.json's LEFT TURN makes a quarter turn on some of the common
    # set's floors, its FORWARD LOCOMOTION on none: asking all of them would be asking
    # more than any choice between the two can do.
    p = RunPlan(syllabus=_chooser(["FORWARD LOCOMOTION", "LEFT TURN"]), start=_turns_start(),
                overrides=CHOOSE)
    assert run(tmp_path / "run", p).status == "finished"
    start = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "turns.json")
    test = CRITERIA["left_turn"].test
    shares = []
    for request in choice_requests(stage_settings(p, 3, 0)):
        scenes = [[test(i) for i in evaluate_driven(start, request, {u: 1.0})
                   .details["scenarios"]] for u in ("FORWARD LOCOMOTION", "LEFT TURN")]
        shares.append(sum(any(s) for s in zip(*scenes, strict=True)) / len(scenes[0]))
    expected = sum(shares) / len(shares)
    assert 0.0 < expected < 1.0
    with RunStore.open(tmp_path / "run", write=True) as store:
        ids = {s["name"]: s["id"] for s in store.stages()}
        ceiling = store.champion(ids["CHOOSE"], "ceiling")[1]
        assert ceiling.fitness == pytest.approx(expected, abs=1e-12)
        assert ceiling.genome == p.start
        checked = store.champion(ids["CHOOSE"], "checked")[1].fitness
        # the second attempt ran exactly when the first's champion fell short of it
        assert ("CHOOSE (attempt 2)" in ids) == (checked < ceiling.fitness)
        # measured once: a resumed run reads the figure back
        store.set_champion(ids["CHOOSE"], "ceiling", 0, -1, p.start, 0.125)
        assert stage_target_success(store, p, 3, p.start, SerialExecutor()) == 0.125


def test_a_chooser_whose_skills_pass_nothing_alone_is_accepted_at_once(tmp_path):
    # FORWARD LOCOMOTION alone never turns: its ceiling is 0, so the first champion meets
    # the check, where target_success 1.0 alone would evolve all 3 generations, twice.
    p = RunPlan(syllabus=_chooser(["FORWARD LOCOMOTION"]), start=_turns_start(),
                overrides=CHOOSE)
    assert run(tmp_path / "run", p).status == "finished"
    with RunStore.open(tmp_path / "run", write=False) as store:
        (stage,) = [s for s in store.stages() if s["name"].startswith("CHOOSE")]
        assert store.champion(stage["id"], "ceiling")[1].fitness == 0.0
        assert len(store.generations(stage["id"])) == 1


def test_ceiling_check_needs_a_skill_that_only_chooses():
    from esp.errors import InputError
    from esp.method.syllabus import syllabus_from_dict, syllabus_to_dict

    doc = syllabus_to_dict(_chooser(["LEFT TURN"]))
    assert doc["skill"][3]["ceiling_check"] is True
    assert syllabus_from_dict(doc, "x.toml").skills[3].ceiling_check is True
    assert "ceiling_check" not in doc["skill"][2]
    for key, value, reason in (("ceiling_check", 1, "true or false"),
                               ("uses", [], "the skills it uses"),
                               ("target_success", None, "target_success"),
                               ("allow", {"muscles": True, "muscle_sigmas": False},
                                "allow.muscles = false"),
                               ("allow", {"muscles": False}, "muscle_sigmas")):
        bad = json.loads(json.dumps(doc))
        bad["skill"][3][key] = value
        if value is None:
            del bad["skill"][3][key]
            bad["skill"][3]["success_before_stop"] = False
        if key == "uses":  # a skill using nothing needs its muscles to act at all
            bad["skill"][3]["allow"] = {"muscles": True, "muscle_sigmas": False}
        with pytest.raises(InputError, match=rf"x\.toml.*CHOOSE.*ceiling_check.*{reason}"):
            syllabus_from_dict(bad, "x.toml")


def test_a_begun_stage_not_yet_picked_may_turn_its_ceiling_check_on(tmp_path):
    import dataclasses

    from esp.errors import InputError
    from esp.method.amend import amend_plan

    on = _chooser(["FORWARD LOCOMOTION", "LEFT TURN"])
    off = dataclasses.replace(on, skills=on.skills[:3] + (
        dataclasses.replace(on.skills[3], ceiling_check=False),))
    p = RunPlan(syllabus=off, start=_turns_start(), overrides=CHOOSE)
    assert run(tmp_path / "run", p, stop_after_generations=1) is None  # CHOOSE begun
    with RunStore.open(tmp_path / "run", write=True) as store:
        assert amend_plan(p, on, store).syllabus.skills[3].ceiling_check is True
        with pytest.raises(InputError, match="may only turn ceiling_check on"):
            amend_plan(dataclasses.replace(p, syllabus=on), off, store)
        (stage,) = store.stages()
        best = store.champion(stage["id"], "best")[1]
        store.set_champion(stage["id"], "picked", 0, best.index, best.genome, best.fitness)
        with pytest.raises(InputError, match="may only turn ceiling_check on"):
            amend_plan(p, on, store)
