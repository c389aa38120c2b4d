// The control station page: telemetry from /api/stream (server-sent events), commands to
// /api/cmd (JSON, docs/console.md "Protocol"). Everything needs the session token.
"use strict";
(function () {
  const token = new URLSearchParams(location.search).get("token") || "";
  const q = (extra) => "?token=" + encodeURIComponent(token) + (extra || "");
  const $ = (id) => document.getElementById(id);
  const STRIP_POINTS = 400;     // per channel: 16 s at 25 frames/s
  const st = {
    client: "", control: false, params: {}, signals: {}, values: {}, panel: null,
    watch: [], index: {}, wgen: -1, frames: 0, take: -1, lastT: -Infinity,
    strip: [], xyHV: [], xyTrack: [], firstLit: {}, mode: "", log: 0, stripDraws: 0,
  };
  window.arfdsConsole = st;  // for tests and the curious

  function showError(msg) {
    $("error").textContent = msg || "";
  }
  async function post(cmd) {
    showError("");
    try {
      const r = await fetch("api/cmd" + q("&client=" + st.client), {
        method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(cmd)});
      const j = await r.json().catch(() => ({error: "HTTP " + r.status}));
      if (!r.ok) { showError(j.error || ("HTTP " + r.status)); return false; }
      if (j.control) setControl(true);
      return true;
    } catch (e) { showError(String(e)); return false; }
  }
  window.arfdsPost = post;

  function setControl(on) {
    st.control = on;
    $("control-state").textContent = on ? "CONTROL" : "READ-ONLY";
    $("control-state").className = on ? "ctl" : "ro";
    $("btn-claim").hidden = on;
    document.querySelectorAll("#console-panel button, #console-panel input, #console-panel select")
      .forEach((e) => { if (!e.dataset.always) e.disabled = !on; });
  }

  const fmt = (v) => (v === null || v === undefined || Number.isNaN(v)) ? "----" :
    (Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(4) : v.toFixed(Math.abs(v) >= 100 ? 1 : 4));
  const unitOf = (name) => (st.signals[name] && st.signals[name].unit) || "";

  // ---- build the panel ----------------------------------------------------------
  function buildSwitches() {
    const box = $("switches");
    for (let n = 1; n <= 16; ++n) {
      const b = document.createElement("button");
      const p = st.params["FS" + n];
      b.textContent = "FS" + n;
      if (p) {
        b.title = p.meaning;
        b.dataset.param = p.name;
        b.onclick = () => post({cmd: "set", name: p.name, value: paramValue(p.name) ? 0 : 1});
      } else {
        b.title = "not used by this model";
        b.dataset.unused = "1";
      }
      box.appendChild(b);
    }
    // The model's other switches (parameters in unit bool): LOGIC and such.
    for (const p of Object.values(st.params)) {
      if (!p.switch || /^FS\d+$/.test(p.name)) continue;
      const b = document.createElement("button");
      b.textContent = p.name;
      b.title = p.meaning;
      b.dataset.param = p.name;
      b.onclick = () => post({cmd: "set", name: p.name, value: paramValue(p.name) ? 0 : 1});
      box.appendChild(b);
    }
    const ph = st.panel.phase_param && st.params[st.panel.phase_param];
    const sel = $("phase-init");
    if (ph) {
      for (let k = 0; k <= 5; ++k) sel.add(new Option(k === 0 ? "0 (from the initial state)" : String(k), String(k)));
      sel.onchange = () => post({cmd: "set", name: ph.name, value: Number(sel.value)});
    } else {
      sel.disabled = true;
    }
  }
  function paramValue(n) { return n in st.values ? st.values[n] : st.params[n].default; }
  function refreshSwitches() {
    document.querySelectorAll("#switches button[data-param]").forEach((b) => {
      b.classList.toggle("on", paramValue(b.dataset.param) !== 0);
      if (b.dataset.unused) b.disabled = true;
    });
    const ph = st.panel.phase_param && st.params[st.panel.phase_param];
    if (ph) $("phase-init").value = String(paramValue(ph.name));
  }

  function buildParams() {
    const dl = $("param-list");
    for (const p of Object.values(st.params)) {
      const o = document.createElement("option");
      o.value = p.name;
      o.label = p.meaning;
      dl.appendChild(o);
    }
    const info = () => {
      const p = st.params[$("param-search").value.trim()];
      $("param-info").textContent = p ? `${p.name} = ${paramValue(p.name)} [${p.unit}]  (default ${p.default})\n${p.meaning}` : "";
    };
    $("param-search").oninput = info;
    st.refreshParamInfo = info;
    const enter = () => {
      const name = $("param-search").value.trim();
      const text = $("param-value").value.trim();
      const v = Number(text);
      // Sent as typed: the server validates (a non-number is sent as a string and refused).
      post({cmd: "set", name: name, value: text !== "" && Number.isFinite(v) ? v : text});
    };
    $("param-set").onclick = enter;
    $("param-value").onkeydown = (e) => { if (e.key === "Enter") enter(); };
  }

  function buildOverrides() {
    const box = $("overrides");
    (st.panel.overrides || []).filter((o) => st.signals[o.signal]).forEach((o, i) => {
      const d = document.createElement("div");
      d.className = "ovr";
      d.id = "ovr-" + i;
      d.innerHTML = `<span title="${o.signal}">${o.label}</span><input placeholder="${unitOf(o.signal)}">` +
                    `<button>SET</button><button>RELEASE</button>`;
      const [inp, set, rel] = [d.querySelector("input"), ...d.querySelectorAll("button")];
      set.onclick = async () => {
        const v = Number(inp.value);
        if (await post({cmd: "override", name: o.signal, value: inp.value.trim() !== "" && Number.isFinite(v) ? v : inp.value}))
          d.classList.add("active");
      };
      rel.onclick = async () => { if (await post({cmd: "release", name: o.signal})) d.classList.remove("active"); };
      box.appendChild(d);
    });
  }

  function buildLights() {
    const box = $("lights");
    st.lights = (st.panel.lights || []).filter((l) => st.signals[l.signal]);
    st.lights.forEach((l, i) => {
      const d = document.createElement("div");
      d.className = "light" + (l.num >= 111 || l.op === "outside" ? " red" : "");
      d.id = "light-" + i;
      if (l.num) d.dataset.num = l.num;
      d.innerHTML = `<span class="num">${l.num || "&nbsp;"}</span>${l.label}`;
      box.appendChild(d);
    });
  }
  function lit(l, v) {
    if (v === null || v === undefined) return false;
    switch (l.op) {
      case "eq": return v === l.value;
      case "lt": return v < l.value;
      case "gt": return v > l.value;
      case "outside": return v <= l.lo || v >= l.hi;
    }
    return false;
  }

  function buildDisplay() {
    const dl = $("signal-list");
    for (const s of Object.keys(st.signals)) { const o = document.createElement("option"); o.value = s; dl.appendChild(o); }
    st.display = (st.panel.display || []).filter((s) => st.signals[s]);
    $("display-add-btn").dataset.always = "1";
    $("display-add-btn").onclick = () => {
      const s = $("display-add").value.trim();
      if (!st.signals[s]) { showError("unknown signal \"" + s + "\""); return; }
      if (!st.display.includes(s)) st.display.push(s);
      drawDisplayTable();
      watch([s]);
    };
    drawDisplayTable();
  }
  function drawDisplayTable() {
    const t = $("display");
    t.innerHTML = "";
    st.display.forEach((s) => {
      const r = t.insertRow();
      r.insertCell().textContent = s;
      const v = r.insertCell(); v.className = "v"; v.dataset.signal = s;
      const u = r.insertCell(); u.className = "u"; u.textContent = unitOf(s);
    });
  }

  function buildStrip() {
    const box = $("strip");
    const chans = (st.panel.strip || []).slice(0, 16);
    while (chans.length < 16) chans.push("");
    chans.forEach((s, i) => {
      const d = document.createElement("div");
      d.className = "chan";
      d.innerHTML = `<input list="signal-list" value="${s}" title="channel ${i + 1}" data-always="1"><div class="g"></div>`;
      box.appendChild(d);
      const ch = {signal: st.signals[s] ? s : "", data: [], cv: null, el: d.querySelector(".g")};
      const inp = d.querySelector("input");
      inp.onchange = () => {
        const n = inp.value.trim();
        if (!st.signals[n]) { showError("unknown signal \"" + n + "\""); inp.value = ch.signal; return; }
        ch.signal = n; ch.data = []; makeGraph(ch, i); watch([n]);
      };
      st.strip.push(ch);
      makeGraph(ch, i);
    });
  }
  // Each channel is drawn by this script on its own canvas: the trace, its range and the
  // time axis, in one pass of the canvas API and no DOM changes per frame (a dygraphs chart
  // per channel, rebuilding its axis labels on every update, held headless chromium to
  // 3.6 draws a second on a loaded machine: docs/console.md, "Speed").
  function makeGraph(ch, i) {
    ch.el.innerHTML = "";
    ch.cv = document.createElement("canvas");
    ch.el.appendChild(ch.cv);
    ch.label = ch.signal ? `${i + 1}  ${ch.signal} [${unitOf(ch.signal)}]` : `${i + 1}`;
    drawChannel(ch);
  }
  function drawChannel(ch) {
    const cv = ch.cv, W = ch.el.clientWidth || 300, H = ch.el.clientHeight || 86;
    if (cv.width !== W || cv.height !== H) { cv.width = W; cv.height = H; }
    const c = cv.getContext("2d");
    const L = 46, R = 4, T = 12, B = 12;
    c.fillStyle = "#fbfbf6"; c.fillRect(0, 0, W, H);
    c.fillStyle = "#333"; c.font = "9px monospace";
    c.fillText(ch.label, L, 9);
    const d = ch.data;
    let y0 = Infinity, y1 = -Infinity;
    for (let k = 0; k < d.length; ++k) {
      const v = d[k][1];
      if (v === null || !Number.isFinite(v)) continue;
      if (v < y0) y0 = v;
      if (v > y1) y1 = v;
    }
    c.strokeStyle = "#d4d4c8"; c.lineWidth = 1;
    c.beginPath();
    for (let g = 0; g <= 4; ++g) { const y = Math.round(T + g * (H - T - B) / 4) + 0.5; c.moveTo(L, y); c.lineTo(W - R, y); }
    c.stroke();
    if (!(y1 >= y0)) return;
    if (y1 - y0 < 1e-9 * Math.max(1, Math.abs(y1))) { y0 -= 1; y1 += 1; }
    const t0 = d[0][0], t1 = Math.max(d[d.length - 1][0], t0 + 1e-9);
    const sx = (W - L - R) / (t1 - t0), sy = (H - T - B) / (y1 - y0);
    c.fillStyle = "#333";
    c.fillText(fmt(y1), 1, T + 7); c.fillText(fmt(y0), 1, H - B);
    c.fillText(t0.toFixed(1), L, H - 2); c.fillText(t1.toFixed(1) + " s", W - R - 44, H - 2);
    c.strokeStyle = "#1346a8"; c.lineWidth = 1.2;
    c.beginPath();
    let pen = false;
    for (let k = 0; k < d.length; ++k) {
      const v = d[k][1];
      if (v === null || !Number.isFinite(v)) { pen = false; continue; }
      const x = L + (d[k][0] - t0) * sx, y = T + (y1 - v) * sy;
      if (pen) c.lineTo(x, y); else { c.moveTo(x, y); pen = true; }
    }
    c.stroke();
  }

  // ---- X-Y plotter ----------------------------------------------------------------
  function drawXY(canvas, pts, xl, yl, extra) {
    const c = canvas.getContext("2d");
    const W = canvas.width, H = canvas.height, m = 36;
    c.fillStyle = "#14181c"; c.fillRect(0, 0, W, H);
    const all = extra ? pts.concat([extra]) : pts;
    if (all.length < 1) return;
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const [x, y] of all) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    if (x1 - x0 < 1e-9) { x0 -= 1; x1 += 1; }
    if (y1 - y0 < 1e-9) { y0 -= 1; y1 += 1; }
    const X = (x) => m + (x - x0) / (x1 - x0) * (W - m - 8), Y = (y) => H - m + 10 - (y - y0) / (y1 - y0) * (H - m - 4);
    c.strokeStyle = "#556"; c.strokeRect(m, 6, W - m - 8, H - m - 4);
    c.fillStyle = "#9fb3c8"; c.font = "10px monospace";
    c.fillText(xl, W / 2 - 30, H - 4); c.save(); c.translate(10, H / 2 + 30); c.rotate(-Math.PI / 2); c.fillText(yl, 0, 0); c.restore();
    c.fillText(fmt(x0), m, H - 16); c.fillText(fmt(x1), W - 60, H - 16); c.fillText(fmt(y1), 2, 14); c.fillText(fmt(y0), 2, H - m);
    c.strokeStyle = "#ffd866"; c.lineWidth = 1.4; c.beginPath();
    pts.forEach(([x, y], k) => (k ? c.lineTo(X(x), Y(y)) : c.moveTo(X(x), Y(y))));
    c.stroke();
    if (extra) { c.fillStyle = "#ff4242"; c.fillRect(X(extra[0]) - 3, Y(extra[1]) - 3, 6, 6); c.fillText("runway", X(extra[0]) + 5, Y(extra[1])); }
  }

  // ---- watch list and telemetry ---------------------------------------------------------
  async function watch(names) {
    await fetch("api/cmd" + q("&client=" + st.client), {method: "POST", body: JSON.stringify({cmd: "watch", names: names})});
    await refreshWatch();
  }
  async function refreshWatch() {
    const j = await (await fetch("api/watch" + q())).json();
    st.watch = j.names; st.wgen = j.w; st.index = {};
    j.names.forEach((n, i) => (st.index[n] = i));
  }
  const val = (f, n) => (n in st.index ? f.v[st.index[n]] : undefined);

  let drawPending = false;
  function onFrame(f) {
    st.frames++;
    st.last = f;
    if (f.w !== st.wgen) refreshWatch();
    if (f.take !== st.take || f.t < st.lastT) {   // a new take: clear the traces
      st.take = f.take;
      st.strip.forEach((c) => (c.data = []));
      st.xyHV = []; st.xyTrack = [];
      st.firstLit = {};
    }
    const newPoint = f.t !== st.lastT;
    st.lastT = f.t;
    st.mode = f.mode;
    $("clock").textContent = f.t.toFixed(2);
    $("steps").textContent = f.step;
    $("overruns").textContent = f.overruns;
    $("late").textContent = f.late;
    $("rate").textContent = f.speed ? "x" + f.speed : "max";
    $("mode").textContent = f.mode + (f.rec ? "  ● RECORDING take " + f.take : "") + "   run " + f.run;
    $("status").textContent = f.mode === "ENDED" ? f.status : "";
    ["reset", "hold", "operate"].forEach((m) => $("btn-" + m).classList.toggle("active", f.mode === m.toUpperCase()));
    $("btn-record").classList.toggle("active", !!f.rec);
    $("btn-record").textContent = f.rec ? "RECORD OFF" : "RECORD";
    if (f.control !== st.control) setControl(!!f.control);
    if (st.lights) st.lights.forEach((l, i) => {
      const on = lit(l, val(f, l.signal));
      $("light-" + i).classList.toggle("on", on);
      if (on && l.num && !(l.num in st.firstLit)) st.firstLit[l.num] = f.t;  // when each light first lit
    });
    document.querySelectorAll("#display td.v").forEach((td) => (td.textContent = fmt(val(f, td.dataset.signal))));
    if (newPoint && f.v.length) {
      for (const ch of st.strip) {
        if (!ch.signal) continue;
        const v = val(f, ch.signal);
        if (v === undefined) continue;
        ch.data.push([f.t, v]);
        if (ch.data.length > STRIP_POINTS) ch.data.splice(0, ch.data.length - STRIP_POINTS);
      }
      const xy = st.panel.xy || {};
      const [h, V, la, lo] = [val(f, xy.altitude), val(f, xy.velocity), val(f, xy.lat), val(f, xy.lon)];
      if (h !== undefined && V !== undefined && h !== null && V !== null) keepXY(st.xyHV, [V, h]);
      if (la !== undefined && lo !== undefined && la !== null && lo !== null) keepXY(st.xyTrack, [lo, la]);
    }
    for (const e of f.log || []) typeOut(e);
    if (!drawPending) { drawPending = true; requestAnimationFrame(draw); }
  }
  // An X-Y trace keeps at most XY_POINTS points: past that, every other one of the older
  // half is dropped, so a whole entry (47,000 steps) is drawn from a few thousand.
  const XY_POINTS = 4000;
  function keepXY(pts, p) {
    pts.push(p);
    if (pts.length <= XY_POINTS) return;
    const half = pts.length >> 1, kept = [];
    for (let k = 0; k < half; k += 2) kept.push(pts[k]);
    pts.splice(0, half, ...kept);
  }
  function draw() {
    drawPending = false;
    for (const ch of st.strip)
      if (ch.signal && ch.data.length) drawChannel(ch);
    st.stripDraws++;
    if (st.stripDraws % 3) return;  // the X-Y plots at a third of the strip chart's rate
    drawXY($("xy-hv"), st.xyHV, "V [ft/s]", "h [ft]");
    const rw = st.panel.runway;
    drawXY($("xy-track"), st.xyTrack, "longitude [deg]", "latitude [deg]", rw ? [rw.lon_deg, rw.lat_deg] : null);
  }
  function typeOut(e) {
    const el = $("log");
    let line = `t=${e.t === null ? "-" : Number(e.t).toFixed(2).padStart(8)}  `;
    if (e.kind === "set") { line += `SET ${e.name}  ${e.old} -> ${e.new}`; st.values[e.name] = e.new; refreshSwitches(); if (st.refreshParamInfo) st.refreshParamInfo(); }
    else if (e.kind === "override") line += `OVERRIDE ${e.name}  ${fmt(e.old)} -> ${e.new}`;
    else if (e.kind === "input") line += `INPUT ${e.name}  ${fmt(e.old)} -> ${e.new}`;
    else if (e.kind === "release") line += `RELEASE ${e.name}`;
    else if (e.kind === "stop") line += `STOP (${e.name})`;
    else if (e.kind === "error") { line += `REFUSED: ${e.text}`; showError(e.text); refreshSwitches(); }
    else line += e.text || e.kind;
    el.textContent += line + "\n";
    el.scrollTop = el.scrollHeight;
  }

  function connect() {
    const es = new EventSource("api/stream" + q("&client=" + st.client));
    es.onmessage = (m) => onFrame(JSON.parse(m.data));
    es.onerror = () => { $("control-state").textContent = "DISCONNECTED"; $("control-state").className = "ro"; };
    st.es = es;
  }

  async function main() {
    const r = await fetch("api/hello" + q());
    if (!r.ok) { document.body.textContent = "refused: " + r.status; return; }
    const hello = await r.json();
    st.client = hello.client;
    hello.params.forEach((p) => (st.params[p.name] = p));
    hello.signals.forEach((s) => (st.signals[s.name] = s));
    st.values = hello.values || {};
    st.panel = await (await fetch("panel.json" + q())).json();
    buildSwitches(); buildParams(); buildOverrides(); buildLights(); buildDisplay(); buildStrip();
    refreshSwitches();
    const names = new Set();
    (st.lights || []).forEach((l) => names.add(l.signal));
    st.display.forEach((s) => names.add(s));
    st.strip.forEach((c) => c.signal && names.add(c.signal));
    Object.values(st.panel.xy || {}).forEach((s) => st.signals[s] && names.add(s));
    (st.panel.overrides || []).forEach((o) => st.signals[o.signal] && names.add(o.signal));
    await watch([...names]);
    $("btn-reset").onclick = () => post({cmd: "reset"});
    $("btn-hold").onclick = () => post({cmd: "hold"});
    $("btn-operate").onclick = () => post({cmd: "operate"});
    $("btn-step").onclick = () => post({cmd: "step", count: 1});
    $("speed").onchange = () => { const v = $("speed").value; post({cmd: "speed", value: v === "max" ? "max" : Number(v)}); };
    $("btn-record").onclick = () => post({cmd: "record", on: !$("btn-record").classList.contains("active")});
    $("btn-erase").onclick = () => post({cmd: "erase"});
    $("btn-claim").onclick = () => post({cmd: "claim"});
    $("btn-claim").dataset.always = "1";
    setControl(hello.controlling);
    connect();
    st.ready = true;
  }
  main();
})();
