"""Small hand-made genomes for the body tests, built from esp.genome.types directly."""

from __future__ import annotations

from esp.genome.types import Genome, Joint, Muscle, Photoreceptor, Segment


def box(id: int, size=(0.1, 0.05, 0.03), limit: int = 1) -> Segment:
    return Segment(
        id=id, shape="box", size=size, density=1000.0, friction=1.0, recursive_limit=limit
    )


def capsule(id: int, size=(0.03, 0.08, 0.0), limit: int = 1) -> Segment:
    return Segment(
        id=id, shape="capsule", size=size, density=1000.0, friction=1.0, recursive_limit=limit
    )


def sphere(id: int, r: float = 0.05, limit: int = 1) -> Segment:
    return Segment(
        id=id,
        shape="sphere",
        size=(r, 0.0, 0.0),
        density=1000.0,
        friction=1.0,
        recursive_limit=limit,
    )


def edge(
    id: int,
    parent: int,
    child: int,
    type: str = "revolute",
    anchor=(1.0, 0.0, 0.0),
    orientation=(0.0, 0.0, 0.0),
    scale: float = 1.0,
    reflect: bool = False,
) -> Joint:
    return Joint(
        id=id,
        parent=parent,
        child=child,
        type=type,
        anchor=anchor,
        orientation=orientation,
        scale=scale,
        reflect=reflect,
    )


def two_segments(joint_type: str) -> Genome:
    """A box with one capsule attached on +x by a joint of the given type."""
    return Genome(root=1, segments=(box(1), capsule(2)), joints=(edge(3, 1, 2, type=joint_type),))


def mirrored_pair() -> Genome:
    """A box with two capsule legs on +y, the second edge reflected to -y; each leg has a
    muscle and an oblique photoreceptor."""
    anchor, orient = (0.3, 1.0, 0.2), (0.4, -0.3, 0.7)
    return Genome(
        root=1,
        segments=(box(1), capsule(2)),
        joints=(
            edge(3, 1, 2, anchor=anchor, orientation=orient),
            edge(4, 1, 2, anchor=anchor, orientation=orient, reflect=True),
        ),
        muscles=(
            Muscle(
                id=5,
                joint=3,
                parent_point=(1.0, 1.0, 0.3),
                child_point=(1.0, 0.2, 1.0),
                strength=200.0,
            ),
            Muscle(
                id=6,
                joint=4,
                parent_point=(1.0, 1.0, 0.3),
                child_point=(1.0, 0.2, 1.0),
                strength=200.0,
            ),
        ),
        photoreceptors=(Photoreceptor(id=7, segment=2, direction=(0.5, -0.7, 0.4)),),
    )


def three_segment_crawler() -> Genome:
    """A flat box body with two flat box flippers on its sides (mirrored), one muscle each."""
    flipper = box(2, size=(0.06, 0.04, 0.015))
    anchor = (0.0, 1.0, 0.0)
    return Genome(
        root=1,
        segments=(box(1, size=(0.1, 0.06, 0.025)), flipper),
        joints=(
            edge(3, 1, 2, anchor=anchor),
            edge(4, 1, 2, anchor=anchor, reflect=True),
        ),
        muscles=(
            Muscle(
                id=5,
                joint=3,
                parent_point=(1.0, 1.0, 0.0),
                child_point=(0.5, 1.0, 0.0),
                strength=300.0,
            ),
            Muscle(
                id=6,
                joint=4,
                parent_point=(1.0, 1.0, 0.0),
                child_point=(0.5, 1.0, 0.0),
                strength=300.0,
            ),
        ),
    )


def ten_segment_creature() -> Genome:
    """10 segments, 8 muscles, 4 photoreceptors: a box body with four two-part legs
    (mirrored pairs, recursive shins) and a welded sphere head."""
    body = box(1, size=(0.12, 0.06, 0.03))
    leg = capsule(2, size=(0.025, 0.06, 0.0), limit=2)
    head = sphere(3, 0.04)
    fore, hind, tilt = (0.5, 1.0, 0.0), (-0.5, 1.0, 0.0), (0.0, 0.5, 0.0)
    joints = (
        edge(4, 1, 2, anchor=fore, orientation=tilt),
        edge(5, 1, 2, anchor=fore, orientation=tilt, reflect=True),
        edge(6, 1, 2, type="spherical", anchor=hind, orientation=tilt),
        edge(7, 1, 2, type="spherical", anchor=hind, orientation=tilt, reflect=True),
        edge(8, 2, 2, anchor=(0.0, 0.0, 1.0)),
        edge(9, 1, 3, type="fixed"),
    )
    muscles = tuple(
        Muscle(
            id=10 + i,
            joint=j,
            parent_point=(1.0, 1.0, 0.0),
            child_point=(1.0, 0.0, 1.0),
            strength=300.0,
        )
        for i, j in enumerate((4, 5, 6, 7))
    ) + (
        Muscle(
            id=20,
            joint=8,
            parent_point=(1.0, 0.0, 1.0),
            child_point=(1.0, 0.0, -1.0),
            strength=300.0,
        ),
    )
    eyes = tuple(
        Photoreceptor(id=30 + i, segment=1, direction=d)
        for i, d in enumerate(((1, 0, 0.3), (-1, 0, 0.3), (0, 1, 0.3), (0, -1, 0.3)))
    )
    return Genome(
        root=1, segments=(body, leg, head), joints=joints, muscles=muscles, photoreceptors=eyes
    )
