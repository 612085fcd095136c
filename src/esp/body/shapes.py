"""Segment shapes: surface points, extents, normals and volumes (paper section 2.2).

The three primitives of the paper (box, sphere, capsule) with sizes as in
esp.genome.types.Segment: box (x, y, z) half sizes, sphere (radius, -, -), capsule
(radius, half-length of the axis along local z, -). Every function works in the
shape's own frame. All three shapes are symmetric under flipping any local axis, which
is what lets reflection be carried as an axis flip on gene coordinates.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from esp.errors import ExpressionError

Vec = np.ndarray


def unit(direction, what: str = "direction") -> Vec:
    """The unit vector along `direction`; ExpressionError if it is zero or not finite."""
    d = np.asarray(direction, dtype=float)
    n = float(np.linalg.norm(d))
    if not math.isfinite(n) or n < 1e-12:
        raise ExpressionError(f"{what} {tuple(d)} is zero or not finite")
    return d / n


def check_size(shape: str, size) -> tuple[float, float, float]:
    """The size as three floats; ExpressionError if the shape is unknown or a used entry
    is not a positive finite number."""
    s = tuple(float(v) for v in size)
    if len(s) != 3:
        raise ExpressionError(f"{shape} size {s} must have three entries")
    used = {"box": 3, "sphere": 1, "capsule": 2}.get(shape)
    if used is None:
        raise ExpressionError(f"unknown shape {shape!r}")
    for v in s[:used]:
        if not (math.isfinite(v) and v > 0.0):
            raise ExpressionError(f"{shape} size {s} must be positive and finite")
    return s


def _ray_hit(shape: str, size, d: Vec) -> tuple[float, Vec]:
    """Distance t along unit d from the centre to the surface, and the outward normal."""
    if shape == "sphere":
        return size[0], d.copy()
    if shape == "box":
        half = np.asarray(size[:3], dtype=float)
        with np.errstate(divide="ignore"):
            ts = np.where(np.abs(d) > 1e-12, half / np.abs(d), np.inf)
        axis = int(np.argmin(ts))
        normal = np.zeros(3)
        normal[axis] = 1.0 if d[axis] > 0 else -1.0
        return float(ts[axis]), normal
    if shape == "capsule":
        r, h = size[0], size[1]
        radial = math.hypot(d[0], d[1])
        if radial > 1e-12 and (r / radial) * abs(d[2]) <= h:
            t = r / radial
            p = t * d
            return t, np.array([p[0], p[1], 0.0]) / r
        # The ray leaves through a hemispherical cap centred at (0, 0, +-h).
        c = np.array([0.0, 0.0, math.copysign(h, d[2])])
        b = float(d @ c)
        t = b + math.sqrt(max(b * b - h * h + r * r, 0.0))
        return t, (t * d - c) / r
    raise ExpressionError(f"unknown shape {shape!r}")


def surface_point(shape: str, size, direction) -> Vec:
    """Where the ray from the centre along `direction` leaves the surface (shape frame)."""
    d = unit(direction)
    t, _ = _ray_hit(shape, size, d)
    return t * d


def surface_normal(shape: str, size, direction) -> Vec:
    """The outward unit normal of the surface where the ray along `direction` leaves it.

    On a box edge or corner the face hit first (smallest distance) wins, so the normal
    is always one of the six face normals.
    """
    _, n = _ray_hit(shape, size, unit(direction))
    return n


def extent_along(shape: str, size, direction) -> float:
    """Support distance: the largest projection of any point of the shape on the unit
    `direction` (by symmetry, also the extent along its opposite)."""
    d = unit(direction)
    if shape == "sphere":
        return float(size[0])
    if shape == "box":
        return float(np.abs(d) @ np.asarray(size[:3], dtype=float))
    if shape == "capsule":
        return float(size[0] + size[1] * abs(d[2]))
    raise ExpressionError(f"unknown shape {shape!r}")


def volume(shape: str, size) -> float:
    """Volume in m^3."""
    if shape == "box":
        return 8.0 * size[0] * size[1] * size[2]
    if shape == "sphere":
        return 4.0 / 3.0 * math.pi * size[0] ** 3
    if shape == "capsule":
        r, h = size[0], size[1]
        return math.pi * r * r * 2.0 * h + 4.0 / 3.0 * math.pi * r**3
    raise ExpressionError(f"unknown shape {shape!r}")


def mass(shape: str, size, density: float) -> float:
    """Mass in kg of a uniform solid of `density` kg/m^3 (what MuJoCo computes too)."""
    return density * volume(shape, size)


def mj_geom(shape: str, size) -> tuple[mujoco.mjtGeom, tuple[float, float, float]]:
    """MuJoCo geom type and size for a shape; the capsule's axis is the local z axis."""
    if shape == "box":
        return mujoco.mjtGeom.mjGEOM_BOX, (float(size[0]), float(size[1]), float(size[2]))
    if shape == "sphere":
        return mujoco.mjtGeom.mjGEOM_SPHERE, (float(size[0]), 0.0, 0.0)
    if shape == "capsule":
        return mujoco.mjtGeom.mjGEOM_CAPSULE, (float(size[0]), float(size[1]), 0.0)
    raise ExpressionError(f"unknown shape {shape!r}")


def scaled_size(shape: str, size, scale: float, low: float, high: float) -> tuple[float, ...]:
    """Gene size times the compounded joint scale, each used entry clamped to [low, high]
    (unused entries stay 0) so repeated scaling cannot make degenerate segments."""
    used = {"box": 3, "sphere": 1, "capsule": 2}[shape]
    return tuple(
        min(max(float(v) * scale, low), high) if i < used else 0.0 for i, v in enumerate(size)
    )
