import { requireIntegerInRange } from "../errors.js";
import type { PointList } from "../geometry/pointList.js";
import type { PiecewiseCubic } from "./piecewiseCubic.js";

/** Largest grain (points emitted per segment) accepted. */
export const MAX_GRAIN = 10_000;
/** Largest total number of emitted points accepted (16 Mi points, 384 MiB of float64 in 3D). */
export const MAX_SAMPLES = 1 << 24;

/**
 * Number of points {@link sampleCurve} emits: `segmentCount * grain`, plus 1 for an open curve
 * (its last control point). For an open curve through n points that is (n - 1) grain + 1; for a
 * closed one, n grain (the first point is not repeated; draw the polyline closed).
 */
export function sampleCount(segmentCount: number, grain: number, closed: boolean): number {
  return segmentCount * grain + (closed ? 0 : 1);
}

/**
 * The course's sampling, corrected: on each segment the points at u = j / grain for
 * j = 0 .. grain - 1 (so the first is the segment's control point, exactly), and for an open
 * curve the final control point, exactly. The course's loop stopped one point short, read past
 * its array on the last segment and was capped at 1,024 samples and grain < 50; here the bounds
 * are {@link MAX_GRAIN} and {@link MAX_SAMPLES}.
 */
export function sampleCurve(curve: PiecewiseCubic, grain: number): PointList {
  requireIntegerInRange("grain", grain, 1, MAX_GRAIN);
  const count = sampleCount(curve.segmentCount, grain, curve.closed);
  requireIntegerInRange("grain * segments", count, 1, MAX_SAMPLES);
  const { dim, coefficients: k } = curve;
  const coords = new Float64Array(count * dim);
  let w = 0;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    for (let j = 0; j < grain; j++) {
      const u = j / grain;
      for (let axis = 0; axis < dim; axis++) {
        const o = (segment * dim + axis) * 4;
        coords[w++] = ((k[o]! * u + k[o + 1]!) * u + k[o + 2]!) * u + k[o + 3]!;
      }
    }
  }
  if (!curve.closed) {
    const last = curve.segmentCount - 1;
    for (let axis = 0; axis < dim; axis++) coords[w++] = curve.segmentEnds[last * dim + axis]!;
  }
  return { dim, count, coords };
}

/**
 * A dense polyline for drawing: `stepsPerSegment` chords per segment (independent of the
 * scene's grain, which controls the emitted points the course asks for). Closed curves end
 * back on their first point.
 */
export function tessellateCurve(curve: PiecewiseCubic, stepsPerSegment = 32): PointList {
  requireIntegerInRange("stepsPerSegment", stepsPerSegment, 1, MAX_GRAIN);
  const open = sampleCurve(curve, stepsPerSegment);
  if (!curve.closed) return open;
  const { dim } = curve;
  const coords = new Float64Array((open.count + 1) * dim);
  coords.set(open.coords);
  for (let axis = 0; axis < dim; axis++) coords[open.count * dim + axis] = open.coords[axis]!;
  return { dim, count: open.count + 1, coords };
}
