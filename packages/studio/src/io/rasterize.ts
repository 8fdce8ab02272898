import { t } from "../i18n/index.js";

/**
 * Draws a standalone SVG document onto a 2D canvas context at `width` x `height` pixels, through
 * an <img> (the browser's own SVG renderer). The PNG export and every frame of an animation
 * export are drawn this way, so they match the SVG.
 */
export async function drawSvg(
  context: CanvasRenderingContext2D,
  svg: string,
  width: number,
  height: number,
): Promise<void> {
  const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  try {
    const image = new Image(width, height);
    image.decoding = "async";
    image.src = url;
    await image.decode();
    context.clearRect(0, 0, width, height);
    context.drawImage(image, 0, 0, width, height);
  } finally {
    URL.revokeObjectURL(url);
  }
}

/** Rasterises a standalone SVG document into a PNG at `width` x `height` pixels. */
export async function svgToPng(svg: string, width: number, height: number): Promise<Blob> {
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext("2d");
  if (!context) throw new Error(t("files.noCanvas"));
  await drawSvg(context, svg, width, height);
  return await new Promise<Blob>((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(t("files.noImage")))), "image/png");
  });
}
