"""Expression: a genome's instance list becomes a body plan in space (paper section 2.2).

Geometry follows Sims 1994. A child attaches where its joint's `anchor` ray leaves the
parent's surface. The attachment frame has +x along the outward surface normal there
(the minimal rotation taking the parent's +x to it); the child's rotation is that frame
times the joint's intrinsic XYZ Euler `orientation`; the child's centre sits outward
along the normal so that its surface clears the attachment point by `joint_gap(...)`.
Sizes compound each edge's `scale` down the tree, clamped to the size limits.

Reflection mirrors a child branch across the parent's local y = 0 plane. Mirroring
makes the gene frame improper, so each segment keeps a proper rotation `R` plus an axis
flip `D` (diagonal +-1) with gene frame = R D: every gene coordinate (anchor, muscle
point, receptor direction, joint axis) is multiplied by D before use. All three shapes
are symmetric under axis flips, so the mirrored geometry is exact. A muscle on a reflected
edge has its parent end mirrored too, so a reflected edge's muscles mirror the plain
edge's.

No MuJoCo model is built here (only its math helpers are used); esp.body.mjcf turns the
plan into a model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from esp.body import shapes
from esp.errors import ExpressionError
from esp.genome.expand import expand
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits
from esp.genome.types import Genome, Ref

# Metres between a child's surface and its attachment point: adjacent segments start
# apart, so no contact force acts in the expressed pose.
JOINT_GAP = 0.002
# Adjacent segments collide, so a child flush against its parent could not turn at all:
# the gap also grows with the child's half-width across the joint (times this factor),
# which lets a box child swing about 30 degrees, a sphere about 50, before its own shape
# stops it on the parent.
JOINT_CLEARANCE = 0.6


def joint_gap(shape: str, size, normal_in_child: np.ndarray) -> float:
    """Gap between parent surface and child surface at a joint (see JOINT_CLEARANCE)."""
    n = shapes.unit(normal_in_child)
    u = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    width = max(shapes.extent_along(shape, size, u), shapes.extent_along(shape, size, v))
    return JOINT_GAP + JOINT_CLEARANCE * width
_MIRROR = np.array([1.0, -1.0, 1.0])  # reflection across local y = 0
Vec3 = tuple[float, float, float]


@dataclass(frozen=True, kw_only=True)
class SegmentPlan:
    """One expressed segment instance, in the expressed pose (root at the origin).

    size: MuJoCo geom size (m). position: world centre (m). rotation: row-major 3x3 world
    rotation of the body frame; quat: the same as (w, x, y, z). flip: the axis flip D
    applied to gene coordinates. joint_anchor / joint_axis: in this body's frame (the
    hinge axis for revolute, the slide (and hinge) axis for prismatic and cylindrical).
    slide_range: (low, high) in m for prismatic and cylindrical joints, else None.
    """

    index: int
    gene: int
    shape: str
    size: Vec3
    position: Vec3
    rotation: tuple[float, ...]
    quat: tuple[float, float, float, float]
    flip: Vec3
    density: float
    friction: float
    scale: float
    parent: int | None
    joint_gene: int | None
    joint_type: str | None
    joint_anchor: Vec3
    joint_axis: Vec3
    slide_range: tuple[float, float] | None

    @property
    def rotation_matrix(self) -> np.ndarray:
        return np.asarray(self.rotation).reshape(3, 3)


@dataclass(frozen=True, kw_only=True)
class MusclePlan:
    """One phenotype muscle: body-frame surface points on its parent and child segment
    instances, strength (N/m at activation 1) and rest length (m, expressed pose)."""

    ref: Ref
    parent: int
    child: int
    parent_point: Vec3
    child_point: Vec3
    strength: float
    rest_length: float


@dataclass(frozen=True, kw_only=True)
class ReceptorPlan:
    """One phenotype photoreceptor: body-frame surface position and unit facing."""

    ref: Ref
    segment: int
    position: Vec3
    facing: Vec3


@dataclass(frozen=True, kw_only=True)
class BodyPlan:
    """The expressed creature, everything in expansion order.

    lowest_point: z (m) of the lowest surface point in the expressed pose.
    body_length: largest horizontal extent (m) of the expressed body; tasks measure
      speed in body lengths per second.
    """

    segments: tuple[SegmentPlan, ...]
    muscles: tuple[MusclePlan, ...]
    receptors: tuple[ReceptorPlan, ...]
    lowest_point: float
    body_length: float


def euler_xyz(angles) -> np.ndarray:
    """Rotation matrix of intrinsic X-then-Y-then-Z Euler angles (MuJoCo's "xyz")."""
    a, b, c = (float(v) for v in angles)
    ca, sa, cb, sb, cc, sc = (
        math.cos(a),
        math.sin(a),
        math.cos(b),
        math.sin(b),
        math.cos(c),
        math.sin(c),
    )
    rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rz = np.array([[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]])
    return rx @ ry @ rz


def frame_from_normal(n: np.ndarray) -> np.ndarray:
    """The minimal rotation taking +x to the unit vector n (half turn about z for -x)."""
    x = np.array([1.0, 0.0, 0.0])
    c = float(x @ n)
    if c < -1.0 + 1e-9:
        return np.diag([-1.0, -1.0, 1.0])
    v = np.cross(x, n)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


def mat_to_quat(r: np.ndarray) -> tuple[float, float, float, float]:
    """(w, x, y, z) unit quaternion of a proper rotation matrix."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(r, dtype=float).reshape(-1))
    return tuple(float(v) for v in q)


def _finite_positive(value: float, what: str) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise ExpressionError(f"{what} must be positive and finite, got {value!r}")
    return v


def _t(v) -> Vec3:
    return tuple(float(x) for x in v)


def express(
    genome: Genome,
    max_segments: int | None = None,
    *,
    limits: MorphologyLimits = DEFAULT_LIMITS,
) -> BodyPlan:
    """The body plan of `genome`; ExpressionError if it cannot become a creature.

    max_segments: the expansion cap (default `limits.max_segments`, i.e.
    esp.genome.expand.DEFAULT_MAX_SEGMENTS). limits: size range compounded sizes are
    clamped to.
    """
    cap = limits.max_segments if max_segments is None else max_segments
    instances = expand(genome, cap)
    seg_genes = {s.id: s for s in genome.segments}
    joint_genes = {j.id: j for j in genome.joints}
    low, high = limits.half_size

    # Per instance: gene frame A = R D (possibly improper), centre, flip D, scale.
    frames: list[np.ndarray] = []
    centres: list[np.ndarray] = []
    flips: list[np.ndarray] = []
    sizes: list[tuple[float, ...]] = []
    segments: list[SegmentPlan] = []
    for inst in instances:
        gene = seg_genes[inst.segment]
        shapes.check_size(gene.shape, gene.size)
        density = _finite_positive(gene.density, f"segment {gene.id} density")
        friction = _finite_positive(gene.friction, f"segment {gene.id} friction")
        if inst.parent is None:
            scale = 1.0
            size = shapes.scaled_size(gene.shape, gene.size, scale, low, high)
            a, centre, flip = np.eye(3), np.zeros(3), np.ones(3)
            joint_type, anchor, axis, slide = None, (0.0, 0.0, 0.0), (0.0, 0.0, 1.0), None
        else:
            edge = joint_genes[inst.joint]
            parent = segments[inst.parent]
            scale = parent.scale * _finite_positive(edge.scale, f"joint {edge.id} scale")
            size = shapes.scaled_size(gene.shape, gene.size, scale, low, high)
            if not all(math.isfinite(float(v)) for v in edge.orientation):
                raise ExpressionError(f"joint {edge.id} orientation is not finite")
            a_p, c_p = frames[inst.parent], centres[inst.parent]
            # Attachment point and normal in the parent's gene frame.
            d = shapes.unit(edge.anchor, f"joint {edge.id} anchor")
            q = shapes.surface_point(parent.shape, sizes[inst.parent], d)
            n = shapes.surface_normal(parent.shape, sizes[inst.parent], d)
            rel = frame_from_normal(n) @ euler_xyz(edge.orientation)
            if edge.reflect:
                q, n, rel = q * _MIRROR, n * _MIRROR, _MIRROR[:, None] * rel
            e = shapes.extent_along(gene.shape, size, rel.T @ n)
            reach = e + joint_gap(gene.shape, size, rel.T @ n)
            local_centre = q + n * reach
            a = a_p @ rel
            centre = c_p + a_p @ local_centre
            flip = np.array([1.0, float(np.sign(np.linalg.det(a))), 1.0])
            r = a * flip  # A D: a proper rotation (D is its own inverse)
            world_n = a_p @ n
            anchor = _t(-reach * (r.T @ world_n))
            joint_type = edge.type
            if edge.type in ("prismatic", "cylindrical"):
                axis = _t(r.T @ world_n)
                slide = (-0.5 * e, 0.5 * e)
            else:
                axis, slide = (0.0, 0.0, 1.0), None
        r = a * flip
        frames.append(a)
        centres.append(centre)
        flips.append(flip)
        sizes.append(size)
        segments.append(
            SegmentPlan(
                index=inst.index,
                gene=gene.id,
                shape=gene.shape,
                size=shapes.mj_geom(gene.shape, size)[1],
                position=_t(centre),
                rotation=_t(r.reshape(-1)),
                quat=mat_to_quat(r),
                flip=_t(flip),
                density=density,
                friction=friction,
                scale=scale,
                parent=inst.parent,
                joint_gene=inst.joint,
                joint_type=joint_type,
                joint_anchor=anchor,
                joint_axis=axis,
                slide_range=slide,
            )
        )

    muscles = _muscles(genome, instances, segments, sizes, frames, centres)
    receptors = _receptors(genome, instances, segments, sizes)
    return BodyPlan(
        segments=tuple(segments),
        muscles=tuple(muscles),
        receptors=tuple(receptors),
        lowest_point=_lowest_point(segments),
        body_length=_body_length(segments),
    )


def _muscles(genome, instances, segments, sizes, frames, centres) -> list[MusclePlan]:
    by_joint: dict[int, list] = {}
    for m in genome.muscles:
        by_joint.setdefault(m.joint, []).append(m)
    joint_genes = {j.id: j for j in genome.joints}
    out = []
    for inst in instances:
        if inst.joint is None:
            continue
        reflect = joint_genes[inst.joint].reflect
        p, c = segments[inst.parent], segments[inst.index]
        for m in by_joint.get(inst.joint, ()):
            # The parent end is mirrored with the branch so reflected muscles are mirror pairs.
            gp = shapes.surface_point(p.shape, sizes[p.index], m.parent_point)
            gp = gp * _MIRROR if reflect else gp
            gc = shapes.surface_point(c.shape, sizes[c.index], m.child_point)
            world_a = centres[p.index] + frames[p.index] @ gp
            world_b = centres[c.index] + frames[c.index] @ gc
            out.append(
                MusclePlan(
                    ref=Ref(kind="muscle", gene=m.id, instance=inst.ordinal),
                    parent=p.index,
                    child=c.index,
                    parent_point=_t(gp * np.asarray(p.flip)),
                    child_point=_t(gc * np.asarray(c.flip)),
                    strength=_finite_positive(m.strength, f"muscle {m.id} strength"),
                    rest_length=float(np.linalg.norm(world_b - world_a)),
                )
            )
    return out


def _receptors(genome, instances, segments, sizes) -> list[ReceptorPlan]:
    by_segment: dict[int, list] = {}
    for p in genome.photoreceptors:
        by_segment.setdefault(p.segment, []).append(p)
    seen: dict[int, int] = {}
    out = []
    for inst in instances:
        ordinal = seen.get(inst.segment, 0)
        seen[inst.segment] = ordinal + 1
        s = segments[inst.index]
        flip = np.asarray(s.flip)
        for p in by_segment.get(inst.segment, ()):
            d = shapes.unit(p.direction, f"photoreceptor {p.id} direction")
            pos = shapes.surface_point(s.shape, sizes[inst.index], d)
            out.append(
                ReceptorPlan(
                    ref=Ref(kind="photoreceptor", gene=p.id, instance=ordinal),
                    segment=inst.index,
                    position=_t(pos * flip),
                    facing=_t(d * flip),
                )
            )
    return out


def _lowest_point(segments: list[SegmentPlan]) -> float:
    down = np.array([0.0, 0.0, 1.0])
    return min(
        s.position[2] - shapes.extent_along(s.shape, s.size, s.rotation_matrix.T @ down)
        for s in segments
    )


def _body_length(segments: list[SegmentPlan], directions: int = 36) -> float:
    """Largest width of the body's horizontal projection over evenly spaced headings."""
    ang = np.pi * np.arange(directions) / directions
    u = np.stack([np.cos(ang), np.sin(ang), np.zeros(directions)], axis=1)  # (H, 3)
    centres = np.array([s.position for s in segments]) @ u.T  # (N, H)
    extents = np.empty_like(centres)
    for i, s in enumerate(segments):
        local = u @ s.rotation_matrix  # rows: R^T u for every heading
        size = np.asarray(s.size)
        if s.shape == "box":
            extents[i] = np.abs(local) @ size
        elif s.shape == "capsule":
            extents[i] = size[0] + size[1] * np.abs(local[:, 2])
        else:
            extents[i] = size[0]
    width = (centres + extents).max(axis=0) - (centres - extents).min(axis=0)
    return float(width.max())
