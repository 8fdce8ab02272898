import { buildSceneMorph, type Morph, type MorphMethodName, type MorphScene } from "@animlab/core";

/** The vertex paths of one method over one keyframe pair: per vertex, flat [x0, y0, x1, y1, …]. */
export interface VertexPaths {
  method: MorphMethodName;
  paths: Float64Array[];
}

/** The same scene morphed by another method (core's buildSceneMorph). */
export function morphWithMethod(scene: MorphScene, method: MorphMethodName): Morph {
  return buildSceneMorph({ ...scene, morph: { ...scene.morph, method } });
}

/**
 * Where every vertex goes between keyframes `pair` and `pair + 1`: core's in-betweens
 * (Morph.frameAt) at `steps + 1` equally spaced times, vertex by vertex. For the linear method
 * each path is the straight chord from the vertex's start to its end; for the vector method it
 * follows the turning edges (an arc for a rotating shape).
 */
export function vertexPaths(morph: Morph, pair: number, steps: number): VertexPaths {
  const t0 = morph.times[pair]!;
  const t1 = morph.times[pair + 1]!;
  const n = morph.pointCount;
  const paths = Array.from({ length: n }, () => new Float64Array((steps + 1) * 2));
  for (let j = 0; j <= steps; j++) {
    const time = j === steps ? t1 : t0 + ((t1 - t0) * j) / steps;
    const { points } = morph.frameAt(time);
    for (let i = 0; i < n; i++) {
      paths[i]![2 * j] = points[2 * i]!;
      paths[i]![2 * j + 1] = points[2 * i + 1]!;
    }
  }
  return { method: morph.method, paths };
}
