"""Synchronous update, drive overrides and pandemonium, on both backends."""

from __future__ import annotations

import pytest
from brain_harness import genome_with, node, np, run_brain

from esp.genome.types import Skill

BACKENDS = ["python", "native"]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("reverse", [False, True])
def test_update_is_synchronous_whatever_the_node_order(backend, reverse):
    nodes = [node(1, "constant", value=0.3), node(2, "complement", [1]),
             node(3, "complement", [2])]
    if reverse:
        nodes = nodes[::-1]
    outputs, _, spec = run_brain(genome_with(nodes), 4, backend)
    b, c = outputs[:, spec.row(2)], outputs[:, spec.row(3)]
    # a sequential update would give c = 1 - b of the same step
    assert b.tolist() == pytest.approx([1.0, 0.7, 0.7, 0.7])
    assert c.tolist() == pytest.approx([1.0, 0.0, 0.3, 0.3])


def _skills_genome():
    # skill sigma nodes 60..66 fed by constants; group members listed in order
    consts = {10: 0.3, 11: 0.7, 12: 0.7, 13: 0.2, 14: 0.6}
    nodes = [node(i, "constant", value=v) for i, v in consts.items()]
    feeds = {60: [10], 61: [11], 62: [12], 63: [], 64: [], 65: [13], 66: [14]}
    nodes += [node(i, "sigma", src) for i, src in feeds.items()]
    nodes.append(node(70, "multiply", [62, 11]))  # reads a suppressed skill's sigma
    names = "ABCDEFG"
    skills = [Skill(name=names[k], sigma=60 + k, nodes=()) for k in range(7)]
    groups = [("A", "B", "C"), ("D", "E"), ("F", "G")]
    return genome_with(nodes, skills, groups)


@pytest.mark.parametrize("backend", BACKENDS)
def test_pandemonium_highest_sigma_wins_ties_to_first_listed_and_zero_means_none(backend):
    outputs, result, spec = run_brain(_skills_genome(), 5, backend)
    last = outputs[-1]
    assert result.winners[-1].tolist() == [1, -1, 1]
    assert last[spec.row(61)] == pytest.approx(0.7)  # B beat A and tied C, listed first
    assert last[spec.row(60)] == 0.0 and last[spec.row(62)] == 0.0
    assert last[spec.row(65)] == 0.0 and last[spec.row(66)] == pytest.approx(0.6)
    # downstream of a suppressed sigma the signal is silent
    assert last[spec.row(70)] == 0.0
    # sigma nodes are immediate: they read this step's constants, so the competition is
    # already decided in the very first step
    assert result.winners[0].tolist() == [1, -1, 1]


@pytest.mark.parametrize("backend", BACKENDS)
def test_drive_holds_a_node_before_pandemonium_decides(backend):
    outputs, result, spec = run_brain(_skills_genome(), 5, backend, drive={60: 1.0, 63: 0.4})
    assert np.all(outputs[:, spec.row(60)] == 1.0)
    assert result.winners[-1].tolist() == [0, 0, 1]
    assert outputs[-1, spec.row(61)] == 0.0
    assert np.all(outputs[:, spec.row(63)] == pytest.approx(0.4))


@pytest.mark.parametrize("backend", BACKENDS)
def test_drive_at_zero_silences_a_skill(backend):
    outputs, result, spec = run_brain(_skills_genome(), 5, backend, drive={61: 0.0, 62: 0.0})
    assert result.winners[-1].tolist()[0] == 0  # A is the only active member left
    assert outputs[-1, spec.row(60)] == pytest.approx(0.3)
