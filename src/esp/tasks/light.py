"""TURN TO LIGHT, MOVE TO LIGHT and TURN FROM LIGHT (paper sections 4.4, 4.5 and 4.8).

Geometry shared by every light task. The creature's locomotion heading at a frame is
the heading of its reference root axis (`genome.locomotion_axis`: x, or y for a creature
that rolls about it) plus the angle of `genome.locomotion_direction` (both measured
after FORWARD LOCOMOTION; the root's +x when unknown; esp.method.control). `adapt` lays
every scenario out so a light placed at relative angle `a` (degrees, counter-clockwise)
and distance `d` lies at `a` from the creature's locomotion heading and `d` from its
centre of mass when measurement starts (esp.sim.rollout.Facing: a gait's first strokes
may turn a creature far from its built pose, seed 2's by 97 degrees); until then it
stands where the built pose would put it. The bearing of the light is taken from the
centre of mass each frame;
the heading error e(t) is the wrapped angle from the locomotion heading to the wanted
direction (towards the light, or straight away from it), e0 = e(first measured frame).

TURN TO LIGHT ("keep the locomotion direction pointed at a point light", 4 runs at
4 headings: TO_ANGLES):
    aim(t)   = clip((|e0| - |e(t)|) / |e0|, -1, 1)       1 = on target, < 0 = worse
    score    = clip(mean_t aim(t) - max(0, twins' score), 0, 1)
TURN FROM LIGHT (the same pointed away; 13 directions denser near the front:
FROM_ANGLES; "a fitness term to discourage an initial wrong-direction turn"):
    wrong    = largest heading change the wrong way (towards the light's side) in the
               first `early` seconds, radians
    score    = clip(mean_t aim(t) - max(0, twins' score) - wrong_weight * wrong / (pi/2), 0, 1)
MOVE TO LIGHT (5 runs at 5 relative angles: MOVE_ANGLES, at distances spread by
`distance_spread`; plus, with `moving = 1`, a light that moves along a curving path for
`stop_after` seconds and then stops):
    d(t)     = horizontal distance from the centre of mass to the light's final place;
               d0 at measurement start, catch = one body length
    p(d)     = clip((d0 - max(d, catch) - max(0, twins' gain)) / (d0 - catch), 0, 1)
    score    = (p(d at reach_by of the measured time) + p(d at the end)) / 2
    With reach_by < 1 only a creature that has arrived by then, and stays, earns full
    marks: held-out lights are further away in the same time, so training asks for
    speed to spare (the paper syllabus: reach_by 0.7, for lights 1.4 times as far).
    With max_press m > 0 the score is multiplied by min(1, m / peak), peak = the hardest
    floor force over 50 ms while measured, in body weights: a soft approach keeps its
    score. ATTACK counts a blow only above the hardest step of this approach (esp.tasks.
    fight, genome.gait_peak), so a heavy-footed approach leaves no blow to strike with.
What cannot be cheated: the slack and statue twins (esp.tasks.twins) of each scenario
are scored the same way and subtracted, so toppling towards the light or rotating as
it falls earns nothing; a creature that does nothing scores 0 in every formula.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from esp.sim.rollout import Facing
from esp.sim.world import Light, Scene
from esp.tasks.registry import Scenario, Task, press_scale, register_task
from esp.tasks.turning import heading_angles, wrap

TO_ANGLES = (45.0, 135.0, -135.0, -45.0)
FROM_ANGLES = (0.0, 10.0, -10.0, 20.0, -20.0, 35.0, -35.0, 55.0, -55.0, 90.0, -90.0,
               135.0, -135.0)
MOVE_ANGLES = (0.0, 72.0, -72.0, 144.0, -144.0)
# Each MOVE TO LIGHT light's distance: distance * (1 + distance_spread * k); mirror
# angles get opposite k, so neither side is always the near one.
MOVE_SPREAD = (0.0, -1.0, 1.0, 1.0, -1.0)


# -- geometry ----------------------------------------------------------------------------
def locomotion_angle(genome) -> float:
    """Angle (rad) of the locomotion direction from the root's x axis."""
    d = getattr(genome, "locomotion_direction", None)
    return 0.0 if d is None else math.atan2(float(d[1]), float(d[0]))


def locomotion_axis(genome) -> int:
    """The root axis (0: x, 1: y) the locomotion direction is measured from."""
    return int(getattr(genome, "locomotion_axis", 0) or 0)


def start_heading(plan, axis: int = 0) -> float:
    """World heading (rad) of root axis `axis` in the expressed (built) pose."""
    rot = np.asarray(plan.segments[0].rotation_matrix)
    return math.atan2(float(rot[1, axis]), float(rot[0, axis]))


def turn_point(p, angle: float, about=(0.0, 0.0)):
    """Point p (x, y[, z]) turned by `angle` (rad) about the vertical through `about`."""
    c, s = math.cos(angle), math.sin(angle)
    x, y = float(p[0]) - about[0], float(p[1]) - about[1]
    return (about[0] + c * x - s * y, about[1] + s * x + c * y, *tuple(p[2:]))


def turn_scene(scene: Scene, angle: float) -> Scene:
    """The scene turned by `angle` (rad) about the vertical through the origin."""
    lights = tuple(dataclasses.replace(lt, position=turn_point(lt.position, angle))
                   for lt in scene.lights)
    targets = tuple(dataclasses.replace(t, position=turn_point(t.position, angle))
                    for t in scene.targets)
    return dataclasses.replace(scene, lights=lights, targets=targets)


def face_locomotion(scenarios: Sequence[Scenario], genome, plan) -> list[Scenario]:
    """Scenarios laid out so relative angles count from the locomotion heading when
    measurement starts (module docstring); each scenario's info gains `locomotion`
    (rad, from the reference axis) and `locomotion_axis`."""
    loc, axis = locomotion_angle(genome), locomotion_axis(genome)
    angle = start_heading(plan, axis) + loc
    facing = Facing(axis=axis, offset=loc, heading=angle)
    out = []
    for sc in scenarios:
        paths = tuple(None if p is None else tuple((t, turn_point(q, angle)) for t, q in p)
                      for p in sc.light_paths)
        out.append(dataclasses.replace(
            sc, scene=turn_scene(sc.scene, angle), light_paths=paths, facing=facing,
            info={**sc.info, "locomotion": loc, "locomotion_axis": float(axis)}))
    return out


def polar(angle_deg: float, distance: float, height: float | None = None):
    a = math.radians(angle_deg)
    xy = (distance * math.cos(a), distance * math.sin(a))
    return xy if height is None else (*xy, height)


def measured(result, settle: float) -> int:
    """Index of the first frame at or after `settle` seconds."""
    times = np.asarray(result.times)
    return min(int(np.searchsorted(times, settle - 1e-9)), max(len(times) - 1, 0))


def _axis(scenario: Scenario) -> int:
    return int(scenario.info.get("locomotion_axis", 0))


def target_xy(result, scenario: Scenario) -> np.ndarray:
    """(x, y) of the first target while measured: where the rollout put it (Facing)."""
    placed = getattr(result, "target_positions", None)
    if placed is not None and len(placed):
        return np.asarray(placed[0], np.float64)
    return np.asarray(scenario.scene.targets[0].position, np.float64)


def source_xy(result, scenario: Scenario, start: int) -> np.ndarray:
    """[F', 2] the light's (or target's) position per measured frame."""
    if scenario.scene.targets:
        pos = target_xy(result, scenario)
        return np.repeat(pos[None, :], len(result.times) - start, axis=0)
    return np.asarray(result.light_positions)[start:, 0, :2]


def heading_errors(result, scenario: Scenario, away: bool = False) -> np.ndarray:
    """e(t) per measured frame: wrapped angle from the locomotion heading to the light
    (or, `away`, to the direction straight away from it)."""
    start = measured(result, scenario.settle)
    heading = heading_angles(np.asarray(result.root_quat)[start:], _axis(scenario))
    heading = heading + scenario.info.get("locomotion", 0.0)
    rel = source_xy(result, scenario, start) - np.asarray(result.com)[start:, :2]
    bearing = np.arctan2(rel[:, 1], rel[:, 0]) + (math.pi if away else 0.0)
    return wrap(bearing - heading)


def aim_score(errors: np.ndarray) -> float:
    """mean_t clip((|e0| - |e(t)|) / |e0|, -1, 1); 0 for no frames or e0 = 0."""
    if len(errors) < 2 or abs(errors[0]) < 1e-9:
        return 0.0
    e0 = abs(float(errors[0]))
    return float(np.mean(np.clip((e0 - np.abs(errors)) / e0, -1.0, 1.0)))


def wrong_turn(result, scenario: Scenario, errors: np.ndarray, early: float) -> float:
    """Largest heading change (rad) against the needed turn in the first `early` s."""
    if len(errors) < 2 or abs(abs(float(errors[0])) - math.pi) < 1e-6:
        return 0.0  # straight behind (or ahead, turning away): either way is right
    start = measured(result, scenario.settle)
    times = np.asarray(result.times)[start:]
    psi = heading_angles(np.asarray(result.root_quat)[start:], _axis(scenario))
    need = math.copysign(1.0, float(errors[0]))
    window = times <= times[0] + early
    return float(max(0.0, np.max(-need * (psi[window] - psi[0]))))


def seconds_to_aim(errors: np.ndarray, times: np.ndarray, limit_deg: float = 30.0):
    """Seconds from measurement start until |e| < limit, or None if never."""
    hit = np.flatnonzero(np.abs(errors) < math.radians(limit_deg))
    return None if not len(hit) else float(times[hit[0]] - times[0])


# -- TURN TO LIGHT / TURN FROM LIGHT -----------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class TurnLightParams:
    """duration, settle: measured seconds, seconds before measurement. distance: m from
    the start to the light; height: the light's height, m. early: seconds in which a
    wrong-way turn is penalised, wrong_weight: its weight per quarter turn (TURN FROM
    LIGHT only)."""

    duration: float = 10.0
    settle: float = 1.0
    distance: float = 3.0
    height: float = 0.1
    early: float = 2.0
    wrong_weight: float = 1.0


def light_scenarios(params, angles: Sequence[float], distance: float | None = None,
                    prefix: str = "light") -> list[Scenario]:
    """One scenario per relative angle (degrees) with a fixed light."""
    d = params.distance if distance is None else distance
    return [Scenario(name=f"{prefix} {a:+g} deg {d:g} m",
                     scene=Scene(lights=(Light(position=polar(a, d, params.height)),)),
                     duration=params.duration, settle=params.settle,
                     info={"angle": a, "distance": d}) for a in angles]


class _Orient(Task):
    Params = TurnLightParams
    twins = ("slack", "statue")
    away = False
    angles: tuple[float, ...] = ()

    def scenarios(self, params, rng: np.random.Generator):
        return light_scenarios(params, self.angles)

    def adapt(self, params, scenarios, genome, plan):
        return face_locomotion(scenarios, genome, plan)

    def _raw(self, params, scenario, result) -> tuple[float, float, np.ndarray]:
        errors = heading_errors(result, scenario, self.away)
        wrong = wrong_turn(result, scenario, errors, params.early) if self.away else 0.0
        return aim_score(errors), wrong, errors

    def needs_twins(self, params, scenario, result) -> bool:
        # Twins only ever lower the score: a run that earns nothing before them is done.
        aim, wrong, _ = self._raw(params, scenario, result)
        return aim - self._penalty(params, wrong) > 0.0

    def _penalty(self, params, wrong: float) -> float:
        return params.wrong_weight * wrong / (math.pi / 2) if self.away else 0.0

    def score(self, params, scenario, result, built, twins=None):
        aim, wrong, errors = self._raw(params, scenario, result)
        passive = max((self._raw(params, scenario, t)[0] for t in (twins or {}).values()),
                      default=0.0)
        fitness = float(np.clip(aim - max(0.0, passive) - self._penalty(params, wrong),
                                0.0, 1.0))
        times = np.asarray(result.times)[measured(result, scenario.settle):]
        return fitness, {"aim": aim, "passive_aim": passive, "wrong_turn": wrong,
                         "initial_error_deg": math.degrees(abs(float(errors[0]))),
                         "final_error_deg": math.degrees(abs(float(errors[-1]))),
                         "seconds_to_aim": seconds_to_aim(errors, times)}


@register_task
class TurnToLight(_Orient):
    """Keep the locomotion direction pointed at a light (section 4.4)."""

    name = "turn_to_light"
    angles = TO_ANGLES


@register_task
class TurnFromLight(_Orient):
    """Keep the locomotion direction pointed away from a light (section 4.8)."""

    name = "turn_from_light"
    away = True
    angles = FROM_ANGLES


# -- MOVE TO LIGHT -----------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class MoveLightParams:
    """duration, settle: s. distance: m from the start to the light; height: m.
    moving: 1 adds the moving-light scenario (0 leaves it out); stop_after: seconds of
    measured time the moving light travels before it stops; sweep: degrees its path
    curves round the start point. reach_by: the share of the measured time by which the
    light should be reached: half the score is the approach made by then, half the
    approach at the end (1: only the end counts). distance_spread: s > 0 places the
    fixed lights at `distance` times MOVE_SPREAD (1, 1 - s, 1 + s, 1 + s, 1 - s), one
    factor per MOVE_ANGLES entry, so brightness alone cannot say how far away or how
    well ahead a light is. max_press: m > 0 scales the score by min(1, m / peak floor
    force in body weights), 0 leaves it alone."""

    duration: float = 12.0
    settle: float = 1.0
    distance: float = 2.5
    height: float = 0.1
    moving: float = 1.0
    stop_after: float = 6.0
    sweep: float = 90.0
    reach_by: float = 1.0
    distance_spread: float = 0.0
    max_press: float = 0.0


def moving_light(params, start_angle: float = 0.0, sweep: float | None = None,
                 distance: float | None = None, name: str = "moving light") -> Scenario:
    """A light starting `distance` away at `start_angle` that curves `sweep` degrees
    round the start while closing to 70% of the distance, then stops."""
    d = params.distance if distance is None else distance
    sweep = params.sweep if sweep is None else sweep
    t0, t1 = params.settle, params.settle + params.stop_after
    path = tuple((t0 + (t1 - t0) * k / 8,
                  polar(start_angle + sweep * k / 8, d * (1.0 - 0.3 * k / 8), params.height))
                 for k in range(9))
    return Scenario(name=f"{name} {start_angle:+g}{sweep:+g} deg", duration=params.duration,
                    scene=Scene(lights=(Light(position=path[0][1]),)),
                    settle=params.settle, light_paths=(path,),
                    info={"angle": start_angle, "distance": d, "moving": 1.0})


def distances(result, scenario: Scenario) -> np.ndarray:
    """[F'] horizontal distance, m, from the centre of mass to the light's (or target's)
    final position at each measured frame."""
    start = measured(result, scenario.settle)
    goal = source_xy(result, scenario, start)[-1]
    com = np.asarray(result.com)[start:, :2]
    return np.hypot(*(com - goal).T)


def approach(result, scenario: Scenario) -> tuple[float, float, float]:
    """(d0, d_end, d_min): distances (see `distances`) at measurement start, at the end,
    and the closest."""
    dist = distances(result, scenario)
    return float(dist[0]), float(dist[-1]), float(dist.min())


def distance_at(result, scenario: Scenario, share: float) -> float:
    """The distance (see `distances`) once `share` of the measured time has passed."""
    times = np.asarray(result.times)[measured(result, scenario.settle):]
    dist = distances(result, scenario)
    when = times[0] + share * (times[-1] - times[0])
    return float(dist[min(int(np.searchsorted(times, when - 1e-9)), len(dist) - 1)])


def move_fitness(d0: float, d_end: float, passive_gain: float, catch: float) -> float:
    """clip((d0 - max(d_end, catch) - max(0, passive_gain)) / (d0 - catch), 0, 1)."""
    if d0 <= catch:
        return 0.0
    gain = d0 - max(d_end, catch) - max(0.0, passive_gain)
    return float(np.clip(gain / (d0 - catch), 0.0, 1.0))


@register_task
class MoveToLight(Task):
    """Navigate to a light, and catch a light that moves along a curve (section 4.5)."""

    name = "move_to_light"
    Params = MoveLightParams
    twins = ("slack", "statue")

    def scenarios(self, params, rng: np.random.Generator):
        s = params.distance_spread
        out = [light_scenarios(params, (a,), distance=params.distance * (1.0 + s * k))[0]
               for a, k in zip(MOVE_ANGLES, MOVE_SPREAD, strict=True)]
        if params.moving:
            out.append(moving_light(params))
        return out

    def adapt(self, params, scenarios, genome, plan):
        return face_locomotion(scenarios, genome, plan)

    def needs_twins(self, params, scenario, result) -> bool:
        # Never closer than at the start, no score, whatever the twins do (they only
        # subtract).
        d0, _, d_min = approach(result, scenario)
        return d0 - d_min > 0.0

    def score(self, params, scenario, result, built, twins=None):
        length = max(float(built.plan.body_length), 1e-6)
        d0, d_end, d_min = approach(result, scenario)
        passive = max((approach(t, scenario)[0] - approach(t, scenario)[1]
                       for t in (twins or {}).values()), default=0.0)
        d_by = distance_at(result, scenario, params.reach_by)
        fitness = 0.5 * (move_fitness(d0, d_by, passive, length)
                         + move_fitness(d0, d_end, passive, length))
        scale, peak = press_scale(result, built, params.max_press)
        fitness *= scale
        return fitness, {"start_distance": d0, "final_distance": d_end,
                         "closest_body_lengths": d_min / length,
                         "final_body_lengths": d_end / length,
                         "reach_by_body_lengths": d_by / length, "passive_gain": passive,
                         "peak_body_weights": peak}

