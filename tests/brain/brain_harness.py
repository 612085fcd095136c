"""Runs hand-built brains on a one-box MuJoCo model through the real rollout."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from esp.brain.compile import compile_brain
from esp.genome.types import BrainNode, Genome, Segment
from esp.sim.rollout import RolloutConfig, index_by_names, rollout

sys.path.insert(0, str(Path(__file__).parents[1] / "sim"))
from handmade import chain_model  # noqa: E402

DT = 0.005


def genome_with(nodes: list[BrainNode], skills=(), pandemonium=()) -> Genome:
    seg = Segment(id=1, shape="box", size=(0.1, 0.05, 0.05), density=500.0, friction=1.0)
    return Genome(root=1, segments=(seg,), brain=tuple(nodes), skills=tuple(skills),
                  pandemonium=tuple(pandemonium))


def run_brain(genome: Genome, steps: int, backend: str, drive=None):
    """Every brain output per step ([steps, n]) and the rollout result."""
    index = index_by_names(chain_model(segments=1, lights=(), eyes=(), timestep=DT))
    spec = compile_brain(genome, [], [])
    config = RolloutConfig(duration=steps * DT, settle=0.0, record_every=1,
                           drive=dict(drive or {}))
    result = rollout(index, spec, None, config, backend=backend)
    assert result.failure is None
    return result.outputs, result, spec


def node(i: int, type_: str, inputs=(), **params) -> BrainNode:
    return BrainNode(id=i, type=type_, params=params, inputs=tuple(inputs))


def sinusoid(t: float, frequency: float, phase: float, amplitude: float) -> float:
    return 0.5 + 0.5 * amplitude * math.sin(2.0 * math.pi * (frequency * t + phase))


__all__ = ["DT", "genome_with", "node", "np", "run_brain", "sinusoid"]
