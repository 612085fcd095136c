"""Traces: one rollout as JSON, the only thing the viewer reads (docs/trace.md).

A trace has a static part (segment shapes and sizes, muscle attachment pairs, receptor
sites, lights, brain nodes, pandemonium groups) and one record per recorded frame (every
segment's position and orientation, muscle activations and length signals, receptor
signals, brain outputs, light positions, creature-floor contacts, pandemonium winners).
The static part comes from the MuJoCo model by the names of docs/architecture.md, so any
model that follows them can be traced. Schema version 1.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from esp.genome.types import Genome
from esp.sim.rollout import RolloutResult, model_index

SCHEMA = 1
DIGITS = 6  # decimals kept: micrometres and micro-units are plenty for viewing

_SHAPES = {int(mujoco.mjtGeom.mjGEOM_BOX): "box", int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
           int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule"}


def _r(a) -> Any:
    return np.round(np.asarray(a, np.float64), DIGITS).tolist()


def _site(model: mujoco.MjModel, name: str, body_segment: dict[int, int]) -> dict:
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name)
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, model.site_quat[sid])
    return {"segment": body_segment.get(int(model.site_bodyid[sid]), -1),
            "position": _r(model.site_pos[sid]), "facing": _r(mat[[2, 5, 8]])}


def _static(built, genome: Genome | None) -> dict:
    ix = model_index(built)
    m = ix.model
    body_segment = {int(b): s for s, b in enumerate(ix.segment_bodies)}
    segments = []
    for s, body in enumerate(ix.segment_bodies):
        gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"seg{s}")
        if gid < 0:
            gid = int(m.body_geomadr[body])
        parent = body_segment.get(int(m.body_parentid[body]), -1)
        segments.append({"index": s, "shape": _SHAPES.get(int(m.geom_type[gid]), "mesh"),
                         "size": _r(m.geom_size[gid]), "parent": parent})
    muscles = []
    for j in range(len(ix.tendons)):
        a, b = (_site(m, f"muscle{j}_{end}", body_segment) for end in "ab")
        muscles.append({"index": j, "a": {"segment": a["segment"], "position": a["position"]},
                        "b": {"segment": b["segment"], "position": b["position"]},
                        "rest_length": round(float(ix.muscle_rest[j]), DIGITS)})
    receptors = [{"index": k, **_site(m, f"eye{k}", body_segment)}
                 for k in range(len(ix.receptor_sites))]
    out = {"segments": segments, "muscles": muscles, "receptors": receptors,
           "lights": [{"index": i} for i in range(len(ix.light_bodies))]}
    scene = getattr(built, "scene", None)
    if scene is not None:
        for entry, light in zip(out["lights"], scene.all_lights, strict=True):
            entry["strength"] = float(light.strength)
        out["targets"] = [{"index": t, "kind": tg.kind, "position": _r(tg.position),
                           "lethal": tg.lethal} for t, tg in enumerate(scene.targets)]
    if genome is not None:
        out["brain"] = [{"id": n.id, "type": n.type, "inputs": list(n.inputs)}
                        for n in genome.brain]
        out["pandemonium"] = [list(g) for g in genome.pandemonium]
        out["skills"] = [{"name": k.name, "sigma": k.sigma} for k in genome.skills]
    return out


def _winner_names(result: RolloutResult, genome: Genome | None) -> list[list]:
    # Per frame and pandemonium group: the skill in control, None when none is active.
    groups = genome.pandemonium if genome is not None else ()
    out = []
    for row in np.asarray(result.winners).tolist():
        out.append([None if w < 0 else (groups[g][w] if g < len(groups) else str(w))
                    for g, w in enumerate(row)])
    return out


def _placed_targets(static: dict, result: RolloutResult) -> dict:
    """Targets where they stood while measured (a scene laid out again when measurement
    started, esp.sim.rollout.Facing, moved them from the scene's place)."""
    placed = result.target_positions
    for entry in static.get("targets", ()):
        if placed is not None and entry["index"] < len(placed):
            entry["position"] = _r(placed[entry["index"]])
    return static


def trace_to_dict(result: RolloutResult, built, genome: Genome | None = None,
                  meta: dict | None = None) -> dict:
    """The trace document of one rollout (JSON-ready: plain lists, numbers, strings)."""
    frames = []
    winners = _winner_names(result, genome)
    for f, t in enumerate(result.times):
        pose = np.concatenate([result.xpos[f], result.xquat[f]], axis=1)
        contacts = [[s, round(float(v), DIGITS)] for s, v in enumerate(result.floor_force[f])
                    if v > 0.0]
        frames.append({
            "t": round(float(t), DIGITS),
            "segments": _r(pose),
            "com": _r(result.com[f]),
            "muscles": _r(result.controls[f]),
            "muscle_lengths": _r(result.muscle_signals[f]),
            "receptors": _r(result.receptor_signals[f]),
            "nodes": _r(result.outputs[f]),
            "lights": _r(result.light_positions[f]),
            "contacts": contacts,
            "targets": [[t, round(float(v), DIGITS)]
                        for t, v in enumerate(result.target_force[f]) if v > 0.0],
            "winners": winners[f],
        })
    return {
        "schema": SCHEMA,
        "meta": dict(meta or {}),
        "timestep": result.timestep,
        "static": _placed_targets(_static(built, genome), result),
        "frames": frames,
        "summary": {
            "steps": result.steps, "failure": result.failure,
            "failure_step": result.failure_step, "muscle_work": result.muscle_work,
            "max_speed": result.max_speed, "max_floor_force": result.max_floor_force,
            "settled_com": _r(result.settled_com),
            "destroyed_step": result.destroyed_step, "impact_step": result.impact_step,
            "target_touch": [int(v) for v in result.target_touch],
        },
    }


def save_trace(result: RolloutResult, built, genome: Genome | None, meta: dict | None,
               path: str | Path) -> Path:
    """Write the trace as JSON; written to a temporary name first, then renamed."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(trace_to_dict(result, built, genome, meta), allow_nan=False))
    tmp.replace(path)
    return path
