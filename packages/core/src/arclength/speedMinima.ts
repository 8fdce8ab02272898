/**
 * Where the speed |P_i'(u)| of a cubic segment has interior local minima.
 *
 * The arc-length integrand |P'(u)| has a kink (a "V", not differentiable) wherever P'(u) = 0,
 * for example where a segment doubles back on itself along a line. Adaptive quadrature that
 * compares an interval with its halves can be fooled by a kink that no quadrature node of
 * either level reaches (both levels then integrate the same smooth polynomial and agree), so
 * the integrator splits every segment at these points first.
 *
 * Minima of the speed are minima of q(u) = |P'(u)|^2, i.e. sign changes from - to + of
 *   q'(u) / 2 = P'(u) · P''(u) = sum over axes of (2A^2 u^3 + 3AB u^2 + (B^2 + 2AC) u + BC)
 * where P'(u) = A u^2 + B u + C per axis (A = 3a, B = 2b, C = c). This cubic is scanned at 64
 * points for sign changes, each refined by bisection to a full-precision root.
 *
 * Returns the minima in (0, 1), ascending (at most two: a cubic has at most two local minima
 * between its three roots). Writes nothing when there are none.
 */
const END_MARGIN = 2 ** -30;

export function speedMinima(derivatives: Float64Array, dim: number, segment: number): number[] {
  let c3 = 0;
  let c2 = 0;
  let c1 = 0;
  let c0 = 0;
  for (let axis = 0; axis < dim; axis++) {
    const o = (segment * dim + axis) * 3;
    const A = derivatives[o]!;
    const B = derivatives[o + 1]!;
    const C = derivatives[o + 2]!;
    c3 += 2 * A * A;
    c2 += 3 * A * B;
    c1 += B * B + 2 * A * C;
    c0 += B * C;
  }
  const g = (u: number) => ((c3 * u + c2) * u + c1) * u + c0;
  const minima: number[] = [];
  const steps = 64;
  let previousU = 0;
  let previous = g(0);
  for (let k = 1; k <= steps; k++) {
    const u = k / steps;
    const value = g(u);
    if (previous < 0 && value >= 0) {
      let lo = previousU;
      let hi = u;
      for (let iteration = 0; iteration < 60 && hi - lo > Number.EPSILON; iteration++) {
        const mid = (lo + hi) / 2;
        if (g(mid) < 0) lo = mid;
        else hi = mid;
      }
      const root = (lo + hi) / 2;
      // Minima within 2^-30 of an end are the end itself (no interior kink to split at).
      if (root > END_MARGIN && root < 1 - END_MARGIN) minima.push(root);
    }
    previousU = u;
    previous = value;
  }
  return minima;
}
