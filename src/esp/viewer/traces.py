"""Traces for the viewer: read a trace file, or simulate a genome into a trace document.

A genome is rolled out on its task's first scenario (default task: forward) in that
scenario's scene, or in a given scene; a creature with photoreceptors in a scene without
lights gets one at esp.viewer.scenes.DEFAULT_LIGHT so it has something to see. Drives
name a skill (its sigma node) or a brain node id. The trace's meta also lists the
genome's skills and locks so the viewer can label the brain.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

from esp.errors import InputError
from esp.genome.codec import genome_from_dict
from esp.genome.types import Genome
from esp.sim.world import Light, Scene
from esp.viewer.scenes import DEFAULT_LIGHT


def read_json(path: Path) -> dict:
    """A JSON object from a file; InputError naming the file otherwise."""
    try:
        data = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise InputError(str(path), "", "no such file") from None
    except (OSError, ValueError) as err:
        raise InputError(str(path), "", f"not readable JSON ({err})") from None
    if not isinstance(data, dict):
        raise InputError(str(path), "", "expected a JSON object")
    return data


def is_trace(doc: dict) -> bool:
    """A trace document has frames and a static part; a genome has segments."""
    return "frames" in doc and "static" in doc


def check_trace(doc: dict, source: str) -> dict:
    """The trace itself if it has what the viewer draws; InputError otherwise."""
    if doc.get("schema") != 1:
        raise InputError(source, "schema", f"unknown trace version {doc.get('schema')!r}")
    static = doc.get("static")
    if not isinstance(static, dict) or not isinstance(static.get("segments"), list):
        raise InputError(source, "static.segments", "missing")
    if not isinstance(doc.get("frames"), list) or not doc["frames"]:
        raise InputError(source, "frames", "no frames")
    return doc


def resolve_drive(genome: Genome, drive: dict[str, float], source: str = "<argument>"
                  ) -> dict[int, float]:
    """Skill names or node ids -> {node id: value}; InputError for unknown ones."""
    skills = {s.name: s.sigma for s in genome.skills}
    ids = {n.id for n in genome.brain}
    out: dict[int, float] = {}
    for key, value in drive.items():
        if key in skills:
            out[skills[key]] = float(value)
        elif str(key).isdigit() and int(key) in ids:
            out[int(key)] = float(value)
        else:
            known = ", ".join(sorted(skills)) or "none"
            raise InputError(source, f"drive {key}",
                             f"no such skill or brain node id (skills: {known})")
        if not 0.0 <= float(value) <= 1.0:
            raise InputError(source, f"drive {key}", "value must be in [0, 1]")
    return out


def scene_for(genome: Genome, scene: Scene) -> Scene:
    """The scene, with a default light if the creature can see and the scene is dark."""
    if genome.photoreceptors and not scene.lights:
        return replace(scene, lights=(Light(position=DEFAULT_LIGHT),))
    return scene


def genome_meta(genome: Genome) -> dict:
    """What the brain view labels: skills, locked node ids."""
    return {"skills": [{"name": s.name, "sigma": s.sigma, "nodes": list(s.nodes)}
                       for s in genome.skills],
            "locked": [n.id for n in genome.brain if n.locked]}


def make_trace(genome: Genome, *, task: str = "forward", params: dict | None = None,
               scene: Scene | None = None, drive: dict[int, float] | None = None,
               duration: float | None = None, record_every: int = 4,
               meta: dict | None = None, scene_file=None) -> dict:
    """Simulate `genome` on the task's first scenario and return the trace document.
    scene_file: an esp.sim.scenefile.SceneFile (docs/scene.md) replacing the task's scene,
    light paths, start pose and, where it gives them, duration and settle time."""
    import numpy as np

    from esp.body.express import express
    from esp.body.mjcf import build_model
    from esp.brain.compile import compile_brain
    from esp.sim.rollout import RolloutConfig, rollout
    from esp.sim.trace import trace_to_dict
    from esp.tasks.evaluate import EvalRequest
    from esp.tasks.registry import get_task

    request = EvalRequest(task=task, params=dict(params or {}))
    t = get_task(request.task)
    parsed = t.parse_params(dict(request.params))
    rng = np.random.default_rng(np.random.SeedSequence([request.seed, 0x5CE2]))
    scenario = list(t.scenarios(parsed, rng))[0]
    if scene_file is not None:
        scene = scene_file.scene
        scenario = replace(scenario, scene=scene, light_paths=scene_file.light_paths,
                           duration=scene_file.duration or scenario.duration,
                           settle=scenario.settle if scene_file.settle is None
                           else scene_file.settle)
    world = scene_for(genome, scene if scene is not None else scenario.scene)
    paths = scenario.light_paths if len(world.lights) == len(scenario.scene.lights) else ()
    plan = express(genome)
    built = build_model(plan, world)
    if scene_file is not None:
        from esp.sim.scenefile import apply_start_pose

        apply_start_pose(built.model, scene_file.start_position, scene_file.start_yaw)
    brain = compile_brain(genome, [m.ref for m in plan.muscles],
                          [r.ref for r in plan.receptors])
    config = RolloutConfig(duration=scenario.duration if duration is None else duration,
                           settle=scenario.settle, record_every=record_every,
                           drive=dict(drive or {}), light_paths=paths or None)
    result = rollout(built, brain, world, config)
    info = {"task": task, "scenario": scenario.name, "failure": result.failure,
            **genome_meta(genome), **(meta or {})}
    return trace_to_dict(result, built, genome, info)


def load_any(path: str | Path, **kw) -> dict:
    """A trace document from a trace file, or from a genome file simulated by make_trace."""
    path = Path(path)
    doc = read_json(path)
    if is_trace(doc):
        return check_trace(doc, str(path))
    genome = genome_from_dict(doc, str(path))
    drive = kw.pop("drive_names", None)
    if drive:
        kw["drive"] = resolve_drive(genome, drive)
    return make_trace(genome, meta={"genome": str(path)}, **kw)
