/**
 * Maps a pointer position (client CSS pixels) into the SVG's user space, i.e. the drawing's
 * view coordinates, whatever the CSS scaling and letterboxing of the <svg> element.
 */
export function clientToDrawing(
  svg: SVGSVGElement,
  clientX: number,
  clientY: number,
): [number, number] | null {
  const matrix = svg.getScreenCTM();
  if (!matrix) return null;
  const point = new DOMPoint(clientX, clientY).matrixTransform(matrix.inverse());
  return [point.x, point.y];
}

/** Drawing units per CSS pixel (to keep hit radii constant on screen). */
export function drawingUnitsPerPixel(svg: SVGSVGElement): number {
  const matrix = svg.getScreenCTM();
  const scale = matrix ? Math.hypot(matrix.a, matrix.b) : 1;
  return scale > 0 ? 1 / scale : 1;
}
