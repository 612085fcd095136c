"""Morphology limits: the legal range of every evolvable body number (paper section 2.1).

One frozen settings object is shared by validation (esp.genome.codec), random creation
(esp.genome.random) and mutation (esp.genome.mutate, whose Gaussian steps scale with each
range), and by the body builder, which clamps nothing itself: a genome that passed
validation is already inside these ranges.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from esp.genome.expand import DEFAULT_MAX_SEGMENTS


@dataclass(frozen=True, kw_only=True)
class MorphologyLimits:
    """Ranges are inclusive (low, high) pairs.

    half_size: each segment half-extent (box half sizes, sphere radius, capsule radius and
      half-length), metres, before joint scaling compounds.
    density: kg/m^3 (water is 1000).
    friction: MuJoCo sliding friction coefficient, dimensionless.
    recursive_limit: times one segment gene may appear on a root-to-leaf path (integer).
    joint_scale: factor a joint edge applies to its child's size, dimensionless.
    orientation: each XYZ Euler angle of a joint edge, radians.
    direction: each component of an anchor / attachment / receptor direction (the vector
      must also be non-zero; only its direction matters).
    muscle_strength: maximum muscle spring stiffness at activation 1, N/m.
    max_segments: cap on expressed segment instances (the expansion cap).
    max_brain_nodes: cap on the brain nodes a creature grows, sensors and effectors
      included; encapsulation's own sigma and gate nodes do not count
      (`grown_brain_nodes`), so encapsulating a skill never makes a creature invalid.
    max_muscles: cap on expressed (phenotype) muscles.
    max_photoreceptors: cap on expressed (phenotype) photoreceptors.
    max_inputs: cap on the inputs of one variable-arity (sigma) node.
    """

    half_size: tuple[float, float] = (0.03, 0.25)
    density: tuple[float, float] = (300.0, 1200.0)
    friction: tuple[float, float] = (0.2, 1.5)
    recursive_limit: tuple[int, int] = (1, 4)
    joint_scale: tuple[float, float] = (0.6, 1.4)
    orientation: tuple[float, float] = (-math.pi, math.pi)
    direction: tuple[float, float] = (-1.0, 1.0)
    muscle_strength: tuple[float, float] = (20.0, 6000.0)
    max_segments: int = DEFAULT_MAX_SEGMENTS
    max_brain_nodes: int = 200
    max_muscles: int = 48
    max_photoreceptors: int = 16
    max_inputs: int = 32


DEFAULT_LIMITS = MorphologyLimits()

# Node types only encapsulation creates (esp.method.encapsulate): a skill's sigma, a
# muscle's sigma and the gates on a skill's wires. A ten-skill creature carries dozens
# (seed 1's FIGHT OR FLIGHT champion grew to the 200-node cap, and encapsulating it added
# 6 more), so they are left out of the cap evolution grows against.
ENCAPSULATION_NODE_TYPES = frozenset({"sigma", "gate"})


def grown_brain_nodes(brain) -> int:
    """The nodes of `brain` (BrainNodes) that count against max_brain_nodes: every node
    but encapsulation's."""
    return sum(1 for n in brain if n.type not in ENCAPSULATION_NODE_TYPES)
