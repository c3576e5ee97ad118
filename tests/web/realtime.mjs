// The real-time factor and the frame rate of the page as a user sees them: a page of the given
// size plays for a warm-up, then for a window in which it counts browser frames
// (requestAnimationFrame) and the simulated time gained against the wall clock, and reads the
// app's frame profile from the page status.
// Usage as a module: measure(browser, url, { width, height, speed, warmupMs, windowMs });
// standalone: node tests/web/realtime.mjs [dist-dir] prints the README's table.
import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

export async function measure(browser, url, { width, height, speed = 1, warmupMs = 4000, windowMs = 5000 }) {
  const page = await browser.newPage({ viewport: { width, height } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(url);
  const simTime = () => page.evaluate(() => Number(document.getElementById("the_canvas_id")?.dataset.simTime ?? "NaN"));
  const status = () => page.evaluate(() => JSON.parse(document.getElementById("the_canvas_id")?.dataset.status ?? "null"));
  const until = Date.now() + 60_000;
  while (!((await simTime()) > 0) && Date.now() < until) await sleep(50);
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
  await page.close();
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

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { chromium } = await import("playwright-core");
  const dist = path.resolve(process.argv[2] ?? "dist");
  const server = http.createServer((req, res) => {
    const file = path.join(dist, decodeURIComponent(new URL(req.url, "http://x").pathname));
    if (!file.startsWith(dist) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) { res.writeHead(404).end(); return; }
    const type = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm" }[path.extname(file)];
    res.writeHead(200, type ? { "content-type": type } : {});
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  const base = `http://127.0.0.1:${server.address().port}/index.html`;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--no-first-run"],
  });
  const proposed = JSON.parse(fs.readFileSync(path.resolve("assets/presets/paper-friction.json"), "utf8"));
  proposed.controllers = ["proposed"];
  const alone = base + "#config=" + encodeURIComponent(JSON.stringify(proposed));
  const cases = [
    ["five controllers, 1x", base, { width: 1400, height: 900 }],
    ["five controllers, 1x", base, { width: 1920, height: 1080 }],
    ["proposed alone, 10x", alone, { width: 1400, height: 900, speed: 10 }],
  ];
  // A third argument picks cases by number: "0,2".
  const picked = process.argv[3]?.split(",").map(Number);
  for (const [label, url, options] of cases.filter((_, k) => !picked || picked.includes(k))) {
    const r = await measure(browser, url, options);
    console.log(JSON.stringify({ label, ...r }));
  }
  await browser.close();
  server.close();
}
