import { vertexNormals } from "@animlab/core";

/** Meshes with more vertices than this get their normals from the worker. */
export const NORMALS_WORKER_VERTICES = 50_000;

interface Reply {
  id: number;
  positions: Float32Array;
  normals: Float32Array;
  ms: number;
}

/**
 * Vertex normals of the deformed mesh (core's vertexNormals, area-weighted). A small mesh gets
 * them in the deformation step; a large one (over NORMALS_WORKER_VERTICES vertices) in a
 * worker, so the main thread's step is the evaluation and the bounds only: the positions are
 * copied to the worker, the normals come back a moment later (`arrived` then redraws). While
 * one request is out, newer positions wait and only the latest is sent next (during a fast
 * drag the lighting is then a step or two behind the shape, and exact once it stops).
 */
export class NormalsPipeline {
  private worker: Worker | null = null;
  private indices: Uint32Array = new Uint32Array(0);
  private target: Float32Array = new Float32Array(0);
  private generation = 0;
  private inFlight = false;
  private pending: Float32Array | null = null;
  private spare: { positions: Float32Array; normals: Float32Array } | null = null;
  /** Milliseconds of the last worker computation (null when normals are computed in the step). */
  workerMs: number | null = null;

  constructor(private readonly arrived: () => void) {}

  /** A new mesh: its triangles, and the normals array (the geometry's attribute) to fill. */
  setMesh(indices: Uint32Array, normals: Float32Array): void {
    this.indices = indices;
    this.target = normals;
    this.generation++;
    this.pending = null;
    this.spare = null;
    this.workerMs = null;
    if (this.useWorker) {
      this.worker ??= new Worker(new URL("./normalsWorker.ts", import.meta.url), { type: "module" });
      this.worker.onmessage = (event: MessageEvent<Reply>) => this.onReply(event.data);
      this.worker.postMessage({ indices: indices.slice() });
    }
  }

  private get useWorker(): boolean {
    return this.target.length / 3 > NORMALS_WORKER_VERTICES && typeof Worker !== "undefined";
  }

  /**
   * The normals of `positions`: now (returns true) for a small mesh or when `now` is asked (an
   * exported frame), else later from the worker (returns false).
   */
  update(positions: Float32Array, now: boolean): boolean {
    if (!this.useWorker || now) {
      vertexNormals(positions, this.indices, this.target as Float32Array<ArrayBuffer>);
      return true;
    }
    if (this.inFlight) {
      this.pending = positions;
      return false;
    }
    this.send(positions);
    return false;
  }

  /** True while normals of the latest positions are still being computed. */
  get waiting(): boolean {
    return this.inFlight;
  }

  private send(positions: Float32Array): void {
    const buffers = this.spare ?? {
      positions: new Float32Array(positions.length),
      normals: new Float32Array(positions.length),
    };
    this.spare = null;
    buffers.positions.set(positions);
    this.inFlight = true;
    this.worker!.postMessage({ id: this.generation, ...buffers }, [
      buffers.positions.buffer,
      buffers.normals.buffer,
    ]);
  }

  private onReply(reply: Reply): void {
    this.inFlight = false;
    if (reply.id === this.generation) {
      // Normals of the latest positions sent: shown now, even when newer positions wait.
      this.target.set(reply.normals);
      this.spare = { positions: reply.positions, normals: reply.normals };
      this.workerMs = reply.ms;
    }
    const next = this.pending;
    this.pending = null;
    if (next && this.useWorker) this.send(next);
    if (reply.id === this.generation) this.arrived();
  }
}
