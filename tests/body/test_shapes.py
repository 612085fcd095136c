"""Shape geometry: surface points, normals, extents, volumes (esp.body.shapes)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from esp.body import shapes
from esp.errors import ExpressionError

SIZES = {"box": (0.1, 0.05, 0.03), "sphere": (0.07, 0.0, 0.0), "capsule": (0.03, 0.08, 0.0)}


def _directions(n: int = 200) -> np.ndarray:
    d = np.random.default_rng(7).normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def _signed_distance(shape: str, size, p: np.ndarray) -> float:
    if shape == "sphere":
        return float(np.linalg.norm(p) - size[0])
    if shape == "capsule":
        closest = np.array([0.0, 0.0, np.clip(p[2], -size[1], size[1])])
        return float(np.linalg.norm(p - closest) - size[0])
    q = np.abs(p) - np.asarray(size)
    return float(np.linalg.norm(np.maximum(q, 0.0)) + min(q.max(), 0.0))


@pytest.mark.parametrize("shape", sorted(SIZES))
def test_surface_point_lies_on_the_surface_along_the_ray(shape):
    size = SIZES[shape]
    for d in _directions():
        p = shapes.surface_point(shape, size, d * 3.7)  # length of the direction is ignored
        assert abs(_signed_distance(shape, size, p)) < 1e-9
        assert np.allclose(np.cross(p, d), 0.0, atol=1e-12) and p @ d > 0


@pytest.mark.parametrize("shape", sorted(SIZES))
def test_surface_normal_is_outward_unit_and_supports_the_shape(shape):
    size = SIZES[shape]
    pts = np.array([shapes.surface_point(shape, size, d) for d in _directions(400)])
    for d in _directions(50):
        p = shapes.surface_point(shape, size, d)
        n = shapes.surface_normal(shape, size, d)
        assert np.isclose(np.linalg.norm(n), 1.0) and n @ d > 0
        # Convex shape: every surface point lies behind the tangent plane at p.
        assert np.all((pts - p) @ n <= 1e-9)


@pytest.mark.parametrize("shape", sorted(SIZES))
def test_extent_along_is_the_support_distance(shape):
    size = SIZES[shape]
    pts = np.array([shapes.surface_point(shape, size, d) for d in _directions(4000)])
    if shape == "box":
        # Random rays rarely hit a corner exactly, and a box's support is at a corner.
        corners = np.array(np.meshgrid(*[(-1, 1)] * 3)).reshape(3, -1).T * np.asarray(size)
        pts = np.vstack([pts, [shapes.surface_point(shape, size, c) for c in corners]])
    for d in _directions(20):
        e = shapes.extent_along(shape, size, d)
        proj = pts @ d
        assert proj.max() <= e + 1e-9
        assert proj.max() > e - 0.01 * max(size)
        assert np.isclose(shapes.extent_along(shape, size, -d), e)


def test_capsule_axis_is_local_z():
    r, h = SIZES["capsule"][:2]
    assert np.isclose(shapes.extent_along("capsule", SIZES["capsule"], (0, 0, 1)), r + h)
    assert np.isclose(shapes.extent_along("capsule", SIZES["capsule"], (1, 0, 0)), r)
    gtype, gsize = shapes.mj_geom("capsule", SIZES["capsule"])
    assert gtype == mujoco.mjtGeom.mjGEOM_CAPSULE and gsize == (r, h, 0.0)


@pytest.mark.parametrize("shape", sorted(SIZES))
def test_mass_matches_what_mujoco_computes(shape):
    spec = mujoco.MjSpec()
    body = spec.worldbody.add_body(name="b")
    body.add_freejoint()
    gtype, gsize = shapes.mj_geom(shape, SIZES[shape])
    body.add_geom(type=gtype, size=list(gsize), density=800.0)
    model = spec.compile()
    assert np.isclose(model.body_mass[1], shapes.mass(shape, SIZES[shape], 800.0), rtol=1e-9)


def test_scaled_size_compounds_and_clamps():
    assert shapes.scaled_size("box", (0.1, 0.2, 0.3), 0.5, 0.03, 0.4) == (0.05, 0.1, 0.15)
    assert shapes.scaled_size("box", (0.1, 0.2, 0.3), 0.1, 0.03, 0.4) == (0.03, 0.03, 0.03)
    assert shapes.scaled_size("sphere", (0.3, 9.0, 9.0), 2.0, 0.03, 0.4) == (0.4, 0.0, 0.0)


@pytest.mark.parametrize("bad", [(0.0, 0.0, 0.0), (float("nan"), 1.0, 0.0)])
def test_zero_or_nan_direction_is_an_expression_error(bad):
    with pytest.raises(ExpressionError):
        shapes.surface_point("sphere", (0.1, 0, 0), bad)


@pytest.mark.parametrize(
    "shape,size",
    [
        ("box", (0.1, 0.0, 0.1)),
        ("capsule", (0.1, -1, 0)),
        ("sphere", (float("inf"), 0, 0)),
        ("cone", (1, 1, 1)),
    ],
)
def test_bad_size_or_shape_is_an_expression_error(shape, size):
    with pytest.raises(ExpressionError):
        shapes.check_size(shape, size)
