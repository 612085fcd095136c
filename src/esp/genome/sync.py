"""Keeping a genome's parts consistent after any change (Sims 1994; paper sections 2.4, 2.5).

`collect_garbage` drops what can no longer be reached: segment genes unreachable from the
root, joints whose ends are gone, muscles on missing joints, receptors on missing
segments and dangling brain wires. `sync_special_nodes` makes the brain hold exactly one
effector and one length sensor per phenotype muscle and one photoreceptor node per
phenotype receptor ("for each muscle, one node is added to the brain ...", section 2.5).
"""

from __future__ import annotations

from dataclasses import replace

from esp.brain.nodes import NODE_TYPES
from esp.genome.expand import DEFAULT_MAX_SEGMENTS, expand
from esp.genome.types import BrainNode, Genome, Photoreceptor, Ref

SENSOR_TYPES = ("muscle_length", "photoreceptor")
PHENOTYPE_TYPES = ("muscle", "muscle_length", "photoreceptor")


def collect_garbage(genome: Genome) -> Genome:
    """Drop every element that nothing reachable from the root can use."""
    out_edges: dict[int, list[int]] = {}
    seg_ids = {s.id for s in genome.segments}
    for j in genome.joints:
        if j.parent in seg_ids and j.child in seg_ids:
            out_edges.setdefault(j.parent, []).append(j.child)
    reachable, todo = set(), [genome.root] if genome.root in seg_ids else []
    while todo:
        s = todo.pop()
        if s not in reachable:
            reachable.add(s)
            todo.extend(out_edges.get(s, []))
    segments = tuple(s for s in genome.segments if s.id in reachable)
    joints = tuple(j for j in genome.joints if j.parent in reachable and j.child in reachable)
    joint_ids = {j.id for j in joints}
    muscles = tuple(m for m in genome.muscles if m.joint in joint_ids)
    receptors = tuple(p for p in genome.photoreceptors if p.segment in reachable)
    genes = {("muscle", m.id) for m in muscles} | {("photoreceptor", p.id) for p in receptors}
    brain = [n for n in genome.brain
             if n.ref is None or (n.ref.kind, n.ref.gene) in genes]
    return _drop_dangling(replace(genome, segments=segments, joints=joints, muscles=muscles,
                                  photoreceptors=receptors), brain)


def _drop_dangling(genome: Genome, brain: list[BrainNode]) -> Genome:
    """Set the brain, removing wires to nodes that are gone and skill entries for them."""
    ids = {n.id for n in brain}
    fixed = tuple(n if all(x in ids for x in n.inputs)
                  else replace(n, inputs=tuple(x for x in n.inputs if x in ids))
                  for n in brain)
    skills = tuple(replace(k, nodes=tuple(x for x in k.nodes if x in ids))
                   for k in genome.skills if k.sigma in ids)
    names = {k.name for k in skills}
    pandemonium = tuple(g for g in (tuple(x for x in grp if x in names)
                                    for grp in genome.pandemonium) if g)
    return replace(genome, brain=fixed, skills=skills, pandemonium=pandemonium)


def phenotype_refs(genome: Genome, max_segments: int = DEFAULT_MAX_SEGMENTS
                   ) -> tuple[list[Ref], list[Ref]]:
    """(muscle refs, receptor refs) of the expressed creature, in expansion order."""
    instances = expand(genome, max_segments)
    muscles_on: dict[int, list[int]] = {}
    for m in genome.muscles:
        muscles_on.setdefault(m.joint, []).append(m.id)
    receptors_on: dict[int, list[int]] = {}
    for p in genome.photoreceptors:
        receptors_on.setdefault(p.segment, []).append(p.id)
    muscle_refs, receptor_refs, seen = [], [], {}
    for inst in instances:
        if inst.joint is not None:
            for mid in muscles_on.get(inst.joint, []):
                muscle_refs.append(Ref(kind="muscle", gene=mid, instance=inst.ordinal))
        k = seen.get(inst.segment, 0)
        seen[inst.segment] = k + 1
        for pid in receptors_on.get(inst.segment, []):
            receptor_refs.append(Ref(kind="photoreceptor", gene=pid, instance=k))
    return muscle_refs, receptor_refs


def _driver_for(ref: Ref, brain: list[BrainNode]) -> tuple[int, ...]:
    # Deterministic pick: an internal node if any, else a sensor; spread by the ref.
    internal = [n.id for n in brain if not NODE_TYPES[n.type].special]
    pool = internal or [n.id for n in brain if n.type in SENSOR_TYPES]
    if not pool:
        return ()
    return (pool[(ref.gene * 7919 + ref.instance) % len(pool)],)


def sync_special_nodes(genome: Genome, max_segments: int = DEFAULT_MAX_SEGMENTS) -> Genome:
    """Add missing effector/sensor nodes, drop those whose phenotype is gone.

    Kept nodes stay where they are; new nodes are appended in phenotype order (all length
    sensors and receptors first, so a new effector may be wired to one). ExpressionError
    if the genome exceeds the segment cap.
    """
    muscle_refs, receptor_refs = phenotype_refs(genome, max_segments)
    wanted = {("muscle", r) for r in muscle_refs} | {("muscle_length", r) for r in muscle_refs}
    wanted |= {("photoreceptor", r) for r in receptor_refs}
    brain, have = [], set()
    for n in genome.brain:
        if n.type in PHENOTYPE_TYPES:
            key = (n.type, n.ref)
            if key not in wanted or key in have:
                continue
            have.add(key)
        brain.append(n)
    next_id = genome.next_id()
    additions = ([("muscle_length", r) for r in muscle_refs]
                 + [("photoreceptor", r) for r in receptor_refs])
    for type_name, ref in additions:
        if (type_name, ref) not in have:
            brain.append(BrainNode(id=next_id, type=type_name, ref=ref))
            next_id += 1
    for ref in muscle_refs:
        if ("muscle", ref) not in have:
            brain.append(BrainNode(id=next_id, type="muscle", ref=ref,
                                   inputs=_driver_for(ref, brain)))
            next_id += 1
    return _drop_dangling(genome, brain)


def normalize(genome: Genome, max_segments: int = DEFAULT_MAX_SEGMENTS) -> Genome:
    """collect_garbage, then sync_special_nodes."""
    return sync_special_nodes(collect_garbage(genome), max_segments)


def grow_eye(genome: Genome, direction, max_segments: int = DEFAULT_MAX_SEGMENTS
             ) -> tuple[Genome, int | None]:
    """(genome with a new photoreceptor on the root facing `direction`, the id of its
    brain node); (genome unchanged, None) if the root expresses no receptor for it."""
    gene = Photoreceptor(id=genome.next_id(), segment=genome.root,
                         direction=tuple(float(x) for x in direction))
    grown = normalize(replace(genome, photoreceptors=genome.photoreceptors + (gene,)),
                      max_segments)
    new = [n.id for n in grown.brain if n.type == "photoreceptor" and n.ref is not None
           and n.ref.gene == gene.id]
    return (grown, new[0]) if new else (genome, None)


def in_sync(genome: Genome, max_segments: int = DEFAULT_MAX_SEGMENTS) -> bool:
    """True if the brain's special nodes match the phenotype exactly (one each)."""
    muscle_refs, receptor_refs = phenotype_refs(genome, max_segments)
    wanted = sorted([("muscle", r.gene, r.instance) for r in muscle_refs]
                    + [("muscle_length", r.gene, r.instance) for r in muscle_refs]
                    + [("photoreceptor", r.gene, r.instance) for r in receptor_refs])
    have = sorted((n.type, n.ref.gene, n.ref.instance) for n in genome.brain
                  if n.type in PHENOTYPE_TYPES and n.ref is not None)
    return wanted == have
