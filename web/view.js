// rbcvr view: the page's logic (docs/view.md). Data: window.RBCVR_DATA
// (data/data.js) and window.RBCVR_FRAMES (data/frames.js, the saved result
// files in base64), both written by `rbcvr view`.
"use strict";

(function () {
  const D = window.RBCVR_DATA || { runs: [] };
  const FRAMES = window.RBCVR_FRAMES || [];
  const api = {};  // what the browser test reads (window.rbcvrView)
  window.rbcvrView = api;
  const $ = (id) => document.getElementById(id);
  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const PROPERTY = ["invalid", "opaque", "translucent", "reserved"];

  // ---- The result file (docs/rendering.md, "Per-material frames") ----------
  function parseFrames(b64) {
    const bin = atob(b64);
    const b = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) b[i] = bin.charCodeAt(i);
    const magic = String.fromCharCode.apply(null, b.subarray(0, 8));
    if (magic !== "RBCFRAME") throw new Error("not an rbcvr result file");
    const dv = new DataView(b.buffer);
    const w = dv.getUint32(12, true), h = dv.getUint32(16, true), j = dv.getUint32(20, true);
    const n = w * h;
    let p = 24 + j;
    const acc = [];
    for (let t = 0; t < 4; ++t) {
      const a = new Uint32Array(n);
      for (let i = 0; i < n; ++i, p += 4) a[i] = dv.getUint32(p, true);
      acc.push(a);
    }
    const opaque = b.slice(p, p + n);
    return { width: w, height: h, acc: acc, opaque: opaque };
  }

  // ---- compose(), as host_sw/render/compose.cpp does it ------------------------
  // The accumulator value shown as 255: the percentile of the non-zero entries.
  function accumulatorScale(acc, percentile) {
    const nz = [];
    for (let i = 0; i < acc.length; ++i) if (acc[i]) nz.push(acc[i]);
    if (nz.length === 0) return 1;
    const p = Math.min(Math.max(percentile, 0), 100) / 100;
    const k = Math.min(nz.length - 1, Math.floor(p * (nz.length - 1)));
    const sorted = Uint32Array.from(nz).sort();
    return Math.max(1, sorted[k]);
  }

  // Same doubles in the same order as blend(): wO*O, then + w_t*(255*A_t/S_t).
  function blend(f, weights, percentile) {
    const scale = [1, 1, 1, 1];
    for (let t = 0; t < 4; ++t) if (weights.acc[t] > 0) scale[t] = accumulatorScale(f.acc[t], percentile);
    const n = f.width * f.height, out = new Uint8Array(n);
    for (let i = 0; i < n; ++i) {
      let v = weights.opaque * f.opaque[i];
      for (let t = 0; t < 4; ++t) if (weights.acc[t] > 0) v += weights.acc[t] * ((255.0 * f.acc[t][i]) / scale[t]);
      out[i] = Math.min(Math.max(Math.floor(v + 0.5), 0), 255);
    }
    return { width: f.width, height: f.height, data: out };
  }

  // upscale_bilinear(): integer weights in units of 1/(2 factor) of a pixel.
  function upscale(img, factor) {
    if (factor === 1) return img;
    const ow = img.width * factor, oh = img.height * factor, den = 2 * factor, out = new Uint8Array(ow * oh);
    const split = (o, n) => {
      const num = 2 * o + 1 - factor;
      const base = num >= 0 ? Math.floor(num / den) : -Math.floor((-num + den - 1) / den);
      return [Math.min(Math.max(base, 0), n - 1), Math.min(Math.max(base + 1, 0), n - 1), num - base * den];
    };
    const xs = [];
    for (let x = 0; x < ow; ++x) xs.push(split(x, img.width));
    const d = img.data, W = img.width, half = (den * den) / 2, dd = den * den;
    for (let y = 0; y < oh; ++y) {
      const [y0, y1, wy] = split(y, img.height);
      for (let x = 0; x < ow; ++x) {
        const [x0, x1, wx] = xs[x];
        const top = d[y0 * W + x0] * (den - wx) + d[y0 * W + x1] * wx;
        const bot = d[y1 * W + x0] * (den - wx) + d[y1 * W + x1] * wx;
        out[y * ow + x] = Math.floor((top * (den - wy) + bot * wy + half) / dd);
      }
    }
    return { width: ow, height: oh, data: out };
  }
  api.blend = blend;
  api.upscale = upscale;

  function drawGrey(canvas, img) {
    canvas.width = img.width;
    canvas.height = img.height;
    const ctx = canvas.getContext("2d");
    const id = ctx.createImageData(img.width, img.height);
    for (let i = 0; i < img.data.length; ++i) {
      const v = img.data[i];
      id.data[4 * i] = v; id.data[4 * i + 1] = v; id.data[4 * i + 2] = v; id.data[4 * i + 3] = 255;
    }
    ctx.putImageData(id, 0, 0);
  }

  const sections = [];
  function show(id, title) {
    $(id).hidden = false;
    sections.push(id);
    const a = el("a", { href: "#" + id }, title);
    $("nav").appendChild(a);
  }

  // ---- Runs ------------------------------------------------------------------
  const fmt = (x, d) => (typeof x === "number" ? x.toFixed(d) : String(x));
  let blendState = null;

  function selectRun(i) {
    const r = D.runs[i];
    $("img-frame").src = r.png;
    $("img-ref").src = r.ref || "";
    $("img-ref").parentElement.hidden = !r.ref;
    $("img-diff").src = r.diff || "";
    $("img-diff").parentElement.hidden = !r.diff;
    // The render's own numbers (frame resolution, from --stats) come first when
    // the record has them; the PNGs' (after the magnification) are labelled apart.
    const cr = r.stats && r.stats.compare_ref && r.stats.compare_ref.metrics && r.stats.compare_ref.metrics.composed
      ? r.stats.compare_ref : null;
    const parts = [];
    if (cr)
      parts.push("render --compare-ref at frame resolution " + cr.width + "x" + cr.height + ": PSNR " +
                 fmt(cr.metrics.composed.psnr, 2) + " dB, SSIM " + fmt(cr.metrics.composed.ssim, 4) +
                 " (golden against ref, as render printed them)");
    if (r.metrics)
      parts.push((cr ? "the PNGs as written, " : "golden against ref, the PNGs as written, ") + r.metrics.width + "x" +
                 r.metrics.height + ": PSNR " + fmt(r.metrics.psnr, 2) + " dB, SSIM " + fmt(r.metrics.ssim, 4) +
                 (cr ? " (after the magnification)"
                     : " (render --compare-ref prints them at frame resolution, before the magnification; its --stats record holds those)"));
    $("run-metrics").textContent = parts.length ? parts.join("; ")
      : r.ref ? "" : "no float reference beside this run (render --compare-ref)";
    const t = $("run-stats");
    t.textContent = "";
    const rows = [["source", r.source]];
    if (r.stats) {
      rows.push(["backend", r.stats.backend], ["rays", r.stats.rays],
                 ["raypoints visited", r.stats.raypoints && r.stats.raypoints.visited],
                 ["render (host)", fmt(1e3 * r.stats.seconds_render, 2) + " ms"]);
      if (r.stats.modeled) rows.push(["modeled", fmt(r.stats.modeled.ms_at_33mhz, 2) + " ms at 33 MHz, hit ratio " +
                                      fmt(100 * r.stats.modeled.hit_ratio, 1) + " %"]);
    }
    if (r.meta && r.meta.camera) rows.push(["camera", JSON.stringify(r.meta.camera)]);
    for (const [k, v] of rows) {
      const tr = el("tr");
      tr.appendChild(el("td", {}, k));
      tr.appendChild(el("td", {}, v === undefined ? "" : String(v)));
      t.appendChild(tr);
    }
    setupBlend(r);
  }

  // One slider: WO, W0..W3 (0..4), the percentile, the magnification.
  const SLIDERS = [
    { id: "wO", label: "wO (opaque O)", min: 0, max: 4, step: 0.05, value: "1" },
    { id: "w0", label: "w0 (A0)", min: 0, max: 4, step: 0.05, value: "1" },
    { id: "w1", label: "w1 (A1)", min: 0, max: 4, step: 0.05, value: "1" },
    { id: "w2", label: "w2 (A2)", min: 0, max: 4, step: 0.05, value: "1" },
    { id: "w3", label: "w3 (A3)", min: 0, max: 4, step: 0.05, value: "1" },
    { id: "percentile", label: "percentile", min: 0, max: 100, step: 0.5, value: "99" },
    { id: "upscale", label: "upscale", min: 1, max: 4, step: 1, value: "2" },
  ];

  function setupBlend(r) {
    if (r.frames === undefined || FRAMES[r.frames] === undefined) {
      $("blend").hidden = true;
      blendState = null;
      return;
    }
    $("blend").hidden = false;
    const frames = parseFrames(FRAMES[r.frames]);
    blendState = { run: r, frames: frames };
    const box = $("blend-controls");
    box.textContent = "";
    const props = (r.meta && r.meta.materials) || [];
    for (const s of SLIDERS) {
      const lab = el("label");
      let text = s.label;
      const t = s.id.match(/^w([0-3])$/);
      if (t && props.length === 4) text += ", " + (PROPERTY[props[+t[1]]] || props[+t[1]]);
      lab.appendChild(el("span", {}, text));
      const input = el("input", { type: "range", id: "slider-" + s.id, min: s.min, max: s.max, step: s.step });
      input.value = s.value;
      const out = el("span", { id: "value-" + s.id }, s.value);
      input.addEventListener("input", () => { out.textContent = input.value; recompose(); });
      lab.appendChild(input);
      lab.appendChild(out);
      box.appendChild(lab);
    }
    recompose();
  }

  // The sliders' values as the strings compose's flags take (no reformatting:
  // the same decimal text parses to the same doubles in C++ and JS).
  function blendSettings() {
    const v = (id) => $("slider-" + id).value;
    return { weights: [v("wO"), v("w0"), v("w1"), v("w2"), v("w3")], percentile: v("percentile"), upscale: v("upscale") };
  }

  function recompose() {
    if (!blendState) return;
    const s = blendSettings();
    const w = { opaque: parseFloat(s.weights[0]), acc: s.weights.slice(1).map(parseFloat) };
    const t0 = performance.now();
    const img = upscale(blend(blendState.frames, w, parseFloat(s.percentile)), parseInt(s.upscale, 10));
    drawGrey($("blend-canvas"), img);
    api.composeMs = performance.now() - t0;
    api.composed = img;
    $("blend-time").textContent = "blended, magnified and drawn in " + api.composeMs.toFixed(1) + " ms";
    $("blend-command").textContent = "rbcvr compose " + blendState.run.frames_file + " --weights " + s.weights.join(",") +
      " --percentile " + s.percentile + " --upscale " + s.upscale + " -o " + blendState.run.name + ".blend.png";
  }
  api.setSlider = (id, value) => {
    const input = $("slider-" + id);
    input.value = String(value);
    input.dispatchEvent(new Event("input"));
    return input.value;
  };
  api.blendSettings = blendSettings;

  if (D.runs.length) {
    show("runs", "renders");
    const sel = $("run-select");
    D.runs.forEach((r, i) => sel.appendChild(el("option", { value: i }, r.name)));
    sel.addEventListener("change", () => selectRun(+sel.value));
    selectRun(0);
    api.selectRun = (name) => {
      const i = D.runs.findIndex((r) => r.name === name);
      if (i >= 0) { sel.value = String(i); selectRun(i); }
      return i;
    };
    if (D.runs.some((r) => r.frames !== undefined)) $("nav").appendChild(el("a", { href: "#blend" }, "re-blend"));
  }

  // ---- Sweep: PSNR against frame time --------------------------------------------
  const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"];

  function timeOf(p, model) {
    const ns = model === "rtl" ? p.rtl_ns : model === "clocked" ? p.clocked_ns : p.modeled_ns;
    return ns > 0 ? ns / 1e6 : null;
  }

  // Points of one scene that no other point of it beats in both time and PSNR.
  function paretoFront(pts) {
    const sorted = pts.slice().sort((a, b) => a.t - b.t || b.psnr - a.psnr);
    const front = [];
    let best = -Infinity;
    for (const p of sorted) if (p.psnr > best) { front.push(p); best = p.psnr; }
    return front;
  }

  let sweepPlot = null;
  const padded = (u, min, max) => {
    const span = max - min || Math.abs(max) || 1;
    return [min - 0.06 * span, max + 0.06 * span];
  };
  function drawSweep(model) {
    const S = D.sweep, box = $("sweep-chart");
    box.textContent = "";
    const pts = [];
    S.points.forEach((p, i) => {
      const t = timeOf(p, model);
      if (t !== null) pts.push({ i: i, t: t, psnr: p.psnr, scene: p.scene.name, p: p });
    });
    pts.sort((a, b) => a.t - b.t || a.i - b.i);
    const scenes = [...new Set(pts.map((q) => q.scene))];
    const xs = pts.map((q) => q.t);
    const series = [{ label: "frame time (ms)" }], data = [xs];
    const pointStyle = (color, size) => ({ show: true, size: size, stroke: color, fill: color });
    scenes.forEach((sc, k) => {
      const color = PALETTE[k % PALETTE.length];
      series.push({ label: sc, stroke: color, paths: () => null, points: pointStyle(color, 7) });
      data.push(pts.map((q) => (q.scene === sc ? q.psnr : null)));
      const front = new Set(paretoFront(pts.filter((q) => q.scene === sc)));
      series.push({ label: sc + " front", stroke: color, width: 1, dash: [4, 3], spanGaps: true, points: { show: false } });
      data.push(pts.map((q) => (front.has(q) ? q.psnr : null)));
    });
    const chosen = S.plan && S.plan.chosen;
    if (S.plan) {
      series.push({ label: "plan: " + S.plan.scene + " \u2265 " + S.plan.target_psnr + " dB", stroke: "#000", paths: () => null,
                    points: { show: true, size: 16, stroke: "#000", fill: "rgba(0,0,0,0)", width: 2 } });
      data.push(pts.map((q) => (q.p.key === chosen ? q.psnr : null)));
    }
    const width = Math.min(960, box.parentElement.clientWidth - 40);
    sweepPlot = new uPlot({ width: width, height: 420, series: series, cursor: { points: { show: false } },
      // Padded ranges: a point at the extreme would sit on the plot's edge, half
      // drawn and out of reach of the pointer.
      scales: { x: { time: false, range: padded }, y: { range: padded } },
      axes: [{ label: "frame time (ms, " + model + " model)" }, { label: "PSNR golden vs ref (dB)" }],
      legend: { live: false } }, data, box);
    sweepPlot.rbcvrPoints = pts;
    api.sweep = { plot: sweepPlot, points: pts, scenes: scenes, model: model,
      plotted: () => { let n = 0; for (let s = 1; s < data.length; s += 2) if (!S.plan || s < data.length - 1) n += data[s].filter((v) => v !== null).length; return n; },
      position: (k) => { const r = sweepPlot.over.getBoundingClientRect(); const q = pts[k];
        return { x: r.left + sweepPlot.valToPos(q.t, "x"), y: r.top + sweepPlot.valToPos(q.psnr, "y") }; } };
    // Hover and click find the nearest point in the plane (uPlot's own cursor
    // snaps by x only, which picks the wrong one among points of close times).
    const nearest = (ev) => {
      const r = sweepPlot.over.getBoundingClientRect();
      const mx = ev.clientX - r.left, my = ev.clientY - r.top;
      let best = null, bd = 15 * 15;
      for (const q of pts) {
        const dx = sweepPlot.valToPos(q.t, "x") - mx, dy = sweepPlot.valToPos(q.psnr, "y") - my;
        if (dx * dx + dy * dy <= bd) { bd = dx * dx + dy * dy; best = q; }
      }
      return best;
    };
    sweepPlot.over.addEventListener("mousemove", (ev) => {
      const q = nearest(ev);
      $("sweep-hover").textContent = q
        ? q.p.key + (q.p.key === chosen ? "  (the plan's choice)" : "") + "\nscene " + q.scene + "  PSNR " + fmt(q.psnr, 2) +
          " dB  SSIM " + fmt(q.p.ssim, 4) + "  " + fmt(q.t, 3) + " ms  hit ratio " + fmt(100 * q.p.hit_ratio, 1) +
          " %\nconfig " + JSON.stringify(q.p.config)
        : "Hover a point for its configuration; click it for its command.";
    });
    sweepPlot.over.addEventListener("click", (ev) => {
      const q = nearest(ev);
      if (q) $("sweep-command").textContent = q.p.command;
    });
  }

  if (D.sweep) {
    show("sweep", "sweep");
    const models = ["transaction", "clocked", "rtl"].filter((m) => D.sweep.points.some((p) => timeOf(p, m) !== null));
    const sel = $("sweep-model");
    for (const m of models) sel.appendChild(el("option", { value: m }, m));
    const pref = D.sweep.plan && models.includes(D.sweep.plan.ranked_by) ? D.sweep.plan.ranked_by : models[0];
    sel.value = pref;
    sel.addEventListener("change", () => drawSweep(sel.value));
    drawSweep(pref);
    $("plan-text").textContent = D.sweep.plan ? D.sweep.plan.text : "";
    $("plan-text").hidden = !D.sweep.plan;
  }

  // ---- Timeline: stacked bus kinds, one strip per VU --------------------------------
  function stacked(box, title, kinds, colors, arrays, T, height, syncKey) {
    const n = arrays[0].length;
    const xs = [], lens = [];
    for (let i = 0; i < n; ++i) {
      const start = i * T.bucket_clocks;
      lens.push(Math.max(1, Math.min(T.bucket_clocks, T.clocks - start)));
      xs.push((start * T.clock_ns) / 1e6);
    }
    // Percent of each bucket's clocks, summed bottom up; the top series is drawn
    // first so that every lower one paints over it.
    const cum = [];
    let run = new Array(n).fill(0);
    for (let k = 0; k < kinds.length; ++k) {
      run = run.map((v, i) => v + (100 * arrays[k][i]) / lens[i]);
      cum.push(run.slice());
    }
    const series = [{ label: "ms" }], data = [xs];
    for (let k = kinds.length - 1; k >= 0; --k) {
      series.push({ label: kinds[k], stroke: colors[k], fill: colors[k], width: 0, points: { show: false },
                    value: ((kk) => (u, v, si, i) => (i === null || i === undefined ? "" : arrays[kk][i] + " clk"))(k) });
      data.push(cum[k]);
    }
    const width = Math.min(960, box.parentElement.clientWidth - 40);
    const u = new uPlot({ title: title, width: width, height: height, series: series, scales: { x: { time: false }, y: { range: [0, 100] } },
      cursor: { sync: { key: syncKey } }, axes: [{ label: "time (ms)" }, { label: "% of clocks" }] }, data, box);
    return u;
  }

  if (D.timeline) {
    const T = D.timeline;
    show("timeline", "bus over time");
    const kinds = ["fill", "ray", "result", "status", "other", "idle"];
    const colors = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#dddddd"];
    const total = {};
    for (const k of kinds) total[k] = T.bus[k].reduce((a, b) => a + b, 0);
    $("timeline-info").textContent = T.clocks + " clocks at " + T.clock_ns + " ns = " + fmt((T.clocks * T.clock_ns) / 1e6, 2) +
      " ms, " + T.bus.fill.length + " buckets of " + T.bucket_clocks + " clocks; bus clocks: " +
      kinds.map((k) => k + " " + fmt((100 * total[k]) / T.clocks, 1) + " %").join(", ") + "  (" + T.source + ")";
    const charts = [stacked($("timeline-bus"), "PCI bus", kinds, colors, kinds.map((k) => T.bus[k]), T, 260, "timeline")];
    T.vu.forEach((v, i) => {
      const box = el("div", { class: "chart", id: "timeline-vu" + i });
      $("timeline-vus").appendChild(box);
      charts.push(stacked(box, "VU " + i, ["busy", "wait", "idle"], ["#2ca02c", "#ff7f0e", "#dddddd"],
                          [v.busy, v.wait, v.idle], T, 140, "timeline"));
    });
    api.timeline = charts;
  }

  // ---- Area ------------------------------------------------------------------------
  if (D.area) {
    const A = D.area;
    show("area", "area");
    $("area-info").textContent = "Budgets: " + Object.keys(A.parts).map((p) => p + " " + A.parts[p].clbs + " CLBs, " +
      A.parts[p].io + " I/O").join("; ") + "; the gate is " + 100 * A.gate + " % of the CLBs (I/O above it is a warning). " +
      "The bar's mark is the gate (" + A.source + ").";
    const t = $("area-table");
    const head = el("tr");
    for (const h of ["device", "part", "CLBs", "", "I/O", "", "status"]) head.appendChild(el("th", {}, h));
    t.appendChild(head);
    const bar = (v, budget) => {
      const b = el("div", { class: "bar" });
      const f = el("div", { class: "fill" + (v > budget ? " over-part" : v > A.gate * budget ? " over-gate" : "") });
      f.style.width = Math.min(100, (100 * v) / budget) + "%";
      const g = el("div", { class: "gate" });
      g.style.left = 100 * A.gate + "%";
      b.appendChild(f);
      b.appendChild(g);
      return b;
    };
    api.area = [];
    for (const d of A.devices) {
      const P = A.parts[d.part];
      // As rbcvr area --check: over the part or above the CLB gate fails; I/O
      // above the same fraction is a warning (docs/area.md, "Budget").
      const status = d.clb > P.clbs || d.io > P.io ? "over the part"
        : d.clb > A.gate * P.clbs ? "fits the part, above the " + 100 * A.gate + " % CLB gate"
        : d.io > A.gate * P.io ? "within the gate (I/O above " + 100 * A.gate + " %: a warning)" : "within the gate";
      const tr = el("tr", { "data-device": d.name });
      tr.appendChild(el("td", {}, d.name));
      tr.appendChild(el("td", {}, d.part));
      tr.appendChild(el("td", {}, d.clb + " / " + P.clbs + " (" + fmt((100 * d.clb) / P.clbs, 1) + " %)"));
      const c1 = el("td"); c1.appendChild(bar(d.clb, P.clbs)); tr.appendChild(c1);
      tr.appendChild(el("td", {}, d.io + " / " + P.io));
      const c2 = el("td"); c2.appendChild(bar(d.io, P.io)); tr.appendChild(c2);
      tr.appendChild(el("td", {}, status));
      t.appendChild(tr);
      api.area.push({ name: d.name, status: status });
    }
  }

  // ---- Walk-through ------------------------------------------------------------------
  if (D.walk) {
    const W = D.walk.frames;
    show("walk", "walk-through");
    const img = $("walk-img"), pos = $("walk-pos"), label = $("walk-label");
    pos.max = W.length - 1;
    const go = (k) => { pos.value = k; img.src = W[k]; label.textContent = W[k].replace(/^.*\//, "") + " (" + (k + 1) + " of " + W.length + ")"; };
    let timer = null;
    $("walk-play").addEventListener("click", () => {
      if (timer) { clearInterval(timer); timer = null; $("walk-play").textContent = "play"; return; }
      $("walk-play").textContent = "pause";
      timer = setInterval(() => go((+pos.value + 1) % W.length), 100);
    });
    pos.addEventListener("input", () => go(+pos.value));
    go(0);
    api.walk = { frames: W.length, go: go };
  }

  // ---- The source volume with NiiVue (only when rbcvr view got --volume) -----------
  // Its scripts are added here, not in index.html, so a page without a volume
  // asks for no missing file. NiiVue reads the NIfTI from memory
  // (loadFromArrayBuffer): file:// forbids the fetch its URL loader does.
  function loadScript(src) {
    return new Promise((resolve, reject) => {
      const s = el("script", { src: src });
      s.onload = resolve;
      s.onerror = () => reject(new Error("cannot load " + src));
      document.head.appendChild(s);
    });
  }

  async function showVolume() {
    const V = D.volume;
    show("volume", "volume");
    $("volume-info").textContent = V.name + ": " + V.dims.join(" x ") + " voxels (" + V.source + ")";
    await loadScript("lib/niivue.umd.js");
    await loadScript("data/volume.js");
    const bin = atob(window.RBCVR_VOLUME);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const nv = new niivue.Niivue({ backColor: [0, 0, 0, 1], show3Dcrosshair: false });
    await nv.attachToCanvas($("volume-canvas"));
    await nv.loadFromArrayBuffer(bytes.buffer, V.name);
    nv.setSliceType(nv.sliceTypeRender);
    document.querySelectorAll("#volume [data-slice]").forEach((b) => b.addEventListener("click", () =>
      nv.setSliceType(b.dataset.slice === "render" ? nv.sliceTypeRender : nv.sliceTypeMultiplanar)));
    api.volume = { dims: nv.volumes.length ? nv.volumes[0].dims.slice(1, 4) : [], niivue: nv };
  }

  if (!sections.length && !D.volume) $("empty").hidden = false;
  if (D.volume) {
    showVolume().then(() => { api.ready = true; },
                      (e) => { $("volume-info").textContent += ": " + e; api.volumeError = String(e); api.ready = true; });
  } else {
    api.ready = true;
  }
})();
