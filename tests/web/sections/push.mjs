// Pushing the arm with the mouse: a Ctrl-drag on the planar arm's second link pushes it, the
// status says the push acts and d_hat rises to meet it, real time holds, and the push is
// recorded into the page's link.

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
  // Held for 4 s of the page's clock, the pointer still.
  const rtf = [];
  const until = Date.now() + 4000;
  while (Date.now() < until) {
    await sleep(500);
    rtf.push((await status(page)).real_time_factor);
  }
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
  results.push = { newtons: pushing?.newtons, d: pushing?.d, dhat: pushing?.dhat, samples: pushing?.samples, held_s: held, real_time_factor: rtf };
  check(Math.min(...rtf.slice(2)) >= 0.9, `real time does not hold while pushing: ${rtf}`);
  await page.close();
}

export const sections = [{ name: "pushInThePage", key: "push_in_the_page", run: pushInThePage }];
