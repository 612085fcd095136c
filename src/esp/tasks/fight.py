"""ATTACK, RETREAT and FIGHT OR FLIGHT (paper sections 4.7, 4.9 and 4.10).

Every scene holds a target (esp.sim.world.Target), perceived through the lights its
discs carry, placed at a relative angle from the creature's locomotion direction
(esp.tasks.light.face_locomotion). W is the body weight, L the body length, distances
are horizontal, from the centre of mass to the target's edge (its centre less the disc
radius).

ATTACK (4 directions: ATTACK_ANGLES, or `directions` n evenly spaced ones from the
locomotion heading; a vulnerable disc `distance` away): "distance from
the target when the first sufficiently strong ground impact occurs (with a penalty for
producing such an impact when the scene contains no light)". An impact is the first
measured physics step whose ground force (the floor's and the disc's: a blow on the disc
strikes the ground there), averaged over 50 ms (esp.sim.rollout), reaches
the creature's impact level max(impact_ratio, gait_peak + impact_margin) W: the blow of
a full-marks STRIKE, above anything its gaits press (genome.gait_peak, measured before
STRIKE; without it, impact_ratio alone).
    score    = clip(1 - d_impact / d0, 0, 1)     d0 at the start (with miss_lengths m > 0,
               min(d0, m L): an impact m body lengths out earns nothing); without an impact
               approach_credit * clip(1 - d_closest / d0, 0, 1) (0 by default: shaping
               may set it for early generations, so approaching pays before striking does)
    passive  a scenario scores 0 if the slack twin (muscles off) reaches such an impact
             after settling: then the body's own fall makes it
    dark     one more run with no light: an impact there costs `dark_penalty`
    fitness  = max(0, mean(scores of the lit runs) - dark_penalty * impact in the dark)
RETREAT (RETREAT_ANGLES, denser near the front; a dangerous stack `distance` away):
"maximize its average distance from a light target", with the penalties of TURN FROM
LIGHT for an initial wrong-direction move:
    gain     = mean_t (d(t) - d0), less the larger of the twins' (never below 0)
    approach = the most it came closer than d0 in the first `early` s
    wrong    = the wrong-way heading change of TURN FROM LIGHT in the first `early` s
    score    = clip(gain / (full_gain L) - wrong_weight (approach / L + wrong / (pi/2)), 0, 1)
    touching the stack destroys the creature: score 0.
FIGHT OR FLIGHT (FIGHT_ANGLES, n = 4 directions, or `directions`; at each one run with
the disc, scored as an ATTACK run, and one with the stack, scored as a RETREAT run): with
f+ the mean over directions of the better of the two scores and f- the mean of the worse,
    fitness  = (f+ + 2n f-) / (2n + 1)
so one perfect worse-score is worth more than perfect better-scores everywhere.
With distance_spread s > 0 (all three) the targets are not all `distance` away but
distance * (1 + s * k), k from the *_SPREAD table of the task: a blow timed by how long
the creature has walked misses, one timed by what it sees does not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from esp.sim.world import DISC_RADIUS, Scene, Target
from esp.tasks.light import (
    face_locomotion,
    heading_errors,
    measured,
    polar,
    target_xy,
    wrong_turn,
)
from esp.tasks.registry import Scenario, Task, body_weight, register_task

ATTACK_ANGLES = (0.0, 90.0, 180.0, -90.0)
RETREAT_ANGLES = (0.0, 20.0, -20.0, 50.0, -50.0, 120.0, -120.0)
FIGHT_ANGLES = (0.0, 90.0, 180.0, -90.0)
# With distance_spread s, each target is distance * (1 + s * k) away, k per angle; mirror
# angles get opposite k, so neither side is always the near one (as MOVE_SPREAD).
ATTACK_SPREAD = (1.0, 1.0, -1.0, -1.0)
RETREAT_SPREAD = (0.0, 1.0, -1.0, -1.0, 1.0, 1.0, -1.0)
FIGHT_SPREAD = ATTACK_SPREAD


def spaced_directions(n: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(angles, spread factors) of n directions 360 / n degrees apart from the heading:
    ATTACK_ANGLES and ATTACK_SPREAD for n = 4; a direction on the left (0 to 180
    degrees, 0 included) is the far one, its mirror image the near one."""
    turns = [360.0 * k / n for k in range(int(n))]
    angles = tuple(a - 360.0 if a > 180.0 else a for a in turns)
    return angles, tuple(1.0 if a < 180.0 else -1.0 for a in turns)


@dataclass(frozen=True, kw_only=True)
class FightParams:
    """duration, settle: s. distance: m from the start to the target's centre.
    impact_ratio: floor force, in body weights, that makes a ground impact (ATTACK).
    dark_penalty: cost of an impact in the scene with no light (ATTACK).
    full_gain: mean distance gained, in body lengths, that earns full marks (RETREAT).
    early: seconds in which coming closer or turning the wrong way is penalised;
    wrong_weight: the weight of those penalties (RETREAT).
    approach_credit: shaping for ATTACK: the share of the approach a lit run with no
    impact earns (0: the task as the paper states it, no impact scores 0).
    impact_margin: body weights above the creature's gait peak (genome.gait_peak) that
    an impact must reach, when that is above impact_ratio (ATTACK).
    distance_spread: s > 0 places each target at distance * (1 + s * k), k from
    RETREAT_SPREAD or spaced_directions (ATTACK_SPREAD for 4) per direction, so that when to strike
    has to come from what the creature sees, not from how long it has walked.
    miss_lengths: body lengths from the target at which an impact scores 0, where that
    is nearer than the start (0: the start distance always, so a blow 2 body lengths
    short of a far disc still earns most of its worth; the held-out criterion is one
    body length, whatever the disc's distance) (ATTACK, FIGHT OR FLIGHT's disc).
    directions: how many lit runs (ATTACK) or direction pairs (FIGHT OR FLIGHT), evenly
    spaced (spaced_directions): the paper's 4, or more, so that one evaluation says more
    about a creature than four discs can."""

    duration: float = 12.0
    settle: float = 1.0
    distance: float = 2.5
    impact_ratio: float = 3.0
    dark_penalty: float = 0.5
    full_gain: float = 2.0
    early: float = 2.0
    wrong_weight: float = 1.0
    approach_credit: float = 0.0
    impact_margin: float = 0.5
    distance_spread: float = 0.0
    miss_lengths: float = 0.0
    directions: int = 4


def impact_level(params, genome) -> float:
    """Body weights a ground impact must reach for this creature: above its gaits."""
    gait = getattr(genome, "gait_peak", None)
    if gait is None:
        return params.impact_ratio
    return max(params.impact_ratio, float(gait) + params.impact_margin)


def target_scenario(params, kind: str, angle: float, distance: float | None = None,
                    name: str | None = None) -> Scenario:
    """A scene with one target of `kind` at relative `angle` (degrees)."""
    d = params.distance if distance is None else distance
    return Scenario(name=name or f"{kind} {angle:+g} deg {d:g} m",
                    scene=Scene(targets=(Target(kind=kind, position=polar(angle, d)),)),
                    duration=params.duration, settle=params.settle,
                    impact_ratio=params.impact_ratio if kind == "disc" else 0.0,
                    info={"angle": angle, "distance": d, "stack": float(kind == "stack")})


def spread_targets(params, kind: str, angles, spread) -> list[Scenario]:
    """One `kind` target scenario per angle, at the distance its spread factor gives."""
    return [target_scenario(params, kind, a, distance=params.distance
                            * (1.0 + params.distance_spread * k))
            for a, k in zip(angles, spread, strict=True)]


def dark_scenario(params, name: str = "no light") -> Scenario:
    return Scenario(name=name, scene=Scene(), duration=params.duration, settle=params.settle,
                    impact_ratio=params.impact_ratio, info={"dark": 1.0})


def edge_distance(xy, scenario: Scenario, result) -> float:
    centre = target_xy(result, scenario)
    return max(0.0, float(np.hypot(*(np.asarray(xy[:2]) - centre))) - DISC_RADIUS)


def attack_fitness(d_impact: float | None, d0: float) -> float:
    """clip(1 - d_impact / d0, 0, 1); 0 without an impact."""
    if d_impact is None or d0 <= 0:
        return 0.0
    return float(np.clip(1.0 - d_impact / d0, 0.0, 1.0))


def attack_score(params, scenario, result, built, twins) -> tuple[float, dict]:
    length = max(float(built.plan.body_length), 1e-6)
    slack = (twins or {}).get("slack")
    passive = bool(slack is not None
                   and slack.max_floor_force >= scenario.impact_ratio * body_weight(built))
    if scenario.info.get("dark"):
        hit = result.impact_step is not None and not passive
        return (-params.dark_penalty if hit else 0.0), {"impact": hit, "dark": True}
    d0 = edge_distance(result.settled_com, scenario, result)
    d_hit = (None if result.impact_step is None
             else edge_distance(result.impact_com, scenario, result))
    scale = min(d0, params.miss_lengths * length) if params.miss_lengths > 0 else d0
    fitness = 0.0 if passive else attack_fitness(d_hit, scale)
    start = measured(result, scenario.settle)
    # How near it came tells a missed approach from a strike that never came.
    closest = min((edge_distance(c, scenario, result) for c in np.asarray(result.com)[start:]),
                  default=d0)
    if d_hit is None and params.approach_credit > 0 and not passive:
        fitness = params.approach_credit * attack_fitness(closest, d0)
    return fitness, {"impact": d_hit is not None, "passive_impact": passive,
                     "impact_level_body_weights": scenario.impact_ratio,
                     "start_distance": d0, "impact_distance": d_hit,
                     "impact_body_lengths": None if d_hit is None else d_hit / length,
                     "closest_body_lengths": closest / length,
                     "destroyed": result.destroyed}


def attack_needs_twins(params, scenario, result) -> bool:
    """Whether the slack twin can matter: it only ever takes a score away (a passive
    impact voids a lit run's score and excuses an impact in the dark), so a run with no
    impact, and no approach credit to lose, scores 0 without it."""
    if result.impact_step is not None:
        return True
    return params.approach_credit > 0 and not scenario.info.get("dark")


def retreat_needs_twins(result, scenario, early: float) -> bool:
    """A destroyed creature, or one that ended no further away on average, scores 0
    whatever its twins did (they are subtracted)."""
    return not result.destroyed and _gain(result, scenario, early)[0] > 0.0


def _gain(result, scenario, early: float) -> tuple[float, float, float, float]:
    """(mean gain, approach in the first `early` s, final gain, d0), m."""
    start = measured(result, scenario.settle)
    com = np.asarray(result.com)[start:, :2]
    d = np.array([edge_distance(c, scenario, result) for c in com])
    times = np.asarray(result.times)[start:]
    window = times <= times[0] + early
    return (float(np.mean(d - d[0])), float(max(0.0, np.max(d[0] - d[window]))),
            float(d[-1] - d[0]), float(d[0]))


def retreat_fitness(gain: float, passive: float, approach: float, wrong: float,
                    length: float, params) -> float:
    """clip((gain - max(0, passive)) / (full_gain L) - wrong_weight (approach / L +
    wrong / (pi / 2)), 0, 1)."""
    if params.full_gain <= 0 or length <= 0:
        return 0.0
    value = (gain - max(0.0, passive)) / (params.full_gain * length)
    value -= params.wrong_weight * (approach / length + wrong / (math.pi / 2))
    return float(np.clip(value, 0.0, 1.0))


def retreat_score(params, scenario, result, built, twins) -> tuple[float, dict]:
    length = max(float(built.plan.body_length), 1e-6)
    gain, approach, final, d0 = _gain(result, scenario, params.early)
    errors = heading_errors(result, scenario, away=True)
    wrong = wrong_turn(result, scenario, errors, params.early)
    passive = max((_gain(t, scenario, params.early)[0] for t in (twins or {}).values()),
                  default=0.0)
    fitness = 0.0 if result.destroyed else retreat_fitness(gain, passive, approach, wrong,
                                                           length, params)
    return fitness, {"mean_gain": gain, "passive_gain": passive, "approach": approach,
                     "wrong_turn": wrong, "final_gain_body_lengths": final / length,
                     "start_distance": d0, "destroyed": result.destroyed}


class _Targeted(Task):
    Params = FightParams

    def adapt(self, params, scenarios, genome, plan):
        level = impact_level(params, genome)
        return [replace(s, impact_ratio=level) if s.impact_ratio > 0 else s
                for s in face_locomotion(scenarios, genome, plan)]


@register_task
class Attack(_Targeted):
    """Move to the target and strike the ground there (section 4.7)."""

    name = "attack"
    twins = ("slack",)

    def scenarios(self, params, rng: np.random.Generator):
        return spread_targets(params, "disc", *spaced_directions(params.directions)) + [
            dark_scenario(params)]

    def needs_twins(self, params, scenario, result) -> bool:
        return attack_needs_twins(params, scenario, result)

    def score(self, params, scenario, result, built, twins=None):
        return attack_score(params, scenario, result, built, twins)

    def combine(self, params, scores):
        lit, dark = scores[:-1], scores[-1] if scores else 0.0
        return max(0.0, float(np.mean(lit)) + dark) if lit else 0.0


@register_task
class Retreat(_Targeted):
    """Maximise the average distance from the (dangerous) target (section 4.9)."""

    name = "retreat"
    twins = ("slack", "statue")

    def scenarios(self, params, rng: np.random.Generator):
        return spread_targets(params, "stack", RETREAT_ANGLES, RETREAT_SPREAD)

    def needs_twins(self, params, scenario, result) -> bool:
        return retreat_needs_twins(result, scenario, params.early)

    def score(self, params, scenario, result, built, twins=None):
        return retreat_score(params, scenario, result, built, twins)


def fight_fitness(pair_scores) -> float:
    """(f+ + 2n f-) / (2n + 1) over n (vulnerable, dangerous) score pairs."""
    pairs = np.asarray(pair_scores, np.float64).reshape(-1, 2)
    n = len(pairs)
    if n == 0:
        return 0.0
    f_plus, f_minus = pairs.max(axis=1).mean(), pairs.min(axis=1).mean()
    return float((f_plus + 2 * n * f_minus) / (2 * n + 1))


@register_task
class FightOrFlight(_Targeted):
    """Attack the vulnerable disc, flee the dangerous stack (section 4.10)."""

    name = "fight_or_flight"
    twins = ("slack", "statue")

    def scenarios(self, params, rng: np.random.Generator):
        discs = spread_targets(params, "disc", *spaced_directions(params.directions))
        stacks = spread_targets(params, "stack", *spaced_directions(params.directions))
        return [s for pair in zip(discs, stacks, strict=True) for s in pair]

    def needs_twins(self, params, scenario, result) -> bool:
        if scenario.info.get("stack"):
            return retreat_needs_twins(result, scenario, params.early)
        return attack_needs_twins(params, scenario, result)

    def score(self, params, scenario, result, built, twins=None):
        if scenario.info.get("stack"):
            return retreat_score(params, scenario, result, built, twins)
        return attack_score(params, scenario, result, built, twins)

    def combine(self, params, scores):
        return fight_fitness(scores)
