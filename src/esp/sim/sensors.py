"""Sensor signals, plain-Python reference (paper section 2.2; docs/architecture.md).

Muscle length (proprioception): `clip(L / rest - 0.5)`: 0 at half the rest length, 1 at
1.5 times it.

Photoreceptor: per light, with `v` from the receptor site to the light, `d = |v|` and
`c = dot(v / d, facing)` (facing = the site's local +z), the contribution is 0 if `c <= 0`
or if a ray from the receptor towards the light hits any geom in groups 0-2 (the
receptor's own body excluded) before reaching the light; otherwise
`strength * c / (1 + (d / falloff)^2)`. The signal is the sum over lights, clipped to
[0, 1]. Lights live in geom group 3, so rays never see them.

The native loop (esp/sim/native/loop.c) computes the same expressions in the same
operation order; these functions are what it is tested against.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

from esp.brain.nodes import clip

# geom groups 0-2 block light; group 3 (the lights themselves) is invisible to rays
RAY_GEOMGROUP = np.array([1, 1, 1, 0, 0, 0], np.uint8)


def muscle_length_signal(length: float, rest: float) -> float:
    """Normalised muscle length in [0, 1]."""
    return clip(length / rest - 0.5)


def light_contribution(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    eye: Sequence[float],
    facing: Sequence[float],
    eye_body: int,
    light: Sequence[float],
    strength: float,
    falloff: float,
    geomid: np.ndarray | None = None,
) -> float:
    """One light's unclipped contribution to one receptor (0 if behind or occluded)."""
    vx = float(light[0]) - float(eye[0])
    vy = float(light[1]) - float(eye[1])
    vz = float(light[2]) - float(eye[2])
    d = math.sqrt(vx * vx + vy * vy + vz * vz)
    if not d > 0.0:
        return 0.0
    c = vx / d * float(facing[0]) + vy / d * float(facing[1]) + vz / d * float(facing[2])
    if not c > 0.0:
        return 0.0
    if geomid is None:
        geomid = np.zeros(1, np.int32)
    vec = np.array([vx, vy, vz])
    # the ray's parameter is in units of |vec|: a hit below 1 lies before the light
    x = mujoco.mj_ray(model, data, np.asarray(eye, np.float64), vec, RAY_GEOMGROUP, 1,
                      int(eye_body), geomid, None)
    if x >= 0.0 and x < 1.0:
        return 0.0
    q = d / falloff
    return strength * c / (1.0 + q * q)


def photoreceptor_signal(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    site: int,
    lights: Sequence[Sequence[float]],
    strengths: Sequence[float],
    falloff: float,
) -> float:
    """Signal of the receptor at site id `site` (kinematics in `data` must be current)."""
    eye = data.site_xpos[site]
    xmat = data.site_xmat[site]
    facing = (float(xmat[2]), float(xmat[5]), float(xmat[8]))
    body = int(model.site_bodyid[site])
    geomid = np.zeros(1, np.int32)
    total = 0.0
    for pos, strength in zip(lights, strengths, strict=True):
        total += light_contribution(model, data, eye, facing, body, pos, float(strength),
                                    falloff, geomid)
    return clip(total)
