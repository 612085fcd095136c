"""Mutation of genomes, after Sims 1994 (paper sections 2.1 to 2.5 and 3.2).

Operators: parameter mutation with Gaussian steps scaled to each parameter's range (and
occasional flips of shapes, joint types and flags), add/remove internal brain nodes,
add/remove wires, rewiring, add/remove muscles and photoreceptors, add/remove segment genes
and joint edges, and recursive-limit changes. Each operator's result is normalized and
checked; a change that would break a limit or touch a locked element is rejected (the
genome stays as it was before that operator), so the result is always valid. Nothing but
the genome and the generator state decides the outcome, so the same state in gives the
same child out.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields, replace

import numpy as np

from esp.brain.nodes import INTERNAL_TYPES, NODE_TYPES
from esp.errors import EspError
from esp.genome.codec import validate
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits, grown_brain_nodes
from esp.genome.random import antagonist_muscles, random_params, random_segment, random_unit
from esp.genome.sync import normalize, phenotype_refs
from esp.genome.types import (
    JOINT_TYPES,
    SHAPES,
    BrainNode,
    Genome,
    Joint,
    Photoreceptor,
)


@dataclass(frozen=True, kw_only=True)
class MutationRates:
    """Probabilities per call of `mutate` (structural operators: chance the operator runs
    once) or per field (`parameter`, `flip`).

    parameter: chance that each evolvable number (or vector component) takes a step.
    scale: standard deviation of a step as a fraction of that parameter's range.
    flip: chance that each discrete field (shape, joint type, reflect, terminal_only)
      takes a new random value.
    """

    # A child should usually differ from its parent in a few places, not a dozen: a gait
    # is refined by small steps (measured in a forward run at about 2.5 times these
    # rates: about half of all offspring scored zero).
    parameter: float = 0.03
    scale: float = 0.1
    flip: float = 0.005
    add_node: float = 0.08
    remove_node: float = 0.05
    add_wire: float = 0.08
    remove_wire: float = 0.05
    rewire: float = 0.1
    add_muscle: float = 0.04
    remove_muscle: float = 0.02
    add_photoreceptor: float = 0.02
    remove_photoreceptor: float = 0.02
    add_segment: float = 0.03
    remove_segment: float = 0.02
    add_edge: float = 0.02
    remove_edge: float = 0.02
    recursive_limit: float = 0.02


@dataclass(frozen=True, kw_only=True)
class Permissions:
    """What evolution may add, remove or change in this stage; brain nodes always may."""

    body: bool = True
    muscles: bool = True
    photoreceptors: bool = True
    # Skills the stage builds on (the syllabus's `uses`): the only skills whose sigma
    # nodes new wires may join (_unused_sigmas), and half the new nodes and wires that
    # join a node go into them, so a stage starts switching its lower skills on early
    # instead of wiring mostly into muscle sigma nodes.
    uses: tuple[str, ...] = ()
    # Two used skills that are mirror images (LEFT TURN, RIGHT TURN in TURN TO LIGHT):
    # new eyes come in mirrored pairs, one wired into each.
    mirrored: tuple[str, str] | None = None
    # False: no new wire joins a muscle sigma node, so the stage acts only through the
    # skills it uses, and runs them exactly as they run alone (_wire_targets).
    muscle_sigmas: bool = True


def locked_parts(g: Genome) -> dict[tuple[str, int], object]:
    """Every locked element by (group, id): these must come out of any operator unchanged.
    Also ("sigma", id): the wires a sigma node has from locked nodes (an encapsulated
    skill's control of a muscle or of an earlier skill; section 3.2), in order."""
    out: dict[tuple[str, int], object] = {}
    for group in ("segments", "joints", "muscles", "photoreceptors", "brain"):
        for e in getattr(g, group):
            if e.locked:
                out[(group, e.id)] = e
    locked = {n.id for n in g.brain if n.locked}
    for n in g.brain:
        if n.type == "sigma" and any(x in locked for x in n.inputs):
            out[("sigma", n.id)] = tuple(x for x in n.inputs if x in locked)
    return out


def _keeps_locks(g: Genome, locks: dict) -> bool:
    now = locked_parts(g)
    for k, v in locks.items():
        if k[0] == "sigma":
            # New wires may join a sigma node; the protected ones stay, in order.
            have = iter(now.get(k, ()))
            if not all(x in have for x in v):
                return False
        elif now.get(k) != v:
            return False
    return True


def _free_slots(g: Genome, n: BrainNode) -> list[int]:
    """Input slots an operator may remove or rewire: a sigma node's wires from locked
    nodes are protected."""
    if n.type != "sigma":
        return list(range(len(n.inputs)))
    locked = {x.id for x in g.brain if x.locked}
    return [k for k, src in enumerate(n.inputs) if src not in locked]


def accept(candidate: Genome, locks: dict, limits: MorphologyLimits) -> Genome | None:
    """The normalized candidate if it is valid, within every limit and keeps every locked
    element; else None."""
    try:
        g = normalize(candidate, limits.max_segments)
        muscles, receptors = phenotype_refs(g, limits.max_segments)
        if len(muscles) > limits.max_muscles or len(receptors) > limits.max_photoreceptors:
            return None
        if not _keeps_locks(g, locks):
            return None
        return validate(g, "<mutation>", limits)
    except EspError:
        return None


def _step(rng, x: float, low: float, high: float, scale: float, integer: bool = False) -> float:
    v = float(np.clip(x + rng.normal(0.0, scale * (high - low)), low, high))
    return float(round(v)) if integer else v


def _vec(rng, v, rng_range, rates: MutationRates, nonzero: bool = True):
    out = tuple(_step(rng, x, *rng_range, rates.scale) if rng.random() < rates.parameter else x
                for x in v)
    return v if nonzero and all(x == 0.0 for x in out) else out


def _pick(rng, items: list):
    return items[int(rng.integers(len(items)))] if items else None


def mutate_parameters(g: Genome, rng, rates: MutationRates, perms: Permissions,
                      limits: MorphologyLimits) -> Genome:
    """One pass of parameter mutation over every unlocked, permitted element."""
    p, lim = rates.parameter, limits
    segments, joints, muscles, receptors, brain = [], [], [], [], []
    for s in g.segments:
        if perms.body and not s.locked:
            shape = s.shape if rng.random() >= rates.flip else _pick(rng, list(SHAPES))
            s = replace(s, shape=shape, size=_vec(rng, s.size, lim.half_size, rates, False),
                        density=_step(rng, s.density, *lim.density, rates.scale)
                        if rng.random() < p else s.density,
                        friction=_step(rng, s.friction, *lim.friction, rates.scale)
                        if rng.random() < p else s.friction)
        segments.append(s)
    for j in g.joints:
        if perms.body and not j.locked:
            kind = j.type if rng.random() >= rates.flip else _pick(rng, list(JOINT_TYPES))
            j = replace(j, type=kind, anchor=_vec(rng, j.anchor, lim.direction, rates),
                        orientation=_vec(rng, j.orientation, lim.orientation, rates, False),
                        scale=_step(rng, j.scale, *lim.joint_scale, rates.scale)
                        if rng.random() < p else j.scale,
                        reflect=j.reflect != (rng.random() < rates.flip),
                        terminal_only=j.terminal_only != (rng.random() < rates.flip))
        joints.append(j)
    for m in g.muscles:
        if perms.muscles and not m.locked:
            m = replace(m, parent_point=_vec(rng, m.parent_point, lim.direction, rates),
                        child_point=_vec(rng, m.child_point, lim.direction, rates),
                        strength=_step(rng, m.strength, *lim.muscle_strength, rates.scale)
                        if rng.random() < p else m.strength)
        muscles.append(m)
    for r in g.photoreceptors:
        if perms.photoreceptors and not r.locked:
            r = replace(r, direction=_vec(rng, r.direction, lim.direction, rates))
        receptors.append(r)
    for n in g.brain:
        if not n.locked and n.params:
            spec = NODE_TYPES[n.type].params
            n = replace(n, params={
                k: _step(rng, v, spec[k].low, spec[k].high, rates.scale, spec[k].integer)
                if rng.random() < p else v for k, v in n.params.items()})
        brain.append(n)
    return replace(g, segments=tuple(segments), joints=tuple(joints), muscles=tuple(muscles),
                   photoreceptors=tuple(receptors), brain=tuple(brain))


def _input_limit(n: BrainNode, limits: MorphologyLimits) -> int:
    arity = NODE_TYPES[n.type].arity
    return limits.max_inputs if arity is None else arity


def _set_node(g: Genome, node: BrainNode) -> Genome:
    return replace(g, brain=tuple(node if n.id == node.id else n for n in g.brain))


def _read_by_locked(g: Genome) -> set[int]:
    return {x for n in g.brain if n.locked for x in n.inputs}


def op_add_node(g, rng, perms, limits):
    if grown_brain_nodes(g.brain) >= limits.max_brain_nodes:
        rng.random()
        return None
    kind = _pick(rng, list(INTERNAL_TYPES))
    ids = [n.id for n in g.brain]
    nid = g.next_id()
    inputs = tuple(int(_pick(rng, ids)) for _ in range(NODE_TYPES[kind].arity or 0)) if ids else ()
    node = BrainNode(id=nid, type=kind, params=random_params(rng, kind), inputs=inputs)
    g = replace(g, brain=g.brain + (node,))
    # Half the time, splice the new node into an existing (unlocked) node's inputs.
    if rng.random() < 0.5:
        readers = [n for n in g.brain if not n.locked and n.id != nid
                   and _input_limit(n, limits) > 0]
        target = _pick(rng, _focus(g, rng, perms, readers))
        if target is not None:
            slot = int(rng.integers(_input_limit(target, limits)))
            ins = list(target.inputs)
            if slot < len(ins) and slot in _free_slots(g, target):
                ins[slot] = nid
            else:
                ins.append(nid)
            g = _set_node(g, replace(target, inputs=tuple(ins)))
    return g


def op_remove_node(g, rng, perms, limits):
    protected = _read_by_locked(g)
    target = _pick(rng, [n for n in g.brain if not n.locked and not NODE_TYPES[n.type].special
                         and n.id not in protected])
    if target is None:
        return None
    return replace(g, brain=tuple(n for n in g.brain if n.id != target.id))


def _unused_sigmas(g: Genome, perms: Permissions) -> set[int]:
    """Sigma nodes of the skills the stage does not use: no new wire may join them.

    Figure 5's edges are the dependencies between skills; a stage that could switch on
    a skill it does not use would depend on it all the same, and could learn its skill
    only as a change to that one's. Measured: seed 4's RIGHT TURN (which uses nothing)
    fed FORWARD LOCOMOTION's sigma from gates it scaled by that same sigma, so the walk
    kept itself going: it turned 11.5 to 12.8 rad after a walk and did not move from
    standing (rotation 0.00 on four held-out floors); trained from standing it
    drifted 0.8 to 2.2 body lengths (docs/results.md)."""
    return {k.sigma for k in g.skills if k.name not in perms.uses}


def _wire_targets(g: Genome, perms: Permissions, candidates: list) -> list:
    """`candidates` without the sigma nodes of skills the stage does not use, nor, where
    the stage may not reach them, the muscle sigma nodes: zoo/seed8-ff's FIGHT OR FLIGHT
    fed two of them, which changed the ATTACK it switched on enough to miss a disc that
    ATTACK alone strikes (18 of 24 held-out; with those two wires cut, 19, its ATTACK's
    own; docs/results.md)."""
    closed = _unused_sigmas(g, perms)
    if not perms.muscle_sigmas:
        closed |= g.muscle_sigma_ids()
    return [n for n in candidates if n.id not in closed] if closed else candidates


def _focus(g: Genome, rng, perms: Permissions, candidates: list) -> list:
    """`candidates` a new wire may join (_wire_targets), or half the time (when the stage
    uses skills) only the used skills' sigma nodes among them (Permissions.uses)."""
    candidates = _wire_targets(g, perms, candidates)
    if not perms.uses:
        return candidates
    sigmas = {k.sigma for k in g.skills if k.name in perms.uses}
    used = [n for n in candidates if n.id in sigmas]
    return used if used and rng.random() < 0.5 else candidates


def op_add_wire(g, rng, perms, limits):
    target = _pick(rng, _focus(g, rng, perms, [n for n in g.brain if not n.locked
                                               and len(n.inputs) < _input_limit(n, limits)]))
    if target is None:
        return None
    source = _pick(rng, [n.id for n in g.brain])
    if _bypasses_a_gate(g, target, source):
        return None
    return _set_node(g, replace(target, inputs=target.inputs + (source,)))


def _bypasses_a_gate(g: Genome, target: BrainNode, source: int) -> bool:
    """A wire from an earlier skill's gate (its output, already scaled by its sigma)
    straight into a sigma node or a new muscle's effector. Encapsulation leaves gates
    into sigma nodes as they are (they are the earlier skills' own wires), so such a wire
    would never be gated by the skill that laid it: it would act whenever the earlier
    skill runs, changing that skill (measured: a FORWARD LOCOMOTION gate wired into TURN
    TO LIGHT's sigma during MOVE TO LIGHT cut the walker from 0.82 to 0.10 when driven
    alone)."""
    if target.type not in ("sigma", "muscle"):
        return False
    node = next((n for n in g.brain if n.id == source), None)
    return node is not None and node.type == "gate" and node.locked


def op_remove_wire(g, rng, perms, limits):
    target = _pick(rng, [n for n in g.brain if not n.locked and _free_slots(g, n)
                         and n.type != "muscle"])
    if target is None:
        return None
    k = _pick(rng, _free_slots(g, target))
    return _set_node(g, replace(target, inputs=target.inputs[:k] + target.inputs[k + 1:]))


def op_rewire(g, rng, perms, limits):
    target = _pick(rng, _wire_targets(g, perms, [n for n in g.brain
                                                 if not n.locked and _free_slots(g, n)]))
    if target is None:
        return None
    k = _pick(rng, _free_slots(g, target))
    source = _pick(rng, [n.id for n in g.brain])
    if _bypasses_a_gate(g, target, source):
        return None
    ins = list(target.inputs)
    ins[k] = source
    return _set_node(g, replace(target, inputs=tuple(ins)))


def op_add_muscle(g, rng, perms, limits):
    if not perms.muscles or not g.joints:
        return None
    movable = [j for j in g.joints if j.type != "fixed"] or list(g.joints)
    joint = _pick(rng, movable)
    return replace(g, muscles=g.muscles + tuple(
        antagonist_muscles(rng, g.next_id(), joint, 1, limits)))


def _unlocked_specials(g: Genome, kind: str) -> set[int]:
    # Genes whose special nodes are all unlocked and read by no locked node.
    protected = _read_by_locked(g)
    bad = {n.ref.gene for n in g.brain if n.ref is not None and n.ref.kind == kind
           and (n.locked or n.id in protected)}
    return bad


def op_remove_muscle(g, rng, perms, limits):
    if not perms.muscles:
        return None
    bad = _unlocked_specials(g, "muscle")
    target = _pick(rng, [m for m in g.muscles if not m.locked and m.id not in bad])
    if target is None:
        return None
    return replace(g, muscles=tuple(m for m in g.muscles if m.id != target.id))


def op_add_photoreceptor(g, rng, perms, limits):
    if not perms.photoreceptors:
        return None
    sigma = {k.name: k.sigma for k in g.skills}
    if perms.mirrored and all(name in sigma for name in perms.mirrored):
        return _add_eye_pair(g, rng, tuple(sigma[n] for n in perms.mirrored), limits)
    seg = _pick(rng, list(g.segments))
    new = Photoreceptor(id=g.next_id(), segment=seg.id, direction=random_unit(rng))
    g = replace(g, photoreceptors=g.photoreceptors + (new,))
    if perms.uses:
        sigmas = [k.sigma for k in g.skills if k.name in perms.uses]
        g = _wire_new_eyes(g, new.id, _pick(rng, sigmas), limits) if sigmas else g
    return g


# Degrees above the root's horizontal plane that a new eye pair may face.
EYE_PAIR_ELEVATION = (-20.0, 20.0)


def _add_eye_pair(g: Genome, rng, sigmas: tuple[int, int], limits) -> Genome:
    """Two eyes on the root segment, mirror images about the vertical plane of the
    locomotion direction, each wired into the sigma node of one of two mirror-image
    skills (a Braitenberg vehicle: the eye on the light's side drives one turn, its
    twin the other, and pandemonium lets the brighter side win). One eye at a time,
    evolution had to find a second eye on the other side wired to the other turn
    before either was worth much: a TURN TO LIGHT stage ended with two unrelated eyes
    and reached a heading error under 30 degrees one time in three on held-out lights.
    The pair looks along the ground, where the lights are (EYE_PAIR_ELEVATION): drawn
    from every direction, seed 2's pairs faced 30 degrees up and backwards, and 59
    degrees up, so a light straight ahead gave them 0.19 at most and its MOVE TO LIGHT
    walked towards it only now and then."""
    azimuth = rng.uniform(-math.pi, math.pi)
    elevation = math.radians(rng.uniform(*EYE_PAIR_ELEVATION))
    direction = np.array([math.cos(elevation) * math.cos(azimuth),
                          math.cos(elevation) * math.sin(azimuth), math.sin(elevation)])
    lx, ly = g.locomotion_direction or (1.0, 0.0)
    across = np.array([-ly, lx, 0.0]) / max(float(np.hypot(lx, ly)), 1e-9)
    if g.locomotion_axis == 1:  # a roller: mirror about the plane across its axle
        across = np.array([0.0, 1.0, 0.0])
    mirrored = direction - 2.0 * float(direction @ across) * across
    first = Photoreceptor(id=g.next_id(), segment=g.root,
                          direction=tuple(float(x) for x in direction))
    second = Photoreceptor(id=first.id + 1, segment=g.root,
                           direction=tuple(float(x) for x in mirrored))
    g = replace(g, photoreceptors=g.photoreceptors + (first, second))
    order = sigmas if rng.random() < 0.5 else sigmas[::-1]
    g = _wire_new_eyes(g, first.id, order[0], limits)
    return _wire_new_eyes(g, second.id, order[1], limits)


def _wire_new_eyes(g: Genome, gene: int, target: int, limits) -> Genome:
    """In a stage that uses skills, a new photoreceptor arrives wired: its sensor nodes
    (one per expressed copy) feed a used skill's sigma node (`target`). An unwired eye
    must wait for an add_wire that picks both it and a used sigma node (about 1 in
    2500 offspring in TURN TO LIGHT); seeing without acting earns nothing meanwhile."""
    g = normalize(g, limits.max_segments)
    eyes = tuple(n.id for n in g.brain if n.type == "photoreceptor" and n.ref is not None
                 and n.ref.gene == gene)
    node = next(n for n in g.brain if n.id == target)
    room = max(0, _input_limit(node, limits) - len(node.inputs))
    return _set_node(g, replace(node, inputs=node.inputs + eyes[:room]))


def op_remove_photoreceptor(g, rng, perms, limits):
    if not perms.photoreceptors:
        return None
    bad = _unlocked_specials(g, "photoreceptor")
    target = _pick(rng, [r for r in g.photoreceptors if not r.locked and r.id not in bad])
    if target is None:
        return None
    return replace(g, photoreceptors=tuple(r for r in g.photoreceptors if r.id != target.id))


def _random_joint(rng, jid: int, parent: int, child: int) -> Joint:
    return Joint(id=jid, parent=parent, child=child, type=_pick(rng, list(JOINT_TYPES)),
                 anchor=random_unit(rng),
                 orientation=tuple(float(x) for x in rng.uniform(-0.5, 0.5, 3)),
                 scale=float(rng.uniform(0.75, 1.0)))


def op_add_segment(g, rng, perms, limits):
    if not perms.body:
        return None
    parent = _pick(rng, list(g.segments))
    nid = g.next_id()
    seg = random_segment(rng, nid, limits)
    joint = _random_joint(rng, nid + 1, parent.id, nid)
    g = replace(g, segments=g.segments + (seg,), joints=g.joints + (joint,))
    if perms.muscles and joint.type != "fixed":
        g = replace(g, muscles=g.muscles + tuple(
            antagonist_muscles(rng, nid + 2, joint, int(rng.integers(1, 3)), limits)))
    return g


def op_remove_segment(g, rng, perms, limits):
    if not perms.body:
        return None
    held = {j.parent for j in g.joints if j.locked} | {j.child for j in g.joints if j.locked}
    target = _pick(rng, [s for s in g.segments
                         if not s.locked and s.id != g.root and s.id not in held])
    if target is None:
        return None
    return replace(g, segments=tuple(s for s in g.segments if s.id != target.id),
                   joints=tuple(j for j in g.joints if target.id not in (j.parent, j.child)))


def op_add_edge(g, rng, perms, limits):
    if not perms.body:
        return None
    parent, child = _pick(rng, list(g.segments)), _pick(rng, list(g.segments))
    return replace(g, joints=g.joints + (_random_joint(rng, g.next_id(), parent.id, child.id),))


def op_remove_edge(g, rng, perms, limits):
    if not perms.body:
        return None
    target = _pick(rng, [j for j in g.joints if not j.locked])
    if target is None:
        return None
    return replace(g, joints=tuple(j for j in g.joints if j.id != target.id))


def op_recursive_limit(g, rng, perms, limits):
    if not perms.body:
        return None
    target = _pick(rng, [s for s in g.segments if not s.locked])
    if target is None:
        return None
    low, high = limits.recursive_limit
    value = int(np.clip(target.recursive_limit + (1 if rng.random() < 0.5 else -1), low, high))
    return replace(g, segments=tuple(replace(s, recursive_limit=value) if s.id == target.id
                                     else s for s in g.segments))


Operator = Callable[[Genome, np.random.Generator, Permissions, MorphologyLimits],
                    Genome | None]

# Name in MutationRates -> operator, in the order they are tried.
OPERATORS: dict[str, Operator] = {
    "add_segment": op_add_segment, "remove_segment": op_remove_segment,
    "add_edge": op_add_edge, "remove_edge": op_remove_edge,
    "recursive_limit": op_recursive_limit,
    "add_muscle": op_add_muscle, "remove_muscle": op_remove_muscle,
    "add_photoreceptor": op_add_photoreceptor, "remove_photoreceptor": op_remove_photoreceptor,
    "add_node": op_add_node, "remove_node": op_remove_node,
    "add_wire": op_add_wire, "remove_wire": op_remove_wire, "rewire": op_rewire,
}
assert set(OPERATORS) <= {f.name for f in fields(MutationRates)}


def mutate(genome: Genome, rng: np.random.Generator, rates: MutationRates = MutationRates(),
           permissions: Permissions = Permissions(),
           limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    """A mutated, normalized, valid copy; locked elements come out bit-identical."""
    locks = locked_parts(genome)
    g = accept(genome, locks, limits) or genome
    candidate = accept(mutate_parameters(g, rng, rates, permissions, limits), locks, limits)
    g = candidate or g
    for name, op in OPERATORS.items():
        if rng.random() < getattr(rates, name):
            changed = op(g, rng, permissions, limits)
            if changed is not None:
                g = accept(changed, locks, limits) or g
    return g
