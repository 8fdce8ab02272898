import { buildSceneMorph, type Morph, type MorphMethodName, type MorphScene } from "@animlab/core";

/** The vertex paths of one method over one keyframe pair: per vertex, flat [x0, y0, x1, y1, …]. */
export interface VertexPaths {
  method: MorphMethodName;
  /** The vertex of each path (all of them unless a subset was asked for). */
  vertices: number[];
  paths: Float64Array[];
}

/** The same scene morphed by another method (core's buildSceneMorph). */
export function morphWithMethod(scene: MorphScene, method: MorphMethodName): Morph {
  return buildSceneMorph({ ...scene, morph: { ...scene.morph, method } });
}

/**
 * Where every vertex goes between keyframes `pair` and `pair + 1`: core's in-betweens
 * (Morph.frameAt) at `steps + 1` equally spaced times, vertex by vertex (or only the vertices
 * listed in `vertices`). For the linear method each path is the straight chord from the
 * vertex's start to its end; for the vector method it follows the turning edges (an arc for a
 * rotating shape).
 */
export function vertexPaths(
  morph: Morph,
  pair: number,
  steps: number,
  vertices: readonly number[] = Array.from({ length: morph.pointCount }, (_, i) => i),
): VertexPaths {
  const t0 = morph.times[pair]!;
  const t1 = morph.times[pair + 1]!;
  const paths = vertices.map(() => new Float64Array((steps + 1) * 2));
  for (let j = 0; j <= steps; j++) {
    const time = j === steps ? t1 : t0 + ((t1 - t0) * j) / steps;
    const { points } = morph.frameAt(time);
    vertices.forEach((v, k) => {
      paths[k]![2 * j] = points[2 * v]!;
      paths[k]![2 * j + 1] = points[2 * v + 1]!;
    });
  }
  return { method: morph.method, vertices: [...vertices], paths };
}

/**
 * At most `limit` vertices of `count`, evenly spread: every ⌈count / limit⌉-th from vertex 0
 * (all of them when count ≤ limit).
 */
export function spreadVertices(count: number, limit: number): number[] {
  const stride = Math.max(1, Math.ceil(count / limit));
  const out: number[] = [];
  for (let v = 0; v < count; v += stride) out.push(v);
  return out;
}
