"""Random steering networks: a first guess for a stage that steers with two turn skills.

TURN TO LIGHT and TURN FROM LIGHT choose, moment by moment, between LEFT TURN and
RIGHT TURN (a pandemonium group): turn one way while the light is on one side, the
other way while it is on the other, neither while it is where it should be. A steering
network says that with a pair of new eyes on the root, mirror images of each other
about the creature's locomotion heading (at +phi and -phi, tilted up a little): the
amount by which one eye reads brighter than the other, over a threshold, drives one
skill's sigma node, and the other way round the other's. Half the time it also turns
while neither eye sees a light at all (a light behind), through a complement of their
summed reading. Which skill gets which side is drawn at random, so half the networks
steer towards the light and half away: evolution keeps whichever the task pays for.

Hand-wired on seed 2's TURN TO LIGHT start creature (docs/results.md), eyes at +-80
degrees, a threshold of 0.05 and the search turn scored 0.844 on the training lights
and passed 10 of 12 held-out lights, where its evolved TURN TO LIGHT passed 4: a
thresholded difference turns at full strength or not at all, which suits turn gaits
that do nothing (or turn the wrong way) at half strength. Evolution starting from the
bare creature has to find both eyes and all the wires at once;
EvolutionSettings.steering_networks puts such guesses into generation 0.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits, grown_brain_nodes
from esp.genome.sync import grow_eye
from esp.genome.types import BrainNode, Genome

SIDE_RANGE = (30.0, 120.0)   # degrees either side of the locomotion heading
LIFT_RANGE = (0.0, 0.4)      # upward component of an eye's direction, before normalising
LEVEL_RANGE = (0.01, 0.2)    # threshold on one eye's reading over the other's
SEARCH_PROBABILITY = 0.5
BLIND_LEVEL = 0.02           # summed reading below which neither eye sees a light
NODES = 7                    # at most, besides the two eye nodes


def random_steering_network(rng: np.random.Generator, genome: Genome,
                            skills: tuple[str, str], frame: tuple[np.ndarray, float, int],
                            limits: MorphologyLimits = DEFAULT_LIMITS,
                            sides: tuple[float, float] = SIDE_RANGE) -> Genome:
    """The creature with a steering network between two learned skills (module
    docstring). `frame`: the built pose's root rotation matrix (root to world), the
    world angle of the locomotion heading (rad) and the locomotion axis; the eyes are
    placed from it, `sides` degrees (drawn between the two) either side of the
    heading. A creature that rolls about its y axis (axis 1) spins its root's
    other axes, so its eyes go on the axle's two ends, the only directions that keep
    their heading. The creature unchanged if it lacks a skill or has no room for two
    eyes and the nodes."""
    genome, eyes = grow_mirrored_eyes(rng, genome, skills, frame, sides, NODES, limits)
    if eyes is None:
        return genome
    sigma = {k.name: k.sigma for k in genome.skills}
    left, right = eyes
    level = float(rng.uniform(*LEVEL_RANGE))
    nid = genome.next_id()
    nodes = [BrainNode(id=nid, type="difference", inputs=(left, right)),
             BrainNode(id=nid + 1, type="threshold", params={"level": level}, inputs=(nid,)),
             BrainNode(id=nid + 2, type="difference", inputs=(right, left)),
             BrainNode(id=nid + 3, type="threshold", params={"level": level},
                       inputs=(nid + 2,))]
    left_skill, right_skill = skills if rng.random() < 0.5 else skills[::-1]
    extra = {sigma[left_skill]: [nid + 1], sigma[right_skill]: [nid + 3]}
    if rng.random() < SEARCH_PROBABILITY:
        nodes += [BrainNode(id=nid + 4, type="sum", inputs=(left, right)),
                  BrainNode(id=nid + 5, type="threshold", params={"level": BLIND_LEVEL},
                            inputs=(nid + 4,)),
                  BrainNode(id=nid + 6, type="complement", inputs=(nid + 5,))]
        extra[sigma[skills[int(rng.integers(2))]]].append(nid + 6)
    brain = tuple(replace(n, inputs=n.inputs + tuple(extra[n.id])) if n.id in extra else n
                  for n in genome.brain)
    return replace(genome, brain=brain + tuple(nodes))


def grow_mirrored_eyes(rng: np.random.Generator, genome: Genome, skills: tuple[str, str],
                       frame: tuple[np.ndarray, float, int], sides: tuple[float, float],
                       nodes: int, limits: MorphologyLimits
                       ) -> tuple[Genome, tuple[int, int] | None]:
    """(genome with a mirrored pair of new eyes on the root, their brain node ids (left,
    right)) for a network of `nodes` more nodes between two learned `skills`; (genome
    unchanged, None) if it lacks a skill, has no room for the eyes and the nodes, or
    its root expresses no eye. The steering and the approach networks start so."""
    learned = {k.name for k in genome.skills}
    if not all(name in learned for name in skills) or \
            grown_brain_nodes(genome.brain) + 2 + nodes > limits.max_brain_nodes or \
            len(genome.photoreceptors) + 2 > limits.max_photoreceptors:
        return genome, None
    rotation, heading, axis = frame
    grown, eyes = genome, []
    for local in eye_directions(rng, np.asarray(rotation), heading, axis, sides):
        grown, eye = grow_eye(grown, local, limits.max_segments)
        if eye is None:
            return genome, None
        eyes.append(eye)
    return grown, (eyes[0], eyes[1])


def eye_directions(rng: np.random.Generator, rotation: np.ndarray, heading: float,
                   axis: int, sides: tuple[float, float] = SIDE_RANGE
                   ) -> list[tuple[float, float, float]]:
    """Root-frame directions of the left and the right eye of a mirrored pair, `sides`
    degrees either side of the heading (module docstring); the approach networks' eyes
    too (esp.genome.approach)."""
    if axis == 1:
        # the axle's two ends; the left eye is the end on the heading's left
        y = rotation[:, 1]
        s = 1.0 if math.cos(heading) * y[1] - math.sin(heading) * y[0] >= 0.0 else -1.0
        return [(0.0, s, 0.0), (0.0, -s, 0.0)]
    side = math.radians(float(rng.uniform(*sides)))
    lift = float(rng.uniform(*LIFT_RANGE))
    out = []
    for angle in (heading + side, heading - side):
        world = np.array([math.cos(angle), math.sin(angle), lift])
        out.append(tuple(float(x) for x in rotation.T @ (world / np.linalg.norm(world))))
    return out

