import { AnimlabInputError } from "../errors.js";
import { vertexWeights } from "./controlPointMove.js";
import type { FfdBinding } from "./ffdBinding.js";
import { controlPointCount, type Lattice } from "./lattice.js";

/**
 * Direct manipulation (Hsu, Hughes, Kaufman, "Direct manipulation of free-form deformations",
 * SIGGRAPH 1992): move vertices `vertices` by `deltas` (flat xyz, one per vertex) by the
 * smallest change of the control points, dP = B+ dX with B the (vertices x control points)
 * matrix of weights and B+ = B^T (B B^T)^-1 its pseudo-inverse (rows independent). Returns the
 * change (flat xyz per control point); FreeFormDeformation.directManipulation applies it.
 */
export function leastControlPointChange(
  lattice: Lattice,
  binding: FfdBinding,
  vertices: readonly number[],
  deltas: ArrayLike<number>,
): Float64Array {
  const k = vertices.length;
  if (k === 0 || deltas.length !== 3 * k)
    throw new AnimlabInputError("deltas", deltas, `${3 * k} numbers (x, y, z per dragged vertex)`);
  const c = controlPointCount(lattice);
  const rows = vertices.map((v, r) => {
    if (!Number.isInteger(v) || v < 0 || v >= binding.count)
      throw new AnimlabInputError(`vertices[${r}]`, v, `a vertex index in [0, ${binding.count - 1}]`);
    return vertexWeights(lattice, binding, v, new Float64Array(c));
  });
  // G = B B^T (k x k), solved for each axis: G y = dX, then dP = B^T y.
  const g = new Float64Array(k * k);
  for (let a = 0; a < k; a++)
    for (let b = 0; b < k; b++) {
      let sum = 0;
      for (let p = 0; p < c; p++) sum += rows[a]![p]! * rows[b]![p]!;
      g[a * k + b] = sum;
    }
  const change = new Float64Array(3 * c);
  for (let axis = 0; axis < 3; axis++) {
    const rhs = Float64Array.from({ length: k }, (_, r) => deltas[3 * r + axis]!);
    const y = solveSymmetric(g, rhs, k);
    for (let p = 0; p < c; p++) {
      let sum = 0;
      for (let r = 0; r < k; r++) sum += rows[r]![p]! * y[r]!;
      change[3 * p + axis] = sum;
    }
  }
  return change;
}

/** Solves G y = r for a small symmetric positive semi-definite G by Gaussian elimination with partial pivoting; singular directions get 0. */
function solveSymmetric(g: Float64Array, r: Float64Array, k: number): Float64Array {
  const a = Float64Array.from(g);
  const b = Float64Array.from(r);
  const scale = Math.max(1e-300, ...Array.from(g, Math.abs));
  for (let col = 0; col < k; col++) {
    let pivot = col;
    for (let row = col + 1; row < k; row++)
      if (Math.abs(a[row * k + col]!) > Math.abs(a[pivot * k + col]!)) pivot = row;
    if (pivot !== col) {
      for (let x = 0; x < k; x++) [a[col * k + x], a[pivot * k + x]] = [a[pivot * k + x]!, a[col * k + x]!];
      [b[col], b[pivot]] = [b[pivot]!, b[col]!];
    }
    const p = a[col * k + col]!;
    if (Math.abs(p) <= 1e-14 * scale) continue;
    for (let row = col + 1; row < k; row++) {
      const f = a[row * k + col]! / p;
      for (let x = col; x < k; x++) a[row * k + x] = a[row * k + x]! - f * a[col * k + x]!;
      b[row] = b[row]! - f * b[col]!;
    }
  }
  const y = new Float64Array(k);
  for (let row = k - 1; row >= 0; row--) {
    const p = a[row * k + row]!;
    if (Math.abs(p) <= 1e-14 * scale) continue;
    let sum = b[row]!;
    for (let x = row + 1; x < k; x++) sum -= a[row * k + x]! * y[x]!;
    y[row] = sum / p;
  }
  return y;
}
