// The page of `rbcvr view` in a real browser: Debian's chromium, headless,
// driven by playwright-core (web/node_modules; no browser download). Checks,
// each able to fail:
//  - the re-blend canvas at the render's own settings equals the render's PNG,
//    and after moving the sliders equals `rbcvr compose`'s PNG for the same
//    weights, byte for byte;
//  - the sweep chart plots every line of the sweep's JSON lines, hovering
//    each point shows its key, clicking shows its command;
//  - one timeline chart for the bus and one per VU; the area rows; the
//    walk-through frames;
//  - no error on the page's console.
// Then a screenshot of the whole page.
import { createRequire } from "node:module";
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";
import { pathToFileURL } from "node:url";

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, "")] = process.argv[i + 1];
const need = ["page", "web", "render-png", "compose-png", "weights", "percentile", "upscale", "sweep", "vus", "walk-frames", "screenshot"];
for (const k of need) if (args[k] === undefined) { console.error("view_test: missing --" + k); process.exit(2); }

const require = createRequire(path.join(args.web, "package.json"));
const { chromium } = require("playwright-core");

let failures = 0;
const check = (ok, what) => {
  console.log((ok ? "ok   " : "FAIL ") + what);
  if (!ok) failures++;
};

// A grey 8-bit PNG (what stb_image_write writes for rbcvr's images), decoded
// here so the comparison does not trust the browser's decoder.
function readGreyPng(file) {
  const b = fs.readFileSync(file);
  if (b.readUInt32BE(0) !== 0x89504e47) throw new Error(file + ": not a PNG");
  let p = 8, w = 0, h = 0, depth = 0, type = 0;
  const idat = [];
  while (p < b.length) {
    const len = b.readUInt32BE(p), kind = b.toString("ascii", p + 4, p + 8), body = b.subarray(p + 8, p + 8 + len);
    if (kind === "IHDR") { w = body.readUInt32BE(0); h = body.readUInt32BE(4); depth = body[8]; type = body[9]; }
    if (kind === "IDAT") idat.push(body);
    p += 12 + len;
  }
  if (depth !== 8 || type !== 0) throw new Error(file + ": PNG is not 8-bit grey (depth " + depth + ", type " + type + ")");
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(w * h);
  for (let y = 0; y < h; ++y) {
    const f = raw[y * (w + 1)], row = raw.subarray(y * (w + 1) + 1, (y + 1) * (w + 1));
    for (let x = 0; x < w; ++x) {
      const a = x > 0 ? out[y * w + x - 1] : 0, up = y > 0 ? out[(y - 1) * w + x] : 0;
      const c = x > 0 && y > 0 ? out[(y - 1) * w + x - 1] : 0;
      let pred = 0;
      if (f === 1) pred = a;
      else if (f === 2) pred = up;
      else if (f === 3) pred = (a + up) >> 1;
      else if (f === 4) {
        const pp = a + up - c, pa = Math.abs(pp - a), pb = Math.abs(pp - up), pc = Math.abs(pp - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
      } else if (f !== 0) throw new Error(file + ": PNG filter " + f);
      out[y * w + x] = (row[x] + pred) & 255;
    }
  }
  return { width: w, height: h, data: out };
}

async function canvasGrey(page) {
  return page.evaluate(() => {
    const c = document.getElementById("blend-canvas");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const grey = [];
    let notGrey = 0;
    for (let i = 0; i < d.length; i += 4) {
      grey.push(d[i]);
      if (d[i + 1] !== d[i] || d[i + 2] !== d[i] || d[i + 3] !== 255) notGrey++;
    }
    return { width: c.width, height: c.height, data: grey, notGrey: notGrey };
  });
}

function sameImage(canvas, png, what) {
  let diff = 0, first = -1;
  if (canvas.width === png.width && canvas.height === png.height)
    for (let i = 0; i < png.data.length; ++i) if (canvas.data[i] !== png.data[i]) { if (first < 0) first = i; diff++; }
  check(canvas.width === png.width && canvas.height === png.height && diff === 0 && canvas.notGrey === 0,
        what + ": canvas " + canvas.width + "x" + canvas.height + " against PNG " + png.width + "x" + png.height +
        ", " + diff + " pixels differ" + (first >= 0 ? " (first at " + first + ": " + canvas.data[first] + " vs " + png.data[first] + ")" : ""));
}

// WebGL for NiiVue without a GPU: ANGLE on SwiftShader.
const browser = await chromium.launch({ executablePath: process.env.RBCVR_CHROMIUM || "/usr/bin/chromium",
                                        args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"] });
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(pathToFileURL(path.resolve(args.page)).href);
  await page.waitForFunction(() => window.rbcvrView && window.rbcvrView.ready === true, null, { timeout: 30000 });

  const run = await page.evaluate((n) => window.rbcvrView.selectRun(n), args.run || "spheres");
  check(run >= 0, "run " + (args.run || "spheres") + " is in the page");
  // The run's metrics show render --compare-ref's own numbers (frame
  // resolution, carried by its --stats record), as render printed them.
  if (args["render-log"]) {
    const line = fs.readFileSync(args["render-log"], "utf8").split("\n").find((l) => l.startsWith("ref composed"));
    const m = line && line.match(/PSNR\s+([0-9.]+) dB\s+SSIM ([0-9.]+)/);
    const text = await page.textContent("#run-metrics");
    check(m && text.includes("frame resolution") && text.includes("PSNR " + m[1] + " dB, SSIM " + m[2]),
          "run metrics show render's printed PSNR/SSIM (" + (m ? m[1] + " dB, " + m[2] : "no line in the log") + "): " + text);
  }
  // The re-blend at the render's settings (weights 1, percentile 99, x2) is the render's PNG.
  sameImage(await canvasGrey(page), readGreyPng(args["render-png"]), "re-blend at the render's settings = render's PNG");

  // Move the sliders to compose's settings: the first with the keyboard as a
  // user would (ArrowLeft/Right by its step), the others by value.
  const weights = args.weights.split(",");
  const start = await page.inputValue("#slider-wO");
  const steps = Math.round((parseFloat(weights[0]) - parseFloat(start)) / 0.05);
  await page.focus("#slider-wO");
  for (let i = 0; i < Math.abs(steps); ++i) await page.keyboard.press(steps > 0 ? "ArrowRight" : "ArrowLeft");
  check((await page.inputValue("#slider-wO")) === weights[0], "keyboard moved wO to " + weights[0] +
        " (it reads " + (await page.inputValue("#slider-wO")) + ")");
  const ids = ["w0", "w1", "w2", "w3"];
  for (let t = 0; t < 4; ++t) {
    const got = await page.evaluate(([id, v]) => window.rbcvrView.setSlider(id, v), [ids[t], weights[t + 1]]);
    check(got === weights[t + 1], "slider " + ids[t] + " = " + weights[t + 1] + " (reads " + got + ")");
  }
  await page.evaluate((v) => window.rbcvrView.setSlider("percentile", v), args.percentile);
  await page.evaluate((v) => window.rbcvrView.setSlider("upscale", v), args.upscale);
  sameImage(await canvasGrey(page), readGreyPng(args["compose-png"]),
            "re-blend with --weights " + args.weights + " --percentile " + args.percentile + " --upscale " + args.upscale +
            " = rbcvr compose's PNG");
  const cmd = await page.textContent("#blend-command");
  check(cmd.includes("--weights " + args.weights) && cmd.includes("--percentile " + args.percentile),
        "the page shows the compose command: " + cmd);

  // The sweep chart: every point plotted, each hoverable and clickable.
  const lines = fs.readFileSync(args.sweep, "utf8").split("\n").filter((l) => l.trim() !== "");
  const records = lines.map((l) => JSON.parse(l));
  const plotted = await page.evaluate(() => ({ n: window.rbcvrView.sweep.plotted(), pts: window.rbcvrView.sweep.points.length }));
  check(plotted.n === records.length && plotted.pts === records.length,
        "sweep chart plots " + plotted.n + " of " + records.length + " points");
  await page.locator("#sweep-chart").scrollIntoViewIfNeeded();
  let hovered = 0, clicked = 0;
  for (let k = 0; k < records.length; ++k) {
    const pos = await page.evaluate((kk) => window.rbcvrView.sweep.position(kk), k);
    const key = await page.evaluate((kk) => window.rbcvrView.sweep.points[kk].p.key, k);
    const command = await page.evaluate((kk) => window.rbcvrView.sweep.points[kk].p.command, k);
    // Points drawn on the same pixel show one of them: accept any of those.
    const same = await page.evaluate((kk) => {
      const s = window.rbcvrView.sweep, a = s.position(kk);
      return s.points.filter((q, j) => { const b = s.position(j); return Math.abs(a.x - b.x) < 1 && Math.abs(a.y - b.y) < 1; })
        .map((q) => [q.p.key, q.p.command]);
    }, k);
    await page.mouse.move(pos.x, pos.y);
    const text = await page.textContent("#sweep-hover");
    if (same.some(([kk]) => text.startsWith(kk))) hovered++;
    else console.log("  hover at point " + k + " (" + key + ") shows: " + text.split("\n")[0]);
    await page.mouse.click(pos.x, pos.y);
    const shown = await page.textContent("#sweep-command");
    if (same.some(([, c]) => c === shown)) clicked++;
    else console.log("  click at point " + k + " shows: " + shown + " expected " + command);
  }
  check(hovered === records.length, "hover shows the configuration of " + hovered + " of " + records.length + " points");
  check(clicked === records.length, "click shows the command of " + clicked + " of " + records.length + " points");
  const plan = await page.textContent("#plan-text");
  check(plan.length > 0, "the plan's choice is described: " + plan.split("\n")[0]);

  const charts = await page.evaluate(() => (window.rbcvrView.timeline || []).length);
  check(charts === 1 + parseInt(args.vus, 10), "timeline: " + charts + " charts (the bus and " + args.vus + " VUs)");
  const area = await page.evaluate(() => window.rbcvrView.area || []);
  check(area.length > 0 && area.every((d) => d.status.length > 0), "area: " + area.length + " devices with a status");
  const walk = await page.evaluate(() => (window.rbcvrView.walk || {}).frames);
  check(walk === parseInt(args["walk-frames"], 10), "walk-through: " + walk + " frames");
  await page.evaluate(() => window.rbcvrView.walk.go(1));
  const src = await page.getAttribute("#walk-img", "src");
  check(src === "walk/frame_0001.png", "walk-through shows frame 1: " + src);
  const loaded = await page.evaluate(() => [...document.images].filter((i) => !i.closest("[hidden]") && i.getAttribute("src"))
    .map((i) => [i.getAttribute("src"), i.complete && i.naturalWidth > 0]));
  await page.waitForFunction(() => [...document.images].every((i) => i.complete), null, { timeout: 10000 });
  const broken = (await page.evaluate(() => [...document.images].filter((i) => !i.closest("[hidden]") && i.getAttribute("src") && i.naturalWidth === 0)
    .map((i) => i.getAttribute("src"))));
  check(broken.length === 0 && loaded.length > 0, "every shown image loads from file:// (" + loaded.length + " images; broken: " + broken.join(" ") + ")");
  if (args["volume-dims"]) {
    const vol = await page.evaluate(() => ({ dims: window.rbcvrView.volume && window.rbcvrView.volume.dims, error: window.rbcvrView.volumeError }));
    check(vol.dims && vol.dims.join(",") === args["volume-dims"],
          "NiiVue shows the volume: dims " + (vol.dims ? vol.dims.join(",") : "none") + ", expected " + args["volume-dims"] +
          (vol.error ? " (" + vol.error + ")" : ""));
  }
  check(errors.length === 0, "no errors on the page" + (errors.length ? ": " + errors.join(" | ") : ""));

  await page.mouse.move(0, 0);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: args.screenshot, fullPage: true });
  console.log("screenshot -> " + args.screenshot);
} finally {
  await browser.close();
}
if (failures) {
  console.error("view_test: " + failures + " check(s) failed");
  process.exit(1);
}
console.log("view_test: all checks passed");
