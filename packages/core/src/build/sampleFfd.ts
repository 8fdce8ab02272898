import { LatticeAnimation } from "../ffd/latticeAnimation.js";
import type { FfdScene } from "../scene/schema.js";
import { frameTimes, frameTiming } from "../timing/frameTiming.js";

/** One frame of sampleFfdScene: the lattice's control points and the deformed mesh at that time. */
export interface FfdSampleFrame {
  /** Time of the frame in seconds. */
  time: number;
  /**
   * The animated control points, flat xyz in the lattice's index order (FreeFormDeformation.index).
   */
  controlPoints: number[];
  /** Deformed vertices (flat xyz), or omitted in a summary. */
  positions?: number[];
  /** Bounding box of the deformed mesh, min and max. */
  bounds: [number[], number[]];
  /** Vertices where the Jacobian determinant is <= 0 (fold-over). */
  foldedVertices: number;
}

/**
 * What `animlab sample` reports for an FFD scene (sampleFfdScene): the mesh and lattice, the first
 * vertices' local coordinates, and every frame.
 */
export interface FfdSampleResult {
  kind: "ffd";
  title: string;
  vertexCount: number;
  triangleCount: number;
  lattice: {
    origin: readonly number[];
    s: readonly number[];
    t: readonly number[];
    u: readonly number[];
    l: number;
    m: number;
    n: number;
  };
  /** Local coordinates (s, t, u) of the first vertices (a table for the lab report). */
  localCoordinates: number[][];
  frames: FfdSampleFrame[];
}

/**
 * Every frame of an FFD scene on the given mesh or point set: the lattice state and the
 * deformed vertices in double precision (or, with `summary`, only their bounds and fold-over
 * count), for `animlab sample`. `mesh`: vertices (flat xyz, any precision: a Float64Array keeps
 * a point list's or an OBJ file's doubles) and, for a mesh, its triangles; a point set has none.
 */
export function sampleFfdScene(
  scene: FfdScene,
  mesh: { readonly positions: ArrayLike<number>; readonly indices?: ArrayLike<number> },
  options: { summary?: boolean; localCoordinateRows?: number } = {},
): FfdSampleResult {
  const animation = new LatticeAnimation(scene, mesh.positions);
  const { ffd, lattice } = animation;
  const binding = ffd.bind(mesh.positions);
  const timing = frameTiming({ duration: scene.animation.duration, fps: scene.animation.fps });
  const out = new Float64Array(mesh.positions.length);
  const frames = Array.from(frameTimes(timing), (time) => {
    animation.setTime(time);
    ffd.deform(binding, out);
    const lo = [Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY];
    const hi = [Number.NEGATIVE_INFINITY, Number.NEGATIVE_INFINITY, Number.NEGATIVE_INFINITY];
    for (let i = 0; i < out.length; i++) {
      const a = i % 3;
      if (out[i]! < lo[a]!) lo[a] = out[i]!;
      if (out[i]! > hi[a]!) hi[a] = out[i]!;
    }
    const folded = Array.from(ffd.jacobianDeterminants(binding)).filter((d) => d <= 0).length;
    return {
      time,
      controlPoints: Array.from(ffd.controlPoints),
      ...(options.summary ? {} : { positions: Array.from(out) }),
      bounds: [lo, hi] as [number[], number[]],
      foldedVertices: folded,
    };
  });
  const rows = Math.min(options.localCoordinateRows ?? 8, binding.count);
  return {
    kind: "ffd",
    title: scene.title,
    vertexCount: binding.count,
    triangleCount: (mesh.indices?.length ?? 0) / 3,
    lattice: {
      origin: lattice.origin,
      s: lattice.s,
      t: lattice.t,
      u: lattice.u,
      l: lattice.l,
      m: lattice.m,
      n: lattice.n,
    },
    localCoordinates: Array.from({ length: rows }, (_, v) =>
      Array.from(binding.local.subarray(3 * v, 3 * v + 3)),
    ),
    frames,
  };
}
