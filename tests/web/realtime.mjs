// The real-time factor and the frame rate of the page as a user sees them: a page of the given
// size plays for a warm-up, then for a window in which it counts browser frames
// (requestAnimationFrame) and the simulated time gained against the wall clock, and reads the
// app's frame profile from the page status.
// Usage as a module: measure(browser, url, { width, height, speed, warmupMs, windowMs, device,
// prepare(page, status) });
// standalone: node tests/web/realtime.mjs [dist-dir] prints the table of docs/performance.md.
import { launchChromium, serveDist } from "./serve.mjs";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

export async function measure(browser, url, { width, height, speed = 1, warmupMs = 4000, windowMs = 5000, device, prepare }) {
  // A device ({ deviceScaleFactor, isMobile, hasTouch }): Chromium's mobile emulation.
  const context = await browser.newContext({ viewport: { width, height }, ...(device ?? {}) });
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(url);
  const simTime = () => page.evaluate(() => Number(document.getElementById("the_canvas_id")?.dataset.simTime ?? "NaN"));
  const status = () => page.evaluate(() => JSON.parse(document.getElementById("the_canvas_id")?.dataset.status ?? "null"));
  const until = Date.now() + 60_000;
  while (!((await simTime()) > 0) && Date.now() < until) await sleep(50);
  // What the page is to show before it is timed (a robot's meshes, a toggle).
  if (prepare) await prepare(page, status);
  if (speed !== 1) {
    // ] doubles the speed, from 1x: 2, 4, 8, then the 10x limit. A key press can land before
    // the canvas has the focus, so press until the page reports the speed.
    await page.mouse.click(width / 2, height / 2);
    for (let k = 0; k < 12 && ((await status())?.speed ?? 1) < speed; k++) {
      await page.keyboard.press("BracketRight");
      await sleep(150);
    }
  }
  await sleep(warmupMs);
  await page.evaluate(() => {
    window.__frames = 0;
    const tick = () => { window.__frames++; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  // Simulated time is published about 10 times a second: take the first and last change
  // inside the window, each with the wall time it was seen.
  const seen = [];
  const started = Date.now();
  let last = NaN;
  while (Date.now() - started < windowMs) {
    const t = await simTime();
    if (t !== last) { seen.push([performance.now(), t]); last = t; }
    await sleep(20);
  }
  const frames = await page.evaluate(() => window.__frames);
  const wall = (Date.now() - started) / 1000;
  const s = await status();
  await context.close();
  const [w0, t0] = seen[0] ?? [0, 0];
  const [w1, t1] = seen[seen.length - 1] ?? [0, 0];
  return {
    width, height, speed: s?.speed,
    real_time_factor: (t1 - t0) / ((w1 - w0) / 1000) / (s?.speed ?? 1),
    simulated_per_wall: (t1 - t0) / ((w1 - w0) / 1000),
    browser_fps: frames / wall,
    runs: s?.runs?.length,
    profile: s?.profile,
    errors,
  };
}

/// The pages the real-time targets are stated for, each with the least simulated seconds per
/// wall second it must keep and the runs it shows: all five controllers at 1x at two classroom sizes, and the
/// proposed law alone at 10x. `base` is the served dist/ ending in "/".
export function realTimeCases(base) {
  const alone = JSON.parse(fs.readFileSync(path.resolve("assets/presets/paper-friction.json"), "utf8"));
  alone.controllers = ["proposed"];
  const page = base + "index.html";
  return [
    { label: "five controllers, 1x", url: page, options: { width: 1400, height: 900 }, least: 0.97, runs: 5 },
    { label: "five controllers, 1x", url: page, options: { width: 1920, height: 1080 }, least: 0.97, runs: 5 },
    // A phone and a tablet in portrait (touch, their pixel ratios): the one-column layout.
    { label: "five controllers, 1x, phone", url: page, options: { width: 390, height: 844, device: { deviceScaleFactor: 3, isMobile: true, hasTouch: true } }, least: 0.97, runs: 5 },
    { label: "five controllers, 1x, tablet", url: page, options: { width: 768, height: 1024, device: { deviceScaleFactor: 2, isMobile: true, hasTouch: true } }, least: 0.97, runs: 5 },
    { label: "proposed alone, 10x", url: page + "#config=" + encodeURIComponent(JSON.stringify(alone)),
      options: { width: 1400, height: 900, speed: 10 }, least: 9.5, runs: 1 },
  ];
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { chromium } = await import("playwright-core");
  const { base, close } = await serveDist(process.argv[2] ?? "dist");
  const browser = await launchChromium(chromium);
  // A third argument picks cases by number: "0,2".
  const picked = process.argv[3]?.split(",").map(Number);
  for (const { label, url, options } of realTimeCases(base).filter((_, k) => !picked || picked.includes(k))) {
    const r = await measure(browser, url, options);
    console.log(JSON.stringify({ label, ...r }));
  }
  await browser.close();
  close();
}
