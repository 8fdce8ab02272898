import { type BasisKind, basisDerivatives } from "./basis.js";
import type { FfdBinding } from "./ffdBinding.js";
import type { Lattice, LocalFrame } from "./lattice.js";

/**
 * The Jacobian determinant det(dX'/dX) at every bound vertex: > 0 where the deformation keeps
 * orientation, <= 0 where the mesh folds over. dX'/dX = I + w D M with D = [sum b_s' dP,
 * sum b_t' dP, sum b_u' dP] (derivatives of the basis along each local axis) and M the inverse
 * of [S T U] (rows of the local frame). The outside weight is treated as constant.
 */
export function jacobianDeterminants(
  lattice: Lattice,
  basis: BasisKind,
  frame: LocalFrame,
  d: Float64Array,
  binding: FfdBinding,
  out: Float64Array,
): Float64Array {
  const { l, m, n } = lattice;
  const ds = new Float64Array(l + 1);
  const dt = new Float64Array(m + 1);
  const du = new Float64Array(n + 1);
  const rows = [frame.sRow, frame.tRow, frame.uRow];
  const dcol = new Float64Array(9);
  const jm = new Float64Array(9);
  for (let v = 0; v < binding.count; v++) {
    const w = binding.influence[v]!;
    const s = clamp01(binding.local[3 * v]!);
    const t = clamp01(binding.local[3 * v + 1]!);
    const u = clamp01(binding.local[3 * v + 2]!);
    basisDerivatives(basis, l, s, ds);
    basisDerivatives(basis, m, t, dt);
    basisDerivatives(basis, n, u, du);
    // D columns: derivative of the displacement along s, t, u (dcol[3 col + axis]).
    dcol.fill(0);
    let c = 0;
    for (let i = 0; i <= l; i++) {
      const bs = binding.weightsS[v * (l + 1) + i]!;
      for (let j = 0; j <= m; j++) {
        const bt = binding.weightsT[v * (m + 1) + j]!;
        for (let k = 0; k <= n; k++, c += 3) {
          const bu = binding.weightsU[v * (n + 1) + k]!;
          const ws = ds[i]! * bt * bu;
          const wt = bs * dt[j]! * bu;
          const wu = bs * bt * du[k]!;
          for (let a = 0; a < 3; a++) {
            dcol[a] = dcol[a]! + ws * d[c + a]!;
            dcol[3 + a] = dcol[3 + a]! + wt * d[c + a]!;
            dcol[6 + a] = dcol[6 + a]! + wu * d[c + a]!;
          }
        }
      }
    }
    // J = I + w sum_col dcol[col] (outer) rows[col]
    jm.fill(0);
    jm[0] = 1;
    jm[4] = 1;
    jm[8] = 1;
    for (let col = 0; col < 3; col++) {
      const row = rows[col]!;
      for (let a = 0; a < 3; a++)
        for (let b = 0; b < 3; b++) jm[a * 3 + b] = jm[a * 3 + b]! + w * dcol[3 * col + a]! * row[b]!;
    }
    out[v] =
      jm[0]! * (jm[4]! * jm[8]! - jm[5]! * jm[7]!) -
      jm[1]! * (jm[3]! * jm[8]! - jm[5]! * jm[6]!) +
      jm[2]! * (jm[3]! * jm[7]! - jm[4]! * jm[6]!);
  }
  return out;
}

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}
