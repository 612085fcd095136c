// The runs dashboard: per run its stages (syllabus graph), fitness curves and champions.
const NS = "http://www.w3.org/2000/svg";

function chart(gens) {
  const w = 360, h = 140, p = 28;
  const svg = document.createElementNS(NS, "svg");
  svg.setAttribute("class", "chart");
  svg.setAttribute("width", w); svg.setAttribute("height", h);
  if (!gens.length) { svg.innerHTML = `<text x="10" y="20">no generation yet</text>`; return svg; }
  const ys = gens.flatMap((g) => [g.best, g.mean]);
  const lo = Math.min(0, ...ys), hi = Math.max(...ys, lo + 1e-9);
  const X = (i) => p + (w - 2 * p) * (gens.length > 1 ? i / (gens.length - 1) : 0.5);
  const Y = (v) => h - p + (-(h - 2 * p) * (v - lo)) / (hi - lo);
  const line = (key, color) => `<polyline fill="none" stroke="${color}" stroke-width="2" points="${gens.map((g, i) => `${X(i)},${Y(g[key])}`).join(" ")}"/>`;
  svg.innerHTML = `<line x1="${p}" y1="${h - p}" x2="${w - p}" y2="${h - p}" stroke="#999"/>
    <line x1="${p}" y1="${p}" x2="${p}" y2="${h - p}" stroke="#999"/>
    ${line("mean", "#7a8699")}${line("best", "#d19a00")}
    <text x="${p}" y="14">best</text><text x="${p + 40}" y="14" fill="#7a8699">mean</text>
    <text x="2" y="${Y(hi) + 4}">${hi.toPrecision(3)}</text><text x="2" y="${h - p}">${lo.toPrecision(3)}</text>
    <text x="${w - p - 90}" y="${h - 8}">generation ${gens[gens.length - 1].generation}</text>`;
  return svg;
}

function syllabus(stages) {
  // Edges: a stage's settings may list the stages it builds on ("requires"); else a chain.
  const w = 130, svg = document.createElementNS(NS, "svg");
  svg.setAttribute("class", "chart");
  svg.setAttribute("width", Math.max(200, stages.length * w + 20)); svg.setAttribute("height", 70);
  const x = new Map(stages.map((s, i) => [s.name, 10 + i * w]));
  let html = "";
  stages.forEach((s, i) => {
    const req = (s.settings && (s.settings.requires || s.settings.prerequisites)) || (i ? [stages[i - 1].name] : []);
    for (const r of req) if (x.has(r)) html += `<path d="M${x.get(r) + 100},35 C${x.get(r) + 115},${i % 2 ? 10 : 60} ${x.get(s.name) - 15},${i % 2 ? 10 : 60} ${x.get(s.name)},35" stroke="#7a8699" fill="none" marker-end="url(#arrow)"/>`;
    html += `<rect x="${x.get(s.name)}" y="20" width="100" height="30" rx="6" fill="${s.finished ? "#e7f3e8" : "#fff6dc"}" stroke="#7a8699"/>
      <text x="${x.get(s.name) + 8}" y="39">${s.name}</text>`;
  });
  svg.innerHTML = `<defs><marker id="arrow" markerWidth="8" markerHeight="8" refX="7" refY="4" orient="auto"><path d="M0,0 L8,4 L0,8 z" fill="#7a8699"/></marker></defs>${html}`;
  return svg;
}

export function renderRuns(container, sources, openStage) {
  container.innerHTML = "";
  const runs = sources.filter((s) => s.kind === "run");
  if (!runs.length) container.innerHTML = `<p class="hint">No run folders were given to esp serve.</p>`;
  for (const src of runs) {
    const div = document.createElement("div");
    div.className = "run";
    div.dataset.run = src.label;
    if (src.error) { div.innerHTML = `<h2>${src.label}</h2><p class="error">${src.error}</p>`; container.append(div); continue; }
    const run = src.run;
    div.innerHTML = `<h2>${src.label}</h2><p>${run.kind} run, task <b>${run.settings.task ?? "?"}</b>,
      ${run.stages.length} stage(s)</p>`;
    div.append(syllabus(run.stages));
    const table = document.createElement("table");
    table.innerHTML = `<tr><th>stage</th><th>state</th><th>generations</th><th>best</th><th>champion</th></tr>`;
    for (const st of run.stages) {
      const tr = document.createElement("tr");
      tr.className = "stage-row";
      const last = st.generations[st.generations.length - 1];
      tr.innerHTML = `<td>${st.name}</td><td>${st.finished ? "finished" : "running"}</td>
        <td>${st.generations.length}/${st.settings.generations ?? "?"}</td>
        <td>${last ? last.best.toPrecision(4) : "-"}</td><td></td>`;
      if (st.champion) {
        const b = document.createElement("button");
        b.textContent = `replay (fitness ${st.champion.fitness.toPrecision(4)}, gen ${st.champion.generation})`;
        b.onclick = () => openStage(src, st);
        tr.lastElementChild.append(b);
      }
      table.append(tr);
    }
    div.append(table);
    for (const st of run.stages) {
      const h = document.createElement("h3");
      h.textContent = `${st.name}: fitness per generation`;
      div.append(h, chart(st.generations));
    }
    container.append(div);
  }
}
