// esp viewer front end: Replay, Live, Brain and Runs views over the esp serve API.
import { World3D } from "./world3d.js";
import { BrainView } from "./brain.js";
import { renderRuns } from "./runs.js";

const $ = (id) => document.getElementById(id);
const status = (text, error = false) => { $("status").textContent = text; $("status").className = error ? "error" : ""; };
const app = { view: "replay", sources: [], selection: null, trace: null, t: 0, playing: true, speed: 1, live: null };
window.espViewer = app;

const replay = new World3D($("replay-canvas"));
const liveWorld = new World3D($("live-canvas"));
const brain = new BrainView($("brain"));
app.replayWorld = replay; app.liveWorld = liveWorld;

function query(sel) {
  const p = new URLSearchParams({ source: sel.source });
  if (sel.item !== undefined) p.set("item", sel.item);
  if (sel.stage !== undefined) p.set("stage", sel.stage);
  if (sel.generation !== undefined) p.set("generation", sel.generation);
  return p.toString();
}

// A frame's winner per group: a skill name (trace schema), or a position in the group.
const winnerName = (g, w) => (typeof w === "string" ? w : w >= 0 ? g[w] : null);
function skillCaption(groups, winners) {
  return (groups || []).map((g, i) => winnerName(g, (winners || [])[i])).filter(Boolean).join(", ");
}

// -- views ---------------------------------------------------------------------------
function show(view) {
  app.view = view;
  document.querySelectorAll("nav button").forEach((b) => b.classList.toggle("active", b.dataset.view === view));
  document.querySelectorAll(".view").forEach((v) => v.classList.toggle("active", v.id === `view-${view}`));
  if (view === "live") startLive(); else stopLive();
  if (view === "runs") loadSources();
  if (view === "brain") brainFor(app.live && app.live.hello ? app.live.hello : app.trace);
  replay.resize(); liveWorld.resize();
}
document.querySelectorAll("nav button").forEach((b) => (b.onclick = () => show(b.dataset.view)));

// -- sources -------------------------------------------------------------------------
async function loadSources() {
  const r = await fetch("/api/sources");
  app.sources = await r.json();
  const aside = $("sources");
  aside.innerHTML = "";
  for (const src of app.sources) {
    const h = document.createElement("h3");
    h.textContent = `${src.kind === "run" ? "run" : "folder"} ${src.label}`;
    aside.append(h);
    if (src.error) { const p = document.createElement("p"); p.className = "error"; p.textContent = src.error; aside.append(p); continue; }
    const items = src.kind === "run"
      ? src.run.stages.filter((s) => s.champion).map((s) => ({ label: `${s.name} champion`, sel: { source: src.id, stage: s.id } }))
      : src.items.map((it) => ({ label: it.name, tag: it.meta && it.meta.origin, sel: { source: src.id, item: it.name }, kind: it.kind }));
    for (const it of items) {
      const b = document.createElement("button");
      b.textContent = it.label;
      b.dataset.item = it.label;
      if (it.tag) { const t = document.createElement("span"); t.className = "tag"; t.textContent = it.tag; b.append(t); }
      b.onclick = () => select(it.sel, b);
      aside.append(b);
    }
  }
  renderRuns($("runs"), app.sources, (src, st) => { select({ source: src.id, stage: st.id }); show("replay"); });
  if (!app.selection) {
    const first = aside.querySelector("button");
    if (first) first.click();
  }
}

async function select(sel, button) {
  app.selection = sel;
  document.querySelectorAll("aside button").forEach((b) => b.classList.toggle("current", b === button));
  if (app.view === "live") { stopLive(); startLive(); }
  status("simulating...");
  const r = await fetch(`/api/trace?${query(sel)}`);
  const doc = await r.json();
  if (!r.ok) { status(doc.error, true); return; }
  status(doc.meta && doc.meta.failure ? `failed: ${doc.meta.failure}` : "");
  app.trace = doc;
  app.t = doc.frames[0].t;
  replay.setStatic(doc.static);
  $("scrub").max = doc.frames.length - 1;
  brainFor(doc);
}

function brainFor(doc) {
  if (!doc) return;
  brain.setBrain(doc.static.brain, doc.meta);
}

// -- replay --------------------------------------------------------------------------
$("play").onclick = () => { app.playing = !app.playing; $("play").textContent = app.playing ? "Pause" : "Play"; };
$("speed").onchange = (e) => (app.speed = Number(e.target.value));
$("follow").onchange = (e) => (replay.follow = e.target.checked);
$("scrub").oninput = (e) => { app.t = app.trace.frames[Number(e.target.value)].t; };

function replayFrame() {
  const fr = app.trace.frames;
  let i = fr.findIndex((f) => f.t >= app.t);
  if (i < 0) i = fr.length - 1;
  return [i, fr[i]];
}

let lastTick = performance.now();
function tick(now) {
  const dt = Math.min(0.1, (now - lastTick) / 1000);
  lastTick = now;
  if (app.trace && app.view !== "live") {
    const fr = app.trace.frames;
    if (app.playing) {
      app.t += dt * app.speed;
      if (app.t > fr[fr.length - 1].t) app.t = fr[0].t;
    }
    const [i, f] = replayFrame();
    replay.setFrame(f);
    $("scrub").value = i;
    const skill = skillCaption(app.trace.static.pandemonium, f.winners);
    $("replay-overlay").textContent = `t = ${f.t.toFixed(2)} s` + (skill ? `   skill: ${skill}` : "");
    if (app.view === "brain") brain.setActivity(f.nodes);
    app.replayFrameIndex = i;
  }
  if (app.view === "replay") replay.draw();
  if (app.view === "live") liveWorld.draw();
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);

// -- live ----------------------------------------------------------------------------
function stopLive() {
  if (app.live) { app.live.closing = true; app.live.ws.close(); app.live = null; }
}

function startLive() {
  if (app.live || !app.selection) return;
  const proto = location.protocol === "https:" ? "wss" : "ws";
  const ws = new WebSocket(`${proto}://${location.host}/api/live?${query(app.selection)}`);
  const live = (app.live = { ws, hello: null, frame: null, frames: 0, errors: [] });
  ws.onmessage = (ev) => {
    const msg = JSON.parse(ev.data);
    if (msg.type === "hello") {
      live.hello = { static: msg.static, meta: msg.meta };
      liveWorld.setStatic(msg.static);
      drives(msg.skills, ws);
      live.groups = msg.groups;
    } else if (msg.type === "frame") {
      live.frame = msg; live.frames++;
      liveWorld.setFrame(msg);
      const skill = skillCaption(live.groups, msg.winners);
      $("live-overlay").textContent = `t = ${msg.t.toFixed(2)} s` + (skill ? `   skill: ${skill}` : "") + (msg.failure ? `   stopped: ${msg.failure}` : "");
      $("winners").textContent = (live.groups || []).map((g, i) => `group ${i + 1}: ${winnerName(g, msg.winners[i]) || "none"}`).join("; ");
      if (app.view === "brain") brain.setActivity(msg.nodes);
    } else if (msg.type === "error") {
      live.errors.push(msg.message);
      status(msg.message, true);
    }
  };
  ws.onclose = () => { if (!live.closing) status("live session closed", true); };
}
$("live-follow").onchange = (e) => (liveWorld.follow = e.target.checked);

function drives(skills, ws) {
  const box = $("drives");
  box.innerHTML = skills.length ? "" : "no skills to drive";
  for (const name of skills) {
    const label = document.createElement("label");
    label.innerHTML = `${name} <input type="range" min="0" max="1" step="0.01" value="1" data-skill="${name}" disabled>
      <input type="checkbox" checked data-auto="${name}"> by brain`;
    const [slider, auto] = label.querySelectorAll("input");
    const send = () => ws.send(JSON.stringify({ type: "drive", skill: name, value: auto.checked ? null : Number(slider.value) }));
    slider.oninput = send;
    auto.onchange = () => { slider.disabled = auto.checked; send(); };
    box.append(label);
  }
}

// Drag the light: pointer down near a light's floor ring picks it up.
const canvas = $("live-canvas");
let dragging = -1;
canvas.addEventListener("pointerdown", (e) => {
  if (!app.live || !app.live.frame) return;
  const p = liveWorld.floorAt(e.clientX, e.clientY);
  if (!p) return;
  app.live.frame.lights.forEach((l, i) => { if (Math.hypot(l[0] - p.x, l[1] - p.y) < 0.35) dragging = i; });
  if (dragging >= 0) { liveWorld.controls.enabled = false; canvas.setPointerCapture(e.pointerId); }
});
canvas.addEventListener("pointermove", (e) => {
  if (dragging < 0 || !app.live) return;
  const p = liveWorld.floorAt(e.clientX, e.clientY);
  if (p) app.live.ws.send(JSON.stringify({ type: "light", index: dragging, x: p.x, y: p.y }));
});
const drop = () => { dragging = -1; liveWorld.controls.enabled = true; };
canvas.addEventListener("pointerup", drop);
canvas.addEventListener("pointercancel", drop);

// -- runs ----------------------------------------------------------------------------
$("refresh").onclick = loadSources;
setInterval(() => { if (app.view === "runs" && !document.hidden) loadSources(); }, 5000);

loadSources().catch((e) => status(String(e), true));
