import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  chooseDeformPath,
  type DeformPathForce,
  GPU_DEFORM_VERTICES,
  GPU_MAX_LATTICE_POINTS,
} from "../src/ffd/gpuDeformPath.js";

const base = {
  webgl2: true,
  shaderFailed: false,
  force: "auto" as DeformPathForce,
  latticePoints: 27,
  basis: "bernstein" as const,
};
const named = { latticePoints: 27, basis: "bernstein", maxLatticePoints: GPU_MAX_LATTICE_POINTS };

describe("the FFD lab's deformation path (gpuDeformPath.ts)", () => {
  it("deforms on the GPU from the threshold on, on the CPU below it, naming the numbers", () => {
    expect(chooseDeformPath({ ...base, vertices: GPU_DEFORM_VERTICES - 1 })).toEqual({
      path: "cpu",
      reason: "belowThreshold",
      vertices: GPU_DEFORM_VERTICES - 1,
      threshold: GPU_DEFORM_VERTICES,
      ...named,
    });
    expect(chooseDeformPath({ ...base, vertices: GPU_DEFORM_VERTICES })).toEqual({
      path: "gpu",
      reason: "aboveThreshold",
      vertices: GPU_DEFORM_VERTICES,
      threshold: GPU_DEFORM_VERTICES,
      ...named,
    });
    expect(chooseDeformPath({ ...base, vertices: 10, threshold: 10 }).path).toBe("gpu");
  });

  it("keeps a lattice the shader is slower for on the CPU (more than 27 Bernstein points, or B-splines), unless a test forces the GPU", () => {
    const big = { ...base, vertices: 5_000_000 };
    expect(chooseDeformPath({ ...big, latticePoints: GPU_MAX_LATTICE_POINTS }).path).toBe("gpu");
    expect(chooseDeformPath({ ...big, latticePoints: 24 }).path).toBe("gpu");
    expect(chooseDeformPath({ ...big, latticePoints: 125 })).toMatchObject({
      path: "cpu",
      reason: "latticeTooLarge",
      latticePoints: 125,
      maxLatticePoints: GPU_MAX_LATTICE_POINTS,
    });
    expect(chooseDeformPath({ ...big, basis: "bspline" })).toMatchObject({
      path: "cpu",
      reason: "latticeTooLarge",
    });
    expect(chooseDeformPath({ ...big, latticePoints: 125, force: "gpu" })).toMatchObject({
      path: "gpu",
      reason: "forcedGpu",
    });
  });

  it("falls back to the CPU without WebGL2 or after a failed shader, whatever is forced", () => {
    fc.assert(
      fc.property(
        fc.nat({ max: 5_000_000 }),
        fc.constantFrom<DeformPathForce>("auto", "cpu", "gpu"),
        fc.boolean(),
        (vertices, force, webgl2) => {
          const status = chooseDeformPath({ ...base, vertices, force, webgl2, shaderFailed: webgl2 });
          expect(status.path).toBe("cpu");
          expect(status.reason).toBe(webgl2 ? "shaderFailed" : "noWebgl2");
        },
      ),
    );
  });

  it("follows a test's force when the GPU can run, and the threshold otherwise", () => {
    fc.assert(
      fc.property(
        fc.nat({ max: 5_000_000 }),
        fc.constantFrom<DeformPathForce>("auto", "cpu", "gpu"),
        (vertices, force) => {
          const status = chooseDeformPath({ ...base, vertices, force });
          const expected = force === "auto" ? (vertices >= GPU_DEFORM_VERTICES ? "gpu" : "cpu") : force;
          expect(status.path).toBe(expected);
          expect(status.reason).toBe(
            force === "cpu"
              ? "forcedCpu"
              : force === "gpu"
                ? "forcedGpu"
                : expected === "gpu"
                  ? "aboveThreshold"
                  : "belowThreshold",
          );
        },
      ),
    );
  });
});
