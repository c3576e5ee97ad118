// Touch screens in Chromium's mobile emulation: a tablet in landscape (the wide layout), then a
// phone and a tablet in portrait (the one-column layout).

import { status, simTime, sleep, waitFor, centre, pictureStats, cOnRail } from "../lib.mjs";
import path from "node:path";

async function onATablet(ctx) {
  const { browser, base, shots, check, watch } = ctx;
  const context = await browser.newContext({ viewport: { width: 1024, height: 768 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  watch(page, "tablet");
  await page.goto(base + "index.html");
  await waitFor("the tablet page to start", async () => (await simTime(page)) > 0.5, 60_000);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", {
    type, touchPoints: points.map(([x, y], id) => ({ x, y, id })),
  });
  /// Fingers from `from` to `to` (one [x, y] per finger) in `steps` moves.
  async function gesture(from, to, steps = 8) {
    await touch("touchStart", from);
    for (let k = 1; k <= steps; k++) {
      await touch("touchMove", from.map(([x, y], i) => [x + (to[i][0] - x) * k / steps, y + (to[i][1] - y) * k / steps]));
      await sleep(40);
    }
    await touch("touchEnd", []);
    await sleep(300);
  }
  let s = await status(page);
  await page.touchscreen.tap(...centre(s.rects.play_button));
  await waitFor("a tap to pause", async () => (await status(page)).playing === false, 3_000).catch(() => {});
  const paused = (await status(page)).playing === false;
  check(paused, "a tap on Pause did not pause");
  await page.touchscreen.tap(...centre((await status(page)).rects.play_button));
  await waitFor("a tap to play", async () => (await status(page)).playing === true, 3_000).catch(() => {});
  check((await status(page)).playing === true, "a tap on Play did not play");

  const [x, y, w, h] = s.rects.c_slider;
  const railX = (value) => cOnRail(x, value);
  await gesture([[railX(20), y + h / 2]], [[railX(60), y + h / 2]]);
  const c = (await status(page)).c;
  check(c > 40, `a finger drag on the c slider did not change c: ${c}`);

  const [cx, cy] = centre((await status(page)).rects.arm_view);
  await gesture([[cx - 30, cy], [cx + 30, cy]], [[cx - 100, cy], [cx + 100, cy]]);
  const zoomed = (await status(page)).arm_view;
  check(zoomed.zoom > 1.5, `a pinch did not zoom the arm view: ${zoomed.zoom}`);
  await gesture([[cx, cy]], [[cx + 80, cy + 40]]);
  const panned = (await status(page)).arm_view;
  check(panned.centre[0] < zoomed.centre[0] && panned.centre[1] > zoomed.centre[1],
        `a finger drag did not pan the arm view: ${JSON.stringify(zoomed.centre)} -> ${JSON.stringify(panned.centre)}`);
  await page.screenshot({ path: path.join(shots, "touch-1024x768.png") });
  await context.close();
  return { paused, c, zoom: +zoomed.zoom.toFixed(3), centre: panned.centre.map((v) => +v.toFixed(4)) };
}

/// A phone (390x844, dpr 3) and a tablet in portrait (768x1024, dpr 2), touch, in Chromium's
/// mobile emulation: one column under a compact bar; every plot at the full width inside the
/// viewport once scrolled to; targets of 40 px; a swipe scrolls the views; the Controls sheet
/// opens and a slider follows a finger; on the phone, a window from the Menu and a lesson
/// walked to its goal.
async function onAPhone(ctx) {
  const { browser, base, shots, check, watch } = ctx;
  const out = {};
  for (const [width, height, scale] of [[390, 844, 3], [768, 1024, 2]]) {
    const label = `${width}x${height}`;
    const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: scale, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    watch(page, label);
    await page.goto(base + "index.html");
    await waitFor(`the ${label} page to start`, async () => (await simTime(page)) > 0.5, 60_000);
    await sleep(500);
    const cdp = await context.newCDPSession(page);
    const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    // Each move waits for the page's next frame (a fifth of a second on a software-rendered
    // phone): five moves make a swipe, as ten did, in half the time.
    async function swipe(from, to, steps = 5) {
      await touch("touchStart", [from]);
      for (let k = 1; k <= steps; k++) {
        await touch("touchMove", [[from[0] + (to[0] - from[0]) * k / steps, from[1] + (to[1] - from[1]) * k / steps]]);
        await sleep(30);
      }
      await touch("touchEnd", []);
      await sleep(400);
    }
    /// Scrolls the open sheet by swipes (at its right, clear of the sliders) until `name` is
    /// wholly above the bottom bar, as a finger would.
    const reveal = async (name) => {
      for (let k = 0; k < 10; k++) {
        const st = await status(page);
        const rect = st.rects[name];
        const floor = st.rects["sheet.Controls"][1];
        const ceiling = st.rects["sheet.close"][1] + st.rects["sheet.close"][3];
        if (rect && rect[1] + rect[3] <= floor && rect[1] >= ceiling) return;
        // Below the fold the finger pushes up; above it (scrolled past), down.
        const [from, to] = !rect || rect[1] >= ceiling ? [floor - 40, floor - 200] : [ceiling + 40, ceiling + 200];
        await swipe([width - 30, from], [width - 30, to]);
      }
    };
    /// The place of `name` once it has stopped moving (a swiped sheet glides on a while).
    const settled = async (name) => {
      let last = null;
      for (let k = 0; k < 40; k++) {
        const rect = (await status(page)).rects[name];
        if (rect && last && JSON.stringify(rect) === JSON.stringify(last)) return rect;
        last = rect;
        await sleep(150);
      }
      return last;
    };
    const tap = async (name) => {
      if (/^(lesson\.|lessons_menu\.)|\.open$|^c_slider$/.test(name)) await reveal(name);
      const rect = await settled(name);
      if (!check(rect, `${label}: no ${name} to tap`)) return;
      await page.touchscreen.tap(...centre(rect));
      await sleep(400);
    };
    let s = await status(page);
    check(s.narrow === true, `${label}: not the one-column layout`);
    const shot = pictureStats(await page.screenshot({ path: path.join(shots, `phone-${label}.png`) }));
    check(shot.colours > 150, `${label} looks blank`);
    for (const name of ["play_button", "reset_button", "menu", "sheet.Controls", "sheet.Lesson"]) {
      const [x, y, w, h] = s.rects[name] ?? [NaN, NaN, NaN, NaN];
      check(x >= 0 && x + w <= width + 0.5 && y >= 0 && y + h <= height + 0.5, `${label}: ${name} at ${JSON.stringify(s.rects[name])} is off screen`);
      check(h >= 39.5 && w >= 39.5, `${label}: ${name} is ${w.toFixed(0)}x${h.toFixed(0)}, too small for a finger`);
    }
    const arm = s.rects.arm_view;
    check(arm[0] >= 0 && arm[0] + arm[2] <= width + 0.5 && arm[2] > 0.9 * width - 30, `${label}: the arm view at ${JSON.stringify(arm)} is not the full width`);
    // Every plot at the full width, never past the right edge, shorter than the screen.
    check(s.plots.length === s.shown_plots.length && s.plots.length >= 5, `${label}: ${s.plots.length} plots of ${s.shown_plots.length}`);
    for (const plot of s.plots) {
      const [x, , w, h] = plot.rect;
      check(x >= 0 && x + w <= width + 0.5 && w > 0.8 * width - 40 && h > 100 && h < height / 2,
            `${label}: plot "${plot.title}" at ${JSON.stringify(plot.rect)} is not at the full width`);
    }
    // A swipe over a plot scrolls the column (a plot scrubs only on a tap), until the last
    // plot lies wholly inside the viewport.
    const lowest = (st) => Math.max(...st.plots.map((p) => p.rect[1] + p.rect[3]));
    const bottom = lowest(s);
    const tabs = s.rects["sheet.Controls"][1];
    for (let k = 0; k < 8 && lowest(await status(page)) > tabs; k++) {
      await swipe([width / 2, tabs - 60], [width / 2, 120]);
    }
    s = await status(page);
    check(lowest(s) < bottom - 200, `${label}: a swipe did not scroll the views (${bottom} -> ${lowest(s)})`);
    check(s.scrub === undefined || s.scrub === null, `${label}: the swipe scrubbed`);
    const last = s.plots.reduce((a, b) => (a.rect[1] > b.rect[1] ? a : b));
    const [, ly, , lh] = last.rect;
    check(ly >= 0 && ly + lh <= tabs + 0.5, `${label}: scrolled down, the last plot "${last.title}" at ${JSON.stringify(last.rect)} is not inside the viewport`);
    await page.screenshot({ path: path.join(shots, `phone-${label}-scrolled.png`) });
    // The Controls sheet: a slider dragged by a finger.
    await tap("sheet.Controls");
    await waitFor(`${label}: the Controls sheet`, async () => (await status(page)).sheet === "Controls" && (await status(page)).rects.c_slider, 5_000);
    await reveal("c_slider");
    s = await status(page);
    const c0 = s.c;
    const [x, y, w, h] = s.rects.c_slider;
    check(x + w <= width + 0.5 && h >= 39.5, `${label}: the c slider at ${JSON.stringify(s.rects.c_slider)}`);
    await swipe([x + 20, y + h / 2], [cOnRail(x, 150, 170), y + h / 2]);
    const c1 = (await status(page)).c;
    check(c1 > c0 + 10, `${label}: a finger drag on the c slider moved c from ${c0} to ${c1}`);
    await page.screenshot({ path: path.join(shots, `phone-${label}-controls.png`) });
    await tap("sheet.close");
    await waitFor(`${label}: Hide to close the sheet`, async () => (await status(page)).sheet === null, 5_000);
    // The phone goes on to a window and a lesson; the tablet's sheets are the phone's.
    if (width > 400) {
      out[label] = { plots: s.plots.length, scrolled_by: Math.round(bottom - lowest(s)), c: [c0, +c1.toFixed(2)] };
      await context.close();
      continue;
    }
    // A workbench window from the Menu's sheet, within the screen.
    await tap("menu");
    await waitFor(`${label}: the menu`, async () => (await status(page)).sheet === "Menu", 5_000);
    await tap("sweep.open");
    await waitFor(`${label}: the sweep window`, async () => (await status(page)).rects["sweep.start"] !== undefined, 5_000);
    const start = (await status(page)).rects["sweep.start"];
    check(start[0] >= 0 && start[0] + start[2] <= width + 0.5 && start[3] >= 39.5, `${label}: Compute map at ${JSON.stringify(start)}`);
    await page.screenshot({ path: path.join(shots, `phone-${label}-sweep.png`) });
    // A sheet takes a window's place: the window would cover it.
    await tap("menu");
    await waitFor(`${label}: the sweep window to close`, async () => (await status(page)).rects["sweep.start"] === undefined, 5_000);
    await tap("menu");
    // A lesson from the menu, walked to its goal in the lesson sheet.
    await tap("menu");
    await waitFor(`${label}: the menu`, async () => (await status(page)).sheet === "Menu", 5_000);
    await tap("lessons_menu.chattering");
    await waitFor(`${label}: the lesson`, async () => (await status(page))?.lesson?.name === "chattering", 10_000);
    check((await status(page)).sheet === "Lesson", `${label}: the lesson's sheet did not open`);
    const steps = (await status(page)).lesson.steps;
    for (let k = 1; k < steps; k++) {
      await tap("lesson.next");
      await waitFor(`${label}: step ${k + 1}`, async () => (await status(page)).lesson.step === k + 1, 10_000);
    }
    // Show me applies the solution: the configuration in the link changes.
    const unsolved = await page.evaluate(() => window.location.hash);
    await tap("lesson.show_me");
    await waitFor(`${label}: Show me`, async () => (await page.evaluate(() => window.location.hash)) !== unsolved, 10_000);
    await tap("lesson.run_to_end");
    await waitFor(`${label}: the goal judged`, async () => (await status(page)).lesson.goal !== "waiting", 120_000);
    s = await status(page);
    check(s.lesson.goal === "met", `${label}: Show me and Run to end left the goal ${s.lesson.goal}`);
    await page.screenshot({ path: path.join(shots, `phone-${label}-lesson.png`) });
    out[label] = { plots: s.plots.length, scrolled_by: Math.round(bottom - lowest(s)), c: [c0, +c1.toFixed(2)], goal: s.lesson.goal };
    await context.close();
  }
  return out;
}

export const sections = [
  // A tablet: Chromium's mobile emulation with touch events at 1024x768. A tap on the
  // transport, a finger drag on a slider, a pinch and a one-finger drag in the arm view.
  { name: "onATablet", key: "touch", run: onATablet },
  // A phone and a tablet in portrait: the one-column layout, scrolled, a slider and a lesson
  // by touch.
  { name: "onAPhone", key: "phone", run: onAPhone },
];
