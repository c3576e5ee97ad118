#!/usr/bin/env python3
"""Makes assets/fonts/NotoSansSC-fuzzyarm.otf: Noto Sans SC cut to the characters the Chinese
catalogue (assets/lang/zh-CN/*.ftl) and the shipped lessons' Chinese text use, plus CJK
punctuation and full-width forms; assets/fonts/NotoSansSC-common.otf, the same with each
of GB 2312's hanzi (6,763), which the app adds when a text a user brings (a lesson, a script,
a configuration, a robot) has a character the first lacks; and assets/fonts/NotoSansSC-endonym.otf,
the four glyphs of the language menu's 简体中文, which every language shows. Run it after a Chinese string changes; tests/catalogue.rs
fails while the font lacks a character the catalogue uses.

Needs Debian's fonts-noto-cjk (the OFL font, as a collection) and fontTools (pyftsubset).
"""
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = pathlib.Path("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc")
SC_FACE = 2  # the collection's faces: JP, KR, SC, TC, HK, then the mono ones
OUT = ROOT / "assets/fonts/NotoSansSC-fuzzyarm.otf"
# The language menu names Chinese in Chinese in every language: those glyphs are always built in.
ENDONYM = "简体中文"
ENDONYM_OUT = ROOT / "assets/fonts/NotoSansSC-endonym.otf"
COMMON_OUT = ROOT / "assets/fonts/NotoSansSC-common.otf"


def gb2312():
    """GB 2312's hanzi: rows 16-87 of its 94 x 94 table (levels 1 and 2)."""
    found = set()
    for row in range(0xB0, 0xF8):
        for cell in range(0xA1, 0xFF):
            try:
                found.add(bytes([row, cell]).decode("gb2312"))
            except UnicodeDecodeError:
                pass  # the table's empty cells
    return found


def lesson_strings(value, inside_chinese=False):
    """Every string under a `zh-CN` key of a lesson's JSON."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield from lesson_strings(item, inside_chinese or key == "zh-CN")
    elif isinstance(value, list):
        for item in value:
            yield from lesson_strings(item, inside_chinese)
    elif isinstance(value, str) and inside_chinese:
        yield value


def characters():
    text = "".join(p.read_text(encoding="utf-8") for p in sorted((ROOT / "assets/lang/zh-CN").glob("*.ftl")))
    for lesson in sorted((ROOT / "assets/lessons").glob("*.json")):
        text += "".join(lesson_strings(json.loads(lesson.read_text(encoding="utf-8"))))
    return {c for c in text if ord(c) > 0x2E7F}


def subset(unicodes, out):
    out.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        ["pyftsubset", str(SOURCE), f"--font-number={SC_FACE}", f"--unicodes={unicodes}",
         "--layout-features=*", "--no-hinting", f"--output-file={out}"],
        check=True,
    )


def main():
    if not SOURCE.exists():
        sys.exit(f"{SOURCE} is missing: apt-get install fonts-noto-cjk")
    wanted = sorted(characters())
    # CJK symbols and punctuation, and the full-width forms, whatever the text uses.
    ranges = ["U+3000-303F", "U+FF00-FFEF"]
    subset(",".join(ranges + [f"U+{ord(c):04X}" for c in wanted]), OUT)
    print(f"{OUT.relative_to(ROOT)}: {len(wanted)} characters, {OUT.stat().st_size} bytes")
    common = sorted(set(wanted) | gb2312())
    subset(",".join(ranges + [f"U+{ord(c):04X}" for c in common]), COMMON_OUT)
    print(f"{COMMON_OUT.relative_to(ROOT)}: {len(common)} characters, {COMMON_OUT.stat().st_size} bytes")
    subset(",".join(f"U+{ord(c):04X}" for c in ENDONYM), ENDONYM_OUT)
    print(f"{ENDONYM_OUT.relative_to(ROOT)}: {ENDONYM}, {ENDONYM_OUT.stat().st_size} bytes")


if __name__ == "__main__":
    main()
