"""Graph expansion: which segment instances a genome's morphology graph expresses.

Traversal from the root follows edges in genome order (depth first). A segment gene
may appear at most `recursive_limit` times on one root-to-leaf path; an edge marked
`terminal_only` is followed only from a parent instance whose own recursion has
ended there. This is pure graph logic: geometry lives in esp.body.express.
"""

from __future__ import annotations

from dataclasses import dataclass

from esp.errors import ExpressionError
from esp.genome.types import Genome

DEFAULT_MAX_SEGMENTS = 32


@dataclass(frozen=True)
class Instance:
    """One expressed segment. `index` is its position in expansion order (0 is the root);
    `joint` is the edge gene that produced it and `ordinal` the count of earlier
    instances of that same edge gene (None for the root)."""

    index: int
    segment: int
    parent: int | None
    joint: int | None
    ordinal: int | None
    depth: int


def expand(genome: Genome, max_segments: int = DEFAULT_MAX_SEGMENTS) -> list[Instance]:
    """All expressed segment instances, root first; ExpressionError past the cap."""
    by_id = {s.id: s for s in genome.segments}
    if genome.root not in by_id:
        raise ExpressionError(f"root segment {genome.root} does not exist")
    out_edges: dict[int, list] = {s.id: [] for s in genome.segments}
    for j in genome.joints:
        if j.parent in out_edges and j.child in by_id:
            out_edges[j.parent].append(j)

    instances: list[Instance] = []
    edge_uses: dict[int, int] = {}
    # Explicit stack (not recursion) so deep graphs cannot hit Python's recursion limit.
    stack: list[tuple[int, int | None, int | None, int, dict[int, int]]] = [
        (genome.root, None, None, 0, {})
    ]
    while stack:
        seg_id, parent, joint_id, depth, counts = stack.pop()
        if len(instances) >= max_segments:
            raise ExpressionError(
                f"genome expresses more than {max_segments} segments (the segment cap)"
            )
        ordinal = None
        if joint_id is not None:
            ordinal = edge_uses.get(joint_id, 0)
            edge_uses[joint_id] = ordinal + 1
        index = len(instances)
        instances.append(Instance(index, seg_id, parent, joint_id, ordinal, depth))
        counts = dict(counts)
        counts[seg_id] = counts.get(seg_id, 0) + 1
        recursion_ended = counts[seg_id] >= by_id[seg_id].recursive_limit
        children = []
        for edge in out_edges[seg_id]:
            if edge.terminal_only and not recursion_ended:
                continue
            if counts.get(edge.child, 0) >= by_id[edge.child].recursive_limit:
                continue
            children.append((edge.child, index, edge.id, depth + 1, counts))
        # Reversed so the first edge in genome order is expanded first.
        stack.extend(reversed(children))
    return instances


def edge_instances(instances: list[Instance], joint_id: int) -> list[Instance]:
    """The instances produced by one edge gene, in ordinal order."""
    return [i for i in instances if i.joint == joint_id]


def segment_instances(instances: list[Instance], segment_id: int) -> list[Instance]:
    """The instances of one segment gene, in expansion order."""
    return [i for i in instances if i.segment == segment_id]
