"""Renders the node table of esp.brain.nodes (paper section 2.3) as markdown for
docs/brain.md, so the documented formulas are always the implemented ones."""

from __future__ import annotations

from esp.brain.nodes import NODE_TYPES

HEADER = """# Brain nodes

Generated from `esp/brain/nodes.py` by `python -m esp.brain.docs > docs/brain.md`; a test
checks it is up to date. Every output is in [0, 1]. `x`, `y`, `z` are the first, second
and third inputs (a missing input reads 0), `t` is brain time (physics step count times
timestep; for the nodes of a skill learned with `restart_on_takeover`, counted from its
latest takeover: docs/method.md) and `dt` the timestep. The brain steps once per physics step with a
synchronous update: every new output is computed from the previous step's outputs;
sensor nodes output the current reading; drive overrides then hold chosen nodes. The
*immediate* nodes (sigma, gate: the parts encapsulation adds) come last, in dependency
order, computed from this step's outputs, so putting a skill behind its sigma node adds
no delay; pandemonium settles each group as soon as its members are computed: the skill
whose sigma node is highest keeps it and the others' sigma outputs become 0 (ties: the
skill listed first; all 0: no winner).
"""


def _params(t) -> str:
    if not t.params:
        return "-"
    parts = []
    for name, p in t.params.items():
        kind = " integer" if p.integer else ""
        parts.append(f"`{name}`{kind} [{p.low:g}, {p.high:g}], default {p.default:g}")
    return "; ".join(parts)


def render() -> str:
    rows = ["| type | code | inputs | parameters | output | kind |",
            "| --- | --- | --- | --- | --- | --- |"]
    for t in NODE_TYPES.values():
        arity = "any" if t.arity is None else str(t.arity)
        kind = "sensor" if t.sensor else ("special" if t.special else "internal")
        rows.append(f"| `{t.name}` | {t.code} | {arity} | {_params(t)} | {t.formula} | {kind} |")
    return HEADER + "\n" + "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(render(), end="")
