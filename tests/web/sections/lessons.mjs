// Lessons: every shipped lesson from its link, one walked to its goal under a subpath; a
// prediction step; lessons that are not compiled in (the site's, at a URL, broken ones).

import { serveDist } from "../serve.mjs";
import { status, sleep, waitFor, centre, downloadPicture, clickPlace } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";

/// Every shipped lesson opens from its link at the site root and under a subpath; one is walked
/// there:
/// opened at its last step, "Show me" and "Run to end" meet the goal, Previous moves back, and
/// the fragment keeps the step so a reload reopens it. Then the lesson as an embedded view.
async function lessonsFromTheirLinks(ctx) {
  const { browser, base, dist, shots, check, watch } = ctx;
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
    await clickPlace(page, "lesson.show_me");
    await waitFor("Show me to restart the step", async () => (await status(page)).t < 1, 10_000);
    await sleep(300);
    await clickPlace(page, "lesson.run_to_end");
    const started = Date.now();
    await waitFor("the goal to be judged", async () => (await status(page)).lesson.goal !== "waiting", 120_000);
    const judged = await status(page);
    check(judged.lesson.goal === "met", `Show me and Run to end left the goal ${judged.lesson.goal}`);
    await page.screenshot({ path: path.join(shots, "lesson-1400x900.png") });
    const hash = await page.evaluate(() => window.location.hash);
    check(hash.startsWith("#lesson=chattering&step=3&config="), `the fragment lost the lesson: ${hash.slice(0, 50)}`);
    // A picture of the highlighted torque plot for the handout: a download of a PNG.
    const picture = await downloadPicture(ctx, page, "torque tau", "lesson-torque.png");
    // The saved picture's notice opens a row in the top bar, which moves the panel down: the
    // click waits for the panel's new place.
    await waitFor("the picture's notice", async () => /^saved/.test((await status(page)).notice ?? ""), 10_000);
    await sleep(300);
    await clickPlace(page, "lesson.previous");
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

/// A prediction step in the page: the runs wait at t = 0 until a choice is tapped, then run;
/// the reveal shows the measured answer beside it.
async function predictionInThePage(ctx) {
  const { browser, base, shots, check, watch } = ctx;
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
  await clickPlace(page, "predict.choice.smaller");
  await waitFor("the runs to start", async () => (await status(page)).t > 0.1, 10_000);
  check((await status(page)).lesson.predict.measured === null, "revealed before the judging time");
  await clickPlace(page, "predict.run_to_end");
  await waitFor("the reveal", async () => (await status(page)).lesson.predict.measured !== null, 120_000);
  const revealed = (await status(page)).lesson.predict;
  check(revealed.chosen === "smaller" && revealed.measured.answer === "larger" && revealed.right === false,
        `the reveal: ${JSON.stringify(revealed)}`);
  await page.screenshot({ path: path.join(shots, "predict-1400x900.png") });
  await page.close();
  return { chosen: revealed.chosen, measured: revealed.measured, right: revealed.right };
}

/// Lessons that are not compiled in, as a teacher deploys them: a copy of dist/ under a subpath
/// with a lesson file added to lessons/ and its name to lessons/index.json, another lesson at a
/// URL (#lesson-url=), and broken ones of each kind, which list their problems and change nothing.
async function lessonsFromOutside(ctx) {
  const { browser, dist, shots, check, watch } = ctx;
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
    await clickPlace(page, "lessons_menu.teachers-own");
    await waitFor("the site's lesson to open", async () => (await status(page))?.lesson?.name === "teachers-own", 10_000);
    const opened = (await status(page)).lesson;
    check(opened.source === "site" && opened.title === own.steps[0].title, `the site's lesson opened as ${JSON.stringify(opened)}`);
    const hash = await page.evaluate(() => window.location.hash);
    check(hash.startsWith("#lesson=teachers-own&step=1&config="), `the fragment does not name the site's lesson: ${hash.slice(0, 50)}`);
    // The broken one from the menu: its problems by path, the lesson, the configuration and
    // the runs unchanged.
    const unbroken = await status(page);
    await clickPlace(page, "lessons_menu");
    await waitFor("the Lessons menu", async () => (await status(page)).rects["lessons_menu.broken-one"] !== undefined, 5_000);
    await clickPlace(page, "lessons_menu.broken-one");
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

export const sections = [
  // Lessons from their links: all at the root, one walked under the subpath.
  { name: "lessonsFromTheirLinks", key: "lessons", run: lessonsFromTheirLinks },
  // A prediction step: no run before the choice, the reveal after it.
  { name: "predictionInThePage", key: "prediction", run: predictionInThePage },
  // Lessons not compiled in: from the site's lessons/ folder and index, from #lesson-url=,
  // and broken ones that list their problems.
  { name: "lessonsFromOutside", key: "lessons_from_outside", run: lessonsFromOutside },
];
