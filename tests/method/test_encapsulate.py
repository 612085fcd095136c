"""Encapsulation (paper section 3.2, figure 6) on evolved and random brains: sigma at 1
reproduces the skill bit for bit (the inserted nodes add no latency), sigma at 0
silences it, and no genome operator ever alters a locked part."""

from __future__ import annotations

import dataclasses
import math

import method_creatures as mc
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from esp.brain.compile import compile_brain
from esp.brain.reference import ReferenceBrain
from esp.errors import InputError
from esp.genome.codec import validate
from esp.genome.crossover import crossover, graft
from esp.genome.limits import DEFAULT_LIMITS, grown_brain_nodes
from esp.genome.mutate import (
    EYE_PAIR_ELEVATION,
    MutationRates,
    Permissions,
    locked_parts,
    mutate,
    op_add_node,
)
from esp.genome.random import random_genome
from esp.genome.sync import phenotype_refs
from esp.method.encapsulate import encapsulate, gate_ids
from esp.method.runner import permissions
from esp.method.syllabus import load_syllabus
from esp.tasks.evaluate import EvalRequest, prepare, run_scenario

GENOMES = [("evolved", mc.evolved), ("random-3", lambda: mc.with_muscles(3)),
           ("random-11", lambda: mc.with_muscles(11)), ("random-42", lambda: mc.with_muscles(42))]


def controls_open_loop(genome, steps, seed, drive=None):
    """Muscle controls per step for a fixed random sensor stream (no physics)."""
    muscles, receptors = phenotype_refs(genome)
    spec = compile_brain(genome, muscles, receptors)
    brain = ReferenceBrain(spec, 0.005)
    rng = np.random.default_rng(seed)
    overrides = {spec.row(k): v for k, v in (drive or {}).items()}
    out = []
    for t in range(steps):
        brain.step(t, rng.random(len(muscles)), rng.random(len(receptors)), overrides)
        out.append(brain.controls())
    return np.array(out)


@pytest.mark.parametrize("name,make", GENOMES)
def test_sigma_at_one_gives_exactly_the_same_muscle_signals_on_the_same_steps(name, make):
    before = make()
    after = encapsulate(before, "SKILL")
    sigma = after.skills[0].sigma
    a = controls_open_loop(before, 300, 7)
    b = controls_open_loop(after, 300, 7, {sigma: 1.0})
    assert np.array_equal(a, b)
    assert a[10:].any(), "the skill should drive its muscles at all"


@pytest.mark.parametrize("name,make", GENOMES[:2])
def test_sigma_at_one_gives_bit_identical_closed_loop_traces(name, make):
    before = make()
    after = encapsulate(before, "SKILL")
    request = EvalRequest(task="forward", params={"duration": 1.0, "settle": 0.2})
    runs = []
    for genome, drive in ((before, {}), (after, {after.skills[0].sigma: 1.0})):
        _, _, scenarios, built, brain = prepare(genome, request)
        runs.append(run_scenario(built, brain, scenarios[0], drive=drive, record_every=1))
    assert runs[0].failure is None and runs[1].failure is None
    assert np.array_equal(runs[0].controls, runs[1].controls)
    assert np.array_equal(runs[0].xpos, runs[1].xpos)
    assert np.array_equal(runs[0].xquat, runs[1].xquat)


@pytest.mark.parametrize("name,make", GENOMES)
def test_sigma_at_zero_silences_the_skill(name, make):
    after = encapsulate(make(), "SKILL")
    assert not controls_open_loop(after, 200, 3, {after.skills[0].sigma: 0.0}).any()
    # With no input the skill sigma is 0 too: an encapsulated skill waits to be called.
    assert not controls_open_loop(after, 200, 3).any()


def test_a_creature_grown_to_the_node_cap_stays_valid_once_encapsulated():
    # The cap counts the nodes a creature grows, not encapsulation's sigma and gate
    # nodes: seed 1's FIGHT OR FLIGHT champion grew to it, and its encapsulation (6 nodes
    # more) could not be saved.
    grown = mc.with_muscles(11)
    cap = grown_brain_nodes(grown.brain)
    limits = dataclasses.replace(DEFAULT_LIMITS, max_brain_nodes=cap)
    skilled = encapsulate(grown, "SKILL")
    assert len(skilled.brain) > cap and grown_brain_nodes(skilled.brain) == cap
    assert validate(skilled, "<encapsulated>", limits) == skilled
    assert op_add_node(skilled, np.random.default_rng(0), Permissions(), limits) is None
    smaller = dataclasses.replace(limits, max_brain_nodes=cap - 1)
    with pytest.raises(InputError, match=f"brain: {cap} nodes .* exceed the limit of {cap - 1}"):
        validate(grown, "<grown>", smaller)


def test_structure_matches_figure_6():
    before = mc.evolved()
    after = encapsulate(before, "FORWARD LOCOMOTION", [["FORWARD LOCOMOTION", "X"]])
    validate(after)
    skill = after.skills[0]
    by_id = {n.id: n for n in after.brain}
    sigma = by_id[skill.sigma]
    assert sigma.type == "sigma" and not sigma.locked and sigma.inputs == ()
    owned = [n.id for n in before.brain if n.type not in ("muscle", "muscle_length",
                                                          "photoreceptor", "sigma")]
    assert all(by_id[i].locked for i in owned)
    gates = gate_ids(after)
    assert gates and all(by_id[g].locked and by_id[g].inputs[1] == skill.sigma for g in gates)
    for n in after.brain:
        if n.type == "muscle":
            front = by_id[n.inputs[0]]
            assert n.locked and front.type == "sigma" and not front.locked
            assert all(x in gates for x in front.inputs)
    assert all(s.locked for s in after.segments) and all(j.locked for j in after.joints)
    assert all(m.locked for m in after.muscles)
    assert after.pandemonium == ()  # "X" is not learned yet


def test_a_second_skill_reuses_the_muscle_sigma_nodes_and_joins_its_group():
    first = encapsulate(mc.with_muscles(3), "A")
    rng = np.random.default_rng(0)
    grown = mutate(first, rng, MutationRates(add_node=1.0, add_wire=1.0, rewire=1.0),
                   Permissions(body=False, muscles=False, photoreceptors=False))
    second = encapsulate(grown, "B", [["A", "B"]])
    validate(second)
    # Outside any group (a tie in one would suppress B), B drives exactly as it did.
    alone = encapsulate(grown, "B")
    a = controls_open_loop(grown, 200, 5, {first.skills[0].sigma: 1.0})
    b = controls_open_loop(alone, 200, 5, {first.skills[0].sigma: 1.0,
                                           alone.skills[1].sigma: 1.0})
    assert np.array_equal(a, b)
    assert second.pandemonium == (("A", "B"),)
    muscle_sigmas = [n for n in second.brain if n.type == "sigma"
                     and n.id not in (second.skills[0].sigma, second.skills[1].sigma)]
    assert len(muscle_sigmas) == len([n for n in first.brain if n.type == "sigma"]) - 1


HEAVY = MutationRates(parameter=0.3, flip=0.2, add_node=0.8, remove_node=0.6, add_wire=0.8,
                      remove_wire=0.8, rewire=0.8, add_muscle=0.5, remove_muscle=0.5,
                      add_photoreceptor=0.5, remove_photoreceptor=0.5, add_segment=0.5,
                      remove_segment=0.5, add_edge=0.5, remove_edge=0.5, recursive_limit=0.5)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.booleans())
def test_no_operator_ever_alters_a_locked_part_of_an_encapsulated_genome(seed, open_perms):
    rng = np.random.default_rng(seed)
    g = encapsulate(random_genome(rng), "A")
    perms = Permissions(body=open_perms, muscles=True, photoreceptors=open_perms)
    for _ in range(2):  # a later stage that learns on top, then is encapsulated too
        for _ in range(3):
            g = mutate(g, rng, HEAVY, perms)
        g = encapsulate(g, f"S{len(g.skills)}", [])
    locks = locked_parts(g)
    child = g
    for _ in range(6):
        u = rng.random()
        other = random_genome(rng)
        if u < 0.6:
            child = mutate(child, rng, HEAVY, perms)
        elif u < 0.8:
            child = crossover(child, other, rng)
        else:
            child = graft(child, other, rng)
        now = locked_parts(child)
        for key, value in locks.items():
            if key[0] == "sigma":
                have = iter(now.get(key, ()))
                assert all(x in have for x in value), f"sigma wires of {key} lost"
            else:
                assert now.get(key) == value, f"locked {key} changed"
    assert all(k.sigma in {n.id for n in child.brain} for k in g.skills)


def test_a_stage_that_uses_a_skill_wires_new_nodes_into_its_sigma_node_more_often():
    g = encapsulate(encapsulate(mc.with_muscles(3), "A"), "B")
    sigma = {k.name: k.sigma for k in g.skills}
    rates = MutationRates(parameter=0.0, flip=0.0, add_node=1.0, add_wire=1.0)
    base = Permissions(body=False, muscles=False, photoreceptors=False)

    def wired(perms, trials=300):
        rng = np.random.default_rng(1)
        count = {"A": 0, "B": 0}
        for _ in range(trials):
            child = {n.id: n for n in mutate(g, rng, rates, perms).brain}
            for name in count:
                count[name] += len(child[sigma[name]].inputs) > 0
        return count

    both = wired(dataclasses.replace(base, uses=("A", "B")))
    focused = wired(dataclasses.replace(base, uses=("B",)))
    assert both["A"] > 0 and both["B"] > 0
    assert focused["B"] > 1.3 * both["B"]  # B no longer shares the focus with A
    assert focused["A"] == 0  # the skill the stage does not use is never switched on


def test_a_stage_never_wires_into_the_sigma_node_of_a_skill_it_does_not_use():
    # Figure 5's edges: RIGHT TURN uses nothing, so its nodes may drive muscles (their
    # sigma nodes) but never FORWARD LOCOMOTION's or LEFT TURN's sigma.
    g = encapsulate(encapsulate(mc.with_muscles(3), "A"), "B")
    skills = {k.sigma for k in g.skills}
    muscle_sigmas = {n.inputs[0] for n in g.brain if n.type == "muscle"} - skills
    rates = MutationRates(parameter=0.0, flip=0.0, add_node=1.0, add_wire=1.0, rewire=1.0)
    rng = np.random.default_rng(2)
    fed = set()
    child = g
    for _ in range(200):
        child = mutate(child, rng, rates, Permissions(body=False, muscles=False,
                                                      photoreceptors=False))
        by = {n.id: n for n in child.brain}
        assert all(by[s].inputs == () for s in skills)
        fed |= {s for s in muscle_sigmas if len(by[s].inputs) > 1}
    assert fed, "new nodes still reach the muscles through their sigma nodes"


def test_a_stage_kept_off_the_muscle_sigma_nodes_acts_only_through_the_skills_it_uses():
    # FIGHT OR FLIGHT in the paper syllabus: it chooses between ATTACK and RETREAT, so its
    # wires join their sigma nodes (and its own nodes), never a muscle's; the muscles'
    # wires are those of the skills, as when each runs alone.
    g = encapsulate(encapsulate(mc.with_muscles(3), "A"), "B")
    sigma = {k.name: k.sigma for k in g.skills}
    muscle_sigmas = g.muscle_sigma_ids()
    assert muscle_sigmas and not muscle_sigmas & set(sigma.values())
    rates = MutationRates(parameter=0.0, flip=0.0, add_node=1.0, add_wire=1.0, rewire=1.0)
    fed = {}
    for kept_off in (False, True):
        perms = Permissions(body=False, muscles=False, photoreceptors=False,
                            uses=("A", "B"), muscle_sigmas=not kept_off)
        rng, child = np.random.default_rng(2), g
        for _ in range(200):
            child = mutate(child, rng, rates, perms)
        by = {n.id: n for n in child.brain}
        fed[kept_off] = {s for s in muscle_sigmas if by[s].inputs != g.node(s).inputs}
        assert len(by[sigma["A"]].inputs) > 0 and len(by[sigma["B"]].inputs) > 0
    assert fed[False], "open, the muscle sigma nodes gain new wires"
    assert fed[True] == set()


def test_a_new_photoreceptor_in_a_stage_that_uses_skills_arrives_wired_to_one():
    g = encapsulate(encapsulate(mc.with_muscles(3), "A"), "B")
    sigma = {k.name: k.sigma for k in g.skills}
    rates = MutationRates(parameter=0.0, flip=0.0, add_node=0.0, remove_node=0.0,
                          add_wire=0.0, remove_wire=0.0, rewire=0.0, add_muscle=0.0,
                          remove_muscle=0.0, add_photoreceptor=1.0, remove_photoreceptor=0.0)
    perms = Permissions(body=False, muscles=False, photoreceptors=True, uses=("B",))
    rng = np.random.default_rng(3)
    for _ in range(20):
        child = mutate(g, rng, rates, perms)
        eyes = {n.id for n in child.brain if n.type == "photoreceptor"}
        assert eyes, "an eye was added"
        readers = {n.id for n in child.brain if eyes & set(n.inputs)}
        assert readers == {sigma["B"]}
    plain = mutate(g, rng, rates, dataclasses.replace(perms, uses=()))
    eyes = {n.id for n in plain.brain if n.type == "photoreceptor"}
    assert eyes and not any(eyes & set(n.inputs) for n in plain.brain)


def test_a_stage_that_uses_two_mirror_skills_gets_mirrored_eyes_one_per_skill():
    # TURN TO LIGHT uses LEFT TURN and RIGHT TURN, mirror images: an eye and its mirror
    # image about the locomotion direction's vertical plane, one wired to each.
    g = encapsulate(encapsulate(mc.with_muscles(3), "A"), "B")
    g = dataclasses.replace(g, locomotion_direction=(0.6, 0.8))
    sigma = {k.name: k.sigma for k in g.skills}
    rates = MutationRates(parameter=0.0, flip=0.0, add_node=0.0, remove_node=0.0,
                          add_wire=0.0, remove_wire=0.0, rewire=0.0, add_muscle=0.0,
                          remove_muscle=0.0, add_photoreceptor=1.0, remove_photoreceptor=0.0)
    perms = Permissions(body=False, muscles=False, photoreceptors=True, uses=("A", "B"),
                        mirrored=("A", "B"))
    rng = np.random.default_rng(5)
    across = np.array([-0.8, 0.6, 0.0])
    first_to_a = 0
    for _ in range(20):
        child = mutate(g, rng, rates, perms)
        new = child.photoreceptors[len(g.photoreceptors):]
        assert len(new) == 2 and {r.segment for r in new} == {g.root}
        d1, d2 = (np.asarray(r.direction) for r in new)
        assert d1 @ across == pytest.approx(-(d2 @ across))
        assert d1 - (d1 @ across) * across == pytest.approx(d2 - (d2 @ across) * across)
        low, high = (math.sin(math.radians(e)) for e in EYE_PAIR_ELEVATION)
        assert low <= d1[2] <= high and d1[2] == pytest.approx(d2[2])  # along the ground
        readers = [{n.id for n in child.brain if any(
            e.ref is not None and e.ref.gene == r.id and e.id in n.inputs
            for e in child.brain)} for r in new]
        assert sorted(map(tuple, readers)) == sorted([(sigma["A"],), (sigma["B"],)])
        first_to_a += readers[0] == {sigma["A"]}
    assert 0 < first_to_a < 20  # which eye drives which skill is evolution's choice
    # A roller (locomotion_axis 1, root y its axle): mirror images across the axle.
    roller = dataclasses.replace(g, locomotion_axis=1)
    d1, d2 = (np.asarray(r.direction) for r in mutate(roller, rng, rates, perms)
              .photoreceptors[len(g.photoreceptors):])
    assert d1 * np.array([1.0, -1.0, 1.0]) == pytest.approx(d2)
    # Two used skills that are not mirror images (ATTACK uses MOVE TO LIGHT and STRIKE):
    # one eye at a time, as before.
    single = mutate(g, rng, rates, dataclasses.replace(perms, mirrored=None))
    assert len(single.photoreceptors) == len(g.photoreceptors) + 1


def test_the_paper_syllabus_pairs_eyes_only_in_the_stages_that_use_both_turns():
    paper = load_syllabus("paper")
    paired = {k.name: permissions(k, paper).mirrored for k in paper.skills}
    assert {k for k, v in paired.items() if v} == {"TURN TO LIGHT", "TURN FROM LIGHT"}
    assert set(paired["TURN TO LIGHT"]) == {"LEFT TURN", "RIGHT TURN"}


def controls_on_a_fixed_stream(genome, steps, drive):
    """Muscle controls per muscle (gene, instance) for sensor signals that depend only on
    the step and the sensor's own gene, so a later genome's extra muscles and eyes do not
    change what the others read."""
    muscles, receptors = phenotype_refs(genome)
    spec = compile_brain(genome, muscles, receptors)
    overrides = {spec.row(k): v for k, v in drive.items()}
    brain = ReferenceBrain(spec.holding(overrides), 0.005)  # as a rollout schedules it
    m_phase = np.array([r.gene + 0.3 * r.instance for r in muscles], float)
    r_phase = np.array([r.gene + 0.3 * r.instance for r in receptors], float)
    out = []
    for t in range(steps):
        brain.step(t, 0.5 + 0.5 * np.sin(0.07 * t + m_phase),
                   0.5 + 0.5 * np.cos(0.05 * t + r_phase), overrides)
        out.append(brain.controls())
    columns = np.array(out).T
    return {(r.gene, r.instance): columns[i] for i, r in enumerate(muscles)}


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1))
def test_a_later_stage_never_changes_what_an_earlier_skill_does_alone(seed):
    # The ESP guarantee: whatever a later stage evolves, once it is encapsulated, an
    # earlier skill driven alone (later sigma nodes at 0) moves the muscles exactly as
    # it did when it was learned.
    rng = np.random.default_rng(seed)
    first = encapsulate(random_genome(rng), "A")
    perms = Permissions(body=False, muscles=True, photoreceptors=True, uses=("A",))
    g = first
    for _ in range(6):
        g = mutate(g, rng, HEAVY, perms)
    second = encapsulate(g, "B")
    drive = {first.skills[0].sigma: 1.0}
    before = controls_on_a_fixed_stream(first, 150, drive)
    after = controls_on_a_fixed_stream(second, 150, drive)
    for muscle, control in before.items():
        assert np.array_equal(after[muscle], control), muscle
    assert all(not after[m].any() for m in after.keys() - before.keys())


def test_a_copied_skill_drives_the_muscles_as_the_skill_does_whatever_its_sigma():
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.method.control import evaluate_driven
    from esp.method.encapsulate import copy_skill
    from esp.tasks.evaluate import evaluate_genome

    turns = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "turns.json")
    for skill, task in (("FORWARD LOCOMOTION", "forward"), ("LEFT TURN", "left_turn")):
        request = EvalRequest(task=task, params={"duration": 2.0})
        copied = copy_skill(turns, skill)
        assert copied.skills == turns.skills  # nothing new is encapsulated
        added = [n for n in copied.brain if n.id >= turns.next_id()]
        assert added and not any(n.locked for n in added)
        validate(copied)
        # with every sigma at 0 the copy alone walks (or turns) exactly as the skill does
        alone = evaluate_genome(copied, request)
        assert alone.fitness > 0
        assert alone.details == evaluate_driven(turns, request, {skill: 1.0}).details
    assert evaluate_genome(turns, EvalRequest(task="forward",
                                              params={"duration": 2.0})).fitness == 0.0


def test_a_swapped_copy_of_turn_to_light_wires_each_turn_where_the_skill_wires_the_other():
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.method.control import drive_nodes
    from esp.method.encapsulate import copy_skill, encapsulate, sigma_of
    from esp.method.syllabus import load_syllabus
    from esp.tasks.evaluate import evaluate_genome

    seed2 = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "seed2-attack.json")
    left, right = sigma_of(seed2, "LEFT TURN"), sigma_of(seed2, "RIGHT TURN")
    def added(copied):  # node id -> inputs the copy gave an existing node
        old = {n.id: n.inputs for n in seed2.brain}
        return {n.id: n.inputs[len(old[n.id]):] for n in copied.brain
                if n.id in old and n.inputs != old[n.id]}

    copies = {swap: copy_skill(seed2, "TURN TO LIGHT", swap)
              for swap in (None, ("LEFT TURN", "RIGHT TURN"))}
    for copied in copies.values():
        validate(copied)  # later skills reading the skill's gates get no new inputs
        assert {left, right} <= set(added(copied))
    plain, swapped = added(copies[None]), added(copies[("LEFT TURN", "RIGHT TURN")])
    assert swapped[left] == plain[right] and swapped[right] == plain[left]
    assert all(swapped[k] == v for k, v in plain.items() if k not in (left, right))
    # As the new skill of a TURN FROM LIGHT stage, the swapped copy turns away.
    groups = load_syllabus("paper").pandemonium
    request = EvalRequest(task="turn_from_light", params={"duration": 8.0, "settle": 1.0})
    scores = {}
    for swap, copied in copies.items():
        enc = encapsulate(copied, "TURN FROM LIGHT", groups)
        scores[swap] = evaluate_genome(enc, request, drive=drive_nodes(
            enc, {"TURN FROM LIGHT": 1.0})).fitness
    assert scores[("LEFT TURN", "RIGHT TURN")] > scores[None] + 0.1


def test_a_fresh_network_drives_every_muscle_through_its_sigma_with_every_skill_off():
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.genome.random import random_skill_network

    turns = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "turns.json")
    fresh = random_skill_network(np.random.default_rng(3), turns)
    again = random_skill_network(np.random.default_rng(3), turns)
    assert fresh == again
    validate(fresh)
    assert fresh.skills == turns.skills and fresh.muscles == turns.muscles
    old = {n.id: n for n in turns.brain}
    new_ids = {n.id for n in fresh.brain} - set(old)
    assert new_ids and not any(n.locked for n in fresh.brain if n.id in new_ids)
    sigmas = turns.muscle_sigma_ids()
    for n in fresh.brain:
        if n.id in new_ids:
            continue
        if n.id in sigmas:  # one more input, from the new network
            assert n.inputs[:-1] == old[n.id].inputs and n.inputs[-1] in new_ids
        else:
            assert n == old[n.id]
    # every skill off: the original body lies still, the fresh network moves its muscles
    request = EvalRequest(task="forward", params={"duration": 2.0})
    for genome, moves in ((turns, False), (fresh, True)):
        task, params, scenarios, built, brain = prepare(genome, request)
        controls = np.asarray(run_scenario(built, brain, scenarios[0]).controls)
        assert (controls.std(axis=0) > 0.05).all() == moves


def test_a_later_skill_closing_a_loop_through_a_muscle_sigma_leaves_earlier_ones_as_they_were():
    # A later skill may read a muscle sigma node that an earlier skill drives and wire it,
    # through its own gate, into that earlier skill's sigma: a cycle of immediate nodes.
    # With the later skill off, the earlier ones must score exactly as before it existed
    # (a STRIKE that closed such a loop once took MOVE TO LIGHT from 0.917 to 0).
    from pathlib import Path

    from esp.genome.codec import load_genome
    from esp.genome.types import BrainNode
    from esp.method.assess import paper_tasks
    from esp.method.control import evaluate_driven
    from esp.tasks.evaluate import EvalRequest

    genome = load_genome(Path(__file__).resolve().parents[2] / "zoo" / "seed1-walkturns.json")
    sigma = {k.name: k.sigma for k in genome.skills}
    left = sigma["LEFT TURN"]
    left_gates = {n.id for n in genome.brain if n.type == "gate" and left in n.inputs}
    muscle_sigma = next(n.id for n in genome.brain if n.type == "sigma" and
                        set(n.inputs) & left_gates and n.id not in sigma.values())
    later, gate = genome.next_id(), genome.next_id() + 1
    brain = tuple(dataclasses.replace(n, inputs=n.inputs + (gate,)) if n.id == left else n
                  for n in genome.brain)
    looped = dataclasses.replace(genome, brain=brain + (
        BrainNode(id=later, type="sigma"),
        BrainNode(id=gate, type="gate", inputs=(muscle_sigma, later))))
    task, params = paper_tasks()["TURN TO LIGHT"]
    request = EvalRequest(task=task, params={**params, "duration": 3.0})
    before = evaluate_driven(genome, request, {"TURN TO LIGHT": 1.0})
    after = evaluate_driven(looped, request, {"TURN TO LIGHT": 1.0})
    assert before.failure is None and after.fitness == before.fitness
    assert after.details == before.details
