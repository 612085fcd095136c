"""TURN TO LIGHT, MOVE TO LIGHT, TURN FROM LIGHT (sections 4.4, 4.5, 4.8) and STRIKE
(4.6): formulas by hand, scenes placed from the locomotion direction, and the
hand-designed light seeker (zoo/light_seeker.json) scored for what it really does."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import creatures
import numpy as np
import pytest

from esp.body.express import express
from esp.errors import InputError
from esp.genome.codec import load_genome
from esp.method.control import evaluate_driven
from esp.tasks.evaluate import EvalRequest, evaluate_genome
from esp.tasks.light import (
    FROM_ANGLES,
    MOVE_ANGLES,
    TO_ANGLES,
    TurnLightParams,
    aim_score,
    face_locomotion,
    light_scenarios,
    move_fitness,
    start_heading,
)
from esp.tasks.registry import get_task
from esp.tasks.strike import StrikeParams, strike_fitness
from esp.tasks.turning import keep_factor

SEEKER = load_genome(Path(__file__).parents[2] / "zoo" / "light_seeker.json")


def test_scenario_counts_are_the_papers():
    assert len(TO_ANGLES) == 4 and len(MOVE_ANGLES) == 5 and len(FROM_ANGLES) == 13
    # TURN FROM LIGHT: denser near the front
    near = [a for a in FROM_ANGLES if abs(a) <= 35]
    assert len(near) == 7


def test_aim_score_by_hand():
    assert aim_score(np.array([1.0, 0.5, 0.0, 0.0])) == pytest.approx((0 + 0.5 + 1 + 1) / 4)
    assert aim_score(np.array([1.0, 1.0, 1.0])) == 0.0  # never turned
    assert aim_score(np.array([-1.0, -2.0, -3.0])) == pytest.approx((0 - 1 - 1) / 3)


def test_move_fitness_by_hand():
    assert move_fitness(3.0, 1.0, 0.0, 0.5) == pytest.approx(2.0 / 2.5)
    assert move_fitness(3.0, 0.2, 0.0, 0.5) == 1.0  # within one body length: caught
    assert move_fitness(3.0, 1.0, 1.0, 0.5) == pytest.approx(1.0 / 2.5)  # twin's gain off
    assert move_fitness(3.0, 3.5, 0.0, 0.5) == 0.0


def test_strike_fitness_by_hand():
    assert strike_fitness(5.0, 1.0, 4.0) == 1.0
    assert strike_fitness(3.0, 1.0, 4.0) == pytest.approx(0.5)
    assert strike_fitness(3.0, 2.0, 4.0) == pytest.approx(0.25)  # the twin's fall is off
    assert strike_fitness(0.9, 0.0, 4.0) == 0.0  # standing still
    # a creature whose gaits press 5 body weights: full marks at 5 + 4, credit from 1
    assert strike_fitness(9.0, 1.0, 4.0, gait=5.0) == 1.0
    assert strike_fitness(5.0, 1.0, 4.0, gait=5.0) == pytest.approx(0.5)
    assert strike_fitness(3.0, 1.0, 4.0, gait=0.5) == pytest.approx(0.5)  # a light step


def test_lights_are_placed_from_the_locomotion_direction():
    params = TurnLightParams(distance=2.0)
    genome = dataclasses.replace(SEEKER, locomotion_direction=(0.0, 1.0))
    plan = express(genome)
    (sc,) = face_locomotion(light_scenarios(params, [0.0]), genome, plan)
    x, y, _ = sc.scene.lights[0].position
    # straight ahead along the root's +y, i.e. 90 degrees from its x heading
    assert math.atan2(y, x) == pytest.approx(start_heading(plan) + math.pi / 2)
    assert math.hypot(x, y) == pytest.approx(2.0)
    assert sc.info["locomotion"] == pytest.approx(math.pi / 2)


def test_the_scene_is_laid_out_again_from_where_the_creature_faces_at_measurement():
    # zoo/turns spinning with LEFT TURN through its settle: wherever it ends up facing,
    # at the first measured frame each light (and ATTACK's disc) lies at its relative
    # angle and distance from the locomotion heading and the centre of mass.
    from esp.method.control import drive_nodes
    from esp.tasks.evaluate import prepare, run_scenario
    from esp.tasks.fight import FightParams, target_scenario
    from esp.tasks.light import heading_errors, measured, target_xy

    walker = load_genome(Path(__file__).parents[2] / "zoo" / "turns.json")
    params = TurnLightParams(distance=2.0, settle=1.5, duration=0.5)
    scenes = light_scenarios(params, [0.0, 90.0, -135.0])
    scenes.append(target_scenario(FightParams(settle=1.5, duration=0.5), "disc", 60.0,
                                  distance=2.0))
    _, _, _, built, brain = prepare(walker, EvalRequest(task="turn_to_light", params={}))
    spin = drive_nodes(walker, {"LEFT TURN": 1.0})
    for sc, angle in zip(face_locomotion(scenes, walker, express(walker)),
                         (0.0, 90.0, -135.0, 60.0), strict=True):
        result = run_scenario(built, brain, sc, drive=spin)
        assert abs(result.scene_turn) > math.radians(20)  # it did turn while settling
        start = measured(result, sc.settle)
        assert math.degrees(heading_errors(result, sc)[0]) == pytest.approx(angle, abs=1.0)
        source = (target_xy(result, sc) if sc.scene.targets
                  else result.light_positions[start][0][:2])
        gap = np.hypot(*(np.asarray(source) - np.asarray(result.com[start][:2])))
        assert gap == pytest.approx(2.0, abs=0.05)


def test_the_light_seeker_turns_to_the_light_only_when_its_skill_is_on():
    request = EvalRequest(task="turn_to_light", params={"duration": 4.0, "distance": 2.0})
    on = evaluate_driven(SEEKER, request, {"seek_light": 1.0})
    off = evaluate_driven(SEEKER, request, {"seek_light": 0.0})
    assert on.failure is None and off.failure is None
    assert off.fitness == 0.0
    assert on.fitness > 0.02
    by = {s["scenario"]: s for s in on.details["scenarios"]}
    assert by["light +45 deg 2 m"]["final_error_deg"] < by["light +45 deg 2 m"][
        "initial_error_deg"]


def test_turning_towards_the_light_is_the_wrong_way_for_turn_from_light():
    request = EvalRequest(task="turn_from_light", params={"duration": 3.0, "distance": 2.0})
    ev = evaluate_genome(SEEKER, request)
    by = {s["scenario"]: s for s in ev.details["scenarios"]}
    side = by["light +55 deg 2 m"]
    assert side["wrong_turn"] > 0.0 and side["score"] == 0.0


def test_a_flapping_paddle_strikes_the_ground_but_a_toppling_pole_does_not():
    flap = evaluate_genome(creatures.paddler(), EvalRequest(task="strike",
                                                            params={"duration": 2.0}))
    # its paddle's blows (averaged over 50 ms) press a little over its weight, every part
    (figures,) = flap.details["scenarios"]
    assert flap.fitness > 0.0 and len(figures["blows_body_weights"]) == 3
    assert min(figures["blows_body_weights"]) > figures["passive_body_weights"]
    fall = evaluate_genome(creatures.tall_pole(), EvalRequest(
        task="strike", params={"duration": 2.0, "settle": 0.0}))
    figures = fall.details["scenarios"][0]
    assert figures["peak_body_weights"] > 2.0  # a hard landing, but the twins land as hard
    assert fall.fitness == 0.0


def test_a_strike_earns_less_from_a_creature_whose_gaits_already_press_as_hard():
    import dataclasses

    request = EvalRequest(task="strike", params={"duration": 2.0})
    flap = evaluate_genome(creatures.paddler(), request)
    weakest = flap.details["scenarios"][0]["weakest_blow_body_weights"]
    # the same blows from a creature that already walks that hard are no strike
    # the same blows from a creature that already walks that hard earn less
    walker = dataclasses.replace(creatures.paddler(), gait_peak=weakest)
    again = evaluate_genome(walker, request)
    figures = again.details["scenarios"][0]
    assert 0.0 < again.fitness < flap.fitness and figures["gait_body_weights"] == weakest
    assert again.fitness == pytest.approx(strike_fitness(
        weakest, figures["passive_body_weights"], StrikeParams().full_strike, weakest))


def test_drift_tolerance_pays_a_strike_on_the_spot_not_a_bounding_gait():
    # zoo/forward's gait presses the floor in every part, so STRIKE pays it, but it
    # travels: with drift_tolerance its score is scaled by how far, in body lengths.
    walker = load_genome(Path(__file__).parents[2] / "zoo" / "forward.json")

    def run(tolerance):
        ev = evaluate_genome(walker, EvalRequest(task="strike", params={
            "duration": 3.0, "drift_tolerance": tolerance}))
        assert ev.failure is None, ev.failure
        return ev.details["scenarios"][0]

    free, kept = run(0.0), run(0.5)
    assert free["score"] > 0.1 and free["drift_body_lengths"] > 1.0
    assert kept["score"] == pytest.approx(free["score"] * keep_factor(
        free["drift_body_lengths"], 0.5))
    assert kept["score"] < 0.25 * free["score"]


def test_blow_tolerance_pays_a_blow_where_the_strike_began():
    # seed 4's STRIKE lands its blow away from where it starts; the paddler has no blow
    # ATTACK would count, so its reach is its whole travel.
    from esp.method.control import evaluate_driven

    striker = load_genome(Path(__file__).parents[2] / "zoo" / "seed4-fight" / "06-strike.json")

    def run(genome, tolerance, drive=None):
        request = EvalRequest(task="strike", params={"duration": 3.0, "blows": 1,
                                                     "blow_tolerance": tolerance})
        ev = (evaluate_driven(genome, request, drive) if drive
              else evaluate_genome(genome, request))
        assert ev.failure is None, ev.failure
        return ev.details["scenarios"][0]

    free, kept = run(striker, 0.0, {"STRIKE": 1.0}), run(striker, 0.5, {"STRIKE": 1.0})
    assert free["score"] > 0.5 and free["blow_reach_body_lengths"] > 0.0
    assert kept["blow_reach_body_lengths"] == free["blow_reach_body_lengths"]
    assert kept["score"] == pytest.approx(free["score"] * keep_factor(
        free["blow_reach_body_lengths"], 0.5))
    none = run(creatures.paddler(), 0.5)
    assert none["blow_reach_body_lengths"] == none["drift_body_lengths"]


def test_prompt_tolerance_pays_a_blow_by_how_soon_it_comes():
    striker = load_genome(Path(__file__).parents[2] / "zoo" / "seed4-fight" / "06-strike.json")

    def run(tolerance):
        request = EvalRequest(task="strike", params={"duration": 3.0, "blows": 1,
                                                     "prompt_tolerance": tolerance})
        ev = evaluate_driven(striker, request, {"STRIKE": 1.0})
        assert ev.failure is None, ev.failure
        return ev.details["scenarios"][0]

    free, prompt, patient = run(0.0), run(0.3), run(1e6)
    assert free["prompt_delay_s"] is None and patient["score"] == pytest.approx(
        free["score"])
    # the hardest blow, paid for its delay, is one of the moments the best is taken over
    hardest_delay = patient["prompt_delay_s"]
    assert 0.0 < hardest_delay < 3.0
    assert free["score"] * keep_factor(hardest_delay, 0.3) <= prompt["score"] + 1e-12
    assert prompt["score"] < free["score"]
    with pytest.raises(InputError, match="prompt_tolerance"):  # three blows: which one?
        get_task("strike").parse_params({"prompt_tolerance": 1.0})


def test_move_to_light_includes_a_light_that_moves_and_stops():
    ev = evaluate_genome(SEEKER, EvalRequest(task="move_to_light",
                                             params={"duration": 2.0, "stop_after": 1.0}))
    names = [s["scenario"] for s in ev.details["scenarios"]]
    assert len(names) == 6 and names[-1].startswith("moving light")


def test_move_to_light_spreads_its_lights_over_distances_mirror_angles_opposite():
    from esp.tasks.light import MoveLightParams, MoveToLight

    rng = np.random.default_rng(0)
    spread = MoveToLight().scenarios(MoveLightParams(distance_spread=0.2, moving=0.0), rng)
    got = {s.info["angle"]: s.info["distance"] for s in spread}
    assert got == pytest.approx({0.0: 2.5, 72.0: 2.0, -72.0: 3.0, 144.0: 3.0, -144.0: 2.0})
    for s in spread:  # the light really is there
        assert np.hypot(*s.scene.lights[0].position[:2]) == pytest.approx(s.info["distance"])
    plain = MoveToLight().scenarios(MoveLightParams(moving=0.0), rng)
    assert {s.info["distance"] for s in plain} == {2.5}


def test_move_to_light_pays_half_for_the_approach_made_by_reach_by():
    # zoo/turns walking straight on (FORWARD LOCOMOTION alone, 1.4 m/s) towards a light
    # 6 m ahead: at half time it is further away than at the end.
    walker = load_genome(Path(__file__).parents[2] / "zoo" / "turns.json")
    catch = express(walker).body_length

    def run(reach_by):
        ev = evaluate_driven(walker, EvalRequest(task="move_to_light", params={
            "duration": 4.0, "moving": 0.0, "distance": 6.0, "reach_by": reach_by}),
            {"FORWARD LOCOMOTION": 1.0})
        return ev.fitness, ev.details["scenarios"]

    end_only, scenes = run(1.0)
    early, scenes_early = run(0.5)
    for s in scenes:  # reach_by 1: the end counted twice, the old formula
        assert s["reach_by_body_lengths"] == pytest.approx(s["final_body_lengths"])
        assert s["score"] == pytest.approx(move_fitness(
            s["start_distance"], s["final_distance"], s["passive_gain"], catch))
    for s in scenes_early:
        by = s["reach_by_body_lengths"] * catch
        assert s["score"] == pytest.approx(0.5 * (
            move_fitness(s["start_distance"], by, s["passive_gain"], catch)
            + move_fitness(s["start_distance"], s["final_distance"], s["passive_gain"], catch)))
    ahead, ahead_early = scenes[0], scenes_early[0]
    assert ahead["final_distance"] < 0.5 * ahead["start_distance"]  # it walks at the light
    assert 0.0 < ahead_early["score"] < ahead["score"]


def test_max_press_scales_a_heavy_footed_approach_by_its_hardest_step():
    # zoo/turns walking on towards a light 4 m ahead: its steps press more than 1.2 body
    # weights, so max_press 1.2 scales each score by 1.2 / peak; a cap above the peak
    # changes nothing.
    walker = load_genome(Path(__file__).parents[2] / "zoo" / "turns.json")

    def run(max_press):
        return evaluate_driven(walker, EvalRequest(task="move_to_light", params={
            "duration": 4.0, "moving": 0.0, "distance": 4.0, "max_press": max_press}),
            {"FORWARD LOCOMOTION": 1.0}).details["scenarios"]

    plain, soft = run(0.0), run(1.2)
    loose = run(max(s["peak_body_weights"] for s in plain) + 0.1)
    assert plain[0]["score"] > 0 and plain[0]["peak_body_weights"] > 1.2
    for p, s, lo in zip(plain, soft, loose, strict=True):
        assert s["peak_body_weights"] == p["peak_body_weights"]
        scale = min(1.0, 1.2 / p["peak_body_weights"])
        assert s["score"] == pytest.approx(p["score"] * scale)
        assert lo["score"] == p["score"]


def test_a_single_blow_is_no_strike_the_weakest_part_counts():
    from types import SimpleNamespace

    from esp.tasks.strike import part_peaks

    times = np.arange(0.0, 3.5, 0.05)
    force = np.full_like(times, 10.0)
    force[(times > 0.7) & (times < 0.8)] = 60.0  # one blow, early in the measured period
    once = SimpleNamespace(times=times, floor_peak=force)
    assert part_peaks(once, 0.5, 3).tolist() == [60.0, 10.0, 10.0]
    force[(times > 1.7) & (times < 1.8)] = 50.0
    force[(times > 2.9) & (times < 3.0)] = 55.0
    assert part_peaks(once, 0.5, 3).tolist() == [60.0, 50.0, 55.0]


def test_a_lead_in_walks_with_forward_locomotion_alone_then_strikes_with_it_free():
    from esp.method.assess import heldout_scenarios
    from esp.method.control import drive_nodes
    from esp.method.encapsulate import sigma_of as sigma_id
    from esp.tasks.evaluate import prepare, run_scenario

    creature = load_genome(Path(__file__).parents[2] / "zoo" / "paper-s3" / "06-strike.json")
    params = {"duration": 1.0, "settle": 0.5, "friction_spread": 0.4, "lead_in": 0.6}
    request = EvalRequest(task="strike", params=params)
    task, parsed, scenarios, built, brain = prepare(creature, request)
    assert [round(s.settle, 3) for s in scenarios] == [1.1, 1.3, 1.5]  # 0.6 (1 + k / 3)
    assert "walked 0.80 s" in scenarios[1].name
    sigma = {k.name: brain.row(k.sigma) for k in creature.skills}
    result = run_scenario(built, brain, scenarios[0], drive=drive_nodes(creature,
                                                                          {"STRIKE": 1.0}))
    walking, striking = result.times < 1.1 - 1e-9, result.times > 1.1 + 1e-9
    out = result.outputs
    assert np.all(out[walking, sigma["FORWARD LOCOMOTION"]] == 1.0)
    assert np.all(out[walking][:, [sigma[n] for n in sigma if n != "FORWARD LOCOMOTION"]]
                  == 0.0)
    assert np.all(out[striking, sigma["STRIKE"]] == 1.0)
    # once measured, FORWARD LOCOMOTION runs free as in ATTACK: its sigma node sums what
    # feeds it (this STRIKE wires into it), it is no longer held
    fl = next(n for n in creature.brain if n.id == sigma_id(creature, "FORWARD LOCOMOTION"))
    fed = np.clip(out[striking][:, [brain.row(i) for i in fl.inputs]].sum(axis=1), 0.0, 1.0)
    assert np.allclose(out[striking, sigma["FORWARD LOCOMOTION"]], fed)
    assert out[striking, sigma["FORWARD LOCOMOTION"]].max() > 0.0
    # it walked: the centre of mass moved further than standing through the settle does
    start = int(np.flatnonzero(result.times >= 0.5)[0])
    assert np.hypot(*(result.com[~striking][-1, :2] - result.com[start, :2])) > 0.05
    # its slack twin walks the same way, then goes limp
    from esp.tasks.twins import slack_twin

    twin = slack_twin(creature, request, scenarios[0], built, brain, run_scenario)
    assert np.array_equal(twin.com[walking], result.com[walking])
    assert np.all(twin.controls[striking] == 0.0) and twin.controls[walking].any()
    # held-out walks fall between and beyond the trained ones
    held = heldout_scenarios("strike", parsed, 1)
    assert [round(s.settle - 0.5, 3) for s in held] == [0.675, 0.825, 0.975, 1.125,
                                                        2.5, 4.5, 6.5, 8.5]  # and long walks
    # a creature without FORWARD LOCOMOTION has no walk: its caller's drive holds throughout
    stand = task.adapt(parsed, scenarios, creatures.paddler(), None)
    assert all(s.settle_drive is None for s in stand)
    assert evaluate_genome(creatures.paddler(), request).failure is None


def test_a_lead_in_can_walk_with_move_to_light_towards_a_light():
    from esp.method.assess import heldout_scenarios
    from esp.method.control import drive_nodes
    from esp.tasks.evaluate import prepare, run_scenario
    from esp.tasks.light import locomotion_angle, wrap
    from esp.tasks.strike import lead_drive, skills_driven_by

    creature = load_genome(Path(__file__).parents[2] / "zoo" / "paper-s1" / "06-strike.json")
    assert skills_driven_by(creature, "MOVE TO LIGHT") == {
        "FORWARD LOCOMOTION", "LEFT TURN", "RIGHT TURN", "TURN TO LIGHT"}
    assert skills_driven_by(creature, "FORWARD LOCOMOTION") == set()
    sigma_ids = {k.name: k.sigma for k in creature.skills}
    # the walk holds MOVE TO LIGHT on and STRIKE off; what MOVE TO LIGHT drives runs free
    assert lead_drive(creature, "MOVE TO LIGHT") == {sigma_ids["MOVE TO LIGHT"]: 1.0,
                                                     sigma_ids["STRIKE"]: 0.0}
    params = {"duration": 1.0, "settle": 0.5, "friction_spread": 0.4, "lead_in": 0.6,
              "lead_light": 2.5}
    task, parsed, scenarios, built, brain = prepare(creature, EvalRequest(task="strike",
                                                                         params=params))
    plan = express(creature)
    heading = start_heading(plan, creature.locomotion_axis or 0) + locomotion_angle(creature)
    angles = []
    for sc in scenarios:
        (light,) = sc.scene.lights
        x, y, z = light.position
        assert math.hypot(x, y) == pytest.approx(2.5) and z == pytest.approx(0.021)
        angles.append(round(math.degrees(wrap(math.atan2(y, x) - heading))))
    assert angles == [0, 120, -120]
    result = run_scenario(built, brain, scenarios[0], drive=drive_nodes(creature,
                                                                          {"STRIKE": 1.0}))
    walking, striking = result.times < 1.1 - 1e-9, result.times > 1.1 + 1e-9
    sigma = {name: brain.row(i) for name, i in sigma_ids.items()}
    out = result.outputs
    assert np.all(out[walking, sigma["MOVE TO LIGHT"]] == 1.0)
    assert np.all(out[walking, sigma["STRIKE"]] == 0.0)
    assert len(set(np.round(out[walking, sigma["FORWARD LOCOMOTION"]], 6))) > 1  # free
    assert np.all(out[striking, sigma["STRIKE"]] == 1.0)
    # held out: lights between the trained directions, after short and long walks
    held = heldout_scenarios("strike", parsed, 1)
    assert len(held) == 8 and all(len(s.scene.lights) == 1 for s in held)
    assert [s.info["angle"] for s in held[:4]] == [45.0, 135.0, 225.0, 315.0]


def test_a_lead_in_can_walk_to_a_disc_that_carries_its_light():
    # lead_disc: ATTACK's own target instead of a free light, at the same place and
    # height, so up to the first touch the creature sees and does exactly the same.
    from esp.method.assess import heldout_scenarios
    from esp.tasks.evaluate import prepare, run_scenario

    creature = load_genome(Path(__file__).parents[2] / "zoo" / "seed4-fight" / "06-strike.json")
    params = {"duration": 1.0, "settle": 0.5, "friction_spread": 0.4, "lead_in": 2.0,
              "lead_light": 0.8}
    runs = {}
    for disc in (0.0, 1.0):
        _, parsed, scenarios, built, brain = prepare(
            creature, EvalRequest(task="strike", params={**params, "lead_disc": disc}))
        runs[disc] = scenarios, run_scenario(built, brain, scenarios[0])
    (lit, free), (held, on_disc) = runs[0.0], runs[1.0]
    for a, b in zip(lit, held, strict=True):
        (light,), (target,) = a.scene.lights, b.scene.targets
        assert b.scene.lights == () and target.kind == "disc" and not target.lethal
        assert target.position == pytest.approx(light.position[:2])
        assert target.disc_heights()[0] == pytest.approx(light.position[2])
    touch = int(on_disc.target_touch[0])
    assert touch > 0  # the 0.8 m walk reaches the disc
    frames = int(np.searchsorted(on_disc.times, touch * on_disc.timestep))
    assert frames > 10
    assert np.array_equal(free.receptor_signals[:frames], on_disc.receptor_signals[:frames])
    assert np.array_equal(free.com[:frames], on_disc.com[:frames])
    held_out = heldout_scenarios("strike", parsed, 1)
    assert all(len(s.scene.targets) == 1 and not s.scene.lights for s in held_out)


def test_a_lead_in_can_end_where_the_walk_arrives_at_its_light():
    # lead_arrive: the strike takes over once MOVE TO LIGHT has brought the centre of
    # mass within that many body lengths of the light, and is measured from there.
    from esp.method.control import drive_nodes
    from esp.tasks.evaluate import prepare, run_scenario
    from esp.tasks.registry import body_weight

    creature = load_genome(Path(__file__).parents[2] / "zoo" / "seed4-fight" / "06-strike.json")
    params = {"duration": 1.0, "settle": 0.5, "friction_spread": 0.4, "lead_in": 6.0, "blows": 1,
              "lead_light": 0.8}
    drive = drive_nodes(creature, {"STRIKE": 1.0})
    runs = {}
    for arrive in (0.0, 0.5):
        _, _, scenarios, built, brain = prepare(
            creature, EvalRequest(task="strike", params={**params, "lead_arrive": arrive}))
        runs[arrive] = scenarios[0], run_scenario(built, brain, scenarios[0], drive=drive)
    (walked, whole), (arriving, arrived) = runs[0.0], runs[0.5]
    length = float(built.plan.body_length)
    assert walked.settle_until is None and whole.arrived_step is None
    assert arriving.settle_until.radius == pytest.approx(0.5 * length)
    assert arrived.arrived_step is not None
    start = arrived.arrived_step * arrived.timestep
    assert params["settle"] < start < arriving.settle - 1.0  # well before the walk's end
    light = np.asarray(arriving.scene.lights[0].position[:2])
    gap = np.hypot(*(arrived.com[:, :2] - light).T)
    before = arrived.times < start - 0.1
    assert gap[before].min() > 0.5 * length  # not there a chunk earlier
    assert np.hypot(*(arrived.settled_com[:2] - light)) <= 0.5 * length
    # the same walk up to the arrival, then `duration` measured seconds from it
    frames = int(np.searchsorted(arrived.times, start))
    assert np.array_equal(whole.com[:frames], arrived.com[:frames])
    assert arrived.times[-1] == pytest.approx(whole.times[-1] - arriving.settle + start)
    strike = brain.row(next(k.sigma for k in creature.skills if k.name == "STRIKE"))
    assert np.all(arrived.outputs[arrived.times > start + 1e-9, strike] == 1.0)
    assert np.all(arrived.outputs[: frames - 1, strike] == 0.0)
    # scored from the arrival on: the hardest press since then, not since `settle`
    task, parsed = get_task("strike"), get_task("strike").parse_params(
        {**params, "lead_arrive": 0.5})
    _, detail = task.score(parsed, arriving, arrived, built)
    pressed = arrived.floor_peak[arrived.times >= start - 1e-9].max() / body_weight(built)
    assert detail["blows_body_weights"] == [pytest.approx(pressed)] and pressed > 0.5
    # blow_at_light: the blow's reach is measured from the light, not from the takeover
    aimed = task.parse_params({**params, "lead_arrive": 0.5, "blow_tolerance": 1.0,
                               "blow_at_light": 1.0})
    fitness, at_light = task.score(aimed, arriving, arrived, built)
    landed = arrived.impact_com if arrived.impact_step is not None else arrived.com[-1]
    assert at_light["blow_reach_body_lengths"] == pytest.approx(
        np.hypot(*(np.asarray(landed[:2]) - light)) / length)
    assert at_light["blow_reach_body_lengths"] != pytest.approx(
        detail["blow_reach_body_lengths"])
    with pytest.raises(InputError, match="blow_at_light"):
        task.parse_params({**params, "blow_at_light": 1.0})
    with pytest.raises(InputError, match="lead_arrive"):
        get_task("strike").parse_params({"lead_in": 1.0, "lead_arrive": 0.5})
