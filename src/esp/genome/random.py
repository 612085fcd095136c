"""Random initial creatures for evolution (Sims 1994 as used in paper section 2.1).

Two kinds, drawn half and half. A free graph: a root plus a few segment genes joined by
edges, now and then recursive or reflected. A bilateral body: a box with one or two
mirrored pairs of limbs on its sides (Sims' creatures are mostly symmetric; measured on
FORWARD LOCOMOTION, random free graphs almost never move at all, while random bilateral
bodies often crawl). Either way muscles come in antagonist pairs across each joint, and
a small brain of oscillators, constants and processing nodes drives every effector:
antagonists in antiphase, mirrored limbs in step.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from esp.brain.nodes import NODE_TYPES
from esp.errors import ExpressionError
from esp.genome.expand import expand
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits, grown_brain_nodes
from esp.genome.sync import SENSOR_TYPES, normalize
from esp.genome.types import JOINT_TYPES, SHAPES, BrainNode, Genome, Joint, Muscle, Segment

# Mostly hinges; every joint type appears now and then.
_JOINT_WEIGHTS = {"revolute": 0.55, "spherical": 0.2, "fixed": 0.05, "prismatic": 0.1,
                  "cylindrical": 0.1}
_PROCESSING = ("scale", "complement", "multiply", "sum", "difference", "threshold",
               "derivative", "delay", "absolute_difference", "switch", "divide")


def random_unit(rng: np.random.Generator) -> tuple[float, float, float]:
    """A uniformly random direction (never the zero vector), components in [-1, 1]."""
    while True:
        v = rng.normal(size=3)
        n = float(np.linalg.norm(v))
        if n > 1e-6:
            return tuple(float(x) for x in v / n)


def random_segment(rng: np.random.Generator, sid: int, limits: MorphologyLimits) -> Segment:
    lo, hi = limits.half_size
    # Log-uniform sizes; the upper part of the range is rarely useful for a first body.
    size = tuple(float(np.exp(rng.uniform(math.log(lo * 2), math.log(hi * 0.6))))
                 for _ in range(3))
    return Segment(id=sid, shape=SHAPES[int(rng.integers(len(SHAPES)))], size=size,
                   density=float(rng.uniform(*limits.density)),
                   friction=float(rng.uniform(*limits.friction)), recursive_limit=1)


def random_params(rng: np.random.Generator, type_name: str) -> dict[str, float]:
    out = {}
    for name, p in NODE_TYPES[type_name].params.items():
        v = float(rng.uniform(p.low, p.high))
        out[name] = float(round(v)) if p.integer else v
    return out


def antagonist_muscles(rng: np.random.Generator, mid: int, joint: Joint, count: int,
                       limits: MorphologyLimits) -> list[Muscle]:
    """Muscles on opposite sides of the joint: offset from the anchor along +-u."""
    a = np.array(joint.anchor) / np.linalg.norm(joint.anchor)
    u = np.cross(a, random_unit(rng))
    u = u / max(float(np.linalg.norm(u)), 1e-9)
    strength = float(np.exp(rng.uniform(math.log(200.0), math.log(limits.muscle_strength[1]))))
    out = []
    for k in range(count):
        side = 1.0 if k == 0 else -1.0
        parent = a + 0.8 * side * u
        parent = parent / np.abs(parent).max()
        # The child faces the parent with its local -x (attachment frame convention).
        child = np.array([-1.0, 0.8 * side * u[1], 0.8 * side * u[2]])
        child = child / np.abs(child).max()
        out.append(Muscle(id=mid + k, joint=joint.id,
                          parent_point=tuple(float(x) for x in parent),
                          child_point=tuple(float(x) for x in child), strength=strength))
    return out


def random_bilateral(rng: np.random.Generator, limits: MorphologyLimits = DEFAULT_LIMITS,
                     internal_nodes: tuple[int, int] = (5, 25)) -> Genome:
    """A box body with one or two mirrored pairs of limbs on its sides."""
    lo, hi = limits.half_size

    def size(*ranges):
        return tuple(float(min(max(rng.uniform(a, b), lo), hi)) for a, b in ranges)

    root = Segment(id=1, shape="box", size=size((0.08, 0.2), (0.06, 0.15), (0.03, 0.08)),
                   density=float(rng.uniform(limits.density[0], 900.0)),
                   friction=float(rng.uniform(*limits.friction)))
    segments, joints, muscles = [root], [], []
    partner: dict[int, tuple[int, bool]] = {}
    next_id = 2
    for _ in range(int(rng.integers(1, 3))):
        limb = Segment(id=next_id, shape=str(rng.choice(["box", "capsule"])),
                       size=size((0.04, 0.15), (0.03, 0.12), (0.03, 0.1)),
                       density=float(rng.uniform(limits.density[0], 900.0)),
                       friction=float(rng.uniform(*limits.friction)))
        segments.append(limb)
        edge = Joint(id=next_id + 1, parent=root.id, child=limb.id,
                     type="revolute" if rng.random() < 0.8 else "spherical",
                     anchor=(float(rng.uniform(-1, 1)), 1.0, float(rng.uniform(-1, 0.5))),
                     orientation=tuple(float(x) for x in rng.uniform(-1.5, 1.5, 3)))
        twin = replace(edge, id=next_id + 2, reflect=True)
        joints += [edge, twin]
        next_id += 3
        strength = float(np.exp(rng.uniform(math.log(500.0),
                                            math.log(limits.muscle_strength[1]))))
        pz = float(rng.uniform(-1, 1))
        pair = [Muscle(id=next_id + k, joint=edge.id, parent_point=(side, 1.0, pz),
                       child_point=random_unit(rng), strength=strength)
                for k, side in enumerate((1.0, -1.0))]
        partner[pair[1].id] = (pair[0].id, True)
        next_id += 2
        for m in pair:
            muscles += [m, replace(m, id=next_id, joint=twin.id)]
            partner[next_id] = (m.id, False)
            next_id += 1
    genome = Genome(root=root.id, segments=tuple(segments), joints=tuple(joints),
                    muscles=tuple(muscles))
    return _random_brain(rng, normalize(genome, limits.max_segments), internal_nodes, limits,
                         partner, oscillate=True)


def random_genome(rng: np.random.Generator, limits: MorphologyLimits = DEFAULT_LIMITS,
                  min_extra_segments: int = 1, max_extra_segments: int = 5,
                  internal_nodes: tuple[int, int] = (5, 25),
                  bilateral: float = 0.5) -> Genome:
    """A plausible, valid, normalized first creature within the segment cap: with
    probability `bilateral` a bilateral body, else a free graph (module docstring)."""
    if rng.random() < bilateral:
        return random_bilateral(rng, limits, internal_nodes)
    next_id = 1
    root = random_segment(rng, next_id, limits)
    next_id += 1
    segments, joints, muscles = [root], [], []
    # muscle id -> (muscle it follows, in antiphase?): antagonists on one joint move in
    # antiphase, a mirrored twin's muscles in step with the original's.
    partner: dict[int, tuple[int, bool]] = {}
    names, weights = list(_JOINT_WEIGHTS), np.array(list(_JOINT_WEIGHTS.values()))
    assert set(names) <= set(JOINT_TYPES)
    for _ in range(int(rng.integers(min_extra_segments, max_extra_segments + 1))):
        seg = random_segment(rng, next_id, limits)
        next_id += 1
        if rng.random() < 0.25:
            seg = replace(seg, recursive_limit=int(rng.integers(2, 4)))
        parent = segments[int(rng.integers(len(segments)))]
        segments.append(seg)
        anchor = random_unit(rng)
        kind = str(rng.choice(names, p=weights / weights.sum()))
        # The first edge always moves, so every creature has at least one muscle.
        if not joints and kind == "fixed":
            kind = "revolute"
        edges = [Joint(id=next_id, parent=parent.id, child=seg.id, type=kind, anchor=anchor,
                       orientation=tuple(float(x) for x in rng.uniform(-0.5, 0.5, 3)),
                       scale=float(rng.uniform(0.75, 1.0)))]
        next_id += 1
        twin = None
        if rng.random() < 0.4:
            # A reflected twin edge gives a symmetric pair of limbs: same genes, mirrored
            # across the parent's y = 0 plane by expression itself.
            twin = replace(edges[0], id=next_id, reflect=not edges[0].reflect)
            next_id += 1
        if seg.recursive_limit > 1:
            edges.append(Joint(id=next_id, parent=seg.id, child=seg.id, type=kind,
                               anchor=random_unit(rng), orientation=(0.0, 0.0, 0.0),
                               scale=float(rng.uniform(0.7, 0.95))))
            next_id += 1
        for e in edges:
            joints.append(e)
            if e.type != "fixed":
                new = antagonist_muscles(rng, next_id, e, int(rng.integers(1, 3)), limits)
                muscles.extend(new)
                next_id += len(new)
                if len(new) == 2:
                    partner[new[1].id] = (new[0].id, True)
                if twin is not None and e is edges[0]:
                    for m in new:
                        muscles.append(replace(m, id=next_id, joint=twin.id))
                        partner[next_id] = (m.id, False)
                        next_id += 1
        if twin is not None:
            joints.append(twin)
    genome = Genome(root=root.id, segments=tuple(segments), joints=tuple(joints),
                    muscles=tuple(muscles))
    genome = _fit_cap(genome, limits)
    return _random_brain(rng, normalize(genome, limits.max_segments), internal_nodes, limits,
                         partner)


def _fit_cap(genome: Genome, limits: MorphologyLimits) -> Genome:
    # Lower recursion, then drop the last edges, until the body fits every cap.
    while True:
        try:
            n_muscles = _phenotype_muscles(genome, limits)
            if n_muscles <= limits.max_muscles and 3 * n_muscles + 30 <= limits.max_brain_nodes:
                return genome
        except ExpressionError:
            pass
        deep = [s for s in genome.segments if s.recursive_limit > 1]
        if deep:
            s = deep[-1]
            genome = replace(genome, segments=tuple(
                replace(x, recursive_limit=x.recursive_limit - 1) if x is s else x
                for x in genome.segments))
        else:
            genome = replace(genome, joints=genome.joints[:-1])


def _phenotype_muscles(genome: Genome, limits: MorphologyLimits) -> int:
    instances = expand(genome, limits.max_segments)
    per_joint: dict[int, int] = {}
    for m in genome.muscles:
        per_joint[m.joint] = per_joint.get(m.joint, 0) + 1
    return sum(per_joint.get(i.joint, 0) for i in instances)


def _random_brain(rng: np.random.Generator, genome: Genome, counts: tuple[int, int],
                  limits: MorphologyLimits,
                  partner: dict[int, tuple[int, bool]] | None = None,
                  oscillate: bool = False) -> Genome:
    brain = list(genome.brain)
    muscles = [n for n in brain if n.type == "muscle"]
    new_nodes, drivers = _random_network(rng, brain, muscles, genome.next_id(), counts,
                                         limits, partner, oscillate)
    wired = {n.id: replace(n, inputs=(drivers[n.id],)) for n in muscles}
    brain = [wired.get(n.id, n) for n in brain]
    return replace(genome, brain=tuple(brain + new_nodes))


def random_skill_network(rng: np.random.Generator, genome: Genome,
                         limits: MorphologyLimits = DEFAULT_LIMITS,
                         internal_nodes: tuple[int, int] = (5, 25)) -> Genome:
    """The creature with a random network of new nodes driving every muscle, drawn as a
    first creature's brain is (oscillators straight into the muscles, antagonists on a
    joint in antiphase, mirrored limbs in step). Each driver becomes one more input of
    the sigma node in front of its muscle (esp.method.encapsulate), or, for a muscle with
    no sigma node in front (a creature with no skill yet), its only input. Earlier
    skills are untouched: their gates still feed the same sigma nodes, and with every
    skill switched off the new network alone moves the body. A later stage's generation
    0 may so hold creatures with a rhythm of their own (EvolutionSettings.fresh_networks)
    instead of only mutants of the start creature, whose new skill starts from no nodes
    at all."""
    brain = list(genome.brain)
    by_id = {n.id: n for n in brain}
    muscles = [n for n in brain if n.type == "muscle"]
    new_nodes, drivers = _random_network(rng, brain, muscles, genome.next_id(),
                                         internal_nodes, limits, _muscle_partners(genome),
                                         oscillate=True)
    changed: dict[int, BrainNode] = {}
    for n in muscles:
        front = by_id.get(n.inputs[0]) if n.inputs else None
        if front is not None and front.type == "sigma":
            sigma = changed.get(front.id, front)
            changed[front.id] = replace(sigma, inputs=sigma.inputs + (drivers[n.id],))
        else:
            changed[n.id] = replace(n, inputs=(drivers[n.id],))
    brain = [changed.get(n.id, n) for n in brain]
    return replace(genome, brain=tuple(brain + new_nodes))


def _muscle_partners(genome: Genome) -> dict[int, tuple[int, bool]]:
    """muscle gene -> (gene it follows, in antiphase?), as random_genome pairs them: the
    later muscles of a joint oppose its first; a reflected twin joint's muscles (same
    parent, child and anchor) follow the original's, in order, in step."""
    on_joint: dict[int, list[int]] = {}
    for m in sorted(genome.muscles, key=lambda m: m.id):
        on_joint.setdefault(m.joint, []).append(m.id)
    out: dict[int, tuple[int, bool]] = {}
    for ids in on_joint.values():
        for other in ids[1:]:
            out[other] = (ids[0], True)
    joints = sorted(genome.joints, key=lambda j: j.id)
    for k, a in enumerate(joints):
        for b in joints[k + 1:]:
            twin = (a.parent, a.child, tuple(a.anchor)) == (b.parent, b.child, tuple(b.anchor))
            if twin and a.reflect != b.reflect:
                for x, y in zip(on_joint.get(a.id, []), on_joint.get(b.id, []), strict=False):
                    out.setdefault(y, (x, False))
    return out


def _random_network(rng: np.random.Generator, brain: list[BrainNode],
                    muscles: list[BrainNode], next_id: int, counts: tuple[int, int],
                    limits: MorphologyLimits, partner: dict[int, tuple[int, bool]] | None,
                    oscillate: bool) -> tuple[list[BrainNode], dict[int, int]]:
    """New source and processing nodes (ids from `next_id`) and, per muscle node id, the
    node that drives it."""
    room = limits.max_brain_nodes - grown_brain_nodes(brain)
    total = min(int(rng.integers(counts[0], counts[1] + 1)), room)
    n_sources = max(1, min(total, int(rng.integers(2, 7))))
    sources = []
    for k in range(n_sources):
        kind = "sinusoidal" if k == 0 or rng.random() < 0.75 else "constant"
        params = random_params(rng, kind)
        if kind == "sinusoidal":
            # First oscillators swing wide and not too slowly: measured, a half-amplitude
            # or sub-0.5 Hz drive rarely moves a first body at all.
            params.update(amplitude=float(rng.uniform(0.6, 1.0)),
                          frequency=float(rng.uniform(0.5, 4.0)))
        sources.append(BrainNode(id=next_id, type=kind, params=params))
        next_id += 1
    readable = [n.id for n in brain if n.type in SENSOR_TYPES] + [n.id for n in sources]
    processing = []
    for _ in range(total - n_sources):
        kind = _PROCESSING[int(rng.integers(len(_PROCESSING)))]
        arity = NODE_TYPES[kind].arity or 1
        inputs = tuple(int(readable[int(rng.integers(len(readable)))]) for _ in range(arity))
        processing.append(BrainNode(id=next_id, type=kind, params=random_params(rng, kind),
                                    inputs=inputs))
        readable.append(next_id)
        next_id += 1
    drivers = [n.id for n in sources + processing]
    # Effectors in expansion order; a muscle with a partner follows the partner's driver
    # (through a shared complement node when in antiphase), so a first creature already
    # has antagonists that alternate and mirrored limbs that move together.
    partner = partner or {}
    chosen: dict[tuple[int, int], int] = {}
    inverted: dict[int, int] = {}
    budget = counts[1] - len(sources) - len(processing)
    driving: dict[int, int] = {}
    # `oscillate`: drivers straight from oscillators (a muscle fed a near-constant signal
    # never moves its limb).
    pool = [n.id for n in sources if n.type == "sinusoidal"] if oscillate else drivers
    for n in sorted(muscles, key=lambda n: (n.ref.gene, n.ref.instance)):
        driver = pool[int(rng.integers(len(pool)))]
        follow = partner.get(n.ref.gene)
        if follow is not None and (follow[0], n.ref.instance) in chosen:
            base = chosen[(follow[0], n.ref.instance)]
            if not follow[1]:
                driver = base
            elif base in inverted:
                driver = inverted[base]
            elif budget > 0:
                opposite = BrainNode(id=next_id, type="complement", inputs=(base,))
                processing.append(opposite)
                inverted[base] = driver = next_id
                next_id += 1
                budget -= 1
        chosen[(n.ref.gene, n.ref.instance)] = driver
        driving[n.id] = driver
    return sources + processing, driving
