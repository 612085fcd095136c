"""Scene files for `esp trace --scene` (docs/scene.md): lights, start pose, duration.

JSON (with "schema": 1) or TOML (schema optional), chosen by the file's suffix. Every
mistake is an InputError naming the file, the key and the reason.

    schema = 1
    duration = 10.0          # measured seconds
    settle = 1.0             # seconds before measurement starts
    floor_friction = 1.0
    [start]
    position = [0.0, 0.0]    # horizontal offset of the creature, m
    yaw = 90.0               # rotation about the vertical, degrees counter-clockwise
    [[lights]]
    position = [2.0, 0.0, 0.3]
    strength = 1.0
    path = [[0.0, [2.0, 0.0, 0.3]], [10.0, [0.0, 2.0, 0.3]]]   # optional (t, position)
    [[targets]]
    kind = "stack"           # "disc" (vulnerable) or "stack" (dangerous, spinning)
    position = [3.0, 1.0]    # centre on the floor, m
    strength = 1.0           # each disc's light
"""

from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from esp.errors import InputError
from esp.sim.world import TARGET_KINDS, Light, Scene, Target

SCHEMA = 1
_KEYS = {"schema", "duration", "settle", "floor_friction", "start", "lights", "targets"}


@dataclass(frozen=True, kw_only=True)
class SceneFile:
    """A loaded scene file; None for a value the file leaves to the task."""

    scene: Scene
    duration: float | None = None
    settle: float | None = None
    start_position: tuple[float, float] = (0.0, 0.0)
    start_yaw: float = 0.0  # radians
    light_paths: tuple = ()


def _number(source: str, fld: str, value: Any, low: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(source, fld, f"expected a finite number, got {value!r}")
    if low is not None and value < low:
        raise InputError(source, fld, f"must be at least {low}, got {value}")
    return float(value)


def _vector(source: str, fld: str, value: Any, n: int) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != n:
        raise InputError(source, fld, f"expected a list of {n} numbers, got {value!r}")
    return tuple(_number(source, f"{fld}[{i}]", x) for i, x in enumerate(value))


def load_scene_file(path: str | Path) -> SceneFile:
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise InputError(source, "", f"cannot read scene file: {err.strerror}") from None
    if path.suffix.lower() == ".toml":
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            raise InputError(source, "", f"not valid TOML: {err}") from None
        data.setdefault("schema", SCHEMA)
    elif path.suffix.lower() == ".json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise InputError(source, "", f"not valid JSON: {err}") from None
    else:
        raise InputError(source, "", "a scene file ends in .json or .toml")
    return scene_from_dict(data, source)


def scene_from_dict(data: Any, source: str = "<scene>") -> SceneFile:
    if not isinstance(data, dict):
        raise InputError(source, "", "a scene is a table/object")
    for key in data:
        if key not in _KEYS:
            raise InputError(source, key, f"unknown key (known: {', '.join(sorted(_KEYS))})")
    if data.get("schema") != SCHEMA:
        raise InputError(source, "schema", f"expected {SCHEMA}, got {data.get('schema')!r}")
    duration = data.get("duration")
    settle = data.get("settle")
    duration = None if duration is None else _number(source, "duration", duration, 0.01)
    settle = None if settle is None else _number(source, "settle", settle, 0.0)
    friction = _number(source, "floor_friction", data.get("floor_friction", 1.0), 0.0)
    start = data.get("start", {})
    if not isinstance(start, dict):
        raise InputError(source, "start", "expected a table with position and yaw")
    for key in start:
        if key not in ("position", "yaw"):
            raise InputError(source, f"start.{key}", "unknown key (known: position, yaw)")
    position = _vector(source, "start.position", start.get("position", [0.0, 0.0]), 2)
    yaw = math.radians(_number(source, "start.yaw", start.get("yaw", 0.0)))
    raw_lights = data.get("lights", [])
    if not isinstance(raw_lights, list):
        raise InputError(source, "lights", "expected a list of lights")
    lights, paths = [], []
    for i, raw in enumerate(raw_lights):
        fld = f"lights[{i}]"
        if not isinstance(raw, dict):
            raise InputError(source, fld, "expected a table with position and strength")
        for key in raw:
            if key not in ("position", "strength", "path"):
                raise InputError(source, f"{fld}.{key}",
                                 "unknown key (known: position, strength, path)")
        if "position" not in raw:
            raise InputError(source, f"{fld}.position", "missing")
        pos = _vector(source, f"{fld}.position", raw["position"], 3)
        strength = _number(source, f"{fld}.strength", raw.get("strength", 1.0), 0.0)
        lights.append(Light(position=pos, strength=strength))
        path = raw.get("path")
        if path is None:
            paths.append(None)
            continue
        if not isinstance(path, list) or not path:
            raise InputError(source, f"{fld}.path", "expected a list of [t, [x, y, z]]")
        waypoints, last = [], -math.inf
        for k, w in enumerate(path):
            if not isinstance(w, list) or len(w) != 2:
                raise InputError(source, f"{fld}.path[{k}]", "expected [t, [x, y, z]]")
            t = _number(source, f"{fld}.path[{k}][0]", w[0], 0.0)
            if t <= last:
                raise InputError(source, f"{fld}.path[{k}][0]", "times must increase")
            last = t
            waypoints.append((t, _vector(source, f"{fld}.path[{k}][1]", w[1], 3)))
        paths.append(tuple(waypoints))
    targets = _targets(source, data.get("targets", []))
    return SceneFile(scene=Scene(lights=tuple(lights), floor_friction=friction,
                                 targets=targets),
                     duration=duration, settle=settle, start_position=position,
                     start_yaw=yaw, light_paths=tuple(paths) if any(paths) else ())


def _targets(source: str, raw_targets: Any) -> tuple[Target, ...]:
    if not isinstance(raw_targets, list):
        raise InputError(source, "targets", "expected a list of targets")
    out = []
    for i, raw in enumerate(raw_targets):
        fld = f"targets[{i}]"
        if not isinstance(raw, dict):
            raise InputError(source, fld, "expected a table with kind and position")
        for key in raw:
            if key not in ("kind", "position", "strength"):
                raise InputError(source, f"{fld}.{key}",
                                 "unknown key (known: kind, position, strength)")
        kind = raw.get("kind")
        if kind not in TARGET_KINDS:
            raise InputError(source, f"{fld}.kind",
                             f"expected one of {', '.join(TARGET_KINDS)}, got {kind!r}")
        if "position" not in raw:
            raise InputError(source, f"{fld}.position", "missing")
        pos = _vector(source, f"{fld}.position", raw["position"], 2)
        strength = _number(source, f"{fld}.strength", raw.get("strength", 1.0), 0.0)
        out.append(Target(kind=kind, position=pos, strength=strength))
    return tuple(out)


def apply_start_pose(model: mujoco.MjModel, position: tuple[float, float], yaw: float) -> None:
    """Move and turn the creature's start pose (the root free joint's qpos0, which every
    rollout resets to)."""
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "root")
    if jid < 0:
        raise ValueError("model has no free joint named 'root'")
    adr = int(model.jnt_qposadr[jid])
    model.qpos0[adr] += position[0]
    model.qpos0[adr + 1] += position[1]
    turn = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    quat = np.zeros(4)
    mujoco.mju_mulQuat(quat, turn, np.array(model.qpos0[adr + 3:adr + 7]))
    model.qpos0[adr + 3:adr + 7] = quat
