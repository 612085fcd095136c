"""Trace documents: schema, static part and per-frame content from a real rollout."""

from __future__ import annotations

import json

import numpy as np
from handmade import chain_model, random_brain_genome

from esp.brain.compile import compile_brain
from esp.sim.rollout import RolloutConfig, index_by_names, rollout
from esp.sim.trace import save_trace, trace_to_dict
from esp.sim.world import Light, Scene


def _traced(tmp_path):
    eyes = ((0, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)),)
    ix = index_by_names(chain_model(segments=3, eyes=eyes))
    genome, muscles, receptors = random_brain_genome(np.random.default_rng(2), 4, 1)
    result = rollout(ix, compile_brain(genome, muscles, receptors),
                     Scene(lights=(Light(position=(1.0, 0.0, 0.2)),)),
                     RolloutConfig(duration=0.3, settle=0.2, record_every=10))
    path = save_trace(result, ix, genome, {"task": "test"}, tmp_path / "t.json")
    return json.loads(path.read_text()), result, genome


def test_trace_has_schema_static_part_and_one_record_per_frame(tmp_path):
    doc, result, genome = _traced(tmp_path)
    assert doc["schema"] == 1 and doc["meta"] == {"task": "test"}
    static = doc["static"]
    assert [s["shape"] for s in static["segments"]] == ["box"] * 3
    assert [s["parent"] for s in static["segments"]] == [-1, 0, 1]
    assert static["muscles"][0]["a"]["segment"] == 0 and static["muscles"][0]["b"]["segment"] == 1
    assert static["receptors"][0]["facing"] == [1.0, 0.0, 0.0]
    assert len(static["brain"]) == len(genome.brain)
    assert len(doc["frames"]) == len(result.times)


def test_trace_frames_carry_poses_signals_lights_and_contacts(tmp_path):
    doc, result, _ = _traced(tmp_path)
    last = doc["frames"][-1]
    assert np.allclose(np.array(last["segments"])[:, :3], result.xpos[-1], atol=1e-6)
    assert np.allclose(np.array(last["segments"])[:, 3:], result.xquat[-1], atol=1e-6)
    assert len(last["muscles"]) == 4 and len(last["receptors"]) == 1
    assert last["lights"] == [[1.0, 0.0, 0.2]]
    assert last["contacts"] and all(f > 0 for _, f in last["contacts"])  # resting on the floor
    assert doc["summary"]["failure"] is None


def test_trace_dict_is_plain_json(tmp_path):
    doc, result, genome = _traced(tmp_path)
    ix = index_by_names(chain_model(segments=3, eyes=((0, (0.1, 0.0, 0.0), (1.0, 0.0, 0.0)),)))
    again = trace_to_dict(result, ix, genome, {"task": "test"})
    assert json.loads(json.dumps(again)) == doc
