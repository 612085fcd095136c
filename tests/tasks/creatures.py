"""Hand-made creatures for the task tests: each isolates one behaviour or one exploit."""

from __future__ import annotations

import dataclasses

from esp.brain.nodes import default_params
from esp.genome.sync import normalize
from esp.genome.types import BrainNode, Genome, Joint, Muscle, Segment


def _box(id, size, density=1000.0):
    return Segment(id=id, shape="box", size=size, density=density, friction=1.0)


def rigid_box() -> Genome:
    """One box, no joints, no muscles: nothing can move it once it has settled."""
    return normalize(Genome(root=1, segments=(_box(1, (0.15, 0.1, 0.05)),)))


def tall_pole() -> Genome:
    """A tall thin capsule standing on end: it topples at the start and must not be paid
    for the fall."""
    seg = Segment(id=1, shape="capsule", size=(0.04, 0.38, 0.0), density=1000.0, friction=1.0)
    return normalize(Genome(root=1, segments=(seg,)))


def paddler(*, joint_type: str = "revolute", strength: float = 2500.0,
            frequency: float = 2.0) -> Genome:
    """A box body with one hinged paddle behind it and two antagonist muscles driven in
    antiphase by a sinusoid: a creature that can actually crawl."""
    body = _box(1, (0.15, 0.1, 0.05))
    paddle = _box(2, (0.1, 0.08, 0.03))
    hinge = Joint(id=3, parent=1, child=2, type=joint_type, anchor=(1.0, 0.0, 0.0),
                  orientation=(1.5707963267948966, 0.0, 0.0))
    top = Muscle(id=4, joint=3, parent_point=(0.6, 0.0, 1.0), child_point=(0.0, 0.0, 1.0),
                 strength=strength)
    bottom = Muscle(id=5, joint=3, parent_point=(0.6, 0.0, -1.0), child_point=(0.0, 0.0, -1.0),
                    strength=strength)
    osc = BrainNode(id=6, type="sinusoidal",
                    params={**default_params("sinusoidal"), "frequency": frequency})
    inv = BrainNode(id=7, type="complement", inputs=(6,))
    genome = normalize(Genome(root=1, segments=(body, paddle), joints=(hinge,),
                              muscles=(top, bottom), brain=(osc, inv)))
    # Wire the two effectors in antiphase.
    brain = []
    for node in genome.brain:
        if node.type == "muscle":
            driver = 6 if node.ref.gene == 4 else 7
            node = dataclasses.replace(node, inputs=(driver,))
        brain.append(node)
    return dataclasses.replace(genome, brain=tuple(brain))


def overlapping_twins() -> Genome:
    """Two identical legs attached at the same anchor, so they interpenetrate when built:
    the overlap must not push the creature anywhere."""
    body = _box(1, (0.15, 0.1, 0.05))
    leg = _box(2, (0.1, 0.05, 0.03))
    a = Joint(id=3, parent=1, child=2, type="fixed", anchor=(1.0, 0.0, 0.0),
              orientation=(0.0, 0.0, 0.0))
    b = Joint(id=4, parent=1, child=2, type="fixed", anchor=(1.0, 0.0, 0.0),
              orientation=(0.0, 0.0, 0.3))
    return normalize(Genome(root=1, segments=(body, leg), joints=(a, b)))
