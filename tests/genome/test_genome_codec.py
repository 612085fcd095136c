"""Genome file format: exact round trips, atomic saves and one test per validation error
class, each checking the field path and the reason (issue: genome file errors)."""

from __future__ import annotations

import copy
import json
import math
import os

import numpy as np
import pytest

from esp.errors import InputError
from esp.genome.codec import (
    dumps,
    genome_from_dict,
    genome_to_dict,
    load_genome,
    loads,
    save_genome,
)
from esp.genome.random import random_genome
from esp.genome.sync import collect_garbage, in_sync, normalize


@pytest.fixture
def doc() -> dict:
    g = random_genome(np.random.default_rng(42))
    data = genome_to_dict(g)
    # Make sure the fixture has the parts the edits below reach into.
    assert data["joints"] and data["muscles"] and len(data["brain"]) > 3
    return data


def node_index(data: dict, type_name: str) -> int:
    return next(i for i, n in enumerate(data["brain"]) if n["type"] == type_name)


def expect(data, field: str, reason: str):
    with pytest.raises(InputError) as e:
        genome_from_dict(data, "creature.json")
    assert e.value.field == field
    assert reason in e.value.reason
    assert str(e.value).startswith(f"creature.json: {field}")


def test_round_trip_is_exact_for_floats_and_structure():
    for seed in range(20):
        g = random_genome(np.random.default_rng(seed))
        assert genome_from_dict(genome_to_dict(g)) == g
        assert loads(dumps(g)) == g
    # A float that only the shortest repr preserves.
    g = random_genome(np.random.default_rng(0))
    data = genome_to_dict(g)
    data["segments"][0]["density"] = 0.1 + 0.2 + 999.0
    assert genome_to_dict(loads(json.dumps(data)))["segments"][0]["density"] == 0.1 + 0.2 + 999


def test_gait_peak_is_kept_when_measured_and_checked(doc):
    g = genome_from_dict(doc)
    assert g.gait_peak is None and "gait_peak" not in genome_to_dict(g)
    measured = genome_from_dict({**doc, "gait_peak": 4.25})
    assert measured.gait_peak == 4.25 and genome_from_dict(genome_to_dict(measured)) == measured
    expect({**doc, "gait_peak": -1.0}, "gait_peak", "outside the allowed range")
    expect({**doc, "gait_peak": "hard"}, "gait_peak", "expected a number")


def test_missing_and_unknown_keys(doc):
    bad = copy.deepcopy(doc)
    del bad["segments"][0]["density"]
    expect(bad, "segments[0].density", "missing")
    bad = copy.deepcopy(doc)
    bad["joints"][0]["colour"] = "red"
    expect(bad, "joints[0].colour", "unknown field")
    bad = copy.deepcopy(doc)
    bad["extra"] = 1
    expect(bad, "extra", "unknown field")


def test_wrong_types_and_bool_is_not_a_number(doc):
    bad = copy.deepcopy(doc)
    bad["segments"][0]["friction"] = True
    expect(bad, "segments[0].friction", "expected a number")
    bad = copy.deepcopy(doc)
    bad["joints"][0]["anchor"] = "up"
    expect(bad, "joints[0].anchor", "expected an array")
    bad = copy.deepcopy(doc)
    bad["muscles"][0]["id"] = 1.5
    expect(bad, "muscles[0].id", "expected an integer")


def test_non_finite_and_out_of_range_numbers(doc):
    bad = copy.deepcopy(doc)
    bad["segments"][0]["size"][1] = math.nan
    expect(bad, "segments[0].size[1]", "not a finite number")
    bad = copy.deepcopy(doc)
    bad["muscles"][0]["strength"] = 1e9
    expect(bad, "muscles[0].strength", "outside the allowed range")
    bad = copy.deepcopy(doc)
    i = node_index(bad, "sinusoidal")
    bad["brain"][i]["params"]["frequency"] = 99.0
    expect(bad, f"brain[{i}].params.frequency", "outside the allowed range")
    with pytest.raises(InputError, match="not a valid JSON number"):
        loads(dumps(genome_from_dict(doc)).replace('"density": ', '"density": NaN, "x": ', 1))


def test_unknown_shape_joint_and_node_types(doc):
    for group, field, value in [("segments", "shape", "cone"), ("joints", "type", "ball"),
                                ("brain", "type", "neuron")]:
        bad = copy.deepcopy(doc)
        bad[group][0][field] = value
        expect(bad, f"{group}[0].{field}", "unknown value")


def test_unknown_and_future_schema_versions(doc):
    bad = dict(doc, schema=2)
    expect(bad, "schema", "newer than this esp")
    bad = dict(doc, schema=0)
    expect(bad, "schema", "unknown schema version")


def test_duplicate_ids_across_groups(doc):
    bad = copy.deepcopy(doc)
    bad["muscles"][0]["id"] = bad["segments"][0]["id"]
    expect(bad, "muscles[0].id", "duplicate id")


def test_references_to_missing_ids(doc):
    cases = [("joints", "child", "no segment"), ("muscles", "joint", "no joint")]
    for group, field, reason in cases:
        bad = copy.deepcopy(doc)
        bad[group][0][field] = 9999
        expect(bad, f"{group}[0].{field}", reason)
    bad = copy.deepcopy(doc)
    i = node_index(bad, "muscle")
    bad["brain"][i]["inputs"] = [9999]
    expect(bad, f"brain[{i}].inputs[0]", "no brain node")
    bad = copy.deepcopy(doc)
    bad["brain"][i]["ref"]["gene"] = 9999
    expect(bad, f"brain[{i}].ref.gene", "no muscle gene")
    bad = copy.deepcopy(doc)
    bad["root"] = 9999
    expect(bad, "root", "no segment")


def test_skills_and_pandemonium_references(doc):
    bad = copy.deepcopy(doc)
    bad["skills"] = [{"name": "walk", "sigma": bad["brain"][0]["id"], "nodes": []}]
    if bad["brain"][0]["type"] != "sigma":
        expect(bad, "skills[0].sigma", "no sigma node")
    ok = copy.deepcopy(doc)
    sid = max(n["id"] for n in ok["brain"]) + 100
    ok["brain"].append({"id": sid, "type": "sigma", "inputs": [ok["brain"][0]["id"]]})
    ok["skills"] = [{"name": "walk", "sigma": sid, "nodes": [sid]}]
    ok["pandemonium"] = [["walk", "swim"]]
    expect(ok, "pandemonium[0][1]", "no skill is named 'swim'")
    ok["pandemonium"] = [["walk"]]
    assert genome_from_dict(ok).skills[0].name == "walk"


def test_arity_and_zero_directions(doc):
    bad = copy.deepcopy(doc)
    i = node_index(bad, "muscle")
    bad["brain"][i]["inputs"] = bad["brain"][i]["inputs"] * 2
    expect(bad, f"brain[{i}].inputs", "at most 1 inputs")
    bad = copy.deepcopy(doc)
    bad["joints"][0]["anchor"] = [0, 0, 0]
    expect(bad, "joints[0].anchor", "zero vector")


def test_truncated_and_invalid_json():
    text = dumps(random_genome(np.random.default_rng(1)))
    with pytest.raises(InputError) as e:
        loads(text[: len(text) // 2], "half.json")
    assert "invalid JSON" in e.value.reason and e.value.source == "half.json"
    with pytest.raises(InputError, match="expected an object"):
        loads("[1, 2]", "list.json")


def test_load_reports_unreadable_files(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        load_genome(tmp_path / "absent.json")


def test_save_is_atomic_and_a_failed_save_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "g.json"
    first = random_genome(np.random.default_rng(1))
    save_genome(first, path)
    assert load_genome(path) == first
    before = path.read_bytes()

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError):
        save_genome(random_genome(np.random.default_rng(2)), path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.json"]


def test_garbage_collection_drops_unreachable_parts_and_sync_restores_special_nodes(doc):
    g = genome_from_dict(doc)
    # Cut the root off from everything: only the root and its receptors may remain.
    cut = collect_garbage(type(g)(root=g.root, segments=g.segments, muscles=g.muscles,
                                  photoreceptors=g.photoreceptors, brain=g.brain))
    assert [s.id for s in cut.segments] == [g.root] and not cut.muscles
    assert all(n.ref is None or n.ref.kind == "photoreceptor" for n in cut.brain)
    stripped = type(g)(root=g.root, segments=g.segments, joints=g.joints, muscles=g.muscles)
    assert not in_sync(stripped)
    synced = normalize(stripped)
    assert in_sync(synced)
    assert sum(n.type == "muscle" for n in synced.brain) == sum(
        n.type == "muscle" for n in g.brain)


def test_documented_example_is_a_valid_synced_genome():
    from pathlib import Path

    text = (Path(__file__).parents[2] / "docs" / "genome.md").read_text()
    example = text.split("```json\n", 1)[1].split("```", 1)[0]
    g = loads(example, "docs/genome.md")
    assert in_sync(g) and len(g.brain) == 4
