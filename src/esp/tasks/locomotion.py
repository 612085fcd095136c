"""FORWARD LOCOMOTION (paper section 4.1).

Fitness interleaves an efficiency score into a discretised speed score:
    fitness = step * (floor(s / step) + e) / s_max
s is the speed of the creature's centre of mass over the measured period, taken as
straight-line horizontal displacement over time (so circling or jittering in place
earns nothing), less the larger displacement of its two twins (esp.tasks.twins: every
muscle slack, and every muscle held at its mean activation), capped at s_max; e in
[0, 1] is efficiency, 1 / (1 + cost of transport), with cost of transport = muscle work
/ (mass * g * distance). Speed is the primary factor; among creatures of about the same
speed the efficient one wins. With `max_press` m > 0 the fitness is also multiplied by
min(1, m / the hardest 50-ms floor force in body weights): a light-footed gait keeps
its score, so that a later STRIKE's blow can be told from its steps. With `unit_length`
u > 0, s (and step and s_max with it) is counted in lengths of max(u, the body length)
per second rather than in metres: the held-out criterion asks a body length per second,
and a body longer than u earns its score only by walking as many of its own lengths as
a body of u metres walks metres (seed 12's 1.17-m body met the metre target at 1.03 of
its lengths per second and fell under 1 on two held-out floors); a shorter body is still
paid in metres, so a body gains nothing by shrinking below u. Measured once (seed 12,
u = 1: the body shrank to 1.00 m and passed no more floors; docs/results.md), so off
in the paper syllabus.

What cannot be cheated, and why:
- measurement starts after `settle` seconds, and whatever distance a twin covers
  (falling over, then rolling on as a rigid wheel, creeping down its own imbalance
  with its muscles held, bouncing, solver artefacts) is subtracted, so only travel that
  changing muscle activations produce is paid for;
- a creature slower than one `step` before the twins are subtracted scores 0 (and its
  twins are not even rolled out);
- a creature without working muscles cannot move on flat ground after settling;
- limbs flung above the speed cap, non-finite states and MuJoCo warnings end the
  rollout as a failure (fitness 0), see esp.sim.rollout;
- segments that interpenetrate when built are excluded from colliding with each other
  (esp.body.mjcf), so no energy comes from overlap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from esp.tasks.registry import Scenario, Task, flat_ground, press_scale, register_task

GRAVITY = 9.81


@dataclass(frozen=True, kw_only=True)
class ForwardParams:
    """duration: measured seconds. settle: seconds before measurement starts.
    step: speed discretisation (the paper's sigma), m/s. max_speed: s_max, m/s.
    friction_spread: s > 0 also trains on floors of friction 1 / (1 + s) and 1 + s
    (esp.tasks.registry.training_frictions); fitness is the mean over the floors.
    floors: how many floors with s > 0 (odd, at least 3), spaced in ratio.
    max_press: m > 0 scales the score by min(1, m / the hardest floor force over 50 ms
    while measured, in body weights), 0 leaves it alone (esp.tasks.registry.press_scale).
    unit_length: u > 0 counts speed, step and max_speed in lengths of max(u, the body
    length) per second, 0 in metres per second (module docstring)."""

    duration: float = 10.0
    settle: float = 1.0
    step: float = 0.01
    max_speed: float = 1.5
    friction_spread: float = 0.0
    floors: int = 3
    max_press: float = 0.0
    unit_length: float = 0.0


def paid_length(params: ForwardParams, body_length: float) -> float:
    """The length, in metres, that speed is counted in (1 m without `unit_length`)."""
    return max(params.unit_length, body_length) if params.unit_length > 0 else 1.0


def forward_fitness(speed: float, efficiency: float, step: float, max_speed: float) -> float:
    """step * (floor(min(speed, max_speed) / step) + efficiency) / max_speed."""
    s = min(max(speed, 0.0), max_speed)
    e = min(max(efficiency, 0.0), 1.0)
    return step * (math.floor(s / step + 1e-9) + e) / max_speed


def efficiency(work: float, mass: float, distance: float) -> float:
    """1 / (1 + cost of transport); 0 when the creature did not move."""
    if distance <= 1e-9 or mass <= 0.0:
        return 0.0
    return 1.0 / (1.0 + work / (mass * GRAVITY * distance))


def horizontal_travel(result) -> tuple[float, np.ndarray]:
    """Straight-line horizontal displacement of the centre of mass during measurement."""
    delta = np.asarray(result.com[-1][:2]) - np.asarray(result.settled_com[:2])
    return float(np.hypot(delta[0], delta[1])), delta


@register_task
class ForwardLocomotion(Task):
    name = "forward"
    Params = ForwardParams
    twins = ("slack", "statue")

    def scenarios(self, params: ForwardParams, rng: np.random.Generator):
        return flat_ground(params)

    def needs_twins(self, params: ForwardParams, scenario: Scenario, result) -> bool:
        return horizontal_travel(result)[0] / scenario.duration >= params.step

    def score(self, params: ForwardParams, scenario: Scenario, result, built, twins=None):
        distance, delta = horizontal_travel(result)
        if not self.needs_twins(params, scenario, result):
            # Slower than one discretisation step before any twin is subtracted: nothing
            # here can count (and the twin rollouts were skipped).
            distance = 0.0
        passive_distance = max((horizontal_travel(t)[0] for t in (twins or {}).values()),
                               default=0.0)
        distance = max(0.0, distance - passive_distance)
        speed = distance / scenario.duration
        mass = float(built.model.body_subtreemass[built.root_body])
        eff = efficiency(float(result.muscle_work), mass, distance)
        scale, peak = press_scale(result, built, params.max_press)
        length = built.plan.body_length
        paid = speed / paid_length(params, length)
        fitness = scale * forward_fitness(paid, eff, params.step, params.max_speed)
        return fitness, {
            "speed": speed,
            "paid_speed": paid,
            "peak_body_weights": peak,
            "passive_speed": passive_distance / scenario.duration,
            "efficiency": eff,
            "body_lengths_per_second": speed / length if length > 0 else 0.0,
            "heading": math.atan2(delta[1], delta[0]),
        }
