import type { FfdBinding } from "../ffdBinding.js";
import type { Lattice } from "../lattice.js";

/**
 * The direct evaluation X' = X + w sum_ijk b_i(s) b_j(t) b_k(u) dP_ijk from the bound weights and the displacements dP = P − P0 (`d`, flat xyz in control-point order)
 * (the reference the power forms are tested against): 7 flops per control point per vertex.
 */
export function deformDirectSum<T extends Float32Array | Float64Array>(
  lattice: Lattice,
  d: Float64Array,
  binding: FfdBinding,
  out: T,
  first: number,
  last: number,
): T {
  const { l, m, n } = lattice;
  const ls = l + 1;
  const ms = m + 1;
  const ns = n + 1;
  const { rest, weightsS, weightsT, weightsU, influence } = binding;
  for (let v = first; v < last; v++) {
    const w = influence[v]!;
    let x = 0;
    let y = 0;
    let z = 0;
    if (w !== 0) {
      let c = 0;
      for (let i = 0; i < ls; i++) {
        const bi = weightsS[v * ls + i]!;
        for (let j = 0; j < ms; j++) {
          const bij = bi * weightsT[v * ms + j]!;
          for (let k = 0; k < ns; k++, c += 3) {
            const b = bij * weightsU[v * ns + k]!;
            x += b * d[c]!;
            y += b * d[c + 1]!;
            z += b * d[c + 2]!;
          }
        }
      }
    }
    out[3 * v] = rest[3 * v]! + w * x;
    out[3 * v + 1] = rest[3 * v + 1]! + w * y;
    out[3 * v + 2] = rest[3 * v + 2]! + w * z;
  }
  return out;
}
