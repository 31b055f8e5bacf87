// Drives the built page (web/dist) in headless Chromium on SwiftShader's WebGPU: renders a
// scene and takes the frame out through the page's readback, edits a parameter in the
// overlay as a user would and takes the frame again, selects a light in the overlay's light
// list (--select K), drags the canvas (--drag PIXELS, with --shift 1 to move the selected
// light), moves the time-of-day slider (--hours H, where the scene's medium is an
// atmosphere), optionally measures the frame rate and
// the pass timings, and opens a page that must stop with an error (--broken QUERY: a graph
// needing a feature the adapter lacks, a malformed option). Writes what it
// saw into --out (raw RGBA frames, summary.json); tests/web_browser.rs asserts on them.
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { readFile, writeFile, mkdir } from "node:fs/promises";
import { extname, join, normalize } from "node:path";

const args = options(process.argv.slice(2));
const dist = args.dist ?? "web/dist";
const out = args.out ?? "out/browser";
const frames = Number(args.frames ?? 4);
const timeoutMs = Number(args.timeout ?? 180) * 1000;

/** `--name value` pairs. */
function options(list) {
  const found = {};
  for (let i = 0; i < list.length; i += 2) {
    if (!list[i].startsWith("--") || list[i + 1] === undefined) {
      throw new Error(`expected --name value pairs, got ${list[i]}`);
    }
    found[list[i].slice(2)] = list[i + 1];
  }
  return found;
}

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".css": "text/css" };

/** A static server over `root` on a free port. */
async function serve(root) {
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname));
    const file = join(root, path === "/" ? "index.html" : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" });
      res.end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  return server;
}

/** Chromium with WebGPU on SwiftShader, and nothing that reaches the network. */
function launch() {
  return chromium.launch({
    executablePath: process.env.EPIGRAPH_CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: [
      "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync",
      "--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader",
      "--use-webgpu-adapter=swiftshader", "--use-angle=swiftshader",
    ],
  });
}

/** A page whose console errors and uncaught exceptions are collected. */
async function open(browser, base, query) {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 } });
  const errors = [];
  page.on("console", (m) => m.type() === "error" && errors.push(`console.error: ${m.text()}`));
  page.on("pageerror", (e) => errors.push(`uncaught: ${e.message}`));
  await page.goto(`${base}/?${query}`);
  await page.waitForFunction(() => window.epigraph && window.epigraph.state !== "starting", null, { timeout: timeoutMs });
  return { page, errors };
}

/** Waits for `count` more presented frames, then for the readback of the last one. */
async function frameAfter(page, count) {
  const start = await page.evaluate(() => window.epigraph.frames());
  await page.waitForFunction((n) => window.epigraph.frames() >= n || window.epigraph.state === "failed", start + count, { timeout: timeoutMs });
  const state = await page.evaluate(() => window.epigraph.state);
  if (state === "failed") return null;
  return page.evaluate(() => window.epigraph.readFrame());
}

async function main() {
  await mkdir(out, { recursive: true });
  const server = await serve(dist);
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await launch();
  const summary = { browser: browser.version() };
  try {
    const query = args.query ?? "scene=spot_colonnade&profile=lavapipe&size=160x90";
    const { page, errors } = await open(browser, base, query);
    summary.state = await page.evaluate(() => window.epigraph.state);
    summary.error = await page.evaluate(() => window.epigraph.error);
    summary.status = await page.textContent("#status");
    // The parameters as shown: the facts' lines, the groups' titles, the boxes' names.
    summary.facts = await page.$$eval("#params .facts", (lines) => lines.map((l) => l.textContent));
    summary.groups = await page.$$eval("#params details.group > summary", (s) =>
      s.map((t) => t.textContent),
    );
    summary.boxes = await page.$$eval("#params input[type=number]", (b) =>
      b.map((i) => i.dataset.param),
    );
    const first = await frameAfter(page, frames);
    if (first) {
      await writeFile(join(out, "frame.rgba"), Buffer.from(first.rgba, "base64"));
      summary.size = [first.width, first.height];
    }
    if (first && args.edit) {
      // As a user would: type the value into the parameter's box and leave it.
      const [name, value] = args.edit.split("=");
      const box = page.locator(`input[type=number][data-param="${name}"]`);
      await box.fill(value);
      await box.press("Tab");
      const edited = await frameAfter(page, frames);
      if (edited) await writeFile(join(out, "edited.rgba"), Buffer.from(edited.rgba, "base64"));
      summary.edited_box = await page.locator(`input[type=number][data-param="${name}"]`).inputValue();
    }
    if (first && args.pick) {
      // As a user would: choose in a picker (scene, variant or profile).
      const [id, value] = args.pick.split("=");
      await page.selectOption(`select#${id}`, value);
      const picked = await frameAfter(page, frames);
      if (picked) await writeFile(join(out, "picked.rgba"), Buffer.from(picked.rgba, "base64"));
      summary.picked = await page.locator(`select#${id}`).inputValue();
    }
    if (first && args.hours) {
      // As a user would: move the sky's slider to the hour.
      summary.sky_shown = !(await page.locator("#sky").isHidden());
      await page.locator("#time-of-day").fill(args.hours);
      const moved = await frameAfter(page, frames);
      if (moved) await writeFile(join(out, "hours.rgba"), Buffer.from(moved.rgba, "base64"));
      summary.hours_shown = await page.textContent("#time-of-day-hours");
    }
    if (first && args.select) {
      // As a user would: click the light's row in the overlay's light list.
      await page.click(`#lights button[data-light="${args.select}"]`);
      summary.selected = await page.$$eval("#lights button.selected", (rows) =>
        rows.map((r) => r.dataset.light),
      );
    }
    if (first && args.drag) {
      // As a user would: drag across the canvas with the left button to look aside, or with
      // shift held (--shift) to move the light.
      const box = await page.locator("canvas#frame").boundingBox();
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      summary.light_before = await page.evaluate(() => window.epigraph.light());
      summary.lights_before = await page.evaluate(() => window.epigraph.lights());
      if (args.shift) await page.keyboard.down("Shift");
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + Number(args.drag), y, { steps: 4 });
      await page.mouse.up();
      if (args.shift) await page.keyboard.up("Shift");
      summary.light_after = await page.evaluate(() => window.epigraph.light());
      summary.lights_after = await page.evaluate(() => window.epigraph.lights());
      const dragged = await frameAfter(page, frames);
      if (dragged) await writeFile(join(out, "dragged.rgba"), Buffer.from(dragged.rgba, "base64"));
    }
    if (args.seconds) {
      // Frame rate and medians of the pass timestamps after a warm-up, on SwiftShader.
      await page.waitForTimeout(1500);
      const before = await page.evaluate(() => [window.epigraph.frames(), performance.now()]);
      await page.waitForTimeout(Number(args.seconds) * 1000);
      const after = await page.evaluate(() => [window.epigraph.frames(), performance.now()]);
      summary.fps = ((after[0] - before[0]) * 1000) / (after[1] - before[1]);
      summary.timings = await page.evaluate(() => window.epigraph.timings());
    }
    if (args.screenshot) {
      await page.waitForTimeout(1200);
      await page.screenshot({ path: args.screenshot, fullPage: true });
    }
    summary.errors = errors;
    summary.final_state = await page.evaluate(() => window.epigraph.state);
    await page.close();

    if (args.broken) {
      // A page that must stop with an error: shown on the page and in the console.
      const broken = await open(browser, base, args.broken);
      summary.broken = {
        state: await broken.page.evaluate(() => window.epigraph.state),
        shown: await broken.page.locator("#error").isVisible(),
        text: await broken.page.textContent("#error"),
        errors: broken.errors,
      };
      await broken.page.close();
    }
  } finally {
    await browser.close();
    server.close();
  }
  await writeFile(join(out, "summary.json"), JSON.stringify(summary, null, 2));
  console.log(JSON.stringify(summary));
}

main().catch((e) => {
  console.error(e.stack ?? String(e));
  process.exit(1);
});
