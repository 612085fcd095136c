"""The closed-loop rollout: failures as data, auto-reset off, scenarios on one model,
frames, light paths, settling and accumulators."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest
from handmade import chain_model, random_brain_genome

from esp.brain.compile import compile_brain
from esp.sim.rollout import RolloutConfig, index_by_names, light_position, rollout
from esp.sim.world import Light, Scene

BACKENDS = ["python", "native"]


def _creature(seed=3, strength=60.0, **kw):
    m = chain_model(segments=3, strength=strength, **kw)
    ix = index_by_names(m)
    genome, muscles, receptors = random_brain_genome(np.random.default_rng(seed),
                                                     len(ix.tendons), len(ix.receptor_sites))
    return ix, compile_brain(genome, muscles, receptors)


def _exploding():
    return _creature(strength=1e12, density=1.0, integrator="Euler", height=0.3, lights=(),
                     eyes=())


EXPLODE_DRIVE = {500: 1.0, 501: 0.0, 502: 1.0, 503: 0.0}


@pytest.mark.parametrize("backend", BACKENDS)
def test_divergent_creature_is_a_failure_not_an_exception(backend):
    ix, spec = _exploding()
    result = rollout(ix, spec, None, RolloutConfig(duration=2.0, settle=0.0, record_every=1,
                                                   drive=EXPLODE_DRIVE), backend=backend)
    assert result.failure is not None and "step" in result.failure
    assert result.failure_step is not None and result.failure_step < 400
    assert len(result.times) == result.failure_step + 1  # frames stop at the failure


@pytest.mark.parametrize("backend", BACKENDS)
def test_auto_reset_is_off_so_a_diverged_state_is_not_restarted(backend):
    ix, spec = _exploding()
    d = mujoco.MjData(ix.model)
    result = rollout(ix, spec, None, RolloutConfig(duration=2.0, settle=0.0, drive=EXPLODE_DRIVE),
                     backend=backend, data=d)
    assert ix.model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_AUTORESET
    # an auto-reset would have put time back to 0 and qpos back to the start pose
    assert d.time == pytest.approx(result.steps * ix.model.opt.timestep)
    assert not np.allclose(d.qpos, ix.model.qpos0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_speed_cap_ends_the_rollout_with_a_reason(backend):
    ix, spec = _creature()
    slow = dataclasses.replace(ix, speed_cap=0.05)
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    result = rollout(slow, spec, scene, RolloutConfig(duration=1.0, settle=0.0), backend=backend)
    assert result.failure is not None and result.failure.startswith("speed cap")


@pytest.mark.parametrize("backend", BACKENDS)
def test_scenarios_reuse_one_model_and_data_and_match_fresh_runs(backend):
    ix, spec = _creature()
    d = mujoco.MjData(ix.model)
    config = RolloutConfig(duration=0.3, settle=0.1, record_every=4)
    near = Scene(lights=(Light(position=(0.6, 0.0, 0.1)),))
    far = Scene(lights=(Light(position=(-2.0, 1.0, 0.5)),))
    first = rollout(ix, spec, near, config, backend=backend, data=d)
    rollout(ix, spec, far, config, backend=backend, data=d)
    again = rollout(ix, spec, near, config, backend=backend, data=d)
    fresh = rollout(ix, spec, near, config, backend=backend)
    assert np.array_equal(first.xpos, again.xpos) and np.array_equal(first.xpos, fresh.xpos)
    assert np.array_equal(first.outputs, fresh.outputs)
    assert np.allclose(again.light_positions[:, 0], (0.6, 0.0, 0.1))


@pytest.mark.parametrize("backend", BACKENDS)
def test_frames_every_record_every_steps_with_times(backend):
    ix, spec = _creature()
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    result = rollout(ix, spec, scene, RolloutConfig(duration=0.4, settle=0.1, record_every=7),
                     backend=backend)
    dt = ix.model.opt.timestep
    assert result.steps == 100
    assert len(result.times) == len(range(0, 100, 7))
    assert result.times == pytest.approx(np.arange(0, 100, 7) * dt)
    assert result.xpos.shape == (15, 3, 3) and result.xquat.shape == (15, 3, 4)
    assert result.outputs.shape == (15, spec.n_nodes)
    assert np.allclose(np.linalg.norm(result.xquat, axis=2), 1.0)
    assert np.array_equal(result.root_pos, result.xpos[:, 0])


@pytest.mark.parametrize("backend", BACKENDS)
def test_light_follows_its_path_between_chunks(backend):
    ix, spec = _creature()
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    path = ((0.0, (1.0, 0.0, 0.2)), (1.0, (1.0, 2.0, 0.2)))
    result = rollout(ix, spec, scene, RolloutConfig(duration=1.0, settle=0.0, record_every=20,
                                                    light_paths=(path,)), backend=backend)
    y = result.light_positions[:, 0, 1]
    assert np.all(np.diff(y) > 0) and y[0] == 0.0
    # frames every 20 steps fall on the 0.1 s chunk starts where the path is applied
    expected = [light_position(path, t)[1] for t in result.times]
    assert y == pytest.approx(expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_settling_sets_settled_com_and_measures_only_afterwards(backend):
    ix, spec = _creature()
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    result = rollout(ix, spec, scene, RolloutConfig(duration=0.5, settle=0.5, record_every=10),
                     backend=backend)
    frame = int(np.flatnonzero(np.isclose(result.times, 0.5))[0])
    assert np.array_equal(result.settled_com, result.com[frame])
    assert result.max_floor_force > 0.0 and result.max_speed > 0.0
    # the creature rests on the floor: total normal force near its weight at the end
    weight = float(ix.model.body_subtreemass[ix.segment_bodies[0]]) * 9.81
    assert result.floor_total[-1] == pytest.approx(weight, rel=0.3)
    assert np.allclose(result.floor_force.sum(axis=1), result.floor_total)


@pytest.mark.parametrize("backend", BACKENDS)
def test_muscle_work_is_zero_without_activation_and_positive_with_it(backend):
    ix, spec = _creature()
    idle = {500 + j: 0.0 for j in range(len(ix.tendons))}
    busy = {500: 1.0, 501: 0.0, 502: 0.0, 503: 1.0}
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    config = RolloutConfig(duration=0.5, settle=0.1, drive=idle)
    assert rollout(ix, spec, scene, config, backend=backend).muscle_work == 0.0
    config = dataclasses.replace(config, drive=busy)
    result = rollout(ix, spec, scene, config, backend=backend)
    assert result.muscle_work > 0.0
    assert np.all(result.controls[:, [0, 3]] == 1.0)


def test_light_count_mismatch_is_a_programming_error():
    ix, spec = _creature()
    with pytest.raises(ValueError, match="lights"):
        rollout(ix, spec, None, RolloutConfig(duration=0.1))


def test_rollout_through_built_model_uses_plan_rest_lengths():
    from esp.body.express import express
    from esp.body.mjcf import build_model
    from esp.genome.random import random_genome
    from esp.sim.rollout import model_index

    genome = random_genome(np.random.default_rng(1))
    plan = express(genome)
    built = build_model(plan, Scene())
    ix = model_index(built)
    assert ix.muscle_rest.tolist() == [m.rest_length for m in plan.muscles]
    assert ix.falloff == built.physics.light_falloff
    spec = compile_brain(genome, [m.ref for m in plan.muscles], [])
    result = rollout(built, spec, Scene(), RolloutConfig(duration=0.2, settle=0.1))
    assert result.failure is None and result.xpos.shape[1] == len(plan.segments)


@pytest.mark.parametrize("backend", BACKENDS)
def test_settle_drive_holds_other_values_until_measurement_starts(backend):
    ix, spec = _creature()
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    # muscle 0 on while settling, off once measured; muscle 1 held only while settling;
    # muscle 2 held only once measured (free while settling)
    config = RolloutConfig(duration=0.3, settle=0.2, record_every=5,
                           drive={500: 0.0, 502: 1.0}, settle_drive={500: 1.0, 501: 1.0})
    result = rollout(ix, spec, scene, config, backend=backend)
    settling, measured = result.times < 0.2 - 1e-9, result.times > 0.2 + 1e-9
    assert settling.any() and measured.any()
    assert np.all(result.controls[settling][:, :2] == 1.0)
    assert np.all(result.controls[measured][:, 0] == 0.0)
    assert not np.all(result.controls[measured][:, 1] == 1.0)  # released to the brain
    assert np.all(result.controls[measured][:, 2] == 1.0)
    assert not np.all(result.controls[settling][:, 2] == 1.0)  # the brain drove it
    # without settle_drive the drive holds from the first step
    plain = rollout(ix, spec, scene, dataclasses.replace(config, settle_drive=None),
                    backend=backend)
    assert np.all(plain.controls[:, 0] == 0.0)


def _sigma_creature():
    """_creature's brain with a sigma node (immediate) between oscillator 303 and muscle 500."""
    from esp.genome.types import BrainNode

    m = chain_model(segments=3, strength=60.0)
    ix = index_by_names(m)
    genome, muscles, receptors = random_brain_genome(np.random.default_rng(3),
                                                     len(ix.tendons), len(ix.receptor_sites))
    brain = tuple(dataclasses.replace(n, inputs=(400,)) if n.id == 500 else n
                  for n in genome.brain) + (BrainNode(id=400, type="sigma", inputs=(303,)),)
    return ix, compile_brain(dataclasses.replace(genome, brain=brain), muscles, receptors)


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_sigma_node_held_in_one_phase_runs_free_in_the_other(backend):
    ix, spec = _sigma_creature()
    sigma, fed = spec.row(400), spec.row(303)
    cases = [({}, {400: 1.0}), ({400: 0.25}, {})]  # (drive, settle_drive)
    for drive, settle_drive in cases:
        config = RolloutConfig(duration=0.3, settle=0.2, record_every=5, drive=drive,
                               settle_drive=settle_drive)
        scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
        result = rollout(ix, spec, scene, config, backend=backend)
        out, times = result.outputs, result.times
        for held, phase in ((settle_drive, times < 0.2 - 1e-9), (drive, times > 0.2 + 1e-9)):
            if held:
                assert np.all(out[phase, sigma] == held[400])
            else:  # its own sum, clipped: not the other phase's value
                assert np.allclose(out[phase, sigma], np.clip(out[phase, fed], 0.0, 1.0))
                assert len(set(np.round(out[phase, sigma], 6))) > 1


def test_settle_drive_gives_the_same_rollout_on_both_backends():
    ix, spec = _creature(seed=5)
    scene = Scene(lights=(Light(position=(1.0, 0.0, 0.2)),))
    config = RolloutConfig(duration=0.4, settle=0.3, drive={501: 1.0},
                           settle_drive={500: 1.0, 502: 0.5})
    a, b = (rollout(ix, spec, scene, config, backend=k) for k in BACKENDS)
    assert np.array_equal(a.outputs, b.outputs) and np.array_equal(a.xpos, b.xpos)
