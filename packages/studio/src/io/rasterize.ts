/**
 * Rasterises a standalone SVG document into a PNG at `width` x `height` pixels, through an
 * <img> and a 2D canvas (the browser's own SVG renderer, so the PNG matches the SVG).
 */
export async function svgToPng(svg: string, width: number, height: number): Promise<Blob> {
  const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  try {
    const image = new Image(width, height);
    image.decoding = "async";
    image.src = url;
    await image.decode();
    const canvas = document.createElement("canvas");
    canvas.width = width;
    canvas.height = height;
    const context = canvas.getContext("2d");
    if (!context) throw new Error("PNG export: this browser gives no 2D canvas");
    context.drawImage(image, 0, 0, width, height);
    return await new Promise<Blob>((resolve, reject) => {
      canvas.toBlob(
        (blob) => (blob ? resolve(blob) : reject(new Error("PNG export: the canvas produced no image"))),
        "image/png",
      );
    });
  } finally {
    URL.revokeObjectURL(url);
  }
}
