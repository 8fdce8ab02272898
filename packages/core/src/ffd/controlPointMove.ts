import type { FfdBinding } from "./ffdBinding.js";
import type { Lattice } from "./lattice.js";

/**
 * After moving control point P_ijk by delta, updates deformed positions in place:
 * X += w b_i(s) b_j(t) b_k(u) delta — exactly the change of the full evaluation, at 4 products
 * and 3 additions per vertex. (FreeFormDeformation.applyControlPointMove; the move itself is its moveControlPoint.) `bounds`, if
 * given ([x0, y0, z0, x1, y1, z1], positionBounds.ts), is grown by the updated positions in
 * the same pass.
 */
export function applyControlPointMove(
  lattice: Lattice,
  binding: FfdBinding,
  index: number,
  dx: number,
  dy: number,
  dz: number,
  positions: Float32Array | Float64Array,
  bounds?: Float64Array,
): void {
  const { l, m, n } = lattice;
  const ls = l + 1;
  const ms = m + 1;
  const ns = n + 1;
  const k = index % ns;
  const j = Math.floor(index / ns) % ms;
  const i = Math.floor(index / (ns * ms));
  const { weightsS, weightsT, weightsU, influence } = binding;
  // The bounds of the stored (for a Float32Array: rounded) values, grown in the same pass.
  let x0 = bounds ? bounds[0]! : 0;
  let y0 = bounds ? bounds[1]! : 0;
  let z0 = bounds ? bounds[2]! : 0;
  let x1 = bounds ? bounds[3]! : 0;
  let y1 = bounds ? bounds[4]! : 0;
  let z1 = bounds ? bounds[5]! : 0;
  for (let v = 0; v < binding.count; v++) {
    const b = influence[v]! * weightsS[v * ls + i]! * weightsT[v * ms + j]! * weightsU[v * ns + k]!;
    positions[3 * v] = positions[3 * v]! + b * dx;
    positions[3 * v + 1] = positions[3 * v + 1]! + b * dy;
    positions[3 * v + 2] = positions[3 * v + 2]! + b * dz;
    const x = positions[3 * v]!;
    const y = positions[3 * v + 1]!;
    const z = positions[3 * v + 2]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  if (bounds) {
    bounds[0] = x0;
    bounds[1] = y0;
    bounds[2] = z0;
    bounds[3] = x1;
    bounds[4] = y1;
    bounds[5] = z1;
  }
}

/** The weight of every control point for vertex v (w b_i b_j b_k), flat, in control-point order. */
export function vertexWeights(
  lattice: Lattice,
  binding: FfdBinding,
  v: number,
  out: Float64Array,
): Float64Array {
  const { l, m, n } = lattice;
  let c = 0;
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        out[c++] =
          binding.influence[v]! *
          binding.weightsS[v * (l + 1) + i]! *
          binding.weightsT[v * (m + 1) + j]! *
          binding.weightsU[v * (n + 1) + k]!;
      }
    }
  }
  return out;
}
