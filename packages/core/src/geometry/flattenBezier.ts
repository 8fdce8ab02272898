import { AnimlabInputError } from "../errors.js";
import type { PathSegment } from "./svgPathData.js";

/**
 * Subdivisions of a Bézier of degree n so that its uniform flattening deviates at most `tolerance`
 * from it (Wang's formula, see e.g. Sederberg, "Computer Aided Geometric Design", 2012, 10.6):
 * N = ceil(sqrt(n (n - 1) M / (8 tolerance))), M = max_i |P_i - 2 P_(i+1) + P_(i+2)|, at most 64.
 * `control` is flat [x0, y0, x1, y1, ...].
 */
export function bezierSubdivisions(control: ArrayLike<number>, tolerance: number): number {
  const degree = control.length / 2 - 1;
  let m = 0;
  for (let i = 0; i + 2 <= degree; i++) {
    const dx = control[2 * i]! - 2 * control[2 * i + 2]! + control[2 * i + 4]!;
    const dy = control[2 * i + 1]! - 2 * control[2 * i + 3]! + control[2 * i + 5]!;
    m = Math.max(m, Math.hypot(dx, dy));
  }
  if (!(tolerance > 0) || m === 0) return 1;
  return Math.min(64, Math.max(1, Math.ceil(Math.sqrt((degree * (degree - 1) * m) / (8 * tolerance)))));
}

const scratch = new Float64Array(8);

/**
 * The Bézier of the given control points (flat, degree ≤ 3) at t, by de Casteljau's algorithm
 * (repeated linear interpolation, b_i^(r) = (1 - t) b_i^(r-1) + t b_(i+1)^(r-1)), written to
 * out[offset], out[offset + 1]. No allocation.
 */
export function bezierPointAt(
  control: ArrayLike<number>,
  t: number,
  out: number[] | Float64Array,
  offset = 0,
): void {
  const count = control.length;
  for (let i = 0; i < count; i++) scratch[i] = control[i]!;
  for (let level = count / 2 - 1; level > 0; level--) {
    for (let i = 0; i < level; i++) {
      scratch[2 * i] = (1 - t) * scratch[2 * i]! + t * scratch[2 * i + 2]!;
      scratch[2 * i + 1] = (1 - t) * scratch[2 * i + 1]! + t * scratch[2 * i + 3]!;
    }
  }
  out[offset] = scratch[0]!;
  out[offset + 1] = scratch[1]!;
}

/** A flattened subpath: its points flat [x0, y0, ...], whether it is closed, and its corners. */
export interface FlatSubpath {
  xy: number[];
  closed: boolean;
  /** Indices (point numbers) of segment end points, ascending: the corners a correspondence may keep. */
  corners: number[];
}

/** Options of {@link flattenPathSegments}: how close the polylines follow the curves, and a point budget. */
export interface FlattenOptions {
  /** Largest distance of the polyline from the curve (Wang's bound per Bézier). */
  tolerance: number;
  /** Refuse more points than this in all (AnimlabInputError, field `maxPoints`). */
  maxPoints?: number;
}

/**
 * Path segments (parseSvgPathData) as polylines: each Bézier replaced by its points at
 * t = j / N, N from bezierSubdivisions, segment end points kept as corners, repeated points
 * dropped. A subpath is closed if it ends with Z or returns to its first point (that repeated
 * last point dropped); subpaths of fewer than 2 distinct points are left out. Coordinates must be
 * finite (AnimlabInputError otherwise).
 */
export function flattenPathSegments(
  segments: readonly PathSegment[],
  options: FlattenOptions,
): FlatSubpath[] {
  const { tolerance } = options;
  const maxPoints = options.maxPoints ?? Number.POSITIVE_INFINITY;
  const outlines: FlatSubpath[] = [];
  let current: FlatSubpath | null = null;
  let total = 0;
  let x = 0;
  let y = 0;
  let startX = 0;
  let startY = 0;
  const point = [0, 0];
  const add = (px: number, py: number, corner: boolean) => {
    const c = current!;
    const n = c.xy.length / 2;
    if (n > 0 && c.xy[2 * n - 2] === px && c.xy[2 * n - 1] === py) {
      if (corner && c.corners[c.corners.length - 1] !== n - 1) c.corners.push(n - 1);
      return;
    }
    total++;
    if (total > maxPoints)
      throw new AnimlabInputError("maxPoints", maxPoints, "at least the flattened point count");
    if (corner) c.corners.push(n);
    c.xy.push(px, py);
  };
  const finish = () => {
    if (!current) return;
    const { xy } = current;
    const n = xy.length / 2;
    if (n > 2 && xy[0] === xy[2 * n - 2] && xy[1] === xy[2 * n - 1]) {
      xy.length -= 2;
      current.corners = current.corners.filter((c) => c < n - 1);
      current.closed = true;
    }
    if (xy.length >= 4) outlines.push(current);
    current = null;
  };
  const control = [0, 0, 0, 0, 0, 0, 0, 0];
  segments.forEach(({ command, values }, index) => {
    for (const v of values)
      if (!Number.isFinite(v))
        throw new AnimlabInputError(`segments[${index}] (${command})`, v, "a finite number");
    if (command === "M") {
      finish();
      current = { xy: [], closed: false, corners: [] };
      [x, y] = [values[0]!, values[1]!];
      [startX, startY] = [x, y];
      add(x, y, true);
      return;
    }
    if (!current) {
      current = { xy: [], closed: false, corners: [] };
      add(x, y, true);
    }
    if (command === "Z") {
      current.closed = true;
      [x, y] = [startX, startY];
      finish();
      return;
    }
    if (command === "C" || command === "Q") {
      control.length = values.length + 2;
      control[0] = x;
      control[1] = y;
      for (let i = 0; i < values.length; i++) control[i + 2] = values[i]!;
      const n = bezierSubdivisions(control, tolerance);
      for (let j = 1; j < n; j++) {
        bezierPointAt(control, j / n, point);
        add(point[0]!, point[1]!, false);
      }
    }
    x = values[values.length - 2]!;
    y = values[values.length - 1]!;
    add(x, y, true);
  });
  finish();
  return outlines;
}
