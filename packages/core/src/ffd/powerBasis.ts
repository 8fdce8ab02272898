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

/**
 * One lattice axis's basis in piecewise power form: the axis [0, 1] is cut into `spans` equal
 * spans; on span σ (x in [σ/K, (σ+1)/K], local y = K x − σ in [0, 1]) only the control planes
 * first[σ] .. first[σ] + degree are non-zero, and plane first[σ] + i has weight
 *   b(x) = sum_a matrices[σ][i][a] y^a.
 * - Bernstein (global): degree d, every span uses all planes (first = 0); one span gives
 *   bernsteinToPower(d). The power form's rounding error grows with the size of its coefficients
 *   (their row sums grow like 3^d on one span, like (1 + 1/K)^d on K spans), so higher degrees
 *   are cut into more spans (the polynomial is the same; only its expansion point moves).
 * - B-spline of degree p on clamped uniform knots (d + 1 planes, d > p): K = d + 1 − p spans
 *   between the interior knots σ/K; span σ uses planes σ .. σ + p, whose polynomial pieces are
 *   found by the Cox–de Boor recursion carried out on polynomials in y (Piegl and Tiller,
 *   The NURBS Book, eq. 2.5), so they are exact up to rounding.
 */
export interface AxisPowerBasis {
  readonly degree: number;
  readonly spans: number;
  readonly first: Int32Array;
  /** spans × (degree + 1) × (degree + 1), row-major: [σ][plane i][power a]. */
  readonly matrices: Float64Array;
}

export function bernsteinAxisPowerBasis(d: number, spans = 1): AxisPowerBasis {
  if (spans === 1) return { degree: d, spans: 1, first: Int32Array.of(0), matrices: bernsteinToPower(d) };
  const size = d + 1;
  const matrices = new Float64Array(spans * size * size);
  for (let sigma = 0; sigma < spans; sigma++) {
    // On span σ, x = (σ + y) / K: 1 − x = (K − σ)/K − y/K and x = σ/K + y/K; multiply out
    // b_i(x) = C(d, i) (1 − x)^(d − i) x^i as a polynomial in y.
    for (let i = 0; i <= d; i++) {
      let poly: Float64Array = Float64Array.of(binomial(d, i));
      for (let f = 0; f < d - i; f++) poly = timesLinear(poly, (spans - sigma) / spans, -1 / spans);
      for (let f = 0; f < i; f++) poly = timesLinear(poly, sigma / spans, 1 / spans);
      matrices.set(poly, (sigma * size + i) * size);
    }
  }
  return { degree: d, spans, first: new Int32Array(spans), matrices };
}

/** poly (c0 + c1 y), one degree higher. */
function timesLinear(poly: Float64Array, c0: number, c1: number): Float64Array {
  const out = new Float64Array(poly.length + 1);
  addLinearTimes(out, poly, c0, c1);
  return out;
}

/**
 * The B-spline basis of `count` = d + 1 planes and degree p on the clamped uniform knots of
 * basis.ts (clampedKnots), in piecewise power form.
 */
export function bsplineAxisPowerBasis(d: number, p: number): AxisPowerBasis {
  const count = d + 1;
  const spans = count - p;
  const knot = (i: number) => (i <= p ? 0 : i >= count ? 1 : (i - p) / spans);
  const size = p + 1;
  const matrices = new Float64Array(spans * size * size);
  const first = new Int32Array(spans);
  for (let sigma = 0; sigma < spans; sigma++) {
    const span = p + sigma; // knot index: knots[span] <= x < knots[span + 1]
    first[sigma] = sigma;
    // x = (σ + y) / K; polynomials in y of degree <= p, as coefficient arrays.
    // level[r] is N_(span − q + r, q), r = 0 .. q (the functions non-zero on this span).
    let level: Float64Array[] = [Float64Array.of(1)];
    for (let q = 1; q <= p; q++) {
      const next: Float64Array[] = [];
      for (let r = 0; r <= q; r++) {
        const i = span - q + r;
        const piece = new Float64Array(q + 1);
        // (x − t_i) / (t_(i+q) − t_i) N_(i, q−1): N_(i, q−1) is level[r − 1].
        const lower = level[r - 1];
        const a = knot(i + q) - knot(i);
        if (lower && a > 0) addLinearTimes(piece, lower, (sigma / spans - knot(i)) / a, 1 / (spans * a));
        // (t_(i+q+1) − x) / (t_(i+q+1) − t_(i+1)) N_(i+1, q−1): level[r].
        const upper = level[r];
        const b = knot(i + q + 1) - knot(i + 1);
        if (upper && b > 0)
          addLinearTimes(piece, upper, (knot(i + q + 1) - sigma / spans) / b, -1 / (spans * b));
        next.push(piece);
      }
      level = next;
    }
    for (let r = 0; r <= p; r++)
      for (let a = 0; a <= p; a++) matrices[(sigma * size + r) * size + a] = level[r]![a] ?? 0;
  }
  return { degree: p, spans, first, matrices };
}

/** piece += (c0 + c1 y) poly. */
function addLinearTimes(piece: Float64Array, poly: Float64Array, c0: number, c1: number): void {
  for (let a = 0; a < poly.length; a++) {
    piece[a] = piece[a]! + c0 * poly[a]!;
    piece[a + 1] = piece[a + 1]! + c1 * poly[a]!;
  }
}

/** The span σ of x in [0, 1] among K equal spans (x = 1 is in the last span); then y = K x − σ. */
export function spanOf(spans: number, x: number): number {
  const sigma = Math.floor(x * spans);
  return sigma >= spans ? spans - 1 : sigma;
}

/**
 * The displacement field of a lattice in piecewise power form: for every span triple
 * (σ, τ, υ), the coefficient vectors
 *   C_abc = sum_ijk Ms_σ[i][a] Mt_τ[j][b] Mu_υ[k][c] dP_(fs+i, ft+j, fu+k)
 * so that D(s, t, u) = sum_abc C_abc ys^a yt^b yu^c on that cell (a nested Horner evaluation
 * per vertex). Layout of `out`: block (σ Kt + τ) Ku + υ, each block (ps+1)(pt+1)(pu+1) xyz
 * triples in [a][b][c] order. `scratch` holds two blocks. Computed once per frame.
 */
export function piecewisePowerCoefficients(
  displacement: Float64Array,
  dims: readonly [number, number, number],
  bases: readonly [AxisPowerBasis, AxisPowerBasis, AxisPowerBasis],
  out: Float64Array,
  scratch: Float64Array,
): Float64Array {
  const [bs, bt, bu] = bases;
  const ms = dims[1] + 1;
  const ns = dims[2] + 1;
  const ps = bs.degree + 1;
  const pt = bt.degree + 1;
  const pu = bu.degree + 1;
  const block = ps * pt * pu * 3;
  const a = scratch.subarray(0, block);
  const b = scratch.subarray(block, 2 * block);
  let offset = 0;
  for (let sigma = 0; sigma < bs.spans; sigma++) {
    const fs = bs.first[sigma]!;
    const msMatrix = bs.matrices.subarray(sigma * ps * ps, (sigma + 1) * ps * ps);
    for (let tau = 0; tau < bt.spans; tau++) {
      const ft = bt.first[tau]!;
      const mtMatrix = bt.matrices.subarray(tau * pt * pt, (tau + 1) * pt * pt);
      for (let ups = 0; ups < bu.spans; ups++, offset += block) {
        const fu = bu.first[ups]!;
        const muMatrix = bu.matrices.subarray(ups * pu * pu, (ups + 1) * pu * pu);
        // Along u: a[i][j][c] = sum_k Mu[k][c] d[fs+i][ft+j][fu+k]
        a.fill(0);
        for (let i = 0; i < ps; i++)
          for (let j = 0; j < pt; j++)
            for (let k = 0; k < pu; k++) {
              const src = (((fs + i) * ms + ft + j) * ns + fu + k) * 3;
              const dx = displacement[src]!;
              const dy = displacement[src + 1]!;
              const dz = displacement[src + 2]!;
              if (dx === 0 && dy === 0 && dz === 0) continue;
              for (let c = 0; c < pu; c++) {
                const w = muMatrix[k * pu + c]!;
                const dst = ((i * pt + j) * pu + c) * 3;
                a[dst] = a[dst]! + w * dx;
                a[dst + 1] = a[dst + 1]! + w * dy;
                a[dst + 2] = a[dst + 2]! + w * dz;
              }
            }
        // Along t: b[i][bb][c] = sum_j Mt[j][bb] a[i][j][c]
        b.fill(0);
        for (let i = 0; i < ps; i++)
          for (let j = 0; j < pt; j++)
            for (let bb = 0; bb < pt; bb++) {
              const w = mtMatrix[j * pt + bb]!;
              if (w === 0) continue;
              const src = (i * pt + j) * pu * 3;
              const dst = (i * pt + bb) * pu * 3;
              for (let c = 0; c < 3 * pu; c++) b[dst + c] = b[dst + c]! + w * a[src + c]!;
            }
        // Along s: out[aa][bb][c] = sum_i Ms[i][aa] b[i][bb][c]
        const target = out.subarray(offset, offset + block);
        target.fill(0);
        const plane = pt * pu * 3;
        for (let i = 0; i < ps; i++)
          for (let aa = 0; aa < ps; aa++) {
            const w = msMatrix[i * ps + aa]!;
            if (w === 0) continue;
            for (let c = 0; c < plane; c++)
              target[aa * plane + c] = target[aa * plane + c]! + w * b[i * plane + c]!;
          }
      }
    }
  }
  return out;
}
