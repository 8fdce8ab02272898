/**
 * Distance between point a of `expected` and point b of `got` (flat coordinates, `dim` each):
 * the Euclidean norm of the difference.
 */
export function pointDistance(
  expected: ArrayLike<number>,
  a: number,
  got: ArrayLike<number>,
  b: number,
  dim: number,
): number {
  let sum = 0;
  for (let axis = 0; axis < dim; axis++) {
    const d = expected[a * dim + axis]! - got[b * dim + axis]!;
    sum += d * d;
  }
  return Math.sqrt(sum);
}

/** Result of {@link comparePoints}. */
export interface PointComparison {
  /** Largest distance over the points both lists have (0 when none). */
  maxError: number;
  /** First index whose distance exceeds the tolerance or that only one list has; -1 if none. */
  firstMismatch: number;
}

/**
 * Compares two point lists item by item: the largest distance over their common points and the
 * first index that differs by more than `tolerance` (or, when all common points agree and the
 * counts differ, the first index only one of them has).
 */
export function comparePoints(
  expected: ArrayLike<number>,
  got: ArrayLike<number>,
  dim: number,
  tolerance: number,
): PointComparison {
  const ne = expected.length / dim;
  const ng = got.length / dim;
  const common = Math.min(ne, ng);
  let maxError = 0;
  let firstMismatch = -1;
  for (let i = 0; i < common; i++) {
    const d = pointDistance(expected, i, got, i, dim);
    // NaN (a printed "nan") is a mismatch too.
    if (!(d <= maxError)) maxError = Number.isNaN(d) ? Number.POSITIVE_INFINITY : Math.max(maxError, d);
    if (firstMismatch < 0 && !(d <= tolerance)) firstMismatch = i;
  }
  if (firstMismatch < 0 && ne !== ng) firstMismatch = common;
  return { maxError, firstMismatch };
}

/** True when both lists have the same points, each within `tolerance`. */
export function samePoints(
  expected: ArrayLike<number>,
  got: ArrayLike<number>,
  dim: number,
  tolerance: number,
): boolean {
  return expected.length === got.length && comparePoints(expected, got, dim, tolerance).firstMismatch < 0;
}

/** The flat coordinates of `rows` (each `dim` numbers), as a Float64Array. */
export function flatten(rows: readonly (readonly number[])[], dim: number): Float64Array {
  const out = new Float64Array(rows.length * dim);
  rows.forEach((row, i) => {
    for (let axis = 0; axis < dim; axis++) out[i * dim + axis] = row[axis]!;
  });
  return out;
}
