import type { PointsInput } from "../geometry/pointList.js";
import { cardinalMatrix } from "./cardinalMatrix.js";
import { resolveSplineInput, type SplineOptions } from "./curveOptions.js";
import { localSpline } from "./localSpline.js";
import type { PiecewiseCubic } from "./piecewiseCubic.js";

/**
 * Options of cardinalSpline: the shared spline options (closed, endpoints) and the course's tension
 * τ.
 */
export interface CardinalOptions extends SplineOptions {
  /** The course's tau in [0, 1]; default 0.5 (Catmull-Rom). 0 is exactly allowed (straight segments). */
  tension?: number;
}

/**
 * The Cardinal spline of the course guide, built segment by segment from the matrix form
 *
 *   P_i(u) = [u^3 u^2 u 1] M(tau) [P(i-1) P(i) P(i+1) P(i+2)]^T.
 *
 * The power-form coefficients of segment i are the rows of M(tau) applied to the geometry
 * vector G = (P(i-1), P(i), P(i+1), P(i+2)): a = M[0]·G, b = M[1]·G, c = M[2]·G, d = M[3]·G.
 * This is exactly the course's `Matrix(a, b, c, d, alpha)`, which computes p0..p3 as those rows
 * and returns p3 + alpha (p2 + alpha (p1 + alpha p0)); here the rows are applied once per
 * segment instead of once per sample.
 *
 * Unlike the course's sample code, any number (>= 2) of points is accepted, the last segment
 * reads no memory past the end (phantom points, see {@link localSpline}), and the curve can be
 * closed.
 */
export function cardinalSpline(points: PointsInput, options: CardinalOptions = {}): PiecewiseCubic {
  const tau = options.tension ?? 0.5;
  const m = cardinalMatrix(tau); // validates tau in [0, 1]
  return localSpline(resolveSplineInput(points, options), (quad, dim, segment, coefficients) => {
    for (let axis = 0; axis < dim; axis++) {
      const g0 = quad[axis]!;
      const g1 = quad[dim + axis]!;
      const g2 = quad[2 * dim + axis]!;
      const g3 = quad[3 * dim + axis]!;
      const o = (segment * dim + axis) * 4;
      for (let row = 0; row < 4; row++) {
        coefficients[o + row] =
          m[row * 4]! * g0 + m[row * 4 + 1]! * g1 + m[row * 4 + 2]! * g2 + m[row * 4 + 3]! * g3;
      }
    }
  });
}
