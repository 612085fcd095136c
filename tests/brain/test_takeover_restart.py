"""A skill that restarts on takeover: its oscillators, delays and derivatives start again
whenever its sigma node turns on, on both backends (esp.brain.reference, loop.c)."""

from __future__ import annotations

import pytest
from brain_harness import DT, genome_with, node, np, run_brain, sinusoid

from esp.genome.types import Skill

BACKENDS = ["python", "native"]
STEPS = 200
OSC = dict(frequency=3.0, phase=0.1, amplitude=0.8)


def _genome(restart: bool):
    # The skill S owns an oscillator (10), a delay of it (11) and a derivative of it
    # (12); its sigma node (20) is fed by a 5-Hz square wave the skill does not own
    # (30 -> 31), so it turns on and off every 20 steps.
    nodes = [node(10, "sinusoidal", **OSC), node(11, "delay", [10], steps=5),
             node(12, "derivative", [10], gain=0.05),
             node(30, "sinusoidal", frequency=5.0, phase=0.5), node(31, "threshold", [30]),
             node(20, "sigma", [31])]
    skill = Skill(name="S", sigma=20, nodes=(10, 11, 12), restart_on_takeover=restart)
    return genome_with(nodes, [skill])


def _origins(sigma: np.ndarray) -> list[int]:
    """Per step, the step its skill's time counts from: the step after each one whose
    sigma output is above 0 where the step before's was 0 (on before step 0)."""
    origin, was_on, out = 0, True, []
    for k, value in enumerate(sigma):
        out.append(origin)
        on = value > 0.0
        if on and not was_on:
            origin = k + 1
        was_on = on
    return out


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_restarting_skill_starts_its_cycle_and_memory_again_at_each_takeover(backend):
    outputs, _, spec = run_brain(_genome(True), STEPS, backend)
    sigma = outputs[:, spec.row(20)]
    origins = _origins(sigma)
    rises = sorted(set(origins) - {0})
    assert len(rises) >= 4  # the square wave really switches the skill on again and again
    osc = outputs[:, spec.row(10)]
    expected = [sinusoid((k - o) * DT, **OSC) for k, o in enumerate(origins)]
    assert osc.tolist() == pytest.approx(expected, abs=1e-12)
    delay, deriv = outputs[:, spec.row(11)], outputs[:, spec.row(12)]
    for start in rises:
        # empty again: 0 for its 5 steps, then what it read first (nodes read the step
        # before's outputs, so the oscillator's last value before the restart)
        assert np.all(delay[start:start + 5] == 0.0)
        assert delay[start + 5] == pytest.approx(osc[start - 1], abs=1e-12)
        # the derivative's previous input is 0 again, as at step 0
        assert deriv[start] == pytest.approx(
            min(1.0, 0.5 + 0.5 * 0.05 * osc[start - 1] / DT), abs=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_without_the_flag_or_when_driven_from_the_start_the_rollout_clock_runs_on(backend):
    plain, _, spec = run_brain(_genome(False), STEPS, backend)
    driven, _, _ = run_brain(_genome(True), STEPS, backend, drive={20: 1.0})
    expected = [sinusoid(k * DT, **OSC) for k in range(STEPS)]
    for outputs in (plain, driven):
        assert outputs[:, spec.row(10)].tolist() == pytest.approx(expected, abs=1e-12)
    assert np.any(plain[:, spec.row(20)] == 0.0)  # the plain skill did switch off and on


def test_both_backends_agree_bit_for_bit():
    a, _, _ = run_brain(_genome(True), STEPS, "python")
    b, _, _ = run_brain(_genome(True), STEPS, "native")
    assert np.array_equal(a, b)
