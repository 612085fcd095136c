"""Hostile and broken input files through the real CLI: truncated, wrong types, out of
range, NaN and infinity, unknown versions, graphs past the caps (a self-cycle with deep
recursion), unknown settings. Each is one line on stderr naming the file, the field and
the reason, exit status 2, and nothing on disk changes."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from esp.genome.codec import genome_to_dict
from esp.genome.random import random_genome


def esp(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "esp.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=120, cwd=cwd)


def valid_doc() -> dict:
    return genome_to_dict(random_genome(np.random.default_rng(1)))


def _set(doc, path, value):
    node = doc
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return doc


def _self_cycle(doc):
    # The root segment connected to itself, expressed 1000 times deep: past the caps.
    root = doc["segments"][0]
    root["recursive_limit"] = 1000
    doc["joints"].append({**doc["joints"][0], "id": 999, "parent": root["id"],
                          "child": root["id"]})
    return doc


GENOME_CASES = {
    "truncated": (lambda: json.dumps(valid_doc())[:300], "JSON"),
    "wrong type": (lambda: json.dumps(_set(valid_doc(), ["segments", 0, "size"], "big")),
                   "segments[0].size"),
    "out of range": (lambda: json.dumps(_set(valid_doc(), ["segments", 0, "density"], 1e12)),
                     "segments[0].density"),
    "nan": (lambda: json.dumps(_set(valid_doc(), ["segments", 1, "friction"], float("nan"))),
            "NaN is not a valid JSON number"),
    "infinity": (lambda: json.dumps(_set(valid_doc(), ["joints", 0, "scale"], float("inf"))),
                 "Infinity is not a valid JSON number"),
    "unknown version": (lambda: json.dumps(_set(valid_doc(), ["schema"], 99)), "schema"),
    "not an object": (lambda: "[1, 2, 3]", "object"),
    "self cycle past the caps": (lambda: json.dumps(_self_cycle(valid_doc())), "recursive"),
    "empty file": (lambda: "", "JSON"),
}


@pytest.mark.parametrize("case", sorted(GENOME_CASES))
def test_a_broken_genome_file_is_one_clear_line_and_writes_nothing(tmp_path, case):
    make, words = GENOME_CASES[case]
    genome = tmp_path / "creature.json"
    genome.write_text(make())
    before = genome.read_bytes()
    for args in (["export", genome, "--mjcf", tmp_path / "out.xml"],
                 ["trace", genome, "--out", tmp_path / "trace.json"]):
        proc = esp(*args)
        assert proc.returncode == 2, (case, proc.stderr)
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
        assert str(genome) in lines[0] and words.lower() in lines[0].lower(), lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["creature.json"]
    assert genome.read_bytes() == before


SETTINGS_CASES = {
    "truncated": ("population = 4\ngenerations = [1, 2", "TOML"),
    "wrong type": ("population = 'many'\n", "population"),
    "boolean for a count": ("generations = true\n", "generations"),
    "out of range": ("elite = 50\npopulation = 10\n", "elite"),
    "negative": ("seed = -1\n", "seed"),
    "nan": ("crossover_rate = nan\n", "crossover_rate"),
    "infinity": ("target_fitness = inf\n", "target_fitness"),
    "unknown setting": ("populaton = 4\n", "populaton"),
    "unknown executor": ("executor = 'gpu'\n", "executor"),
    "nan task parameter": ("[task_params]\nduration = nan\n", "task_params.duration"),
    "bad mutation rate": ("[mutation]\nadd_node = 3.0\n", "mutation.add_node"),
    "bad shaping": ("[[shaping]]\nfrom_generation = -2\n", "shaping[0].from_generation"),
}


@pytest.mark.parametrize("case", sorted(SETTINGS_CASES))
def test_a_broken_settings_file_is_one_clear_line_and_makes_no_run(tmp_path, case):
    text, words = SETTINGS_CASES[case]
    settings = tmp_path / "settings.toml"
    settings.write_text(text)
    proc = esp("evolve", "--settings", settings, "--out", tmp_path / "run")
    assert proc.returncode == 2, (case, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert str(settings) in lines[0] and words in lines[0], lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["settings.toml"]


def test_a_damaged_run_database_is_one_clear_line_and_is_left_as_it_was(tmp_path):
    run = tmp_path / "run"
    assert esp("evolve", "--out", run, "--population", 2, "--elite", 1, "--generations", 1,
               "--workers", 1,
               "--param", "duration=0.2").returncode == 0
    db = run / "run.db"
    db.write_bytes(db.read_bytes()[:1000])
    damaged = db.read_bytes()
    for command in ("resume", "show"):
        proc = esp(command, run)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert "run.db" in proc.stderr
    assert db.read_bytes() == damaged


SCENE_CASES = {
    "truncated json": ("scene.json", '{"schema": 1, "lights": [', "JSON"),
    "wrong type": ("scene.toml", 'schema = 1\n[start]\nyaw = "north"\n', "start.yaw"),
    "nan": ("scene.toml", "schema = 1\nduration = nan\n", "duration"),
    "unknown version": ("scene.json", '{"schema": 7}', "schema"),
    "unknown key": ("scene.toml", "schema = 1\ngravity = 3\n", "gravity"),
}


@pytest.mark.parametrize("case", sorted(SCENE_CASES))
def test_a_broken_scene_file_is_one_clear_line_and_writes_nothing(tmp_path, case):
    name, text, words = SCENE_CASES[case]
    genome = tmp_path / "creature.json"
    genome.write_text(json.dumps(valid_doc()))
    scene = tmp_path / name
    scene.write_text(text)
    proc = esp("trace", genome, "--scene", scene, "--out", tmp_path / "trace.json")
    assert proc.returncode == 2, (case, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert str(scene) in lines[0] and words.lower() in lines[0].lower(), lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["creature.json", name])


SYLLABUS_CASES = {
    "truncated": ('name = "x"\n[[skill]\n', "TOML"),
    "unknown task": ('name = "x"\n[[skill]]\nname = "A"\ntask = "juggle"\n', "juggle"),
    "uses a later skill": ('name = "x"\n[[skill]]\nname = "A"\ntask = "forward"\n'
                           'uses = ["B"]\n[[skill]]\nname = "B"\ntask = "left_turn"\n', "B"),
    "bad number": ('name = "x"\n[[skill]]\nname = "A"\ntask = "forward"\n'
                   'evolution = { population = -3 }\n', "population"),
}


@pytest.mark.parametrize("case", sorted(SYLLABUS_CASES))
def test_a_broken_syllabus_file_is_one_clear_line_and_starts_nothing(tmp_path, case):
    text, words = SYLLABUS_CASES[case]
    syllabus = tmp_path / "course.toml"
    syllabus.write_text(text)
    for args in (["syllabus", "show", syllabus],
                 ["evolve", "--syllabus", syllabus, "--out", tmp_path / "run"]):
        proc = esp(*args, cwd=tmp_path)
        assert proc.returncode == 2, (case, proc.stderr)
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
        assert str(syllabus) in lines[0] and words.lower() in lines[0].lower(), lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["course.toml"]
