"""Crossover and grafting of two parents, after Sims 1994 (paper section 2.1).

crossover: the child keeps parent `a`'s graph (its topology and wiring) and, past one
crossover point in each aligned list (segments, joints, muscles, brain nodes), takes the
gene values of parent `b`'s element at the same position. grafting: a copy of one branch
of `b` (an edge, the subgraph reachable from it, its muscles and receptors, and the
internal brain nodes that drive those muscles) is attached to a segment of `a`.
Locked parts of `a` are never touched: in the ESP method locked skills come from `a`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from esp.brain.nodes import NODE_TYPES
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits
from esp.genome.mutate import accept, locked_parts
from esp.genome.types import Genome

_SEGMENT_FIELDS = ("shape", "size", "density", "friction", "recursive_limit")
_JOINT_FIELDS = ("type", "anchor", "orientation", "scale", "reflect", "terminal_only")
_MUSCLE_FIELDS = ("parent_point", "child_point", "strength")


def _cross(rng, mine: tuple, theirs: tuple, fields, same=lambda x, y: True) -> tuple:
    point = int(rng.integers(len(mine) + 1))
    out = []
    for k, x in enumerate(mine):
        if k >= point and k < len(theirs) and not x.locked and same(x, theirs[k]):
            x = replace(x, **{f: getattr(theirs[k], f) for f in fields})
        out.append(x)
    return tuple(out)


def crossover(a: Genome, b: Genome, rng: np.random.Generator,
              limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    """A child with a's graph and, past a random point in each list, b's gene values."""
    child = replace(
        a,
        segments=_cross(rng, a.segments, b.segments, _SEGMENT_FIELDS),
        joints=_cross(rng, a.joints, b.joints, _JOINT_FIELDS),
        muscles=_cross(rng, a.muscles, b.muscles, _MUSCLE_FIELDS),
        brain=_cross(rng, a.brain, b.brain, ("params",),
                     lambda x, y: x.type == y.type and bool(x.params)))
    locks = locked_parts(a)
    # Recursive limits from b can push a's graph past the cap; keep a's then.
    return accept(child, locks, limits) or accept(a, locks, limits) or a


def graft(a: Genome, b: Genome, rng: np.random.Generator,
          limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    """a with a copy of one of b's branches attached to one of a's segments."""
    locks = locked_parts(a)
    base = accept(a, locks, limits) or a
    if not b.joints:
        return base
    edge = b.joints[int(rng.integers(len(b.joints)))]
    host = a.segments[int(rng.integers(len(a.segments)))]
    # b's subgraph reachable from the edge's child.
    out: dict[int, list] = {}
    for j in b.joints:
        out.setdefault(j.parent, []).append(j)
    branch, todo = set(), [edge.child]
    while todo:
        s = todo.pop()
        if s not in branch:
            branch.add(s)
            todo.extend(j.child for j in out.get(s, []))
    next_id = a.next_id()
    new_id: dict[int, int] = {}

    def fresh(old: int) -> int:
        nonlocal next_id
        if old not in new_id:
            new_id[old] = next_id
            next_id += 1
        return new_id[old]

    segments = tuple(replace(s, id=fresh(s.id), locked=False)
                     for s in b.segments if s.id in branch)
    joints = [replace(edge, id=fresh(edge.id), parent=host.id, child=new_id[edge.child],
                      locked=False)]
    joints += [replace(j, id=fresh(j.id), parent=new_id[j.parent], child=new_id[j.child],
                       locked=False)
               for j in b.joints if j.parent in branch and j.id != edge.id]
    muscles = tuple(replace(m, id=fresh(m.id), joint=new_id[m.joint], locked=False)
                    for m in b.muscles if m.joint in new_id)
    receptors = tuple(replace(p, id=fresh(p.id), segment=new_id[p.segment], locked=False)
                      for p in b.photoreceptors if p.segment in branch)
    brain = _driving_nodes(b, {m.id for m in b.muscles if m.joint in new_id}, fresh, new_id)
    child = replace(a, segments=a.segments + segments, joints=a.joints + tuple(joints),
                    muscles=a.muscles + muscles, photoreceptors=a.photoreceptors + receptors,
                    brain=a.brain + brain)
    synced = accept(child, locks, limits)
    if synced is None:
        return base
    # Wire each grafted muscle's new effector to the copy of its driver in b.
    drivers = {}
    for n in b.brain:
        if n.type == "muscle" and n.ref.gene in new_id and n.inputs and n.inputs[0] in new_id:
            drivers[(new_id[n.ref.gene], n.ref.instance)] = new_id[n.inputs[0]]
    wired = replace(synced, brain=tuple(
        replace(n, inputs=(drivers[(n.ref.gene, n.ref.instance)],))
        if n.type == "muscle" and not n.locked and (n.ref.gene, n.ref.instance) in drivers
        else n for n in synced.brain))
    return accept(wired, locks, limits) or synced


def _driving_nodes(b: Genome, muscle_genes: set[int], fresh, new_id) -> tuple:
    # Internal nodes upstream of the grafted muscles' effectors, copied with fresh ids;
    # wires to anything not copied are dropped.
    by_id = {n.id: n for n in b.brain}
    todo = [x for n in b.brain if n.type == "muscle" and n.ref.gene in muscle_genes
            for x in n.inputs]
    chosen: list[int] = []
    while todo and len(chosen) < 20:
        nid = todo.pop()
        n = by_id.get(nid)
        if n is None or nid in chosen or NODE_TYPES[n.type].special:
            continue
        chosen.append(nid)
        todo.extend(n.inputs)
    chosen.sort(key=lambda i: [n.id for n in b.brain].index(i))
    for nid in chosen:
        fresh(nid)
    return tuple(replace(by_id[nid], id=new_id[nid], locked=False,
                         inputs=tuple(new_id[x] for x in by_id[nid].inputs if x in new_id
                                      and x in chosen))
                 for nid in chosen)
