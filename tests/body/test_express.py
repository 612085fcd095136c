"""Expression geometry: recursion, reflection, scale, caps (esp.body.express)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from body_genomes import box, capsule, edge, mirrored_pair, sphere, two_segments

from esp.body import shapes
from esp.body.express import JOINT_CLEARANCE, JOINT_GAP, express, joint_gap
from esp.errors import ExpressionError
from esp.genome.limits import MorphologyLimits
from esp.genome.types import Genome, Photoreceptor

MIRROR = np.array([1.0, -1.0, 1.0])


def _world(seg, local) -> np.ndarray:
    return np.asarray(seg.position) + seg.rotation_matrix @ np.asarray(local)


def test_reflexive_edge_repeats_up_to_the_recursive_limit():
    g = Genome(root=1, segments=(sphere(1, 0.05, limit=4),), joints=(edge(2, 1, 1),))
    plan = express(g)
    assert len(plan.segments) == 4
    xs = [s.position[0] for s in plan.segments]
    # Each sphere sits one diameter plus the gap (which grows with its radius) further on.
    assert np.allclose(np.diff(xs), 0.1 + JOINT_GAP + JOINT_CLEARANCE * 0.05)
    assert [s.parent for s in plan.segments] == [None, 0, 1, 2]


def test_reflexive_legs_on_two_edges_give_the_product_of_counts():
    g = Genome(
        root=1,
        segments=(box(1), capsule(2, limit=3)),
        joints=(
            edge(3, 1, 2, anchor=(0, 1, 0)),
            edge(4, 1, 2, anchor=(0, 1, 0), reflect=True),
            edge(5, 2, 2, anchor=(1, 0, 0)),
        ),
    )
    plan = express(g)
    assert len(plan.segments) == 1 + 2 * 3
    assert [s.joint_gene for s in plan.segments] == [None, 3, 5, 5, 4, 5, 5]


def test_child_surface_touches_the_attachment_point_plus_gap():
    g = Genome(
        root=1,
        segments=(box(1), capsule(2)),
        joints=(edge(3, 1, 2, anchor=(1, 0.4, 0.2), orientation=(0.3, 0.5, -0.2)),),
    )
    root, child = express(g).segments
    attach = shapes.surface_point("box", root.size, (1, 0.4, 0.2))
    # The joint anchor is the attachment point on the parent's surface.
    assert np.allclose(_world(child, child.joint_anchor), attach)
    # The child's nearest point along the face normal (+x) is the joint gap beyond it.
    normal = child.rotation_matrix.T @ [1, 0, 0]
    e = shapes.extent_along("capsule", child.size, normal)
    gap = joint_gap("capsule", child.size, normal)
    assert gap > JOINT_GAP
    assert np.isclose(child.position[0] - e, attach[0] + gap)


def test_reflection_mirrors_positions_muscles_and_receptors_across_parent_y0():
    plan = express(mirrored_pair())
    root, leg, mirror_leg = plan.segments
    assert np.allclose(mirror_leg.position, MIRROR * np.asarray(leg.position))
    for s in plan.segments:
        assert np.isclose(np.linalg.det(s.rotation_matrix), 1.0)  # always proper
    # Mirrored rotation: R' D' = M R D M-conjugated; check by mapping a probe point.
    probe = np.array([0.01, 0.02, 0.03])
    assert np.allclose(
        _world(mirror_leg, probe * np.asarray(mirror_leg.flip)),
        MIRROR * _world(leg, probe * np.asarray(leg.flip)),
    )
    r0, r1 = plan.receptors
    assert (r0.segment, r1.segment) == (1, 2)
    assert np.allclose(_world(mirror_leg, r1.position), MIRROR * _world(leg, r0.position))
    f0 = leg.rotation_matrix @ r0.facing
    f1 = mirror_leg.rotation_matrix @ r1.facing
    assert np.allclose(f1, MIRROR * f0)
    m0, m1 = plan.muscles
    assert np.isclose(m0.rest_length, m1.rest_length)
    assert np.allclose(_world(root, m1.parent_point), MIRROR * _world(root, m0.parent_point))
    assert np.allclose(_world(mirror_leg, m1.child_point), MIRROR * _world(leg, m0.child_point))


def test_reflected_joint_anchor_and_axis_are_mirrored():
    plan = express(mirrored_pair())
    _, leg, mirror_leg = plan.segments
    assert np.allclose(
        _world(mirror_leg, mirror_leg.joint_anchor), MIRROR * _world(leg, leg.joint_anchor)
    )
    a0 = leg.rotation_matrix @ leg.joint_axis
    a1 = mirror_leg.rotation_matrix @ mirror_leg.joint_axis
    # A hinge axis is a line: the mirror image up to sign.
    assert np.isclose(abs(a1 @ (MIRROR * a0)), 1.0)


def test_scale_compounds_down_the_tree_and_is_clamped():
    limits = MorphologyLimits(half_size=(0.03, 0.4))
    g = Genome(root=1, segments=(sphere(1, 0.1, limit=5),), joints=(edge(2, 1, 1, scale=0.6),))
    radii = [s.size[0] for s in express(g, limits=limits).segments]
    expected = [max(0.1 * 0.6**k, 0.03) for k in range(5)]
    assert np.allclose(radii, expected)
    assert radii[-1] == 0.03  # 0.1 * 0.6^4 = 0.013 is clamped


def test_over_the_segment_cap_is_an_expression_error():
    g = Genome(root=1, segments=(sphere(1, limit=4),), joints=(edge(2, 1, 1),))
    assert len(express(g, max_segments=4).segments) == 4
    with pytest.raises(ExpressionError, match="cap"):
        express(g, max_segments=3)
    with pytest.raises(ExpressionError):
        express(g, limits=MorphologyLimits(max_segments=2))


@pytest.mark.parametrize("joint_type", ["prismatic", "cylindrical"])
def test_slide_joints_slide_along_the_attachment_normal_with_a_half_size_range(joint_type):
    _, child = express(two_segments(joint_type)).segments
    assert np.allclose(child.rotation_matrix @ child.joint_axis, [1, 0, 0])
    e = shapes.extent_along("capsule", child.size, child.rotation_matrix.T @ [1, 0, 0])
    assert np.allclose(child.slide_range, (-0.5 * e, 0.5 * e))


@pytest.mark.parametrize("joint_type", ["fixed", "revolute", "spherical"])
def test_other_joint_types_have_no_explicit_range(joint_type):
    _, child = express(two_segments(joint_type)).segments
    assert child.slide_range is None and child.joint_type == joint_type


def test_receptor_refs_count_instances_of_their_segment():
    g = Genome(
        root=1,
        segments=(sphere(1, limit=3),),
        joints=(edge(2, 1, 1),),
        photoreceptors=(Photoreceptor(id=3, segment=1, direction=(0, 0, 1)),),
    )
    plan = express(g)
    assert [r.ref.instance for r in plan.receptors] == [0, 1, 2]
    assert all(np.allclose(r.position, (0, 0, 0.05)) for r in plan.receptors)


def test_lowest_point_and_body_length_of_a_single_box():
    g = Genome(root=1, segments=(box(1, size=(0.1, 0.05, 0.03)),))
    plan = express(g)
    assert np.isclose(plan.lowest_point, -0.03)
    diagonal = 2 * math.hypot(0.1, 0.05)
    assert diagonal * 0.99 < plan.body_length <= diagonal + 1e-12


@pytest.mark.parametrize("size", [(0.1, -0.05, 0.03), (0.1, float("nan"), 0.03)])
def test_bad_segment_size_is_an_expression_error(size):
    with pytest.raises(ExpressionError, match="size"):
        express(Genome(root=1, segments=(box(1, size=size),)))


def test_zero_anchor_is_an_expression_error():
    g = Genome(root=1, segments=(box(1), capsule(2)), joints=(edge(3, 1, 2, anchor=(0, 0, 0)),))
    with pytest.raises(ExpressionError, match="anchor"):
        express(g)
