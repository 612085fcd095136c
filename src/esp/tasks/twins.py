"""Twin rollouts: the same creature with its muscles doing nothing useful, so a task can
refuse to pay for what the body does without working (paper section 4.1's fitness must
reward locomotion, not falling).

- the slack twin holds every muscle at zero activation: what the body does by falling,
  rolling or bouncing alone;
- the statue twin holds every muscle at its mean activation over the measured period:
  the creature's average posture, held still. A body that creeps, topples slowly or
  rolls on its own imbalance while its muscles barely change moves just as far as its
  statue, so that travel is not muscle-made either.

A slack muscle exerts exactly zero force, so the slack twin depends only on body and
scene, never on the brain; offspring that differ only in their brains share it, so it
is cached per process (a cached result is the one a fresh rollout gives, bit for bit).
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

_SLACK_CACHE: OrderedDict = OrderedDict()
_SLACK_CACHE_SIZE = 256

TWINS = ("slack", "statue")


def _effectors(genome, built) -> list[int]:
    """Effector node id of each phenotype muscle, in plan (actuator) order."""
    by_ref = {n.ref: n.id for n in genome.brain if n.type == "muscle"}
    return [by_ref.get(m.ref, -1) for m in built.plan.muscles]


def slack_twin(genome, request, scenario, built, brain, run):
    key = (request.task, tuple(sorted(request.params.items())), request.seed,
           request.max_segments, scenario.name, scenario.scene, scenario.light_paths,
           scenario.facing, genome.root, genome.segments, genome.joints)
    if key in _SLACK_CACHE:
        _SLACK_CACHE.move_to_end(key)
        return _SLACK_CACHE[key]
    slack = {n.id: 0.0 for n in genome.brain if n.type == "muscle"}
    result = run(built, brain, scenario, drive=slack)
    _SLACK_CACHE[key] = result
    if len(_SLACK_CACHE) > _SLACK_CACHE_SIZE:
        _SLACK_CACHE.popitem(last=False)
    return result


def statue_twin(genome, scenario, built, brain, active, run):
    measured = active.times >= scenario.settle
    controls = active.controls[measured] if measured.any() else active.controls
    mean = controls.mean(axis=0) if len(controls) else np.zeros(len(built.plan.muscles))
    hold = {node: float(u) for node, u in zip(_effectors(genome, built), mean, strict=True)
            if node >= 0}
    return run(built, brain, scenario, drive=hold)


def run_twins(names, genome, request, scenario, built, brain, active, run) -> dict:
    """The named twins' rollouts (see TWINS)."""
    out = {}
    for name in names:
        if name == "slack":
            out[name] = slack_twin(genome, request, scenario, built, brain, run)
        elif name == "statue":
            out[name] = statue_twin(genome, scenario, built, brain, active, run)
        else:
            raise ValueError(f"unknown twin {name!r} (known: {', '.join(TWINS)})")
    return out
