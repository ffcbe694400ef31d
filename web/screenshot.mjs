// A screenshot of a page `rbcvr view` wrote, in Debian's chromium (headless,
// playwright-core from web/node_modules). Usage: node web/screenshot.mjs PAGE.html OUT.png
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const [page_html, out_png] = process.argv.slice(2);
if (!page_html || !out_png) {
  console.error("usage: node web/screenshot.mjs PAGE.html OUT.png");
  process.exit(2);
}
const require = createRequire(path.join(path.dirname(fileURLToPath(import.meta.url)), "package.json"));
const { chromium } = require("playwright-core");
const browser = await chromium.launch({ executablePath: process.env.RBCVR_CHROMIUM || "/usr/bin/chromium",
                                        args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"] });
try {
  const page = await browser.newPage({ viewport: { width: 1800, height: 1000 } });
  await page.goto(pathToFileURL(path.resolve(page_html)).href);
  await page.waitForFunction(() => window.rbcvrView && window.rbcvrView.ready === true, null, { timeout: 60000 });
  await page.waitForFunction(() => [...document.images].every((i) => i.complete), null, { timeout: 10000 });
  await page.waitForTimeout(500);  // NiiVue draws on the next animation frames
  await page.screenshot({ path: out_png, fullPage: true });
  console.log("screenshot -> " + out_png);
} finally {
  await browser.close();
}
