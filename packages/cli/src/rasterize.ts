import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { type RenderedImage, Resvg } from "@resvg/resvg-js";

const require = createRequire(import.meta.url);
/** DejaVu Sans from the dejavu-fonts-ttf package: the same glyphs (τ included) on every machine. */
const FONT_FILE = join(dirname(require.resolve("dejavu-fonts-ttf/package.json")), "ttf", "DejaVuSans.ttf");
/**
 * The Chinese fallback: "animlab CJK", a subset of Noto Sans Hans Regular (SIL OFL 1.1) to the
 * glyphs of the zh-CN catalogs and the course glossary (packages/cli/fonts, made by
 * scripts/subset-cjk-font.py). It is in the package beside dist/ (dist/rasterize.js → ../fonts).
 */
export const CJK_FONT_FILE = join(
  dirname(fileURLToPath(import.meta.url)),
  "..",
  "fonts",
  "AnimlabCJK-Regular.otf",
);

/**
 * Renders an SVG document with resvg (a complete SVG renderer) at `scale` times its size.
 * System fonts are not used, so the same SVG gives the same pixels everywhere. Text is drawn in
 * DejaVu Sans (the SVGs' font-family); a character DejaVu has no glyph for (Chinese) falls back
 * to the CJK subset, so English pictures are the pixels DejaVu alone gives.
 */
export function rasterizeSvg(svg: string, scale = 1): RenderedImage {
  const resvg = new Resvg(svg, {
    fitTo: scale === 1 ? { mode: "original" } : { mode: "zoom", value: scale },
    font: { loadSystemFonts: false, fontFiles: [FONT_FILE, CJK_FONT_FILE], defaultFontFamily: "DejaVu Sans" },
  });
  return resvg.render();
}

/** Rasterises an SVG document to PNG at `scale` times its size (see {@link rasterizeSvg}). */
export function svgToPng(svg: string, scale = 1): Uint8Array {
  return rasterizeSvg(svg, scale).asPng();
}
