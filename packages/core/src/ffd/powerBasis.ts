/**
 * Bernstein to power basis: b_i^d(x) = sum_k M_ik x^k with
 *   M_ik = C(d, i) C(d - i, k - i) (-1)^(k - i)  for k >= i, 0 otherwise
 * (expand (1 - x)^(d - i) x^i by the binomial theorem). Row-major (d + 1) x (d + 1).
 */
export function bernsteinToPower(d: number): Float64Array {
  const m = new Float64Array((d + 1) * (d + 1));
  for (let i = 0; i <= d; i++) {
    for (let k = i; k <= d; k++)
      m[i * (d + 1) + k] = binomial(d, i) * binomial(d - i, k - i) * ((k - i) % 2 === 0 ? 1 : -1);
  }
  return m;
}

function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return Math.round(r);
}

/**
 * The displacement field of a Bernstein lattice as a polynomial in power form:
 *   D(s, t, u) = sum_abc C_abc s^a t^b u^c,  C_abc = sum_ijk M^l_ia M^m_jb M^n_kc dP_ijk,
 * computed axis by axis (three small matrix products) once per frame. `out` holds
 * (l + 1)(m + 1)(n + 1) xyz coefficients in the same order as the control points.
 */
export function powerCoefficients(
  displacement: Float64Array,
  l: number,
  m: number,
  n: number,
  out: Float64Array,
): Float64Array {
  const ml = bernsteinToPower(l);
  const mm = bernsteinToPower(m);
  const mn = bernsteinToPower(n);
  const ls = l + 1;
  const ms = m + 1;
  const ns = n + 1;
  const a = new Float64Array(displacement.length);
  const b = new Float64Array(displacement.length);
  // Along u: a[i][j][c] = sum_k mn[k][c] d[i][j][k]
  for (let i = 0; i < ls; i++)
    for (let j = 0; j < ms; j++)
      for (let c = 0; c < ns; c++) {
        for (let k = 0; k < ns; k++) {
          const w = mn[k * ns + c]!;
          if (w === 0) continue;
          const src = ((i * ms + j) * ns + k) * 3;
          const dst = ((i * ms + j) * ns + c) * 3;
          a[dst] = a[dst]! + w * displacement[src]!;
          a[dst + 1] = a[dst + 1]! + w * displacement[src + 1]!;
          a[dst + 2] = a[dst + 2]! + w * displacement[src + 2]!;
        }
      }
  // Along t: b[i][bb][c] = sum_j mm[j][bb] a[i][j][c]
  for (let i = 0; i < ls; i++)
    for (let bb = 0; bb < ms; bb++)
      for (let j = 0; j < ms; j++) {
        const w = mm[j * ms + bb]!;
        if (w === 0) continue;
        for (let c = 0; c < ns; c++) {
          const src = ((i * ms + j) * ns + c) * 3;
          const dst = ((i * ms + bb) * ns + c) * 3;
          b[dst] = b[dst]! + w * a[src]!;
          b[dst + 1] = b[dst + 1]! + w * a[src + 1]!;
          b[dst + 2] = b[dst + 2]! + w * a[src + 2]!;
        }
      }
  // Along s: out[aa][bb][c] = sum_i ml[i][aa] b[i][bb][c]
  out.fill(0);
  for (let aa = 0; aa < ls; aa++)
    for (let i = 0; i < ls; i++) {
      const w = ml[i * ls + aa]!;
      if (w === 0) continue;
      for (let bb = 0; bb < ms; bb++)
        for (let c = 0; c < ns; c++) {
          const src = ((i * ms + bb) * ns + c) * 3;
          const dst = ((aa * ms + bb) * ns + c) * 3;
          out[dst] = out[dst]! + w * b[src]!;
          out[dst + 1] = out[dst + 1]! + w * b[src + 1]!;
          out[dst + 2] = out[dst + 2]! + w * b[src + 2]!;
        }
    }
  return out;
}
