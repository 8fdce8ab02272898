/**
 * The speed interpolant of a table interval (segmentTable.ts): |Q'| at the 8 Chebyshev points
 * of [u0, u1], turned into the power-form coefficients of its degree-7 interpolating polynomial
 * in t = (u - um) / hu by one fixed matrix.
 */

/** Degree + 1 of the speed interpolant. */
export const SPEED_POINTS = 8;
/** The interpolation points t_k = cos((2k + 1) pi / 16) on [-1, 1]. */
export const CHEBYSHEV = Float64Array.from({ length: SPEED_POINTS }, (_, k) =>
  Math.cos(((2 * k + 1) * Math.PI) / (2 * SPEED_POINTS)),
);
/**
 * Power-form coefficients from values at the Chebyshev points: a_j = sum_k POWER[j][k] v_k
 * (the inverse of the Vandermonde matrix, from the Chebyshev interpolant
 * p = sum_n c_n T_n with c_n = (2 - [n = 0]) / 8 sum_k v_k T_n(t_k), and T_n's monomials).
 */
export const POWER = (() => {
  const n = SPEED_POINTS;
  // Monomial coefficients of T_0 … T_{n-1}.
  const T: number[][] = [[1], [0, 1]];
  for (let m = 2; m < n; m++) {
    const next = new Array<number>(m + 1).fill(0);
    for (let j = 0; j < T[m - 1]!.length; j++) next[j + 1]! += 2 * T[m - 1]![j]!;
    for (let j = 0; j < T[m - 2]!.length; j++) next[j]! -= T[m - 2]![j]!;
    T.push(next);
  }
  const matrix = new Float64Array(n * n);
  for (let k = 0; k < n; k++) {
    const theta = ((2 * k + 1) * Math.PI) / (2 * n);
    for (let m = 0; m < n; m++) {
      const weight = ((m === 0 ? 1 : 2) / n) * Math.cos(m * theta);
      const monomials = T[m]!;
      for (let j = 0; j < monomials.length; j++) matrix[j * n + k]! += weight * monomials[j]!;
    }
  }
  return matrix;
})();
