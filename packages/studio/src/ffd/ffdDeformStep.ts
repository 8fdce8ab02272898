import {
  emptyBounds,
  type FfdBinding,
  type FfdScene,
  type FreeFormDeformation,
  growBounds,
} from "@animlab/core";
import { DeformPipeline, type SplitStep } from "./deformPipeline.js";
import type { FoldOver } from "./ffdFoldOver.js";
import type { FfdSceneGraph } from "./ffdSceneGraph.js";
import type { Built, FfdViewState } from "./ffdViewState.js";
import { GpuCatchUp } from "./gpuCatchUp.js";
import {
  chooseDeformPath,
  type DeformPathStatus,
  type DeformStatsWithPath,
  type GpuStepFigures,
} from "./gpuDeformPath.js";
import { GpuMeshPicture } from "./gpuMeshPicture.js";
import { forcedDeformPath, registerGpuHooks, simulatedGpuFault } from "./gpuTestHooks.js";
import { NormalsPipeline } from "./normalsPipeline.js";

/** What the step asks of the view when it changed the picture by itself (a worker's reply, a deferred test). */
export interface StepHost {
  /** The view's numbers changed: the lab redraws its panels. */
  redrawn(): void;
  requestRender(): void;
}

/**
 * The FFD view's deformation step: core's evaluation of every vertex (split with a worker for a
 * large mesh: deformPipeline.ts), then the normals (in a worker for a large mesh:
 * normalsPipeline.ts), the fold-over test and colours (ffdFoldOver.ts), the bounds and the GPU
 * upload, each timed for the step's figures (DeformStats). Tests and tools read
 * data-deform-pending and data-normals-pending on the canvas.
 *
 * A mesh of GPU_DEFORM_VERTICES vertices or more (gpuDeformPath.ts) is deformed on the GPU
 * instead: the step uploads the lattice's displacements and the vertex shader deforms the mesh
 * (gpuMeshPicture.ts); the CPU's positions, which picking, the hover tooltip's vertex, the
 * Explain panel, fold-over colours, normals for export and the exports read, are core's deform
 * computed once the picture has been still for a moment (gpuCatchUp.ts), and at once before a
 * drag or an export reads them (settle). Drags and exported frames draw the CPU's positions
 * (the exact ones); data-deform-path on the canvas says which path drew the last step.
 */
export class DeformStep {
  /** The deformed mesh's normals: in the step for a small mesh, in a worker for a large one. */
  readonly normals = new NormalsPipeline(() => {
    this.graph.geometry.getAttribute("normal").needsUpdate = true;
    const { stats } = this.state;
    if (stats) this.state.stats = { ...stats, step: { ...stats.step, normalsWorker: this.normals.workerMs } };
    this.host.redrawn();
    this.host.requestRender();
  });
  /** A large mesh's full evaluation, split between the main thread and a worker. */
  private readonly split = new DeformPipeline(
    (step) => this.onSplitLanded(step),
    () => this.settle(true),
  );
  private readonly box = new Float64Array(6);
  /** The mesh drawn by the GPU's vertex shader while the GPU path is on. */
  private readonly gpu: GpuMeshPicture;
  /** The CPU's positions once the GPU-drawn picture is still (and on demand). */
  private readonly catchUp = new GpuCatchUp(() => this.catchUpNow());
  /** The shown mesh's path and why (null before a mesh). */
  private path: DeformPathStatus | null = null;
  private gpuFigures: GpuStepFigures | null = null;

  constructor(
    private readonly state: FfdViewState,
    private readonly graph: FfdSceneGraph,
    private readonly foldOver: FoldOver,
    private readonly canvas: HTMLCanvasElement,
    private readonly host: StepHost,
  ) {
    this.gpu = new GpuMeshPicture(graph, () => this.gpuFailed());
    // A view no longer on the page (the lab was left) answers no test.
    registerGpuHooks({
      reconsider: () => {
        if (canvas.isConnected) this.reconsider();
      },
      status: () => (canvas.isConnected ? this.path : null),
    });
  }

  /**
   * True while a split step is out (its positions land a moment later), or while the GPU drew
   * a step whose CPU positions are not computed yet.
   */
  get busy(): boolean {
    return this.split.busy || this.catchUp.pending;
  }

  /** A new mesh (after graph.setMesh): its triangles for the normals, its fold-over flags. */
  setMesh(built: Built): void {
    this.foldOver.reset(built.mesh.positions.length / 3);
    this.normals.setMesh(built.mesh.indices, this.graph.normals);
    this.catchUp.cancel();
    this.gpu.hide();
    this.gpu.setMesh(built.mesh.positions, built.mesh.indices);
  }

  /** A new binding (mesh or lattice changed): the split's worker binds its range anew. */
  setBinding(built: Built): void {
    this.split.setBinding(built.animation.ffd, built.binding, built.mesh.positions, this.graph.positions);
    this.gpu.setBinding();
  }

  /**
   * The path for the built mesh now: WebGL2 (the canvas's context; or a test's simulated
   * fault), the shader not failed, a test's force, the lattice, the vertex count against the
   * threshold.
   */
  private choosePath(built: Built): DeformPathStatus {
    const webgl2 = simulatedGpuFault() !== "noWebgl2" && this.canvas.getContext("webgl2") !== null;
    const { ffd } = built.animation;
    this.path = chooseDeformPath({
      vertices: built.binding.count,
      latticePoints: ffd.controlPointCount,
      basis: ffd.basis,
      webgl2,
      shaderFailed: this.gpu.failed,
      force: forcedDeformPath(),
    });
    this.canvas.dataset.deformPath = this.path.path;
    this.canvas.dataset.deformPathReason = this.path.reason;
    return this.path;
  }

  /** A test forced a path or a fault: the shown frame again, on the path chosen now. */
  private reconsider(): void {
    const { built, shownScene, dragging } = this.state;
    if (!built || !shownScene || dragging) return;
    if (simulatedGpuFault() !== "shaderError") this.gpu.failed = false;
    this.deformAll(shownScene, this.state.shownTime);
    this.host.redrawn();
    this.host.requestRender();
  }

  /** The deforming shader did not compile or link: the CPU path from now on, the frame again. */
  private gpuFailed(): void {
    this.gpu.hide();
    this.reconsider();
  }

  /**
   * Asks for a split evaluation of `ffd`'s current lattice (a large mesh): true if one is out
   * now (data-deform-pending), false when the caller must evaluate on the main thread.
   */
  requestSplit(ffd: FreeFormDeformation, binding: FfdBinding): boolean {
    if (!this.split.request(ffd, binding)) return false;
    this.canvas.dataset.deformPending = "true";
    return true;
  }

  /**
   * The full evaluation: LatticeAnimation.setTime, then core's deform of every vertex, split
   * with a worker for a large mesh (the positions land a moment later, onSplitLanded), on the
   * main thread for a small one and for an exported frame (which must be complete now).
   */
  deformAll(scene: FfdScene, time: number): void {
    const built = this.state.built!;
    built.animation.setTime(time);
    // An exported frame is drawn from the CPU's exact positions (core's deform), whatever the path.
    if (this.choosePath(built).path === "gpu" && !this.state.exporting) {
      this.gpuStep(scene);
      return;
    }
    this.catchUp.cancel();
    this.gpuFigures = null;
    this.gpu.hide();
    if (!this.state.exporting && this.requestSplit(built.animation.ffd, built.binding)) return;
    this.split.cancel();
    const started = performance.now();
    // Core grows the bounds while it evaluates (in the same pass with its WebAssembly kernel).
    const box = emptyBounds(this.box);
    built.animation.ffd.deform(built.binding, this.graph.positions, 0, built.binding.count, box);
    const deformMs = performance.now() - started;
    this.afterPositions(scene, deformMs, null, null, box);
  }

  /**
   * The GPU path's step: the lattice's displacements to the GPU (the vertex shader deforms the
   * mesh at the next draw); the CPU's positions are now stale until the catch-up computes them.
   * The figures are the upload's; normals, fold-over and bounds are the shader's and the
   * catch-up's.
   */
  private gpuStep(scene: FfdScene): void {
    const built = this.state.built!;
    this.split.cancel();
    this.foldOver.cancel();
    this.canvas.dataset.deformPending = "false";
    const upload = this.gpu.show(built.animation.ffd, built.binding);
    this.gpuFigures = { upload, catchUp: null };
    this.catchUp.schedule();
    const last = this.state.stats;
    const { l, m, n } = built.animation.lattice;
    const stats: DeformStatsWithPath = {
      vertices: built.binding.count,
      kernel: built.animation.ffd.kernel,
      triangles: built.mesh.indices.length / 3,
      deformMs: upload,
      dragMs: last?.dragMs ?? null,
      step: {
        evaluate: upload,
        normals: 0,
        normalsWorker: null,
        split: null,
        foldOver: 0,
        colors: 0,
        bounds: 0,
        total: upload,
      },
      folded: this.foldOver.folded,
      foldOverDeferred: scene.display.showFoldOver,
      bounds: last?.bounds ?? [
        [0, 0, 0],
        [0, 0, 0],
      ],
      lattice: [l + 1, m + 1, n + 1],
      deformPath: this.path!,
      gpu: this.gpuFigures,
    };
    this.state.stats = stats;
  }

  /**
   * The CPU's positions of the GPU-drawn step (the picture stays the GPU's): core's deform on the
   * main thread, then normals, fold-over colours and bounds as on the CPU path.
   */
  private catchUpNow(): void {
    const { built, shownScene, dragging } = this.state;
    if (!built || !shownScene || dragging || !this.gpu.shown) return;
    const started = performance.now();
    const box = emptyBounds(this.box);
    built.animation.ffd.deform(built.binding, this.graph.positions, 0, built.binding.count, box);
    const deformMs = performance.now() - started;
    const figures = this.gpuFigures;
    const gpuStats = this.state.stats;
    this.afterPositions(shownScene, deformMs, null, null, box);
    // The figures stay the GPU step's, with the catch-up's evaluation beside them.
    if (gpuStats && figures) {
      figures.catchUp = deformMs;
      const after = this.state.stats!;
      const stats: DeformStatsWithPath = {
        ...gpuStats,
        folded: after.folded,
        foldOverDeferred: after.foldOverDeferred,
        bounds: after.bounds,
        deformPath: this.path!,
        gpu: { ...figures },
      };
      this.state.stats = stats;
    }
    this.host.redrawn();
    this.host.requestRender();
  }

  /** A split step's positions are in the mesh: the rest of the step, and a redraw. */
  private onSplitLanded(step: SplitStep): void {
    this.canvas.dataset.deformPending = String(this.split.busy);
    const { built, shownScene } = this.state;
    if (!built || !shownScene) return;
    this.afterPositions(shownScene, step.evaluateMs, null, step);
    this.canvas.dataset.normalsPending = String(this.normals.waiting);
    this.host.redrawn();
    this.host.requestRender();
  }

  /**
   * Before the positions are read or written in place (a gizmo or mesh drag starts, an
   * export): a split step still out is dropped and the current lattice evaluated now, on the
   * main thread (`always`: also when none is out, after the worker failed).
   */
  settle(always = false): void {
    const { built, shownScene } = this.state;
    if (!built || !shownScene || !(always || this.split.busy || this.catchUp.pending)) return;
    this.split.cancel();
    this.catchUp.cancel();
    this.canvas.dataset.deformPending = "false";
    const started = performance.now();
    const box = emptyBounds(this.box);
    built.animation.ffd.deform(built.binding, this.graph.positions, 0, built.binding.count, box);
    this.afterPositions(shownScene, performance.now() - started, null, null, box);
    this.host.redrawn();
    this.host.requestRender();
  }

  /**
   * Normals, fold-over colours, bounds and GPU upload after the positions changed, and the
   * step's figures. The bounds are one pass that also gives three.js its bounding box and
   * sphere (FfdSceneGraph.positionsChanged). The fold-over test runs now or once the mesh is
   * still (ffdFoldOver.ts).
   */
  afterPositions(
    scene: FfdScene,
    deformMs: number,
    dragMs: number | null,
    split: SplitStep | null = null,
    evaluatedBounds: Float64Array | null = null,
  ): void {
    const built = this.state.built!;
    const positions = this.graph.positions;
    const t0 = performance.now();
    const normalsNow = this.normals.update(positions, this.state.exporting);
    if (normalsNow) this.graph.geometry.getAttribute("normal").needsUpdate = true;
    const t1 = performance.now();
    let foldOver = 0;
    let colors = 0;
    this.foldOver.cancel();
    const inline = this.foldOver.inline(this.state.exporting);
    if (!scene.display.showFoldOver || inline) {
      [foldOver, colors] = this.updateFoldOver(scene);
    } else {
      this.foldOver.later(() => {
        const { built, shownScene, dragging } = this.state;
        if (!built || !shownScene || dragging) return;
        this.updateFoldOver(shownScene);
        this.host.redrawn();
        this.host.requestRender();
      });
    }
    const t2 = performance.now();
    // A split step's bounds come with it (each thread bounded its own range), and so do those
    // of an evaluation that grew them (`evaluatedBounds`); after a drag's in-place update, a pass.
    const box =
      split?.bounds ??
      evaluatedBounds ??
      growBounds(positions, 0, positions.length / 3, emptyBounds(this.box));
    const [x0, y0, z0, x1, y1, z1] = [box[0]!, box[1]!, box[2]!, box[3]!, box[4]!, box[5]!];
    this.graph.positionsChanged(box);
    const t3 = performance.now();
    const evaluate = dragMs ?? deformMs;
    const bounds = t3 - t2 + (split?.boundsMs ?? 0);
    const step = {
      evaluate,
      normals: t1 - t0,
      normalsWorker: normalsNow ? null : this.normals.workerMs,
      split: split && {
        mainVertices: split.mainVertices,
        workerVertices: split.workerVertices,
        workerEvaluate: split.workerMs,
        latency: split.latencyMs + (t3 - t0),
        toWorker: split.toWorkerMs,
        back: split.backMs,
      },
      foldOver: foldOver,
      colors,
      bounds,
      total: evaluate + (t1 - t0) + foldOver + colors + bounds,
    };
    const { l, m, n } = built.animation.lattice;
    const last = this.state.stats;
    // A drag moves the CPU's positions in place (its incremental update): they are drawn.
    if (dragMs !== null) this.gpu.hide();
    const stats: DeformStatsWithPath = {
      vertices: built.binding.count,
      kernel: built.animation.ffd.kernel,
      triangles: built.mesh.indices.length / 3,
      deformMs: dragMs === null ? deformMs : (last?.deformMs ?? deformMs),
      dragMs: dragMs ?? last?.dragMs ?? null,
      step,
      folded: this.foldOver.folded,
      foldOverDeferred: scene.display.showFoldOver && !inline,
      bounds: [
        [x0, y0, z0],
        [x1, y1, z1],
      ],
      lattice: [l + 1, m + 1, n + 1],
      deformPath: this.path ?? this.choosePath(built),
      gpu: this.gpu.shown ? this.gpuFigures : null,
    };
    this.state.stats = stats;
  }

  /** The fold-over test and colours now (ffdFoldOver.ts), and the figures' folded count. */
  private updateFoldOver(scene: FfdScene): [number, number] {
    const times = this.foldOver.update(scene, this.state.built!, this.graph.colors, () => {
      this.graph.geometry.getAttribute("color").needsUpdate = true;
    });
    const { stats } = this.state;
    if (stats) this.state.stats = { ...stats, folded: this.foldOver.folded, foldOverDeferred: false };
    return times;
  }
}
