// The robots from URDF in the page, in 3-D.

import { measure } from "../realtime.mjs";
import { status, simTime, sleep, waitFor, centre, pictureStats, pictureDifference, dropFiles } from "../lib.mjs";
import fs from "node:fs";
import path from "node:path";

/// Waits for the robot's shape to be built; its status.
async function shapeReady(page, read) {
  let shape;
  await waitFor("the robot's shape", async () => (shape = (await read())?.arm_view?.shape)?.triangles > 0, 60_000);
  return shape;
}

/// The shape built, then turned off by its toggle in the view.
async function shapeOff(page, read) {
  await shapeReady(page, read);
  const [x, y, , h] = (await read()).rects["arm_view.shape_toggle"];
  await page.mouse.click(x + 8, y + h / 2);
  await waitFor("the shape to be off", async () => (await read()).arm_view.shape.shown === false, 5_000);
}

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
    // Its meshes, fetched after the first frame, make its shape: every file read, simplified
    // to the budget of a software renderer.
    const shape = await shapeReady(page, () => status(page));
    check(shape.failed.length === 0 && shape.files === shape.arrived && shape.files >= 7,
      `${preset}: its meshes did not all arrive: ${JSON.stringify(shape)}`);
    check(shape.triangles <= 12000 && shape.triangles < shape.read_triangles,
      `${preset}: the shape has ${shape.triangles} triangles of ${shape.read_triangles} read`);
    await page.screenshot({ path: path.join(shots, `${preset}-shape-1400x900.png`) });
    // The toggle in the view's corner gives the capsules back: a different picture.
    const meshed = await page.screenshot({ clip });
    await shapeOff(page, () => status(page));
    await sleep(300);
    const changed = pictureDifference(meshed, await page.screenshot({ clip }));
    check(changed > 0.05, `${preset}: turning its shape off changed ${(100 * changed).toFixed(1)}% of the view`);
    out[preset].shape = { ...shape, toggled_off_changes: +changed.toFixed(3) };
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
  // ur5 with its shape against capsules, side by side (twice each, alternating): real time
  // holds with either. The frame-rate ratio is reported, not checked: it is a performance
  // figure, and rounds of one page differ by up to 40% here (4.9 and 6.9 fps on 2026-12-25);
  // the shape's budget is checked above by its triangles.
  const ur5 = base + "index.html#preset=ur5";
  const rates = { capsules: [], shape: [] };
  for (let round = 0; round < 2; round++) {
    for (const kind of ["capsules", "shape"]) {
      const prepare = kind === "shape" ? shapeReady : shapeOff;
      const m = await measure(browser, ur5, { width: 1400, height: 900, prepare });
      check(m.errors.length === 0, `ur5 (${kind}) real-time page: ${m.errors.join("; ")}`);
      check(m.real_time_factor >= 0.97, `ur5 with its ${kind}: ${m.real_time_factor.toFixed(3)}x real time, below 0.97x`);
      rates[kind].push({ fps: +m.browser_fps.toFixed(2), app_fps: m.profile?.frames_per_second, rtf: +m.real_time_factor.toFixed(3) });
    }
  }
  const mean = (list) => list.reduce((sum, r) => sum + r.fps, 0) / list.length;
  const ratio = mean(rates.shape) / mean(rates.capsules);
  out.ur5_shape_against_capsules = { ...rates, ratio: +ratio.toFixed(3) };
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
  // A robot whose meshes are not here: capsules, and a notice naming them; dropped next, its
  // meshes make its shape.
  const visual = "assets/robots/panda_description/meshes/visual/";
  const moved = text.replaceAll("package://example-robot-data/robots/panda_description/meshes/visual/", "package://my_panda/visual/");
  await dropFiles(page, [["my_panda.urdf", moved]]);
  await waitFor("the notice of missing meshes", async () => /capsules/.test((await status(page)).notice ?? ""), 30_000).catch(() => {});
  const lacking = await status(page);
  check(/link0\.dae/.test(lacking.notice ?? "") && lacking.arm_view.shape?.triangles == null,
    `a robot without its meshes: notice ${JSON.stringify(lacking.notice)}, shape ${JSON.stringify(lacking.arm_view.shape)}`);
  const meshes = fs.readdirSync(path.resolve(visual)).map((name) => [name, fs.readFileSync(path.resolve(visual, name))]);
  await dropFiles(page, meshes);
  const found = await shapeReady(page, () => status(page)).catch((e) => ({ error: String(e) }));
  check(found.triangles > 0 && found.failed?.length === 0, `the dropped meshes did not make the shape: ${JSON.stringify(found)}`);
  out.dropped.missing_notice = lacking.notice;
  out.dropped.shape_from_dropped_meshes = found;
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

/// Follow mode on ur5 with its meshes: the view's checkbox, then a drag of the disc leads the
/// target; the runs go on live, in real time, the samples recorded into the configuration.
async function followInThePage(ctx) {
  const { browser, base, shots, check, watch } = ctx;
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "follow");
  await page.goto(base + "index.html#preset=ur5");
  await waitFor("ur5 to start", async () => (await simTime(page)) > 0.5, 60_000);
  await shapeReady(page, () => status(page));
  let s = await status(page);
  await page.mouse.click(...centre(s.rects["arm_view.follow_toggle"]));
  await waitFor("follow mode", async () => (await status(page)).arm_view.follow_goal != null, 10_000);
  await waitFor("the runs to go on", async () => (await simTime(page)) > 1.0, 30_000);
  s = await status(page);
  const [tx, ty] = centre(s.rects["arm_view.target"]);
  const goal = s.arm_view.follow_goal;
  const [t0, w0] = [s.t, Date.now()];
  await page.mouse.move(tx, ty);
  await page.mouse.down();
  for (let k = 1; k <= 30; k++) { await page.mouse.move(tx - 3 * k, ty - 2 * k); await sleep(60); }
  await sleep(700);
  await page.screenshot({ path: path.join(shots, "ur5-follow-1400x900.png") });
  const shot = await status(page);
  await page.mouse.up();
  await sleep(1500);
  const after = await status(page);
  const rtf = (after.t - t0) / ((Date.now() - w0) / 1000);
  const moved = Math.hypot(...[0, 1, 2].map((k) => after.arm_view.follow_goal[k] - goal[k]));
  check(moved > 0.05, `a drag of the disc moved the goal by ${moved.toFixed(3)} m`);
  check(after.arm_view.follow_samples > 10, `follow mode recorded ${after.arm_view.follow_samples} samples`);
  check(after.t > t0 + 1.0 && rtf >= 0.97, `following: ${rtf.toFixed(3)}x real time (t ${t0} -> ${after.t}), below 0.97x or restarted`);
  // A gamepad (the Gamepad API, a pad of the page's own) leads it too: its left stick right
  // moves the goal along the view's right.
  await page.evaluate(() => {
    const pad = Object.create(Gamepad.prototype);
    const fields = { connected: true, axes: [0.9, 0, 0, 0], buttons: [], id: "test pad", index: 0, mapping: "standard", timestamp: 0 };
    for (const [key, value] of Object.entries(fields)) Object.defineProperty(pad, key, { value });
    navigator.getGamepads = () => [pad];
  });
  await sleep(2000);
  await page.evaluate(() => { navigator.getGamepads = () => []; });
  const padded = await status(page);
  const byPad = Math.hypot(...[0, 1, 2].map((k) => padded.arm_view.follow_goal[k] - after.arm_view.follow_goal[k]));
  check(byPad > 0.1, `a gamepad's stick moved the goal by ${byPad.toFixed(3)} m in 2 s`);
  await page.close();
  return { goal_moved_m: +moved.toFixed(3), samples: after.arm_view.follow_samples, real_time_factor: +rtf.toFixed(3),
    followed_from: t0, pictured_at: shot.t, goal_moved_by_pad_m: +byPad.toFixed(3) };
}

export const sections = [
  // The robots from URDF: ur5 and panda from their links in 3-D, turned by a drag, with their
  // meshes; ur5 keeps real time with PD, L2 and the proposed law, and with its shape (whose
  // frame rate against the capsules' is reported); a dropped .urdf opens, a robot without its meshes says
  // so, and its meshes dropped next make its shape; ur5-circle keeps real time with its path
  // drawn.
  { name: "robotsInThePage", key: "robots", run: robotsInThePage },
  // Follow mode on ur5 with its meshes: a drag of the disc leads the tool, live, in real time.
  { name: "followInThePage", key: "follow", run: followInThePage },
];
