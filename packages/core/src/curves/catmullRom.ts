import { requireNumberInRange } from "../errors.js";
import type { PointsInput } from "../geometry/pointList.js";
import { resolveSplineInput, type SplineOptions } from "./curveOptions.js";
import { hermiteToPowerForm } from "./hermite.js";
import { localSpline } from "./localSpline.js";
import type { PiecewiseCubic } from "./piecewiseCubic.js";

/**
 * Options of catmullRomSpline: the shared spline options (closed, endpoints) and the knot exponent
 * α.
 */
export interface CatmullRomOptions extends SplineOptions {
  /**
   * Knot parameterization exponent: knot intervals are |P(i+1) - P(i)|^alpha.
   * 0 = uniform (the classic Catmull-Rom, identical to Cardinal tau = 0.5), 0.5 = centripetal
   * (default; provably free of cusps and self-intersections within a segment), 1 = chordal.
   */
  alpha?: number;
}

/**
 * Catmull-Rom spline with alpha parameterization (Yuksel, Schaefer, Keyser, "Parameterization
 * and applications of Catmull-Rom curves", Computer-Aided Design 43(7), 2011).
 *
 * The Barry-Goldman pyramid on knots t0 < t1 < t2 < t3, restricted to [t1, t2] and
 * reparameterized to u in [0, 1], is the cubic Hermite segment from P1 to P2 with tangents
 *
 *   m1 = dt1 * ( (P1 - P0)/dt0 - (P2 - P0)/(dt0 + dt1) + (P2 - P1)/dt1 )
 *   m2 = dt1 * ( (P2 - P1)/dt1 - (P3 - P1)/(dt1 + dt2) + (P3 - P2)/dt2 )
 *
 * where dt_k = |P(k+1) - P(k)|^alpha. With alpha = 0 (all dt = 1) this gives m1 = (P2 - P0)/2,
 * the Catmull-Rom tangent.
 *
 * Coincident points (dt = 0), which make the formula 0/0, are handled without NaN:
 * - a segment whose two end points coincide is the constant point (both tangents zero);
 * - a zero neighbouring interval (dt0 or dt2 = 0, e.g. a duplicated phantom end point) is
 *   replaced by dt1, which turns the missing neighbour's term into 0 and leaves the one-sided
 *   tangent (P2 - P1)/2 - as three.js does, but with an exact-zero test instead of its absolute
 *   1e-4 threshold, which depends on the units of the scene.
 */
export function catmullRomSpline(points: PointsInput, options: CatmullRomOptions = {}): PiecewiseCubic {
  const alpha = requireNumberInRange("alpha", options.alpha ?? 0.5, 0, 1);
  return localSpline(resolveSplineInput(points, options), (quad, dim, segment, coefficients) => {
    const d01 = distance(quad, 0, 1, dim);
    const d12 = distance(quad, 1, 2, dim);
    const d23 = distance(quad, 2, 3, dim);
    let dt1 = knotInterval(d12, alpha);
    let dt0 = knotInterval(d01, alpha);
    let dt2 = knotInterval(d23, alpha);
    const constantSegment = d12 === 0;
    if (constantSegment) dt1 = 1;
    if (dt0 === 0) dt0 = dt1;
    if (dt2 === 0) dt2 = dt1;
    for (let axis = 0; axis < dim; axis++) {
      const p0 = quad[axis]!;
      const p1 = quad[dim + axis]!;
      const p2 = quad[2 * dim + axis]!;
      const p3 = quad[3 * dim + axis]!;
      let m1 = 0;
      let m2 = 0;
      if (!constantSegment) {
        m1 = dt1 * ((p1 - p0) / dt0 - (p2 - p0) / (dt0 + dt1) + (p2 - p1) / dt1);
        m2 = dt1 * ((p2 - p1) / dt1 - (p3 - p1) / (dt1 + dt2) + (p3 - p2) / dt2);
      }
      hermiteToPowerForm(p1, p2, m1, m2, coefficients, (segment * dim + axis) * 4);
    }
  });
}

/** |P(i) - P(j)| of two points in a point-major quad, by hypot (no overflow or underflow). */
function distance(quad: Float64Array, i: number, j: number, dim: number): number {
  const dx = quad[j * dim]! - quad[i * dim]!;
  const dy = quad[j * dim + 1]! - quad[i * dim + 1]!;
  return dim === 2 ? Math.hypot(dx, dy) : Math.hypot(dx, dy, quad[j * dim + 2]! - quad[i * dim + 2]!);
}

/** dt = d^alpha, with 0^0 taken as 0 so that coincident points are recognised for every alpha. */
function knotInterval(d: number, alpha: number): number {
  if (d === 0) return 0;
  return alpha === 0 ? 1 : alpha === 0.5 ? Math.sqrt(d) : alpha === 1 ? d : d ** alpha;
}
