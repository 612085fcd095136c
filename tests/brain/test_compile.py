"""Brain compilation: flat arrays, bindings to phenotype muscles and receptors."""

from __future__ import annotations

import pytest
from brain_harness import genome_with, node

from esp.brain.compile import compile_brain
from esp.brain.nodes import NODE_TYPES
from esp.errors import InputError
from esp.genome.types import BrainNode, Ref, Skill

M0 = Ref(kind="muscle", gene=5, instance=0)
M1 = Ref(kind="muscle", gene=5, instance=1)
P0 = Ref(kind="photoreceptor", gene=7, instance=0)
GONE = Ref(kind="muscle", gene=99, instance=0)


def _genome():
    return genome_with([
        node(1, "sinusoidal", frequency=2.0),
        node(2, "sum", [1, 3]),
        node(3, "delay", [2], steps=4.6),
        BrainNode(id=4, type="muscle", inputs=(2,), ref=M1),
        BrainNode(id=5, type="muscle_length", ref=M0),
        BrainNode(id=6, type="photoreceptor", ref=P0),
        BrainNode(id=7, type="muscle", inputs=(1,), ref=GONE),
        node(8, "sigma", [1, 2, 5]),
    ], skills=[Skill(name="walk", sigma=8, nodes=(1, 2)), Skill(name="x", sigma=77, nodes=())],
        pandemonium=[("walk", "x")])


def test_inputs_are_csr_rows_in_wire_order():
    spec = compile_brain(_genome(), [M0, M1], [P0])
    rows = [spec.input_index[spec.input_start[i]:spec.input_start[i + 1]].tolist()
            for i in range(spec.n_nodes)]
    assert rows == [[], [0, 2], [1], [1], [], [], [0], [0, 1, 4]]
    assert spec.types.tolist() == [NODE_TYPES[t].code for t in
                                   ["sinusoidal", "sum", "delay", "muscle", "muscle_length",
                                    "photoreceptor", "muscle", "sigma"]]


def test_params_follow_table_order_with_defaults_and_integer_rounding():
    spec = compile_brain(_genome(), [M0, M1], [P0])
    assert spec.params[0, :3].tolist() == [2.0, 0.0, 1.0]  # frequency, phase, amplitude
    assert spec.params[2, 0] == 5.0 and spec.delay_length[2] == 5
    assert spec.delay_total == 5


def test_special_nodes_bind_in_plan_order_and_unbound_get_minus_one():
    spec = compile_brain(_genome(), [M0, M1], [P0])
    assert spec.effector_index.tolist() == [-1, -1, -1, 1, -1, -1, -1, -1]
    assert spec.sensor_index.tolist() == [-1, -1, -1, -1, 0, 0, -1, -1]
    # without the phenotype, the same genome's special nodes read nothing
    bare = compile_brain(_genome(), [], [])
    assert (bare.effector_index == -1).all() and (bare.sensor_index == -1).all()


def test_pandemonium_groups_list_sigma_rows_and_missing_sigma_is_minus_one():
    spec = compile_brain(_genome(), [M0, M1], [P0])
    assert spec.group_start.tolist() == [0, 2]
    assert spec.group_member.tolist() == [7, -1]
    assert spec.group_skills == (("walk", "x"),)


def test_spec_arrays_are_read_only():
    spec = compile_brain(_genome(), [M0, M1], [P0])
    with pytest.raises(ValueError):
        spec.params[0, 0] = 9.0


def test_unknown_node_type_is_an_input_error_naming_the_field():
    with pytest.raises(InputError, match=r"brain\[0\]\.type"):
        compile_brain(genome_with([node(1, "warp")]), [], [])
