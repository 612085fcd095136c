"""STRIKE (paper section 4.6): "deliver a strike to the ground underneath it" (the
paper's creature jumps), new muscles allowed.

Measured from contact forces: the rollout records the largest creature-floor normal
force after settling, averaged over esp.sim.rollout.IMPACT_WINDOW (50 ms), so what
counts is the impulse of a blow, not the one-step contact spikes a walking gait makes
(`RolloutResult.max_floor_force`, N). A creature resting on the floor presses with its
weight W = m g, so the strike is the peak in body weights beyond that, less what its
twins (esp.tasks.twins: muscles slack, muscles held at their mean) produce by falling,
toppling or bouncing:
    peak     = max floor force / W
    passive  = max(1, peak of each twin)
    fitness  = clip((peak - passive) / full_strike, 0, 1)
so standing still scores 0, and a blow `full_strike` body weights beyond anything the
body does without working its muscles scores 1. Full marks (1 + 3 = 4 W for a body
that falls no harder than it weighs) meet ATTACK's impact level (esp.tasks.fight,
impact_ratio 4): a creature that masters STRIKE has the blow ATTACK asks for. Walking
gaits measured on evolved creatures press 1.5 to 4.5 W over 50 ms (most under 4), and
their STRIKE skills 4.2 to 4.6 W, so 4 W is where a blow and a step part.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from esp.tasks.registry import Scenario, Task, flat_ground, register_task


@dataclass(frozen=True, kw_only=True)
class StrikeParams:
    """duration: measured seconds; settle: seconds before measurement starts;
    full_strike: peak floor force, in body weights beyond the passive peak, that earns
    full marks."""

    duration: float = 5.0
    settle: float = 1.0
    full_strike: float = 3.0


def body_weight(built) -> float:
    """The creature's weight, N."""
    gravity = float(np.linalg.norm(built.model.opt.gravity))
    return float(built.model.body_subtreemass[built.root_body]) * gravity


def strike_fitness(peak: float, passive: float, full_strike: float) -> float:
    """clip((peak - max(1, passive)) / full_strike, 0, 1), forces in body weights."""
    if full_strike <= 0:
        return 0.0
    return float(np.clip((peak - max(1.0, passive)) / full_strike, 0.0, 1.0))


@register_task
class Strike(Task):
    name = "strike"
    Params = StrikeParams
    twins = ("slack", "statue")

    def scenarios(self, params: StrikeParams, rng: np.random.Generator):
        return flat_ground(params)

    def score(self, params: StrikeParams, scenario: Scenario, result, built, twins=None):
        weight = body_weight(built)
        peak = float(result.max_floor_force) / weight
        passive = max((float(t.max_floor_force) / weight for t in (twins or {}).values()),
                      default=0.0)
        fitness = strike_fitness(peak, passive, params.full_strike)
        return fitness, {"peak_body_weights": peak, "passive_body_weights": passive}
