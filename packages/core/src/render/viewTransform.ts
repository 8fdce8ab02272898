/**
 * Maps scene coordinates (x right, y up; 3D points first projected by {@link OrthographicView})
 * to view coordinates (pixels, x right, y down):
 *
 *   viewX = offsetX + scale * x,   viewY = offsetY - scale * y.
 */
export interface ViewTransform {
  scale: number;
  offsetX: number;
  offsetY: number;
}

/**
 * Maps the scene point (x, y) to view pixels: viewX = offsetX + scale x, viewY = offsetY − scale y.
 * Writes into `out` (a new pair by default) and returns it.
 */
export function toView(view: ViewTransform, x: number, y: number, out: number[] = [0, 0]): number[] {
  out[0] = view.offsetX + view.scale * x;
  out[1] = view.offsetY - view.scale * y;
  return out;
}

/**
 * The inverse of toView: the scene point (x, y up) under the view pixel (viewX, viewY). Writes into
 * `out` (a new pair by default) and returns it.
 */
export function toScene(view: ViewTransform, viewX: number, viewY: number, out: number[] = [0, 0]): number[] {
  out[0] = (viewX - view.offsetX) / view.scale;
  out[1] = (view.offsetY - viewY) / view.scale;
  return out;
}

/**
 * The transform that fits the bounding box of `xy` (flat 2D scene coordinates) into a
 * width x height picture with `padding` pixels on each side, uniformly scaled and centred.
 * A box of zero size (one point), or one smaller than 2^-40 of its coordinates, gets scale 1.
 */
export function fitView(
  xy: ArrayLike<number>,
  width: number,
  height: number,
  padding: number,
): ViewTransform {
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (let i = 0; i + 1 < xy.length; i += 2) {
    const x = xy[i]!;
    const y = xy[i + 1]!;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  if (!(minX <= maxX)) return { scale: 1, offsetX: width / 2, offsetY: height / 2 };
  const spanX = maxX - minX;
  const spanY = maxY - minY;
  const availableX = Math.max(1, width - 2 * padding);
  const availableY = Math.max(1, height - 2 * padding);
  // A span below 2^-40 of the largest coordinate is no extent at that magnitude (a picture of
  // points at x = 1e12 whose y differ by 1e-300 would otherwise get scale 1e303, and
  // scale * 1e12 overflows to Infinity, then NaN in the SVG). Fitting it would only magnify
  // rounding: it is drawn as a point, with scale 1.
  const magnitude = Math.max(Math.abs(minX), Math.abs(maxX), Math.abs(minY), Math.abs(maxY));
  const resolution = magnitude * 2 ** -40;
  const candidates = [
    spanX > resolution ? availableX / spanX : Number.POSITIVE_INFINITY,
    spanY > resolution ? availableY / spanY : Number.POSITIVE_INFINITY,
  ];
  let scale = Math.min(candidates[0]!, candidates[1]!);
  if (!Number.isFinite(scale)) scale = 1;
  const centreX = (minX + maxX) / 2;
  const centreY = (minY + maxY) / 2;
  return { scale, offsetX: width / 2 - scale * centreX, offsetY: height / 2 + scale * centreY };
}

/**
 * Orthographic projection of 3D points for 2D pictures: a camera at `azimuth` degrees about
 * the y (up) axis and `elevation` degrees above the x-z plane, looking at the origin. With
 * theta = azimuth, phi = elevation the screen axes are
 *   right = (cos theta, 0, -sin theta),   up = (-sin phi sin theta, cos phi, -sin phi cos theta),
 * both orthogonal to the viewing direction (cos phi sin theta, sin phi, cos phi cos theta).
 */
export interface OrthographicView {
  azimuth: number;
  elevation: number;
}

/** Projects flat points of dimension `dim` to flat 2D; 2D input is copied unchanged. */
export function projectPoints(coords: ArrayLike<number>, dim: 2 | 3, view: OrthographicView): Float64Array {
  const count = Math.floor(coords.length / dim);
  const out = new Float64Array(count * 2);
  if (dim === 2) {
    for (let i = 0; i < count * 2; i++) out[i] = coords[i]!;
    return out;
  }
  const theta = (view.azimuth * Math.PI) / 180;
  const phi = (view.elevation * Math.PI) / 180;
  const rx = Math.cos(theta);
  const rz = -Math.sin(theta);
  const ux = -Math.sin(phi) * Math.sin(theta);
  const uy = Math.cos(phi);
  const uz = -Math.sin(phi) * Math.cos(theta);
  for (let i = 0; i < count; i++) {
    const x = coords[i * 3]!;
    const y = coords[i * 3 + 1]!;
    const z = coords[i * 3 + 2]!;
    out[i * 2] = rx * x + rz * z;
    out[i * 2 + 1] = ux * x + uy * y + uz * z;
  }
  return out;
}

/** Flat 2D scene coordinates [x0, y0, x1, y1, ...] mapped to view coordinates (see toView). */
export function toViewFlat(view: ViewTransform, points: ArrayLike<number>): number[] {
  const out = new Array<number>(points.length);
  for (let i = 0; i + 1 < points.length; i += 2) {
    out[i] = view.offsetX + view.scale * points[i]!;
    out[i + 1] = view.offsetY - view.scale * points[i + 1]!;
  }
  return out;
}
