"""Brain compilation: a genome's brain graph as flat arrays (paper sections 2.3, 3.2, 3.3).

The result, `BrainSpec`, is stateless data: node type codes, parameters, inputs in CSR
form, delay buffer layout, which phenotype sensor or muscle each special node is bound
to, and the pandemonium groups as lists of sigma nodes. Both the plain-Python reference
brain (esp.brain.reference) and the native loop (esp/sim/native/loop.c) read it; the
brain's state lives in the rollout.

Bindings are by plan order: muscle-length and muscle nodes hold the index `j` of their
muscle in `muscle_refs` (tendon and actuator `muscle{j}`), photoreceptor nodes the index
`k` of their receptor in `receptor_refs` (site `eye{k}`). A special node whose `Ref` has
no phenotype gets -1: it reads 0 or drives nothing.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from esp.brain.nodes import NODE_TYPES
from esp.errors import InputError
from esp.genome.types import Genome, Ref

MAX_PARAMS = 4


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


@dataclass(frozen=True, kw_only=True)
class BrainSpec:
    """A compiled brain. n = number of nodes, in genome order.

    node_ids: int64 [n] genome node id of each row.
    types: int32 [n] esp.brain.nodes type codes.
    params: float64 [n, 4] parameters in the table's order for that type (unused: 0).
    input_start: int32 [n + 1], input_index: int32 [total]: node i reads rows
      input_index[input_start[i]:input_start[i + 1]], in wire order; -1 (a wire from a
      node that does not exist) reads 0.
    delay_offset / delay_length: int32 [n] slice of the shared delay buffer (length 0 for
      every type but delay).
    sensor_index: int32 [n] muscle index j (muscle_length) or receptor index k
      (photoreceptor); -1 otherwise or when unbound.
    effector_index: int32 [n] muscle index j for muscle nodes; -1 otherwise.
    group_start: int32 [g + 1], group_member: int32 [...]: per pandemonium group the rows
      of its skills' sigma nodes, in the group's listed order (-1: sigma node missing).
    group_skills: per group, the skill names in the same order.
    immediate_rows: int32 [m] the immediate nodes (sigma, gate) in the order they are
      computed each step, after all other nodes; a pandemonium group's members come
      together and its winner is settled right after the last of them (so every node
      reading a sigma sees it after the competition).
    immediate_after: int32 [m + 2]: the groups settled after position k are
      immediate_groups[after[k]:after[k + 1]]; immediate_groups[after[m]:after[m + 1]]
      are groups with no member present, settled (no winner) at the end.
    immediate_groups: int32 [...] group indices.
    n_muscles / n_receptors: phenotype counts the bindings index into.
    skill_rank: int32 [n] per node the learning position of the skill it belongs to (its
      nodes and sigma node), NO_SKILL for the rest (muscle sigma nodes, a stage's new
      nodes): where immediate nodes form a cycle, the schedule breaks it at the read of
      the highest rank (immediate_schedule).
    clock_sigma: int32 [n] per node the row of the sigma node of the skill it belongs to
      when that skill restarts on takeover (Skill.restart_on_takeover), else -1. Such a
      node's brain time counts from the step after the sigma node's output turns above
      0 from 0 (a sigma node on from the first step never restarts), and a delay or
      derivative node starts again empty there, as at step 0.
    restart_sigmas: int32 [r] the distinct rows clock_sigma names, ascending.
    """

    node_ids: np.ndarray
    types: np.ndarray
    params: np.ndarray
    input_start: np.ndarray
    input_index: np.ndarray
    delay_offset: np.ndarray
    delay_length: np.ndarray
    sensor_index: np.ndarray
    effector_index: np.ndarray
    group_start: np.ndarray
    group_member: np.ndarray
    group_skills: tuple[tuple[str, ...], ...]
    immediate_rows: np.ndarray
    immediate_after: np.ndarray
    immediate_groups: np.ndarray
    n_muscles: int
    n_receptors: int
    skill_rank: np.ndarray | None = None
    clock_sigma: np.ndarray | None = None
    restart_sigmas: np.ndarray | None = None

    @property
    def n_nodes(self) -> int:
        return int(self.types.shape[0])

    @property
    def n_groups(self) -> int:
        return len(self.group_skills)

    @property
    def delay_total(self) -> int:
        return int(self.delay_length.sum())

    def holding(self, rows) -> BrainSpec:
        """This spec with its immediate nodes scheduled for `rows` held (driven)."""
        held = frozenset(int(r) for r in rows)
        if not held:
            return self
        return dataclasses.replace(self, **immediate_schedule(
            self.types, self.input_start, self.input_index, self.group_start,
            self.group_member, held, self.skill_rank))

    def row(self, node_id: int) -> int:
        """Row of the node with this genome id (KeyError if absent)."""
        hits = np.flatnonzero(self.node_ids == node_id)
        if hits.size == 0:
            raise KeyError(f"no brain node with id {node_id}")
        return int(hits[0])


def compile_brain(
    genome: Genome, muscle_refs: Sequence[Ref], receptor_refs: Sequence[Ref]
) -> BrainSpec:
    """Flatten `genome.brain`; bind special nodes to phenotype muscles and receptors."""
    nodes = genome.brain
    n = len(nodes)
    row_of = {node.id: i for i, node in enumerate(nodes)}
    muscle_of = {ref: j for j, ref in enumerate(muscle_refs)}
    receptor_of = {ref: k for k, ref in enumerate(receptor_refs)}

    types = np.zeros(n, np.int32)
    params = np.zeros((n, MAX_PARAMS), np.float64)
    input_start = np.zeros(n + 1, np.int32)
    inputs: list[int] = []
    delay_offset = np.zeros(n, np.int32)
    delay_length = np.zeros(n, np.int32)
    sensor_index = np.full(n, -1, np.int32)
    effector_index = np.full(n, -1, np.int32)
    delay_used = 0
    for i, node in enumerate(nodes):
        ntype = NODE_TYPES.get(node.type)
        if ntype is None:
            raise InputError("<genome>", f"brain[{i}].type", f"unknown node type {node.type!r}")
        types[i] = ntype.code
        for k, (name, spec) in enumerate(ntype.params.items()):
            value = float(node.params.get(name, spec.default))
            # integer parameters are stored rounded so every reader sees the same number
            params[i, k] = float(round(value)) if spec.integer else value
        inputs.extend(row_of.get(src, -1) for src in node.inputs)
        input_start[i + 1] = len(inputs)
        if node.type == "delay":
            steps = max(1, int(params[i, 0]))
            params[i, 0] = float(steps)
            delay_offset[i] = delay_used
            delay_length[i] = steps
            delay_used += steps
        if node.ref is not None:
            if node.type in ("muscle", "muscle_length"):
                j = muscle_of.get(node.ref, -1)
                if node.type == "muscle":
                    effector_index[i] = j
                else:
                    sensor_index[i] = j
            elif node.type == "photoreceptor":
                sensor_index[i] = receptor_of.get(node.ref, -1)

    rank = np.full(n, NO_SKILL, np.int32)
    for k, skill in enumerate(genome.skills):
        for node_id in (*skill.nodes, skill.sigma):
            if node_id in row_of:
                rank[row_of[node_id]] = k
    clock_sigma = np.full(n, -1, np.int32)
    for skill in genome.skills:
        if skill.restart_on_takeover and skill.sigma in row_of:
            for node_id in skill.nodes:
                if node_id in row_of:
                    clock_sigma[row_of[node_id]] = row_of[skill.sigma]
    sigma_of = {s.name: row_of.get(s.sigma, -1) for s in genome.skills}
    group_start = np.zeros(len(genome.pandemonium) + 1, np.int32)
    members: list[int] = []
    for g, group in enumerate(genome.pandemonium):
        members.extend(sigma_of.get(name, -1) for name in group)
        group_start[g + 1] = len(members)

    return BrainSpec(
        node_ids=_frozen(np.array([node.id for node in nodes], np.int64)),
        types=_frozen(types),
        params=_frozen(params),
        input_start=_frozen(input_start),
        input_index=_frozen(np.array(inputs, np.int32)),
        delay_offset=_frozen(delay_offset),
        delay_length=_frozen(delay_length),
        sensor_index=_frozen(sensor_index),
        effector_index=_frozen(effector_index),
        group_start=_frozen(group_start),
        group_member=_frozen(np.array(members, np.int32)),
        group_skills=tuple(tuple(g) for g in genome.pandemonium),
        **immediate_schedule(types, input_start, inputs, group_start, members,
                             rank=rank),
        n_muscles=len(muscle_refs),
        n_receptors=len(receptor_refs),
        skill_rank=_frozen(rank),
        clock_sigma=_frozen(clock_sigma),
        restart_sigmas=_frozen(np.unique(clock_sigma[clock_sigma >= 0]).astype(np.int32)),
    )


# The skill rank of nodes that belong to no skill: above every skill's, since what no
# skill owns sits below them all (the muscle sigma nodes every skill sums into) or is
# the wiring of the stage being learned.
NO_SKILL = 1 << 20


def immediate_schedule(types, input_start, inputs, group_start, members,
                       held=frozenset(), rank=None) -> dict:
    """The order immediate nodes are computed in (BrainSpec.immediate_rows and friends).

    `held` rows (driven nodes, known for the whole step) depend on nothing: their own
    inputs are ignored, so a cycle through a driven skill's sigma node (a later skill
    wiring muscle sigma nodes back into an earlier skill's sigma) cannot put the
    earlier skill's readers before it.

    Units are single immediate nodes, or all present members of pandemonium groups that
    share a member; units are ordered by their dependencies on other immediate nodes
    (Kahn's algorithm, lowest row first among the ready ones, so the order is defined).
    Where immediate nodes form a cycle (a later skill wiring a muscle sigma node into an
    earlier skill's sigma, through its own gate), one read on the cycle has to see the
    value of the step before: the one from the highest `rank` (NO_SKILL above every
    skill; ties, the lowest rows), so the feedback wire is the one delayed and every
    earlier skill's own nodes keep their order. Breaking it at the lowest row instead put
    a walking gait's gates before their sigma once a STRIKE closed such a loop, and MOVE
    TO LIGHT, untouched by that STRIKE, went from 0.917 to 0.
    """
    immediate_codes = {t.code for t in NODE_TYPES.values() if t.immediate}
    rows = [i for i, code in enumerate(types) if int(code) in immediate_codes]
    is_imm = set(rows)
    # Union the groups that share a present member into units.
    unit_of: dict[int, int] = {r: r for r in rows}

    def find(r: int) -> int:
        while unit_of[r] != r:
            unit_of[r] = unit_of[unit_of[r]]
            r = unit_of[r]
        return r

    n_groups = len(group_start) - 1
    present = [[r for r in members[group_start[g]:group_start[g + 1]] if r in is_imm]
               for g in range(n_groups)]
    for group in present:
        for r in group[1:]:
            a, b = find(group[0]), find(r)
            if a != b:
                unit_of[max(a, b)] = min(a, b)
    units: dict[int, list[int]] = {}
    for r in rows:
        units.setdefault(find(r), []).append(r)
    needs = {u: {find(int(inputs[k])) for r in members_ if r not in held for k in
                 range(input_start[r], input_start[r + 1])
                 if int(inputs[k]) in is_imm and find(int(inputs[k])) != u}
             for u, members_ in units.items()}
    order: list[int] = []
    done: set[int] = set()
    unit_rank = {u: max((int(rank[r]) for r in members_), default=0) if rank is not None
                 else 0 for u, members_ in units.items()}
    while len(done) < len(units):
        ready = sorted(u for u in units if u not in done and needs[u] <= done)
        if not ready:
            ready = [_cycle_break(needs, done, unit_rank)]
        for u in ready[:1]:
            order.append(u)
            done.add(u)
    out_rows: list[int] = []
    after: list[int] = [0]
    groups: list[int] = []
    settled: set[int] = set()
    for u in order:
        for r in units[u]:
            out_rows.append(r)
            after.append(len(groups))
        for g in range(n_groups):
            if present[g] and find(present[g][0]) == u:
                groups.append(g)
                settled.add(g)
        after[-1] = len(groups)
    groups.extend(g for g in range(n_groups) if g not in settled)
    after.append(len(groups))
    return {"immediate_rows": _frozen(np.array(out_rows, np.int32)),
            "immediate_after": _frozen(np.array(after, np.int32)),
            "immediate_groups": _frozen(np.array(groups, np.int32))}


def _cycle_break(needs: dict[int, set[int]], done: set[int], unit_rank: dict[int, int]
                 ) -> int:
    """The unit to compute next when none is ready: of the reads that close a cycle
    among the units left (u needs v, and v needs u again through other units), the one
    from the highest-ranked v; u goes first and reads v's value of the step before."""
    left = {u: {v for v in vs if v not in done} for u, vs in needs.items() if u not in done}

    def reach(u: int) -> set[int]:
        seen, todo = set(), [u]
        while todo:
            for v in left[todo.pop()]:
                if v not in seen:
                    seen.add(v)
                    todo.append(v)
        return seen

    reaches = {u: reach(u) for u in left}
    closing = [(-unit_rank[v], u, v) for u in left for v in left[u] if u in reaches[v]]
    return min(closing)[1] if closing else min(left)
