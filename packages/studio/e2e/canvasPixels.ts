import type { Locator, Page } from "@playwright/test";

/** A picture decoded to RGBA: 4 bytes a pixel, row after row from the top left. */
export interface Rgba {
  width: number;
  height: number;
  rgba: Uint8ClampedArray;
}

/** A canvas read back: its pixels, its PNG data URL, and CSS pixels per canvas pixel. */
export interface CanvasImage extends Rgba {
  url: string;
  cssPerPixel: number;
}

/** A test of one pixel's colour (0..255 a channel). */
export type ColourTest = (r: number, g: number, b: number) => boolean;

/** Decodes a PNG (or any image) data URL in the browser, as the page would show it. */
export async function decodeImage(page: Page, url: string): Promise<Rgba> {
  return page.evaluate(async (source) => {
    const image = new Image();
    image.src = source;
    await image.decode();
    const copy = document.createElement("canvas");
    copy.width = image.width;
    copy.height = image.height;
    const context = copy.getContext("2d")!;
    context.drawImage(image, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    return { width: copy.width, height: copy.height, rgba: data };
  }, url);
}

/**
 * Reads a canvas back through toDataURL, what "save image" would give: for a WebGL canvas, the
 * frame it last presented (its drawing buffer is not preserved, so readPixels would see nothing).
 */
export async function readCanvas(canvas: Locator): Promise<CanvasImage> {
  const { url, cssPerPixel } = await canvas.evaluate((node) => {
    const element = node as HTMLCanvasElement;
    return {
      url: element.toDataURL("image/png"),
      cssPerPixel: element.getBoundingClientRect().width / element.width,
    };
  });
  return { ...(await decodeImage(canvas.page(), url)), url, cssPerPixel };
}

/** How many pixels of an RGBA array pass `test`. */
export function countPixels(rgba: Uint8Array | Uint8ClampedArray, test: ColourTest): number {
  let count = 0;
  for (let i = 0; i < rgba.length; i += 4) if (test(rgba[i]!, rgba[i + 1]!, rgba[i + 2]!)) count++;
  return count;
}

/** The pixels of an RGBA picture `width` wide that pass `test`: their count and centroid (pixels). */
export function pixelCentroid(
  rgba: Uint8Array | Uint8ClampedArray,
  width: number,
  test: ColourTest,
): { count: number; cx: number; cy: number } {
  let count = 0;
  let sx = 0;
  let sy = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    if (!test(rgba[i]!, rgba[i + 1]!, rgba[i + 2]!)) continue;
    count++;
    sx += (i / 4) % width;
    sy += Math.floor(i / 4 / width);
  }
  return { count, cx: sx / count, cy: sy / count };
}

/** Unlike the 3D path view's white background. */
export const unlikeWhite: ColourTest = (r, g, b) => r < 235 || g < 235 || b < 235;
