"""Encapsulation of a learned skill (paper section 3.2, figure 6).

`encapsulate(genome, name, groups)` turns the brain that just learned skill `name` into
one where that skill is preserved and can be switched on and off as a unit:

1. The skill's nodes are the internal (non-special) brain nodes not locked before this
   stage. They are locked: no later mutation may change, remove or rewire them.
2. Every muscle effector reads its activation through a muscle sigma node of its own
   (created once, the first time that muscle is encapsulated, also when the new muscle
   read an earlier muscle's sigma node), so later skills can share control of the
   muscle. The effector itself is locked.
3. A new skill sigma node (sum of its inputs, clipped to [0, 1]; none yet) is added.
4. Every wire into a sigma node that this stage made (any input that is not the gate of
   an earlier skill: wires from the skill's nodes, and also wires this stage laid from
   sensors or earlier skills' nodes straight into muscles) gets a new multiply node
   inserted (node type `gate`, whose formula is multiply's), gate(source, skill sigma):
   s' = sigma * s. The gates are locked.
   Because effectors now read only sigma nodes, these are all the wires leaving the skill.
5. Genes present now are locked: every muscle and photoreceptor (the skill may rely on
   them; new ones may still be added where the syllabus allows) and, with `lock_body`
   (every skill; the runner passes it from the first on), every segment and joint.
6. `Skill(name, sigma, nodes, restart_on_takeover)` is appended to `genome.skills`
   (nodes: the skill's nodes and its gates) and `genome.pandemonium` becomes the
   syllabus groups restricted to the skills learned so far (groups of fewer than two
   are left out until complete).

Sigma nodes stay unlocked so later stages may wire into them (esp.genome.mutate keeps
every wire a sigma node has from a locked node).

No latency. Sigma and gate nodes are immediate (esp.brain.nodes): they are computed
within the step from this step's outputs, after every other node. A signal that went
skill node -> muscle now goes skill node -> gate -> muscle sigma -> muscle and still
reaches the muscle on the same step as before; with sigma held at 1 both inserted nodes
are exact identities on [0, 1] (x * 1 = x, clip(x) = x), so the encapsulated skill
drives its muscles bit for bit as the original brain did, open loop and closed loop
(tests/method prove both).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from esp.brain.nodes import NODE_TYPES
from esp.errors import InputError
from esp.genome.types import BrainNode, Genome, Skill


def skill_node_ids(genome: Genome) -> list[int]:
    """The nodes that compute the skill being learned: unlocked and not special."""
    return [n.id for n in genome.brain if not n.locked and not NODE_TYPES[n.type].special]


def gate_ids(genome: Genome) -> set[int]:
    """Every earlier skill's gates: its gate nodes that read its own sigma second."""
    by_id = {n.id: n for n in genome.brain}
    out = set()
    for skill in genome.skills:
        for nid in skill.nodes:
            n = by_id.get(nid)
            if n is not None and n.type == "gate" and n.inputs[1:2] == (skill.sigma,):
                out.add(nid)
    return out


def encapsulate(genome: Genome, name: str, groups: Sequence[Sequence[str]] = (),
                lock_body: bool = True, restart_on_takeover: bool = False) -> Genome:
    """The genome with the skill just learned encapsulated as `name` (module docstring);
    `restart_on_takeover` is recorded with the skill (esp.genome.types.Skill)."""
    if any(k.name == name for k in genome.skills):
        raise InputError("<genome>", "skills", f"a skill named {name!r} is already learned")
    owned = skill_node_ids(genome)
    old_gates = gate_ids(genome)
    fronted = genome.muscle_sigma_ids()
    next_id = genome.next_id()
    sigma = BrainNode(id=next_id, type="sigma")
    next_id += 1

    brain: list[BrainNode] = []
    added: list[BrainNode] = []
    # Every effector behind a muscle sigma node of its own, and locked.
    for n in genome.brain:
        if n.type == "muscle":
            # A muscle new in this stage gets a front of its own even when it reads an
            # earlier muscle's sigma node: sharing it, the new muscle would pull whenever
            # the earlier skills drive that muscle, changing what they do.
            if not (n.inputs and n.inputs[0] in fronted) or not n.locked:
                front = BrainNode(id=next_id, type="sigma", inputs=n.inputs[:1])
                next_id += 1
                added.append(front)
                n = replace(n, inputs=(front.id,))
            n = replace(n, locked=True)
        brain.append(n)
    brain.extend(added)

    # Gate every wire into a sigma node that this stage made.
    gates: list[BrainNode] = []
    out: list[BrainNode] = []
    for n in brain:
        if n.type == "sigma":
            ins = []
            for src in n.inputs:
                if src in old_gates:
                    ins.append(src)
                    continue
                gate = BrainNode(id=next_id, type="gate", inputs=(src, sigma.id),
                                 locked=True)
                next_id += 1
                gates.append(gate)
                ins.append(gate.id)
            n = replace(n, inputs=tuple(ins))
        if n.id in owned:
            n = replace(n, locked=True)
        out.append(n)
    out.extend(gates)
    out.append(sigma)

    skills = genome.skills + (Skill(name=name, sigma=sigma.id,
                                    nodes=tuple(owned) + tuple(g.id for g in gates),
                                    restart_on_takeover=restart_on_takeover),)
    learned = {k.name for k in skills}
    pandemonium = tuple(tuple(x for x in g if x in learned) for g in groups)
    pandemonium = tuple(g for g in pandemonium if len(g) >= 2)

    def lock(items):
        return tuple(replace(e, locked=True) for e in items)

    return replace(
        genome, brain=tuple(out), skills=skills, pandemonium=pandemonium,
        muscles=lock(genome.muscles), photoreceptors=lock(genome.photoreceptors),
        segments=lock(genome.segments) if lock_body else genome.segments,
        joints=lock(genome.joints) if lock_body else genome.joints)


def sigma_of(genome: Genome, skill: str) -> int:
    """Node id of a learned skill's sigma node (InputError naming the known skills)."""
    for k in genome.skills:
        if k.name == skill:
            return k.sigma
    known = ", ".join(repr(k.name) for k in genome.skills) or "none"
    raise InputError("--drive", skill, f"the creature has no skill of that name "
                     f"(learned: {known})")


def copy_skill(genome: Genome, name: str, swap: tuple[str, str] | None = None) -> Genome:
    """The genome plus an unlocked copy of skill `name`'s own nodes, wired like them but
    straight into the sigma nodes its gates feed, so the copy drives the muscles (and
    earlier skills) as the skill does with its sigma at 1, whatever its sigma is. A new
    stage may start from it (syllabus `copies`): a STRIKE grown out of the gait's own
    oscillators starts at the gait's force, not at standing still.

    `swap` (two learned skills): what the skill wires into one's sigma node the copy
    wires into the other's (syllabus `swapped_copies`): TURN TO LIGHT with its turns
    swapped turns the creature away from the light, and its eyes say when to stop."""
    skill = next((k for k in genome.skills if k.name == name), None)
    if skill is None:
        sigma_of(genome, name)  # raises, naming the learned skills
    sigmas = {}
    if swap is not None:
        a, b = sigma_of(genome, swap[0]), sigma_of(genome, swap[1])
        sigmas = {a: b, b: a}
    by_id = {n.id: n for n in genome.brain}
    gate_source = {g: by_id[g].inputs[0] for g in skill.nodes if by_id[g].type == "gate"}
    own = [i for i in skill.nodes if i not in gate_source]
    next_id = genome.next_id()
    twin = {i: next_id + k for k, i in enumerate(own)}
    copies = [replace(by_id[i], id=twin[i], locked=False,
                      inputs=tuple(twin.get(s, s) for s in by_id[i].inputs)) for i in own]
    extra: dict[int, list[int]] = {}
    for n in genome.brain:
        if n.type != "sigma":
            continue  # a later skill's node reading the gate is not what the skill drives
        for s in n.inputs:
            if s in gate_source:
                target = sigmas.get(n.id, n.id)
                extra.setdefault(target, []).append(twin.get(gate_source[s], gate_source[s]))
    brain = [replace(n, inputs=n.inputs + tuple(extra[n.id])) if n.id in extra else n
             for n in genome.brain]
    return replace(genome, brain=tuple(brain) + tuple(copies))
