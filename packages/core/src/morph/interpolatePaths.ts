import { AnimlabInputError } from "../errors.js";
import { flattenPathSegments } from "../geometry/flattenBezier.js";
import { parseSvgPathData, pathControlBounds } from "../geometry/svgPathData.js";
import { bestCyclicAlignment } from "./correspondence.js";
import { type PathPiece, pathPieces } from "./pathPieces.js";
import {
  densifyRing,
  openRingAt,
  type PathRing,
  pointRing,
  reverseRing,
  ringCentroid,
  ringWithCount,
} from "./pathRings.js";
import { matchByCentres } from "./pieceMatching.js";

/** A shape as flubber takes it: SVG path data, or one ring of [x, y] points (closed). */
export type PathShape = string | readonly (readonly number[])[];

/** Options of interpolatePaths; the first two are flubber's. */
export interface InterpolatePathsOptions {
  /**
   * Longest edge of the in-between outlines, in the shape's units: longer edges are split into
   * equal parts before the correspondence (smoother in-betweens, more points). Default 10, as in
   * flubber; `false` or Infinity for no splitting.
   */
  maxSegmentLength?: number | false;
  /** true (default): the interpolator returns SVG path data; false: arrays of [x, y] points per outline. */
  string?: boolean;
  /** Largest distance of the flattened outline from a curved segment. Default: 1/1000 of the diagonal of the shape's control points. */
  tolerance?: number;
  /** Decimals written in the path data. Default: every number as the shortest text that reads back the same double. */
  digits?: number;
}

/** One outline of the in-betweens: its points at t = 0 and t = 1 (same count, matched in order), and whether it is closed. */
export interface PathMorphOutline {
  from: Float64Array;
  to: Float64Array;
  closed: boolean;
}

function shapeRings(shape: PathShape, name: string, tolerance: number | undefined): PathRing[] {
  if (typeof shape === "string") {
    let rings: PathRing[];
    try {
      const segments = parseSvgPathData(shape);
      const [minX, minY, maxX, maxY] = pathControlBounds(segments);
      const tol = tolerance ?? 1e-3 * Math.hypot(maxX - minX || 0, maxY - minY || 0);
      rings = flattenPathSegments(segments, { tolerance: tol }).map(({ xy, closed }) => ({
        xy: Float64Array.from(xy),
        closed,
      }));
    } catch (error) {
      if (error instanceof AnimlabInputError)
        throw new AnimlabInputError(`${name}: ${error.field}`, error.value, error.allowed);
      throw error;
    }
    if (rings.length === 0)
      throw new AnimlabInputError(name, shape, "path data with a subpath of at least 2 distinct points");
    return rings;
  }
  if (!Array.isArray(shape) || shape.length < 3)
    throw new AnimlabInputError(name, shape, "SVG path data or a ring of at least 3 [x, y] points");
  const n = shape.length;
  const xy = new Float64Array(2 * n);
  shape.forEach((p, i) => {
    if (!Array.isArray(p) || p.length < 2) throw new AnimlabInputError(`${name}[${i}]`, p, "an [x, y] point");
    for (let k = 0; k < 2; k++) {
      if (!Number.isFinite(p[k])) throw new AnimlabInputError(`${name}[${i}][${k}]`, p[k], "a finite number");
      xy[2 * i + k] = p[k]!;
    }
  });
  // As in flubber, a ring may repeat its first point at the end.
  const repeated = xy[0] === xy[2 * n - 2] && xy[1] === xy[2 * n - 1];
  return [{ xy: repeated ? xy.slice(0, 2 * n - 2) : xy, closed: true }];
}

/** Index of the point of `ring` nearest (x, y) (the lowest index on a tie). */
function nearestPoint(ring: PathRing, x: number, y: number): number {
  let best = 0;
  let bestD = Number.POSITIVE_INFINITY;
  for (let i = 0; i < ring.xy.length / 2; i++) {
    const d = (ring.xy[2 * i]! - x) ** 2 + (ring.xy[2 * i + 1]! - y) ** 2;
    if (d < bestD) [best, bestD] = [i, d];
  }
  return best;
}

function squaredDistance(a: Float64Array, b: Float64Array, reversed: boolean): number {
  const n = a.length / 2;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const j = reversed ? n - 1 - i : i;
    sum += (a[2 * i]! - b[2 * j]!) ** 2 + (a[2 * i + 1]! - b[2 * j + 1]!) ** 2;
  }
  return sum;
}

/**
 * Two outlines with the same number of points, matched point by point. Both closed: edges split
 * to maxSegmentLength, the ring with fewer points given more (ringWithCount) until the counts
 * agree, then the start point of `b` that minimises sum |a_i - b_(i+k)|^2 found by FFT
 * (bestCyclicAlignment, same direction: both were oriented by pathPieces). Otherwise open: a
 * closed one is opened at its point nearest the open one's start (its first point repeated at
 * the end), the counts equalised, and `b` reversed if that lowers the same sum.
 */
function matchRings(a: PathRing, b: PathRing, maxSegmentLength: number): PathMorphOutline {
  const closed = a.closed && b.closed;
  let ra = a;
  let rb = b;
  if (!closed) {
    if (ra.closed) ra = openRingAt(ra, nearestPoint(ra, rb.xy[0]!, rb.xy[1]!));
    if (rb.closed) rb = openRingAt(rb, nearestPoint(rb, ra.xy[0]!, ra.xy[1]!));
  }
  ra = densifyRing(ra, maxSegmentLength);
  rb = densifyRing(rb, maxSegmentLength);
  const count = Math.max(ra.xy.length, rb.xy.length) / 2;
  ra = ringWithCount(ra, count);
  rb = ringWithCount(rb, count);
  if (closed) {
    const { offset } = bestCyclicAlignment(ra.xy, rb.xy, false);
    const to = new Float64Array(2 * count);
    for (let i = 0; i < count; i++) {
      const j = (offset + i) % count;
      to[2 * i] = rb.xy[2 * j]!;
      to[2 * i + 1] = rb.xy[2 * j + 1]!;
    }
    return { from: ra.xy, to, closed };
  }
  if (squaredDistance(ra.xy, rb.xy, true) < squaredDistance(ra.xy, rb.xy, false)) rb = reverseRing(rb);
  return { from: ra.xy, to: rb.xy, closed };
}

/** A hole without a partner: it grows from (or shrinks to) a point at its own centroid. */
function vanishingRing(hole: PathRing, maxSegmentLength: number, holeIsFrom: boolean): PathMorphOutline {
  const ring = densifyRing(hole, maxSegmentLength);
  const [cx, cy] = ringCentroid(ring);
  const point = pointRing(cx, cy, ring.xy.length / 2, true).xy;
  return holeIsFrom ? { from: ring.xy, to: point, closed: true } : { from: point, to: ring.xy, closed: true };
}

function matchPieces(a: PathPiece, b: PathPiece, maxSegmentLength: number): PathMorphOutline[] {
  const out = [matchRings(a.outer, b.outer, maxSegmentLength)];
  const pairs = matchByCentres(a.holes.map(ringCentroid), b.holes.map(ringCentroid), "alone");
  for (const [i, j] of pairs) {
    if (i >= 0 && j >= 0) out.push(matchRings(a.holes[i]!, b.holes[j]!, maxSegmentLength));
    else if (i >= 0) out.push(vanishingRing(a.holes[i]!, maxSegmentLength, true));
    else out.push(vanishingRing(b.holes[j]!, maxSegmentLength, false));
  }
  return out;
}

/**
 * The correspondence behind interpolatePaths: every outline of the in-betweens with its points
 * at t = 0 and t = 1. Each shape's subpaths are flattened (parseSvgPathData,
 * flattenPathSegments) and grouped into pieces, an outer outline with its holes (pathPieces);
 * the pieces of the two shapes are paired by their centres, one to one as far as they go and
 * then the extra pieces of the shape with more to the nearest piece of the other
 * (matchByCentres): one piece turns into several (it is drawn once per partner, the copies on
 * top of each other at t = 0), or several into one. In each pair of pieces, outer outline turns
 * into outer outline and hole into hole (a hole with no partner grows from a point at its
 * centroid, or shrinks to one); see matchRings for the points. The outlines at t = 0 lie on the
 * `from` shape's outlines and hold all their points (likewise at t = 1 for `to`); an outline is
 * closed when both of its ends are.
 */
export function pathMorph(
  from: PathShape,
  to: PathShape,
  options: InterpolatePathsOptions = {},
): PathMorphOutline[] {
  const maxSegmentLength =
    options.maxSegmentLength === false ? Number.POSITIVE_INFINITY : (options.maxSegmentLength ?? 10);
  if (!(maxSegmentLength > 0))
    throw new AnimlabInputError("maxSegmentLength", maxSegmentLength, "a positive number, Infinity or false");
  if (options.tolerance !== undefined && !(options.tolerance > 0 && Number.isFinite(options.tolerance)))
    throw new AnimlabInputError("tolerance", options.tolerance, "a positive finite number");
  const a = pathPieces(shapeRings(from, "from", options.tolerance));
  const b = pathPieces(shapeRings(to, "to", options.tolerance));
  const pairs = matchByCentres(
    a.map((p) => ringCentroid(p.outer)),
    b.map((p) => ringCentroid(p.outer)),
  );
  return pairs.flatMap(([i, j]) => matchPieces(a[i]!, b[j]!, maxSegmentLength));
}

/** The in-between outlines at t: p(t) = (1 - t) p(0) + t p(1) per point (exactly p(0) at t = 0 and p(1) at t = 1), as arrays of [x, y]. */
export function pathMorphPoints(outlines: readonly PathMorphOutline[], t: number): number[][][] {
  return outlines.map(({ from, to }) => {
    const points: number[][] = [];
    for (let i = 0; i < from.length; i += 2)
      points.push([(1 - t) * from[i]! + t * to[i]!, (1 - t) * from[i + 1]! + t * to[i + 1]!]);
    return points;
  });
}

/** A number as path data writes it: rounded to `digits` decimals if given, else the shortest round-trip text; −0 as 0. */
function pathNumber(value: number, digits: number | undefined): string {
  const v = digits === undefined ? value : Math.round(value * 10 ** digits) / 10 ** digits;
  return Object.is(v, -0) ? "0" : String(v);
}

/** The in-between outlines at t as SVG path data: "M x y L x y ... Z" per outline (no Z for an open one), outlines separated by a space. */
export function pathMorphData(outlines: readonly PathMorphOutline[], t: number, digits?: number): string {
  const parts: string[] = [];
  for (const { from, to, closed } of outlines) {
    let d = "";
    for (let i = 0; i < from.length; i += 2) {
      const x = (1 - t) * from[i]! + t * to[i]!;
      const y = (1 - t) * from[i + 1]! + t * to[i + 1]!;
      d += `${i === 0 ? "M" : "L"}${pathNumber(x, digits)} ${pathNumber(y, digits)}`;
    }
    parts.push(closed ? `${d}Z` : d);
  }
  return parts.join(" ");
}

/**
 * Morph between two SVG shapes as path data, flubber's interface:
 * `interpolatePaths(from, to, options)(t)` is the in-between shape at t in [0, 1] (SVG path
 * data, or with `string: false` an array of outlines of [x, y] points). Unlike flubber's
 * interpolate, every subpath counts: several outlines per shape (one piece into several and
 * several into one), holes kept as holes, open paths stay open (see pathMorph). Every t gives the
 * same commands (one M, the same number of L, the same Z), so the strings also interpolate in
 * SMIL or CSS. Draw with the nonzero fill rule (SVG's default): outer outlines run
 * counter-clockwise and holes clockwise (in the shape's coordinates), and the copies of a piece
 * that turns into several overlap at t = 0 without cancelling.
 */
export function interpolatePaths(
  from: PathShape,
  to: PathShape,
  options?: InterpolatePathsOptions & { string?: true },
): (t: number) => string;
export function interpolatePaths(
  from: PathShape,
  to: PathShape,
  options: InterpolatePathsOptions & { string: false },
): (t: number) => number[][][];
export function interpolatePaths(
  from: PathShape,
  to: PathShape,
  options: InterpolatePathsOptions = {},
): ((t: number) => string) | ((t: number) => number[][][]) {
  const outlines = pathMorph(from, to, options);
  if (options.string === false) return (t: number) => pathMorphPoints(outlines, t);
  const { digits } = options;
  if (digits !== undefined && !(Number.isInteger(digits) && digits >= 0 && digits <= 15))
    throw new AnimlabInputError("digits", digits, "an integer from 0 to 15");
  return (t: number) => pathMorphData(outlines, t, digits);
}
