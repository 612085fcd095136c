"""The brain node table (paper section 2.3): every node type, its parameters and formula.

This module is the single source of truth for node types. It imports nothing else from
esp, so the genome (validation, mutation) and the brain (compilation, the native kernel)
can both read it. The formulas here are the plain-Python reference; the native kernel in
esp/sim/native/loop.c implements the same formulas in the same operation order and is
tested against these.

Every output is in [0, 1]. `x`, `y`, `z` are the first, second and third inputs (a missing
input reads as 0); `t` is brain time in seconds (physics step count times timestep),
`dt` the timestep. docs/brain.md is generated from this table.

Synchronous update: a node reads the previous step's outputs of its inputs, so a signal
moves one node per step, except through *immediate* nodes (sigma and gate, the parts
encapsulation adds): they are computed after all others, in dependency order, from this
step's outputs. Putting a skill behind its sigma node and gates therefore delays none of
its signals, and with sigma at 1 the skill drives its muscles exactly as before.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Param:
    """A node parameter's range and default; `integer` parameters are rounded."""

    low: float
    high: float
    default: float
    integer: bool = False


@dataclass
class NodeState:
    """Per-node memory for stateful types: the previous input (derivative) or a history of
    inputs (delay)."""

    previous: float = 0.0
    history: list[float] = field(default_factory=list)


Formula = Callable[[tuple[float, ...], dict[str, float], NodeState, float, float], float]


@dataclass(frozen=True)
class NodeType:
    name: str
    code: int  # the integer the native kernel switches on
    arity: int | None  # None: any number of inputs
    params: dict[str, Param]
    formula: str  # human-readable, for the docs table
    evaluate: Formula
    special: bool = False  # created by the system, never by add-node mutation
    sensor: bool = False
    # Computed within the step from this step's outputs, after every other node (in
    # dependency order), so encapsulation adds no latency (esp.method.encapsulate).
    immediate: bool = False


def clip(v: float) -> float:
    """Clamp to [0, 1]; NaN becomes 0 so a bad signal can never escape the brain."""
    if v > 1.0:
        return 1.0
    if v >= 0.0:
        return v
    return 0.0


def _arg(x: tuple[float, ...], i: int) -> float:
    return x[i] if i < len(x) else 0.0


def _sinusoidal(x, p, s, t, dt):
    angle = 2.0 * math.pi * (p["frequency"] * t + p["phase"])
    return clip(0.5 + 0.5 * p["amplitude"] * math.sin(angle))


def _divide(x, p, s, t, dt):
    a, b = _arg(x, 0), _arg(x, 1)
    return clip(a / max(b, 1e-6))


def _derivative(x, p, s, t, dt):
    a = _arg(x, 0)
    out = clip(0.5 + 0.5 * p["gain"] * (a - s.previous) / dt)
    s.previous = a
    return out


def _threshold(x, p, s, t, dt):
    return 1.0 if _arg(x, 0) > p["level"] else 0.0


def _switch(x, p, s, t, dt):
    return clip(_arg(x, 1)) if _arg(x, 0) > 0.5 else clip(_arg(x, 2))


def _delay(x, p, s, t, dt):
    # history holds the last `steps` inputs, oldest first; before it fills, output 0.
    steps = int(p["steps"])
    s.history.append(_arg(x, 0))
    if len(s.history) > steps:
        return clip(s.history.pop(0))
    return 0.0


def _sum_all(x, p, s, t, dt):
    total = 0.0
    for v in x:
        total += v
    return clip(total)


def _sensor(x, p, s, t, dt):
    raise TypeError("sensor nodes are set from the body, not evaluated")


_TYPES = [
    NodeType("constant", 0, 0, {"value": Param(0.0, 1.0, 0.5)}, "value",
             lambda x, p, s, t, dt: clip(p["value"])),
    NodeType("sinusoidal", 1, 0,
             {"frequency": Param(0.1, 4.0, 1.0), "phase": Param(0.0, 1.0, 0.0),
              "amplitude": Param(0.0, 1.0, 1.0)},
             "0.5 + 0.5 amplitude sin(2 pi (frequency t + phase))", _sinusoidal),
    NodeType("complement", 2, 1, {}, "1 - x", lambda x, p, s, t, dt: clip(1.0 - _arg(x, 0))),
    NodeType("scale", 3, 1, {"gain": Param(0.0, 4.0, 1.0)}, "clip(gain x)",
             lambda x, p, s, t, dt: clip(p["gain"] * _arg(x, 0))),
    NodeType("multiply", 4, 2, {}, "x y", lambda x, p, s, t, dt: clip(_arg(x, 0) * _arg(x, 1))),
    NodeType("divide", 5, 2, {}, "clip(x / max(y, 1e-6))", _divide),
    NodeType("sum", 6, 2, {}, "clip(x + y)", lambda x, p, s, t, dt: clip(_arg(x, 0) + _arg(x, 1))),
    NodeType("difference", 7, 2, {}, "clip(x - y)",
             lambda x, p, s, t, dt: clip(_arg(x, 0) - _arg(x, 1))),
    NodeType("derivative", 8, 1, {"gain": Param(0.01, 1.0, 0.1)},
             "clip(0.5 + 0.5 gain (x - x_previous) / dt); x_previous starts at 0", _derivative),
    NodeType("threshold", 9, 1, {"level": Param(0.0, 1.0, 0.5)}, "1 if x > level else 0",
             _threshold),
    NodeType("switch", 10, 3, {}, "y if x > 0.5 else z", _switch),
    NodeType("delay", 11, 1, {"steps": Param(1, 200, 20, integer=True)},
             "x from `steps` brain steps ago (0 until then)", _delay),
    NodeType("absolute_difference", 12, 2, {}, "|x - y|",
             lambda x, p, s, t, dt: clip(abs(_arg(x, 0) - _arg(x, 1)))),
    NodeType("sigma", 13, None, {}, "clip(sum of all inputs); 0 with no inputs; immediate",
             _sum_all, special=True, immediate=True),
    NodeType("muscle", 14, 1, {}, "clip(x); drives the muscle's activation",
             lambda x, p, s, t, dt: clip(_arg(x, 0)), special=True),
    NodeType("muscle_length", 15, 0, {}, "clip(L / rest_length - 0.5)", _sensor,
             special=True, sensor=True),
    NodeType("photoreceptor", 16, 0, {},
             "clip(sum over lights of strength c / (1 + (d / falloff)^2)), 0 if occluded or c <= 0",
             _sensor, special=True, sensor=True),
]

_TYPES.append(NodeType(
    "gate", 17, 2, {}, "x y; immediate (a multiply node encapsulation puts into a wire)",
    lambda x, p, s, t, dt: clip(_arg(x, 0) * _arg(x, 1)), special=True, immediate=True))

NODE_TYPES: dict[str, NodeType] = {t.name: t for t in _TYPES}

# Types the add-node mutation may create.
INTERNAL_TYPES: tuple[str, ...] = tuple(t.name for t in _TYPES if not t.special)


def default_params(type_name: str) -> dict[str, float]:
    return {k: v.default for k, v in NODE_TYPES[type_name].params.items()}
