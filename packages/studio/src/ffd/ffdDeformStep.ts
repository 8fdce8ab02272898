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

  constructor(
    private readonly state: FfdViewState,
    private readonly graph: FfdSceneGraph,
    private readonly foldOver: FoldOver,
    private readonly canvas: HTMLCanvasElement,
    private readonly host: StepHost,
  ) {}

  /** True while a split step is out (its positions land a moment later). */
  get busy(): boolean {
    return this.split.busy;
  }

  /** A new mesh (after graph.setMesh): its triangles for the normals, its fold-over flags. */
  setMesh(built: Built): void {
    this.foldOver.reset(built.mesh.positions.length / 3);
    this.normals.setMesh(built.mesh.indices, this.graph.normals);
  }

  /** A new binding (mesh or lattice changed): the split's worker binds its range anew. */
  setBinding(built: Built): void {
    this.split.setBinding(built.animation.ffd, built.binding, built.mesh.positions, this.graph.positions);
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
    if (!this.state.exporting && this.requestSplit(built.animation.ffd, built.binding)) return;
    this.split.cancel();
    const started = performance.now();
    // Core grows the bounds while it evaluates (in the same pass with its WebAssembly kernel).
    const box = emptyBounds(this.box);
    built.animation.ffd.deform(built.binding, this.graph.positions, 0, built.binding.count, box);
    const deformMs = performance.now() - started;
    this.afterPositions(scene, deformMs, null, null, box);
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
    if (!built || !shownScene || !(always || this.split.busy)) return;
    this.split.cancel();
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
    this.state.stats = {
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
    };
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
