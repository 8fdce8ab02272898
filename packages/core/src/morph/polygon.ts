/**
 * 2D outlines for morphing: points stored flat, [x0, y0, x1, y1, ...]. A closed outline's last
 * point joins its first; an open polyline's does not.
 */

/** Signed area by the shoelace formula, (1/2) sum (x_i y_{i+1} - x_{i+1} y_i); > 0 counter-clockwise. 0 for open polylines. */
export function signedArea(xy: ArrayLike<number>, closed: boolean): number {
  if (!closed) return 0;
  const n = xy.length / 2;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    sum += xy[2 * i]! * xy[2 * j + 1]! - xy[2 * j]! * xy[2 * i + 1]!;
  }
  return sum / 2;
}

/** Edge count: n for a closed outline, n - 1 for an open polyline. */
export function edgeCount(pointCount: number, closed: boolean): number {
  return closed ? pointCount : pointCount - 1;
}

/** Lengths and angles (atan2, in (-pi, pi]) of the edges P(i+1) - P(i). */
export function edgePolar(
  xy: ArrayLike<number>,
  closed: boolean,
  lengths: Float64Array,
  angles: Float64Array,
): void {
  const n = xy.length / 2;
  const m = edgeCount(n, closed);
  for (let i = 0; i < m; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const dx = xy[2 * j]! - xy[2 * i]!;
    const dy = xy[2 * j + 1]! - xy[2 * i + 1]!;
    lengths[i] = Math.hypot(dx, dy);
    angles[i] = Math.atan2(dy, dx);
  }
}

/**
 * The length of the polyline through the points (flat [x0, y0, x1, y1, ...]), with the closing edge
 * from the last point back to the first when `closed`.
 */
export function perimeter(xy: ArrayLike<number>, closed: boolean): number {
  const n = xy.length / 2;
  const m = edgeCount(n, closed);
  let sum = 0;
  for (let i = 0; i < m; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    sum += Math.hypot(xy[2 * j]! - xy[2 * i]!, xy[2 * j + 1]! - xy[2 * i + 1]!);
  }
  return sum;
}

/** The mean of the vertices. */
export function vertexCentroid(xy: ArrayLike<number>): [number, number] {
  const n = xy.length / 2;
  let x = 0;
  let y = 0;
  for (let i = 0; i < n; i++) {
    x += xy[2 * i]!;
    y += xy[2 * i + 1]!;
  }
  return [x / n, y / n];
}

/** x - 2 pi round(x / 2 pi): the angle in [-pi, pi] equivalent to x. */
export function wrapAngle(x: number): number {
  return x - 2 * Math.PI * Math.round(x / (2 * Math.PI));
}
