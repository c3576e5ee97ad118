// Runs a wasm32-wasip1 command module in headless Chromium, the engine the page's users run,
// with the few WASI calls a std command without files makes (arguments, environment, clock,
// random bytes, stdout and stderr, exit), and prints what it wrote. Node's V8 is years older
// than Chromium's, and compiles the same module to slower code.
// Usage: node scripts/wasi-run-chromium.mjs FILE.wasm [ARGS...]
import { chromium } from "playwright-core";
import fs from "node:fs";
import path from "node:path";
import { launchChromium } from "../tests/web/serve.mjs";

const [file, ...args] = process.argv.slice(2);
if (!file) {
  console.error("usage: node scripts/wasi-run-chromium.mjs FILE.wasm [ARGS...]");
  process.exit(2);
}
const wasm = fs.readFileSync(file).toString("base64");
const browser = await launchChromium(chromium);
try {
  const page = await browser.newPage();
  const { out, err, code } = await page.evaluate(async ({ wasm, argv }) => {
    const bytes = Uint8Array.from(atob(wasm), (c) => c.charCodeAt(0));
    const encoder = new TextEncoder();
    const decoder = new TextDecoder();
    const written = { 1: [], 2: [] };
    let memory;
    const view = () => new DataView(memory.buffer);
    const strings = (list) => list.map((s) => encoder.encode(s + "\0"));
    const sizes = (list) => (countPtr, sizePtr) => {
      const encoded = strings(list);
      view().setUint32(countPtr, encoded.length, true);
      view().setUint32(sizePtr, encoded.reduce((n, s) => n + s.length, 0), true);
      return 0;
    };
    const fill = (list) => (ptrs, buffer) => {
      let at = buffer;
      strings(list).forEach((s, k) => {
        view().setUint32(ptrs + 4 * k, at, true);
        new Uint8Array(memory.buffer, at, s.length).set(s);
        at += s.length;
      });
      return 0;
    };
    class Exit { constructor(code) { this.code = code; } }
    const wasi = {
      args_sizes_get: sizes(argv),
      args_get: fill(argv),
      environ_sizes_get: sizes([]),
      environ_get: fill([]),
      clock_time_get: (_id, _precision, timePtr) => {
        const nanoseconds = BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e6));
        view().setBigUint64(timePtr, nanoseconds, true);
        return 0;
      },
      random_get: (ptr, length) => {
        // getRandomValues fills at most 64 KiB at a time.
        for (let at = 0; at < length; at += 65536) {
          crypto.getRandomValues(new Uint8Array(memory.buffer, ptr + at, Math.min(65536, length - at)));
        }
        return 0;
      },
      fd_write: (fd, iovs, count, writtenPtr) => {
        if (fd !== 1 && fd !== 2) return 8; // EBADF
        let total = 0;
        for (let k = 0; k < count; k++) {
          const ptr = view().getUint32(iovs + 8 * k, true);
          const length = view().getUint32(iovs + 8 * k + 4, true);
          written[fd].push(new Uint8Array(memory.buffer, ptr, length).slice());
          total += length;
        }
        view().setUint32(writtenPtr, total, true);
        return 0;
      },
      // Linked in by std's sleep (the script engine links it); nothing the benchmark runs
      // sleeps, so it is refused: ENOSYS.
      poll_oneoff: () => 52,
      proc_exit: (code) => { throw new Exit(code); },
    };
    // The bytes joined before decoding: a character may span two writes.
    const text = (chunks) => {
      const all = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
      chunks.reduce((at, c) => (all.set(c, at), at + c.length), 0);
      return decoder.decode(all);
    };
    let code = 0;
    try {
      const { instance } = await WebAssembly.instantiate(bytes, { wasi_snapshot_preview1: wasi });
      memory = instance.exports.memory;
      instance.exports._start();
    } catch (error) {
      if (error instanceof Exit) {
        code = error.code;
      } else {
        // A trap (a panic aborts): what was written, then why it stopped.
        written[2].push(encoder.encode(`\n${error}\n`));
        code = 134;
      }
    }
    return { out: text(written[1]), err: text(written[2]), code };
  }, { wasm, argv: [path.basename(file), ...args] });
  process.stdout.write(out);
  process.stderr.write(err);
  process.exitCode = code;
} finally {
  await browser.close();
}
