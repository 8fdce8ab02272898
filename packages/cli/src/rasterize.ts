import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { type RenderedImage, Resvg } from "@resvg/resvg-js";

const require = createRequire(import.meta.url);
/** DejaVu Sans from the dejavu-fonts-ttf package: the same glyphs (τ included) on every machine. */
const FONT_FILE = join(dirname(require.resolve("dejavu-fonts-ttf/package.json")), "ttf", "DejaVuSans.ttf");

/**
 * Renders an SVG document with resvg (a complete SVG renderer) at `scale` times its size.
 * System fonts are not used, so the same SVG gives the same pixels everywhere.
 */
export function rasterizeSvg(svg: string, scale = 1): RenderedImage {
  const resvg = new Resvg(svg, {
    fitTo: scale === 1 ? { mode: "original" } : { mode: "zoom", value: scale },
    font: { loadSystemFonts: false, fontFiles: [FONT_FILE], defaultFontFamily: "DejaVu Sans" },
  });
  return resvg.render();
}

/** Rasterises an SVG document to PNG at `scale` times its size (see {@link rasterizeSvg}). */
export function svgToPng(svg: string, scale = 1): Uint8Array {
  return rasterizeSvg(svg, scale).asPng();
}
