// hapf playground: the page behind `hapf serve`. No build step, nothing fetched from
// outside the server. Cells are (row, col), row 0 at the top; world coordinates are the
// ROS map frame (x right, y up, metres, origin at the lower-left corner).
"use strict";

const $ = (id) => document.getElementById(id);

// Parameters offered in the editor: name, kind, and the choices of a select.
const PARAMS = [
  ["cost_model", "select", ["", "additive", "length_weighted", "trapezoid"]],
  ["potential_weight", "number"], ["heuristic_weight", "number"], ["connectivity", "select", ["", "8", "4"]],
  ["attractive_gain", "number"], ["repulsive_gain", "number"], ["influence_distance", "number"],
  ["distance_scale", "number"], ["distance_offset", "number"],
  ["step", "number"], ["max_iterations", "number"], ["robot_radius", "number"],
  ["potential", "select", ["", "total", "repulsive", "nav2"]], ["time_limit", "number"],
];

const state = {
  map: null,          // {name, rows, cols, resolution, origin, start, goal}
  occ: null,          // Uint8Array, a byte a cell
  edited: false,      // occupancy differs from the map's: sent with each request
  start: null, goal: null,
  results: {a: null, b: null},
  field: null,        // HTMLImageElement of the heatmap, or null
  scale: 1,
  drag: null,         // "start" | "goal" | "paint" | null
  inflight: false, queued: false,
  sim: null, simFrame: 0, simTimer: null, simPlan: null,
};

function b64ToBytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

function bytesToB64(bytes) {
  let s = "";
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

async function api(path, body) {
  const init = body === undefined ? {} : {method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(body)};
  const response = await fetch(path, init);
  if (!response.ok) {
    let message = response.statusText;
    try { message = (await response.json()).error; } catch (e) { /* not JSON */ }
    throw new Error(`${response.status}: ${message}`);
  }
  return response;
}

function showError(where, error) {
  const el = $(where);
  el.textContent = String(error.message || error);
  el.className = "status bad";
}

// Map loading and drawing.

function fitScale(rows, cols) {
  const width = document.body.classList.contains("comparing") ? 520 : 820;
  return Math.max(0.25, Math.min(width / cols, 560 / rows));
}

function setMap(m) {
  state.map = m;
  state.occ = b64ToBytes(m.occupancy);
  state.edited = false;
  state.start = m.start || [0, 0];
  state.goal = m.goal || [m.rows - 1, m.cols - 1];
  state.results = {a: null, b: null};
  state.field = null;
  layout();
  refreshField();
  plan();
}

function layout() {
  const m = state.map;
  if (!m) return;
  state.scale = fitScale(m.rows, m.cols);
  for (const id of ["canvas-a", "canvas-b"]) {
    const c = $(id);
    c.width = Math.round(m.cols * state.scale);
    c.height = Math.round(m.rows * state.scale);
  }
  draw();
}

function occupancyImage(rows, cols, occ) {
  const off = document.createElement("canvas");
  off.width = cols; off.height = rows;
  const ctx = off.getContext("2d");
  const img = ctx.createImageData(cols, rows);
  for (let i = 0; i < rows * cols; i++) {
    const v = occ[i] ? 30 : 255;
    img.data[4 * i] = v; img.data[4 * i + 1] = v; img.data[4 * i + 2] = v;
    img.data[4 * i + 3] = occ[i] ? 255 : (state.field ? 0 : 255);
  }
  ctx.putImageData(img, 0, 0);
  return off;
}

function expandedImage(rows, cols, packed) {
  const bits = b64ToBytes(packed);
  const off = document.createElement("canvas");
  off.width = cols; off.height = rows;
  const ctx = off.getContext("2d");
  const img = ctx.createImageData(cols, rows);
  for (let i = 0; i < rows * cols; i++) {
    if (bits[i >> 3] & (0x80 >> (i & 7))) {
      img.data[4 * i] = 120; img.data[4 * i + 1] = 170; img.data[4 * i + 2] = 255; img.data[4 * i + 3] = 110;
    }
  }
  ctx.putImageData(img, 0, 0);
  return off;
}

function drawPanel(which) {
  const m = state.map;
  const canvas = $(`canvas-${which}`);
  const ctx = canvas.getContext("2d");
  const s = state.scale;
  ctx.imageSmoothingEnabled = false;
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  if (state.field) ctx.drawImage(state.field, 0, 0, canvas.width, canvas.height);
  ctx.drawImage(occupancyImage(m.rows, m.cols, state.occ), 0, 0, canvas.width, canvas.height);
  const r = state.results[which];
  if (r && r.expanded && $("show-expanded").checked) {
    if (!r.expandedImage) r.expandedImage = expandedImage(m.rows, m.cols, r.expanded);
    ctx.drawImage(r.expandedImage, 0, 0, canvas.width, canvas.height);
  }
  if (r && r.path.length) {
    ctx.strokeStyle = which === "a" ? "#e4572e" : "#7b2cbf";
    ctx.lineWidth = Math.max(2, s * 0.6);
    ctx.beginPath();
    r.path.forEach(([row, col], i) => {
      const x = (col + 0.5) * s, y = (row + 0.5) * s;
      if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y);
    });
    ctx.stroke();
  }
  if (r && r.stop_point && r.status !== "REACHED") {
    const [row, col] = r.stop_point;
    ctx.strokeStyle = "#d00"; ctx.lineWidth = 3;
    const x = (col + 0.5) * s, y = (row + 0.5) * s, k = Math.max(6, 2 * s);
    ctx.beginPath(); ctx.moveTo(x - k, y - k); ctx.lineTo(x + k, y + k); ctx.moveTo(x + k, y - k); ctx.lineTo(x - k, y + k); ctx.stroke();
  }
  marker(ctx, state.start, "#16a34a");
  marker(ctx, state.goal, "#dc2626");
}

function marker(ctx, cell, colour) {
  const s = state.scale;
  ctx.fillStyle = colour;
  ctx.strokeStyle = "#fff";
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc((cell[1] + 0.5) * s, (cell[0] + 0.5) * s, Math.max(6, 2.5 * s), 0, 2 * Math.PI);
  ctx.fill(); ctx.stroke();
}

function draw() {
  if (!state.map) return;
  drawPanel("a");
  if (comparing()) drawPanel("b");
}

const comparing = () => $("compare").checked;

// Requests.

function params() {
  const out = {};
  if ($("preset").value) out.fields = $("preset").value;
  for (const [name, kind] of PARAMS) {
    const v = $(`p-${name}`).value.trim();
    if (v === "") continue;
    out[name] = kind === "number" || name === "connectivity" ? Number(v) : v;
  }
  return out;
}

function mapRef() {
  const m = state.map;
  const ref = m.name.startsWith("upload:") ? {upload: m.name.slice(7)} : {map: m.name};
  if (state.edited) ref.occupancy = bytesToB64(state.occ);
  return ref;
}

async function planOne(which, method) {
  const body = {...mapRef(), start: state.start, goal: state.goal, method, params: params(),
                expanded: $("show-expanded").checked};
  const status = $(`status-${which}`);
  try {
    const r = await (await api("/api/plan", body)).json();
    state.results[which] = r;
    status.textContent = r.status;
    status.className = "status " + (r.status === "REACHED" ? "REACHED" : "bad");
    $(`title-${which}`).textContent = `${which.toUpperCase()}: ${method}`;
    metricsTable(which, r);
  } catch (error) {
    state.results[which] = null;
    showError(`status-${which}`, error);
  }
}

function fmt(v, digits = 2) {
  if (v === null || v === undefined) return "-";
  if (typeof v === "boolean") return v ? "yes" : "no";
  return typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toFixed(digits)) : String(v);
}

function metricsTable(which, r) {
  const m = r.metrics || {};
  const rows = [
    ["status", r.status], ["length (m)", fmt(m.path_length_m)], ["length (cells)", fmt(m.length)],
    ["min clearance (m)", fmt(m.min_clearance_m)], ["min clearance (cells)", fmt(m.min_clearance)],
    ["mean clearance (m)", fmt(m.mean_clearance_m)], ["mean clearance (cells)", fmt(m.mean_clearance)],
    ["potential cost", fmt(m.potential_cost)], ["smoothness", fmt(m.smoothness, 3)],
    ["collision free", fmt(m.collision_free)], ["cost", fmt(r.cost)], ["expansions", fmt(r.expansions)],
    ["iterations", fmt(r.iterations)], ["server time (ms)", fmt(r.time_ms)],
  ];
  $(`metrics-${which}`).innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join("");
}

// One plan request at a time; a drag during a request asks for one more after it.
async function plan() {
  if (!state.map) return;
  if (state.inflight) { state.queued = true; return; }
  state.inflight = true;
  try {
    const jobs = [planOne("a", $("method-a").value)];
    if (comparing()) jobs.push(planOne("b", $("method-b").value));
    await Promise.all(jobs);
    draw();
  } finally {
    state.inflight = false;
    if (state.queued) { state.queued = false; plan(); }
  }
}

async function refreshField() {
  const which = $("field-select").value;
  if (!which || !state.map) {
    state.field = null; $("field-scale").textContent = ""; draw(); return;
  }
  try {
    const response = await api("/api/fields", {...mapRef(), goal: state.goal, field: which, params: params()});
    const blob = await response.blob();
    const img = new Image();
    img.onload = () => { state.field = img; draw(); };
    img.src = URL.createObjectURL(blob);
    const lo = Number(response.headers.get("X-Field-Min")), hi = Number(response.headers.get("X-Field-Max"));
    $("field-scale").textContent = `${which}: viridis, ${lo.toPrecision(3)} (dark) to ${hi.toPrecision(3)} (yellow), linear; black: infinite`;
  } catch (error) {
    $("field-scale").textContent = String(error.message);
  }
}

// Mouse: drag the start and the goal, draw and erase obstacles.

function cellAt(canvas, event) {
  const rect = canvas.getBoundingClientRect();
  const col = Math.floor((event.clientX - rect.left) / state.scale);
  const row = Math.floor((event.clientY - rect.top) / state.scale);
  const m = state.map;
  return [Math.min(m.rows - 1, Math.max(0, row)), Math.min(m.cols - 1, Math.max(0, col))];
}

function near(a, b) {
  const k = Math.max(3, 3 / state.scale * 3);
  return Math.abs(a[0] - b[0]) <= k && Math.abs(a[1] - b[1]) <= k;
}

function paint(cell) {
  const m = state.map;
  const radius = Math.max(1, Number($("brush").value) || 1) - 1;
  const value = document.querySelector("input[name=tool]:checked").value === "draw" ? 1 : 0;
  for (let r = cell[0] - radius; r <= cell[0] + radius; r++) {
    for (let c = cell[1] - radius; c <= cell[1] + radius; c++) {
      if (r < 0 || c < 0 || r >= m.rows || c >= m.cols) continue;
      if ((r - cell[0]) ** 2 + (c - cell[1]) ** 2 > radius * radius + radius) continue;
      state.occ[r * m.cols + c] = value;
    }
  }
  state.edited = true;
}

function showCoords(cell) {
  const m = state.map;
  const x = m.origin[0] + (cell[1] + 0.5) * m.resolution;
  const y = m.origin[1] + (m.rows - cell[0] - 0.5) * m.resolution;
  $("coords").textContent = `row ${cell[0]}, col ${cell[1]} | x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`;
}

function attachMouse(canvas) {
  canvas.addEventListener("mousedown", (e) => {
    if (!state.map) return;
    const cell = cellAt(canvas, e);
    if (near(cell, state.start)) state.drag = "start";
    else if (near(cell, state.goal)) state.drag = "goal";
    else { state.drag = "paint"; paint(cell); draw(); }
  });
  canvas.addEventListener("mousemove", (e) => {
    if (!state.map) return;
    const cell = cellAt(canvas, e);
    showCoords(cell);
    if (state.drag === "start" || state.drag === "goal") {
      state[state.drag] = cell;
      draw();
      if ($("auto-plan").checked) plan();
    } else if (state.drag === "paint") {
      paint(cell); draw();
    }
  });
  window.addEventListener("mouseup", () => {
    const was = state.drag;
    state.drag = null;
    if (!was) return;
    if (was === "goal" || (was === "paint" && $("field-select").value)) refreshField();
    if ($("auto-plan").checked || was === "paint") plan();
  });
}

// Uploads.

function readFile(input) {
  return new Promise((resolve, reject) => {
    const file = input.files[0];
    if (!file) { resolve(null); return; }
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.onerror = () => reject(reader.error);
    if (input.id === "upload-yaml") reader.readAsText(file); else reader.readAsDataURL(file);
  });
}

async function doUpload() {
  try {
    const image = await readFile($("upload-image"));
    if (!image) throw new Error("choose an image first");
    const yaml = await readFile($("upload-yaml"));
    const body = {image: image.split(",")[1]};
    if (yaml) body.yaml = yaml;
    const m = await (await api("/api/upload", body)).json();
    m.name = `upload:${m.upload}`;
    const option = new Option(`uploaded ${m.rows} x ${m.cols}`, m.name);
    $("map-select").add(option);
    $("map-select").value = m.name;
    setMap(m);
  } catch (error) {
    showError("status-a", error);
  }
}

// Simulation.

function simToPixel(x, y, s) {
  const m = state.sim.map;
  return [(x - m.origin[0]) / m.resolution * s, (m.rows - (y - m.origin[1]) / m.resolution) * s];
}

function drawSim() {
  const sim = state.sim;
  if (!sim) return;
  const m = sim.map;
  const canvas = $("sim-canvas");
  const s = Math.max(0.5, Math.min(820 / m.cols, 400 / m.rows));
  canvas.width = Math.round(m.cols * s); canvas.height = Math.round(m.rows * s);
  const ctx = canvas.getContext("2d");
  ctx.imageSmoothingEnabled = false;
  if (!sim.image) sim.image = occupancyImage(m.rows, m.cols, b64ToBytes(m.occupancy));
  ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(sim.image, 0, 0, canvas.width, canvas.height);
  const frame = sim.frames[state.simFrame];
  const px = s / m.resolution;  // pixels per metre
  for (let i = 0; i <= state.simFrame; i++) if ("plan" in sim.frames[i]) state.simPlan = sim.frames[i].plan;
  if (state.simPlan) {
    ctx.strokeStyle = "#f59e0b"; ctx.lineWidth = 2; ctx.beginPath();
    state.simPlan.forEach(([x, y], i) => { const [u, v] = simToPixel(x, y, s); if (i) ctx.lineTo(u, v); else ctx.moveTo(u, v); });
    ctx.stroke();
  }
  for (const o of frame.obstacles) {
    const [u, v] = simToPixel(o.x, o.y, s);
    ctx.strokeStyle = "#b91c1c"; ctx.fillStyle = "rgba(220,38,38,0.65)"; ctx.lineWidth = 2;
    ctx.beginPath();
    if (o.shape === "disc") ctx.arc(u, v, o.radius * px, 0, 2 * Math.PI);
    else ctx.rect(u - o.width * px / 2, v - o.height * px / 2, o.width * px, o.height * px);
    if (o.in_map) ctx.fill();
    ctx.stroke();
  }
  const [gu, gv] = simToPixel(sim.goal[0], sim.goal[1], s);
  ctx.fillStyle = "#dc2626"; ctx.beginPath(); ctx.arc(gu, gv, 5, 0, 2 * Math.PI); ctx.fill();
  const [ru, rv] = simToPixel(frame.x, frame.y, s);
  ctx.fillStyle = "#2563eb"; ctx.beginPath(); ctx.arc(ru, rv, Math.max(3, sim.robot_radius * px), 0, 2 * Math.PI); ctx.fill();
  ctx.strokeStyle = "rgba(37,99,235,0.25)"; ctx.beginPath(); ctx.arc(ru, rv, sim.sensor_range * px, 0, 2 * Math.PI); ctx.stroke();
  $("sim-time").textContent = `t = ${frame.t.toFixed(1)} s, step ${frame.step} of ${sim.frames[sim.frames.length - 1].step}`;
  const done = state.simFrame === sim.frames.length - 1;
  $("sim-status").textContent = done ? sim.status : "running";
  $("sim-status").className = "status " + (done ? (sim.status === "REACHED" ? "REACHED" : "bad") : "");
}

async function runSim() {
  simPause();
  $("sim-status").textContent = "simulating...";
  $("sim-status").className = "status";
  try {
    state.sim = await (await api("/api/simulate", {scenario: $("sim-scenario").value, method: $("sim-method").value})).json();
    state.simFrame = 0; state.simPlan = null;
    drawSim();
    simPlay();
  } catch (error) {
    showError("sim-status", error);
  }
}

function simStep() {
  if (!state.sim) return;
  if (state.simFrame < state.sim.frames.length - 1) state.simFrame++;
  else simPause();
  drawSim();
}

function simPlay() {
  if (!state.sim || state.simTimer) return;
  state.simTimer = setInterval(simStep, 40);
}

function simPause() {
  clearInterval(state.simTimer);
  state.simTimer = null;
}

// Start-up.

async function init() {
  const box = $("params");
  for (const [name, kind, choices] of PARAMS) {
    const label = document.createElement("label");
    label.textContent = name;
    let input;
    if (kind === "select") {
      input = document.createElement("select");
      for (const c of choices) input.add(new Option(c || "default", c));
    } else {
      input = document.createElement("input");
      input.type = "text"; input.inputMode = "decimal"; input.placeholder = "default";
    }
    input.id = `p-${name}`;
    input.addEventListener("change", () => { plan(); if ($("field-select").value) refreshField(); });
    label.appendChild(input);
    box.appendChild(label);
  }
  const info = await (await api("/api/maps")).json();
  for (const m of info.maps) $("map-select").add(new Option(`${m.name} (${m.rows} x ${m.cols}, ${m.kind})`, m.name));
  for (const method of info.methods) { $("method-a").add(new Option(method, method)); $("method-b").add(new Option(method, method)); }
  $("method-a").value = "hybrid"; $("method-b").value = "apf";
  $("upload-limits").textContent = `limits: ${(info.max_body_bytes / 1048576).toFixed(0)} MiB a request, ${info.max_cells.toLocaleString()} cells`;
  for (const m of info.maps) if (m.kind === "scenario") $("sim-scenario").add(new Option(m.name.slice(9), m.name.slice(9)));
  for (const c of info.sim_methods) $("sim-method").add(new Option(c, c));
  $("sim-method").value = "hybrid+apf";
  $("map-select").addEventListener("change", async () => {
    try { setMap(await (await api(`/api/maps/${encodeURIComponent($("map-select").value)}`)).json()); }
    catch (error) { showError("status-a", error); }
  });
  for (const id of ["method-a", "method-b", "preset"]) $(id).addEventListener("change", () => plan());
  $("compare").addEventListener("change", () => { document.body.classList.toggle("comparing", comparing()); layout(); plan(); });
  $("show-expanded").addEventListener("change", () => plan());
  $("field-select").addEventListener("change", refreshField);
  $("plan-btn").addEventListener("click", () => plan());
  $("upload-btn").addEventListener("click", doUpload);
  $("sim-run").addEventListener("click", runSim);
  $("sim-play").addEventListener("click", simPlay);
  $("sim-pause").addEventListener("click", simPause);
  $("sim-step").addEventListener("click", () => { simPause(); simStep(); });
  attachMouse($("canvas-a"));
  attachMouse($("canvas-b"));
  setMap(await (await api(`/api/maps/${info.maps[0].name}`)).json());
}

init().catch((error) => showError("status-a", error));
