// The page embedded in a course page: the same dist/ served under a subpath, opened with only
// the arm and the error plot at an iframe's 800x450.

import { serveDist } from "../serve.mjs";
import { status, simTime, sleep, waitFor, pictureStats } from "../lib.mjs";
import path from "node:path";

async function embeddedUnderASubpath(ctx) {
  const { browser, dist, shots, check, watch } = ctx;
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

export const sections = [
  { name: "embeddedUnderASubpath", key: "embed", run: embeddedUnderASubpath },
];
