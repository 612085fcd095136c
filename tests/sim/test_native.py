"""The native loop is bit-identical to the Python reference, and builds (or falls back)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from handmade import chain_model, random_brain_genome

from esp.body.express import express
from esp.body.mjcf import build_model
from esp.brain.compile import compile_brain
from esp.genome.random import random_genome
from esp.sim import native
from esp.sim.rollout import RolloutConfig, index_by_names, rollout
from esp.sim.world import Light, Scene

FIELDS = ("times", "xpos", "xquat", "com", "controls", "muscle_signals", "receptor_signals",
          "outputs", "winners", "light_positions", "floor_force", "floor_total", "floor_mean",
          "floor_peak", "settled_com")


def assert_identical(a, b):
    for name in FIELDS:
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.muscle_work, a.max_speed, a.max_floor_force, a.steps, a.failure) == (
        b.muscle_work, b.max_speed, b.max_floor_force, b.steps, b.failure)


def both(built, spec, scene, config):
    return [rollout(built, spec, scene, config, backend=b) for b in ("native", "python")]


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_native_matches_python_on_random_brains_with_eyes_and_moving_lights(seed):
    rng = np.random.default_rng(seed)
    lights = ((1.5, 0.3, 0.3), (-1.0, -0.5, 0.6))
    eyes = ((0, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)), (1, (0.0, 0.05, 0.0), (0.0, 1.0, 0.0)),
            (2, (0.0, 0.0, 0.05), (0.0, 0.0, 1.0)), (3, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)))
    m = chain_model(segments=4, lights=lights, eyes=eyes, strength=80.0)
    ix = index_by_names(m)
    genome, muscles, receptors = random_brain_genome(rng, len(ix.tendons), len(eyes), 25)
    spec = compile_brain(genome, muscles, receptors)
    scene = Scene(lights=tuple(Light(position=p, strength=0.8) for p in lights))
    paths = (((0.0, (1.5, 0.3, 0.3)), (0.6, (0.0, 1.5, 0.3))), None)
    config = RolloutConfig(duration=0.6, settle=0.1, record_every=3, light_paths=paths)
    a, b = both(ix, spec, scene, config)
    assert a.failure is None
    assert a.receptor_signals.max() > 0.0  # the eyes really see something
    assert_identical(a, b)


@pytest.mark.parametrize("seed", [0, 5])
def test_native_matches_python_on_evolvable_random_creatures(seed):
    genome = random_genome(np.random.default_rng(seed))
    plan = express(genome)
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.4)),))
    built = build_model(plan, scene)
    spec = compile_brain(genome, [mu.ref for mu in plan.muscles], [r.ref for r in plan.receptors])
    a, b = both(built, spec, scene, RolloutConfig(duration=0.5, settle=0.2, record_every=5))
    assert a.controls.size == 0 or a.controls.max() >= 0.0
    assert_identical(a, b)


def test_native_matches_python_when_the_rollout_fails():
    rng = np.random.default_rng(7)
    m = chain_model(segments=3, lights=(), eyes=(), strength=1e12, density=1.0,
                    integrator="Euler", height=0.3)
    ix = index_by_names(m)
    genome, muscles, _ = random_brain_genome(rng, len(ix.tendons), 0, 10)
    spec = compile_brain(genome, muscles, [])
    a, b = both(ix, spec, None, RolloutConfig(duration=1.0, settle=0.0, record_every=1,
                                              drive={500: 1.0, 501: 0.0, 502: 1.0, 503: 0.0}))
    assert a.failure is not None
    assert_identical(a, b)


def test_build_is_cached_by_source_version_and_compiler(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    compiler = native._compiler()
    first = native.build(compiler)
    stamp = first.stat().st_mtime_ns
    assert first.parent == tmp_path / "esp" / "native" and first.suffix == ".so"
    assert native.build(compiler) == first and first.stat().st_mtime_ns == stamp
    assert [p.name for p in first.parent.iterdir()] == [first.name]  # no temp files left


def test_missing_compiler_falls_back_to_python_with_one_warning(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    native.load.cache_clear()
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            assert native.load() is None
            assert native.load() is None
        assert len(caught) == 1 and "Python path" in str(caught[0].message)
    finally:
        native.load.cache_clear()
