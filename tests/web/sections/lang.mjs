// Languages: the page in Simplified Chinese and in Spanish, chosen by `#lang=`, by the
// browser's language and by the Display menu; the Chinese font fetched only then; an unknown
// `#lang=` reported; the phone in Spanish passing axe-core. Names are read from the catalogue
// (assets/lang), never written here.

import { status, simTime, sleep, waitFor, clickPlace } from "../lib.mjs";
import { axeViolations } from "./access.mjs";
import fs from "node:fs";
import path from "node:path";

const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), "../../..");

/// A message of the shipped catalogue: `key = value` on one line of one of the language's files.
export function message(lang, key) {
  const dir = path.join(ROOT, "assets/lang", lang);
  for (const file of fs.readdirSync(dir)) {
    for (const line of fs.readFileSync(path.join(dir, file), "utf8").split("\n")) {
      const at = line.indexOf(" = ");
      if (at > 0 && line.slice(0, at) === key) return line.slice(at + 3);
    }
  }
  throw new Error(`no ${key} in assets/lang/${lang}`);
}

// Either cut of the Chinese font: the app's own words, or the common one (GB 2312).
const FONT = /NotoSansSC-(fuzzyarm|common)\.otf$/;

/// A page at `url` in its own context (`options`: viewport, locale), with the font's requests counted.
async function languagePage({ browser, base, watch }, label, url, options = {}) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, ...options });
  const page = await context.newPage();
  watch(page, label);
  const fonts = [];
  page.on("request", (r) => { if (FONT.test(r.url())) fonts.push(r.url()); });
  await page.goto(base + url);
  await waitFor(`the ${label} page to simulate`, async () => (await simTime(page)) > 0.3, 60_000);
  return { context, page, fonts };
}

/// The page opened with `#lang=zh-CN`: the words, `<html lang>`, the font fetched once and
/// installed, a Chinese name in the accessibility tree; a screenshot looked at in README.
async function chinesePage(ctx) {
  const { results, check, shots } = ctx;
  const { context, page, fonts } = await languagePage(ctx, "zh-CN", "index.html#lang=zh-CN");
  await waitFor("the Chinese font", async () => (await status(page)).font?.installed, 30_000);
  const s = await status(page);
  results.lang_zh = { font: s.font.installed, requests: fonts.length };
  check(s.lang === "zh-CN", `status.lang ${s.lang}`);
  check(fonts.length === 1, `the font fetched ${fonts.length} times`);
  check(await page.evaluate(() => document.documentElement.lang) === "zh-CN", "<html lang> is zh-CN");
  const display = page.getByRole("button", { name: message("zh-CN", "controls-section-display"), exact: true });
  check((await display.count()) === 1, "the Display section named in Chinese in the accessibility tree");
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "lang-zh-CN-1400x900.png") });
  // The language is kept in the address, so a reload or a shared link stays in Chinese.
  check(/lang=zh-CN/.test(await page.evaluate(() => location.hash)), "the fragment keeps lang=zh-CN");
  await context.close();
}

/// An English page never fetches the font; a Spanish browser gets Spanish without a link; the
/// Display menu switches to Chinese and back; `#lang=fr` is reported and the page stays put.
async function languageChoice(ctx) {
  const { results, check } = ctx;
  const english = await languagePage(ctx, "en", "index.html", { locale: "en-US" });
  check((await status(english.page)).lang === "en", "an en-US browser opens in English");
  check(english.fonts.length === 0, "an English page fetches no Chinese font");
  // The Display menu, by keyboard: the section, then the language box, then a language.
  const page = english.page;
  await page.getByRole("button", { name: message("en", "controls-section-display"), exact: true }).focus();
  await page.keyboard.press("Enter");
  const box = page.getByRole("combobox", { name: new RegExp(message("en", "controls-language")) });
  await waitFor("the language menu", async () => (await box.count()) === 1, 5_000);
  await box.focus();
  await sleep(200);
  await page.keyboard.press("Enter");
  const chinese = page.getByRole("menuitemcheckbox", { name: "简体中文" });
  await waitFor("the languages listed", async () => (await chinese.count()) === 1, 5_000);
  await chinese.focus();
  await sleep(200);
  await page.keyboard.press("Enter");
  await waitFor("the page in Chinese", async () => (await status(page)).lang === "zh-CN", 5_000);
  await waitFor("the font fetched for Chinese", async () => (await status(page)).font?.installed, 30_000);
  results.lang_menu = { fetched: english.fonts.length };
  await english.context.close();

  const spanish = await languagePage(ctx, "es-MX browser", "index.html", { locale: "es-MX" });
  check((await status(spanish.page)).lang === "es", `an es-MX browser opens in Spanish: ${(await status(spanish.page)).lang}`);
  check(spanish.fonts.length === 0, "a Spanish page fetches no Chinese font");
  await spanish.context.close();

  const unknown = await languagePage(ctx, "#lang=fr", "index.html#lang=fr", { locale: "en-GB" });
  const notice = (await status(unknown.page)).notice ?? "";
  results.lang_unknown = notice;
  check(/#lang=fr/.test(notice) && /zh-CN/.test(notice), `an unknown language is named with the choices: ${notice}`);
  check((await status(unknown.page)).lang === "en", "an unknown #lang= leaves the browser's language");
  await unknown.context.close();
}

/// The phone in Spanish: axe-core's WCAG 2.1 A and AA rules, and a screenshot for README.
async function spanishPhone(ctx) {
  const { results, check, shots } = ctx;
  const phone = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true };
  const { context, page } = await languagePage(ctx, "es phone", "index.html#lang=es", phone);
  check((await status(page)).lang === "es", "the phone page is in Spanish");
  await waitFor("the mirror", async () => page.evaluate(() => !!document.getElementById("fuzzyarm-a11y")?.dataset.stats), 10_000);
  const violations = await axeViolations(page);
  results.axe = { ...(results.axe ?? {}), phone_es: violations };
  check(violations.length === 0, `axe-core, the Spanish phone: ${JSON.stringify(violations, null, 1)}`);
  check(await page.evaluate(() => document.documentElement.lang) === "es", "<html lang> is es");
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "lang-es-phone-390x844.png") });
  await context.close();
}

/// An English page where a user types a comment in Chinese into "Your law" with a character the
/// app's own cut lacks (鑫): the common cut is fetched, once, and the own cut is not; a
/// screenshot of the editor to look at the characters drawn.
async function commonFont(ctx) {
  const { results, check, shots } = ctx;
  const { context, page, fonts } = await languagePage(ctx, "common font", "index.html", { locale: "en-US" });
  await clickPlace(page, "law.open");
  await waitFor("the law window", async () => (await status(page)).rects?.["law.editor"], 10_000);
  await clickPlace(page, "law.editor");
  await sleep(200);
  await page.keyboard.press("Control+Home");
  await page.keyboard.type("// 鑫的演示\n");
  await waitFor("the common font", async () => (await status(page)).font_common?.installed, 30_000);
  const s = await status(page);
  check(s.lang === "en" && s.font === "absent", `an English page keeps to English, no own cut: ${s.lang}, ${JSON.stringify(s.font)}`);
  check(fonts.length === 1 && /NotoSansSC-common\.otf$/.test(fonts[0]), `the fonts fetched: ${JSON.stringify(fonts)}`);
  results.lang_common = { font: s.font_common.installed, requests: fonts.length };
  await sleep(500);
  await page.screenshot({ path: path.join(shots, "lang-common-font-1400x900.png") });
  await context.close();
}

export const sections = [
  { name: "chinesePage", key: "lang_zh", run: chinesePage },
  { name: "languageChoice", key: "lang_choice", run: languageChoice },
  { name: "spanishPhone", key: "lang_es_phone", run: spanishPhone },
  { name: "commonFont", key: "lang_common", run: commonFont },
];
