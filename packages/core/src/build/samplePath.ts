import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";
import { segmentControlPoints } from "../curves/endpoints.js";
import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import { sampleCurve } from "../curves/sampling.js";
import { type PointList, toNestedArrays } from "../geometry/pointList.js";
import type { CurveSpec, PathScene } from "../scene/schema.js";
import { buildPathCurve } from "./pathCurve.js";

/**
 * One segment of a path scene's curve as samplePathScene and samplePathSegment list it: its control
 * points, power-form coefficients and end tangents.
 */
export interface PathSegmentSample {
  /** Index i of the segment, in [0, segmentCount). */
  index: number;
  /** Indices of P(i-1) .. P(i+2) in the control points; -1 and n mark phantom points of an open curve. */
  controlIndices: number[];
  /** The four control points the segment uses, phantom points resolved. */
  controlPoints: number[][];
  /** Power-form coefficients per axis: [a, b, c, d] with P(u) = a u^3 + b u^2 + c u + d. */
  coefficients: number[][];
  /** P'(0) and P'(1). */
  startTangent: number[];
  endTangent: number[];
  /** Index of the segment's first emitted point in `points`. */
  firstSample: number;
}

/**
 * What `animlab sample` reports for a path scene (samplePathScene): the curve's settings, the
 * sampled points, every segment, and the arc length of each segment and of the whole path.
 */
export interface PathSample {
  kind: "path";
  title: string;
  dimension: 2 | 3;
  curve: CurveSpec;
  closed: boolean;
  endpoints: "duplicate" | "reflect";
  grain: number;
  segmentCount: number;
  sampleCount: number;
  /** The emitted points in order: grain per segment, then the last control point if open. */
  points: number[][];
  segments: PathSegmentSample[];
  /** L, the curve's arc length (adaptive Gauss–Legendre, as `sample --at-t` reports it). */
  totalLength: number;
  /** The estimated absolute error of L. */
  lengthError: number;
  /** The arc length of each segment, in segment order (they add up to L). */
  segmentLengths: number[];
}

/**
 * Segment `segment` of a path scene's curve: its four control points (phantom points resolved),
 * power-form coefficients and end tangents, as `samplePathScene` lists it. `curve` is the
 * scene's curve (buildPathCurve(scene.path)) when the caller already has it. The studio's
 * Explain panel asks for the one segment under the pointer: only that segment is evaluated.
 */
export function samplePathSegment(
  scene: PathScene,
  segment: number,
  curve: PiecewiseCubic = buildPathCurve(scene.path),
): PathSegmentSample {
  const { path } = scene;
  const dim = curve.dim;
  const n = path.points.length;
  // Only the points the segment reads are copied: P(i−1) … P(i+2), wrapped on a closed path,
  // clamped on an open one (its phantom points are made from P0, P1 and P(n−2), P(n−1)).
  const coords = new Float64Array(n * dim);
  for (let j = segment - 1; j <= segment + 2; j++) {
    const i = path.closed ? ((j % n) + n) % n : Math.min(n - 1, Math.max(0, j));
    for (let axis = 0; axis < dim; axis++) coords[i * dim + axis] = path.points[i]![axis]!;
  }
  return segmentSample(scene, curve, { dim, count: n, coords }, segment);
}

function segmentSample(
  scene: PathScene,
  curve: PiecewiseCubic,
  points: PointList,
  segment: number,
): PathSegmentSample {
  const { path } = scene;
  const { dim, count: n } = points;
  const quad = new Float64Array(4 * dim);
  segmentControlPoints(points, segment, path.closed, path.endpoints, quad);
  const controlIndices = [segment - 1, segment, segment + 1, segment + 2].map((i) =>
    path.closed ? ((i % n) + n) % n : i,
  );
  const start = new Float64Array(3);
  const end = new Float64Array(3);
  curve.derivativeAt(segment, 0, start);
  curve.derivativeAt(segment, 1, end);
  return {
    index: segment,
    controlIndices,
    controlPoints: toNestedArrays({ dim, count: 4, coords: quad }),
    coefficients: Array.from({ length: dim }, (_, axis) => curve.segmentCoefficients(segment, axis)),
    startTangent: Array.from(start.subarray(0, dim)),
    endTangent: Array.from(end.subarray(0, dim)),
    firstSample: segment * path.grain,
  };
}

/** The evaluated geometry of a path scene (what `animlab sample` prints). */
export function samplePathScene(scene: PathScene): PathSample {
  const { path } = scene;
  const curve = buildPathCurve(path);
  const samples = sampleCurve(curve, path.grain);
  const points = { dim: curve.dim, count: path.points.length, coords: new Float64Array(path.points.flat()) };
  const segments: PathSegmentSample[] = [];
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    segments.push(segmentSample(scene, curve, points, segment));
  }
  const arc = new ArcLengthParameterization(curve);
  return {
    kind: "path",
    title: scene.title,
    dimension: path.dimension,
    curve: path.curve,
    closed: path.closed,
    endpoints: path.endpoints,
    grain: path.grain,
    segmentCount: curve.segmentCount,
    sampleCount: samples.count,
    points: toNestedArrays(samples),
    segments,
    totalLength: arc.totalLength,
    lengthError: arc.lengthError,
    segmentLengths: Array.from(arc.segmentLengths),
  };
}
