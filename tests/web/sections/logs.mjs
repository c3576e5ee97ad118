// A recorded log in the page: a log of `ur5` made by the command line (a 2 kg payload and
// viscous friction its preset lacks, with a real arm's sensor noise) dropped on the page opens
// the recorded-log window with the fitted friction and the residual against the replayed
// observer; "Use as plant" makes the plant the log's. Screenshots of both.

import { status, simTime, sleep, waitFor, clickPlace, dropFiles } from "../lib.mjs";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

/// The command line built by the tests before this (scripts/test.sh builds it): the newer
/// of the release and the debug build.
function fuzzyarmBinary() {
  const found = ["target/release/fuzzyarm", "target/debug/fuzzyarm"].filter((p) => fs.existsSync(p));
  if (!found.length) throw new Error("no fuzzyarm binary under target/: build it first (cargo build)");
  return found.sort((a, b) => fs.statSync(b).mtimeMs - fs.statSync(a).mtimeMs)[0];
}

async function logInThePage({ browser, base, shots, check, watch }) {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), "fuzzyarm-log-")), "ur5-log.csv");
  execFileSync(fuzzyarmBinary(), [
    "log", "record", "--preset", "ur5", "--controller", "proposed",
    "--set", "plant.payload_mass=2", "--set", "plant.friction.viscous=2", "--set", "simulation.horizon=6",
    "--out", file,
  ]);
  const text = fs.readFileSync(file);
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "log page");
  await page.goto(base + "index.html#preset=ur5");
  await waitFor("ur5 to start", async () => (await simTime(page)) > 0.5, 60_000);
  const started = Date.now();
  await dropFiles(page, [["ur5-log.csv", text]]);
  await waitFor("the log's fit", async () => (await status(page)).log !== null, 30_000);
  const seconds = (Date.now() - started) / 1000;
  let s = await status(page);
  const fit = s.log;
  check(fit.joints.length === 6, `the log's fit has ${fit.joints.length} joints`);
  // Within four standard errors of the truth: with some 100 blocks of the fit's errors, a
  // 1 in 10,000 miss (the drive's late velocity is a bias far below them at 1 rad/s).
  const mass = fit.payload;
  check(Math.abs(mass.mass - 2) < 4 * mass.mass_se, `the payload fitted ${JSON.stringify(mass)}, not 2 kg`);
  fit.joints.forEach((joint, j) => {
    const factor = j < 3 ? 1 : 0.18666666666666668;
    check(Math.abs(joint.coulomb - 7.5 * factor) < 4 * joint.coulomb_se, `${joint.name}: Coulomb ${joint.coulomb} ± ${joint.coulomb_se}`);
  });
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "log-fit-1400x900.png") });
  await clickPlace(page, "log.use");
  await waitFor("the log's plant", async () => (await status(page)).friction_joints === 6, 10_000);
  await waitFor("the runs to go on", async () => (await simTime(page)) > 1.0, 30_000);
  s = await status(page);
  check(s.notice?.includes("ur5-log.csv"), `no notice of the plant: ${s.notice}`);
  await page.screenshot({ path: path.join(shots, "log-plant-1400x900.png") });
  await page.close();
  return {
    bytes: text.length,
    seconds_to_fit: +seconds.toFixed(2),
    payload: mass,
    joints: fit.joints.map((j) => ({ name: j.name, coulomb: j.coulomb, viscous: j.viscous, coulomb_se: j.coulomb_se })),
  };
}

export const sections = [{ name: "logInThePage", key: "log_in_the_page", run: logInThePage }];
