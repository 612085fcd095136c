"""Helpers for the ready-made network tests: new eyes and sigma outputs for readings."""

from __future__ import annotations

import math

import numpy as np

from esp.brain.compile import compile_brain
from esp.brain.reference import ReferenceBrain
from esp.genome.sync import phenotype_refs


def sigma_id(genome, name):
    return next(k.sigma for k in genome.skills if k.name == name)


def new_eyes(before, after):
    old = {p.id for p in before.photoreceptors}
    return [p for p in after.photoreceptors if p.id not in old]  # left eye first


def eye_side(eye, rotation, heading):
    """Degrees from the locomotion heading (counter-clockwise, -180..180) at which a root
    eye looks in the built pose (`rotation`: the root's rotation matrix)."""
    w = np.asarray(rotation) @ np.asarray(eye.direction)
    return math.degrees(math.remainder(math.atan2(w[1], w[0]) - heading, math.tau))


def sigma_outputs(genome, eyes, readings, names):
    """The named skills' sigma outputs after a few brain steps with the two new eyes
    reading `readings` (left, right) and every other eye 0."""
    return node_outputs(genome, eyes, readings, [sigma_id(genome, n) for n in names])


def node_outputs(genome, eyes, readings, ids):
    """The outputs of the brain nodes `ids`, as sigma_outputs."""
    muscles, receptors = phenotype_refs(genome)
    spec = compile_brain(genome, muscles, receptors)
    brain = ReferenceBrain(spec, 0.005)
    value = {eyes[0].id: readings[0], eyes[1].id: readings[1]}
    signals = [value.get(r.gene, 0.0) for r in receptors]
    for step in range(8):  # each node but the sigma nodes takes one brain step
        out = brain.step(step, [0.5] * len(muscles), signals)
    return tuple(out[spec.row(i)] for i in ids)
