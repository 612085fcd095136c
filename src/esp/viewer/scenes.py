"""Scene files for the viewer and `esp render --scene` (docs/viewer.md).

A scene file is JSON: `{"schema": 1, "lights": [{"position": [x, y, z], "strength": 1}],
"floor_friction": 1.0}`; positions in m. Bad files raise InputError naming the field.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from esp.errors import InputError
from esp.sim.world import Light, Scene

SCHEMA = 1
# Where a creature with photoreceptors finds a light when its task's scene has none.
DEFAULT_LIGHT = (1.2, 0.8, 0.15)


def scene_from_dict(data, source: str = "<scene>") -> Scene:
    """A Scene from a scene document; InputError for anything malformed."""
    if not isinstance(data, dict):
        raise InputError(source, "", "expected a JSON object")
    unknown = set(data) - {"schema", "lights", "floor_friction"}
    if unknown:
        raise InputError(source, sorted(unknown)[0], "unknown field")
    if data.get("schema", SCHEMA) != SCHEMA:
        raise InputError(source, "schema", f"unknown version {data.get('schema')!r}")
    lights = []
    raw = data.get("lights", [])
    if not isinstance(raw, list):
        raise InputError(source, "lights", "expected an array")
    for i, item in enumerate(raw):
        where = f"lights[{i}]"
        if not isinstance(item, dict) or "position" not in item:
            raise InputError(source, where, "expected an object with a position")
        pos = item["position"]
        if not (isinstance(pos, list) and len(pos) == 3 and all(_finite(v) for v in pos)):
            raise InputError(source, f"{where}.position", "expected 3 finite numbers")
        strength = item.get("strength", 1.0)
        if not _finite(strength) or strength < 0:
            raise InputError(source, f"{where}.strength", "expected a number >= 0")
        lights.append(Light(position=tuple(float(v) for v in pos), strength=float(strength)))
    friction = data.get("floor_friction", 1.0)
    if not _finite(friction) or friction <= 0:
        raise InputError(source, "floor_friction", "expected a number > 0")
    return Scene(lights=tuple(lights), floor_friction=float(friction))


def load_scene(path: str | Path) -> Scene:
    """Read a scene file."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise InputError(str(path), "", "no such file") from None
    except (OSError, ValueError) as err:
        raise InputError(str(path), "", f"not readable JSON ({err})") from None
    return scene_from_dict(data, str(path))


def _finite(v) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
