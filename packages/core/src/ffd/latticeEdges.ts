import { requireIntegerInRange } from "../errors.js";

/**
 * The edges of an FFD lattice with l, m, n divisions: every pair of neighbouring control points
 * along S (P_ijk–P_(i+1)jk), along T (P_ijk–P_i(j+1)k) and along U (P_ijk–P_ij(k+1)), as flat
 * pairs of control-point indices (index (i (m + 1) + j)(n + 1) + k, see controlIndex), in that
 * order: S edges first (i fastest within each line), then T, then U. There are
 *
 *   l (m + 1)(n + 1) + (l + 1) m (n + 1) + (l + 1)(m + 1) n
 *
 * edges, the lines a lattice is drawn with (render/ffdDrawing.ts draws the same lines as
 * polylines; @animlab/three's FfdLatticeHelper draws these pairs as THREE.LineSegments).
 */
export function latticeEdges(l: number, m: number, n: number): Uint32Array {
  requireIntegerInRange("l", l, 1, 64);
  requireIntegerInRange("m", m, 1, 64);
  requireIntegerInRange("n", n, 1, 64);
  const count = l * (m + 1) * (n + 1) + (l + 1) * m * (n + 1) + (l + 1) * (m + 1) * n;
  const out = new Uint32Array(2 * count);
  const index = (i: number, j: number, k: number) => (i * (m + 1) + j) * (n + 1) + k;
  let e = 0;
  for (let j = 0; j <= m; j++)
    for (let k = 0; k <= n; k++)
      for (let i = 0; i < l; i++) {
        out[e++] = index(i, j, k);
        out[e++] = index(i + 1, j, k);
      }
  for (let i = 0; i <= l; i++)
    for (let k = 0; k <= n; k++)
      for (let j = 0; j < m; j++) {
        out[e++] = index(i, j, k);
        out[e++] = index(i, j + 1, k);
      }
  for (let i = 0; i <= l; i++)
    for (let j = 0; j <= m; j++)
      for (let k = 0; k < n; k++) {
        out[e++] = index(i, j, k);
        out[e++] = index(i, j, k + 1);
      }
  return out;
}
