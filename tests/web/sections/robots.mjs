// The robots from URDF in the page, in 3-D.

import { measure } from "../realtime.mjs";
import { status, simTime, sleep, waitFor, centre, pictureStats } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";

async function robotsInThePage(ctx) {
  const { browser, base, shots, check, watch } = ctx;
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
  // ur5-circle: the tool's path in task space, drawn, in real time with its four controllers.
  const circle = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(circle, "ur5-circle");
  await circle.goto(base + "index.html#preset=ur5-circle");
  await waitFor("ur5-circle to run 3 s", async () => (await simTime(circle)) > 3.0, 60_000);
  const onPath = await status(circle);
  check(onPath.preset === "ur5-circle" && onPath.arm_view.spatial, `#preset=ur5-circle did not open it: ${onPath.preset}`);
  await circle.screenshot({ path: path.join(shots, "ur5-circle-1400x900.png") });
  await circle.close();
  const measured = await measure(browser, base + "index.html#preset=ur5-circle", { width: 1400, height: 900 });
  check(measured.errors.length === 0, `ur5-circle real-time page: ${measured.errors.join("; ")}`);
  check(measured.real_time_factor >= 0.97, `ur5-circle: ${measured.real_time_factor.toFixed(3)}x real time, below 0.97x`);
  out.ur5_circle = { real_time_factor: +measured.real_time_factor.toFixed(3), browser_fps: +measured.browser_fps.toFixed(1) };
  return out;
}

export const sections = [
  // The robots from URDF: ur5 and panda from their links in 3-D, turned by a drag; ur5 keeps
  // real time with PD, L2 and the proposed law; a dropped .urdf opens; ur5-circle keeps real
  // time with its path drawn.
  { name: "robotsInThePage", key: "robots", run: robotsInThePage },
];
