// The web build in a real headless Chromium: serves dist/ on 127.0.0.1, loads the page, and fails
// on a blank canvas, any console error, page error or failed request (a missing favicon too), or
// a simulation that does not advance. Drags the c slider and checks the run changes, checks
// Space pauses, and that the URL fragment reproduces the setup in a fresh page; that a shared
// link with values beyond the sliders' ranges is not rewritten; and that the plots lie inside the
// canvas at 1280x720, 1400x900 and 1920x1080; and that the simulation keeps real time (1x with
// all five controllers at 1400x900 and 1920x1080, 10x with the proposed law alone); and that a
// 20 x 20 sweep map runs on the page's batch workers within 2x of `fuzzyarm sweep`
// natively, timed in the same run, and goes on while the live runs keep real time and a drag applies;
// that a browser without workers computes it in its frames and says so; that the auto-tune
// runs on a worker;
// and that the build works from a subpath (/courses/control/fuzzyarm/) as an embedded page
// (#embed=arm,error at 800x450); that a course page on another origin hears its steps and goals
// and is the only one it takes commands from; that a lesson's SCORM package passes under
// scorm-again's runtime; and that a tablet (mobile emulation, touch, 1024x768) can
// tap the transport, drag a slider, and pinch and pan the arm view; and that every lesson opens
// from its link (#lesson=NAME&step=K), one walked to its goal under the subpath; and that the
// URDF robots open from #preset= links in 3-D, turn by a drag, keep real time (ur5 with PD, L2
// and the proposed law at 1x), and that a dropped .urdf opens.
// Usage: node tests/web/e2e.mjs [dist-dir]   (screenshots in target/web-screenshots/)
import { chromium } from "playwright-core";
import { measure, realTimeCases } from "./realtime.mjs";
import { launchChromium, serveDist } from "./serve.mjs";
import { PNG } from "pngjs";
import omggif from "omggif";
import fs from "node:fs";
import path from "node:path";
import { spawnSync } from "node:child_process";

const dist = path.resolve(process.argv[2] ?? "dist");
const shots = path.resolve("target/web-screenshots");
fs.mkdirSync(shots, { recursive: true });
const { base, close } = await serveDist(dist);

const problems = [];
const results = {};
const browser = await launchChromium(chromium);

function watch(page, label) {
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`${label} console error: ${m.text()}`);
    if (/panicked/i.test(m.text())) problems.push(`${label} panic: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`${label} page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`${label} request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on("response", (r) => { if (r.status() >= 400) problems.push(`${label} HTTP ${r.status()}: ${r.url()}`); });
}

const status = (page) => page.evaluate(() => JSON.parse(document.getElementById("the_canvas_id").dataset.status ?? "null"));
const simTime = (page) => page.evaluate(() => Number(document.getElementById("the_canvas_id").dataset.simTime ?? "NaN"));
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
async function waitFor(what, predicate, timeoutMs, pollMs = 50) {
  const until = Date.now() + timeoutMs;
  while (Date.now() < until) { if (await predicate()) return; await sleep(pollMs); }
  throw new Error(`timed out waiting for ${what}`);
}
function check(condition, message) { if (!condition) problems.push(message); return condition; }
/// The middle of a published place `[x, y, w, h]`.
const centre = (r) => [r[0] + r[2] / 2, r[1] + r[3] / 2];
/// A page of the app at 1400x900, once it simulates, paused (the workbench's batches get every
/// core), its problems watched under `label`.
async function pausedPage(browser, label) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, label);
  await page.goto(base + "index.html");
  await waitFor(`the ${label} page to start`, async () => (await simTime(page)) > 0.5, 60_000);
  await page.keyboard.press("Space");
  return page;
}
/// The status of the app in `frame` (an iframe's page), or null before it publishes one.
const frameStatus = (frame) => frame.evaluate(() => JSON.parse(document.getElementById("the_canvas_id")?.dataset.status ?? "null")).catch(() => null);
/// Clicks the middle of the place `name` of the app in `frame`, in the page's coordinates.
async function clickInFrame(page, frame, name) {
  const box = await (await frame.frameElement()).boundingBox();
  const [x, y] = centre((await frameStatus(frame)).rects[name]);
  await page.mouse.click(box.x + x, box.y + y);
}

/// Fraction of distinct colours and luminance spread of a screenshot: a blank page has ~1 colour.
function pictureStats(buffer) {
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

async function embeddedUnderASubpath(browser) {
  const site = await serveDist(dist, "/courses/control/fuzzyarm/");
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 450 } });
    watch(page, "embedded under a subpath");
    await page.goto(site.base + "index.html#embed=arm,error");
    await waitFor("the embedded page to start", async () => (await simTime(page)) > 0.5, 60_000);
    await sleep(800);
    const s = await status(page);
    const picture = pictureStats(await page.screenshot({ path: path.join(shots, "embed-800x450.png") }));
    check(picture.colours > 100, `the embedded page looks blank: ${JSON.stringify(picture)}`);
    check(s.embed === "arm,error", `the page is not embedded: ${s.embed}`);
    check(s.plots?.length === 1 && s.plots[0].title === "position error e",
          `the embedded page draws ${JSON.stringify(s.plots?.map((p) => p.title))}`);
    const [x, y, w, h] = s.plots?.[0]?.rect ?? [0, 0, 0, 0];
    check(x >= 0 && y >= 0 && x + w <= 800.5 && y + h <= 450.5 && w > 300 && h > 250,
          `the embedded error plot at ${JSON.stringify([x, y, w, h])} does not fill the frame`);
    // It stays embedded in its own fragment, which carries the configuration too.
    const hash = await page.evaluate(() => window.location.hash);
    check(hash.startsWith("#embed=arm,error&config="), `the fragment lost the embed: ${hash.slice(0, 40)}`);
    await page.close();
    return { plots: s.plots.map((p) => p.title), colours: picture.colours, sim_seconds: +s.t.toFixed(2) };
  } finally {
    site.close();
  }
}

/// Saves a picture through the Save PNG menu's `entry`: the browser downloads it; checks it is
/// a PNG of many colours and returns its size.
async function downloadPicture(page, entry, saveAs) {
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

/// Every shipped lesson opens from its link at the site root and under a subpath; one is walked
/// there:
/// opened at its last step, "Show me" and "Run to end" meet the goal, Previous moves back, and
/// the fragment keeps the step so a reload reopens it. Then the lesson as an embedded view.
async function lessonsFromTheirLinks(browser) {
  const opened = {};
  /// Every lesson's link, from the site at `prefix`.
  async function openEach(prefix, label) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    watch(page, label);
    for (const name of ["three-laws", "chattering", "l2-bound", "observer-learns", "rule-count"]) {
      await page.goto("about:blank");
      await page.goto(prefix + `index.html#lesson=${name}&step=2`);
      await waitFor(`lesson ${name} to open (${label})`, async () => (await status(page))?.lesson?.name === name, 60_000);
      const lesson = (await status(page)).lesson;
      check(lesson.step === 2, `${label}: #lesson=${name}&step=2 opened step ${lesson.step}`);
      opened[name] = lesson.title;
    }
    await page.close();
  }
  await openEach(base, "lessons at the root");

  const site = await serveDist(dist, "/courses/control/fuzzyarm/");
  try {
    await openEach(site.base, "lessons under a subpath");
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(page, "lesson under a subpath");
    await page.goto(site.base + "index.html#lesson=chattering&step=3");
    await waitFor("the lesson to open", async () => (await status(page))?.lesson?.step === 3, 60_000);
    let s = await status(page);
    check(s.coulomb === 30 && s.smc_k === 50, `step 3's configuration: coulomb ${s.coulomb}, K ${s.smc_k}`);
    await sleep(500);
    await page.mouse.click(...centre((await status(page)).rects["lesson.show_me"]));
    await waitFor("Show me to restart the step", async () => (await status(page)).t < 1, 10_000);
    await sleep(300);
    await page.mouse.click(...centre((await status(page)).rects["lesson.run_to_end"]));
    const started = Date.now();
    await waitFor("the goal to be judged", async () => (await status(page)).lesson.goal !== "waiting", 120_000);
    const judged = await status(page);
    check(judged.lesson.goal === "met", `Show me and Run to end left the goal ${judged.lesson.goal}`);
    await page.screenshot({ path: path.join(shots, "lesson-1400x900.png") });
    const hash = await page.evaluate(() => window.location.hash);
    check(hash.startsWith("#lesson=chattering&step=3&config="), `the fragment lost the lesson: ${hash.slice(0, 50)}`);
    // A picture of the highlighted torque plot for the handout: a download of a PNG.
    const picture = await downloadPicture(page, "torque tau", "lesson-torque.png");
    await page.mouse.click(...centre((await status(page)).rects["lesson.previous"]));
    await waitFor("Previous", async () => (await status(page)).lesson.step === 2, 10_000);
    await sleep(300);
    await page.reload();
    await waitFor("the reloaded lesson", async () => (await status(page))?.lesson?.step === 2, 60_000);
    s = await status(page);
    check(s.coulomb === 0, `step 2 after a reload has coulomb ${s.coulomb}, not 0`);
    await page.close();

    // A lesson in an iframe: its panel beside the torque plot.
    const embedded = await browser.newPage({ viewport: { width: 800, height: 450 } });
    watch(embedded, "embedded lesson");
    await embedded.goto(site.base + "index.html#embed=lesson,torque&lesson=chattering&step=1");
    await waitFor("the embedded lesson", async () => (await status(embedded))?.lesson?.step === 1, 60_000);
    await sleep(800);
    const e = await status(embedded);
    check(e.plots?.length === 1 && e.plots[0].title === "torque tau", `the embedded lesson draws ${JSON.stringify(e.plots?.map((p) => p.title))}`);
    await embedded.screenshot({ path: path.join(shots, "lesson-embed-800x450.png") });
    await embedded.close();
    return { opened, goal: judged.lesson.goal, seconds_to_judge: +((Date.now() - started) / 1000).toFixed(1), picture };
  } finally {
    site.close();
  }
}

/// Lessons that are not compiled in, as a teacher deploys them: a copy of dist/ under a subpath
/// with a lesson file added to lessons/ and its name to lessons/index.json, another lesson at a
/// URL (#lesson-url=), and broken ones of each kind, which list their problems and change nothing.
async function lessonsFromOutside(browser) {
  const copy = fs.mkdtempSync(path.join(fs.realpathSync("/tmp"), "fuzzyarm-site-"));
  fs.cpSync(dist, copy, { recursive: true });
  // A shipped lesson without a prediction (its runs play at once), under another name.
  const own = JSON.parse(fs.readFileSync(path.join(copy, "lessons", "l2-bound.json"), "utf8"));
  own.title = "A teacher's own lesson";
  fs.writeFileSync(path.join(copy, "lessons", "teachers-own.json"), JSON.stringify(own, null, 2));
  const broken = structuredClone(own);
  broken.steps[1].goal.all[0] = "pd.nonesuch < 1";
  broken.steps[2].set = { "control.l2.lambda": -1 };
  fs.writeFileSync(path.join(copy, "lessons", "broken-one.json"), JSON.stringify(broken));
  const index = JSON.parse(fs.readFileSync(path.join(copy, "lessons", "index.json"), "utf8"));
  index.lessons.push("teachers-own", "broken-one");
  fs.writeFileSync(path.join(copy, "lessons", "index.json"), JSON.stringify(index, null, 2));
  fs.mkdirSync(path.join(copy, "extra"));
  const linked = structuredClone(own);
  linked.title = "A lesson at a URL";
  fs.writeFileSync(path.join(copy, "extra", "url-lesson.json"), JSON.stringify(linked));
  fs.writeFileSync(path.join(copy, "extra", "broken.json"), JSON.stringify(broken));
  const site = await serveDist(copy, "/courses/control/fuzzyarm/");
  const out = {};
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(page, "lessons from the site");
    await page.goto(site.base + "index.html");
    await waitFor("the site's lessons in the menu", async () => {
      const menu = (await status(page))?.lessons?.menu ?? [];
      return menu.some((e) => e.name === "teachers-own" && e.problems === 0) && menu.some((e) => e.name === "broken-one" && e.problems > 0);
    }, 60_000);
    out.menu = (await status(page)).lessons.menu.map((e) => `${e.name} (${e.source}${e.problems ? `, ${e.problems} problems` : ""})`);
    // From the menu, as a student opens it.
    const before = await status(page);
    await page.mouse.click(...centre(before.rects.lessons_menu));
    await waitFor("the Lessons menu", async () => (await status(page)).rects["lessons_menu.teachers-own"] !== undefined, 5_000);
    await page.mouse.click(...centre((await status(page)).rects["lessons_menu.teachers-own"]));
    await waitFor("the site's lesson to open", async () => (await status(page))?.lesson?.name === "teachers-own", 10_000);
    const opened = (await status(page)).lesson;
    check(opened.source === "site" && opened.title === own.steps[0].title, `the site's lesson opened as ${JSON.stringify(opened)}`);
    const hash = await page.evaluate(() => window.location.hash);
    check(hash.startsWith("#lesson=teachers-own&step=1&config="), `the fragment does not name the site's lesson: ${hash.slice(0, 50)}`);
    // The broken one from the menu: its problems by path, the lesson, the configuration and
    // the runs unchanged.
    const unbroken = await status(page);
    await page.mouse.click(...centre((await status(page)).rects.lessons_menu));
    await waitFor("the Lessons menu", async () => (await status(page)).rects["lessons_menu.broken-one"] !== undefined, 5_000);
    await page.mouse.click(...centre((await status(page)).rects["lessons_menu.broken-one"]));
    await waitFor("the broken lesson's problems", async () => (await status(page))?.lesson_problems != null, 10_000);
    const refused = await status(page);
    const paths = refused.lesson_problems.errors.map((e) => e.path);
    check(JSON.stringify(paths) === JSON.stringify(["steps[1].goal.all[0]", "steps[2].set"]), `the broken lesson lists ${JSON.stringify(paths)}`);
    check(refused.lesson?.name === "teachers-own", "a broken lesson closed the open one");
    check(refused.c === unbroken.c && refused.beta === unbroken.beta && refused.preset === unbroken.preset,
          `a broken lesson changed the configuration: ${JSON.stringify([unbroken.c, refused.c])}`);
    check(refused.t > unbroken.t, `the runs stopped for a broken lesson: ${unbroken.t} -> ${refused.t}`);
    await page.screenshot({ path: path.join(shots, "lesson-problems-1400x900.png") });
    out.site_problems = refused.lesson_problems.errors.map((e) => `${e.path}: ${e.message}`);
    // A reload reopens the site's lesson from its name.
    await page.reload();
    await waitFor("the reloaded site lesson", async () => (await status(page))?.lesson?.name === "teachers-own", 60_000);
    await page.close();

    // #lesson-url=, relative to the page under the subpath, at step 2, kept over a reload.
    const linkedPage = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(linkedPage, "lesson from a URL");
    await linkedPage.goto(site.base + "index.html#lesson-url=extra%2Furl-lesson.json&step=2");
    await waitFor("the lesson from its URL", async () => (await status(linkedPage))?.lesson?.name === "url-lesson", 60_000);
    const fromUrl = (await status(linkedPage)).lesson;
    check(fromUrl.source === "url" && fromUrl.step === 2 && fromUrl.location === "extra/url-lesson.json",
          `#lesson-url= opened ${JSON.stringify(fromUrl)}`);
    await sleep(300);
    const urlHash = await linkedPage.evaluate(() => window.location.hash);
    check(urlHash.startsWith("#lesson-url=extra%2Furl-lesson.json&step=2&config="), `the fragment lost the lesson's URL: ${urlHash.slice(0, 60)}`);
    await linkedPage.reload();
    await waitFor("the reloaded lesson from its URL", async () => (await status(linkedPage))?.lesson?.step === 2, 60_000);
    out.from_url = { name: fromUrl.name, step: fromUrl.step, title: fromUrl.title };
    // A broken one at a URL: nothing runs of it, its problems are listed.
    await linkedPage.goto(site.base + "index.html#lesson-url=extra%2Fbroken.json");
    await linkedPage.reload();
    await waitFor("the broken URL lesson's problems", async () => (await status(linkedPage))?.lesson_problems != null, 60_000);
    const brokenUrl = await status(linkedPage);
    check(brokenUrl.lesson === null, "a broken lesson at a URL opened");
    check(brokenUrl.lesson_problems.message.startsWith("the lesson extra/broken.json was not opened (2 problems)"),
          `the broken URL lesson says ${brokenUrl.lesson_problems.message}`);
    out.url_problems = brokenUrl.lesson_problems.message;
    await linkedPage.close();
  } finally {
    site.close();
    fs.rmSync(copy, { recursive: true, force: true });
  }
  return out;
}

/// A phone (390x844, dpr 3) and a tablet in portrait (768x1024, dpr 2), touch, in Chromium's
/// mobile emulation: one column under a compact bar; every plot at the full width inside the
/// viewport once scrolled to; targets of 40 px; a swipe scrolls the views; the Controls sheet
/// opens and a slider follows a finger; a lesson from the menu is walked to its goal.
async function onAPhone(browser) {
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
    await swipe([x + 20, y + h / 2], [x + 20 + 0.5 * 150, y + h / 2]);
    const c1 = (await status(page)).c;
    check(c1 > c0 + 10, `${label}: a finger drag on the c slider moved c from ${c0} to ${c1}`);
    await page.screenshot({ path: path.join(shots, `phone-${label}-controls.png`) });
    await tap("sheet.close");
    await waitFor(`${label}: Hide to close the sheet`, async () => (await status(page)).sheet === null, 5_000);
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

/// A prediction step in the page: the runs wait at t = 0 until a choice is tapped, then run;
/// the reveal shows the measured answer beside it.
async function predictionInThePage(browser) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "prediction");
  await page.goto(base + "index.html#lesson=chattering&step=2");
  await waitFor("the prediction step", async () => (await status(page))?.lesson?.predict?.waiting === true, 60_000);
  await sleep(1500);
  const asked = await status(page);
  check(asked.t === 0 && asked.playing === false, `the runs did not wait for the prediction: t = ${asked.t}`);
  check(JSON.stringify(asked.lesson.predict.choices) === JSON.stringify(["larger", "smaller", "same"]),
        `the choices are ${JSON.stringify(asked.lesson.predict.choices)}`);
  // The keys reach the app once the canvas has the focus: a click on the arm view first.
  const arm = asked.rects.arm_view;
  await page.mouse.click(arm[0] + arm[2] / 2, arm[1] + arm[3] / 2);
  await page.keyboard.press("Space");
  await sleep(500);
  const refused = await status(page);
  check(refused.t === 0, "Space ran the step before the prediction");
  check(refused.notice?.startsWith("answer the lesson's question first"), `Space was not refused: ${refused.notice}`);
  // The refusal's notice moved the panel down: the button's place now.
  await sleep(300);
  await page.mouse.click(...centre((await status(page)).rects["predict.choice.smaller"]));
  await waitFor("the runs to start", async () => (await status(page)).t > 0.1, 10_000);
  check((await status(page)).lesson.predict.measured === null, "revealed before the judging time");
  await page.mouse.click(...centre((await status(page)).rects["predict.run_to_end"]));
  await waitFor("the reveal", async () => (await status(page)).lesson.predict.measured !== null, 120_000);
  const revealed = (await status(page)).lesson.predict;
  check(revealed.chosen === "smaller" && revealed.measured.answer === "larger" && revealed.right === false,
        `the reveal: ${JSON.stringify(revealed)}`);
  await page.screenshot({ path: path.join(shots, "predict-1400x900.png") });
  await page.close();
  return { chosen: revealed.chosen, measured: revealed.measured, right: revealed.right };
}

async function onATablet(browser) {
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
  const railX = (value) => x + 6 + (value - 1) / 99 * (100 - 12);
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

async function robotsInThePage(browser) {
  const out = {};
  for (const preset of ["ur5", "panda"]) {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(page, preset);
    await page.goto(base + "index.html#preset=" + preset);
    await waitFor(`${preset} to start`, async () => (await simTime(page)) > 1.0, 60_000);
    let s = await status(page);
    check(s.preset === preset && s.arm_view.spatial === true, `#preset=${preset} did not open it in 3-D: ${s.preset}, ${JSON.stringify(s.arm_view)}`);
    const [x, y, w, h] = s.rects.arm_view;
    const clip = { x, y, width: w, height: h };
    const before = pictureStats(await page.screenshot({ clip }));
    check(before.colours > 200, `${preset}: the 3-D arm view looks blank (${before.colours} colours)`);
    // A drag turns the view: the published orbit changes, and so does the picture.
    const [cx, cy] = centre(s.rects.arm_view);
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) { await page.mouse.move(cx + 14 * k, cy + 3 * k); await sleep(40); }
    await page.mouse.up();
    await sleep(800);
    const turned = (await status(page)).arm_view.orbit;
    check(turned.yaw < s.arm_view.orbit.yaw - 0.5, `${preset}: a drag did not turn the view: ${JSON.stringify(s.arm_view.orbit)} -> ${JSON.stringify(turned)}`);
    await page.screenshot({ path: path.join(shots, `${preset}-turned-1400x900.png`) });
    out[preset] = { colours: before.colours, yaw: +turned.yaw.toFixed(3), pitch: +turned.pitch.toFixed(3) };
    await page.close();
    // Real time with PD, L2 and the proposed law, as a user sees it.
    const config = JSON.parse(fs.readFileSync(path.resolve(`assets/presets/${preset}.json`), "utf8"));
    config.controllers = ["pd", "l2", "proposed"];
    const measured = await measure(browser, base + "index.html#config=" + encodeURIComponent(JSON.stringify(config)),
      { width: 1400, height: 900 });
    check(measured.errors.length === 0, `${preset} real-time page: ${measured.errors.join("; ")}`);
    if (preset === "ur5") {
      check(measured.real_time_factor >= 0.97, `ur5 with PD, L2 and the proposed law: ${measured.real_time_factor.toFixed(3)}x real time, below 0.97x`);
    }
    out[preset].real_time_factor = +measured.real_time_factor.toFixed(3);
    out[preset].browser_fps = +measured.browser_fps.toFixed(1);
  }
  // A URDF dropped on the page opens as a new configuration: the Panda, its fingers held.
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "drop");
  await page.goto(base + "index.html");
  await waitFor("the page to start", async () => (await simTime(page)) > 0.5, 60_000);
  const text = fs.readFileSync(path.resolve("assets/robots/panda.urdf"), "utf8");
  await page.evaluate((text) => {
    const canvas = document.getElementById("the_canvas_id");
    const data = new DataTransfer();
    data.items.add(new File([text], "panda.urdf", { type: "application/xml" }));
    for (const type of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
  }, text);
  await waitFor("the dropped robot to open", async () => (await status(page)).dof === 7, 20_000).catch(() => {});
  const dropped = await status(page);
  check(dropped.dof === 7 && dropped.arm_view.spatial, `a dropped panda.urdf did not open: dof ${dropped.dof}`);
  out.dropped = { dof: dropped.dof, spatial: dropped.arm_view.spatial };
  await page.close();
  return out;
}

/// The same 20 x 20 map natively, `fuzzyarm sweep` on all threads (rayon), timed here so the
/// page's time is compared with it on this machine in this run.
function nativeSweepSeconds() {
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

async function sweepInThePage(browser) {
  // Native before and after the page's sweep: this machine's speed drifts from minute to minute.
  const nativeBefore = nativeSweepSeconds();
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "sweep");
  await page.goto(base + "index.html");
  await waitFor("the sweep page to start", async () => (await simTime(page)) > 0.5, 60_000);
  await page.mouse.click(...centre((await status(page)).rects["sweep.open"]));
  await waitFor("the sweep window", async () => (await status(page)).rects["sweep.start"] !== undefined, 10_000);
  const median = (values) => values.slice().sort((a, b) => a - b)[Math.floor(values.length / 2)];

  // Timed: the page paused, so the workers have every core, as the native sweep had.
  await page.keyboard.press("Space");
  await waitFor("the page to pause", async () => (await status(page)).playing === false, 5_000);
  const timedSweep = async () => {
    await page.mouse.click(...centre((await status(page)).rects["sweep.start"]));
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
  const nativeAfter = nativeSweepSeconds();
  const pair = (page, before, after) => ({ page, native: [before, after], mean: (before + after) / 2 });
  const timings = [pair(done.sweep.seconds, nativeBefore, nativeAfter)];
  if (timings[0].page / timings[0].mean > 2) {
    const again = await timedSweep();
    timings.push(pair(again.sweep.seconds, nativeAfter, nativeSweepSeconds()));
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
  await page.mouse.click(...centre((await status(page)).rects["sweep.start"]));
  await waitFor("the second sweep to start", async () => (await status(page)).sweep?.running === true, 10_000);
  const samples = [];
  let dragged = null;
  for (let k = 0; k < 5; k++) {
    await sleep(2000);
    const s = await status(page);
    samples.push({ fps: s.profile.frames_per_second, rtf: s.real_time_factor, done: s.sweep.done });
    if (k === 2) {
      const [x, y, w, h] = s.rects.c_slider;
      const railX = (value) => x + 6 + (value - 1) / 99 * (100 - 12);
      await page.mouse.move(railX(20), y + h / 2);
      await page.mouse.down();
      await page.mouse.move(railX(60), y + h / 2, { steps: 6 });
      await page.mouse.up();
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

/// The auto-tune on a worker: the issue's task (c, lambda, beta for max|e| after 2 s under
/// 850 N m, 400 runs) from a paused page.
async function tuneInThePage(browser) {
  const page = await pausedPage(browser, "tune");
  await page.mouse.click(...centre((await status(page)).rects["tune.open"]));
  await waitFor("the tune window", async () => (await status(page)).rects["tune.start"] !== undefined, 10_000);
  await page.mouse.click(...centre((await status(page)).rects["tune.start"]));
  await waitFor("the tuning to start", async () => (await status(page)).tune?.running === true, 10_000);
  const running = await status(page);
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

/// The page in a course page on another origin (docs/course-page.html on a second port, the
/// app opened with #lms-origin=): the host hears ready and the step, and a goal met after Show
/// me and Run to end; its commands are answered, a bad configuration with its errors and the
/// configuration unchanged; commands from a third origin (a frame of a third port) are ignored.
async function inACoursePage(browser) {
  const host = await serveDist(path.resolve("docs"));
  const intruderDir = path.resolve("target/web-intruder");
  fs.mkdirSync(intruderDir, { recursive: true });
  fs.writeFileSync(path.join(intruderDir, "index.html"), `<!doctype html><title>intruder</title><script>
    // A frame of a third origin beside the app: commands to it, which it must ignore.
    const app = parent.frames[0];
    app.postMessage({ type: "fuzzyarm:reset", version: 1, id: 98 }, "*");
    app.postMessage({ type: "fuzzyarm:get-state", version: 1, id: 99 }, "*");
    parent.postMessage("intruder:sent", "*");
  </script>`);
  const intruder = await serveDist(intruderDir);
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(page, "course page");
    await page.goto(`${host.base}course-page.html?app=${encodeURIComponent(base + "index.html")}&lesson=l2-bound&step=2`);
    const messages = () => page.evaluate(() => window.fuzzyarmMessages);
    const ofType = async (type) => (await messages()).filter((m) => m.type === `fuzzyarm:${type}`);
    await waitFor("the app's ready and step", async () => (await ofType("step")).length > 0, 60_000);
    const app = page.frames().find((f) => f.url().startsWith(base));
    const appStatus = () => frameStatus(app);
    await waitFor("the app's status", async () => (await appStatus())?.lesson?.step === 2, 30_000);
    const [ready, step] = [(await ofType("ready"))[0], (await ofType("step"))[0]];
    check(ready?.version === 1 && step?.lesson === "l2-bound" && step?.step === 2 &&
          step?.statement?.verb?.display?.["en-US"] === "experienced",
          `ready and step: ${JSON.stringify([ready, step])}`);
    const clickIn = (name) => clickInFrame(page, app, name);
    // Show me applies the solution: the configuration in the app's link changes.
    const hash = () => app.evaluate(() => window.location.hash);
    const unsolved = await hash();
    await clickIn("lesson.show_me");
    await waitFor("Show me", async () => (await hash()) !== unsolved, 10_000);
    check((await hash()).startsWith(`#lms-origin=${encodeURIComponent(new URL(host.base).origin)}&`),
          `the app's link lost its course page: ${(await hash()).slice(0, 60)}`);
    await clickIn("lesson.run_to_end");
    await waitFor("a goal met", async () => (await ofType("goal")).some((g) => g.met === true), 180_000, 250);
    const goal = (await ofType("goal")).find((g) => g.met === true);
    check(goal.lesson === "l2-bound" && goal.step === 2 && goal.conditions.length > 0 &&
          goal.conditions.every((c) => c.holds === true) && goal.statement.result.success === true &&
          goal.statement.result.score.scaled === 1 && goal.statement.actor === undefined,
          `the goal: ${JSON.stringify(goal)}`);
    await page.screenshot({ path: path.join(shots, "course-page-1400x900.png") });
    // A third origin's commands: no reset, no answer.
    const t0 = (await appStatus()).t;
    await page.evaluate((src) => {
      window.addEventListener("message", (e) => { if (e.data === "intruder:sent") window.intruderSent = true; });
      const frame = document.createElement("iframe");
      frame.src = src;
      frame.style.display = "none";
      document.body.append(frame);
    }, intruder.base + "index.html");
    await waitFor("the third origin's commands", async () => page.evaluate(() => window.intruderSent === true), 10_000);
    await sleep(2000);
    const after = await appStatus();
    const answered = (await messages()).filter((m) => m.id === 98 || m.id === 99);
    // After Run to end the runs stand at the horizon: a reset would bring them back under it.
    check(answered.length === 0 && t0 > 5 && after.t >= t0,
          `a third origin was heard: ${JSON.stringify(answered)}, t ${t0} -> ${after.t}`);
    // An app frame told another origin (the third port's) posts nothing this page receives.
    await page.evaluate((src) => {
      window.fromElsewhere = [];
      const frame = document.createElement("iframe");
      window.addEventListener("message", (e) => { if (e.source === frame.contentWindow) window.fromElsewhere.push(e.data); });
      frame.id = "elsewhere";
      frame.src = src;
      document.body.append(frame);
    }, `${base}index.html#lms-origin=${encodeURIComponent(new URL(intruder.base).origin)}`);
    const elsewhereTime = async () => {
      const frame = page.frames().find((f) => f !== app && f.url().startsWith(base));
      return frame ? frame.evaluate(() => Number(document.getElementById("the_canvas_id")?.dataset.simTime ?? "NaN")).catch(() => NaN) : NaN;
    };
    await waitFor("the other frame's app", async () => (await elsewhereTime()) > 0.5, 60_000);
    const leaked = await page.evaluate(() => window.fromElsewhere);
    check(leaked.length === 0, `an app told another origin posted to this page: ${JSON.stringify(leaked)}`);
    await page.evaluate(() => document.getElementById("elsewhere").remove());
    // The host's own commands: answered once each; a bad configuration refused by field.
    await page.evaluate(() => window.fuzzyarmSend("get-state"));
    await waitFor("the state", async () => (await ofType("state")).length > 0, 10_000);
    const state = (await ofType("state"))[0].state;
    const bad = structuredClone(state.config);
    bad.control.c = -3;
    await page.evaluate((config) => window.fuzzyarmSend("load-config", { config }), bad);
    await waitFor("the refusal", async () => (await ofType("error")).length > 0, 10_000);
    const refusal = (await ofType("error"))[0];
    const unchanged = (await appStatus()).c === state.config.control.c;
    check(refusal.command === "load-config" && refusal.errors.some((e) => e.path === "control.c") && unchanged,
          `load-config with a bad document: ${JSON.stringify(refusal)}, unchanged ${unchanged}`);
    const types = (await messages()).map((m) => m.type);
    await page.close();
    return { types, goal_conditions: goal.conditions.length, refusal: refusal.errors.map((e) => `${e.path}: ${e.message}`) };
  } finally {
    host.close();
    intruder.close();
  }
}

/// A lesson's SCORM 1.2 package (`fuzzyarm scorm`) in an LMS page with scorm-again's SCORM 1.2
/// runtime as its API, as LMSs embed it. The launcher initialises and marks the lesson
/// incomplete; the first goal met commits a score of 50; leaving then finishes it incomplete
/// and suspended with that step kept. Launched again on what the LMS kept, the second goal makes
/// it passed with 100. The runtime logs its errors, which fail the test.
async function scormInAnLms(browser) {
  const lms = path.resolve("target/scorm-lms");
  fs.rmSync(lms, { recursive: true, force: true });
  fs.mkdirSync(path.join(lms, "package"), { recursive: true });
  const zip = path.join(lms, "l2-bound.zip");
  const cli = process.env.FUZZYARM_CLI ?? path.resolve("target/release/fuzzyarm");
  const made = spawnSync(cli, ["scorm", "--lesson", "l2-bound", "--out", zip, "--web", dist], { encoding: "utf8" });
  if (made.status !== 0) throw new Error(`fuzzyarm scorm failed: ${made.stderr}`);
  const unzipped = spawnSync("python3", ["-m", "zipfile", "-e", zip, path.join(lms, "package")], { encoding: "utf8" });
  if (unzipped.status !== 0) throw new Error(`the package does not unzip: ${unzipped.stderr}`);
  const manifest = fs.readFileSync(path.join(lms, "package", "imsmanifest.xml"), "utf8");
  check(manifest.includes("<schemaversion>1.2</schemaversion>") && manifest.includes('adlcp:scormtype="sco" href="launcher.html"'),
        "the manifest is not a SCORM 1.2 one with the launcher as its SCO");
  fs.copyFileSync(path.resolve("node_modules/scorm-again/dist/scorm12.js"), path.join(lms, "scorm12.js"));
  // The LMS: a runtime per launch (on what the last one kept), the SCO in a frame; each commit's
  // values and each call, as the LMS would have them.
  fs.writeFileSync(path.join(lms, "index.html"), `<!doctype html><title>an LMS</title><link rel="icon" href="data:,">
    <script src="scorm12.js"></script>
    <script>
      window.commits = [];
      window.calls = [];
      window.launch = (kept) => {
        window.API = new Scorm12API({ autocommit: false, logLevel: 4 });
        if (kept) window.API.loadFromJSON(kept);
        const core = () => window.API.cmi.core;
        for (const call of ["LMSInitialize", "LMSCommit", "LMSFinish"]) window.API.on(call, () => window.calls.push(call));
        window.API.on("LMSCommit", () => window.commits.push({ status: core().lesson_status, raw: core().score.raw }));
        // Write-only in SCORM 1.2: the LMS sees it as it is set.
        window.API.on("LMSSetValue.cmi.core.exit", (element, value) => { window.exit = value; });
        const frame = document.createElement("iframe");
        frame.id = "sco";
        frame.src = "package/launcher.html";
        frame.style = "width: 1380px; height: 860px; border: 0";
        document.body.append(frame);
      };
      window.leave = () => document.getElementById("sco").remove();
      window.kept = () => {
        const core = window.API.cmi.core;
        return { core: { lesson_status: core.lesson_status, score: { raw: core.score.raw } }, suspend_data: window.API.cmi.suspend_data,
                 exit: window.exit };
      };
    </script>`);
  const site = await serveDist(lms);
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    watch(page, "scorm");
    await page.goto(site.base + "index.html");
    const lmsState = () => page.evaluate(() => ({ status: window.API.cmi.core.lesson_status, raw: window.API.cmi.core.score.raw,
                                                  calls: window.calls, commits: window.commits }));
    const appFrame = () => page.frames().find((f) => f.url().includes("/package/index.html"));
    const appStatus = async () => (appFrame() ? frameStatus(appFrame()) : null);
    const clickIn = (name) => clickInFrame(page, appFrame(), name);
    const atStep = (k) => waitFor(`step ${k}`, async () => (await appStatus())?.lesson?.step === k, 60_000);
    const meetGoal = async (k) => {
      const hash = () => appFrame().evaluate(() => window.location.hash);
      const unsolved = await hash();
      await clickIn("lesson.show_me");
      await waitFor(`step ${k}: Show me`, async () => (await hash()) !== unsolved, 10_000);
      await clickIn("lesson.run_to_end");
      await waitFor(`step ${k}: the goal met`, async () => (await appStatus()).lesson.goal === "met", 180_000, 250);
    };
    // The first launch: step 2's goal, then away.
    await page.evaluate(() => window.launch(null));
    await waitFor("LMSInitialize and incomplete", async () => (await lmsState()).status === "incomplete", 30_000);
    await atStep(1);
    check((await appStatus()).lesson.name === "l2-bound", "the package opened another lesson");
    await clickIn("lesson.next");
    await atStep(2);
    await meetGoal(2);
    await waitFor("the first goal committed", async () => (await lmsState()).commits.some((c) => c.raw === "50"), 10_000);
    await page.evaluate(() => window.leave());
    await waitFor("LMSFinish", async () => (await lmsState()).calls.includes("LMSFinish"), 10_000);
    const kept = await page.evaluate(() => window.kept());
    check(kept.core.lesson_status === "incomplete" && kept.core.score.raw === "50" && kept.suspend_data === "2" && kept.exit === "suspend",
          `left after one goal: ${JSON.stringify(kept)}`);
    // The second launch, on what the LMS kept: step 3's goal passes it.
    const firstCalls = (await lmsState()).calls.length;
    await page.evaluate((kept) => window.launch(kept), { core: kept.core, suspend_data: kept.suspend_data });
    await atStep(1);
    await clickIn("lesson.next");
    await atStep(2);
    await clickIn("lesson.next");
    await atStep(3);
    await meetGoal(3);
    await waitFor("passed", async () => (await lmsState()).commits.some((c) => c.status === "passed" && c.raw === "100"), 10_000);
    await page.screenshot({ path: path.join(shots, "scorm-lms-1400x900.png") });
    await page.evaluate(() => window.leave());
    await waitFor("the second LMSFinish", async () => (await lmsState()).calls.filter((c) => c === "LMSFinish").length === 2, 10_000);
    const left = await page.evaluate(() => window.kept());
    const state = await lmsState();
    const second = state.calls.slice(firstCalls);
    check(left.core.lesson_status === "passed" && left.core.score.raw === "100" && left.exit === "",
          `left passed: ${JSON.stringify(left)}`);
    check(second[0] === "LMSInitialize" && second.at(-1) === "LMSFinish" && second.filter((c) => c === "LMSFinish").length === 1,
          `the second launch's calls: ${JSON.stringify(second)}`);
    await page.close();
    return { first_leave: kept, second_leave: left, commits: state.commits.length, package_bytes: fs.statSync(zip).size };
  } finally {
    site.close();
  }
}

/// A robust tuning in the page: the Auto-tune window's defaults over uncertain plants (c,
/// lambda and beta for the worst max|e| after 2 s over 16 plants of mass scale 0.7..1.5 and
/// friction 0..60 N m, the box's corners among them, with peak |tau| <= 850 N m on each) on one
/// worker, then the start and the best checked on 64 fresh plants on the workers.
/// E2E_ROBUST_TUNE_POINTS sets the budget: 40 points here; the issue's measurement spends the
/// command line's 400, which take minutes.
async function robustTuneInThePage(browser) {
  const points = Number(process.env.E2E_ROBUST_TUNE_POINTS ?? 40);
  const page = await pausedPage(browser, "robust tune");
  await page.mouse.click(...centre((await status(page)).rects["tune.open"]));
  await waitFor("the tune window", async () => (await status(page)).rects["tune.robust"] !== undefined, 10_000);
  await page.mouse.click(...centre((await status(page)).rects["tune.robust"]));
  await sleep(400);
  // A click on a drag value edits it as text.
  await page.mouse.click(...centre((await status(page)).rects["tune.evaluations"]));
  await sleep(300);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(String(points));
  await page.keyboard.press("Enter");
  await sleep(400);
  await page.mouse.click(...centre((await status(page)).rects["tune.start"]));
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
async function robustnessInThePage(browser) {
  const page = await pausedPage(browser, "robustness");
  await page.mouse.click(...centre((await status(page)).rects["robust.open"]));
  await waitFor("the robustness window", async () => (await status(page)).rects["robust.start"] !== undefined, 10_000);
  await page.mouse.click(...centre((await status(page)).rects["robust.start"]));
  await waitFor("the plants to start", async () => (await status(page)).robustness?.running === true, 10_000);
  const running = await status(page);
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

/// A browser without workers: the same sweep in the page's frames, and the window says so.
async function sweepWithoutWorkers(browser) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "sweep without workers");
  await page.addInitScript(() => { delete window.Worker; });
  await page.goto(base + "index.html");
  await waitFor("the page without workers to start", async () => (await simTime(page)) > 0.5, 60_000);
  await page.mouse.click(...centre((await status(page)).rects["sweep.open"]));
  await waitFor("the sweep window", async () => (await status(page)).rects["sweep.start"] !== undefined, 10_000);
  await page.mouse.click(...centre((await status(page)).rects["sweep.start"]));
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

// E2E_ONLY=name,name runs only those sections (while writing one); CI runs them all.
/// A GIF's frames as a viewer shows them (each drawn over the last, its transparent pixels
/// showing the one before), with their delays (1/100 s) and the global palette.
function gifFrames(bytes) {
  const reader = new omggif.GifReader(bytes);
  const pixels = new Uint8Array(reader.width * reader.height * 4);
  const frames = [];
  for (let k = 0; k < reader.numFrames(); k++) {
    reader.decodeAndBlitFrameRGBA(k, pixels);
    frames.push({ rgba: pixels.slice(), delay: reader.frameInfo(k).delay });
  }
  const info = reader.frameInfo(0);
  const palette = [];
  // The last entry is the transparent one, never shown.
  for (let i = 0; i < info.palette_size - 1; i++) {
    const at = info.palette_offset + 3 * i;
    palette.push([bytes[at], bytes[at + 1], bytes[at + 2]]);
  }
  return { width: reader.width, height: reader.height, frames, palette };
}

/// The pixels of `frame` that are not the picture's colour through `palette` (farther from it,
/// squared RGB distance, than its nearest entry): 0 when the frame is the picture.
function offPalettePixels(picture, frame, palette) {
  const nearest = new Map();
  let off = 0;
  for (let i = 0; i < frame.length; i += 4) {
    const key = (picture[i] << 16) | (picture[i + 1] << 8) | picture[i + 2];
    let best = nearest.get(key);
    if (best === undefined) {
      best = Infinity;
      for (const e of palette) {
        best = Math.min(best, (e[0] - picture[i]) ** 2 + (e[1] - picture[i + 1]) ** 2 + (e[2] - picture[i + 2]) ** 2);
      }
      nearest.set(key, best);
    }
    const d = (frame[i] - picture[i]) ** 2 + (frame[i + 1] - picture[i + 1]) ** 2 + (frame[i + 2] - picture[i + 2]) ** 2;
    if (d > best) off++;
  }
  return off;
}

/// Record in the page, as a teacher makes a clip for a slide: the duration typed into the
/// Record menu, Start. The live view pauses, Play is not taken, the bar shows the progress, and
/// a GIF of seconds x 25 frames downloads. Decoded here: each frame lasts 1/25 s, the frames
/// move, and the last is Save PNG's "arm and plots" picture at its time through the clip's
/// palette. A second recording is cancelled: nothing downloads. E2E_RECORD_SECONDS sets the
/// duration (2 s here; the closing note's measurement records 10 s).
async function recordInThePage(browser) {
  const seconds = Number(process.env.E2E_RECORD_SECONDS ?? 2);
  const page = await pausedPage(browser, "record");
  const rect = async (name) => (await status(page)).rects[name];
  const openMenu = async () => {
    await page.mouse.click(...centre(await rect("record.menu")));
    await waitFor("the Record menu", async () => (await rect("record.start")) !== undefined, 5_000);
  };
  await openMenu();
  // A click on a drag value edits it as text.
  await page.mouse.click(...centre(await rect("record.seconds")));
  await sleep(300);

  await page.keyboard.press("Control+A");
  await page.keyboard.type(String(seconds));
  await page.keyboard.press("Enter");
  await sleep(300);
  const before = await status(page);
  const downloaded = page.waitForEvent("download", { timeout: 900_000 });
  // Should a step below throw, the page closes and this wait fails too: reported once, there.
  downloaded.catch(() => {});
  const started = Date.now();
  await page.mouse.click(...centre(await rect("record.start")));
  await waitFor("the recording to start", async () => (await status(page)).video?.recording != null, 10_000);
  await page.keyboard.press("Space");
  await sleep(1500);
  const during = await status(page);
  check(during.playing === false, "Play was taken while recording");
  check(during.video.recording?.frames === seconds * 25 && during.video.recording.frame > 0,
        `the recording does not progress: ${JSON.stringify(during.video)}`);
  check(during.rects["record.cancel"] !== undefined, "no Cancel while recording");
  await page.screenshot({ path: path.join(shots, "record-1400x900.png") });
  const download = await downloaded;
  const wallSeconds = (Date.now() - started) / 1000;
  const file = path.join(shots, "record.gif");
  await download.saveAs(file);
  await waitFor("the recording to end", async () => (await status(page)).video.recording === null, 10_000);
  const done = await status(page);
  const clip = gifFrames(fs.readFileSync(file));
  check(download.suggestedFilename() === "paper-friction-clip.gif", `the clip is named ${download.suggestedFilename()}`);
  check(clip.frames.length === seconds * 25 && done.video.last.frames === seconds * 25,
        `${clip.frames.length} frames, not ${seconds * 25}`);
  check(clip.frames.every((f) => f.delay === 4), "a frame does not last 1/25 s");
  const t0 = before.t;
  const [first, last] = done.video.last.times;
  check(Math.abs(first - t0) < 1e-9 && Math.abs(last - (t0 + seconds - 1 / 25)) < 1e-6 && Math.abs(done.t - last) < 1e-9,
        `the frames are not at t0 + k / 25: ${JSON.stringify(done.video.last.times)} from ${t0}, now ${done.t}`);
  let still = 0;
  for (let k = 1; k < clip.frames.length; k++) {
    if (Buffer.compare(clip.frames[k].rgba, clip.frames[k - 1].rgba) === 0) still++;
  }
  check(still === 0, `${still} frames repeat the one before`);

  // Save PNG at the last frame's time, once the message is gone (it moves the views down).
  await page.mouse.click(...centre(await rect("notice.dismiss")));
  await sleep(500);
  await downloadPicture(page, "arm and plots", "record-views.png");
  const picture = PNG.sync.read(fs.readFileSync(path.join(shots, "record-views.png")));
  const sameSize = check(picture.width === clip.width && picture.height === clip.height,
                         `Save PNG's picture is ${picture.width}x${picture.height}, the clip ${clip.width}x${clip.height}`);
  const lastFrame = clip.frames[clip.frames.length - 1].rgba;
  const off = sameSize ? offPalettePixels(picture.data, lastFrame, clip.palette) : -1;
  const offFirst = sameSize ? offPalettePixels(picture.data, clip.frames[0].rgba, clip.palette) : -1;
  check(off === 0, `${off} pixels of the last frame are not Save PNG's picture through the palette`);
  check(offFirst > 1000, `the first frame is Save PNG's picture too (${offFirst} pixels differ)`);

  // Cancel: nothing downloads, the recording stops, the page says so.
  await page.mouse.click(...centre(await rect("notice.dismiss"))).catch(() => {});
  await sleep(300);
  let cancelledDownload = false;
  page.on("download", () => { cancelledDownload = true; });
  await openMenu();
  await page.mouse.click(...centre(await rect("record.start")));
  await waitFor("the second recording", async () => (await status(page)).video?.recording?.frame > 2, 60_000);
  await page.mouse.click(...centre(await rect("record.cancel")));
  await waitFor("the cancel", async () => (await status(page)).video.recording === null, 10_000);
  await sleep(1000);
  check(!cancelledDownload, "a cancelled recording downloaded a clip");
  await page.close();
  return { seconds, frames: clip.frames.length, size: [clip.width, clip.height], bytes: fs.statSync(file).size,
           wall_seconds: +wallSeconds.toFixed(1), app_wall_seconds: +done.video.last.wall_seconds.toFixed(1),
           off_palette_pixels: off, first_frame_off_palette: offFirst };
}

const sections = { recordInThePage, inACoursePage, scormInAnLms, sweepInThePage, sweepWithoutWorkers, tuneInThePage, robustTuneInThePage, robustnessInThePage, predictionInThePage, onAPhone, lessonsFromOutside, lessonsFromTheirLinks, onATablet, robotsInThePage, embeddedUnderASubpath };
const only = process.env.E2E_ONLY?.split(",").filter(Boolean);
/// A section's wall time, in the results: where the test's minutes go.
results.section_seconds = {};
async function timedSection(name, run) {
  const started = Date.now();
  try { return await run(); } finally { results.section_seconds[name] = Math.round((Date.now() - started) / 1000); }
}
if (only && process.env.CI) problems.push("E2E_ONLY is set under CI: every section must run");

try {
  if (only) {
    for (const name of only) {
      if (!sections[name]) throw new Error(`no section ${name}; the sections are ${Object.keys(sections).join(", ")}`);
      results[name] = await timedSection(name, () => sections[name](browser));
    }
  } else {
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
  const [x, y, w, h] = first.rects.c_slider;
  // egui's slider rail is the widget's first `slider_width` (100) points; c spans 1..100 linearly.
  const railX = (value) => x + 6 + (value - 1) / 99 * (100 - 12);
  await page.mouse.move(railX(20), y + h / 2);
  await page.mouse.down();
  await page.mouse.move(railX(90), y + h / 2, { steps: 12 });
  await page.mouse.up();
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

  // A shared link with values outside every slider's range runs exactly as written: neither
  // the fragment nor the published gains change while it plays.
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
  check(JSON.stringify(gains(statusBefore)) === JSON.stringify({ c: 150, beta: 2e6, coulomb: 80, smc_k: 700 }),
        `the shared link's gains were changed on load: ${JSON.stringify(gains(statusBefore))}`);
  check(JSON.stringify(gains(statusAfter)) === JSON.stringify(gains(statusBefore)),
        `the shared link's gains changed while playing: ${JSON.stringify(gains(statusAfter))}`);
  const sharedConfig = JSON.parse(decodeURIComponent(fragmentAfter.slice("#config=".length)));
  check(JSON.stringify(sharedConfig) === JSON.stringify(shared), "the fragment no longer holds the shared configuration");
  await outside.close();

  // At each classroom size the plots lie inside the canvas (nothing clipped at the right or
  // bottom edge), and the page is not blank.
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

  // Real time in this browser (SwiftShader, no GPU): all five controllers keep 1x at both
  // classroom sizes, and the proposed law alone keeps 10x, over 5 s after a 4 s warm-up. The
  // frame rate and the frame profile are reported beside them.
  // Alone in the browser: the first page still plays, and would share the two cores.
  await page.close();
  results.real_time = [];
  results.section_seconds.first_page = Math.round((Date.now() - started) / 1000);
  const realTimeStarted = Date.now();
  for (const { label, url, options, least, runs } of realTimeCases(base)) {
    const r = await measure(browser, url, options);
    const gained = r.simulated_per_wall;
    results.real_time.push({ label, size: `${r.width}x${r.height}`, speed: r.speed, simulated_per_wall: +gained.toFixed(3),
                             browser_fps: +r.browser_fps.toFixed(2), profile: r.profile });
    check(r.errors.length === 0, `${label} ${r.width}x${r.height}: page errors ${r.errors.join("; ")}`);
    check(r.runs === runs, `${label}: ${r.runs} runs, not ${runs}`);
    check(gained >= least, `${label} at ${r.width}x${r.height}, ${r.speed}x: ${gained.toFixed(3)} simulated s per wall s, below ${least}`);
  }

  // The sweep map of the workbench, 20 x 20 cells of (c, beta) for the proposed law, on the
  // page's batch workers (src/app/pool.rs). Paused, every core works: the map is timed against
  // `fuzzyarm sweep` on all threads, run just before and just after it. Then playing: a core is
  // kept and each worker rests as long as its cell took, so the live runs keep real time and a
  // drag applies. Without workers (Worker deleted from the page) the frames compute it.
  results.section_seconds.real_time = Math.round((Date.now() - realTimeStarted) / 1000);
  results.sweep = await timedSection("sweep", () => sweepInThePage(browser));
  results.sweep_without_workers = await timedSection("sweep_without_workers", () => sweepWithoutWorkers(browser));
  results.tune = await timedSection("tune", () => tuneInThePage(browser));
  // Over uncertain plants, then checked on fresh ones.
  results.robust_tune = await timedSection("robust_tune", () => robustTuneInThePage(browser));
  // The robustness window: every plant on the workers, the worst loaded live.
  results.robustness = await timedSection("robustness", () => robustnessInThePage(browser));

  // Embedded in a course page: the same dist/ served under a subpath, opened with only the
  // arm and the error plot at an iframe's 800x450.
  results.embed = await timedSection("embed", () => embeddedUnderASubpath(browser));
  // In a course page on another origin, which hears the steps and goals and sends commands.
  results.course_page = await timedSection("course_page", () => inACoursePage(browser));
  // A lesson's SCORM package in an LMS page with scorm-again's runtime.
  results.scorm = await timedSection("scorm", () => scormInAnLms(browser));
  results.record = await timedSection("record", () => recordInThePage(browser));

  // Lessons from their links: all at the root, one walked under the subpath.
  results.lessons = await timedSection("lessons", () => lessonsFromTheirLinks(browser));

  // A prediction step: no run before the choice, the reveal after it.
  results.prediction = await timedSection("prediction", () => predictionInThePage(browser));

  // Lessons not compiled in: from the site's lessons/ folder and index, from #lesson-url=,
  // and broken ones that list their problems.
  results.lessons_from_outside = await timedSection("lessons_from_outside", () => lessonsFromOutside(browser));

  // A tablet: Chromium's mobile emulation with touch events at 1024x768. A tap on the
  // transport, a finger drag on a slider, a pinch and a one-finger drag in the arm view.
  results.touch = await timedSection("touch", () => onATablet(browser));

  // A phone and a tablet in portrait: the one-column layout, scrolled, a slider and a lesson
  // by touch.
  results.phone = await timedSection("phone", () => onAPhone(browser));

  // The robots from URDF: ur5 and panda from their links in 3-D, turned by a drag; ur5 keeps
  // real time with PD, L2 and the proposed law; a dropped .urdf opens.
  results.robots = await timedSection("robots", () => robotsInThePage(browser));
  }
} catch (error) {
  problems.push(String(error?.stack ?? error));
} finally {
  await browser.close();
  close();
}

console.log(JSON.stringify(results, null, 2));
if (problems.length) {
  console.error(`web e2e: ${problems.length} problem(s):\n- ` + problems.join("\n- "));
  console.log("0 passed, 1 failed");
  process.exit(1);
}
console.log("web e2e: page loads, draws, simulates, reacts to the slider and keys, and round-trips its URL");
console.log("1 passed, 0 failed");
