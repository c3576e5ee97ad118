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
// The checks are sections, one file an area under tests/web/sections/ (main-page, workbench,
// embed, course, record, lessons, touch, robots, push, law, access), each registered once in its file's
// `sections`; what they share is in tests/web/lib.mjs. This file serves dist/, starts the
// browser and runs the sections in order, each given the run's context and printing its time.
// E2E_ONLY=name,name runs only those sections, in that order (while writing one); CI runs
// them all.
// Usage: node tests/web/e2e.mjs [dist-dir]   (screenshots in target/web-screenshots/)
import { chromium } from "playwright-core";
import { launchChromium, serveDist } from "./serve.mjs";
import { testContext } from "./lib.mjs";
import { sections as mainPage } from "./sections/main-page.mjs";
import { sections as workbench } from "./sections/workbench.mjs";
import { sections as embed } from "./sections/embed.mjs";
import { sections as course } from "./sections/course.mjs";
import { sections as record } from "./sections/record.mjs";
import { sections as lessons } from "./sections/lessons.mjs";
import { sections as touch } from "./sections/touch.mjs";
import { sections as robots } from "./sections/robots.mjs";
import { sections as push } from "./sections/push.mjs";
import { sections as law } from "./sections/law.mjs";
import { sections as access } from "./sections/access.mjs";
import { sections as lang } from "./sections/lang.mjs";
import { sections as logs } from "./sections/logs.mjs";
import fs from "node:fs";
import path from "node:path";

const dist = path.resolve(process.argv[2] ?? "dist");
const shots = path.resolve("target/web-screenshots");
fs.mkdirSync(shots, { recursive: true });
const { base, close } = await serveDist(dist);

const browser = await launchChromium(chromium);
const ctx = testContext({ browser, base, dist, shots });
const { problems, results } = ctx;

/// Every section, in the order a full run takes them: `name` is the one E2E_ONLY takes, `key`
/// where a full run puts its result (what `run(ctx)` returns, if anything) and its time.
const sections = [...mainPage, ...workbench, ...embed, ...course, ...record, ...lessons, ...touch, ...robots, ...push, ...law, ...logs, ...access, ...lang];
const only = process.env.E2E_ONLY?.split(",").filter(Boolean);
/// A section's wall time, in the results: where the test's minutes go.
results.section_seconds = {};
async function runSection(section, key) {
  const started = Date.now();
  try {
    const result = await section.run(ctx);
    if (result !== undefined) results[key] = result;
  } finally {
    const seconds = (Date.now() - started) / 1000;
    results.section_seconds[key] = Math.round(seconds);
    console.log(`== section ${section.name}: ${seconds.toFixed(1)} s`);
  }
}
if (only && process.env.CI) problems.push("E2E_ONLY is set under CI: every section must run");

try {
  for (const field of ["name", "key"]) {
    const values = sections.map((s) => s[field]);
    const twice = values.filter((v, k) => values.indexOf(v) !== k);
    if (twice.length) throw new Error(`sections registered twice by ${field}: ${twice.join(", ")}`);
  }
  if (only) {
    for (const name of only) {
      const section = sections.find((s) => s.name === name);
      if (!section) throw new Error(`no section ${name}; the sections are ${sections.map((s) => s.name).join(", ")}`);
      // Asked for by name, a section's result and time are under that name.
      await runSection(section, name);
    }
  } else {
    for (const section of sections) await runSection(section, section.key);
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
