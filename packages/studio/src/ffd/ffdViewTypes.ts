/**
 * What the FFD view (ffdView.ts) tells the lab and gives its panels and tests: its events, the
 * Explain panel's numbers for a vertex, the last deformation step's figures, the canvas's test
 * hooks and the last direct-manipulation drag.
 */

/** What the view tells the lab. */
export interface FfdViewEvents {
  /** Control points (flat indices) were dragged together by `delta` (one gesture, on release). */
  moved(indices: readonly number[], delta: [number, number, number]): void;
  /**
   * A point of the mesh was dragged (direct manipulation, one gesture, on release): the control
   * points' changes (flat index, xyz delta) that moved `vertex` to `target`.
   */
  meshDragged(vertex: number, changes: readonly { index: number; delta: [number, number, number] }[]): void;
  /** The selection changed (click, shift+click). */
  selected(indices: readonly number[]): void;
  /** The vertex under the pointer (or null). */
  hovered(vertex: number | null): void;
  /** The view updated its numbers by itself (a deferred fold-over test): redraw the panels. */
  redrawn(): void;
  /** A mesh or lattice could not be built. */
  error(message: string): void;
}

/** The Explain panel's numbers for one vertex. */
export interface VertexInfo {
  vertex: number;
  position: [number, number, number];
  local: [number, number, number];
  /** Non-zero weights w b_i b_j b_k, largest first. */
  weights: { point: [number, number, number]; weight: number }[];
  weightSum: number;
}

/** The figures of the view's last deformation step (the Mesh and Performance sections). */
export interface DeformStats {
  vertices: number;
  triangles: number;
  /** What runs core's evaluation: its WebAssembly SIMD kernel or JavaScript (FreeFormDeformation.kernel). */
  kernel: "wasm-simd" | "javascript";
  /** Milliseconds of the last full deform (core's deform, without normals). */
  deformMs: number;
  /** Milliseconds of the last incremental drag update (applyControlPointMove), if any. */
  dragMs: number | null;
  /**
   * Milliseconds of the last deformation step's parts: core's evaluation (deform, a drag
   * update or a direct-manipulation solve), the vertex normals, the fold-over test (Jacobian
   * determinants), the vertex colours, the bounds; total = their sum (the GPU upload happens
   * at the next render and is not counted).
   */
  step: {
    evaluate: number;
    /** In the step: the normals, or for a large mesh the copy of the positions for the worker. */
    normals: number;
    /** The worker's last normals computation (off the main thread), or null. */
    normalsWorker: number | null;
    /**
     * A large mesh's evaluation split with a worker (deformPipeline.ts), or null when the step
     * was synchronous: `evaluate` and `bounds` are then the main thread's share only.
     */
    split: {
      mainVertices: number;
      workerVertices: number;
      /** The worker's evaluation (and bounds) of its range, off the main thread. */
      workerEvaluate: number;
      /** From the step's start to its positions being complete, both threads (wall clock). */
      latency: number;
      /** Of the latency: posting until the worker started; the worker's end until its reply was taken. */
      toWorker: number;
      back: number;
    } | null;
    foldOver: number;
    colors: number;
    bounds: number;
    total: number;
  };
  folded: number;
  /** True while the fold-over count waits for the mesh to be still (a large mesh). */
  foldOverDeferred: boolean;
  bounds: [number[], number[]];
  lattice: [number, number, number];
}

/** The canvas's ffdTestHooks (for tests and tools; see ffdTestHooks.ts). */
export interface FfdTestHooks {
  /** True while a split deformation step is out (the shown positions are about to change). */
  pending(): boolean;
  /** The shown positions against a synchronous core evaluation, bit for bit. */
  compareWithSynchronous(): {
    vertices: number;
    /** Vertices whose shown position differs in any bit from the synchronous evaluation's. */
    mismatches: number;
    firstMismatch: number | null;
    /** Vertices the synchronous evaluation moves away from the rest mesh. */
    moved: number;
    time: number;
  };
  /** The shown vertices (float32) and core's double-precision deform of the shown scene at the shown time. */
  shownPositions(): { time: number; shown: number[]; exact: number[] };
}

/** The last direct-manipulation drag, published for tests and tools (data-direct-drag). */
export interface DirectDragState {
  vertex: number;
  /** The vertex's deformed position when pressed, and where the cursor asked it to go. */
  start: [number, number, number];
  target: [number, number, number];
  /** True while the button is down. */
  active: boolean;
}
