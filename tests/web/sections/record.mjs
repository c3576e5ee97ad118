// Pictures and clips: Record's GIF, decoded and compared with Save PNG's picture at the last
// frame's time through the clip's palette; a cancelled recording downloads nothing.

import { status, sleep, waitFor, centre, pausedPage, downloadPicture } from "../lib.mjs";
import { PNG } from "pngjs";
import omggif from "omggif";
import fs from "node:fs";
import path from "node:path";

/// A GIF's frames as a viewer shows them (each drawn over the last, its transparent pixels
/// showing the one before), with their delays (1/100 s) and the global palette.
function gifFrames(bytes) {
  const reader = new omggif.GifReader(bytes);
  const pixels = new Uint8Array(reader.width * reader.height * 4);
  const frames = [];
  for (let k = 0; k < reader.numFrames(); k++) {
    reader.decodeAndBlitFrameRGBA(k, pixels);
    frames.push({ rgba: pixels.slice(), delay: reader.frameInfo(k).delay });
  }
  const info = reader.frameInfo(0);
  const palette = [];
  // The last entry is the transparent one, never shown.
  for (let i = 0; i < info.palette_size - 1; i++) {
    const at = info.palette_offset + 3 * i;
    palette.push([bytes[at], bytes[at + 1], bytes[at + 2]]);
  }
  return { width: reader.width, height: reader.height, frames, palette };
}

/// The pixels of `frame` that are not the picture's colour through `palette` (farther from it,
/// squared RGB distance, than its nearest entry): 0 when the frame is the picture.
function offPalettePixels(picture, frame, palette) {
  const nearest = new Map();
  let off = 0;
  for (let i = 0; i < frame.length; i += 4) {
    const key = (picture[i] << 16) | (picture[i + 1] << 8) | picture[i + 2];
    let best = nearest.get(key);
    if (best === undefined) {
      best = Infinity;
      for (const e of palette) {
        best = Math.min(best, (e[0] - picture[i]) ** 2 + (e[1] - picture[i + 1]) ** 2 + (e[2] - picture[i + 2]) ** 2);
      }
      nearest.set(key, best);
    }
    const d = (frame[i] - picture[i]) ** 2 + (frame[i + 1] - picture[i + 1]) ** 2 + (frame[i + 2] - picture[i + 2]) ** 2;
    if (d > best) off++;
  }
  return off;
}

/// Record in the page, as a teacher makes a clip for a slide: the duration typed into the
/// Record menu, Start. The live view pauses, Play is not taken, the bar shows the progress, and
/// a GIF of seconds x 25 frames downloads. Decoded here: each frame lasts 1/25 s, the frames
/// move, and the last is Save PNG's "arm and plots" picture at its time through the clip's
/// palette. A second recording is cancelled: nothing downloads. E2E_RECORD_SECONDS sets the
/// duration (2 s here; the closing note's measurement records 10 s).
async function recordInThePage(ctx) {
  const { shots, check } = ctx;
  const seconds = Number(process.env.E2E_RECORD_SECONDS ?? 2);
  const page = await pausedPage(ctx, "record");
  const rect = async (name) => (await status(page)).rects[name];
  const openMenu = async () => {
    await page.mouse.click(...centre(await rect("record.menu")));
    await waitFor("the Record menu", async () => (await rect("record.start")) !== undefined, 5_000);
  };
  await openMenu();
  // A click on a drag value edits it as text.
  await page.mouse.click(...centre(await rect("record.seconds")));
  await sleep(300);

  await page.keyboard.press("Control+A");
  await page.keyboard.type(String(seconds));
  await page.keyboard.press("Enter");
  await sleep(300);
  const before = await status(page);
  const downloaded = page.waitForEvent("download", { timeout: 900_000 });
  // Should a step below throw, the page closes and this wait fails too: reported once, there.
  downloaded.catch(() => {});
  const started = Date.now();
  await page.mouse.click(...centre(await rect("record.start")));
  await waitFor("the recording to start", async () => (await status(page)).video?.recording != null, 10_000);
  await page.keyboard.press("Space");
  await sleep(1500);
  const during = await status(page);
  check(during.playing === false, "Play was taken while recording");
  check(during.video.recording?.frames === seconds * 25 && during.video.recording.frame > 0,
        `the recording does not progress: ${JSON.stringify(during.video)}`);
  check(during.rects["record.cancel"] !== undefined, "no Cancel while recording");
  await page.screenshot({ path: path.join(shots, "record-1400x900.png") });
  const download = await downloaded;
  const wallSeconds = (Date.now() - started) / 1000;
  const file = path.join(shots, "record.gif");
  await download.saveAs(file);
  await waitFor("the recording to end", async () => (await status(page)).video.recording === null, 10_000);
  const done = await status(page);
  const clip = gifFrames(fs.readFileSync(file));
  check(download.suggestedFilename() === "paper-friction-clip.gif", `the clip is named ${download.suggestedFilename()}`);
  check(clip.frames.length === seconds * 25 && done.video.last.frames === seconds * 25,
        `${clip.frames.length} frames, not ${seconds * 25}`);
  check(clip.frames.every((f) => f.delay === 4), "a frame does not last 1/25 s");
  const t0 = before.t;
  const [first, last] = done.video.last.times;
  check(Math.abs(first - t0) < 1e-9 && Math.abs(last - (t0 + seconds - 1 / 25)) < 1e-6 && Math.abs(done.t - last) < 1e-9,
        `the frames are not at t0 + k / 25: ${JSON.stringify(done.video.last.times)} from ${t0}, now ${done.t}`);
  let still = 0;
  for (let k = 1; k < clip.frames.length; k++) {
    if (Buffer.compare(clip.frames[k].rgba, clip.frames[k - 1].rgba) === 0) still++;
  }
  check(still === 0, `${still} frames repeat the one before`);

  // Save PNG at the last frame's time, once the message is gone (it moves the views down).
  await page.mouse.click(...centre(await rect("notice.dismiss")));
  await sleep(500);
  await downloadPicture(ctx, page, "arm and plots", "record-views.png");
  const picture = PNG.sync.read(fs.readFileSync(path.join(shots, "record-views.png")));
  const sameSize = check(picture.width === clip.width && picture.height === clip.height,
                         `Save PNG's picture is ${picture.width}x${picture.height}, the clip ${clip.width}x${clip.height}`);
  const lastFrame = clip.frames[clip.frames.length - 1].rgba;
  const off = sameSize ? offPalettePixels(picture.data, lastFrame, clip.palette) : -1;
  const offFirst = sameSize ? offPalettePixels(picture.data, clip.frames[0].rgba, clip.palette) : -1;
  check(off === 0, `${off} pixels of the last frame are not Save PNG's picture through the palette`);
  check(offFirst > 1000, `the first frame is Save PNG's picture too (${offFirst} pixels differ)`);

  // Cancel: nothing downloads, the recording stops, the page says so.
  await page.mouse.click(...centre(await rect("notice.dismiss"))).catch(() => {});
  await sleep(300);
  let cancelledDownload = false;
  page.on("download", () => { cancelledDownload = true; });
  await openMenu();
  await page.mouse.click(...centre(await rect("record.start")));
  await waitFor("the second recording", async () => (await status(page)).video?.recording?.frame > 2, 60_000);
  await page.mouse.click(...centre(await rect("record.cancel")));
  await waitFor("the cancel", async () => (await status(page)).video.recording === null, 10_000);
  await sleep(1000);
  check(!cancelledDownload, "a cancelled recording downloaded a clip");
  await page.close();
  return { seconds, frames: clip.frames.length, size: [clip.width, clip.height], bytes: fs.statSync(file).size,
           wall_seconds: +wallSeconds.toFixed(1), app_wall_seconds: +done.video.last.wall_seconds.toFixed(1),
           off_palette_pixels: off, first_frame_off_palette: offFirst };
}

export const sections = [
  { name: "recordInThePage", key: "record", run: recordInThePage },
];
