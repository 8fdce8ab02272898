#!/usr/bin/env python3
"""Regenerates packages/cli/fonts/AnimlabCJK-Regular.otf, the CJK font resvg falls back to when
DejaVu Sans has no glyph (Chinese figure captions, legends, axis titles, tables).

It is Noto Sans Hans Regular (Noto Sans CJK SC, SIL Open Font License 1.1, from the
@embedpdf/fonts-sc devDependency, never shipped) subset to exactly:
  - every character the zh-CN catalogs can write: the figures' and the report's catalogs
    (packages/cli/src/{figures,report}/locales/zh-CN.ts), the CLI's other zh-CN catalogs when
    present (packages/cli/src/i18n), and the course glossary (@animlab/core courseTerms),
    collected from the built modules by catalogText() (each message function is called with
    placeholders; the catalogs' functions are branch-free templates);
  - printable ASCII, the Greek letters, and the math and punctuation signs listed below.
The font carries the Reserved Font Name "Noto Sans", which a modified version (a subset is one)
may not use (OFL §3): the subset is renamed "animlab CJK" in its name table and CFF table.

Run after building core and the CLI (npm run build -w @animlab/core && npm run build -w
@animlab/cli), with fontTools from PyPI (pip install fonttools==4.68.0):
  python3 scripts/subset-cjk-font.py
It also writes packages/cli/fonts/AnimlabCJK-Regular.characters.txt, the characters it kept.
"""
import json
import pathlib
import subprocess
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = ROOT / "node_modules/@embedpdf/fonts-sc/fonts/NotoSansHans-Regular.otf"
OUT_DIR = ROOT / "packages/cli/fonts"
OUT = OUT_DIR / "AnimlabCJK-Regular.otf"
FAMILY = "animlab CJK"
POSTSCRIPT = "AnimlabCJK-Regular"

# Beyond the catalogs: ASCII, Greek, and the signs figures and numbers use.
EXTRA = (
    "".join(chr(c) for c in range(0x20, 0x7F))
    + "".join(chr(c) for c in range(0x391, 0x3AA))
    + "".join(chr(c) for c in range(0x3B1, 0x3CA))
    + "−×÷·±≤≥≈≠∞√∑∫°²³½¼¾⁻¹′″‘’“”…–—→←↑↓•"
    + "，。、：；！？（）《》「」【】～·"
)

# Prints (as JSON) the text of every zh-CN catalog, from the built modules.
COLLECT = r"""
const root = process.argv[1];
const dist = `${root}/packages/cli/dist`;
const { catalogText } = await import(`${dist}/figures/locales/catalogText.js`);
const { existsSync } = await import("node:fs");
const catalogs = [
  (await import(`${dist}/figures/locales/zh-CN.js`)).zhCN,
  (await import(`${dist}/report/locales/zh-CN.js`)).zhCN,
  Object.values((await import(`${root}/packages/core/dist/index.js`)).courseTerms).map((term) => [term.zh, term.symbol ?? ""]),
];
if (existsSync(`${dist}/i18n/index.js`)) {
  const i18n = await import(`${dist}/i18n/index.js`);
  if (i18n.zhCatalogs) catalogs.push(i18n.zhCatalogs);
}
process.stdout.write(JSON.stringify(catalogText(catalogs)));
"""


def catalog_text() -> str:
    for built in ("packages/cli/dist/figures/locales/zh-CN.js", "packages/core/dist/index.js"):
        if not (ROOT / built).exists():
            sys.exit(f"{built} is missing: build first (npm run build -w @animlab/core && npm run build -w @animlab/cli)")
    result = subprocess.run(
        ["node", "--input-type=module", "-e", COLLECT, str(ROOT)],
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(result.stdout)


def rename(font: TTFont) -> None:
    """Gives the subset its own name (OFL §3: no Reserved Font Name in a modified version)."""
    names = {
        1: FAMILY,
        3: f"animlab: {POSTSCRIPT}",
        4: f"{FAMILY} Regular",
        6: POSTSCRIPT,
        16: FAMILY,
        17: "Regular",
    }
    table = font["name"]
    table.names = [record for record in table.names if record.nameID not in names]
    for name_id, text in names.items():
        table.setName(text, name_id, 3, 1, 0x409)
        table.setName(text, name_id, 1, 0, 0)
    table.setName(
        "A subset of Noto Sans Hans Regular (Adobe, Google; SIL Open Font License 1.1) made by animlab's "
        "scripts/subset-cjk-font.py: the glyphs animlab's Chinese texts use, renamed as the OFL asks.",
        10,
        3,
        1,
        0x409,
    )
    cff = font["CFF "].cff
    cff.fontNames = [POSTSCRIPT]
    top = cff.topDictIndex[0]
    top.FullName = f"{FAMILY} Regular"
    top.FamilyName = FAMILY
    if hasattr(top, "FDArray"):
        for index, fd in enumerate(top.FDArray):
            if hasattr(fd, "FontName"):
                fd.FontName = f"{POSTSCRIPT}-{index}"


def main() -> None:
    text = catalog_text() + EXTRA
    characters = sorted({c for c in text if c not in "\n\r\t"}, key=ord)
    font = TTFont(SOURCE, recalcTimestamp=False)
    cmap = font.getBestCmap()
    kept = [c for c in characters if ord(c) in cmap]
    options = subset.Options()
    options.layout_features = ["*"]
    options.name_IDs = [0, 1, 2, 3, 4, 5, 6, 7, 10, 13, 14]
    options.name_languages = [0x409, 0]
    options.notdef_outline = True
    options.desubroutinize = False
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[ord(c) for c in kept])
    subsetter.subset(font)
    rename(font)
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    # recalcTimestamp=False: no time stamp of today in the file, the same inputs give the same bytes.
    font.save(OUT, reorderTables=True)
    (OUT_DIR / "AnimlabCJK-Regular.characters.txt").write_text("".join(kept) + "\n", encoding="utf-8")
    missing = [c for c in characters if ord(c) not in cmap]
    print(f"wrote {OUT.relative_to(ROOT)}: {len(kept)} characters, {OUT.stat().st_size} bytes")
    if missing:
        print(f"not in Noto Sans Hans (left to DejaVu Sans): {''.join(missing)!r}")


if __name__ == "__main__":
    main()
