import type { PointList } from "../geometry/pointList.js";

/**
 * How an open curve gets the phantom control points P(-1) and P(n) that its first and last
 * segments need.
 *
 * - `duplicate` (the course's choice, `jd[0] = x[0]`, `jd[np+1] = x[np-1]`): P(-1) = P(0) and
 *   P(n) = P(n-1). The end tangent becomes tau (P(1) - P(0)): the curve leaves the first point
 *   toward the second, and reaches the last point, as the course's question "why is it assigned
 *   like this?" asks students to see.
 * - `reflect` (three.js CatmullRomCurve3): P(-1) = 2 P(0) - P(1), P(n) = 2 P(n-1) - P(n-2), so
 *   the end tangent is 2 tau (P(1) - P(0)), twice as long.
 */
export type EndpointMode = "duplicate" | "reflect";

/** Every EndpointMode, in the order the studio and the CLI list them (the default first). */
export const ENDPOINT_MODES: readonly EndpointMode[] = ["duplicate", "reflect"];

/** Number of segments of a curve through `count` points. */
export function segmentCountFor(count: number, closed: boolean): number {
  return closed ? count : count - 1;
}

/**
 * Writes the four control points P(i-1), P(i), P(i+1), P(i+2) of segment i into `out`
 * (4 * dim numbers: point-major). Closed curves wrap indices modulo n; open curves use
 * phantom points for the indices -1 and n.
 */
export function segmentControlPoints(
  points: PointList,
  segment: number,
  closed: boolean,
  endpoints: EndpointMode,
  out: Float64Array,
): Float64Array {
  const { dim, count: n, coords } = points;
  for (let j = 0; j < 4; j++) {
    const index = segment - 1 + j;
    if (closed) {
      const wrapped = ((index % n) + n) % n;
      for (let axis = 0; axis < dim; axis++) out[j * dim + axis] = coords[wrapped * dim + axis]!;
    } else if (index < 0) {
      for (let axis = 0; axis < dim; axis++) {
        const p0 = coords[axis]!;
        out[j * dim + axis] = endpoints === "duplicate" ? p0 : 2 * p0 - coords[dim + axis]!;
      }
    } else if (index >= n) {
      for (let axis = 0; axis < dim; axis++) {
        const last = coords[(n - 1) * dim + axis]!;
        out[j * dim + axis] = endpoints === "duplicate" ? last : 2 * last - coords[(n - 2) * dim + axis]!;
      }
    } else {
      for (let axis = 0; axis < dim; axis++) out[j * dim + axis] = coords[index * dim + axis]!;
    }
  }
  return out;
}
