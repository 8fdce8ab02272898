import { buildSceneMorph, Morph, type MorphMethodName, type MorphScene } from "@animlab/core";

/** The vertex paths of one method over one keyframe pair: per vertex, flat [x0, y0, x1, y1, …]. */
export interface VertexPaths {
  method: MorphMethodName;
  paths: Float64Array[];
}

/** The same scene morphed by another method (core's buildSceneMorph). */
export function morphWithMethod(scene: MorphScene, method: MorphMethodName): Morph {
  return buildSceneMorph({ ...scene, morph: { ...scene.morph, method } });
}

/** The keyframe pair (k, k + 1) whose interval holds `time` (clamped to the keyframe range). */
export function keyPairAt(morph: Morph, time: number): number {
  const { times } = morph;
  let k = 0;
  while (k + 2 < times.length && time >= times[k + 1]!) k++;
  return k;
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

/**
 * The vector method's chain of edges for a closed outline, run one edge further: the same
 * keyframes (after correspondence) as an open polyline with the first point repeated at the end,
 * so that core's vector morph chains the very same n edges (P0→P1, …, P(n−1)→P0, with the same
 * mean rotation) and returns the chain's end P_n as its last point. |P_n − P_0| is the closure
 * gap Morph.frameAt reports; the studio test checks that to 1e-9.
 */
export class VectorChain {
  private readonly open: Morph;

  constructor(
    private readonly vector: Morph,
    scene: MorphScene,
  ) {
    const { morph } = scene;
    this.open = new Morph(
      vector.keys.map((key, k) => {
        const points: number[][] = [];
        for (let i = 0; i < key.xy.length; i += 2) points.push([key.xy[i]!, key.xy[i + 1]!]);
        points.push([key.xy[0]!, key.xy[1]!]);
        return { time: vector.times[k]!, points };
      }),
      {
        closed: false,
        method: "vector",
        anchor: morph.anchor,
        flip: morph.turn === "flip",
        timing: morph.timing,
        correspondence: { mode: "index" },
      },
    );
  }

  /**
   * The in-between at `time` (P0 … P(n−1), as the vector method draws it), the chain's end P_n,
   * and the gap |P_n − P0|.
   */
  at(time: number): { points: Float64Array; start: [number, number]; end: [number, number]; gap: number } {
    const closed = this.vector.frameAt(time);
    const open = this.open.frameAt(time).points;
    const n = closed.points.length / 2;
    // The open chain is the closed one up to where its anchor puts it (the centroid anchor
    // averages n + 1 points instead of n): shift it onto the closed one.
    const dx = closed.points[0]! - open[0]!;
    const dy = closed.points[1]! - open[1]!;
    const start: [number, number] = [closed.points[0]!, closed.points[1]!];
    const end: [number, number] = [open[2 * n]! + dx, open[2 * n + 1]! + dy];
    return { points: closed.points, start, end, gap: closed.chainGap };
  }
}
