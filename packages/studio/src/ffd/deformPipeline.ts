import { emptyBounds, type FfdBinding, type FreeFormDeformation, growBounds } from "@animlab/core";
import { SPLIT_DEFORM_VERTICES, StepSequencer, splitRanges } from "./deformSplit.js";
import type { DeformReply, DeformRequest } from "./deformWorker.js";
import { rangeSpec } from "./rangeDeformer.js";

/** A split step that landed in the mesh's positions: what each side did, in milliseconds. */
export interface SplitStep {
  /** Main thread: posting the step, core's deform of its range, then copying both ranges in. */
  evaluateMs: number;
  /** Main thread: the bounds of its range, then merging the worker's. */
  boundsMs: number;
  /** The worker's deform of its range (and its bounds), off the main thread. */
  workerMs: number;
  /** From the step's start to its positions being complete (wall clock, both threads). */
  latencyMs: number;
  /** From posting the step until the worker started it (message and thread wake-up). */
  toWorkerMs: number;
  /** From the worker's end until the main thread took its reply (the main thread was busy). */
  backMs: number;
  mainVertices: number;
  workerVertices: number;
  /** [x0, y0, z0, x1, y1, z1] of the whole mesh. */
  bounds: Float64Array;
}

/**
 * The deformation step of a large mesh (over SPLIT_DEFORM_VERTICES vertices) split between the
 * main thread and one worker (the machine this was measured on has two cores): the worker holds
 * core's binding of the second half of the vertices (rangeDeformer.ts), and per step receives
 * the control points (small) and a buffer for its range, which it evaluates with core's deform
 * and sends back by transfer; meanwhile the main thread evaluates the first half with the
 * lab's own binding (core's deform of [0, split)) into a staging array. When the reply comes
 * both halves are copied into the mesh's positions at once (the mesh never shows half a step),
 * then `landed` runs. Steps are ordered by StepSequencer (one out, the latest waiting; cancel()
 * drops stale ones). Every value is core's deform of the same inputs, so the result equals a
 * synchronous evaluation bit for bit. Small meshes, exports and the incremental drag update stay
 * synchronous (request returns false, or the caller cancels first).
 */
export class DeformPipeline {
  private worker: Worker | null = null;
  private failed = false;
  private readonly sequencer = new StepSequencer();
  private bindId = 0;
  private binding: FfdBinding | null = null;
  private ffd: FreeFormDeformation | null = null;
  private target: Float32Array = new Float32Array(0);
  private split = 0;
  private count = 0;
  private staging: Float32Array = new Float32Array(0);
  private spare: Float32Array<ArrayBuffer> | null = null;
  private readonly bounds = new Float64Array(6);
  private started = 0;
  private mainMs = 0;
  private mainBoundsMs = 0;

  /**
   * `landed(step)` runs when a split step's positions are in the target; `failed()` if the
   * worker fails (the caller then evaluates synchronously; later steps stay synchronous).
   */
  constructor(
    private readonly landed: (step: SplitStep) => void,
    private readonly broke: () => void,
  ) {}

  /**
   * A new binding (mesh or lattice) of `rest` for `ffd`, whose positions go to `target` (the
   * geometry's attribute): a large one is bound again in the worker for its range.
   */
  setBinding(ffd: FreeFormDeformation, binding: FfdBinding, rest: Float32Array, target: Float32Array): void {
    this.sequencer.cancel();
    this.bindId++;
    this.binding = binding;
    this.ffd = ffd;
    this.target = target;
    this.count = binding.count;
    this.spare = null;
    if (!this.splits) {
      // A small mesh: no worker (nor the previous large mesh's binding in it).
      this.staging = new Float32Array(0);
      this.worker?.terminate();
      this.worker = null;
      return;
    }
    const [main] = splitRanges(this.count, 2);
    this.split = main![1];
    this.staging = new Float32Array(3 * this.split);
    if (!this.worker) {
      this.worker = new Worker(new URL("./deformWorker.ts", import.meta.url), { type: "module" });
      this.worker.onmessage = (event: MessageEvent<DeformReply>) => this.onReply(event.data);
      this.worker.onerror = (event) => {
        event.preventDefault();
        this.fail();
      };
    }
    const spec = rangeSpec(ffd, rest, this.split, this.count);
    this.worker.postMessage({ bind: this.bindId, spec }, [spec.rest.buffer]);
  }

  /**
   * Whether steps are split: a large mesh, a worker available, and core's evaluation not the
   * 3 x 3 x 3 Bernstein SIMD kernel. With that kernel (162 flops a vertex) the whole step on the
   * main thread is sooner than half of it plus the worker's reply, which waited 10-15 ms for the
   * main thread in the measurements (docs/performance.md); every other lattice costs several
   * times more per vertex, in JavaScript or in the power-form SIMD kernel, and is split.
   */
  private get splits(): boolean {
    const ffd = this.ffd;
    return (
      !this.failed &&
      this.count > SPLIT_DEFORM_VERTICES &&
      typeof Worker !== "undefined" &&
      ffd !== null &&
      !(ffd.evaluation === "quadratic" && ffd.kernel === "wasm-simd")
    );
  }

  /**
   * Asks for the step of `ffd`'s current control points on `binding`. Returns false when it is
   * not split (a small mesh, another binding, no worker): the caller evaluates synchronously.
   */
  request(ffd: FreeFormDeformation, binding: FfdBinding): boolean {
    if (!this.splits || binding !== this.binding || !this.worker) return false;
    this.ffd = ffd;
    const id = this.sequencer.request();
    if (id !== null) this.send(id);
    return true;
  }

  /** Drops the step out and the waiting one (the caller is about to write the positions itself). */
  cancel(): void {
    this.sequencer.cancel();
  }

  /** True while the shown positions are not yet the latest step's. */
  get busy(): boolean {
    return this.sequencer.busy;
  }

  private send(id: number): void {
    const ffd = this.ffd!;
    this.started = performance.now();
    const out = this.spare ?? new Float32Array(3 * (this.count - this.split));
    this.spare = null;
    const controlPoints = Float64Array.from(ffd.controlPoints);
    const request: DeformRequest = { bind: this.bindId, id, controlPoints, out };
    this.worker!.postMessage(request, [out.buffer, controlPoints.buffer]);
    ffd.deform(this.binding!, this.staging, 0, this.split);
    const t1 = performance.now();
    growBounds(this.staging, 0, this.split, emptyBounds(this.bounds));
    this.mainMs = t1 - this.started;
    this.mainBoundsMs = performance.now() - t1;
  }

  private onReply(reply: DeformReply): void {
    if (reply.bind !== this.bindId) return; // a step of an older mesh or lattice
    this.spare = reply.out;
    const { show, next } = this.sequencer.reply(reply.id);
    if (show) {
      if (!reply.bounds) {
        this.fail();
        return;
      }
      const t0 = performance.now();
      const sentAt = performance.timeOrigin + this.started;
      const takenAt = performance.timeOrigin + t0;
      this.target.set(this.staging);
      this.target.set(reply.out, 3 * this.split);
      const t1 = performance.now();
      const b = this.bounds;
      for (let a = 0; a < 3; a++) {
        b[a] = Math.min(b[a]!, reply.bounds[a]!);
        b[a + 3] = Math.max(b[a + 3]!, reply.bounds[a + 3]!);
      }
      const t2 = performance.now();
      this.landed({
        evaluateMs: this.mainMs + (t1 - t0),
        boundsMs: this.mainBoundsMs + (t2 - t1),
        workerMs: reply.ms,
        latencyMs: t2 - this.started,
        toWorkerMs: reply.startedAt - sentAt,
        backMs: takenAt - reply.endedAt,
        mainVertices: this.split,
        workerVertices: this.count - this.split,
        bounds: b,
      });
    }
    if (next !== null) this.send(next);
  }

  private fail(): void {
    this.failed = true;
    this.sequencer.cancel();
    this.worker?.terminate();
    this.worker = null;
    this.broke();
  }
}
