/**
 * Sederberg et al.'s closure correction (1993, section 4.2): the interpolated edges
 * L_i (cos alpha_i, sin alpha_i) of a closed polygon need not sum to zero. Lengths are changed to
 * L_i + S_i, minimising
 *
 *   sum_i S_i^2 / L_ABi^2   subject to   sum_i (L_i + S_i) cos alpha_i = 0,  sum_i (L_i + S_i) sin alpha_i = 0,
 *
 * with L_ABi = max(|L_Ai - L_Bi|, 1e-4 max_j |L_Aj - L_Bj|) (edges that change most absorb most
 * of the correction). Lagrange multipliers give S_i = w_i (l1 cos alpha_i + l2 sin alpha_i),
 * w_i = L_ABi^2, and the 2x2 system
 *
 *   [ sum w c^2   sum w s c ] [l1]   [-E]
 *   [ sum w s c   sum w s^2 ] [l2] = [-F],   E = sum L_i cos alpha_i, F = sum L_i sin alpha_i.
 *
 * Guard: when no edge length changes between the keys (max_j |L_Aj - L_Bj| = 0) all w_i = 1. A
 * singular system (all edges parallel) leaves the lengths as they are.
 */

/** The weights w_i = L_ABi^2 of a pair of keys (they depend only on the keys: computed once per pair). */
export function closureWeights(
  lengthsA: ArrayLike<number>,
  lengthsB: ArrayLike<number>,
  out: Float64Array = new Float64Array(lengthsA.length),
): Float64Array {
  const m = out.length;
  let maxChange = 0;
  for (let i = 0; i < m; i++) maxChange = Math.max(maxChange, Math.abs(lengthsA[i]! - lengthsB[i]!));
  const floor = 1e-4 * maxChange;
  for (let i = 0; i < m; i++) {
    const lab = maxChange > 0 ? Math.max(Math.abs(lengthsA[i]! - lengthsB[i]!), floor) : 1;
    out[i] = lab * lab;
  }
  return out;
}

/**
 * Adjusts `lengths` in place so that the edges of directions (cos[i], sin[i]) close; returns the
 * remaining gap |sum of edges| (rounding level when solved). No allocation, no trigonometry: the
 * caller evaluates cos alpha_i and sin alpha_i once per frame and reuses them to chain the edges.
 */
export function closeByLengthCorrection(
  lengths: Float64Array,
  cos: Float64Array,
  sin: Float64Array,
  weights: Float64Array,
): number {
  const m = lengths.length;
  let e = 0;
  let f = 0;
  let scc = 0;
  let ssc = 0;
  let sss = 0;
  for (let i = 0; i < m; i++) {
    const c = cos[i]!;
    const s = sin[i]!;
    const w = weights[i]!;
    e += lengths[i]! * c;
    f += lengths[i]! * s;
    scc += w * c * c;
    ssc += w * s * c;
    sss += w * s * s;
  }
  const determinant = scc * sss - ssc * ssc;
  if (!(Math.abs(determinant) > 1e-14 * (scc + sss) * (scc + sss))) return Math.hypot(e, f);
  const l1 = (-e * sss + f * ssc) / determinant;
  const l2 = (-f * scc + e * ssc) / determinant;
  let gx = 0;
  let gy = 0;
  for (let i = 0; i < m; i++) {
    const c = cos[i]!;
    const s = sin[i]!;
    lengths[i] = lengths[i]! + weights[i]! * (l1 * c + l2 * s);
    gx += lengths[i]! * c;
    gy += lengths[i]! * s;
  }
  return Math.hypot(gx, gy);
}
