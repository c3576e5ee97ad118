// Pushing the arm with the mouse: a Ctrl-drag on the planar arm's second link pushes it, the
// status says the push acts and d_hat rises to meet it, each sample of the force acts from the
// step after the frame that read the pointer, real time holds, and the push is recorded into the
// page's link. On a phone a long press pushes the same link.

import { status, simTime, sleep, waitFor, centre } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";

/// The planar arm held at a pose, friction off, the proposed law's observer fast (beta = 8000:
/// a constant torque met in about 0.5 s, crates/fuzzyarm-core/tests/pushes.rs).
function heldArm() {
  const config = JSON.parse(fs.readFileSync("assets/presets/paper-nominal.json", "utf8"));
  config.trajectory = [0.3, 0.5].map((offset) => ({ kind: "sine", amplitude: 0, angular_frequency: 0, phase: 0, offset }));
  config.controllers = ["proposed", "l2"];
  config.control.observer.beta = 8000;
  // Every step recorded, so the first sample a push acts in is in the record.
  config.simulation.record_rate = 1 / config.simulation.dt;
  return config;
}

async function pushInThePage({ browser, base, shots, results, check, watch }) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "push page");
  await page.goto(base + "index.html#config=" + encodeURIComponent(JSON.stringify(heldArm())));
  await waitFor("the held arm to settle", async () => (await simTime(page)) > 1.5, 60_000);
  const link2 = (await status(page)).rects["arm_view.segment1"];
  check(link2 !== undefined, "the arm view publishes where link 2 is");
  if (!link2) return;
  const [x, y] = centre(link2);
  await page.keyboard.down("Control");
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 40, y + 32, { steps: 8 });
  const grabbed = await simTime(page);
  // Held for 4 s of the page's clock, the pointer still. Each status: the newest sample of
  // the force acts from the step after the frame that read the pointer, and the first step the
  // run recorded from then on carried that force to the plant, within a control period of the
  // frame's time.
  const rtf = [];
  const timing = { samples: 0, latest: 0, recorded: 0 };
  const until = Date.now() + 4000;
  while (Date.now() < until) {
    await sleep(500);
    const s = await status(page);
    rtf.push(s.real_time_factor);
    const push = s.arm_view.push;
    const t = push?.timing;
    if (!t || !Number.isFinite(t.acts_from)) continue;
    timing.samples += 1;
    check(t.acts_from > t.read_at, `a sample read at ${t.read_at} s acts from ${t.acts_from} s, not after it`);
    if (!Number.isFinite(t.first_recorded_at)) continue;
    const after = t.first_recorded_at - t.read_at;
    timing.recorded += 1;
    timing.latest = Math.max(timing.latest, after);
    check(after <= t.control_period * (1 + 1e-9), `the force read at ${t.read_at} s reached the plant at ${t.first_recorded_at} s, later than the next control period (${t.control_period} s)`);
    check(t.first_recorded_force.every((f, k) => f === push.force[k]), `the run recorded ${t.first_recorded_force} at ${t.first_recorded_at} s, not the sample's ${push.force}`);
  }
  check(timing.recorded > 0, `no status saw the run past a sample's start: ${JSON.stringify(timing)}`);
  const pushing = (await status(page)).arm_view.push;
  const held = (await simTime(page)) - grabbed;
  await page.screenshot({ path: path.join(shots, "push-1400x900.png") });
  check(pushing?.link === "link2", `the drag did not grab link 2: ${JSON.stringify(pushing)}`);
  check(pushing?.newtons > 5 && pushing.newtons <= pushing.cap + 1e-9, `the spring does not pull: ${JSON.stringify(pushing)}`);
  for (let j = 0; j < 2 && pushing; j++) {
    const [d, dhat] = [pushing.d[j], pushing.dhat[j]];
    check(Math.abs(d) > 1, `the push does not act on joint ${j + 1}: ${JSON.stringify(pushing)}`);
    // After about 3 s of the runs (six time constants at this beta), within 20%.
    check(held < 2 || Math.abs(dhat - d) <= 0.2 * Math.abs(d), `d_hat has not met the push on joint ${j + 1} after ${held} s: ${JSON.stringify(pushing)}`);
  }
  await page.mouse.up();
  await page.keyboard.up("Control");
  await waitFor("the push to end", async () => (await status(page)).arm_view.push === null, 5_000).catch(() => {});
  check((await status(page)).arm_view.push === null, "letting go ends the push");
  await waitFor("the link to carry the push", async () => decodeURIComponent(page.url()).includes('"pushes"'), 5_000).catch(() => {});
  check(decodeURIComponent(page.url()).includes('"pushes"'), "the page's link does not carry the recorded push");
  results.push = { newtons: pushing?.newtons, d: pushing?.d, dhat: pushing?.dhat, samples: pushing?.samples, held_s: held, real_time_factor: rtf, timing };
  // The first second holds the grab's own frames; after it, real time as the issue asks.
  check(Math.min(...rtf.slice(2)) >= 0.97, `real time does not hold while pushing: ${rtf}`);
  await page.close();
}

/// A phone (390x844, dpr 3, touch): a long press on link 2 grabs it, a finger then pulls it,
/// and the status reads the push acting; lifting the finger lets go.
async function pushOnAPhone({ browser, base, shots, check, watch }) {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  watch(page, "phone push");
  await page.goto(base + "index.html#config=" + encodeURIComponent(JSON.stringify(heldArm())));
  await waitFor("the held arm to settle", async () => (await simTime(page)) > 1.5, 60_000);
  const link2 = (await status(page)).rects["arm_view.segment1"];
  check(link2 !== undefined, "the phone's arm view publishes where link 2 is");
  if (!link2) return {};
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", {
    type, touchPoints: points.map(([x, y], id) => ({ x, y, id })),
  });
  const [x, y] = centre(link2);
  await touch("touchStart", [[x, y]]);
  // Longer than egui's long press, the finger still.
  await sleep(1200);
  for (let k = 1; k <= 8; k++) {
    await touch("touchMove", [[x + 4 * k, y + 5 * k]]);
    await sleep(60);
  }
  await sleep(1500);
  const pushing = (await status(page)).arm_view.push;
  await page.screenshot({ path: path.join(shots, "phone-push-390x844.png") });
  check(pushing?.link === "link2", `a long press did not grab link 2: ${JSON.stringify(pushing)}`);
  check(pushing?.newtons > 1 && Math.abs(pushing?.d?.[1] ?? 0) > 0.5, `the long press does not push: ${JSON.stringify(pushing)}`);
  await touch("touchEnd", []);
  await waitFor("the push to end", async () => (await status(page)).arm_view.push === null, 5_000).catch(() => {});
  check((await status(page)).arm_view.push === null, "lifting the finger ends the push");
  await context.close();
  return { newtons: pushing?.newtons, d: pushing?.d, dhat: pushing?.dhat };
}

export const sections = [
  { name: "pushInThePage", key: "push_in_the_page", run: pushInThePage },
  { name: "pushOnAPhone", key: "push_on_a_phone", run: pushOnAPhone },
];
