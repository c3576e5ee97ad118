// The main page and its transport: it loads, draws, simulates, reacts to the c slider and
// Space, and round-trips its URL; a shared link beyond the sliders' ranges; the plots inside
// the canvas at the classroom sizes; then real time in this browser.

import { measure, realTimeCases } from "../realtime.mjs";
import { status, simTime, sleep, waitFor, pictureStats, dragCSlider } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";

/// The first page, at 1400x900: it loads, draws and simulates; a drag on the c slider changes
/// the run live; Space pauses; the URL fragment restores c in a fresh page. With it still
/// playing, a shared link beyond the sliders and the classroom sizes; then it closes.
async function firstPage(ctx) {
  const { browser, base, shots, results, check, watch } = ctx;
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "page");
  const started = Date.now();
  await page.goto(base + "index.html");
  await waitFor("the simulation to start", async () => (await simTime(page)) > 0, 30_000);
  results.interactive_ms = Date.now() - started;
  await waitFor("1 s of simulated time", async () => (await simTime(page)) >= 1.0, 60_000);

  // The app is running: the arm, the plots and the panels are drawn.
  const shot = await page.screenshot({ path: path.join(shots, "app.png") });
  const stats = pictureStats(shot);
  results.screenshot = stats;
  check(stats.colours > 200 && stats.spread > 15, `the page looks blank: ${JSON.stringify(stats)}`);
  const loading = await page.evaluate(() => document.getElementById("loading_text")?.textContent ?? null);
  check(loading === null, `the loading/failure text is still shown: ${loading}`);

  const first = await status(page);
  check(first?.preset === "paper-friction" && first?.playing === true, `not playing paper-friction: ${JSON.stringify(first)}`);
  check(first?.runs?.length === 5, "all five controllers run");
  const t1 = await simTime(page);
  await sleep(1000);
  const t2 = await simTime(page);
  results.sim_seconds_per_second = t2 - t1;
  check(t2 > t1 + 0.1, `simulated time does not advance: ${t1} -> ${t2}`);

  // Steady error of the proposed law under friction is about F / (k c): dragging c from 20 up
  // must shrink it.
  const proposedError = async () => {
    let worst = 0;
    for (let k = 0; k < 12; k++) {
      const s = await status(page);
      const run = s.runs.find((r) => r.controller === "proposed");
      worst = Math.max(worst, Math.abs(run.last_e ?? 0));
      await sleep(80);
    }
    return worst;
  };
  await waitFor("past the start-up transient", async () => (await simTime(page)) > 2.5, 60_000);
  const before = await proposedError();
  await dragCSlider(page, first.rects.c_slider, 20, 90, 12);
  await waitFor("c to change", async () => (await status(page)).c > 60, 5_000).catch(() => {});
  const changed = await status(page);
  results.c_after_drag = changed.c;
  check(changed.c > 60, `dragging the c slider did not change c: ${changed.c}`);
  check(changed.t >= first.t, "a gain change applies live (no restart)");
  await sleep(1500);
  const after = await proposedError();
  results.proposed_steady_error = { before, after };
  check(after < 0.6 * before, `the run did not change with c: |e| ${before} -> ${after}`);
  await page.screenshot({ path: path.join(shots, "after-drag.png") });

  // Space pauses: time stops.
  await page.mouse.click(700, 450);
  await page.keyboard.press("Space");
  await sleep(300);
  const paused = await simTime(page);
  await sleep(700);
  check((await simTime(page)) === paused && (await status(page)).playing === false, "Space did not pause");
  await page.keyboard.press("Space");

  // The URL fragment carries the configuration: a fresh page restores the changed c.
  const url = page.url();
  check(url.includes("#config="), `no configuration in the URL: ${url}`);
  const fresh = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(fresh, "fresh page");
  await fresh.goto(url);
  await waitFor("the fresh page to start", async () => (await simTime(fresh)) > 0, 30_000);
  const restored = await status(fresh);
  results.c_restored = restored.c;
  check(Math.abs(restored.c - changed.c) < 1e-9, `URL round trip: c ${changed.c} came back as ${restored.c}`);
  await fresh.screenshot({ path: path.join(shots, "from-url.png") });
  await fresh.close();

  await sharedLinkBeyondTheSliders(ctx);
  await classroomSizes(ctx);

  // Alone in the browser for what follows: the first page still plays, and would share the two
  // cores.
  await page.close();
}

/// A shared link with values outside every slider's range runs exactly as written: neither
/// the fragment nor the published gains change while it plays.
async function sharedLinkBeyondTheSliders(ctx) {
  const { browser, base, results, check, watch } = ctx;
  const shared = JSON.parse(fs.readFileSync(path.resolve("tests/web/beyond-sliders.json"), "utf8"));
  const link = base + "index.html#config=" + encodeURIComponent(JSON.stringify(shared));
  const outside = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(outside, "shared link");
  await outside.goto(link);
  await waitFor("the shared link to start", async () => (await simTime(outside)) > 0, 30_000);
  const fragmentBefore = await outside.evaluate(() => window.location.hash);
  const statusBefore = await status(outside);
  await sleep(2000);
  const fragmentAfter = await outside.evaluate(() => window.location.hash);
  const statusAfter = await status(outside);
  const gains = (s) => ({ c: s.c, beta: s.beta, coulomb: s.coulomb, smc_k: s.smc_k });
  results.shared_link_gains = gains(statusAfter);
  check(fragmentAfter === fragmentBefore, "the shared link's fragment was rewritten");
  check(JSON.stringify(gains(statusBefore)) === JSON.stringify({ c: 250, beta: 2e6, coulomb: 150, smc_k: 1500 }),
        `the shared link's gains were changed on load: ${JSON.stringify(gains(statusBefore))}`);
  check(JSON.stringify(gains(statusAfter)) === JSON.stringify(gains(statusBefore)),
        `the shared link's gains changed while playing: ${JSON.stringify(gains(statusAfter))}`);
  const sharedConfig = JSON.parse(decodeURIComponent(fragmentAfter.slice("#config=".length)));
  check(JSON.stringify(sharedConfig) === JSON.stringify(shared), "the fragment no longer holds the shared configuration");
  await outside.close();
}

/// At each classroom size the plots lie inside the canvas (nothing clipped at the right or
/// bottom edge), and the page is not blank.
async function classroomSizes(ctx) {
  const { browser, base, shots, results, check, watch } = ctx;
  results.layout = {};
  for (const [width, height] of [[1280, 720], [1400, 900], [1920, 1080]]) {
    const sized = await browser.newPage({ viewport: { width, height } });
    watch(sized, `${width}x${height}`);
    await sized.goto(base + "index.html");
    await waitFor(`the ${width}x${height} page to start`, async () => (await simTime(sized)) > 0.5, 60_000);
    await sleep(500);
    const s = await status(sized);
    const shotPath = path.join(shots, `app-${width}x${height}.png`);
    const picture = pictureStats(await sized.screenshot({ path: shotPath }));
    check(picture.colours > 200, `${width}x${height} looks blank`);
    check(s.plots?.length === s.shown_plots?.length && s.plots.length >= 5,
          `${width}x${height}: ${s.plots?.length} plots published of ${JSON.stringify(s.shown_plots)}`);
    for (const plot of s.plots ?? []) {
      const [x, y, w, h] = plot.rect;
      const inside = x >= 0 && y >= 0 && x + w <= width + 0.5 && y + h <= height + 0.5 && w > 100 && h > 40;
      check(inside, `${width}x${height}: plot "${plot.title}" at ${JSON.stringify(plot.rect)} runs outside the canvas`);
    }
    const lowest = Math.max(...(s.plots ?? []).map((p) => p.rect[1] + p.rect[3]));
    results.layout[`${width}x${height}`] = { plots: s.plots?.length, lowest_plot_bottom: Math.round(lowest) };
    await sized.close();
  }
}

/// Real time in this browser (SwiftShader, no GPU): all five controllers keep 1x at both
/// classroom sizes, and the proposed law alone keeps 10x, over 5 s after a 4 s warm-up. The
/// frame rate and the frame profile are reported beside them.
async function realTimeInThePage(ctx) {
  const { browser, base, results, check } = ctx;
  results.real_time = [];
  for (const { label, url, options, least, runs } of realTimeCases(base)) {
    const r = await measure(browser, url, options);
    const gained = r.simulated_per_wall;
    results.real_time.push({ label, size: `${r.width}x${r.height}`, speed: r.speed, simulated_per_wall: +gained.toFixed(3),
                             browser_fps: +r.browser_fps.toFixed(2), profile: r.profile });
    check(r.errors.length === 0, `${label} ${r.width}x${r.height}: page errors ${r.errors.join("; ")}`);
    check(r.runs === runs, `${label}: ${r.runs} runs, not ${runs}`);
    check(gained >= least, `${label} at ${r.width}x${r.height}, ${r.speed}x: ${gained.toFixed(3)} simulated s per wall s, below ${least}`);
  }
}

export const sections = [
  { name: "firstPage", key: "first_page", run: firstPage },
  { name: "realTimeInThePage", key: "real_time", run: realTimeInThePage },
];
