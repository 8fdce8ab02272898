import type { DeformPathForce, DeformPathStatus } from "./gpuDeformPath.js";

/** A fault a test can make the GPU path meet (the real fallback code then runs). */
export type GpuFault = "none" | "noWebgl2" | "shaderError";

/**
 * What tests and the benchmark reach on `window.animlabFfdGpu` (the FFD lab's GPU deformation
 * path; the view's own hooks are on its canvas, ffdTestHooks.ts):
 * - `force("cpu" | "gpu" | "auto")`: the path whatever the threshold says (the shown frame is
 *   deformed again on the chosen path and drawn);
 * - `fault("noWebgl2" | "shaderError" | "none")`: as if the context were not WebGL2, or the
 *   deforming shader did not compile (a `#error` is put into it, so three.js's compile really
 *   fails and the view's check of the program finds it);
 * - `status()`: the shown mesh's path and why; `frames`: how many pictures were drawn with the
 *   GPU deforming and with the CPU's positions.
 */
export interface GpuTestHooks {
  force(mode: DeformPathForce): void;
  fault(fault: GpuFault): void;
  status(): DeformPathStatus | null;
  readonly frames: { gpu: number; cpu: number };
}

/** One FFD view's side of the hooks (the view registers while it lives). */
export interface GpuHookTarget {
  /** The force or fault changed: choose the path again and redraw. */
  reconsider(): void;
  status(): DeformPathStatus | null;
}

const settings: { force: DeformPathForce; fault: GpuFault } = { force: "auto", fault: "none" };
const targets = new Set<GpuHookTarget>();
const frames = { gpu: 0, cpu: 0 };

/** The path a test forces ("auto" unless one did). */
export function forcedDeformPath(): DeformPathForce {
  return settings.force;
}

/** The fault a test simulates ("none" unless one did). */
export function simulatedGpuFault(): GpuFault {
  return settings.fault;
}

/** Counts a picture drawn on `path` (for tests that wait for the next picture). */
export function countGpuFrame(path: "gpu" | "cpu"): void {
  frames[path]++;
}

/** Registers a view's target and (once) the window's hooks; returns the unregistering call. */
export function registerGpuHooks(target: GpuHookTarget): () => void {
  targets.add(target);
  if (typeof window !== "undefined" && !("animlabFfdGpu" in window)) {
    const hooks: GpuTestHooks = {
      force(mode) {
        settings.force = mode;
        for (const t of targets) t.reconsider();
      },
      fault(fault) {
        settings.fault = fault;
        for (const t of targets) t.reconsider();
      },
      status() {
        // The newest view first (an older one left on a lab switch answers null).
        for (const t of [...targets].reverse()) {
          const status = t.status();
          if (status) return status;
        }
        return null;
      },
      frames,
    };
    Object.defineProperty(window, "animlabFfdGpu", { value: hooks });
  }
  return () => targets.delete(target);
}
