"""Genome files: JSON with a schema version, and complete, strict validation (section 2).

One JSON document holds a whole creature: morphology graph (section 2.2), muscles (2.5),
photoreceptors (2.4) and brain (2.3), plus the ESP method's skills (3.2). docs/genome.md
describes the format. Every problem with a document raises
InputError(source, field, reason) naming the field path, e.g. `brain[3].params.frequency`;
nothing else escapes for bad input. Round trips are exact: floats are written with
Python's shortest repr, which reads back bit-identical.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any

from esp.brain.nodes import NODE_TYPES
from esp.errors import InputError
from esp.genome.limits import DEFAULT_LIMITS, MorphologyLimits, grown_brain_nodes
from esp.genome.types import (
    JOINT_TYPES,
    SCHEMA_VERSION,
    SHAPES,
    BrainNode,
    Genome,
    Joint,
    Muscle,
    Photoreceptor,
    Ref,
    Segment,
    Skill,
)

_TOP_REQUIRED = {"schema", "root", "segments"}
_TOP_OPTIONAL = {"joints", "muscles", "photoreceptors", "brain", "skills", "pandemonium",
                 "locomotion_direction", "locomotion_axis", "gait_peak"}


def _vec(v) -> list[float]:
    return [float(x) for x in v]


def _skill_dict(k: Skill) -> dict:
    out = {"name": k.name, "sigma": k.sigma, "nodes": list(k.nodes)}
    if k.restart_on_takeover:  # left out when off, so older files read and write alike
        out["restart_on_takeover"] = True
    return out


def genome_to_dict(g: Genome) -> dict:
    """A JSON-ready dict holding every field of the genome (defaults written out, except
    gait_peak, absent until measured)."""
    out = {
        "schema": SCHEMA_VERSION,
        "root": g.root,
        "segments": [
            {"id": s.id, "shape": s.shape, "size": _vec(s.size), "density": float(s.density),
             "friction": float(s.friction), "recursive_limit": s.recursive_limit,
             "locked": s.locked}
            for s in g.segments
        ],
        "joints": [
            {"id": j.id, "parent": j.parent, "child": j.child, "type": j.type,
             "anchor": _vec(j.anchor), "orientation": _vec(j.orientation),
             "scale": float(j.scale), "reflect": j.reflect, "terminal_only": j.terminal_only,
             "locked": j.locked}
            for j in g.joints
        ],
        "muscles": [
            {"id": m.id, "joint": m.joint, "parent_point": _vec(m.parent_point),
             "child_point": _vec(m.child_point), "strength": float(m.strength),
             "locked": m.locked}
            for m in g.muscles
        ],
        "photoreceptors": [
            {"id": p.id, "segment": p.segment, "direction": _vec(p.direction),
             "locked": p.locked}
            for p in g.photoreceptors
        ],
        "brain": [
            {"id": n.id, "type": n.type, "params": {k: float(v) for k, v in n.params.items()},
             "inputs": list(n.inputs),
             "ref": None if n.ref is None else
             {"kind": n.ref.kind, "gene": n.ref.gene, "instance": n.ref.instance},
             "locked": n.locked}
            for n in g.brain
        ],
        "skills": [_skill_dict(k) for k in g.skills],
        "pandemonium": [list(group) for group in g.pandemonium],
        "locomotion_direction": None if g.locomotion_direction is None
        else _vec(g.locomotion_direction),
    }
    if g.locomotion_axis:  # a roller's axle (y); x, the usual case, is left out
        out["locomotion_axis"] = int(g.locomotion_axis)
    if g.gait_peak is not None:  # measured once, before STRIKE; absent before that
        out["gait_peak"] = float(g.gait_peak)
    return out


class _Reader:
    """Typed field access that raises InputError with the field path."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, path: str, reason: str):
        raise InputError(self.source, path, reason)

    def obj(self, value, path: str, required: set[str], optional: set[str]) -> dict:
        if not isinstance(value, dict):
            self.fail(path, f"expected an object, got {_kind(value)}")
        for key in sorted(required):
            if key not in value:
                self.fail(_join(path, key), "missing required field")
        for key in value:
            if key not in required and key not in optional:
                self.fail(_join(path, str(key)), "unknown field")
        return value

    def array(self, value, path: str) -> list:
        if not isinstance(value, (list, tuple)):
            self.fail(path, f"expected an array, got {_kind(value)}")
        return list(value)

    def integer(self, value, path: str, low: int | None = None, high: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(path, f"expected an integer, got {_kind(value)}")
        if (low is not None and value < low) or (high is not None and value > high):
            self.fail(path, f"{value} is outside the allowed range [{low}, {high}]")
        return value

    def number(self, value, path: str, rng: tuple[float, float] | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(path, f"expected a number, got {_kind(value)}")
        x = float(value)
        if not math.isfinite(x):
            self.fail(path, f"{value} is not a finite number")
        if rng is not None and not rng[0] <= x <= rng[1]:
            self.fail(path, f"{x} is outside the allowed range [{rng[0]}, {rng[1]}]")
        return x

    def boolean(self, value, path: str) -> bool:
        if not isinstance(value, bool):
            self.fail(path, f"expected true or false, got {_kind(value)}")
        return value

    def string(self, value, path: str) -> str:
        if not isinstance(value, str) or not value:
            self.fail(path, f"expected a non-empty string, got {_kind(value)}")
        return value

    def choice(self, value, path: str, options) -> str:
        s = self.string(value, path)
        if s not in options:
            self.fail(path, f"unknown value {s!r}; expected one of {', '.join(options)}")
        return s

    def vec(self, value, path: str, n: int, rng: tuple[float, float] | None,
            nonzero: bool = False) -> tuple[float, ...]:
        items = self.array(value, path)
        if len(items) != n:
            self.fail(path, f"expected {n} numbers, got {len(items)}")
        out = tuple(self.number(x, f"{path}[{i}]", rng) for i, x in enumerate(items))
        if nonzero and all(x == 0.0 for x in out):
            self.fail(path, "a direction must not be the zero vector")
        return out


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _kind(value) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    return {dict: "an object", list: "an array", str: "a string", int: "an integer",
            float: "a number"}.get(type(value), type(value).__name__)


def genome_from_dict(data: Any, source: str = "<genome>",
                     limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    """Validate a decoded JSON document and build the Genome; InputError on any problem."""
    r = _Reader(source)
    top = r.obj(data, "", _TOP_REQUIRED, _TOP_OPTIONAL)
    schema = top["schema"]
    if isinstance(schema, bool) or not isinstance(schema, int):
        r.fail("schema", f"expected an integer schema version, got {_kind(schema)}")
    if schema > SCHEMA_VERSION:
        r.fail("schema", f"version {schema} is newer than this esp understands "
                         f"({SCHEMA_VERSION}); upgrade esp")
    if schema != SCHEMA_VERSION:
        r.fail("schema", f"unknown schema version {schema}; expected {SCHEMA_VERSION}")

    seen_ids: dict[int, str] = {}

    def new_id(value, path: str) -> int:
        i = r.integer(value, path, 0)
        if i in seen_ids:
            r.fail(path, f"duplicate id {i} (already used by {seen_ids[i]})")
        seen_ids[i] = path.rsplit(".", 1)[0]
        return i

    h, d = limits.half_size, limits.direction
    segments = []
    for i, raw in enumerate(r.array(top["segments"], "segments")):
        p = f"segments[{i}]"
        o = r.obj(raw, p, {"id", "shape", "size", "density", "friction"},
                  {"recursive_limit", "locked"})
        segments.append(Segment(
            id=new_id(o["id"], f"{p}.id"),
            shape=r.choice(o["shape"], f"{p}.shape", SHAPES),
            size=r.vec(o["size"], f"{p}.size", 3, h),
            density=r.number(o["density"], f"{p}.density", limits.density),
            friction=r.number(o["friction"], f"{p}.friction", limits.friction),
            recursive_limit=r.integer(o.get("recursive_limit", 1), f"{p}.recursive_limit",
                                      *limits.recursive_limit),
            locked=r.boolean(o.get("locked", False), f"{p}.locked")))
    if not segments:
        r.fail("segments", "a genome needs at least one segment")
    seg_ids = {s.id for s in segments}
    root = r.integer(top["root"], "root", 0)
    if root not in seg_ids:
        r.fail("root", f"no segment has id {root}")

    joints = []
    for i, raw in enumerate(r.array(top.get("joints", []), "joints")):
        p = f"joints[{i}]"
        o = r.obj(raw, p, {"id", "parent", "child", "type", "anchor", "orientation"},
                  {"scale", "reflect", "terminal_only", "locked"})
        jid = new_id(o["id"], f"{p}.id")
        ends = {}
        for end in ("parent", "child"):
            ends[end] = r.integer(o[end], f"{p}.{end}", 0)
            if ends[end] not in seg_ids:
                r.fail(f"{p}.{end}", f"no segment has id {ends[end]}")
        joints.append(Joint(
            id=jid, parent=ends["parent"], child=ends["child"],
            type=r.choice(o["type"], f"{p}.type", JOINT_TYPES),
            anchor=r.vec(o["anchor"], f"{p}.anchor", 3, d, nonzero=True),
            orientation=r.vec(o["orientation"], f"{p}.orientation", 3, limits.orientation),
            scale=r.number(o.get("scale", 1.0), f"{p}.scale", limits.joint_scale),
            reflect=r.boolean(o.get("reflect", False), f"{p}.reflect"),
            terminal_only=r.boolean(o.get("terminal_only", False), f"{p}.terminal_only"),
            locked=r.boolean(o.get("locked", False), f"{p}.locked")))
    joint_ids = {j.id for j in joints}

    muscles = []
    for i, raw in enumerate(r.array(top.get("muscles", []), "muscles")):
        p = f"muscles[{i}]"
        o = r.obj(raw, p, {"id", "joint", "parent_point", "child_point", "strength"},
                  {"locked"})
        mid = new_id(o["id"], f"{p}.id")
        joint = r.integer(o["joint"], f"{p}.joint", 0)
        if joint not in joint_ids:
            r.fail(f"{p}.joint", f"no joint has id {joint}")
        muscles.append(Muscle(
            id=mid, joint=joint,
            parent_point=r.vec(o["parent_point"], f"{p}.parent_point", 3, d, nonzero=True),
            child_point=r.vec(o["child_point"], f"{p}.child_point", 3, d, nonzero=True),
            strength=r.number(o["strength"], f"{p}.strength", limits.muscle_strength),
            locked=r.boolean(o.get("locked", False), f"{p}.locked")))

    receptors = []
    for i, raw in enumerate(r.array(top.get("photoreceptors", []), "photoreceptors")):
        p = f"photoreceptors[{i}]"
        o = r.obj(raw, p, {"id", "segment", "direction"}, {"locked"})
        rid = new_id(o["id"], f"{p}.id")
        seg = r.integer(o["segment"], f"{p}.segment", 0)
        if seg not in seg_ids:
            r.fail(f"{p}.segment", f"no segment has id {seg}")
        receptors.append(Photoreceptor(
            id=rid, segment=seg,
            direction=r.vec(o["direction"], f"{p}.direction", 3, d, nonzero=True),
            locked=r.boolean(o.get("locked", False), f"{p}.locked")))

    brain = _read_brain(r, top.get("brain", []), new_id, limits,
                        {m.id for m in muscles}, {q.id for q in receptors})
    skills, pandemonium = _read_skills(r, top, {n.id: n for n in brain})

    direction = top.get("locomotion_direction")
    if direction is not None:
        direction = r.vec(direction, "locomotion_direction", 2, None, nonzero=True)
    axis = r.integer(top.get("locomotion_axis", 0), "locomotion_axis", 0, 1)
    gait_peak = top.get("gait_peak")
    if gait_peak is not None:
        gait_peak = r.number(gait_peak, "gait_peak", (0.0, 1000.0))
    return Genome(root=root, segments=tuple(segments), joints=tuple(joints),
                  muscles=tuple(muscles), photoreceptors=tuple(receptors), brain=tuple(brain),
                  skills=skills, pandemonium=pandemonium, locomotion_direction=direction,
                  locomotion_axis=axis, gait_peak=gait_peak)


_REF_KIND = {"muscle": "muscle", "muscle_length": "muscle", "photoreceptor": "photoreceptor"}


def _read_brain(r: _Reader, raw_brain, new_id, limits: MorphologyLimits,
                muscle_ids: set[int], receptor_ids: set[int]) -> list[BrainNode]:
    items = r.array(raw_brain, "brain")
    nodes, inputs_at = [], []
    refs_seen: dict[tuple, str] = {}
    for i, raw in enumerate(items):
        p = f"brain[{i}]"
        o = r.obj(raw, p, {"id", "type"}, {"params", "inputs", "ref", "locked"})
        nid = new_id(o["id"], f"{p}.id")
        type_name = r.choice(o["type"], f"{p}.type", tuple(NODE_TYPES))
        spec = NODE_TYPES[type_name]
        params = r.obj(o.get("params", {}), f"{p}.params", set(spec.params), set())
        values = {}
        for name, prm in spec.params.items():
            q = f"{p}.params.{name}"
            v = r.number(params[name], q, (prm.low, prm.high))
            if prm.integer and v != round(v):
                r.fail(q, f"{v} must be a whole number")
            values[name] = v
        inputs = r.array(o.get("inputs", []), f"{p}.inputs")
        limit = spec.arity if spec.arity is not None else limits.max_inputs
        if len(inputs) > limit:
            r.fail(f"{p}.inputs", f"a {type_name} node takes at most {limit} inputs, "
                                  f"got {len(inputs)}")
        ins = tuple(r.integer(x, f"{p}.inputs[{k}]", 0) for k, x in enumerate(inputs))
        inputs_at.append(p)
        ref = _read_ref(r, o.get("ref"), f"{p}.ref", type_name, muscle_ids, receptor_ids)
        if ref is not None and type_name in _REF_KIND:
            key = (type_name, ref.gene, ref.instance)
            if key in refs_seen:
                r.fail(f"{p}.ref", f"a second {type_name} node for the same phenotype element "
                                   f"(first at {refs_seen[key]})")
            refs_seen[key] = p
        nodes.append(BrainNode(id=nid, type=type_name, params=values, inputs=ins, ref=ref,
                               locked=r.boolean(o.get("locked", False), f"{p}.locked")))
    grown = grown_brain_nodes(nodes)
    if grown > limits.max_brain_nodes:
        r.fail("brain", f"{grown} nodes (not counting encapsulation's sigma and gate nodes) "
                        f"exceed the limit of {limits.max_brain_nodes}")
    ids = {n.id for n in nodes}
    for n, p in zip(nodes, inputs_at, strict=True):
        for k, x in enumerate(n.inputs):
            if x not in ids:
                r.fail(f"{p}.inputs[{k}]", f"no brain node has id {x}")
    return nodes


def _read_ref(r: _Reader, raw, p: str, type_name: str, muscle_ids, receptor_ids) -> Ref | None:
    kind_needed = _REF_KIND.get(type_name)
    if raw is None:
        if kind_needed is not None:
            r.fail(p, f"a {type_name} node needs a ref to its phenotype element")
        return None
    if kind_needed is None and type_name != "sigma":
        r.fail(p, f"a {type_name} node must not carry a ref")
    o = r.obj(raw, p, {"kind", "gene", "instance"}, set())
    kind = r.choice(o["kind"], f"{p}.kind", ("muscle", "photoreceptor"))
    if kind_needed is not None and kind != kind_needed:
        r.fail(f"{p}.kind", f"a {type_name} node refers to a {kind_needed}, not a {kind}")
    gene = r.integer(o["gene"], f"{p}.gene", 0)
    if gene not in (muscle_ids if kind == "muscle" else receptor_ids):
        r.fail(f"{p}.gene", f"no {kind} gene has id {gene}")
    return Ref(kind=kind, gene=gene, instance=r.integer(o["instance"], f"{p}.instance", 0))


def _read_skills(r: _Reader, top: dict, nodes: dict[int, BrainNode]):
    skills, names = [], set()
    for i, raw in enumerate(r.array(top.get("skills", []), "skills")):
        p = f"skills[{i}]"
        o = r.obj(raw, p, {"name", "sigma", "nodes"}, {"restart_on_takeover"})
        name = r.string(o["name"], f"{p}.name")
        if name in names:
            r.fail(f"{p}.name", f"duplicate skill name {name!r}")
        names.add(name)
        sigma = r.integer(o["sigma"], f"{p}.sigma", 0)
        if sigma not in nodes or nodes[sigma].type != "sigma":
            r.fail(f"{p}.sigma", f"no sigma node has id {sigma}")
        owned = []
        for k, x in enumerate(r.array(o["nodes"], f"{p}.nodes")):
            nid = r.integer(x, f"{p}.nodes[{k}]", 0)
            if nid not in nodes:
                r.fail(f"{p}.nodes[{k}]", f"no brain node has id {nid}")
            owned.append(nid)
        restart = o.get("restart_on_takeover", False)
        if not isinstance(restart, bool):
            r.fail(f"{p}.restart_on_takeover", f"expected true or false, got {restart!r}")
        skills.append(Skill(name=name, sigma=sigma, nodes=tuple(owned),
                            restart_on_takeover=restart))
    groups = []
    for i, raw in enumerate(r.array(top.get("pandemonium", []), "pandemonium")):
        group = []
        for k, x in enumerate(r.array(raw, f"pandemonium[{i}]")):
            name = r.string(x, f"pandemonium[{i}][{k}]")
            if name not in names:
                r.fail(f"pandemonium[{i}][{k}]", f"no skill is named {name!r}")
            group.append(name)
        groups.append(tuple(group))
    return tuple(skills), tuple(groups)


def validate(g: Genome, source: str = "<genome>",
             limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    """Check an in-memory genome by the same rules as a file; returns it or raises."""
    return genome_from_dict(genome_to_dict(g), source, limits)


def dumps(g: Genome) -> str:
    return json.dumps(genome_to_dict(g), indent=1, allow_nan=False) + "\n"


def loads(text: str, source: str = "<genome>",
          limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    try:
        # NaN / Infinity literals are not JSON; refuse them at parse time.
        data = json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as e:
        raise InputError(source, "", f"invalid JSON at line {e.lineno} column {e.colno}: "
                                     f"{e.msg}") from None
    except ValueError as e:
        raise InputError(source, "", str(e)) from None
    return genome_from_dict(data, source, limits)


def _reject_constant(name: str):
    raise ValueError(f"{name} is not a valid JSON number")


def load_genome(path: str | os.PathLike, limits: MorphologyLimits = DEFAULT_LIMITS) -> Genome:
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(source, "", f"cannot read genome file: {e}") from None
    return loads(text, source, limits)


def save_genome(g: Genome, path: str | os.PathLike) -> None:
    """Write atomically: a temp file in the same folder, then os.replace, so a failed save
    never leaves a half-written or missing genome behind."""
    target = Path(path)
    text = dumps(g)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
