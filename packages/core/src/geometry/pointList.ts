import { AnimlabInputError } from "../errors.js";

/** Number of coordinates per point. */
export type Dimension = 2 | 3;

/**
 * A list of points stored flat: point i occupies `coords[i * dim .. i * dim + dim - 1]`.
 * Flat storage keeps hot loops free of per-point objects.
 */
export interface PointList {
  readonly dim: Dimension;
  readonly count: number;
  readonly coords: Float64Array;
}

/** Anything a caller may pass as points: nested arrays or an existing PointList. */
export type PointsInput = ReadonlyArray<ReadonlyArray<number>> | PointList;

function isPointList(points: PointsInput): points is PointList {
  return (points as PointList).coords instanceof Float64Array;
}

/**
 * Copies and validates points into a PointList.
 *
 * Every point must have the same number of coordinates (2 or 3) and every coordinate must be a
 * finite number; otherwise an {@link AnimlabInputError} names the first bad entry, for example
 * `points[3][1] must be a finite number; got NaN`.
 */
export function toPointList(points: PointsInput, field = "points", minCount = 0): PointList {
  if (isPointList(points)) {
    const { dim, count, coords } = points;
    if (dim !== 2 && dim !== 3) throw new AnimlabInputError(`${field}.dim`, dim, "2 or 3");
    if (coords.length !== count * dim) {
      throw new AnimlabInputError(`${field}.coords`, coords, `of length count * dim = ${count * dim}`);
    }
    for (let i = 0; i < coords.length; i++) {
      const c = coords[i]!;
      if (!Number.isFinite(c)) {
        throw new AnimlabInputError(`${field}[${Math.floor(i / dim)}][${i % dim}]`, c, "a finite number");
      }
    }
    if (count < minCount) throw new AnimlabInputError(field, points, `at least ${minCount} points`);
    return { dim, count, coords: coords.slice() };
  }
  if (!Array.isArray(points)) throw new AnimlabInputError(field, points, "an array of points");
  if (points.length < minCount) {
    throw new AnimlabInputError(field, points, `an array of at least ${minCount} points`);
  }
  const first = points[0];
  const dim = first === undefined ? 2 : first.length;
  if (dim !== 2 && dim !== 3) {
    throw new AnimlabInputError(`${field}[0]`, first, "a point of 2 or 3 coordinates");
  }
  const coords = new Float64Array(points.length * dim);
  for (let i = 0; i < points.length; i++) {
    const p = points[i];
    if (!Array.isArray(p) || p.length !== dim) {
      throw new AnimlabInputError(`${field}[${i}]`, p, `a point of ${dim} coordinates, like ${field}[0]`);
    }
    for (let k = 0; k < dim; k++) {
      const c = p[k];
      if (typeof c !== "number" || !Number.isFinite(c)) {
        throw new AnimlabInputError(`${field}[${i}][${k}]`, c, "a finite number");
      }
      coords[i * dim + k] = c;
    }
  }
  return { dim, count: points.length, coords };
}

/** Converts a PointList back to nested arrays (for JSON output). */
export function toNestedArrays(points: PointList): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < points.count; i++) {
    out.push(Array.from(points.coords.subarray(i * points.dim, (i + 1) * points.dim)));
  }
  return out;
}
