"""Random switch networks: a first guess for a stage that chooses between two skills.

ATTACK chooses between MOVE TO LIGHT and STRIKE, FIGHT OR FLIGHT between ATTACK and
RETREAT; each pair is a pandemonium group, so the new skill only has to say which one
runs. A switch network says it from one eye: a threshold on the eye's reading, often
latched (a `sum` node fed by its own output, so the first reading over the level holds
from then on), drives one skill's sigma node, and its complement the other's: the
second skill runs until the eye first reads over the level, then the first. Measured
on seed 3's FIGHT OR FLIGHT (docs/results.md): an upward eye over 0.9, latched, scored
0.340 where the evolved switch reached 0.272; unlatched, the eye of a rolling body
turned away and back and the creature dithered (at most 0.030); a sigma held at 0.5
instead of 1 ran its skill at half strength and struck nothing. Evolution starting from
the bare creature has to find the eye, the level, the latch and both wires at once;
EvolutionSettings.switch_networks puts such guesses into generation 0.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits, grown_brain_nodes
from esp.genome.random import random_unit
from esp.genome.sync import grow_eye
from esp.genome.types import BrainNode, Genome

LATCH_PROBABILITY = 0.5
NEW_EYE_PROBABILITY = 0.5
LEVEL_RANGE = (0.05, 0.95)


def random_switch_network(rng: np.random.Generator, genome: Genome, skills: tuple[str, str],
                          limits: MorphologyLimits = DEFAULT_LIMITS,
                          new_eyes: bool = True) -> Genome:
    """The creature with a switch between two learned skills (module docstring): an eye
    (a new one on the root facing a random way, when `new_eyes` and the limits allow,
    else one it has), threshold, maybe a latch, and the switch into one skill's sigma
    node, its complement into the other's. The creature unchanged if it has no eye to
    use or no room for the nodes."""
    sigma = {k.name: k.sigma for k in genome.skills}
    # room for an eye node, a threshold, a latch and a complement
    if not all(name in sigma for name in skills) or \
            grown_brain_nodes(genome.brain) + 4 > limits.max_brain_nodes:
        return genome
    genome, eye = _an_eye(rng, genome, limits, new_eyes)
    if eye is None:
        return genome
    nid = genome.next_id()
    level = float(rng.uniform(*LEVEL_RANGE))
    nodes = [BrainNode(id=nid, type="threshold", params={"level": level}, inputs=(eye,))]
    switch = nid
    if rng.random() < LATCH_PROBABILITY:
        nodes.append(BrainNode(id=nid + 1, type="sum", inputs=(nid, nid + 1)))
        switch = nid + 1
    off = BrainNode(id=switch + 1, type="complement", inputs=(switch,))
    nodes.append(off)
    on_skill, off_skill = skills if rng.random() < 0.5 else skills[::-1]
    extra = {sigma[on_skill]: switch, sigma[off_skill]: off.id}
    brain = tuple(replace(n, inputs=n.inputs + (extra[n.id],)) if n.id in extra else n
                  for n in genome.brain)
    return replace(genome, brain=brain + tuple(nodes))


def _an_eye(rng: np.random.Generator, genome: Genome, limits: MorphologyLimits,
            new_eyes: bool) -> tuple[Genome, int | None]:
    """(genome, photoreceptor node id): a new eye on the root half the time (if allowed
    and there is room), else one the creature has; None if it has none."""
    eyes = [n.id for n in genome.brain if n.type == "photoreceptor"]
    room = len(genome.photoreceptors) < limits.max_photoreceptors
    if new_eyes and room and (not eyes or rng.random() < NEW_EYE_PROBABILITY):
        grown, eye = grow_eye(genome, random_unit(rng), limits.max_segments)
        if eye is not None:
            return grown, eye
    if not eyes:
        return genome, None
    return genome, int(eyes[int(rng.integers(len(eyes)))])
