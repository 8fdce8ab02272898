import { existsSync, readFileSync, statSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { courseTerms, drawingToSvg } from "@animlab/core";
import { Resvg } from "@resvg/resvg-js";
import { openSync } from "fontkit";
import { describe, expect, it } from "vitest";
import { catalogText, distinctCharacters } from "../src/figures/locales/catalogText.js";
import { en as figuresEn } from "../src/figures/locales/en.js";
import { figuresMessages } from "../src/figures/locales/index.js";
import { zhCN as figuresZh } from "../src/figures/locales/zh-CN.js";
import { CJK_FONT_FILE, rasterizeSvg } from "../src/rasterize.js";
import { en as reportEn } from "../src/report/locales/en.js";
import { zhCN as reportZh } from "../src/report/locales/zh-CN.js";

// Issue 13 §1: Chinese text in the figures' PNGs renders with the bundled CJK subset, no tofu.

const require = createRequire(import.meta.url);
const DEJAVU = join(dirname(require.resolve("dejavu-fonts-ttf/package.json")), "ttf", "DejaVuSans.ttf");
const cjk = openSync(CJK_FONT_FILE);
const dejavu = openSync(DEJAVU);

/** The CLI's own zh-CN catalogs (packages/cli/src/i18n), when that module is there. */
async function cliCatalogs(): Promise<unknown[]> {
  const index = join(__dirname, "../src/i18n/index.ts");
  if (!existsSync(index)) return [];
  const module = (await import(index)) as { zhCatalogs?: unknown };
  return module.zhCatalogs ? [module.zhCatalogs] : [];
}

/** A picture with one text line, as the figures draw captions (DejaVu Sans font-family). */
function captionSvg(text: string): string {
  return drawingToSvg(
    {
      width: 420,
      height: 60,
      background: "#ffffff",
      shapes: [{ type: "text", role: "label", x: 10, y: 38, text, size: 24, fill: "#000000" }],
    },
    "caption",
  );
}

/** DejaVu Sans alone: what the rasteriser drew before the CJK subset. */
function dejavuOnly(svg: string): Uint8Array {
  return new Resvg(svg, {
    fitTo: { mode: "original" },
    font: { loadSystemFonts: false, fontFiles: [DEJAVU], defaultFontFamily: "DejaVu Sans" },
  }).render().pixels;
}

/** Pixels darker than mid-grey (the glyphs' ink). */
function ink(pixels: Uint8Array): number {
  let count = 0;
  for (let p = 0; p < pixels.length; p += 4) if (pixels[p]! + pixels[p + 1]! + pixels[p + 2]! < 384) count++;
  return count;
}

describe("the CJK font subset (packages/cli/fonts)", () => {
  it("is small, renamed (OFL: no Reserved Font Name) and ships its licence", () => {
    expect(statSync(CJK_FONT_FILE).size).toBeLessThan(400_000);
    expect(cjk.familyName).toBe("animlab CJK");
    expect(cjk.postscriptName).toBe("AnimlabCJK-Regular");
    const licence = readFileSync(join(dirname(CJK_FONT_FILE), "OFL.txt"), "utf8");
    expect(licence).toContain("SIL OPEN FONT LICENSE Version 1.1");
  });

  it("has a glyph (its own or DejaVu's) for every character of every zh-CN catalog and the glossary", async () => {
    const catalogs = [
      figuresZh,
      reportZh,
      Object.values(courseTerms).map((term) => [term.zh, "symbol" in term ? term.symbol : ""]),
      ...(await cliCatalogs()),
    ];
    const characters = distinctCharacters(catalogText(catalogs)).filter((c) => c !== "\n");
    expect(characters.length).toBeGreaterThan(300);
    const missing = characters.filter((c) => {
      const code = c.codePointAt(0)!;
      return !cjk.hasGlyphForCodePoint(code) && !dejavu.hasGlyphForCodePoint(code);
    });
    expect(
      missing.join(""),
      "characters without a glyph: run `python3 scripts/subset-cjk-font.py` (after building core and the CLI) and commit packages/cli/fonts",
    ).toBe("");
    // Every Chinese character is the subset's (DejaVu has none).
    for (const c of characters.filter((c) => /\p{Script=Han}/u.test(c)))
      expect(cjk.hasGlyphForCodePoint(c.codePointAt(0)!), c).toBe(true);
  });

  it("the catalogs have the same keys in both languages (zh typed against en, checked at run time too)", () => {
    const keys = (value: unknown, prefix = ""): string[] =>
      value !== null && typeof value === "object" && !Array.isArray(value)
        ? Object.entries(value).flatMap(([k, v]) => keys(v, `${prefix}${k}.`))
        : [prefix];
    expect(keys(figuresZh).sort()).toEqual(keys(figuresEn).sort());
    expect(keys(reportZh).sort()).toEqual(keys(reportEn).sort());
  });

  it("a Chinese caption rendered to PNG has glyphs that DejaVu alone cannot draw (no tofu)", () => {
    const caption = figuresMessages("zh-CN")("path.grainPanel", { grain: "6" }); // "粒度 = 6"
    expect(caption).toBe("粒度 = 6");
    const svg = captionSvg(caption);
    const withCjk = rasterizeSvg(svg).pixels;
    const without = dejavuOnly(svg);
    let differing = 0;
    for (let p = 0; p < withCjk.length; p += 4)
      if (withCjk[p] !== without[p] || withCjk[p + 1] !== without[p + 1] || withCjk[p + 2] !== without[p + 2])
        differing++;
    expect(differing).toBeGreaterThan(200);
    // The two characters draw ink: more than the "= 6" DejaVu draws alone.
    const digitsOnly = rasterizeSvg(captionSvg("= 6")).pixels;
    expect(ink(withCjk)).toBeGreaterThan(ink(digitsOnly) + 150);
    // The glyphs, not boxes: a CJK character has strokes inside, so its ink differs from a box's.
    const other = rasterizeSvg(captionSvg("张力 = 6")).pixels;
    expect(Buffer.from(other).equals(Buffer.from(withCjk))).toBe(false);
  });

  it("English text renders exactly as with DejaVu alone (the fallback is used only for missing glyphs)", () => {
    for (const text of [
      figuresMessages("en")("path.grainPanel", { grain: "6" }),
      figuresEn.arclength.axisAcceleration,
      "τ = 0.5, α ≤ 1 × 2",
    ]) {
      const svg = captionSvg(text);
      expect(Buffer.from(rasterizeSvg(svg).pixels).equals(Buffer.from(dejavuOnly(svg))), text).toBe(true);
    }
  });
});
