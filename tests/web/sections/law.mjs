// "Your law" in the page: a law typed into the editor and applied with Ctrl+Enter runs beside
// the five as `script`, read through the status; a syntax error typed next is marked at its
// line and not applied; the paper's L2 law as a script beside the five keeps real time at 1x;
// screenshots of the editor beside the plots, wide and on a phone.

import { status, simTime, sleep, waitFor, centre, clickPlace } from "../lib.mjs";
import path from "node:path";

/// Replaces the editor's text by `text`, typed.
async function typeLaw(page, text) {
  await clickPlace(page, "law.editor");
  await sleep(200);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(text, { delay: 5 });
  await sleep(300);
}

const runOf = (s, name) => s.runs.find((r) => r.controller === name);

async function lawInThePage({ browser, base, shots, results, check, watch }) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  watch(page, "law page");
  await page.goto(base + "index.html");
  await waitFor("the page to simulate", async () => (await simTime(page)) > 0.5, 60_000);
  await clickPlace(page, "law.open");
  await waitFor("the law window", async () => (await status(page)).law.open && (await status(page)).rects["law.editor"], 10_000);

  // The paper's L2 law, the window's first draft, applied beside the five: real time holds.
  await clickPlace(page, "law.apply");
  await waitFor("the script to run", async () => runOf(await status(page), "script")?.t > 0.5, 20_000);
  // Simulated time gained over 5 s of the wall clock after 4 s to settle, as realtime.mjs
  // measures: with the editor open, then with it closed (watching the runs).
  const rate = async () => {
    await sleep(4000);
    const [w0, t0] = [Date.now(), await simTime(page)];
    await sleep(5000);
    return ((await simTime(page)) - t0) / ((Date.now() - w0) / 1000);
  };
  const open = await rate();
  const six = (await status(page)).runs.map((r) => r.controller);
  check(six.length === 6 && six.includes("script"), `the script does not run beside the five: ${six}`);
  await clickPlace(page, "law.open");
  await waitFor("the window to close", async () => !(await status(page)).law.open, 5_000).catch(() => {});
  // The median of three windows, as the page tests take the other real-time figures.
  const windows = [await rate(), await rate(), await rate()].sort((a, b) => a - b);
  const closed = windows[1];
  const rtf = { editor_open: open, editor_closed: closed, editor_closed_windows: windows };
  // The figure is for the runs as a class watches them, the editor closed; with it open
  // its own drawing takes a share of each frame, reported beside it.
  check(closed >= 0.97, `the scripted L2 law beside the five loses real time: ${JSON.stringify(rtf)}`);
  await clickPlace(page, "law.open");
  await waitFor("the law window", async () => (await status(page)).law.open, 5_000).catch(() => {});
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "law-1400x900.png") });

  // PD typed into the editor, applied with Ctrl+Enter.
  const law = "fn control(x) {\nlet tau = sub(x.G, add(scale(400.0, x.e), scale(40.0, x.de)));\ntau\n}\n";
  await typeLaw(page, law);
  let s = await status(page);
  check(s.law.fault === null, `the typed law does not compile: ${JSON.stringify(s.law)}`);
  check(s.law.chars === law.length, `the editor holds ${s.law.chars} characters, not the ${law.length} typed`);
  await page.keyboard.press("Control+Enter");
  await waitFor("the typed law to run", async () => {
    const now = await status(page);
    return now.law.applied && runOf(now, "script")?.t > 1.0;
  }, 20_000).catch(() => {});
  s = await status(page);
  check(s.law.applied, `Ctrl+Enter did not apply the typed law: ${JSON.stringify(s.law)}`);
  check(/the script changed/.test(s.notice ?? ""), `the restart does not say why: ${s.notice}`);
  const typed = runOf(s, "script");
  check(typed?.t > 1.0 && !typed.diverged, `the typed law's run: ${JSON.stringify(typed)}`);

  // A syntax error on line 2: marked, said, and Ctrl+Enter applies nothing.
  await typeLaw(page, "fn control(x) {\nlet tau = ;\n}\n");
  s = await status(page);
  check(s.law.fault?.line === 2, `the syntax error is not marked at line 2: ${JSON.stringify(s.law)}`);
  await page.keyboard.press("Control+Enter");
  await sleep(500);
  s = await status(page);
  check(!s.law.applied && runOf(s, "script") && !runOf(s, "script").diverged, `a law that does not compile was applied: ${JSON.stringify(s.law)}`);
  await page.screenshot({ path: path.join(shots, "law-fault-1400x900.png") });
  results.law_in_the_page = { real_time_factor: rtf, typed_run_t: typed?.t, fault: s.law.fault };
  await page.close();
}

/// The editor beside the plots on a wide screen and on a phone.
async function lawPictures({ browser, base, shots, check, watch }) {
  for (const [label, options] of [
    ["1920x1080", { viewport: { width: 1920, height: 1080 } }],
    ["phone-390x844", { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true }],
  ]) {
    const context = await browser.newContext(options);
    const page = await context.newPage();
    watch(page, `law ${label}`);
    await page.goto(base + "index.html");
    await waitFor("the page to simulate", async () => (await simTime(page)) > 0.5, 60_000);
    // A phone's bar keeps the windows in its Menu sheet.
    if (options.hasTouch) {
      await page.touchscreen.tap(...centre((await status(page)).rects["menu"]));
      await waitFor("the menu sheet", async () => (await status(page)).rects["law.open"] !== undefined, 10_000).catch(() => {});
      // The sheet scrolls under a finger to its windows.
      const cdp = await context.newCDPSession(page);
      const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
      for (let k = 0; k < 12; k++) {
        const r = (await status(page)).rects["law.open"];
        if (!r || r[1] + r[3] <= options.viewport.height - 20) break;
        await touch("touchStart", [[200, 780]]);
        for (let m = 1; m <= 6; m++) { await touch("touchMove", [[200, 780 - 50 * m]]); await sleep(30); }
        await touch("touchEnd", []);
        // Until the sheet's fling has stopped, so the place read is where the tap lands.
        await sleep(1200);
      }
    }
    const open = (await status(page)).rects["law.open"];
    check(open !== undefined && open[1] + open[3] <= options.viewport.height, `${label}: "Your law" is not on the screen: ${open}`);
    if (!open) { await context.close(); continue; }
    if (options.hasTouch) await page.touchscreen.tap(...centre(open)); else await page.mouse.click(...centre(open));
    await waitFor("the law window", async () => (await status(page)).rects["law.editor"] !== undefined, 10_000).catch(() => {});
    const editor = (await status(page)).rects["law.editor"];
    check(editor && editor[0] >= 0 && editor[0] + editor[2] <= options.viewport.width + 1, `${label}: the editor is off the screen: ${editor}`);
    // Applied, so the picture shows the law's run beside the others.
    const apply = (await status(page)).rects["law.apply"];
    if (apply) {
      if (options.hasTouch) await page.touchscreen.tap(...centre(apply)); else await page.mouse.click(...centre(apply));
    }
    await waitFor("the script to run", async () => runOf(await status(page), "script")?.t > 2.5, 20_000).catch(() => {});
    check(runOf(await status(page), "script")?.t > 2.5, `${label}: Apply did not start the script`);
    await page.screenshot({ path: path.join(shots, `law-${label}.png`) });
    await context.close();
  }
}

export const sections = [
  { name: "lawInThePage", key: "law_in_the_page", run: lawInThePage },
  { name: "lawPictures", key: "law_pictures", run: lawPictures },
];
