/**
 * Gauss-Legendre quadrature rules on [-1, 1]: the n abscissae x_i are the roots of the Legendre
 * polynomial P_n and the weights are w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2) (Abramowitz and Stegun
 * 25.4.29). An n-point rule integrates polynomials of degree <= 2n - 1 exactly.
 *
 * The roots are computed once, at module load, by Newton's method from Tricomi's initial guess
 * x ~ cos(pi (i - 1/4) / (n + 1/2)), with the three-term recurrence
 * (k + 1) P_{k+1}(x) = (2k + 1) x P_k(x) - k P_{k-1}(x); this reaches full double precision in a
 * few iterations and avoids transcribing tables.
 */
export interface QuadratureRule {
  /** Abscissae on [-1, 1], ascending. */
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

/**
 * The n-point Gauss-Legendre rule on [-1, 1] (n a positive integer; nodes ascending, symmetric
 * about 0), computed as described above. Over [a, b]: the nodes map to (a + b)/2 + (b − a)/2 · x_i
 * and the weights scale by (b − a)/2. Exact for polynomials of degree ≤ 2n − 1.
 */
export function gaussLegendreRule(n: number): QuadratureRule {
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  for (let i = 0; i < Math.ceil(n / 2); i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let derivative = 0;
    for (let iteration = 0; iteration < 100; iteration++) {
      let p0 = 1;
      let p1 = x;
      for (let k = 1; k < n; k++) {
        const p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
        p0 = p1;
        p1 = p2;
      }
      // P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1)
      derivative = (n * (x * p1 - p0)) / (x * x - 1);
      const step = p1 / derivative;
      x -= step;
      if (Math.abs(step) <= 1e-16) break;
    }
    const weight = 2 / ((1 - x * x) * derivative * derivative);
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weight;
    weights[n - 1 - i] = weight;
  }
  if (n % 2 === 1) nodes[(n - 1) / 2] = 0;
  return { nodes, weights };
}

/** The 8-point rule (exact for degree 15) used by the adaptive integrator and by table queries. */
export const GAUSS_LEGENDRE_8: QuadratureRule = gaussLegendreRule(8);
