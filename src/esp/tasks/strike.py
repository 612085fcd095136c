"""STRIKE (paper section 4.6): "deliver a strike to the ground underneath it" (the
paper's creature jumps), new muscles allowed.

Measured from contact forces, averaged over esp.sim.rollout.IMPACT_WINDOW (50 ms), so
what counts is the impulse of a blow, not the one-step contact spikes a walking gait
makes (`RolloutResult.floor_peak`, N: the largest of every step's average, per recorded
frame; the gait peak and ATTACK's impacts are judged on every step too. Read at the
frames alone, one step in ten, blows came out up to 0.5 body weights low: seed 1's
STRIKE passed 2 of 8 held-out floors so and 5 of 8 on every step). With `blows` > 1
(the default 3) a strike must come again and again: the measured period is cut into
`blows` equal parts, and the strike is the weakest part's peak. With 1 it is the
hardest blow of the period, the paper's single jump (the paper syllabus: no body tried
had a blow above ATTACK's level in every second; each had one). A creature resting on
the floor presses with its weight W = m g, so the strike is counted in body weights
beyond that, less what its twins (esp.tasks.twins: muscles slack, muscles held at their
mean) produce by falling, toppling or bouncing:
    peak_k   = largest averaged floor force in part k / W
    strike   = min_k peak_k
    passive  = max(1, the twins' largest peak)
    top      = max(passive, genome.gait_peak) + full_strike
    fitness  = clip((strike - passive) / (top - passive), 0, 1)
               (with drift_tolerance t > 0, times 1 / (1 + (drift / t)^2), drift the
               body lengths travelled: the paper's strike is a jump on the spot)
so standing still scores 0, and a blow `full_strike` body weights beyond anything the
body does without working its muscles, and beyond the hardest step of the gait it
approaches with, in every part, scores 1. The score rises from the passive level, not
from the gait peak: with 0 below the gait peak, a first STRIKE stage of a
hard-stepping creature (seed 2, gait peak 4.73) scored 0 to the last individual for
2 x 40 generations. Full marks meet ATTACK's impact level (esp.tasks.fight:
max(impact_ratio, gait_peak + impact_margin), 3 W for a light-footed creature): a
creature that masters STRIKE has the blow ATTACK asks for within one part of switching
it on. `gait_peak` (measured by the ESP method before the STRIKE stage,
esp.method.control.measure_gait_peak) is there because gaits differ: seed 1's MOVE TO
LIGHT pressed 1.9 to 2.8 W over 50 ms, seed 2's FORWARD LOCOMOTION 3.9 to 4.5 W, so for
that creature every step was a 3 W "strike", STRIKE scored 0.98 by walking and ATTACK's
first impact came within a step of the start, wherever the disc was.

With `lead_in` L > 0 the strike starts from a walk, as it does in ATTACK: floor k of n
is first walked on for L (1 + k / n) s with the creature's LEAD_SKILL alone (its
sigma node held at 1, every other skill's at 0, after `settle`), then that skill is off
and the measured one takes over. The walks end at different phases of the gait and of
every oscillator, so a blow wound up from standing at one moment of the clock scores
only where the walk happens to leave it ready (seed 2's one-blow STRIKE came 1 to 1.5
s after it took over, and in ATTACK, switched on amid a walk, never reached the level).
The twins walk the same way and go slack or still when measurement starts, so what a
body does by falling out of its walk is no strike (without that, seed 2's STRIKE
stage scored 0.525 with a creature that only stopped walking: 1.06 W from standing).
A creature without the lead skill has no walk to start from: its measured skill runs
from the start, as without a lead-in, and is measured from the lead-in's end.

ATTACK approaches its disc with MOVE TO LIGHT, and seed 1's strike trained after
FORWARD LOCOMOTION walks cleared ATTACK's level after most such walks and after none of
MOVE TO LIGHT's (docs/results.md). With `lead_light` D > 0 the walk is MOVE TO LIGHT's
(LIGHT_LEAD_SKILL) towards a light D m away at the height of a disc's light, at 360 k /
n degrees from the creature's locomotion heading on floor k (it stays there while the
strike is measured, as the disc does in ATTACK). The walking skill is held at 1 and
every learned skill it does not drive at 0; the skills it drives (its wires into their
sigma nodes, followed through: MOVE TO LIGHT's FORWARD LOCOMOTION) run free, as they do
when it runs in ATTACK, and once measured every skill the walk held runs free too (a
STRIKE may drive FORWARD LOCOMOTION, as it does in ATTACK). With `lead_disc` the light
is ATTACK's own disc, lying on the floor where the light was: a walk that reaches it
ends against or on top of a real disc, as ATTACK's approaches do, and a blow on it
counts (the disc is ground, esp.sim.rollout).

With `lead_arrive` b the walk to the light ends as soon as it has arrived, the centre
of mass within b body lengths of the light's ground point (esp.sim.rollout.Arrival),
and the strike is measured from there: the state ATTACK's switch to STRIKE finds. A
lead-in of fixed length ends anywhere along the approach or long after arrival, and
seed 8's STRIKE, learnt that way, switched on just as MOVE TO LIGHT arrived landed a
counted blow within a body length of the light after only 6 of 16 walks; learnt from
the arrival instead (`lead_arrive = 0.5`) its blows from a standstill mostly stayed
under ATTACK's level, 2 of 16 (docs/results.md), so the paper syllabus does not use it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from esp.errors import InputError
from esp.sim.rollout import Arrival
from esp.sim.world import Light, Target
from esp.tasks.fight import FightParams, impact_level
from esp.tasks.light import locomotion_angle, locomotion_axis, polar, start_heading, turn_scene
from esp.tasks.locomotion import horizontal_travel
from esp.tasks.registry import Scenario, Task, body_weight, flat_ground, register_task
from esp.tasks.turning import keep_factor, with_walk

# The skill a lead-in walks with: the paper syllabus's first, every later skill's gait;
# with a light to walk to, the skill ATTACK approaches its disc with.
LEAD_SKILL = "FORWARD LOCOMOTION"
LIGHT_LEAD_SKILL = "MOVE TO LIGHT"


@dataclass(frozen=True, kw_only=True)
class StrikeParams:
    """duration: measured seconds; settle: seconds before measurement starts;
    full_strike: peak floor force, in body weights beyond the passive peak, that earns
    full marks; blows: the equal parts of the measured period that each need a blow.
    friction_spread: s > 0 also trains on floors of friction 1 / (1 + s) and 1 + s
    (esp.tasks.registry.training_frictions); fitness is the mean over the floors.
    floors: how many floors with s > 0 (odd, at least 3), spaced in ratio.
    drift_tolerance: t > 0 multiplies the score by 1 / (1 + (drift / t)^2), drift the
    centre of mass's horizontal travel while measured in body lengths: a strike on the
    spot, not a bounding gait (0: travel is free).
    blow_tolerance: t > 0 multiplies it by 1 / (1 + (reach / t)^2), reach the body
    lengths the centre of mass has gone from where measurement started when the floor
    first takes a blow ATTACK counts (its impact level; the whole measured travel if no
    blow does): ATTACK's impact is scored where it lands, so a blow that comes late or
    carries the body off lands far from where the switch to STRIKE was; what the body
    does after the blow is free (0: not asked).
    prompt_tolerance: t > 0 (with blows = 1) scores each moment's blow by how soon it
    comes: strike_fitness of the averaged floor force at that moment times
    1 / (1 + (delay / t)^2), delay the seconds since measurement started, and the
    strike's score is the best moment's. ATTACK's switch to STRIKE fires near the disc
    and the body goes on moving until the blow, so a blow that comes late lands far
    (seed 8: blows 0.7 to 3.45 s after the switch, its misses the latest); a blow t s
    late earns half its strength (0: the hardest blow whenever it comes).
    blow_at_light: 1 measures that reach from the lead-in's light (its ground point)
    instead, and with no counted blow from where the body ends: with `lead_arrive` the
    strike takes over short of the light and is paid for landing its blow on it, as
    ATTACK pays a perfect switch (needs lead_light and blow_tolerance).
    lead_in: s > 0 walks with LEAD_SKILL before the measured skill takes over, longer
    on each floor (see above; 0: the strike starts from standing).
    lead_light: m > 0 walks with LIGHT_LEAD_SKILL instead, towards a light that far
    away (see above).
    lead_disc: 1 puts the lead-in's light on a vulnerable disc lying on the floor,
    ATTACK's own target, so a walk ends at a real disc the body bumps, climbs or
    strikes, as it does in ATTACK (a blow on it counts: the disc is ground); 0: a free
    light.
    lead_arrive: b > 0 ends the walk to the lead light once the centre of mass is within
    b body lengths of the light's ground point (at the lead-in's end at the latest):
    the strike takes over where ATTACK's approach arrives, and is measured from there
    (see above; 0: the lead-in's length alone)."""

    duration: float = 3.0
    settle: float = 0.5
    full_strike: float = 2.0
    blows: int = 3
    friction_spread: float = 0.0
    floors: int = 3
    drift_tolerance: float = 0.0
    blow_tolerance: float = 0.0
    lead_in: float = 0.0
    lead_light: float = 0.0
    lead_disc: float = 0.0
    lead_arrive: float = 0.0
    blow_at_light: float = 0.0
    prompt_tolerance: float = 0.0


def strike_fitness(peak: float, passive: float, full_strike: float, gait: float = 0.0
                   ) -> float:
    """clip((peak - floor) / (max(floor, gait) + full_strike - floor), 0, 1) with
    floor = max(1, passive), forces in body weights: 0 at what the body does without
    its muscles, 1 at `full_strike` beyond that and beyond its gait peak."""
    if full_strike <= 0:
        return 0.0
    floor = max(1.0, passive)
    top = max(floor, gait) + full_strike
    return float(np.clip((peak - floor) / (top - floor), 0.0, 1.0))


@register_task
class Strike(Task):
    name = "strike"
    Params = StrikeParams
    twins = ("slack", "statue")

    def parse_params(self, values, source: str = "<task params>"):
        params = super().parse_params(values, source)
        if params.lead_arrive > 0 and (params.lead_in <= 0 or params.lead_light <= 0):
            raise InputError(source, "lead_arrive", "needs a walk to a light to arrive "
                             "from (lead_in and lead_light above 0)")
        if params.blow_at_light > 0 and (params.lead_light <= 0 or params.blow_tolerance <= 0):
            raise InputError(source, "blow_at_light", "needs a light to land the blow on "
                             "and a tolerance to score it by (lead_light and "
                             "blow_tolerance above 0)")
        if params.prompt_tolerance > 0 and params.blows != 1:
            raise InputError(source, "prompt_tolerance", "times a single blow: needs "
                             "blows = 1")
        return params

    def scenarios(self, params: StrikeParams, rng: np.random.Generator):
        floors = flat_ground(params)
        if params.lead_in <= 0:
            return floors
        return [with_walk(with_lead_light(s, params, 360.0 * k / len(floors)),
                          params.lead_in * (1.0 + k / len(floors)))
                for k, s in enumerate(floors)]

    def adapt(self, params, scenarios, genome, plan):
        gait = getattr(genome, "gait_peak", None)
        if gait is not None:
            scenarios = [replace(s, info={**s.info, "gait_peak": float(gait)})
                         for s in scenarios]
        if plan is not None and params.lead_light > 0:  # angles from the locomotion heading
            heading = start_heading(plan, locomotion_axis(genome)) + locomotion_angle(genome)
            scenarios = [replace(s, scene=turn_scene(s.scene, heading)) for s in scenarios]
        # the rollout records where the first blow ATTACK would count lands
        level = impact_level(FightParams(), genome)
        scenarios = [replace(s, impact_ratio=level) for s in scenarios]
        walk = lead_drive(genome, LIGHT_LEAD_SKILL if params.lead_light > 0 else LEAD_SKILL)
        scenarios = [replace(s, settle_drive=walk) if s.info.get("lead_in") else s
                     for s in scenarios]
        if walk is None or plan is None or params.lead_arrive <= 0:
            return scenarios
        arrival = Arrival(light=0, radius=params.lead_arrive * float(plan.body_length))
        return [replace(s, settle_until=arrival) if s.info.get("lead_in") else s
                for s in scenarios]

    def score(self, params: StrikeParams, scenario: Scenario, result, built, twins=None):
        weight = body_weight(built)
        start = (scenario.settle if result.arrived_step is None
                 else result.arrived_step * result.timestep)
        peaks = part_peaks(result, start, max(1, int(params.blows))) / weight
        passive = max((float(t.max_floor_force) / weight for t in (twins or {}).values()),
                      default=0.0)
        gait = float(scenario.info.get("gait_peak", 0.0))
        strike = float(peaks.min())
        fitness = strike_fitness(strike, passive, params.full_strike, gait)
        delay = None
        if params.prompt_tolerance > 0:
            fitness, delay = prompt_strike(result, start, weight, params.prompt_tolerance,
                                           lambda peak: strike_fitness(
                                               peak, passive, params.full_strike, gait))
        drift = horizontal_travel(result)[0] / max(float(built.plan.body_length), 1e-6)
        if params.drift_tolerance > 0:
            fitness *= keep_factor(drift, params.drift_tolerance)
        aim = lead_point(scenario) if params.blow_at_light > 0 else None
        reach = blow_reach(result, float(built.plan.body_length), drift, aim)
        if params.blow_tolerance > 0:
            fitness *= keep_factor(reach, params.blow_tolerance)
        return fitness, {"peak_body_weights": float(result.max_floor_force) / weight,
                         "drift_body_lengths": drift, "blow_reach_body_lengths": reach,
                         "weakest_blow_body_weights": strike,
                         "blows_body_weights": [float(p) for p in peaks],
                         "passive_body_weights": passive, "gait_body_weights": gait,
                         "prompt_delay_s": delay}


def prompt_strike(result, start: float, weight: float, tolerance: float, score
                  ) -> tuple[float, float | None]:
    """The best over measured frames of score(averaged floor force / weight) times
    keep_factor(seconds since `start`, tolerance), and that frame's delay (None if no
    frame was measured)."""
    times = np.asarray(result.times)
    inside = times >= start - 1e-9
    if not inside.any():
        return 0.0, None
    delays = times[inside] - start
    forces = np.asarray(result.floor_peak)[inside] / weight
    paid = [score(float(f)) * keep_factor(float(d), tolerance)
            for f, d in zip(forces, delays, strict=True)]
    best = int(np.argmax(paid))
    return float(paid[best]), float(delays[best])


def blow_reach(result, length: float, drift: float, aim=None) -> float:
    """Body lengths from where measurement started to where the first counted blow
    landed (the rollout's impact); `drift` when there was none. With `aim` (x, y),
    from there instead, to where the body ends without a blow."""
    blown = result.impact_step is not None and result.impact_com is not None
    if not blown and (aim is None or not len(result.com)):
        return drift
    landed = result.impact_com if blown else result.com[-1]
    start = result.settled_com if aim is None else aim
    delta = np.asarray(landed[:2]) - np.asarray(start[:2])
    return float(np.hypot(*delta)) / max(length, 1e-6)


def lead_point(scenario: Scenario) -> tuple[float, float]:
    """The ground point of the lead-in's light (on its disc with lead_disc)."""
    if scenario.scene.lights:
        return tuple(scenario.scene.lights[0].position[:2])
    return tuple(scenario.scene.targets[0].position[:2])


def with_lead_light(scenario: Scenario, params: StrikeParams, angle: float) -> Scenario:
    """`scenario` with the lead-in's light (lead_light) at `angle` degrees, if any: a
    free light at a disc light's height, or with lead_disc a disc carrying it."""
    if params.lead_light <= 0:
        return scenario
    if params.lead_disc > 0:
        disc = Target(kind="disc", position=polar(angle, params.lead_light))
        scene, what = replace(scenario.scene, targets=(disc,)), "disc"
    else:
        height = Target(kind="disc", position=(0.0, 0.0)).disc_heights()[0]
        light = Light(position=polar(angle, params.lead_light, height))
        scene, what = replace(scenario.scene, lights=(light,)), "light"
    return replace(scenario, name=f"{scenario.name}, {what} {angle:+g} deg", scene=scene,
                   info={**scenario.info, "angle": angle, "distance": params.lead_light})


def lead_drive(genome, skill: str) -> dict[int, float] | None:
    """Sigma node id -> value for a walk with `skill`: 1 for it, 0 for every learned
    skill it does not drive (skills_driven_by: those run free); None if the genome has
    not learned it."""
    sigmas = {k.name: k.sigma for k in genome.skills}
    if skill not in sigmas:
        return None
    free = skills_driven_by(genome, skill)
    return {sigma: float(name == skill) for name, sigma in sigmas.items() if name not in free}


def skills_driven_by(genome, skill: str) -> set[str]:
    """The learned skills whose sigma node `skill`'s own nodes feed, and those theirs
    feed, and so on (never `skill` itself)."""
    owner = {n: k.name for k in genome.skills for n in k.nodes}
    inputs = {n.id: n.inputs for n in genome.brain}
    feeds = {k.name: {owner.get(i) for i in inputs.get(k.sigma, ())} for k in genome.skills}
    driven, todo = set(), [skill]
    while todo:
        source = todo.pop()
        for name, feeders in feeds.items():
            if source in feeders and name not in driven and name != skill:
                driven.add(name)
                todo.append(name)
    return driven


def part_peaks(result, settle: float, parts: int) -> np.ndarray:
    """The largest averaged floor force (N) in each of `parts` equal parts of the
    measured period (frames after `settle`, each with the steps since the previous
    frame); 0 for a part with no frame."""
    times = np.asarray(result.times)
    mean = np.asarray(result.floor_peak)
    start = settle - 1e-9
    end = float(times[-1]) if len(times) else settle
    edges = np.linspace(start, end + 1e-9, parts + 1)
    out = np.zeros(parts)
    for k in range(parts):
        inside = (times >= edges[k]) & (times < edges[k + 1])
        if inside.any():
            out[k] = float(mean[inside].max())
    return out
