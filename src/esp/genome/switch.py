"""Random switch networks: a first guess for a stage that chooses between two skills.

ATTACK chooses between MOVE TO LIGHT and STRIKE, FIGHT OR FLIGHT between ATTACK and
RETREAT; each pair is a pandemonium group, so the new skill only has to say which one
runs. A switch network says it from one eye: a threshold on the eye's reading, often
latched (a `sum` node fed by its own output, so the first reading over the level holds
from then on), drives one skill's sigma node, and its complement the other's: the
second skill runs until the eye first reads over the level, then the first (which of
the two runs first, and whether it latches, are drawn: EvolutionSettings.switch_to_second
and switch_latched give the chances). Measured on seed 3's FIGHT OR FLIGHT
(docs/results.md): an upward eye over 0.9, latched, scored 0.340 where the evolved
switch reached 0.272; unlatched, the eye of a rolling body turned away and back and the
creature dithered (at most 0.030); a sigma held at 0.5 instead of 1 ran its skill at
half strength and struck nothing. Evolution starting from
the bare creature has to find the eye, the level, the latch and both wires at once;
EvolutionSettings.switch_networks puts such guesses into generation 0.

ATTACK has to switch by distance, and a disc's light on the floor says how near it is
best to an eye that looks down: far away the light lies near the horizon, off the eye's
axis, and grows brighter only once the creature is nearly over it. So a stage can ask
for the new eye `eye_pitch` degrees above the horizontal (negative: below; at a random
heading, placed by the built pose) and a level in `levels`. Offline, on seed 1's ATTACK
start creature (runs driven by MOVE TO LIGHT, 28 discs: the four training ones and 24
held-out), the first frame an eye 60 to 75 degrees down read over 0.75 to 0.9 was
within 0.8 body lengths of the disc in 15 of the 18 approaches that came that close,
where level eyes managed 12 at best; hand-set, such a switch passed 11 of 27 held-out
ATTACK scenes where the evolved level-eye switch passed 4 (docs/results.md). FIGHT OR
FLIGHT's eye looks up instead: the stack's upper lights are in its view, the disc's
hardly (hand-set at 60 degrees up it fled 8 of 8 held-out stacks).

One eye's reading also depends on the disc's bearing, and an approach does not always
end with the disc straight ahead. With `eye_sides` the switch has two new eyes at the
pitch, mirrored `side` degrees either side of the locomotion heading, each with its own
threshold at the level, and switches when either reads over it (their sum, then the
latch). On seed 4's ATTACK start creature (runs driven by MOVE TO LIGHT, 24 held-out
discs) the first frame either of a pair 40 to 50 degrees down and 45 to 60 degrees
aside read over 0.85 to 0.925 was within a body length of the disc 22 or 23 times; the
best single eye, 21 (docs/results.md).
"""

from __future__ import annotations

import math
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
                          new_eyes: bool = True,
                          eye_pitch: tuple[float, float, np.ndarray] | None = None,
                          eye_sides: tuple[float, float, float] | None = None,
                          levels: tuple[float, float] = LEVEL_RANGE,
                          latched: float = LATCH_PROBABILITY,
                          to_second: float = 0.5) -> Genome:
    """The creature with a switch between two learned skills (module docstring): an eye
    (a new one on the root facing a random way, when `new_eyes` and the limits allow,
    else one it has), threshold (level drawn from `levels`), maybe a latch, and the
    switch into one skill's sigma node, its complement into the other's. `eye_pitch`:
    (lowest, highest pitch in degrees, the built pose's root rotation matrix): the eye
    is a new one at such a pitch whenever it can be. `eye_sides` (with `eye_pitch`):
    (fewest, most degrees either side of the heading, the locomotion heading's world
    angle in radians): two such eyes, mirrored about the heading, either one switching
    (module docstring); a single eye where there is no room for two. The creature
    unchanged if it has no eye to use or no room for the nodes. `latched`: the chance of
    a latch; `to_second`: the chance that the eye, once over the level, turns on the
    second of `skills` (the first runs until then), else the first."""
    sigma = {k.name: k.sigma for k in genome.skills}
    pair = eye_pitch is not None and eye_sides is not None and new_eyes
    # room for the eye nodes, a threshold each, their sum, a latch and a complement
    if not all(name in sigma for name in skills) or \
            grown_brain_nodes(genome.brain) + (7 if pair else 4) > limits.max_brain_nodes:
        return genome
    eyes: tuple[int, ...] | None = None
    if pair:
        genome, eyes = _a_pitched_pair(rng, genome, limits, eye_pitch, eye_sides)
    if eyes is None:
        if eye_pitch is None:
            genome, eye = _an_eye(rng, genome, limits, new_eyes)
        else:
            genome, eye = _a_pitched_eye(rng, genome, limits, new_eyes, eye_pitch)
        if eye is None:
            return genome
        eyes = (eye,)
    nid = genome.next_id()
    level = float(rng.uniform(*levels))
    nodes = [BrainNode(id=nid + k, type="threshold", params={"level": level}, inputs=(e,))
             for k, e in enumerate(eyes)]
    switch = nid
    if len(eyes) == 2:
        nodes.append(BrainNode(id=nid + 2, type="sum", inputs=(nid, nid + 1)))
        nid = switch = nid + 2
    if rng.random() < latched:
        nodes.append(BrainNode(id=nid + 1, type="sum", inputs=(nid, nid + 1)))
        switch = nid + 1
    off = BrainNode(id=switch + 1, type="complement", inputs=(switch,))
    nodes.append(off)
    # drawn so that 0.5 keeps the generator's earlier draws
    on_skill, off_skill = skills if rng.random() < 1.0 - to_second else skills[::-1]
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
    return _an_eye_it_has(rng, genome)


def _a_pitched_eye(rng: np.random.Generator, genome: Genome, limits: MorphologyLimits,
                   new_eyes: bool, eye_pitch: tuple[float, float, np.ndarray]
                   ) -> tuple[Genome, int | None]:
    """(genome, photoreceptor node id): a new eye on the root looking `eye_pitch` degrees
    above the horizontal in the built pose, at a random heading; one the creature has if
    it may not grow one or has no room; None if it has none."""
    low, high, rotation = eye_pitch
    pitch = math.radians(float(rng.uniform(low, high)))
    heading = float(rng.uniform(-math.pi, math.pi))
    if new_eyes and len(genome.photoreceptors) < limits.max_photoreceptors:
        grown, eye = grow_eye(genome, _world_to_root(rotation, pitch, heading),
                              limits.max_segments)
        if eye is not None:
            return grown, eye
    return _an_eye_it_has(rng, genome)


def _world_to_root(rotation: np.ndarray, pitch: float, heading: float) -> tuple:
    """Root-frame direction of a world direction `pitch` rad above the horizontal at
    world angle `heading` rad, in the built pose whose root rotation is `rotation`."""
    world = np.array([math.cos(pitch) * math.cos(heading),
                      math.cos(pitch) * math.sin(heading), math.sin(pitch)])
    return tuple(float(x) for x in np.asarray(rotation).T @ world)


def _a_pitched_pair(rng: np.random.Generator, genome: Genome, limits: MorphologyLimits,
                    eye_pitch: tuple[float, float, np.ndarray],
                    eye_sides: tuple[float, float, float]
                    ) -> tuple[Genome, tuple[int, int] | None]:
    """(genome, the node ids of two new eyes on the root at one pitch, mirrored about
    the locomotion heading); (genome unchanged, None) without room for both."""
    low, high, rotation = eye_pitch
    fewest, most, heading = eye_sides
    if len(genome.photoreceptors) + 2 > limits.max_photoreceptors:
        return genome, None
    pitch = math.radians(float(rng.uniform(low, high)))
    side = math.radians(float(rng.uniform(fewest, most)))
    grown, eyes = genome, []
    for angle in (heading + side, heading - side):
        grown, eye = grow_eye(grown, _world_to_root(rotation, pitch, angle),
                              limits.max_segments)
        if eye is None:
            return genome, None
        eyes.append(eye)
    return grown, (eyes[0], eyes[1])


def _an_eye_it_has(rng: np.random.Generator, genome: Genome) -> tuple[Genome, int | None]:
    """(genome, one of its photoreceptor node ids at random); None if it has none."""
    eyes = [n.id for n in genome.brain if n.type == "photoreceptor"]
    if not eyes:
        return genome, None
    return genome, int(eyes[int(rng.integers(len(eyes)))])
