// What the browser test's sections share (tests/web/e2e.mjs runs them, tests/web/sections/
// holds them): the run's context, the app's status and simulated time as the page publishes
// them, waiting, the places the app publishes, and pictures.
import { PNG } from "pngjs";
import fs from "node:fs";
import path from "node:path";

/// The state every section is given, and the state that flows from one section to the next:
/// the browser, the site of dist/ at `base`, dist/ itself, the screenshots' folder `shots`, the
/// problems found so far (any fails the test), the results printed at the end, and `check` and
/// `watch`, which add to the problems.
export function testContext({ browser, base, dist, shots }) {
  const problems = [];
  const results = {};
  /// Fails the test on `page`'s console errors, panics, page errors, failed requests and HTTP
  /// errors, each named by `label`.
  function watch(page, label) {
    page.on("console", (m) => {
      if (m.type() === "error") problems.push(`${label} console error: ${m.text()}`);
      if (/panicked/i.test(m.text())) problems.push(`${label} panic: ${m.text()}`);
    });
    page.on("pageerror", (e) => problems.push(`${label} page error: ${e.message}`));
    page.on("requestfailed", (r) => problems.push(`${label} request failed: ${r.url()} ${r.failure()?.errorText}`));
    page.on("response", (r) => { if (r.status() >= 400) problems.push(`${label} HTTP ${r.status()}: ${r.url()}`); });
  }
  function check(condition, message) { if (!condition) problems.push(message); return condition; }
  return { browser, base, dist, shots, problems, results, check, watch };
}

export const status = (page) => page.evaluate(() => JSON.parse(document.getElementById("the_canvas_id").dataset.status ?? "null"));
export const simTime = (page) => page.evaluate(() => Number(document.getElementById("the_canvas_id").dataset.simTime ?? "NaN"));
export const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
export async function waitFor(what, predicate, timeoutMs, pollMs = 50) {
  const until = Date.now() + timeoutMs;
  while (Date.now() < until) { if (await predicate()) return; await sleep(pollMs); }
  throw new Error(`timed out waiting for ${what}`);
}
/// The middle of a published place `[x, y, w, h]`.
export const centre = (r) => [r[0] + r[2] / 2, r[1] + r[3] / 2];

/// Where the c slider's rail, from the slider's left edge `x`, puts `value`: egui's rail is the
/// widget's first `rail` points (slider_width: 100, 170 on a touch screen), inset by the handle's
/// radius (6); c spans 1..200 on a log scale, its row of the parameter table (`fuzzyarm
/// parameters`).
export const cOnRail = (x, value, rail = 100) => x + 6 + Math.log10(value) / Math.log10(200) * (rail - 12);
/// Drags the c slider published at `[x, y, w, h]` with the mouse from `from` to `to` in
/// `steps` moves, along the middle of its rail.
export async function dragCSlider(page, [x, y, , h], from, to, steps) {
  await page.mouse.move(cOnRail(x, from), y + h / 2);
  await page.mouse.down();
  await page.mouse.move(cOnRail(x, to), y + h / 2, { steps });
  await page.mouse.up();
}
/// Clicks the middle of the place `name` the app on `page` publishes.
export async function clickPlace(page, name) {
  await page.mouse.click(...centre((await status(page)).rects[name]));
}
/// A page of the app at 1400x900, once it simulates, paused (the workbench's batches get every
/// core), its problems watched under `label`.
export async function pausedPage({ browser, base, watch }, label) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, label);
  await page.goto(base + "index.html");
  await waitFor(`the ${label} page to start`, async () => (await simTime(page)) > 0.5, 60_000);
  await page.keyboard.press("Space");
  return page;
}
/// The status of the app in `frame` (an iframe's page), or null before it publishes one.
export const frameStatus = (frame) => frame.evaluate(() => JSON.parse(document.getElementById("the_canvas_id")?.dataset.status ?? "null")).catch(() => null);
/// Clicks the middle of the place `name` of the app in `frame`, in the page's coordinates.
export async function clickInFrame(page, frame, name) {
  const box = await (await frame.frameElement()).boundingBox();
  const [x, y] = centre((await frameStatus(frame)).rects[name]);
  await page.mouse.click(box.x + x, box.y + y);
}

/// Fraction of distinct colours and luminance spread of a screenshot: a blank page has ~1 colour.
export function pictureStats(buffer) {
  const png = PNG.sync.read(buffer);
  const colours = new Set();
  let sum = 0, sumSq = 0, n = 0;
  for (let y = 0; y < png.height; y += 4) for (let x = 0; x < png.width; x += 4) {
    const i = (y * png.width + x) * 4;
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    colours.add((r << 16) | (g << 8) | b);
    const l = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += l; sumSq += l * l; n++;
  }
  const mean = sum / n;
  return { colours: colours.size, spread: Math.sqrt(Math.max(sumSq / n - mean * mean, 0)) };
}

/// The share of two same-sized pictures' pixels (one in 16) that differ by more than 24 in a
/// channel.
export function pictureDifference(a, b) {
  const [p, q] = [PNG.sync.read(a), PNG.sync.read(b)];
  let differ = 0, n = 0;
  for (let y = 0; y < p.height; y += 4) for (let x = 0; x < p.width; x += 4) {
    const i = (y * p.width + x) * 4;
    if ([0, 1, 2].some((c) => Math.abs(p.data[i + c] - q.data[i + c]) > 24)) differ++;
    n++;
  }
  return differ / n;
}

/// Saves a picture through the Save PNG menu's `entry`: the browser downloads it; checks it is
/// a PNG of many colours and returns its size.
export async function downloadPicture({ shots, check }, page, entry, saveAs) {
  const rectOf = async (label) => (await status(page)).rects[`export.${label}`];
  await page.mouse.click(...centre(await rectOf("menu")));
  await waitFor("the Save PNG menu", async () => (await rectOf(entry)) !== undefined, 5_000);
  const [download] = await Promise.all([
    page.waitForEvent("download", { timeout: 30_000 }),
    page.mouse.click(...centre(await rectOf(entry))),
  ]);
  const file = path.join(shots, saveAs);
  await download.saveAs(file);
  const bytes = fs.readFileSync(file);
  const png = PNG.sync.read(bytes);
  const picture = pictureStats(bytes);
  check(picture.colours > 30, `the downloaded ${entry} looks blank: ${JSON.stringify(picture)}`);
  check(download.suggestedFilename().endsWith(".png"), `the download is named ${download.suggestedFilename()}`);
  return { file: download.suggestedFilename(), size: [png.width, png.height], colours: picture.colours };
}

/// Drops files (name and text or bytes) on the canvas together.
export async function dropFiles(page, files) {
  const encoded = files.map(([name, data]) => [name, Buffer.from(data).toString("base64")]);
  await page.evaluate((encoded) => {
    const canvas = document.getElementById("the_canvas_id");
    const data = new DataTransfer();
    for (const [name, base64] of encoded) {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      data.items.add(new File([bytes], name));
    }
    for (const type of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
  }, encoded);
}
