import type { LatticeAnimation } from "@animlab/core";
import type { Built } from "./ffdViewState.js";
import type { VertexInfo } from "./ffdViewTypes.js";

/**
 * The Explain panel's numbers for `vertex`: its shown position X′, its lattice coordinates
 * (s, t, u) from core's binding, and the non-zero weights of the control points (core's
 * vertexWeights), largest first, with their sum. Null for a vertex the mesh does not have.
 * X′ is read from the CPU's positions: with the GPU path on (gpuDeformPath.ts) they are core's
 * deform of the last still frame (gpuCatchUp.ts), not read back from the GPU; (s, t, u) and the
 * weights come from the binding and do not depend on the path.
 */
export function vertexInfo(built: Built | null, positions: Float32Array, vertex: number): VertexInfo | null {
  if (!built || vertex >= built.binding.count) return null;
  const { ffd } = built.animation;
  const raw = ffd.vertexWeights(built.binding, vertex);
  const { l, m, n } = built.animation.lattice;
  const weights: VertexInfo["weights"] = [];
  let weightSum = 0;
  for (let i = 0; i <= l; i++)
    for (let j = 0; j <= m; j++)
      for (let k = 0; k <= n; k++) {
        const weight = raw[ffd.index(i, j, k)]!;
        weightSum += weight;
        if (weight > 0) weights.push({ point: [i, j, k], weight });
      }
  weights.sort((a, b) => b.weight - a.weight);
  const p = positions;
  const local = built.binding.local;
  return {
    vertex,
    position: [p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!],
    local: [local[3 * vertex]!, local[3 * vertex + 1]!, local[3 * vertex + 2]!],
    weights,
    weightSum,
  };
}

/** [i, j, k] of a flat control-point index: index = (i (m + 1) + j) (n + 1) + k. */
export function latticePointIndex(
  lattice: LatticeAnimation["lattice"],
  index: number,
): [number, number, number] {
  const { m, n } = lattice;
  return [Math.floor(index / ((n + 1) * (m + 1))), Math.floor(index / (n + 1)) % (m + 1), index % (n + 1)];
}
