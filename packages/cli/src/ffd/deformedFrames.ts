import { type FfdScene, LatticeAnimation, type TriangleMesh, vertexNormals } from "@animlab/core";
import { type FrameTiming, frameTiming } from "@animlab/core/animation";

/** One deformed state of an FFD scene's mesh. */
export interface DeformedFrame {
  time: number;
  /** Deformed vertices, flat xyz, as core computes them (float64). */
  positions: Float64Array;
  /** Area-weighted vertex normals of the deformed mesh (core's vertexNormals). */
  normals: Float32Array;
  /** The lattice's control points at this time, flat xyz. */
  controlPoints: Float64Array;
  /** Vertices where the Jacobian determinant is <= 0 (the mesh folds over), when asked for. */
  folded: Uint32Array;
}

/**
 * The mesh of an FFD scene deformed by its animated lattice, evaluated by core: the binding
 * (local coordinates and basis weights) is computed once, each time sets the lattice state
 * (LatticeAnimation: keyframes and procedural deformers) and deforms the bound vertices — the
 * same computation as `animlab sample` (sampleFfdScene). Returned arrays are new per call.
 */
export class DeformedMesh {
  readonly mesh: TriangleMesh;
  readonly animation: LatticeAnimation;
  private readonly binding;

  constructor(scene: FfdScene, mesh: TriangleMesh) {
    this.mesh = mesh;
    this.animation = new LatticeAnimation(scene, mesh.positions);
    this.binding = this.animation.ffd.bind(mesh.positions);
  }

  get vertexCount(): number {
    return this.binding.count;
  }

  /** The mesh at `time`; with `foldOver`, also the folded vertices (core's jacobianDeterminants). */
  at(time: number, foldOver = false): DeformedFrame {
    const { ffd } = this.animation;
    const controlPoints = Float64Array.from(this.animation.setTime(time));
    const positions = ffd.deform(this.binding, new Float64Array(this.mesh.positions.length));
    const folded: number[] = [];
    if (foldOver) {
      const determinants = ffd.jacobianDeterminants(this.binding);
      for (let v = 0; v < determinants.length; v++) if (determinants[v]! <= 0) folded.push(v);
    }
    return {
      time,
      positions,
      normals: vertexNormals(positions, this.mesh.indices),
      controlPoints,
      folded: Uint32Array.from(folded),
    };
  }
}

/** The timing of an FFD scene's animation at its own fps and duration unless overridden. */
export function ffdTiming(
  scene: FfdScene,
  options: { fps?: number; duration?: number; loop?: boolean; firstFrame?: number; lastFrame?: number } = {},
): FrameTiming {
  return frameTiming({
    fps: options.fps ?? scene.animation.fps,
    duration: options.duration ?? scene.animation.duration,
    loop: options.loop ?? false,
    ...(options.firstFrame !== undefined ? { firstFrame: options.firstFrame } : {}),
    ...(options.lastFrame !== undefined ? { lastFrame: options.lastFrame } : {}),
  });
}
