"""LEFT TURN and RIGHT TURN (paper sections 4.2 and 4.3).

"The fitness function rewarding the ability to rotate counterclockwise while largely
maintaining position" (4.2), and clockwise in the same way (4.3).

Heading. The creature's heading psi(t) starts as the angle about the world vertical of
one horizontal reference axis fixed in the root segment: of the root's own x and y axes,
the one more nearly horizontal when measurement starts (a creature resting on its side
still has a well defined heading). From there psi follows that axis's heading frame by
frame, unwrapped, so several whole turns add up; but while the axis points more than 60
degrees up or down it has no heading to follow, and psi follows the root's rotation
about the world vertical instead (the vertical part of each frame's rotation): a root
that rears up, tips through the vertical or lands on its back turns psi only by what it
turned about the vertical (seed 1's TURN FROM LIGHT reared its root past the vertical
and its "heading" jumped 180 degrees in 0.05 s). `heading_angles` computes it; the light
tasks steer by the same definition.

Fitness, for sign d = +1 (LEFT TURN, counter-clockwise seen from above) or -1 (RIGHT TURN):
    rotation  = d * (psi(end) - psi(start))                    radians, after settling
    passive   = max(0, d * rotation of each twin)              esp.tasks.twins: the same body
                                                               with muscles slack / held still
    rate      = clip((rotation - passive) / duration, 0, max_rate)   rad/s
    drift     = horizontal displacement of the centre of mass, in body lengths
    keep      = 1 / (1 + (drift / drift_tolerance)^2)
    fitness   = keep * rate / max_rate                          in [0, 1]
What cannot be cheated: rotation either twin makes (toppling, rolling away, creeping on
a held posture) is subtracted, so a creature is never paid for spinning as it falls;
turning in a wide circle while walking pays little because of `keep`; a wrong-way turn
scores 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from esp.tasks.locomotion import horizontal_travel
from esp.tasks.registry import Scenario, Task, flat_ground, register_task


@dataclass(frozen=True, kw_only=True)
class TurnParams:
    """duration: measured seconds. settle: seconds before measurement starts.
    max_rate: rotation rate in rad/s that earns full marks (0.5 rad/s: a turn in 12.6 s).
    drift_tolerance: centre-of-mass travel, in body lengths, that halves the score.
    friction_spread: s > 0 also trains on floors of friction 1 / (1 + s) and 1 + s
    (esp.tasks.registry.training_frictions); fitness is the mean over the floors.
    floors: how many floors with s > 0 (odd, at least 3), spaced in ratio.
    lead_in: s > 0 first walks floor k of n (k from 0) for lead_in k / (n - 1) s (one
    floor: lead_in s) with FORWARD LOCOMOTION alone, after `settle`; then the turn takes
    over from wherever the walk left the body, as it does inside TURN TO LIGHT and MOVE
    TO LIGHT. Turns learned from standing break there: after walks of 1 to 1.7 s seed 1's
    LEFT TURN turned 0.1 to 2.8 rad in 10 s where it turned 4.2 to 5.4 from standing, and
    zoo/turns's turned the wrong way on two floors of three (docs/results.md)."""

    duration: float = 10.0
    settle: float = 1.0
    max_rate: float = 0.5
    drift_tolerance: float = 0.5
    friction_spread: float = 0.0
    floors: int = 3
    lead_in: float = 0.0


def root_axis(quat: np.ndarray, axis: int) -> np.ndarray:
    """Column `axis` of each rotation matrix of unit quaternions [F, 4] (w, x, y, z)."""
    w, x, y, z = (quat[:, k] for k in range(4))
    if axis == 0:
        return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)], 1)
    return np.stack([2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)], 1)


def reference_axis(quat0: np.ndarray) -> int:
    """0 or 1: the root axis (x or y) more nearly horizontal in the pose `quat0` [4]."""
    q = np.asarray(quat0, np.float64)[None, :]
    return 0 if abs(root_axis(q, 0)[0, 2]) <= abs(root_axis(q, 1)[0, 2]) else 1


# Below this horizontal length (unit axis) the reference axis is too steep to head
# anywhere (60 degrees from the horizontal).
FLAT_ENOUGH = 0.5


def heading_angles(root_quat: np.ndarray, axis: int) -> np.ndarray:
    """Heading (rad, counter-clockwise from world +x) for each frame's root quaternion
    [F, 4] (w, x, y, z): root axis `axis`'s heading in the first frame, then frame by
    frame the change of that heading while the axis lies flat enough in both frames,
    else the root's rotation about the world vertical (module docstring)."""
    q = np.asarray(root_quat, np.float64)
    if not len(q):
        return np.zeros(0)
    v = root_axis(q, axis)
    flat = np.hypot(v[:, 0], v[:, 1]) >= FLAT_ENOUGH
    along = np.arctan2(v[:, 1], v[:, 0])
    steps = np.where(flat[1:] & flat[:-1], wrap(np.diff(along)), yaw_steps(q))
    return along[0] + np.concatenate(([0.0], np.cumsum(steps)))


def wrap(a):
    """Angles (rad) wrapped into [-pi, pi)."""
    return (np.asarray(a) + math.pi) % (2 * math.pi) - math.pi


def yaw_steps(q: np.ndarray) -> np.ndarray:
    """[F-1] rotation (rad) about the world vertical from each frame to the next: the
    vertical component of the rotation vector of q[k+1] * conj(q[k])."""
    a, b = q[1:], q[:-1] * np.array([1.0, -1.0, -1.0, -1.0])
    w = a[:, 0] * b[:, 0] - np.sum(a[:, 1:] * b[:, 1:], axis=1)
    vec = a[:, :1] * b[:, 1:] + b[:, :1] * a[:, 1:] + np.cross(a[:, 1:], b[:, 1:])
    sign = np.where(w < 0.0, -1.0, 1.0)  # the shorter way round
    w, vec = w * sign, vec * sign[:, None]
    norm = np.linalg.norm(vec, axis=1)
    angle = 2.0 * np.arctan2(norm, w)
    scale = np.where(norm > 1e-12, angle / np.maximum(norm, 1e-12), 2.0)
    return vec[:, 2] * scale


def measured_rotation(result, settle: float) -> float:
    """Heading change (rad, counter-clockwise positive) from the first frame at or after
    `settle` seconds to the last frame."""
    times = np.asarray(result.times)
    start = int(np.searchsorted(times, settle - 1e-9))
    if start >= len(times) - 1:
        return 0.0
    quat = np.asarray(result.root_quat)[start:]
    psi = heading_angles(quat, reference_axis(quat[0]))
    return float(psi[-1] - psi[0])


def turn_fitness(rotation: float, passive: float, drift: float, duration: float,
                 params: TurnParams) -> float:
    """keep * clip((rotation - max(0, passive)) / duration, 0, max_rate) / max_rate, with
    keep = 1 / (1 + (drift / drift_tolerance)^2); rotations already signed for the task."""
    if duration <= 0 or params.max_rate <= 0:
        return 0.0
    rate = min(max((rotation - max(0.0, passive)) / duration, 0.0), params.max_rate)
    return keep_factor(drift, params.drift_tolerance) * rate / params.max_rate


def with_walk(scenario: Scenario, seconds: float) -> Scenario:
    """`scenario` with `seconds` of walking after its settle (a lead-in: the task's
    `adapt` says which skill walks); unchanged for none."""
    if seconds <= 0:
        return scenario
    return replace(scenario, name=f"{scenario.name}, walked {seconds:.2f} s",
                   settle=scenario.settle + seconds, info={**scenario.info, "lead_in": seconds})


def keep_factor(drift: float, tolerance: float) -> float:
    """1 / (1 + (drift / tolerance)^2): 1 in place, 1/2 at `tolerance` (same units)."""
    return 1.0 / (1.0 + (drift / max(tolerance, 1e-9)) ** 2)


class _Turn(Task):
    Params = TurnParams
    twins = ("slack", "statue")
    direction: float = 1.0

    def scenarios(self, params: TurnParams, rng: np.random.Generator):
        floors = flat_ground(params)
        if params.lead_in <= 0:
            return floors
        last = max(1, len(floors) - 1)
        return [with_walk(s, params.lead_in * (k / last if len(floors) > 1 else 1.0))
                for k, s in enumerate(floors)]

    def adapt(self, params, scenarios, genome, plan):
        from esp.tasks.strike import LEAD_SKILL, lead_drive  # strike imports this module

        walk = lead_drive(genome, LEAD_SKILL)
        return [replace(s, settle_drive=walk) if s.info.get("lead_in") else s
                for s in scenarios]

    def score(self, params: TurnParams, scenario: Scenario, result, built, twins=None):
        rotation = self.direction * measured_rotation(result, scenario.settle)
        passive_rotation = max((self.direction * measured_rotation(t, scenario.settle)
                                for t in (twins or {}).values()), default=0.0)
        length = max(float(built.plan.body_length), 1e-6)
        drift = horizontal_travel(result)[0] / length
        fitness = turn_fitness(rotation, passive_rotation, drift, scenario.duration, params)
        return fitness, {
            "rotation": rotation,
            "passive_rotation": passive_rotation,
            "turns": rotation / (2 * math.pi),
            "drift_body_lengths": drift,
        }


@register_task
class LeftTurn(_Turn):
    """Counter-clockwise rotation about the vertical, seen from above (section 4.2)."""

    name = "left_turn"
    mirror = "right_turn"
    direction = 1.0


@register_task
class RightTurn(_Turn):
    """Clockwise rotation about the vertical, seen from above (section 4.3)."""

    name = "right_turn"
    mirror = "left_turn"
    direction = -1.0
