"""Random approach networks: a first guess for a stage that walks to a light with a
steering skill and a walking skill.

MOVE TO LIGHT uses TURN TO LIGHT and FORWARD LOCOMOTION. Run together, their gaits add
up in the muscles and the creature neither turns nor walks (seed 2, both sigmas at 1:
0.093 on the training lights); run one at a time they do what each was learned for. An
approach network says when to run which, from a pair of new eyes on the root mirrored
about the locomotion heading (as a steering network's, esp.genome.steer): the bearing
is the eyes' absolute difference divided by their sum, so a far, dim light gives the
same figure as a near one at the same angle; over a threshold, or while neither eye
sees a light (a light behind), the steering skill runs, otherwise the walking skill.

Hand-set on seed 2's TURN TO LIGHT creature (zoo/seed2-steer; docs/results.md), eyes
at +-30 degrees and a bearing threshold of 0.45 (about 38 degrees off the heading)
passed 11 and 10 of 12 held-out lights, where three evolved MOVE TO LIGHT runs on the
same creature passed 3 to 6; eyes at +-60 passed at most 7 (thresholds up to 0.9,
about 27 degrees), and at +-30 thresholds for 27 or 46 degrees 7 to 9. So the eyes look
ahead, and the creature walks on while the light is well inside its view.
EvolutionSettings.approach_networks puts such guesses into generation 0.

With eyes that look behind (approach_side_min/_max over 90 degrees) the same network
walks away: a light straight behind is seen alike by both eyes and the walking skill
runs, a light off to one side or ahead (seen by neither) runs the steering skill, for
RETREAT TURN FROM LIGHT.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits
from esp.genome.steer import BLIND_LEVEL, grow_mirrored_eyes
from esp.genome.types import BrainNode, Genome

SIDE_RANGE = (15.0, 60.0)    # degrees either side of the locomotion heading
BEARING_RANGE = (0.2, 0.6)   # threshold on |left - right| / (left + right)
NODES = 8                    # besides the two eye nodes


def random_approach_network(rng: np.random.Generator, genome: Genome,
                            skills: tuple[str, str], frame: tuple[np.ndarray, float, int],
                            limits: MorphologyLimits = DEFAULT_LIMITS,
                            sides: tuple[float, float] = SIDE_RANGE) -> Genome:
    """The creature with an approach network (module docstring): `skills` is (the
    steering skill, the walking skill), `frame` the built pose's (root rotation, heading
    angle, locomotion axis) that places the eyes, `sides` how far either side of the
    heading they look, in degrees. The creature unchanged if it lacks a skill or has no
    room for two eyes and the nodes."""
    genome, eyes = grow_mirrored_eyes(rng, genome, skills, frame, sides, NODES, limits)
    if eyes is None:
        return genome
    sigma = {k.name: k.sigma for k in genome.skills}
    left, right = eyes
    band = float(rng.uniform(*BEARING_RANGE))
    n = genome.next_id()
    nodes = [BrainNode(id=n, type="absolute_difference", inputs=(left, right)),
             BrainNode(id=n + 1, type="sum", inputs=(left, right)),
             BrainNode(id=n + 2, type="divide", inputs=(n, n + 1)),
             BrainNode(id=n + 3, type="threshold", params={"level": band}, inputs=(n + 2,)),
             BrainNode(id=n + 4, type="threshold", params={"level": BLIND_LEVEL},
                       inputs=(n + 1,)),
             BrainNode(id=n + 5, type="complement", inputs=(n + 4,)),
             BrainNode(id=n + 6, type="sum", inputs=(n + 3, n + 5)),   # steer
             BrainNode(id=n + 7, type="complement", inputs=(n + 6,))]  # walk
    steer, walk = skills
    extra = {sigma[steer]: n + 6, sigma[walk]: n + 7}
    brain = tuple(replace(b, inputs=b.inputs + (extra[b.id],)) if b.id in extra else b
                  for b in genome.brain)
    return replace(genome, brain=brain + tuple(nodes))
