// The brain graph as SVG: columns by depth from the sensors, skills boxed and named,
// locked nodes dashed, node fill showing the current output.
const NS = "http://www.w3.org/2000/svg";
const SENSORS = new Set(["photoreceptor", "muscle_length"]);

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

export class BrainView {
  constructor(svg) { this.svg = svg; this.nodes = []; }

  setBrain(brain, meta) {
    const svg = this.svg;
    svg.innerHTML = "";
    this.nodes = [];
    if (!brain || !brain.length) {
      el("text", { x: 20, y: 30 }, svg).textContent = "no brain in this trace";
      return;
    }
    const byId = new Map(brain.map((n, i) => [n.id, { ...n, row: i }]));
    const depth = new Map();
    const depthOf = (id, seen = new Set()) => {
      if (depth.has(id)) return depth.get(id);
      const n = byId.get(id);
      if (!n || SENSORS.has(n.type) || !n.inputs.length || seen.has(id)) return 0;
      seen.add(id);
      const d = 1 + Math.max(...n.inputs.map((i) => depthOf(i, seen)));
      depth.set(id, d);
      return d;
    };
    let maxD = 1;
    for (const n of byId.values()) maxD = Math.max(maxD, depthOf(n.id));
    const col = (n) => (n.type === "muscle" ? maxD + 2 : SENSORS.has(n.type) ? 0 : depthOf(n.id) + 1);
    const skills = (meta && meta.skills) || [];
    const skillOf = new Map();
    skills.forEach((s, k) => [...s.nodes, s.sigma].forEach((id) => skillOf.set(id, k)));
    const columns = [];
    for (const n of byId.values()) (columns[col(n)] ||= []).push(n);
    // Keep each skill's nodes together within a column.
    columns.forEach((c) => c && c.sort((a, b) => (skillOf.get(a.id) ?? -1) - (skillOf.get(b.id) ?? -1)));
    const W = 130, H = 34, pos = new Map();
    columns.forEach((c, x) => c && c.forEach((n, y) => pos.set(n.id, [60 + x * W, 40 + y * H])));
    const height = 60 + H * Math.max(...columns.map((c) => (c ? c.length : 0)));
    svg.setAttribute("viewBox", `0 0 ${140 + W * (maxD + 2)} ${height}`);
    const locked = new Set((meta && meta.locked) || []);
    skills.forEach((s) => {
      const pts = [...s.nodes, s.sigma].map((id) => pos.get(id)).filter(Boolean);
      if (!pts.length) return;
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      const g = el("g", { class: "skill" }, svg);
      el("rect", { x: Math.min(...xs) - 40, y: Math.min(...ys) - 26, rx: 8,
        width: Math.max(...xs) - Math.min(...xs) + 80, height: Math.max(...ys) - Math.min(...ys) + 44 }, g);
      el("text", { x: Math.min(...xs) - 34, y: Math.min(...ys) - 14, "font-weight": "bold" }, g)
        .textContent = `skill: ${s.name}`;
    });
    for (const n of byId.values())
      n.inputs.forEach((i) => {
        const a = pos.get(i), b = pos.get(n.id);
        if (a && b) el("path", { class: "edge", d: `M${a[0]},${a[1]} C${a[0] + 50},${a[1]} ${b[0] - 50},${b[1]} ${b[0]},${b[1]}` }, svg);
      });
    for (const n of byId.values()) {
      const [x, y] = pos.get(n.id);
      const g = el("g", { class: "node" + (locked.has(n.id) ? " locked" : ""), "data-id": n.id }, svg);
      const c = el("circle", { cx: x, cy: y, r: 9, fill: "#fff" }, g);
      el("title", {}, g).textContent = `${n.type} ${n.id}${locked.has(n.id) ? " (locked)" : ""}`;
      el("text", { x: x + 12, y: y + 4 }, g).textContent = `${n.type} ${n.id}`;
      this.nodes.push({ row: n.row, circle: c });
    }
  }

  setActivity(outputs) {
    if (!outputs) return;
    for (const n of this.nodes) {
      const v = Math.max(0, Math.min(1, outputs[n.row] || 0));
      n.circle.setAttribute("fill", `rgb(${255 - 10 * v | 0},${255 - 90 * v | 0},${255 - 230 * v | 0})`);
    }
  }
}
