// The page of `vesselcgal serve`: files in, options, a run followed live, its result (VesselUI draws it).
"use strict";

const $ = (id) => document.getElementById(id);
const ROLES = ["scan", "shell", "inner", "exterior"];
const state = { files: [], roles: [], previewing: -1, poll: null, view: null, shown: 0 };

const el = VesselUI.el;

/** Show a message in `msg`, as an error. */
function showError(msg, text) {
  msg.textContent = text;
  msg.classList.add("error");
}

async function answer(response) {
  let body = null;
  try { body = await response.json(); } catch (_) { /* not JSON */ }
  if (!response.ok) throw new Error((body && body.error) || `the server answered ${response.status}`);
  return body;
}

// ---------------------------------------------------------------- files and their roles
function guessRole(name, count, index) {
  if (count === 1) return "scan";
  const n = name.toLowerCase();
  const stem = n.replace(/\.[a-z0-9]+$/, "");
  if (stem === "i" || stem === "inner") return "inner";
  if (stem === "e" || stem === "exterior") return "exterior";
  if (stem === "s" || stem === "shell") return "shell";
  if (/(^|[^a-z])(inner|inside|_i)([^a-z]|$)/.test(n)) return "inner";
  if (/(^|[^a-z])(exterior|_e)([^a-z]|$)/.test(n)) return "exterior";
  return index === 0 ? "shell" : "inner";
}

function setFiles(list) {
  state.files = Array.from(list);
  state.roles = state.files.map((f, i) => guessRole(f.name, state.files.length, i));
  drawFileTable();
  if (state.files.length) preview(0);
}

function drawFileTable() {
  const table = $("file-table");
  table.replaceChildren();
  state.files.forEach((f, i) => {
    const select = el("select", { "data-testid": `role-${i}` });
    for (const r of ROLES) {
      const o = el("option", { value: r }, r === "scan" ? "one scan (split into S, I, E)" :
        r === "shell" ? "outer shell S" : r === "inner" ? "scanned inside I" : "exterior E");
      if (r === state.roles[i]) o.selected = true;
      select.append(o);
    }
    select.addEventListener("change", () => { state.roles[i] = select.value; preview(i); });
    const show = el("button", { type: "button" }, "show");
    show.addEventListener("click", () => preview(i));
    table.append(el("tr", {}, el("td", {}, f.name), el("td", {}, `${(f.size / 1e6).toFixed(2)} MB`),
      el("td", {}, select), el("td", {}, show)));
  });
}

async function preview(i) {
  state.previewing = i;
  const msg = $("preview-message");
  msg.textContent = `reading ${state.files[i].name}…`;
  msg.classList.remove("error");
  const data = new FormData();
  data.append("file", state.files[i]);
  data.append("role", state.roles[i]);
  data.append("units", $("options").elements.units.value);
  data.append("up", $("options").elements.up.value);
  try {
    const response = await fetch("/api/preview", { method: "POST", body: data });
    if (!response.ok) await answer(response);
    const bytes = await response.arrayBuffer();
    if (state.previewing !== i) return;
    if (state.view) state.view.dispose();
    state.view = VesselUI.view($("preview"), bytes, { up: response.headers.get("X-Up") || "+z" });
    await state.view.loaded;
    msg.textContent = state.roles[i] === "scan"
      ? `${state.files[i].name}: split into its parts (outside yellow, inside blue, handle green, foot purple, dropped grey)`
      : `${state.files[i].name} as ${state.roles[i]}`;
  } catch (err) {
    showError(msg, err.message);
  }
}

// ---------------------------------------------------------------- a run
async function startRun(ev) {
  ev.preventDefault();
  const msg = $("run-message");
  msg.classList.remove("error");
  if (!state.files.length) { showError(msg, "drop a scan first"); return; }
  const data = new FormData();
  state.files.forEach((f, i) => data.append(state.roles[i], f));
  for (const [k, v] of new FormData($("options")).entries()) if (String(v).trim() !== "") data.append(k, v);
  msg.textContent = "uploading…";
  await submit("/api/runs", data, msg);
}

/** POST a form; on success go to the new run's page, else show the server's message. */
async function submit(url, body, msg) {
  try {
    const { id } = await answer(await fetch(url, { method: "POST", body }));
    msg.textContent = "";
    history.pushState({}, "", `/runs/${id}`);
    showRun(id);
  } catch (err) {
    showError(msg, err.message);
  }
}

async function startBatch(ev) {
  ev.preventDefault();
  const msg = $("batch-message");
  msg.classList.remove("error");
  const form = new FormData();
  for (const [k, v] of new FormData($("batch-form")).entries()) {
    if (v instanceof File ? v.size > 0 || v.name : String(v).trim() !== "") form.append(k, v);
  }
  await submit("/api/batches", form, msg);
}

function showRun(id) {
  $("new-run").hidden = true;
  $("run").hidden = false;
  $("run-title").textContent = `Run ${id}`;
  $("result").replaceChildren();
  $("vessels").replaceChildren();
  if (state.poll) clearTimeout(state.poll);
  const generation = ++state.shown;  // a tick of a run shown before stops at its next step
  const drawn = { result: false };
  const tick = async () => {
    let run;
    try {
      run = await answer(await fetch(`/api/runs/${id}`));
      if (generation !== state.shown) return;
    } catch (err) {
      $("run-status").textContent = "unknown";
      $("run-error").textContent = err.message;
      return;
    }
    $("run-status").textContent = run.status;
    $("run-status").dataset.status = run.status;
    $("run-error").textContent = run.error || run.warning || "";
    $("progress").replaceChildren(VesselUI.iterationTable(run.iterations || []));
    if (run.kind === "batch") drawVessels(id, run);
    if (run.status === "done" && run.report && !drawn.result) {
      drawn.result = true;
      $("progress").replaceChildren();
      const url = (name) => `/api/runs/${id}/files/${name}`;
      VesselUI.renderResult($("result"), run.report, {
        files: run.files, url, bundle: `/api/runs/${id}/bundle.zip`,
        mesh: () => fetch(url("view.glb")).then((r) => r.arrayBuffer()),
      });
    }
    if (run.kind === "batch" && run.status === "done" && !drawn.result) {
      drawn.result = true;
      const list = el("ul", {});
      for (const name of run.files.filter((n) => !n.includes("/"))) {
        list.append(el("li", {}, el("a", { href: `/api/runs/${id}/files/${name}`, download: name }, name)));
      }
      list.append(el("li", {}, el("a", { href: `/api/runs/${id}/bundle.zip`, download: "bundle.zip" }, "everything (zip)")));
      const summary = run.files.includes("summary.png")
        ? el("img", { src: `/api/runs/${id}/files/summary.png`, alt: "summary", class: "summary" }) : "";
      $("result").replaceChildren(el("h3", {}, "Summary"), summary, el("h3", {}, "Downloads"), list);
    }
    if (run.status === "queued" || run.status === "running") state.poll = setTimeout(tick, 600);
    else refreshRuns();
  };
  tick();
}

function drawVessels(id, run) {
  const table = el("table", { class: "vessels" }, el("tr", {}, el("th", {}, "vessel"), el("th", {}, "status"),
    el("th", {}, "capacity (ml)"), el("th", {}, "cross-section")));
  for (const v of run.vessels || []) {
    const thumb = v.thumbnail ? el("img", { src: `/api/runs/${id}/files/${v.thumbnail}`, alt: v.id, class: "thumb" }) : "";
    table.append(el("tr", { "data-testid": `vessel-${v.id}` }, el("td", {}, v.id), el("td", {}, v.status + (v.error ? `: ${v.error}` : "")),
      el("td", {}, v.capacity_ml === null || v.capacity_ml === undefined ? "" : v.capacity_ml.toFixed(2)), el("td", {}, thumb)));
  }
  $("vessels").replaceChildren(table);
}

async function refreshRuns() {
  try {
    const runs = await answer(await fetch("/api/runs"));
    $("run-list").replaceChildren(...runs.map((r) => el("li", {},
      el("a", { href: `/runs/${r.id}` }, `${r.id}`), ` ${r.kind} ${r.label || ""} — ${r.status}`)));
  } catch (_) { /* the list is a convenience */ }
}

async function init() {
  try {
    const info = await answer(await fetch("/api/info"));
    $("version").textContent = info.version;
    if (info.network) {
      $("network-notice").hidden = false;
      $("network-notice").textContent = `This server listens on ${info.host}: other computers on the network can open this page and run jobs.`;
      $("manifest-path-label").hidden = true;
    }
  } catch (_) { /* shown by the first failing action */ }
  const drop = $("drop");
  drop.addEventListener("dragover", (ev) => { ev.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (ev) => { ev.preventDefault(); drop.classList.remove("over"); setFiles(ev.dataTransfer.files); });
  $("file-input").addEventListener("change", (ev) => setFiles(ev.target.files));
  $("options").addEventListener("submit", startRun);
  $("batch-form").addEventListener("submit", startBatch);
  const m = location.pathname.match(/^\/runs\/([A-Za-z0-9]+)$/);
  if (m) showRun(m[1]);
  refreshRuns();
  window.addEventListener("popstate", () => location.reload());
}

init();
