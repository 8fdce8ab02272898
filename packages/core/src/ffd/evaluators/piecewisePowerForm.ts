import type { FfdBinding } from "../ffdBinding.js";
import type { AxisPowerBasis } from "../powerBasis.js";

/**
 * Any lattice in piecewise power form (piecewisePowerCoefficients, once per displacement):
 * per vertex the span of each local coordinate, y = K x − σ, and the nested Horner evaluation
 *   D = sum_a ys^a (sum_b yt^b (sum_c yu^c C_abc))
 * of the span cell's (ps+1)(pt+1)(pu+1) coefficient vectors: 6 flops per coefficient and no
 * per-vertex weights read. Equal to the direct sum up to rounding (tested to 1e-12).
 */
export function deformPiecewisePowerForm<T extends Float32Array | Float64Array>(
  bases: readonly [AxisPowerBasis, AxisPowerBasis, AxisPowerBasis],
  c: Float64Array,
  binding: FfdBinding,
  out: T,
  first: number,
  last: number,
): T {
  const [bs, bt, bu] = bases;
  const ks = bs.spans;
  const kt = bt.spans;
  const ku = bu.spans;
  const ps = bs.degree;
  const pt = bt.degree;
  const pu = bu.degree;
  const rowU = 3 * (pu + 1);
  const rowT = rowU * (pt + 1);
  const block = rowT * (ps + 1);
  const { rest, local, influence } = binding;
  for (let v = first; v < last; v++) {
    const o = 3 * v;
    const w = influence[v]!;
    if (w === 0) {
      out[o] = rest[o]!;
      out[o + 1] = rest[o + 1]!;
      out[o + 2] = rest[o + 2]!;
      continue;
    }
    const s = local[o]! * ks;
    const t = local[o + 1]! * kt;
    const u = local[o + 2]! * ku;
    // Span and local coordinate per axis, the coordinate clamped to the lattice.
    const sigma = s <= 0 ? 0 : s >= ks ? ks - 1 : Math.floor(s);
    const tau = t <= 0 ? 0 : t >= kt ? kt - 1 : Math.floor(t);
    const ups = u <= 0 ? 0 : u >= ku ? ku - 1 : Math.floor(u);
    const ys = s <= 0 ? 0 : s >= ks ? 1 : s - sigma;
    const yt = t <= 0 ? 0 : t >= kt ? 1 : t - tau;
    const yu = u <= 0 ? 0 : u >= ku ? 1 : u - ups;
    const base = ((sigma * kt + tau) * ku + ups) * block;
    const u2 = yu * yu;
    const u3 = u2 * yu;
    const u4 = u2 * u2;
    let x = 0;
    let y = 0;
    let z = 0;
    for (let a = ps, pa = base + ps * rowT; a >= 0; a--, pa -= rowT) {
      let xa = 0;
      let ya = 0;
      let za = 0;
      for (let b = pt, p = pa + pt * rowU; b >= 0; b--, p -= rowU) {
        // sum_c yu^c C_abc: written out for degrees up to 4 along u (the common ones: cubic
        // B-splines, Bernstein up to 5 planes; 2-3 times faster in V8 than a loop), Horner beyond.
        let xb: number;
        let yb: number;
        let zb: number;
        switch (pu) {
          case 1:
            xb = c[p]! + yu * c[p + 3]!;
            yb = c[p + 1]! + yu * c[p + 4]!;
            zb = c[p + 2]! + yu * c[p + 5]!;
            break;
          case 2:
            xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]!;
            yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]!;
            zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]!;
            break;
          case 3:
            xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]! + u3 * c[p + 9]!;
            yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]! + u3 * c[p + 10]!;
            zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]! + u3 * c[p + 11]!;
            break;
          case 4:
            xb = c[p]! + yu * c[p + 3]! + u2 * c[p + 6]! + u3 * c[p + 9]! + u4 * c[p + 12]!;
            yb = c[p + 1]! + yu * c[p + 4]! + u2 * c[p + 7]! + u3 * c[p + 10]! + u4 * c[p + 13]!;
            zb = c[p + 2]! + yu * c[p + 5]! + u2 * c[p + 8]! + u3 * c[p + 11]! + u4 * c[p + 14]!;
            break;
          default: {
            let q = p + 3 * pu;
            xb = c[q]!;
            yb = c[q + 1]!;
            zb = c[q + 2]!;
            for (let k = pu - 1; k >= 0; k--) {
              q -= 3;
              xb = xb * yu + c[q]!;
              yb = yb * yu + c[q + 1]!;
              zb = zb * yu + c[q + 2]!;
            }
          }
        }
        xa = xa * yt + xb;
        ya = ya * yt + yb;
        za = za * yt + zb;
      }
      x = x * ys + xa;
      y = y * ys + ya;
      z = z * ys + za;
    }
    out[o] = rest[o]! + w * x;
    out[o + 1] = rest[o + 1]! + w * y;
    out[o + 2] = rest[o + 2]! + w * z;
  }
  return out;
}
