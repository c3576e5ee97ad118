// The workbench in the page: the sweep map on the page's batch workers, timed against
// `fuzzyarm sweep` natively, and while the live runs play; the same map without workers; the
// auto-tune on a worker; a robust tuning over uncertain plants; the Robustness window.

import { status, simTime, sleep, waitFor, centre, pausedPage, clickPlace, dragCSlider } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";
import { spawnSync } from "node:child_process";

/// The same 20 x 20 map natively, `fuzzyarm sweep` on all threads (rayon), timed here so the
/// page's time is compared with it on this machine in this run.
function nativeSweepSeconds(ctx) {
  const { shots, problems, check } = ctx;
  const cli = process.env.FUZZYARM_CLI ?? path.resolve("target/release/fuzzyarm");
  if (!fs.existsSync(cli)) {
    problems.push(`no native CLI at ${cli} to time the sweep against (cargo build --release --no-default-features)`);
    return NaN;
  }
  const csv = path.join(shots, "native-sweep.csv");
  const started = Date.now();
  const run = spawnSync(cli, ["sweep", "--preset", "paper-friction", "--controller", "proposed",
    "--grid", "control.c=5..200:20", "--grid", "control.observer.beta=10..1e5:20", "--csv", csv], { encoding: "utf8" });
  const seconds = (Date.now() - started) / 1000;
  check(run.status === 0, `fuzzyarm sweep failed: ${run.stderr}`);
  const rows = fs.readFileSync(csv, "utf8").trim().split("\n").length - 1;
  check(rows === 400, `fuzzyarm sweep wrote ${rows} rows, not 400`);
  return seconds;
}

async function sweepInThePage(ctx) {
  const { browser, base, shots, check, watch } = ctx;
  // Native before and after the page's sweep: this machine's speed drifts from minute to minute.
  const nativeBefore = nativeSweepSeconds(ctx);
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "sweep");
  await page.goto(base + "index.html");
  await waitFor("the sweep page to start", async () => (await simTime(page)) > 0.5, 60_000);
  await clickPlace(page, "sweep.open");
  await waitFor("the sweep window", async () => (await status(page)).rects["sweep.start"] !== undefined, 10_000);
  const median = (values) => values.slice().sort((a, b) => a - b)[Math.floor(values.length / 2)];

  // Timed: the page paused, so the workers have every core, as the native sweep had.
  await page.keyboard.press("Space");
  await waitFor("the page to pause", async () => (await status(page)).playing === false, 5_000);
  const timedSweep = async () => {
    await clickPlace(page, "sweep.start");
    await waitFor("the sweep to start", async () => (await status(page)).sweep?.running === true, 10_000);
    // Asked once a second: the page's own clock times the sweep, and each question costs its
    // main thread and the browser a little of the cores the workers use.
    await waitFor("the paused sweep to finish", async () => (await status(page)).sweep.running === false, 600_000, 1000);
    return status(page);
  };
  let done = await timedSweep();
  // The page's workers against native threads, both on this machine in this run: at most 2x.
  // The bound from its parts: a cell costs 1.15-1.35x native in a worker (its median, 53 ms,
  // against the native sweep's mean cell, 40-46 ms), and the page's frames, its compositor and
  // the browser take up to a fifth of the two cores beside the workers: 1.35 / 0.8 = 1.7, with
  // the rest a margin for this machine's drift within a minute (the native sweep took 8.8 then
  // 12.0 s around one page sweep). A pair past 2x is timed once more, and the repeat is what
  // is asserted; both are reported.
  const nativeAfter = nativeSweepSeconds(ctx);
  const pair = (page, before, after) => ({ page, native: [before, after], mean: (before + after) / 2 });
  const timings = [pair(done.sweep.seconds, nativeBefore, nativeAfter)];
  if (timings[0].page / timings[0].mean > 2) {
    const again = await timedSweep();
    timings.push(pair(again.sweep.seconds, nativeAfter, nativeSweepSeconds(ctx)));
    done = again;
  }
  const timed = timings[timings.length - 1];
  const ratio = timed.page / timed.mean;
  // The picture for docs/performance.md: the finished map with the readout of a cell under the pointer.
  const [mx, my, mw, mh] = done.rects["sweep.map"];
  await page.mouse.move(mx + mw * 0.7, my + mh * 0.35);
  await sleep(1500);
  await page.screenshot({ path: path.join(shots, "sweep-1400x900.png") });
  check(done.sweep.done === 400 && !done.sweep.cancelled, `the sweep did not finish: ${JSON.stringify(done.sweep)}`);
  check(done.sweep.x === "control.c" && done.sweep.y === "control.observer.beta", "the map is not of (c, beta)");
  check(done.sweep.workers >= 1 && done.sweep.fallback === null,
        `the sweep did not run on the batch workers: ${done.sweep.runner} (${done.sweep.fallback})`);
  check(ratio <= 2, `the page's sweep took ${timed.page.toFixed(1)} s, ${ratio.toFixed(2)}x the native ${timed.mean.toFixed(1)} s (${JSON.stringify(timings)})`);
  // A click on the top right cell loads c = 200 and beta = 1e5 into the live runs.
  await page.mouse.click(mx + mw - mw / 40, my + mh / 40);
  await waitFor("the cell's setting to load", async () => {
    const s = await status(page);
    return s.c === 200 && s.beta === 1e5;
  }, 5_000).catch(() => {});
  const loaded = await status(page);
  check(loaded.c === 200 && loaded.beta === 1e5, `the clicked cell did not load: c ${loaded.c}, beta ${loaded.beta}`);

  // Responsive: playing, the frame rate without a sweep, then during one, a drag meanwhile.
  await page.keyboard.press("Space");
  await waitFor("the page to play", async () => (await status(page)).playing === true, 5_000);
  // The frame rate readout averages over its last seconds: past the pause first.
  await sleep(4000);
  const before = [];
  for (let k = 0; k < 3; k++) { await sleep(2000); before.push((await status(page)).profile.frames_per_second); }
  await clickPlace(page, "sweep.start");
  await waitFor("the second sweep to start", async () => (await status(page)).sweep?.running === true, 10_000);
  const samples = [];
  let dragged = null;
  for (let k = 0; k < 5; k++) {
    await sleep(2000);
    const s = await status(page);
    samples.push({ fps: s.profile.frames_per_second, rtf: s.real_time_factor, done: s.sweep.done });
    if (k === 2) {
      await dragCSlider(page, s.rects.c_slider, 20, 60, 6);
      const draggedAt = Date.now();
      await waitFor("c to change during the sweep", async () => Math.abs((await status(page)).c - 60) < 1, 5_000).catch(() => {});
      dragged = { c: (await status(page)).c, ms: Date.now() - draggedAt };
      check(Math.abs(dragged.c - 60) < 1, `dragging c during the sweep did not apply: c = ${dragged.c}`);
    }
  }
  const during = await status(page);
  check(during.sweep.running && during.sweep.done > samples[0].done, `the sweep did not go on while playing: ${JSON.stringify(during.sweep)}`);
  const fps = median(samples.map((s) => s.fps));
  const fpsBefore = median(before);
  const rtf = median(samples.map((s) => s.rtf));
  check(rtf >= 0.95, `the live runs fell to ${rtf.toFixed(3)}x real time during the sweep`);
  check(fps >= 2, `the page slowed to ${fps.toFixed(2)} frames/s during the sweep`);
  await page.close();
  return { seconds: +timed.page.toFixed(1), native_seconds: timed.native.map((t) => +t.toFixed(1)), ratio: +ratio.toFixed(2),
           timings: timings.map((t) => ({ page: +t.page.toFixed(1), native: t.native.map((n) => +n.toFixed(1)), ratio: +(t.page / t.mean).toFixed(2) })),
           runner: done.sweep.runner, median_cell_ms: done.sweep.median_cell_ms, cells: done.sweep.done,
           playing: { runner: during.sweep.runner, cells_in_10_s: during.sweep.done - samples[0].done + 0,
                      median_fps: +fps.toFixed(2), median_fps_before: +fpsBefore.toFixed(2), fps_share: +(fps / fpsBefore).toFixed(2),
                      median_real_time_factor: +rtf.toFixed(3), drag: dragged },
           lowest: done.sweep.lowest };
}

/// A browser without workers: the same sweep in the page's frames, and the window says so.
async function sweepWithoutWorkers(ctx) {
  const { browser, base, shots, check, watch } = ctx;
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "sweep without workers");
  await page.addInitScript(() => { delete window.Worker; });
  await page.goto(base + "index.html");
  await waitFor("the page without workers to start", async () => (await simTime(page)) > 0.5, 60_000);
  await clickPlace(page, "sweep.open");
  await waitFor("the sweep window", async () => (await status(page)).rects["sweep.start"] !== undefined, 10_000);
  await clickPlace(page, "sweep.start");
  await waitFor("the sweep to start", async () => (await status(page)).sweep?.running === true, 10_000);
  await waitFor("cells computed in the frames", async () => (await status(page)).sweep.done >= 10, 60_000);
  // The app's real-time factor is over about a second: the median of five, two seconds apart.
  const factors = [];
  for (let k = 0; k < 5; k++) { await sleep(2000); factors.push((await status(page)).real_time_factor); }
  const rtf = factors.slice().sort((a, b) => a - b)[2];
  const s = await status(page);
  await page.screenshot({ path: path.join(shots, "sweep-without-workers-1400x900.png") });
  check(s.sweep.workers === 0 && /worker/.test(s.sweep.fallback ?? ""),
        `without workers the sweep does not say it runs in the frames: ${s.sweep.runner} (${s.sweep.fallback})`);
  check(rtf >= 0.95, `without workers the live runs fell to ${rtf.toFixed(3)}x real time (${factors.join(", ")})`);
  await page.close();
  return { runner: s.sweep.runner, fallback: s.sweep.fallback, done: s.sweep.done, seconds: +s.sweep.seconds.toFixed(1),
           median_real_time_factor: +rtf.toFixed(3) };
}

/// Opens a workbench window by its button `open`, waits for its `start` button and clicks it,
/// then waits for the `job` to run (`running` of the status true); returns that status.
async function startInItsWindow(page, { open, start, window, job, running }) {
  await clickPlace(page, open);
  await waitFor(window, async () => (await status(page)).rects[start] !== undefined, 10_000);
  await clickPlace(page, start);
  await waitFor(`${job} to start`, async () => running(await status(page)) === true, 10_000);
  return status(page);
}

/// The auto-tune on a worker: the task (c, lambda, beta for max|e| after 2 s under
/// 850 N m, 400 runs) from a paused page.
async function tuneInThePage(ctx) {
  const { shots, check } = ctx;
  const page = await pausedPage(ctx, "tune");
  const running = await startInItsWindow(page, { open: "tune.open", start: "tune.start", window: "the tune window",
                                                  job: "the tuning", running: (s) => s.tune?.running });
  await waitFor("the tuning to finish", async () => (await status(page)).tune.running === false, 600_000);
  const done = await status(page);
  await page.screenshot({ path: path.join(shots, "tune-1400x900.png") });
  check(running.tune.runner === "1 worker" && done.tune.fallback === null,
        `the tuning did not run on a worker: ${running.tune.runner} (${done.tune.fallback})`);
  check(done.tune.error === null && done.tune.evaluations >= 150 && done.tune.best_cost < done.tune.start_cost,
        `the tuning did not improve on the start: ${JSON.stringify(done.tune)}`);
  await page.close();
  return { seconds: +done.tune.seconds.toFixed(1), runs: done.tune.evaluations, start_cost: done.tune.start_cost,
           best_cost: done.tune.best_cost, runner: running.tune.runner };
}

/// A robust tuning in the page: the Auto-tune window's defaults over uncertain plants (c,
/// lambda and beta for the worst max|e| after 2 s over 16 plants of mass scale 0.7..1.5 and
/// friction 0..60 N m, the box's corners among them, with peak |tau| <= 850 N m on each) on one
/// worker, then the start and the best checked on 64 fresh plants on the workers.
/// E2E_ROBUST_TUNE_POINTS sets the budget: 40 points here; the measurement spends the
/// command line's 400, which take minutes.
async function robustTuneInThePage(ctx) {
  const { shots, check } = ctx;
  const points = Number(process.env.E2E_ROBUST_TUNE_POINTS ?? 40);
  const page = await pausedPage(ctx, "robust tune");
  await clickPlace(page, "tune.open");
  await waitFor("the tune window", async () => (await status(page)).rects["tune.robust"] !== undefined, 10_000);
  await clickPlace(page, "tune.robust");
  await sleep(400);
  // A click on a drag value edits it as text.
  await clickPlace(page, "tune.evaluations");
  await sleep(300);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(String(points));
  await page.keyboard.press("Enter");
  await sleep(400);
  await clickPlace(page, "tune.start");
  await waitFor("the robust tuning to start", async () => (await status(page)).tune?.running === true, 10_000);
  const running = await status(page);
  await waitFor("the robust tuning to finish", async () => (await status(page)).tune.running === false,
                1_800_000, 2000);
  const done = (await status(page)).tune;
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "robust-tune-1400x900.png") });
  await page.close();
  check(running.tune.robust === true && done.max_evaluations === points,
        `not a robust tuning of ${points} points: ${JSON.stringify(done)}`);
  check(running.tune.runner === "1 worker" && done.tuned_runner === "1 worker" && done.fallback === null,
        `the tuning did not run on a worker: ${running.tune.runner}, ${done.tuned_runner} (${done.fallback})`);
  const fresh = done.fresh;
  check(done.error === null && fresh && !fresh.error && fresh.samples === 64 && fresh.seed === 2,
        `no check on 64 fresh plants of seed 2: ${JSON.stringify(done)}`);
  // Tuned for the worst of 16 plants, the best must lower the worst of 64 others too; and the
  // torque limit it held on the corners must hold on each of them (a peak grows with mass and
  // friction, so the corners bound it).
  check(fresh?.best?.worst < fresh?.start?.worst && fresh?.best?.feasible === true,
        `the tuned gains do not hold on the fresh plants: ${JSON.stringify(fresh)}`);
  return { points: done.evaluations, tuned_seconds: +done.tuned_seconds.toFixed(1),
           check_seconds: +fresh.seconds.toFixed(1), runner: running.tune.runner, check_runner: done.runner,
           start_worst: fresh.start.worst, best_worst: fresh.best.worst,
           ratio: +(fresh.start.worst / fresh.best.worst).toFixed(2),
           best_infeasible_plants: fresh.best.infeasible_plants };
}

/// The robustness window on the page's workers: the default uncertainty (mass scale 0.7..1.5,
/// friction 0..60 N m, 32 plants) for the L2 law and the proposed one, then the worst plant
/// of the L2 law loaded as the live run.
async function robustnessInThePage(ctx) {
  const { shots, check } = ctx;
  const page = await pausedPage(ctx, "robustness");
  const running = await startInItsWindow(page, { open: "robust.open", start: "robust.start", window: "the robustness window",
                                                  job: "the plants", running: (s) => s.robustness?.running });
  await waitFor("the plants to finish", async () => (await status(page)).robustness.running === false, 600_000, 1000);
  const done = (await status(page)).robustness;
  check(running.robustness.workers >= 1 && done.fallback === null,
        `the plants did not run on the batch workers: ${done.runner} (${done.fallback})`);
  check(done.error === null && done.done === done.runs && done.runs === 2 * 33,
        `not every plant ran: ${JSON.stringify(done)}`);
  const l2 = done.spreads.find((s) => s.controller === "l2")?.spread;
  // The L2 law without an observer: its steady error grows with the friction it does not
  // model, 0 to 60 N m over the plants, so the spread is wide.
  check(l2 && l2.min <= l2.p50 && l2.p95 <= l2.max && l2.max > 2 * l2.min, `the l2 spread: ${JSON.stringify(l2)}`);
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "robustness-1400x900.png") });
  const before = await status(page);
  await page.mouse.click(...centre(before.rects["robust.load.l2"]));
  await waitFor("the worst plant to load", async () => (await status(page)).coulomb !== before.coulomb, 5_000).catch(() => {});
  const loaded = await status(page);
  check(loaded.coulomb !== before.coulomb && loaded.coulomb >= 0 && loaded.coulomb <= 60,
        `the worst plant did not load: friction ${before.coulomb} -> ${loaded.coulomb}`);
  await page.close();
  return { seconds: +done.seconds.toFixed(1), runs: done.runs, runner: done.runner, l2_max_abs_e_after_2s: l2,
           loaded_friction: loaded.coulomb };
}

export const sections = [
  // The sweep map of the workbench, 20 x 20 cells of (c, beta) for the proposed law, on the
  // page's batch workers (src/app/pool.rs). Paused, every core works: the map is timed against
  // `fuzzyarm sweep` on all threads, run just before and just after it. Then playing: a core is
  // kept and each worker rests as long as its cell took, so the live runs keep real time and a
  // drag applies. Without workers (Worker deleted from the page) the frames compute it.
  { name: "sweepInThePage", key: "sweep", run: sweepInThePage },
  { name: "sweepWithoutWorkers", key: "sweep_without_workers", run: sweepWithoutWorkers },
  { name: "tuneInThePage", key: "tune", run: tuneInThePage },
  // Over uncertain plants, then checked on fresh ones.
  { name: "robustTuneInThePage", key: "robust_tune", run: robustTuneInThePage },
  // The robustness window: every plant on the workers, the worst loaded live.
  { name: "robustnessInThePage", key: "robustness", run: robustnessInThePage },
];
