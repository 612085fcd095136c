"""Skill-level control of a finished creature (paper sections 3.2 and 4).

An encapsulated skill is switched on "as a unit by using the controlling sigma node just
as if it were a single muscle". Here a skill's sigma node is held at a value for a whole
rollout (`--drive SKILL=VALUE`): the paper's user-controlled demonstrations, the fitness
of an encapsulated champion, and the locomotion direction all come from such rollouts.

Locomotion direction: the creature runs FORWARD LOCOMOTION with its sigma held at 1 on
flat ground (`measure_locomotion_direction`, `locomotion_frame`). Its reference axis is
the root's x axis, or its y axis when x does not stay horizontal and y does (a creature
that rolls about its y axis, as seed 3's does: its x axis turns over and over); the
locomotion direction is the angle from that axis's heading to the way the centre of mass
travels, averaged over the measured period one second at a time (weighted by the
distance covered), stored as (cos, sin) in `genome.locomotion_direction` with the axis
in `genome.locomotion_axis`. Averaging over the whole walk, not taking the pose when
measurement starts, matters: seed 2's root swung 97 degrees in its gait's first second
and then wobbled 30 degrees either way. The light tasks steer by the world heading it
gives at any frame (esp.tasks.light.heading_errors).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from esp.genome.types import Genome
from esp.method.encapsulate import sigma_of
from esp.tasks.evaluate import EvalRequest, Evaluation, evaluate_genome, prepare, run_scenario
from esp.tasks.turning import heading_angles, root_axis
from esp.tasks.twins import run_twins


def drive_nodes(genome: Genome, drive: Mapping[str, float]) -> dict[int, float]:
    """Skill name -> held value, as sigma node id -> held value (InputError if unknown)."""
    return {sigma_of(genome, name): float(v) for name, v in drive.items()}


def evaluate_driven(genome: Genome, request: EvalRequest,
                    drive: Mapping[str, float], scenarios=None) -> Evaluation:
    """esp.tasks.evaluate.evaluate_genome with skill sigma nodes held (`drive`), twins
    always rolled out; `scenarios` replaces the task's own (held-out tests)."""
    return evaluate_genome(genome, request, drive=drive_nodes(genome, drive),
                           scenarios=scenarios, always_twins=True)


def measure_locomotion_direction(genome: Genome, skill: str, params: Mapping | None = None,
                                 seed: int = 0) -> tuple[tuple[float, float], int] | None:
    """(direction, axis) of the creature's travel with `skill` held at 1 on the forward
    task (`locomotion_frame`); None if it does not move or fails."""
    request = EvalRequest(task="forward", params=dict(params or {}), seed=seed)
    _, _, scenarios, built, brain = prepare(genome, request)
    scenario = scenarios[0]
    result = run_scenario(built, brain, scenario, drive=drive_nodes(genome, {skill: 1.0}))
    if result.failure:
        return None
    return locomotion_frame(result.times, result.com, result.root_quat, scenario.settle)


def locomotion_frame(times, com, root_quat, settle: float, window: float = 1.0
                     ) -> tuple[tuple[float, float], int] | None:
    """(direction, axis) from a rollout's frames after `settle` s: axis 1 (root y) if the
    root x axis's horizontal part falls below half its length at some frame and y's
    smallest stays larger, else 0 (x); direction = (cos, sin) of the distance-weighted
    circular mean, over consecutive `window`-second spans, of the travel heading minus
    the axis's mean heading over the span. None if the centre of mass did not move."""
    times = np.asarray(times, np.float64)
    start = min(int(np.searchsorted(times, settle - 1e-9)), len(times) - 1)
    quat = np.asarray(root_quat, np.float64)[start:]
    xy = np.asarray(com, np.float64)[start:, :2]
    flat = [float(np.min(np.hypot(*root_axis(quat, a)[:, :2].T))) for a in (0, 1)]
    axis = 1 if flat[0] < 0.5 and flat[1] > flat[0] else 0
    psi = heading_angles(quat, axis)
    t = times[start:]
    span = max(1, int(np.searchsorted(t, t[0] + window - 1e-9)))
    total = 0j
    for k in range(0, max(1, len(t) - 1), span):
        e = min(k + span, len(t) - 1)
        dx, dy = xy[e] - xy[k]
        if e > k and math.hypot(dx, dy) > 0.0:
            rel = math.atan2(dy, dx) - float(np.mean(psi[k:e + 1]))
            total += math.hypot(dx, dy) * complex(math.cos(rel), math.sin(rel))
    if abs(total) < 1e-6:
        return None
    angle = math.atan2(total.imag, total.real)
    return (math.cos(angle), math.sin(angle)), axis


GAIT_SECONDS = 10.0  # long enough for a gait's hardest step, not just its first ones
# Directions a target task's approaches are measured at (its `directions`): seed 4's
# MOVE TO LIGHT pressed 3.33 body weights at ATTACK's 4 discs and 3.94 at 16 (discs 45
# degrees to its right among them), so at a level from 4 its approach steps counted as
# blows there
GAIT_DIRECTIONS = 16
# The walk before the gait is measured on STRIKE's floors, whatever the stage's own
# `lead_in`: the paper syllabus's 0.6 s. With a lead-in of 6 s seed 8's MOVE TO LIGHT
# had reached its light before measurement began and pressed 3.18 body weights against
# 3.52 after 0.6 s, so the level a blow must clear depended on the lead-in.
GAIT_LEAD_IN = 0.6


def measure_gait_peak(genome: Genome, params: Mapping | None = None, seed: int = 0,
                      skills: Sequence[str] | None = None,
                      scenes: Sequence[tuple[str, Mapping]] = ()) -> float | None:
    """The hardest the creature presses the floor with any of `skills` (default: all it
    has) held at 1 alone: body weights, averaged over 50 ms, the largest over the strike
    task's floors for GAIT_SECONDS (`params` are STRIKE's, walked on for GAIT_LEAD_IN
    where STRIKE has a lead-in, arrived or not) and over the scenarios of
    each (task, params) in `scenes` -- the tasks that will use the strike, whose light
    or target an approach may walk at harder than it walks in the dark (targets at
    GAIT_DIRECTIONS directions, where the task has `directions`), there only while the
    creature is more than a body length from the target (`_approach_press`). None for a
    creature with none of those skills or whose rollouts fail."""
    from esp.tasks.registry import body_weight

    floors = {**dict(params or {}), "duration": GAIT_SECONDS}
    if floors.get("lead_in", 0.0) > 0:
        floors["lead_in"], floors["lead_arrive"] = GAIT_LEAD_IN, 0.0
    requests = [EvalRequest(task="strike", params=floors, seed=seed)]
    requests += [EvalRequest(task=task, params=_every_direction(task, p), seed=seed)
                 for task, p in scenes]
    peaks = []
    for request in requests:
        _, _, scenarios, built, brain = prepare(genome, request)
        for skill in genome.skills:
            if skills is not None and skill.name not in skills:
                continue
            for scenario in scenarios:
                result = run_scenario(built, brain, scenario,
                                      drive=drive_nodes(genome, {skill.name: 1.0}))
                if result.failure:
                    return None
                peaks.append(_approach_press(result, scenario, built) / body_weight(built))
    return max(peaks, default=None)


def _approach_press(result, scenario, built) -> float:
    """A rollout's hardest 50-ms press after settling, N; with a target in the scene,
    only during the approach: until the centre of mass first comes within a body length
    of the target's edge. ATTACK counts a strong press that close as a hit (its
    criterion: within one body length), so it is not a step a strike must stand out
    from; seed 7's MOVE TO LIGHT pressed 3.3 to 4.0 body weights in 16 of 17 approaches
    and 6.68 once, on top of the disc, which set ATTACK's level over every blow its
    STRIKE had. Nor is what follows the arrival: seed 11's MOVE TO LIGHT reached a disc,
    stood on it for 3.6 s, was thrown 2.6 body lengths off it (32 body weights) and
    landed with 7.83, against 3.3 to 4.5 in every approach, which set the level there."""
    from esp.tasks.fight import edge_distance
    from esp.tasks.light import measured

    if not scenario.scene.targets:
        return float(result.max_floor_force)
    length = float(built.plan.body_length)
    approach = []
    for k in range(measured(result, scenario.settle), len(result.times)):
        if edge_distance(result.com[k], scenario, result) <= length:
            break
        approach.append(float(result.floor_peak[k]))
    return max(approach, default=0.0)


def _every_direction(task: str, params: Mapping) -> dict:
    """`params` with GAIT_DIRECTIONS directions for a task that has `directions`."""
    from esp.tasks.registry import get_task

    if not hasattr(get_task(task).Params, "directions"):
        return dict(params)
    return {**dict(params), "directions": max(GAIT_DIRECTIONS, params.get("directions", 0))}


def trace_document(genome: Genome, request: EvalRequest, drive: Mapping[str, float] | None
                   = None, scene_file=None, meta: Mapping | None = None) -> dict:
    """The trace of the task's first scenario, skills held by `drive`; a scene file
    (esp.sim.scenefile.SceneFile) replaces the scene, start pose and duration."""
    from dataclasses import replace as _replace

    from esp.body.mjcf import build_model
    from esp.sim.scenefile import apply_start_pose
    from esp.sim.trace import trace_to_dict

    task, params, scenarios, built, brain = prepare(genome, request)
    scenario = scenarios[0]
    if scene_file is not None:
        scenario = _replace(
            scenario, scene=scene_file.scene, light_paths=scene_file.light_paths,
            duration=scene_file.duration if scene_file.duration is not None
            else scenario.duration,
            settle=scene_file.settle if scene_file.settle is not None else scenario.settle)
        built = build_model(built.plan, scenario.scene, built.physics)
        apply_start_pose(built.model, scene_file.start_position, scene_file.start_yaw)
    nodes = drive_nodes(genome, drive or {})
    result = run_scenario(built, brain, scenario, drive=nodes)
    info = {"task": request.task, "params": dict(request.params), "scenario": scenario.name,
            "drive": dict(drive or {}), "failure": result.failure, **dict(meta or {})}
    if not result.failure and scene_file is None:
        twins = run_twins(task.twins, genome, request, scenario, built, brain, result,
                          run_scenario)
        score, figures = task.score(params, scenario, result, built, twins)
        info["score"] = float(score)
        info["figures"] = figures
    return trace_to_dict(result, built, genome, info)
