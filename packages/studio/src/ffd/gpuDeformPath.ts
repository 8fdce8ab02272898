import type { DeformStats } from "./ffdViewTypes.js";

/**
 * A mesh of at least this many vertices deforms on the GPU (@animlab/three's FfdGpuDeformer in
 * the mesh's vertex shader); a smaller one on the CPU (core's kernel, deformPipeline.ts).
 * Measured, not guessed: bench/ffd-gpu-studio.bench.mjs times a whole frame of the FFD lab (the
 * deformation step and the picture drawn to completion) on both paths for meshes of 10k to 1.6M
 * vertices; docs/performance.md ("FFD lab: CPU or GPU per mesh size") has the figures and why
 * the threshold is where it is.
 */
export const GPU_DEFORM_VERTICES = 100_000;

/**
 * The largest lattice the GPU path takes: Bernstein lattices of at most this many control
 * points (3 x 3 x 3 and smaller, the course's 2 x 3 x 4 among them). Measured in the same
 * benchmark: at 100k vertices a 3 x 3 x 3 lattice's frame is 0.80-0.85 (first picture) and
 * 0.43-0.61 (complete) of the CPU path's, a 5 x 5 x 5 lattice's 1.08-3.26 and 0.84-1.41 (the
 * shader reads every control point for every vertex: its first picture is never the sooner); B-spline lattices keep the looped shader, 50x core's time
 * in bench/ffd-gpu.bench.mjs. Larger lattices stay on the CPU whatever the mesh's size.
 */
export const GPU_MAX_LATTICE_POINTS = 27;

/** Which path deforms the shown mesh. */
export type DeformPath = "cpu" | "gpu";

/**
 * Why: the vertex count against the threshold, a lattice the shader is slower for, no WebGL2 context, the shader did not compile
 * or link, or a test forced the path (gpuTestHooks.ts).
 */
export type DeformPathReason =
  | "belowThreshold"
  | "aboveThreshold"
  | "latticeTooLarge"
  | "noWebgl2"
  | "shaderFailed"
  | "forcedCpu"
  | "forcedGpu";

/** A test's override of the choice: "auto" is the threshold's. */
export type DeformPathForce = "auto" | "cpu" | "gpu";

/** The path of the shown mesh, why, and the numbers the reason names. */
export interface DeformPathStatus {
  path: DeformPath;
  reason: DeformPathReason;
  vertices: number;
  threshold: number;
  /** The lattice's control points and basis, and the most the GPU path takes. */
  latticePoints: number;
  basis: "bernstein" | "bspline";
  maxLatticePoints: number;
}

/** What the choice depends on. */
export interface DeformPathInputs {
  vertices: number;
  /** The lattice's control points ((l + 1)(m + 1)(n + 1)) and basis. */
  latticePoints: number;
  basis: "bernstein" | "bspline";
  /** A WebGL2 context draws the view. */
  webgl2: boolean;
  /** The deforming shader failed to compile or link on this context (once failed, CPU for good). */
  shaderFailed: boolean;
  force: DeformPathForce;
  threshold?: number;
}

/**
 * The path for a mesh: the GPU needs WebGL2 and a shader that compiled (whatever a test
 * forces); then a forced path; else the CPU below `threshold` vertices (GPU_DEFORM_VERTICES)
 * and for a lattice the shader is slower for (GPU_MAX_LATTICE_POINTS), the GPU otherwise.
 */
export function chooseDeformPath(inputs: DeformPathInputs): DeformPathStatus {
  const threshold = inputs.threshold ?? GPU_DEFORM_VERTICES;
  const status = (path: DeformPath, reason: DeformPathReason): DeformPathStatus => ({
    path,
    reason,
    vertices: inputs.vertices,
    threshold,
    latticePoints: inputs.latticePoints,
    basis: inputs.basis,
    maxLatticePoints: GPU_MAX_LATTICE_POINTS,
  });
  if (!inputs.webgl2) return status("cpu", "noWebgl2");
  if (inputs.shaderFailed) return status("cpu", "shaderFailed");
  if (inputs.force === "cpu") return status("cpu", "forcedCpu");
  if (inputs.force === "gpu") return status("gpu", "forcedGpu");
  if (inputs.vertices < threshold) return status("cpu", "belowThreshold");
  if (inputs.basis !== "bernstein" || inputs.latticePoints > GPU_MAX_LATTICE_POINTS)
    return status("cpu", "latticeTooLarge");
  return status("gpu", "aboveThreshold");
}

/** The GPU path's own figures of the last step (null on the CPU path). */
export interface GpuStepFigures {
  /** Main thread: the lattice's displacements into the texture and the bounding sphere, ms. */
  upload: number;
  /**
   * The CPU's positions for what reads them (picking, the tooltip's vertex, exports), computed
   * once the picture has been still (gpuCatchUp): ms of the last such evaluation, or null while
   * they are not yet those of the shown step.
   */
  catchUp: number | null;
}

/** The view's step figures with the deformation path (DeformStats of ffdViewTypes.ts and this). */
export type DeformStatsWithPath = DeformStats & {
  deformPath: DeformPathStatus;
  gpu: GpuStepFigures | null;
};

/** The deformation path in a step's figures, if the step recorded one. */
export function deformPathOf(stats: DeformStats): DeformStatsWithPath | null {
  return "deformPath" in stats ? (stats as DeformStatsWithPath) : null;
}
