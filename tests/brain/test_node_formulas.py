"""Every node type's formula, on both backends, against hand-computed values.

Inputs come from constant nodes; with the synchronous update a node reads its inputs'
previous outputs, so at step 0 every input reads 0 and from step 1 on the constants."""

from __future__ import annotations

import pytest
from brain_harness import DT, genome_with, node, np, run_brain, sinusoid

from esp.brain.nodes import NODE_TYPES
from esp.genome.types import BrainNode

C03, C05, C07, C01, C00, C02, C09 = 100, 101, 102, 103, 104, 105, 106
SOURCES = [node(C03, "constant", value=0.3), node(C05, "constant", value=0.5),
           node(C07, "constant", value=0.7), node(C01, "constant", value=0.1),
           node(C00, "constant", value=0.0), node(C02, "constant", value=0.2),
           node(C09, "constant", value=0.9)]

# id: (node, expected at step 0, expected from step 2 on)
CASES = {
    1: (node(1, "constant", value=0.3), 0.3, 0.3),
    2: (node(2, "constant", value=1.7), 1.0, 1.0),
    3: (node(3, "complement", [C03]), 1.0, 0.7),
    4: (node(4, "scale", [C03], gain=2.0), 0.0, 0.6),
    5: (node(5, "scale", [C03], gain=4.0), 0.0, 1.0),
    6: (node(6, "multiply", [C03, C05]), 0.0, 0.15),
    7: (node(7, "divide", [C03, C05]), 0.0, 0.6),
    8: (node(8, "divide", [C03, C00]), 0.0, 1.0),  # divide by zero: y reads as 1e-6
    9: (node(9, "divide", [C00, C00]), 0.0, 0.0),
    10: (node(10, "sum", [C03, C05]), 0.0, 0.8),
    11: (node(11, "sum", [C07, C05]), 0.0, 1.0),
    12: (node(12, "difference", [C03, C05]), 0.0, 0.0),
    13: (node(13, "difference", [C05, C03]), 0.0, 0.2),
    14: (node(14, "threshold", [C07], level=0.5), 0.0, 1.0),
    15: (node(15, "threshold", [C05], level=0.5), 0.0, 0.0),  # strict >
    16: (node(16, "switch", [C07, C02, C09]), 0.0, 0.2),
    17: (node(17, "switch", [C03, C02, C09]), 0.0, 0.9),
    18: (node(18, "absolute_difference", [C03, C05]), 0.0, 0.2),
    19: (node(19, "sigma", []), 0.0, 0.0),  # no inputs
    # sigma and gate are immediate: they read this step's outputs, already at step 0
    20: (node(20, "sigma", [C03, C05, C01]), 0.9, 0.9),
    21: (node(21, "sigma", [C07, C05]), 1.0, 1.0),
    28: (node(28, "gate", [C03, C05]), 0.15, 0.15),
    29: (node(29, "gate", [C07, 20]), 0.63, 0.63),  # reads another immediate node
    22: (node(22, "multiply", [C03]), 0.0, 0.0),  # missing input reads 0
    23: (node(23, "sum", [C03]), 0.0, 0.3),
    24: (node(24, "muscle", [C07]), 0.0, 0.7),  # unbound effector still computes clip(x)
    25: (BrainNode(id=25, type="muscle_length"), 0.0, 0.0),  # unbound sensors read 0
    26: (BrainNode(id=26, type="photoreceptor"), 0.0, 0.0),
    27: (node(27, "sum", [C03, 9999]), 0.0, 0.3),  # wire from a missing node reads 0
}
SIN = node(40, "sinusoidal", frequency=2.0, phase=0.25, amplitude=0.5)
DERIV = node(41, "derivative", [C03], gain=0.01)
DELAY = node(42, "delay", [40], steps=3)
NODES = SOURCES + [c[0] for c in CASES.values()] + [SIN, DERIV, DELAY]
STEPS = 60


@pytest.fixture(scope="module", params=["python", "native"])
def run(request):
    outputs, _, spec = run_brain(genome_with(NODES), STEPS, request.param)
    return outputs, spec


def col(run, node_id):
    outputs, spec = run
    return outputs[:, spec.row(node_id)]


@pytest.mark.parametrize("node_id", sorted(CASES))
def test_node_formula_matches_hand_computed_value(run, node_id):
    _, first, steady = CASES[node_id]
    out = col(run, node_id)
    assert out[0] == pytest.approx(first, abs=1e-12)
    assert out[2:] == pytest.approx(np.full(STEPS - 2, steady), abs=1e-12)


def test_sinusoidal_follows_brain_time(run):
    out = col(run, 40)
    assert out[0] == pytest.approx(0.75, abs=1e-12)  # sin(pi/2) = 1, amplitude 0.5
    assert out[50] == pytest.approx(0.25, abs=1e-12)  # t = 0.25 s: sin(3 pi / 2) = -1
    expected = [sinusoid(n * DT, 2.0, 0.25, 0.5) for n in range(STEPS)]
    assert out == pytest.approx(expected, abs=1e-12)


def test_derivative_is_scaled_change_of_input_since_last_step(run):
    out = col(run, 41)
    assert out[0] == pytest.approx(0.5)  # input 0, previous 0
    assert out[1] == pytest.approx(0.5 + 0.5 * 0.01 * 0.3 / DT)  # the step the input rose
    assert out[2:] == pytest.approx(np.full(STEPS - 2, 0.5))


def test_delay_outputs_input_from_steps_ago_and_zero_before(run):
    delay, source = col(run, 42), col(run, 40)
    assert np.all(delay[:4] == 0.0)  # 3 steps of fill, plus the synchronous-update step
    assert np.array_equal(delay[4:], source[: STEPS - 4])


def test_every_node_type_in_the_table_is_covered():
    covered = {n.type for n in NODES}
    assert covered == set(NODE_TYPES)


def test_outputs_stay_in_unit_interval(run):
    outputs, _ = run
    assert outputs.min() >= 0.0 and outputs.max() <= 1.0
