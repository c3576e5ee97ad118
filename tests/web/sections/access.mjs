// Accessibility: the page's mirror of egui's accessibility tree (src/app/access), used as a
// screen reader uses it, through roles and names (Playwright's getByRole) and the keyboard;
// and axe-core's WCAG 2.1 A and AA rules on the page, on a lesson and on the phone layout.

import { status, simTime, sleep, waitFor } from "../lib.mjs";
import { createRequire } from "node:module";
import path from "node:path";
import { PNG } from "pngjs";

const require = createRequire(import.meta.url);
const axeSource = require.resolve("axe-core/axe.min.js");
const WCAG_A_AA = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"];

/// axe-core's WCAG 2.1 A and AA violations on the page as it stands, each with its rule, its
/// impact, how many elements and the first few of them.
export async function axeViolations(page) {
  await page.addScriptTag({ path: axeSource });
  return page.evaluate(async (tags) => {
    const result = await window.axe.run(document, { runOnly: { type: "tag", values: tags } });
    return result.violations.map((v) => ({
      id: v.id,
      impact: v.impact,
      elements: v.nodes.length,
      first: v.nodes.slice(0, 4).map((n) => `${n.target.join(" ")}: ${n.failureSummary?.split("\n")[1] ?? ""}`),
    }));
  }, WCAG_A_AA);
}

/// The overlay's own account: how many nodes it mirrors and what a frame's sync costs.
const mirrorStats = (page) =>
  page.evaluate(() => JSON.parse(document.getElementById("fuzzyarm-a11y")?.dataset.stats ?? "null"));

/// A page at `url` (1400x900 unless `viewport` says), watched as `label`, once it simulates
/// (`started` s of simulated time within `within` ms) and the mirror has given its first
/// account; `before` runs on it before it loads.
async function mirroredPage({ browser, base, watch }, label, url, { viewport = { width: 1400, height: 900 }, before, started = 0.3, within = 60_000 } = {}) {
  const page = await browser.newPage({ viewport });
  watch(page, label);
  if (before) await before(page);
  await page.goto(base + url);
  await waitFor(`the ${label} page to simulate`, async () => (await simTime(page)) > started, within);
  await waitFor(`the ${label} page's mirror`, async () => (await mirrorStats(page)) !== null, 10_000);
  return page;
}

/// Whether the browser's focus is in the overlay, and on which element (its id and name).
const focused = (page) =>
  page.evaluate(() => {
    const active = document.activeElement;
    const inMirror = !!active && !!document.getElementById("fuzzyarm-a11y")?.contains(active);
    return { inMirror, id: active?.id, text: active?.getAttribute("aria-label") ?? active?.textContent ?? "", tag: active?.tagName };
  });

/// The page at 1400x900 through its accessibility tree: the transport's button found by role
/// and name, focused and pressed with Enter; the c slider set by value and moved by an arrow
/// key, Home, End and Page Up; Tab moving the browser's focus with egui's; the overlay lying
/// where egui drew; a notice said through the status region.
async function accessTree(ctx) {
  const { results, check } = ctx;
  const page = await mirroredPage(ctx, "access", "index.html", { started: 0.2, within: 30_000 });

  const pause = page.getByRole("button", { name: "Pause", exact: true });
  check((await pause.count()) === 1, "one Pause button in the accessibility tree");
  // The overlay lies where egui drew the button (CSS px against the status's points at 1x).
  const drawn = (await status(page)).rects.play_button;
  const box = await pause.boundingBox();
  const off = box ? Math.max(Math.abs(box.x - drawn[0]), Math.abs(box.y - drawn[1]), Math.abs(box.width - drawn[2])) : Infinity;
  results.access_play_offset_px = off;
  check(off <= 1.5, `the mirrored Pause button is ${off} px from the drawn one: ${JSON.stringify(box)} vs ${drawn}`);

  await pause.focus();
  await page.keyboard.press("Enter");
  await waitFor("Enter on the focused Pause button to pause", async () => (await status(page)).playing === false, 5_000);
  const play = page.getByRole("button", { name: "Play", exact: true });
  await waitFor("the button to be named Play", async () => (await play.count()) === 1, 5_000);
  check((await focused(page)).inMirror, "the browser's focus stays on the mirrored button");

  // The c slider: a real range input, named, with its value; set as a screen reader sets it.
  const slider = page.getByRole("slider", { name: /^c\b/ });
  check((await slider.count()) === 1, `one slider named c: ${await slider.count()}`);
  const before = (await status(page)).c;
  check(Number(await slider.inputValue()) === before, `the slider holds c = ${before}: ${await slider.inputValue()}`);
  await slider.fill("40");
  await waitFor("c to take the value set on its slider", async () => Math.abs((await status(page)).c - 40) < 1e-9, 5_000);
  // Its arrow key moves it, through egui's own slider.
  await slider.focus();
  await page.keyboard.press("ArrowRight");
  await waitFor("ArrowRight to move c", async () => (await status(page)).c > 40, 5_000);
  check(Number(await slider.inputValue()) === (await status(page)).c, "the slider's value follows c");

  // Home and End take it to the rail's ends, Page Up a tenth of the rail up (ARIA's slider keys).
  const [low, high] = [Number(await slider.getAttribute("min")), Number(await slider.getAttribute("max"))];
  await page.keyboard.press("Home");
  await waitFor(`Home to set c to the rail's low end ${low}`, async () => (await status(page)).c === low, 5_000);
  await page.keyboard.press("PageUp");
  await waitFor("Page Up to raise c", async () => (await status(page)).c > low, 5_000);
  await page.keyboard.press("End");
  await waitFor(`End to set c to the rail's high end ${high}`, async () => (await status(page)).c === high, 5_000);
  check(Number(await slider.inputValue()) === high, "the slider's value follows End");

  // Tab moves egui's focus, and the browser's follows it onto the next element.
  const from = await focused(page);
  await page.keyboard.press("Tab");
  await waitFor("Tab to move the focus", async () => {
    const now = await focused(page);
    return now.inMirror && now.id !== from.id;
  }, 5_000);
  results.access_tab_to = (await focused(page)).text;

  // ? opens the sheet of keys, from a focused button too (not from a number box, which takes
  // the typing); Escape closes it.
  await play.focus();
  // A key acts where the focus was as the last frame ended: a frame for the focus to land.
  await sleep(300);
  await page.keyboard.press("?");
  const keysSheet = page.getByRole("dialog", { name: "Keys" });
  await waitFor("? to open the sheet of keys", async () => (await keysSheet.count()) === 1, 5_000);
  check((await page.getByText("this sheet of keys").count()) >= 1, "the sheet lists its own key");
  await page.keyboard.press("Escape");
  await waitFor("Escape to close the sheet", async () => (await keysSheet.count()) === 0, 5_000);

  // Clicking a mirrored element (a screen reader's activation) clicks the widget.
  await play.dispatchEvent("click");
  await waitFor("a click on the mirrored Play to play", async () => (await status(page)).playing === true, 5_000);

  // The views are described: the arm by its angles and its distance from the reference, each
  // plot by its latest values and their trend, as they change.
  const arm = page.getByRole("img", { name: "arm view", exact: true });
  check((await arm.count()) === 1, "the arm view in the accessibility tree");
  const armSays = await arm.getAttribute("aria-description");
  check(/^At t = [0-9.]+ s\. .*q = .* rad, .* rad from the reference at joint \d/.test(armSays ?? ""), `the arm view's description: ${armSays}`);
  const errorPlot = page.getByRole("img", { name: /^position error e \(rad\)/ });
  check((await errorPlot.count()) === 1, "the position error plot in the accessibility tree");
  const plotSays = await errorPlot.getAttribute("aria-description");
  check(/^In rad, at t = [0-9.]+ s\. .*joint 1 .*(rising|falling|steady)/.test(plotSays ?? ""), `the error plot's description: ${plotSays}`);
  await waitFor("the arm's description to follow the time", async () => (await arm.getAttribute("aria-description")) !== armSays, 5_000);
  results.access_descriptions = { arm: armSays, error_plot: plotSays };

  // The metrics table is a table: a header row, then a row per run headed by its controller.
  const table = page.getByRole("table", { name: "the metrics of each run" });
  check((await table.count()) === 1, "the metrics table in the accessibility tree");
  const rows = table.getByRole("row");
  const runs = (await status(page)).runs.length;
  check((await rows.count()) === 1 + runs, `the metrics table's rows: ${await rows.count()} for ${runs} runs`);
  const headers = await rows.first().getByRole("columnheader").count();
  check(headers >= 3, `the metrics table's column headers: ${headers}`);
  const sliding = table.getByRole("rowheader", { name: "sliding mode", exact: true });
  check((await sliding.count()) === 1, "a row headed by its controller");
  results.access_metrics_table = { rows: await rows.count(), columns: headers };

  await sleep(2000);
  const stats = await mirrorStats(page);
  // The elements in the page, not the overlay's own count: one per node but the root.
  const inPage = await page.evaluate(() => document.querySelectorAll("#fuzzyarm-a11y [data-node]").length);
  results.access_mirror = { ...stats, in_page: inPage };
  check(stats.nodes > 50 && inPage === stats.nodes - 1, `the mirror holds the tree: ${inPage} elements in the page for ${JSON.stringify(stats)}`);
  await page.close();

  // A notice is said politely: written into the page's status region, which stays in place.
  const lesson = await mirroredPage(ctx, "access notice", "index.html#lesson=chattering&step=99");
  const region = lesson.getByRole("status");
  await waitFor("the notice in the status region", async () => /there is no step 99/.test((await region.textContent()) ?? ""), 10_000);
  results.access_status_region = await region.textContent();
  check((await region.getAttribute("aria-live")) === "polite", "the status region is polite");
  await lesson.close();
}

/// axe-core on the page (as it opens, with a menu open, with the keys open), on a lesson, and
/// on the phone layout: no WCAG 2.1 A or AA violation.
async function axePages(ctx) {
  const { browser, base, results, check, watch } = ctx;
  const cases = [
    ["page", { viewport: { width: 1400, height: 900 } }, "index.html"],
    ["lesson", { viewport: { width: 1400, height: 900 } }, "index.html#lesson=chattering"],
    ["phone", { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true }, "index.html"],
  ];
  results.axe = {};
  for (const [name, options, url] of cases) {
    const context = await browser.newContext(options);
    const page = await context.newPage();
    watch(page, `axe ${name}`);
    await page.goto(base + url);
    await waitFor("the simulation to start", async () => (await simTime(page)) > 0.2, 30_000);
    await waitFor("the mirror", async () => (await mirrorStats(page)) !== null, 10_000);
    const violations = await axeViolations(page);
    results.axe[name] = violations;
    check(violations.length === 0, `axe-core, ${name}: ${JSON.stringify(violations, null, 1)}`);
    if (name === "page") {
      // With a menu open, then with a window (the keys) open.
      await page.getByRole("button", { name: "Lessons", exact: true }).focus();
      await page.keyboard.press("Enter");
      await waitFor("the Lessons menu", async () => (await page.getByRole("menu").count()) >= 1, 5_000);
      const menu = await axeViolations(page);
      results.axe.menu = menu;
      check(menu.length === 0, `axe-core, a menu open: ${JSON.stringify(menu, null, 1)}`);
      await page.keyboard.press("Escape");
      await page.getByRole("button", { name: "Pause", exact: true }).focus();
      await sleep(300);
      await page.keyboard.press("?");
      await waitFor("the keys", async () => (await page.getByRole("dialog", { name: "Keys" }).count()) === 1, 5_000);
      const sheet = await axeViolations(page);
      results.axe.keys_sheet = sheet;
      check(sheet.length === 0, `axe-core, the keys open: ${JSON.stringify(sheet, null, 1)}`);
    }
    await context.close();
  }
}

/// The chattering lesson from its first step to its last goal, using only the accessibility
/// tree (roles and names) and the keyboard: Enter on the lesson's buttons and a prediction,
/// Space on a radio button in a section opened with Enter, a slider's value set as a screen
/// reader sets it, Enter on Reset. The page's status is only read, to know when a step has been reached.
async function lessonByKeyboard(ctx) {
  const { results, check } = ctx;
  const page = await mirroredPage(ctx, "lesson by keyboard", "index.html#lesson=chattering");
  await waitFor("the lesson", async () => (await status(page))?.lesson?.name === "chattering", 60_000);
  const lesson = async () => (await status(page)).lesson;
  const press = async (role, name, key = "Enter") => {
    const control = page.getByRole(role, { name, exact: typeof name === "string" });
    check((await control.count()) === 1, `one ${role} named ${name}: ${await control.count()}`);
    await control.focus();
    await sleep(200);
    await page.keyboard.press(key);
  };
  const started = Date.now();

  await press("button", "Next");
  await waitFor("step 2", async () => (await lesson()).step === 2, 10_000);
  await waitFor("the question", async () => (await lesson()).predict?.waiting === true, 10_000);
  await press("button", "smaller");
  await waitFor("the prediction taken", async () => (await lesson()).predict?.waiting === false, 10_000);
  const simulation = page.getByRole("button", { name: "Simulation", exact: true });
  if ((await simulation.getAttribute("aria-expanded")) !== "true") {
    await press("button", "Simulation");
  }
  await press("radio", /every RK4 stage/, "Space");
  await waitFor("the law evaluated at every stage", async () => (await page.getByRole("radio", { name: /every RK4 stage/ }).getAttribute("aria-checked")) === "true", 10_000);
  await press("button", "Run to end");
  await waitFor("step 2's goal judged", async () => (await lesson()).goal !== "waiting", 180_000);
  check((await lesson()).goal === "met", `step 2's goal: ${(await lesson()).goal}`);

  await press("button", "Next");
  await waitFor("step 3", async () => (await lesson()).step === 3, 10_000);
  const layer = page.getByRole("slider", { name: /boundary layer/ });
  check((await layer.count()) === 1, `one boundary layer slider: ${await layer.count()}`);
  await layer.fill("0.05");
  await waitFor("the boundary layer set", async () => Number(await layer.inputValue()) === 0.05, 10_000);
  // A gain applies live: the runs start again from t = 0 so the whole horizon has it.
  await press("button", "Reset");
  await waitFor("the runs reset", async () => (await status(page)).t < 0.5, 10_000);
  await press("button", "Run to end");
  await waitFor("step 3's goal judged", async () => (await lesson()).goal !== "waiting", 180_000);
  check((await lesson()).goal === "met", `step 3's goal: ${(await lesson()).goal}`);
  const verdict = await page.getByRole("status").textContent();
  results.lesson_by_keyboard = { seconds: +((Date.now() - started) / 1000).toFixed(1), said: verdict };
  check(/Goal met/.test(verdict ?? ""), `the status region did not say the goal: ${verdict}`);
  await page.close();
}

/// Opens the left panel's Display section by the keyboard: Enter on its header.
async function openDisplay(page) {
  await page.getByRole("button", { name: "Display", exact: true }).focus();
  await sleep(200);
  await page.keyboard.press("Enter");
}

/// The UI at 200% on the smallest classroom screen, set through the Display section by its
/// slider: the app turns to its one-column layout and no view passes the screen's edges (every
/// drawn rectangle is read). Then the high-contrast theme, ticked by its check box.
async function scaleAndContrast(ctx) {
  const { shots, results, check } = ctx;
  const [width, height] = [1280, 720];
  const page = await mirroredPage(ctx, "200%", "index.html", { viewport: { width, height } });
  await openDisplay(page);
  const scale = page.getByRole("slider", { name: /UI scale/ });
  await waitFor("the UI scale slider", async () => (await scale.count()) === 1, 5_000);
  await scale.fill("200");
  await waitFor("the page at 200%", async () => (await status(page)).narrow === true, 10_000);
  await sleep(1500);
  const s = await status(page);
  // Points at 200%: the screen is half as many.
  const [w, h] = [width / 2, height / 2];
  // The column scrolls under a finger, so a view may lie below the screen; none may pass
  // its sides.
  const clipped = Object.entries(s.rects).filter(([, [x, , rw]]) => rw > 0 && (x < -0.5 || x + rw > w + 0.5));
  results.scale_200 = { narrow: s.narrow, rects: Object.keys(s.rects).length, past_an_edge: clipped.map(([n]) => n) };
  check(clipped.length === 0, `at 200% on ${width}x${height}, past the screen's sides: ${JSON.stringify(clipped)}`);
  for (const name of ["arm_view", "play_button"]) {
    const rect = s.rects[name];
    check(rect && rect[1] >= 0 && rect[1] + rect[3] <= h + 0.5, `at 200%, ${name} is not on the screen: ${JSON.stringify(rect)}`);
  }
  await page.screenshot({ path: path.join(shots, "scale-200-1280x720.png") });
  // Kept: a reload comes back at 200%.
  await page.reload();
  await waitFor("the reloaded page at 200%", async () => (await status(page))?.narrow === true, 60_000);
  await page.close();

  const contrast = await mirroredPage(ctx, "high contrast", "index.html");
  await openDisplay(contrast);
  const box = contrast.getByRole("checkbox", { name: "high contrast" });
  await waitFor("the high contrast box", async () => (await box.count()) === 1, 5_000);
  await box.focus();
  await sleep(200);
  await contrast.keyboard.press("Space");
  await waitFor("high contrast on", async () => (await box.getAttribute("aria-checked")) === "true", 5_000);
  await sleep(1500);
  const picture = await contrast.screenshot({ path: path.join(shots, "high-contrast-1400x900.png") });
  // The left panel's ground, below its last section, is the theme's black.
  const at = (png, x, y) => Array.from(png.data.slice((y * png.width + x) * 4, (y * png.width + x) * 4 + 3));
  const ground = at(PNG.sync.read(picture), 6, 880);
  results.high_contrast = { left_panel_ground: ground };
  check(ground.every((c) => c <= 8), `the high-contrast page's left panel is not black: ${ground}`);
  // Kept: a reload comes back in the high-contrast theme.
  await contrast.reload();
  await waitFor("the reloaded page to simulate", async () => (await simTime(contrast)) > 0.3, 60_000);
  await sleep(1500);
  const kept = at(PNG.sync.read(await contrast.screenshot()), 6, 880);
  results.high_contrast.after_reload = kept;
  check(kept.every((c) => c <= 8), `after a reload the left panel is not black: ${kept}`);
  await contrast.close();
}

/// The tracking error heard: ticked in the Display section, the page opens an audio context
/// whose note follows the heard run's error within 220 to 880 Hz, higher for PD's large error
/// than for the proposed law's small one; unticked, the context closes. WebAudio is watched
/// from outside the app (its constructor and `setTargetAtTime`).
async function soundInThePage(ctx) {
  const { results, check } = ctx;
  const page = await mirroredPage(ctx, "sound", "index.html", { before: (page) => page.addInitScript(() => {
    const heard = { contexts: 0, notes: [], context: null };
    window.__heard = heard;
    const Original = window.AudioContext;
    window.AudioContext = class extends Original {
      constructor(...args) { super(...args); heard.contexts += 1; heard.context = this; }
    };
    const setTarget = AudioParam.prototype.setTargetAtTime;
    AudioParam.prototype.setTargetAtTime = function (value, time, constant) {
      if (value > 1.5) heard.notes.push(value); // a frequency, not a gain (0 to 1)
      return setTarget.call(this, value, time, constant);
    };
  }) });
  const heard = () => page.evaluate(() => ({ contexts: window.__heard.contexts, notes: window.__heard.notes.slice(-20), state: window.__heard.context?.state ?? null }));
  await openDisplay(page);
  const hear = page.getByRole("checkbox", { name: "hear the tracking error" });
  await waitFor("the sound's box", async () => (await hear.count()) === 1, 5_000);
  await hear.focus();
  await sleep(200);
  await page.keyboard.press("Space");
  await waitFor("a note", async () => (await heard()).notes.length >= 5, 10_000);
  await sleep(1000);
  const pd = await heard();
  check(pd.contexts === 1 && pd.state === "running", `the audio context: ${JSON.stringify(pd)}`);
  check(pd.notes.every((hz) => hz >= 220 - 1e-3 && hz <= 880 + 1e-3), `notes outside 220 to 880 Hz: ${pd.notes}`);
  // The proposed law's error is about a thousandth of PD's: three decades, an octave lower.
  const combo = page.getByRole("combobox", { name: /heard run/ });
  await combo.focus();
  await sleep(200);
  await page.keyboard.press("Enter");
  // A choice of the list is a checkable menu item (the one chosen is checked).
  const proposed = page.getByRole("menuitemcheckbox", { name: "L2 + adaptive fuzzy (per joint)" });
  await waitFor("the heard run's list", async () => (await proposed.count()) === 1, 5_000).catch(async (error) => {
    const roles = await page.evaluate(() => [...document.querySelectorAll("#fuzzyarm-a11y [role]")].map((e) => `${e.getAttribute("role")}:${e.getAttribute("aria-label") ?? e.textContent}`).filter((t) => /fuzzy|PD|list|menu/.test(t)));
    throw new Error(`${error.message}; roles: ${JSON.stringify(roles)}`);
  });
  await proposed.focus();
  await sleep(200);
  await page.keyboard.press("Enter");
  await sleep(1500);
  const small = await heard();
  const mean = (notes) => notes.reduce((a, b) => a + b, 0) / notes.length;
  results.sound = { pd_hz: +mean(pd.notes).toFixed(1), proposed_hz: +mean(small.notes.slice(-5)).toFixed(1), state: small.state };
  check(mean(small.notes.slice(-5)) < mean(pd.notes) / 1.5, `the note did not fall with the error: ${JSON.stringify(results.sound)}`);
  await hear.focus();
  await sleep(200);
  await page.keyboard.press("Space");
  await waitFor("the audio context closed", async () => (await heard()).state === "closed", 5_000);
  await page.close();
}

export const sections = [
  { name: "accessTree", key: "access_tree", run: accessTree },
  { name: "axePages", key: "axe_pages", run: axePages },
  { name: "lessonByKeyboard", key: "lesson_by_keyboard", run: lessonByKeyboard },
  { name: "scaleAndContrast", key: "scale_and_contrast", run: scaleAndContrast },
  { name: "soundInThePage", key: "sound", run: soundInThePage },
];
