"""A syllabus as the graph of paper figure 5: skills as nodes numbered in learning order,
directed edges from a skill to the skills it uses, pandemonium links as dashed red lines.

Text for the terminal and a hand-written SVG (no plotting dependency). Skills are placed
in rows by dependency depth (skills using nothing at the bottom, as in figure 5), in
learning order within a row.
"""

from __future__ import annotations

from html import escape

from esp.method.syllabus import Syllabus

BOX_W, BOX_H, GAP_X, GAP_Y, MARGIN = 190, 44, 40, 70, 30


def levels(s: Syllabus) -> dict[str, int]:
    """Dependency depth of each skill: 0 if it uses nothing, else 1 + deepest use."""
    out: dict[str, int] = {}
    for k in s.skills:  # learning order: every use is already placed
        out[k.name] = 1 + max((out[u] for u in k.uses), default=-1)
    return out


def syllabus_text(s: Syllabus) -> str:
    lines = [f"syllabus {s.name}" + (f": {s.description}" if s.description else ""),
             "learning order:"]
    for i, k in enumerate(s.skills, 1):
        allow = [a for a in ("body", "muscles", "photoreceptors") if getattr(k.allow, a)]
        lines.append(f"  {i}. {k.name}  (task {k.task}; may add: "
                     f"{', '.join(['brain nodes', *allow])}; attempts {k.attempts})")
    lines.append("dependencies:")
    deps = [f"  {k.name} uses {', '.join(k.uses)}" for k in s.skills if k.uses]
    lines.extend(deps or ["  none"])
    lines.append("pandemonium:")
    lines.extend([f"  {' <-> '.join(g)}" for g in s.pandemonium] or ["  none"])
    return "\n".join(lines)


def _layout(s: Syllabus) -> tuple[dict[str, tuple[float, float]], float, float]:
    lv = levels(s)
    top = max(lv.values())
    rows: dict[int, list[str]] = {}
    for k in s.skills:
        rows.setdefault(lv[k.name], []).append(k.name)
    widest = max(len(r) for r in rows.values())
    width = 2 * MARGIN + widest * BOX_W + (widest - 1) * GAP_X
    height = 2 * MARGIN + (top + 1) * BOX_H + top * GAP_Y + 30
    pos = {}
    for level, names in rows.items():
        row_w = len(names) * BOX_W + (len(names) - 1) * GAP_X
        x0 = (width - row_w) / 2
        y = 30 + MARGIN + (top - level) * (BOX_H + GAP_Y)
        for j, name in enumerate(names):
            pos[name] = (x0 + j * (BOX_W + GAP_X), y)
    return pos, width, height


def syllabus_svg(s: Syllabus) -> str:
    pos, width, height = _layout(s)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" '
           f'height="{height:.0f}" viewBox="0 0 {width:.0f} {height:.0f}" '
           'font-family="sans-serif" font-size="13">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" '
           'markerWidth="8" markerHeight="8" orient="auto-start-reverse">'
           '<path d="M0,0 L10,5 L0,10 z" fill="#333"/></marker></defs>',
           f'<text x="{MARGIN}" y="{MARGIN}" font-size="15" font-weight="bold">'
           f'{escape(s.name)}</text>']
    for k in s.skills:
        x, y = pos[k.name]
        for u in k.uses:
            ux, uy = pos[u]
            out.append(f'<line class="use" x1="{x + BOX_W / 2:.1f}" y1="{y + BOX_H:.1f}" '
                       f'x2="{ux + BOX_W / 2:.1f}" y2="{uy:.1f}" stroke="#333" '
                       'stroke-width="1.5" marker-end="url(#arrow)"/>')
    for group in s.pandemonium:
        for a, b in zip(group, group[1:], strict=False):
            (ax, ay), (bx, by) = pos[a], pos[b]
            out.append(f'<line class="pandemonium" x1="{ax + BOX_W / 2:.1f}" '
                       f'y1="{ay + BOX_H / 2:.1f}" x2="{bx + BOX_W / 2:.1f}" '
                       f'y2="{by + BOX_H / 2:.1f}" stroke="#d22" stroke-width="2" '
                       'stroke-dasharray="6,4"/>')
    for i, k in enumerate(s.skills, 1):
        x, y = pos[k.name]
        out.append(f'<g class="skill"><rect x="{x:.1f}" y="{y:.1f}" width="{BOX_W}" '
                   f'height="{BOX_H}" rx="8" fill="#f4f4f8" stroke="#333"/>'
                   f'<text x="{x + BOX_W / 2:.1f}" y="{y + BOX_H / 2 + 5:.1f}" '
                   f'text-anchor="middle">{i}. {escape(k.name)}</text></g>')
    out.append("</svg>")
    return "\n".join(out) + "\n"
