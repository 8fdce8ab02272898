import { segmentControlPoints } from "../curves/endpoints.js";
import { sampleCurve } from "../curves/sampling.js";
import { toNestedArrays } from "../geometry/pointList.js";
import { buildPathCurve } from "./pathCurve.js";
import type { CurveSpec, PathScene } from "./schema.js";

export interface PathSegmentSample {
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
}

/** The evaluated geometry of a path scene (what `animlab sample` prints). */
export function samplePathScene(scene: PathScene): PathSample {
  const { path } = scene;
  const curve = buildPathCurve(path);
  const samples = sampleCurve(curve, path.grain);
  const dim = curve.dim;
  const quad = new Float64Array(4 * dim);
  const points = { dim, count: path.points.length, coords: new Float64Array(path.points.flat()) };
  const start = new Float64Array(3);
  const end = new Float64Array(3);
  const segments: PathSegmentSample[] = [];
  const n = path.points.length;
  for (let segment = 0; segment < curve.segmentCount; segment++) {
    segmentControlPoints(points, segment, path.closed, path.endpoints, quad);
    const controlIndices = [segment - 1, segment, segment + 1, segment + 2].map((i) =>
      path.closed ? ((i % n) + n) % n : i,
    );
    curve.derivativeAt(segment, 0, start);
    curve.derivativeAt(segment, 1, end);
    segments.push({
      index: segment,
      controlIndices,
      controlPoints: toNestedArrays({ dim, count: 4, coords: quad }),
      coefficients: Array.from({ length: dim }, (_, axis) => curve.segmentCoefficients(segment, axis)),
      startTangent: Array.from(start.subarray(0, dim)),
      endTangent: Array.from(end.subarray(0, dim)),
      firstSample: segment * path.grain,
    });
  }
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
  };
}
