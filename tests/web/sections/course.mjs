// The page in a course: in a course page on another origin, which hears the steps and goals
// and sends commands; and a lesson's SCORM 1.2 package in an LMS page under scorm-again.

import { serveDist } from "../serve.mjs";
import { status, sleep, waitFor, frameStatus, clickInFrame } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";
import { spawnSync } from "node:child_process";

/// The page in a course page on another origin (docs/course-page.html on a second port, the
/// app opened with #lms-origin=): the host hears ready and the step, and a goal met after Show
/// me and Run to end; its commands are answered, a bad configuration with its errors and the
/// configuration unchanged; commands from a third origin (a frame of a third port) are ignored.
async function inACoursePage(ctx) {
  const { browser, base, shots, check, watch } = ctx;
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
async function scormInAnLms(ctx) {
  const { browser, dist, shots, check, watch } = ctx;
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

export const sections = [
  // In a course page on another origin, which hears the steps and goals and sends commands.
  { name: "inACoursePage", key: "course_page", run: inACoursePage },
  // A lesson's SCORM package in an LMS page with scorm-again's runtime.
  { name: "scormInAnLms", key: "scorm", run: scormInAnLms },
];
