import {
  emptyBounds,
  type FfdBinding,
  type FfdScene,
  growBounds,
  LatticeAnimation,
  planeMesh,
  type TriangleMesh,
} from "@animlab/core";
import {
  AmbientLight,
  Box3,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Plane,
  Sphere,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";
import { GLTFExporter } from "three/addons/exporters/GLTFExporter.js";
import { OBJExporter } from "three/addons/exporters/OBJExporter.js";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { viewBackground } from "../view3d/theme.js";
import { ThreeStage } from "../view3d/threeStage.js";
import { ControlPointStyle, controlPointState } from "./controlPointStyle.js";
import { DeformPipeline, type SplitStep } from "./deformPipeline.js";
import { ffdMesh, ffdMeshKey } from "./ffdMeshes.js";
import { HoverTooltip } from "./hoverTooltip.js";
import { NormalsPipeline } from "./normalsPipeline.js";

const FOLD_COLOR = new Color("#e00000");
/** A fold-over test cheaper than this (ms) runs in every step; a dearer one once the mesh is still. */
const FOLD_INLINE_MS = 4;
const FOLD_SETTLE_MS = 150;
/**
 * Draw order (three.js renderOrder) over the mesh: lattice edges, the explained vertex's marker,
 * control points, highlighted (selected, hovered) points on top.
 */
const EDGE_ORDER = 1;
const MARKER_ORDER = 1.5;
const PLAIN_POINT_ORDER = 2;
const HIGHLIGHTED_POINT_ORDER = 2.5;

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

/** The canvas's ffdTestHooks (for tests and tools; see FfdView.testHooks). */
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

/** A press on the mesh in direct-manipulation mode (Hsu, Hughes, Kaufman 1992). */
interface MeshDrag {
  pointerId: number;
  vertex: number;
  /** The plane through the vertex facing the camera: the cursor moves the vertex in it. */
  plane: Plane;
  /** Where the press ray met the plane, and the vertex then. */
  startHit: Vector3;
  start: Vector3;
  /** The control points at the press (the gesture's change is the difference on release). */
  startPoints: Float64Array;
  /** Room for core's deform of the dragged vertex alone (3 (vertex + 1) numbers). */
  probe: Float32Array;
}

interface Built {
  meshKey: string;
  bindKey: string;
  mesh: TriangleMesh;
  animationOf: FfdScene["animation"] | null;
  animation: LatticeAnimation;
  binding: FfdBinding;
}

/**
 * The FFD lab's three.js view: the lit mesh, deformed by core's FreeFormDeformation, inside its
 * lattice (control points as spheres drawn on top, edges between neighbours). Click a sphere to
 * select it (shift+click adds), drag it with TransformControls: during the drag the mesh follows
 * through core's incremental applyControlPointMove on the binding computed once per mesh and
 * lattice; on release the lab stores the move in the scene (one undo step). In direct-
 * manipulation mode (or with Alt) a press on the mesh picks the vertex under the cursor and
 * the drag moves it in the plane facing the camera: core's directManipulation (ΔP = B⁺ΔX,
 * Hsu, Hughes, Kaufman 1992) changes the lattice live, and the release stores the change.
 * Tests and tools read data-control-points, data-direct-drag, data-lattice and
 * data-normals-pending on the canvas.
 */
export class FfdView {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly stage: ThreeStage;
  private readonly geometry = new BufferGeometry();
  private readonly material = new MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.55,
    metalness: 0.05,
    side: DoubleSide,
  });
  private readonly mesh = new Mesh(this.geometry, this.material);
  private readonly edges: LineSegments<BufferGeometry, LineBasicMaterial>;
  private readonly sphereGeometry = new SphereGeometry(1, 16, 12);
  private spheres: Mesh<SphereGeometry, MeshBasicMaterial>[] = [];
  private built: Built | null = null;
  private shownScene: FfdScene | null = null;
  private shownTime = Number.NaN;
  private selection: number[] = [];
  /** The control point under the pointer (highlighted before a click picks it), or null. */
  private hoveredPoint: number | null = null;
  /** The vertex of the mesh under the pointer now (null off the mesh), shown in the tooltip. */
  private pointedVertex: number | null = null;
  private readonly tooltip: HoverTooltip;
  private readonly pointStyle = new ControlPointStyle();
  /** The vertex the Explain panel explains, marked by a small dark sphere. */
  private marked: number | null = null;
  private readonly marker = new Mesh(
    new SphereGeometry(1, 12, 8),
    new MeshBasicMaterial({ color: "#1f2937", depthTest: false, transparent: true }),
  );
  private drag: { start: Vector3; last: Vector3; indices: number[] } | null = null;
  private meshDrag: MeshDrag | null = null;
  private direct: DirectDragState | null = null;
  /** Drag mode: false = control points with the gizmo, true = points of the mesh (also Alt+drag). */
  private directMode = false;
  private pointSize = 0.05;
  private normals = new Float32Array(0);
  private readonly box = new Float64Array(6);
  private colors = new Float32Array(0);
  /** Per vertex: 1 folded (red), 0 not, 2 colour not written yet. */
  private foldFlags = new Uint8Array(0);
  private determinants = new Float64Array(0);
  private colorKey = "";
  private foldedCount = 0;
  /** The last fold-over test's milliseconds (0 before the first, which then runs in the step). */
  private foldOverMs = 0;
  private foldTimer = 0;
  /** While an exported frame is drawn: every part of the step runs now (the frame must be complete). */
  private exporting = false;
  /** The deformed mesh's normals: in the step for a small mesh, in a worker for a large one. */
  private readonly normalsPipeline = new NormalsPipeline(() => {
    this.geometry.getAttribute("normal").needsUpdate = true;
    if (this.stats)
      this.stats = {
        ...this.stats,
        step: { ...this.stats.step, normalsWorker: this.normalsPipeline.workerMs },
      };
    this.events.redrawn();
    this.requestRender();
  });
  /** A large mesh's full evaluation, split between the main thread and a worker. */
  private readonly deformPipeline = new DeformPipeline(
    (step) => this.onSplitLanded(step),
    () => this.settle(true),
  );
  stats: DeformStats | null = null;

  constructor(private readonly events: FfdViewEvents) {
    this.canvas = el("canvas", {
      testId: "ffd-canvas",
      attrs: { "aria-label": t("ffd:view.ariaLabel") },
    });
    // How to use the view is the lab's hint line (labs/ffdLab.ts), not an overlay that repeats it.
    this.element = el("div", { className: "path-view-3d ffd-view", testId: "ffd-view" }, [this.canvas]);
    this.tooltip = new HoverTooltip(this.element);
    this.stage = new ThreeStage(this.canvas, this.element, {
      render: () => this.renderNow(),
      dragging: (dragging) => this.onDragging(dragging),
      objectChange: () => this.onObjectChange(),
      click: (event) => this.onClick(event),
    });
    this.stage.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.4);
    sun.position.set(3, 5, 4);
    this.stage.scene.add(sun);
    const fill = new DirectionalLight(0xffffff, 0.8);
    fill.position.set(-4, -2, -3);
    this.stage.scene.add(fill);
    this.mesh.name = "ffd-mesh";
    this.stage.scene.add(this.mesh);
    this.edges = new LineSegments(
      new BufferGeometry(),
      new LineBasicMaterial({ depthTest: false, transparent: true, opacity: 0.8 }),
    );
    this.edges.renderOrder = EDGE_ORDER;
    this.stage.scene.add(this.edges);
    this.marker.renderOrder = MARKER_ORDER;
    this.marker.visible = false;
    this.stage.scene.add(this.marker);

    // Direct manipulation listens in the capture phase, so a press on the mesh in that mode
    // reaches neither OrbitControls nor TransformControls (both listen in the bubble phase).
    this.canvas.addEventListener("pointerdown", (event) => this.onMeshPress(event), { capture: true });
    this.canvas.addEventListener("pointermove", (event) => this.onMeshMove(event), { capture: true });
    this.canvas.addEventListener("pointerup", (event) => this.onMeshRelease(event), { capture: true });
    this.canvas.addEventListener("pointercancel", (event) => this.onMeshRelease(event), { capture: true });
    this.canvas.addEventListener("pointermove", (event) => {
      if (event.buttons === 0 && !this.drag && !this.meshDrag) this.updateHover(event);
      else this.clearPointer();
    });
    this.canvas.addEventListener("pointerdown", () => this.clearPointer());
    this.canvas.addEventListener("pointerleave", () => {
      this.clearPointer();
      this.setHoveredPoint(null);
    });
    Object.defineProperty(this.canvas, "ffdTestHooks", { value: this.testHooks() });
  }

  /**
   * For tests and tools (the canvas's ffdTestHooks): whether a split step is still out, and
   * the shown positions against a synchronous core evaluation of the shown scene at the shown
   * time (a new LatticeAnimation, bind and deform on the main thread), compared bit for bit.
   */
  private testHooks(): FfdTestHooks {
    return {
      pending: () => this.deformPipeline.busy,
      compareWithSynchronous: () => {
        const built = this.built;
        const scene = this.shownScene;
        if (!built || !scene) throw new Error(t("ffd:view.noMesh"));
        const animation = new LatticeAnimation(scene, built.mesh.positions);
        animation.setTime(this.shownTime);
        const binding = animation.ffd.bind(built.mesh.positions);
        const expected = animation.ffd.deform(binding, new Float32Array(built.mesh.positions.length));
        const shown = new Uint32Array(
          this.positions.buffer,
          this.positions.byteOffset,
          this.positions.length,
        );
        const bits = new Uint32Array(expected.buffer);
        const rest = built.mesh.positions;
        let mismatches = 0;
        let firstMismatch: number | null = null;
        let moved = 0;
        for (let v = 0; v < binding.count; v++) {
          const o = 3 * v;
          if (shown[o] !== bits[o] || shown[o + 1] !== bits[o + 1] || shown[o + 2] !== bits[o + 2]) {
            mismatches++;
            firstMismatch ??= v;
          }
          if (expected[o] !== rest[o] || expected[o + 1] !== rest[o + 1] || expected[o + 2] !== rest[o + 2])
            moved++;
        }
        return { vertices: binding.count, mismatches, firstMismatch, moved, time: this.shownTime };
      },
      shownPositions: () => {
        const { built, shownScene: scene } = this;
        if (!built || !scene) throw new Error(t("ffd:view.noMesh"));
        const animation = new LatticeAnimation(scene, built.mesh.positions);
        animation.setTime(this.shownTime);
        const exact = animation.ffd.deform(
          animation.ffd.bind(built.mesh.positions),
          new Float64Array(built.mesh.positions.length),
        );
        return { time: this.shownTime, shown: Array.from(this.positions), exact: Array.from(exact) };
      },
    };
  }

  /** The undeformed mesh positions (for the lab's edits, which fit the lattice to them). */
  get restPositions(): Float32Array {
    return this.built?.mesh.positions ?? new Float32Array(0);
  }

  get dragging(): boolean {
    return this.drag !== null || this.meshDrag !== null;
  }

  /** Drag mode: true drags points of the mesh (direct manipulation), false control points. */
  setDirectMode(on: boolean): void {
    this.directMode = on;
    this.canvas.classList.toggle("ffd-direct", on);
  }

  /** Shows `scene` at `time`; rebuilds the mesh, binding and animation only when they changed. */
  show(
    scene: FfdScene,
    time: number,
    selection: readonly number[],
    refit: boolean,
    marked: number | null = null,
  ): void {
    const rebuilt = this.ensure(scene);
    if (!this.built) return;
    this.selection = [...selection];
    this.marked = marked;
    if (rebuilt.lattice || scene !== this.shownScene || time !== this.shownTime) {
      if (!this.dragging) this.deformAll(scene, time);
    }
    if (rebuilt.mesh) this.direct = null;
    if (rebuilt.mesh || refit) this.frameCamera(scene);
    this.shownScene = scene;
    this.shownTime = time;
    this.syncLattice(scene);
    this.requestRender();
  }

  private ensure(scene: FfdScene): { mesh: boolean; lattice: boolean } {
    const meshKey = ffdMeshKey(scene.mesh);
    const bindKey = `${meshKey}|${JSON.stringify(scene.lattice)}`;
    const old = this.built;
    if (old && old.bindKey === bindKey && old.animationOf === scene.animation)
      return { mesh: false, lattice: false };
    let mesh = old?.mesh;
    const meshChanged = !old || old.meshKey !== meshKey;
    try {
      if (meshChanged) mesh = ffdMesh(scene.mesh);
      const animation = new LatticeAnimation(scene, mesh!.positions);
      const latticeChanged = meshChanged || old.bindKey !== bindKey;
      const binding = latticeChanged ? animation.ffd.bind(mesh!.positions) : old.binding;
      this.built = { meshKey, bindKey, mesh: mesh!, animationOf: scene.animation, animation, binding };
      if (meshChanged) this.setMeshGeometry(mesh!);
      if (latticeChanged) {
        this.buildSpheres();
        this.deformPipeline.setBinding(animation.ffd, binding, mesh!.positions, this.positions);
      }
      return { mesh: meshChanged, lattice: latticeChanged };
    } catch (error) {
      this.events.error(error instanceof Error ? error.message : String(error));
      return { mesh: false, lattice: false };
    }
  }

  private setMeshGeometry(mesh: TriangleMesh): void {
    const count = mesh.positions.length;
    this.geometry.setAttribute("position", new BufferAttribute(new Float32Array(count), 3));
    this.normals = new Float32Array(count);
    this.colors = new Float32Array(count);
    this.foldFlags = new Uint8Array(count / 3).fill(2);
    this.determinants = new Float64Array(count / 3);
    this.foldOverMs = 0;
    this.foldedCount = 0;
    this.geometry.setAttribute("normal", new BufferAttribute(this.normals, 3));
    this.normalsPipeline.setMesh(mesh.indices, this.normals);
    this.geometry.setAttribute("color", new BufferAttribute(this.colors, 3));
    this.geometry.setIndex(new BufferAttribute(mesh.indices, 1));
    this.stage.transform.detach();
    this.clearPointer();
    this.stats = null;
  }

  private get positions(): Float32Array {
    return this.geometry.getAttribute("position").array as Float32Array;
  }

  /**
   * The full evaluation: LatticeAnimation.setTime, then core's deform of every vertex, split
   * with a worker for a large mesh (the positions land a moment later, onSplitLanded), on the
   * main thread for a small one and for an exported frame (which must be complete now).
   */
  private deformAll(scene: FfdScene, time: number): void {
    const built = this.built!;
    built.animation.setTime(time);
    if (!this.exporting && this.deformPipeline.request(built.animation.ffd, built.binding)) {
      this.canvas.dataset.deformPending = "true";
      return;
    }
    this.deformPipeline.cancel();
    const started = performance.now();
    // Core grows the bounds while it evaluates (in the same pass with its WebAssembly kernel).
    const box = emptyBounds(this.box);
    built.animation.ffd.deform(built.binding, this.positions, 0, built.binding.count, box);
    const deformMs = performance.now() - started;
    this.afterPositions(scene, deformMs, null, null, box);
  }

  /** A split step's positions are in the mesh: the rest of the step, and a redraw. */
  private onSplitLanded(step: SplitStep): void {
    this.canvas.dataset.deformPending = String(this.deformPipeline.busy);
    if (!this.built || !this.shownScene) return;
    this.afterPositions(this.shownScene, step.evaluateMs, null, step);
    this.canvas.dataset.normalsPending = String(this.normalsPipeline.waiting);
    this.events.redrawn();
    this.requestRender();
  }

  /**
   * Before the positions are read or written in place (a gizmo or mesh drag starts, an
   * export): a split step still out is dropped and the current lattice evaluated now, on the
   * main thread (`always`: also when none is out, after the worker failed).
   */
  private settle(always = false): void {
    if (!this.built || !this.shownScene || !(always || this.deformPipeline.busy)) return;
    this.deformPipeline.cancel();
    this.canvas.dataset.deformPending = "false";
    const started = performance.now();
    const box = emptyBounds(this.box);
    this.built.animation.ffd.deform(this.built.binding, this.positions, 0, this.built.binding.count, box);
    this.afterPositions(this.shownScene, performance.now() - started, null, null, box);
    this.events.redrawn();
    this.requestRender();
  }

  /**
   * Normals, fold-over colours, bounds and GPU upload after the positions changed. The bounds
   * are one pass that also gives three.js its bounding box and sphere (the sphere around the
   * box: looser than computeBoundingSphere's, and no second and third pass over the vertices).
   * The fold-over test (core's Jacobian determinants, several times the cost of the
   * deformation itself) runs in the step while it is cheap (FOLD_INLINE_MS); for a larger mesh
   * it runs once the mesh has been still for FOLD_SETTLE_MS, so drags and playback stay fluid.
   */
  private afterPositions(
    scene: FfdScene,
    deformMs: number,
    dragMs: number | null,
    split: SplitStep | null = null,
    evaluatedBounds: Float64Array | null = null,
  ): void {
    const built = this.built!;
    const positions = this.positions;
    const t0 = performance.now();
    const normalsNow = this.normalsPipeline.update(positions, this.exporting);
    if (normalsNow) this.geometry.getAttribute("normal").needsUpdate = true;
    const t1 = performance.now();
    let foldOver = 0;
    let colors = 0;
    clearTimeout(this.foldTimer);
    const inline = this.exporting || this.foldOverMs <= FOLD_INLINE_MS;
    if (!scene.display.showFoldOver || inline) {
      [foldOver, colors] = this.updateFoldOver(scene);
    } else {
      this.foldTimer = window.setTimeout(() => {
        if (!this.built || !this.shownScene || this.dragging) return;
        this.updateFoldOver(this.shownScene);
        this.events.redrawn();
        this.requestRender();
      }, FOLD_SETTLE_MS);
    }
    const t2 = performance.now();
    // A split step's bounds come with it (each thread bounded its own range), and so do those
    // of an evaluation that grew them (`evaluatedBounds`); after a drag's in-place update, a pass.
    const box =
      split?.bounds ??
      evaluatedBounds ??
      growBounds(positions, 0, positions.length / 3, emptyBounds(this.box));
    const [x0, y0, z0, x1, y1, z1] = [box[0]!, box[1]!, box[2]!, box[3]!, box[4]!, box[5]!];
    this.geometry.getAttribute("position").needsUpdate = true;
    this.geometry.boundingBox ??= new Box3();
    this.geometry.boundingSphere ??= new Sphere();
    this.geometry.boundingBox.min.set(x0, y0, z0);
    this.geometry.boundingBox.max.set(x1, y1, z1);
    this.geometry.boundingBox.getBoundingSphere(this.geometry.boundingSphere);
    const t3 = performance.now();
    const evaluate = dragMs ?? deformMs;
    const bounds = t3 - t2 + (split?.boundsMs ?? 0);
    const step = {
      evaluate,
      normals: t1 - t0,
      normalsWorker: normalsNow ? null : this.normalsPipeline.workerMs,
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
    this.stats = {
      vertices: built.binding.count,
      kernel: built.animation.ffd.kernel,
      triangles: built.mesh.indices.length / 3,
      deformMs: dragMs === null ? deformMs : (this.stats?.deformMs ?? deformMs),
      dragMs: dragMs ?? this.stats?.dragMs ?? null,
      step,
      folded: this.foldedCount,
      foldOverDeferred: scene.display.showFoldOver && !inline,
      bounds: [
        [x0, y0, z0],
        [x1, y1, z1],
      ],
      lattice: [l + 1, m + 1, n + 1],
    };
  }

  /**
   * The fold-over test and the vertex colours: red where det J <= 0 (when shown), else the mesh
   * colour; only the vertices whose colour changes are written and uploaded. Returns the
   * milliseconds of the test and of the colours.
   */
  private updateFoldOver(scene: FfdScene): [number, number] {
    const built = this.built!;
    const count = built.binding.count;
    const t0 = performance.now();
    const dets = scene.display.showFoldOver
      ? built.animation.ffd.jacobianDeterminants(built.binding, this.determinants)
      : null;
    const t1 = performance.now();
    if (dets) this.foldOverMs = t1 - t0;
    if (this.colorKey !== scene.display.meshColor) {
      this.colorKey = scene.display.meshColor;
      this.foldFlags.fill(2); // every vertex is written below
    }
    const base = new Color(scene.display.meshColor);
    const flags = this.foldFlags;
    const colors = this.colors;
    let folded = 0;
    let changed = false;
    for (let v = 0; v < count; v++) {
      const flag = dets !== null && dets[v]! <= 0 ? 1 : 0;
      folded += flag;
      if (flag === flags[v]) continue;
      flags[v] = flag;
      changed = true;
      const c = flag === 1 ? FOLD_COLOR : base;
      colors[3 * v] = c.r;
      colors[3 * v + 1] = c.g;
      colors[3 * v + 2] = c.b;
    }
    if (changed) this.geometry.getAttribute("color").needsUpdate = true;
    this.foldedCount = folded;
    if (this.stats) this.stats = { ...this.stats, folded, foldOverDeferred: false };
    return [t1 - t0, performance.now() - t1];
  }

  private buildSpheres(): void {
    for (const sphere of this.spheres) {
      this.stage.scene.remove(sphere);
      sphere.material.dispose();
    }
    this.stage.transform.detach();
    this.setHoveredPoint(null);
    const { ffd, lattice } = this.built!.animation;
    const size = Math.hypot(...[0, 1, 2].map((a) => lattice.s[a]! + lattice.t[a]! + lattice.u[a]!));
    this.pointSize = size * 0.013;
    this.spheres = Array.from({ length: ffd.controlPointCount }, (_, index) => {
      // Drawn on top of the mesh (no depth test) in the transparent pass, which three.js sorts
      // back to front: nearer points cover farther ones, and the points cover the edges (order 1).
      const sphere = new Mesh(
        this.sphereGeometry,
        new MeshBasicMaterial({ depthTest: false, transparent: true }),
      );
      sphere.renderOrder = PLAIN_POINT_ORDER;
      sphere.userData.index = index;
      this.stage.scene.add(sphere);
      return sphere;
    });
    const segments: number[] = [];
    const { l, m, n } = lattice;
    for (let i = 0; i <= l; i++)
      for (let j = 0; j <= m; j++)
        for (let k = 0; k <= n; k++) {
          const c = ffd.index(i, j, k);
          if (i < l) segments.push(c, ffd.index(i + 1, j, k));
          if (j < m) segments.push(c, ffd.index(i, j + 1, k));
          if (k < n) segments.push(c, ffd.index(i, j, k + 1));
        }
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(ffd.controlPoints.length), 3));
    geometry.setIndex(segments);
    this.edges.geometry.dispose();
    this.edges.geometry = geometry;
  }

  /** Spheres and edges at the current control points; selection and hover colours; the gizmo. */
  private syncLattice(scene: FfdScene): void {
    const { ffd } = this.built!.animation;
    const points = ffd.controlPoints;
    const latticeColor = new Color(scene.display.latticeColor);
    const show = scene.display.showLattice;
    this.spheres.forEach((sphere, index) => {
      if (!this.drag?.indices.includes(index))
        sphere.position.set(points[3 * index]!, points[3 * index + 1]!, points[3 * index + 2]!);
      sphere.visible = show;
    });
    this.styleControlPoints(scene);
    const edgePositions = this.edges.geometry.getAttribute("position");
    (edgePositions.array as Float32Array).set(points);
    edgePositions.needsUpdate = true;
    this.edges.geometry.computeBoundingSphere();
    this.edges.material.color.copy(latticeColor);
    this.edges.visible = show;
    this.stage.scene.background = new Color(viewBackground(scene.display.background));
    const primary = this.selection.at(-1);
    const target = primary === undefined ? undefined : this.spheres[primary];
    if (target && show) {
      if (this.stage.transform.object !== target) this.stage.transform.attach(target);
    } else if (this.stage.transform.object) this.stage.transform.detach();
    this.placeMarker();
    const { origin, s, t, u } = this.built!.animation.lattice;
    this.canvas.dataset.lattice = JSON.stringify({ origin, s, t, u });
    this.publishScreenPoints();
  }

  /**
   * Each sphere's colour and size: selected points in the selection orange and larger, the
   * hovered point in the hover colour (controlPointStyle.ts), the others in the lattice colour.
   */
  private styleControlPoints(scene: FfdScene): void {
    const latticeColor = new Color(scene.display.latticeColor);
    this.spheres.forEach((sphere, index) => {
      const state = controlPointState(this.selection.includes(index), index === this.hoveredPoint);
      sphere.scale.setScalar(this.pointStyle.scale(state, this.pointSize));
      sphere.material.color.copy(this.pointStyle.color(state, latticeColor));
      // A selected or hovered point (larger) is drawn over its neighbours.
      sphere.renderOrder = state === "plain" ? PLAIN_POINT_ORDER : HIGHLIGHTED_POINT_ORDER;
    });
  }

  private placeMarker(): void {
    const v = this.marked;
    const built = this.built;
    this.marker.visible = v !== null && built !== null && v < built.binding.count;
    if (!this.marker.visible || v === null) return;
    const p = this.positions;
    this.marker.position.set(p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!);
    this.marker.scale.setScalar(this.pointSize * 0.6);
  }

  /** The control points' canvas coordinates (CSS px) in data-control-points, for tests and tools. */
  private publishScreenPoints(): void {
    const rect = this.canvas.getBoundingClientRect();
    const v = new Vector3();
    const screen = this.spheres.map((sphere) => {
      v.copy(sphere.position).project(this.stage.camera);
      return [Math.round(((v.x + 1) / 2) * rect.width), Math.round(((1 - v.y) / 2) * rect.height)];
    });
    this.canvas.dataset.controlPoints = JSON.stringify(screen);
    this.canvas.dataset.normalsPending = String(this.normalsPipeline.waiting);
    const pointed = this.pointedVertex;
    if (pointed === null || !this.built || pointed >= this.built.binding.count) {
      delete this.canvas.dataset.pointedVertex;
    } else {
      const p = this.positions;
      v.set(p[3 * pointed]!, p[3 * pointed + 1]!, p[3 * pointed + 2]!).project(this.stage.camera);
      this.canvas.dataset.pointedVertex = JSON.stringify({
        vertex: pointed,
        screen: [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height],
      });
    }
    const direct = this.direct;
    if (!direct || !this.built || direct.vertex >= this.built.binding.count) {
      delete this.canvas.dataset.directDrag;
      return;
    }
    const p = this.positions;
    const o = 3 * direct.vertex;
    const position: [number, number, number] = [p[o]!, p[o + 1]!, p[o + 2]!];
    const toScreen = (x: number, y: number, z: number) => {
      v.set(x, y, z).project(this.stage.camera);
      return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height];
    };
    // World units per CSS pixel at the vertex's depth (for pixel-derived tolerances).
    const depth = v.set(...position).applyMatrix4(this.stage.camera.matrixWorldInverse).z;
    const worldPerPixel =
      (2 * Math.abs(depth) * Math.tan((this.stage.camera.fov * Math.PI) / 360)) / Math.max(1, rect.height);
    this.canvas.dataset.directDrag = JSON.stringify({
      ...direct,
      position,
      screen: toScreen(...position),
      startScreen: toScreen(...direct.start),
      worldPerPixel,
    });
  }

  private frameCamera(scene: FfdScene): void {
    const { lattice } = this.built!.animation;
    const centre = new Vector3(...lattice.origin).addScaledVector(
      new Vector3(...lattice.s).add(new Vector3(...lattice.t)).add(new Vector3(...lattice.u)),
      0.5,
    );
    const size = new Vector3(...lattice.s)
      .add(new Vector3(...lattice.t))
      .add(new Vector3(...lattice.u))
      .length();
    const { azimuth, elevation, distance } = scene.display.camera;
    this.stage.aim(centre, azimuth, elevation, distance * size);
    const low = Math.min(lattice.origin[1], this.geometry.boundingBox?.min.y ?? lattice.origin[1]);
    this.stage.setGrid(size * 2, centre.x, low - size * 0.02, centre.z);
  }

  private onDragging(dragging: boolean): void {
    this.stage.orbit.enabled = !dragging;
    const object = this.stage.transform.object;
    if (dragging && object) {
      // The incremental update adds to the positions: they must be the lattice's now.
      this.settle();
      const indices = this.selection.includes(object.userData.index as number)
        ? [...this.selection]
        : [object.userData.index as number];
      this.drag = { start: object.position.clone(), last: object.position.clone(), indices };
      return;
    }
    const drag = this.drag;
    this.drag = null;
    if (!drag || !object) return;
    const delta = object.position.clone().sub(drag.start);
    if (delta.lengthSq() === 0) return;
    this.events.moved(drag.indices, [delta.x, delta.y, delta.z]);
  }

  /** During a drag: core's incremental update of the mesh for each moved control point. */
  private onObjectChange(): void {
    const drag = this.drag;
    const object = this.stage.transform.object;
    if (!drag || !object || !this.built || !this.shownScene) return;
    const d = object.position.clone().sub(drag.last);
    drag.last.copy(object.position);
    const { ffd } = this.built.animation;
    const positions = this.positions;
    const started = performance.now();
    // The last update also grows the bounds (core does it in the same pass).
    const box = emptyBounds(this.box);
    drag.indices.forEach((index, n) => {
      ffd.moveControlPoint(index, d.x, d.y, d.z);
      const last = n === drag.indices.length - 1;
      ffd.applyControlPointMove(this.built!.binding, index, d.x, d.y, d.z, positions, last ? box : undefined);
      const sphere = this.spheres[index]!;
      if (sphere !== object) sphere.position.add(d);
    });
    const dragMs = performance.now() - started;
    this.afterPositions(this.shownScene, 0, dragMs, null, drag.indices.length > 0 ? box : null);
    this.syncLattice(this.shownScene);
    this.requestRender();
  }

  /** The vertex of the mesh under the pointer: the hit triangle's corner nearest the hit point. */
  private pickVertex(event: PointerEvent): number | null {
    this.stage.raycaster.setFromCamera(this.stage.pointer(event), this.stage.camera);
    const hit = this.stage.raycaster.intersectObject(this.mesh, false)[0];
    if (!hit?.face) return null;
    const p = this.positions;
    let best = hit.face.a;
    let bestDistance = Number.POSITIVE_INFINITY;
    for (const v of [hit.face.a, hit.face.b, hit.face.c]) {
      const d = hit.point.distanceToSquared(new Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]));
      if (d < bestDistance) {
        bestDistance = d;
        best = v;
      }
    }
    return best;
  }

  /**
   * Direct manipulation, press: in mesh-drag mode (or with Alt) a press on the mesh picks the
   * vertex under the cursor; the cursor then moves it in the plane through it facing the camera.
   */
  private onMeshPress(event: PointerEvent): void {
    if (!(this.directMode || event.altKey) || event.button !== 0 || this.stage.transform.axis !== null)
      return;
    const built = this.built;
    if (!built || !this.shownScene || this.drag) return;
    const vertex = this.pickVertex(event);
    if (vertex === null) return; // off the mesh: orbit as usual
    event.stopImmediatePropagation();
    event.preventDefault();
    this.settle();
    if (built.binding.influence[vertex] === 0) {
      this.events.error(t("ffd:view.outsideVertex", { vertex, outside: built.animation.ffd.outside }));
      return;
    }
    const p = this.positions;
    const start = new Vector3(p[3 * vertex], p[3 * vertex + 1], p[3 * vertex + 2]);
    const normal = this.stage.camera.getWorldDirection(new Vector3());
    const plane = new Plane().setFromNormalAndCoplanarPoint(normal, start);
    const startHit = this.stage.raycaster.ray.intersectPlane(plane, new Vector3());
    if (!startHit) return;
    this.canvas.setPointerCapture(event.pointerId);
    this.stage.orbit.enabled = false;
    this.meshDrag = {
      pointerId: event.pointerId,
      vertex,
      plane,
      startHit,
      start,
      startPoints: Float64Array.from(built.animation.ffd.controlPoints),
      probe: new Float32Array(3 * (vertex + 1)),
    };
    this.direct = {
      vertex,
      start: [start.x, start.y, start.z],
      target: [start.x, start.y, start.z],
      active: true,
    };
    this.events.hovered(vertex);
  }

  /**
   * Direct manipulation, move: the target is the vertex at the press plus the cursor's motion in
   * the plane; core's directManipulation solves the smallest lattice change dP = B+ dX that moves
   * the vertex there (Hsu, Hughes, Kaufman 1992), then the mesh is deformed anew.
   */
  private onMeshMove(event: PointerEvent): void {
    const drag = this.meshDrag;
    if (!drag || event.pointerId !== drag.pointerId || !this.built || !this.shownScene) return;
    event.stopImmediatePropagation();
    this.stage.raycaster.setFromCamera(this.stage.pointer(event), this.stage.camera);
    const hit = this.stage.raycaster.ray.intersectPlane(drag.plane, new Vector3());
    if (!hit) return;
    const target = drag.start.clone().add(hit.sub(drag.startHit));
    const { ffd } = this.built.animation;
    // The vertex where the current lattice puts it (core's deform of that one vertex: the
    // shown positions may still wait for a split step).
    const p = ffd.deform(this.built.binding, drag.probe, drag.vertex, drag.vertex + 1);
    const o = 3 * drag.vertex;
    const delta = [target.x - p[o]!, target.y - p[o + 1]!, target.z - p[o + 2]!];
    this.direct = { ...this.direct!, target: [target.x, target.y, target.z] };
    if (delta.every((d) => d === 0)) return;
    const started = performance.now();
    ffd.directManipulation(this.built.binding, [drag.vertex], delta);
    if (this.deformPipeline.request(ffd, this.built.binding)) {
      this.canvas.dataset.deformPending = "true";
      this.syncLattice(this.shownScene);
      this.requestRender();
      return;
    }
    ffd.deform(this.built.binding, this.positions);
    const dragMs = performance.now() - started;
    this.afterPositions(this.shownScene, 0, dragMs);
    this.syncLattice(this.shownScene);
    this.requestRender();
  }

  /** Direct manipulation, release: the lattice's change goes to the lab (one undo step). */
  private onMeshRelease(event: PointerEvent): void {
    const drag = this.meshDrag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    this.meshDrag = null;
    this.stage.orbit.enabled = true;
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
    if (this.direct) this.direct = { ...this.direct, active: false };
    const built = this.built;
    if (!built) return;
    const points = built.animation.ffd.controlPoints;
    const changes: { index: number; delta: [number, number, number] }[] = [];
    for (let index = 0; index < points.length / 3; index++) {
      const delta: [number, number, number] = [0, 1, 2].map(
        (a) => points[3 * index + a]! - drag.startPoints[3 * index + a]!,
      ) as [number, number, number];
      if (delta.some((d) => d !== 0)) changes.push({ index, delta });
    }
    // The next show() evaluates the stored scene anew (also if the lab refuses the change).
    this.shownTime = Number.NaN;
    if (changes.length > 0) this.events.meshDragged(drag.vertex, changes);
    this.requestRender();
  }

  /** A click selects the control point under it (shift+click adds or removes it). */
  private onClick(event: PointerEvent): void {
    const index = this.pickControlPoint() ?? undefined;
    let next: number[];
    if (index === undefined) next = event.shiftKey ? this.selection : [];
    else if (event.shiftKey)
      next = this.selection.includes(index)
        ? this.selection.filter((i) => i !== index)
        : [...this.selection, index];
    else next = [index];
    this.events.selected(next);
  }

  /** The visible control point on the raycaster's ray (the spheres are drawn on top: the nearest). */
  private pickControlPoint(): number | null {
    const hit = this.stage.raycaster.intersectObjects(
      this.spheres.filter((s) => s.visible),
      false,
    )[0];
    return (hit?.object.userData.index as number | undefined) ?? null;
  }

  /**
   * The pointer moved with no button down: the control point under it is highlighted (what a
   * click would select; not while the pointer is on the gizmo's handles) and named in the
   * tooltip; the vertex of the mesh under it is explained (the Explain panel; the tooltip shows
   * its (s, t, u) when no control point is under the pointer).
   */
  private updateHover(event: PointerEvent): void {
    const built = this.built;
    if (!built) return;
    this.stage.raycaster.setFromCamera(this.stage.pointer(event), this.stage.camera);
    const onGizmo = this.stage.transform.axis !== null;
    const point = onGizmo ? null : this.pickControlPoint();
    this.setHoveredPoint(point);
    const vertex = this.pickVertex(event);
    this.pointedVertex = vertex;
    if (onGizmo)
      this.tooltip.hide(); // the arrows speak for themselves
    else if (point !== null) {
      this.tooltip.showControlPoint(
        `P${this.pointIndex(point).join("")}`,
        this.selection.includes(point),
        event.clientX,
        event.clientY,
      );
    } else if (vertex !== null) {
      // (s, t, u): the vertex's lattice coordinates in core's binding (computed once per mesh and lattice).
      const local = built.binding.local;
      this.tooltip.showVertex(
        vertex,
        [local[3 * vertex]!, local[3 * vertex + 1]!, local[3 * vertex + 2]!],
        event.clientX,
        event.clientY,
      );
    } else this.tooltip.hide();
    this.events.hovered(vertex);
    this.publishScreenPoints();
  }

  /** The pointer left the view or pressed (a gesture starts): no tooltip, no vertex under it. */
  private clearPointer(): void {
    this.tooltip.hide();
    if (this.pointedVertex === null) return;
    this.pointedVertex = null;
    this.publishScreenPoints();
  }

  private setHoveredPoint(index: number | null): void {
    if (index === this.hoveredPoint) return;
    this.hoveredPoint = index;
    this.canvas.classList.toggle("ffd-point-hover", index !== null);
    if (index === null) delete this.canvas.dataset.hoveredPoint;
    else this.canvas.dataset.hoveredPoint = String(index);
    if (!this.built || !this.shownScene) return;
    this.styleControlPoints(this.shownScene);
    this.requestRender();
  }

  /** The Explain panel's numbers for `vertex`: (s, t, u), the control points' weights. */
  vertexInfo(vertex: number): VertexInfo | null {
    const built = this.built;
    if (!built || vertex >= built.binding.count) return null;
    const { ffd } = built.animation;
    const raw = ffd.vertexWeights(built.binding, vertex);
    const { l, m, n } = built.animation.lattice;
    const weights: VertexInfo["weights"] = [];
    let weightSum = 0;
    for (let i = 0; i <= l; i++)
      for (let j = 0; j <= m; j++)
        for (let k = 0; k <= n; k++) {
          const weight = raw[ffd.index(i, j, k)]!;
          weightSum += weight;
          if (weight > 0) weights.push({ point: [i, j, k], weight });
        }
    weights.sort((a, b) => b.weight - a.weight);
    const p = this.positions;
    const local = built.binding.local;
    return {
      vertex,
      position: [p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!],
      local: [local[3 * vertex]!, local[3 * vertex + 1]!, local[3 * vertex + 2]!],
      weights,
      weightSum,
    };
  }

  /** [i, j, k] of a flat control-point index. */
  pointIndex(index: number): [number, number, number] {
    const { m, n } = this.built!.animation.lattice;
    return [Math.floor(index / ((n + 1) * (m + 1))), Math.floor(index / (n + 1)) % (m + 1), index % (n + 1)];
  }

  /** The deformed mesh as OBJ text (three's OBJExporter), without the fold-over colours. */
  exportObj(): string {
    this.settle();
    this.normalsPipeline.update(this.positions, true);
    return new OBJExporter().parse(this.exportMesh());
  }

  /** The deformed mesh as binary glTF (three's GLTFExporter). */
  async exportGlb(): Promise<ArrayBuffer> {
    this.settle();
    this.normalsPipeline.update(this.positions, true);
    const result = await new GLTFExporter().parseAsync(this.exportMesh(), { binary: true });
    return result as ArrayBuffer;
  }

  private exportMesh(): Mesh {
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(this.positions.slice(), 3));
    geometry.setAttribute("normal", new BufferAttribute(this.normals.slice(), 3));
    geometry.setIndex(new BufferAttribute(this.built!.mesh.indices.slice(), 1));
    const color = new Color(this.shownScene?.display.meshColor ?? "#8fb3d9");
    const mesh = new Mesh(geometry, new MeshStandardMaterial({ color }));
    mesh.name = this.shownScene?.title ?? "ffd";
    return mesh;
  }

  /**
   * Times core's deform on the teapot, the bunny and a 200k-vertex plane (planeMesh(4, 447)) in
   * the scene's lattice at `time`: the median of 5 runs after 2 warm-ups (binding excluded).
   */
  measure(
    scene: FfdScene,
    time: number,
  ): { mesh: "teapot" | "bunny" | "plane"; vertices: number; deformMs: number }[] {
    const cases: ["teapot" | "bunny" | "plane", () => TriangleMesh][] = [
      ["teapot", () => ffdMesh({ type: "builtin", name: "teapot", resolution: 48 })],
      ["bunny", () => ffdMesh({ type: "builtin", name: "bunny", resolution: 48 })],
      ["plane", () => planeMesh(4, 447)],
    ];
    return cases.map(([name, make]) => {
      const mesh = make();
      const animation = new LatticeAnimation(scene, mesh.positions);
      const binding = animation.ffd.bind(mesh.positions);
      animation.setTime(time);
      const out = new Float32Array(mesh.positions.length);
      const runs: number[] = [];
      for (let r = 0; r < 7; r++) {
        const started = performance.now();
        animation.ffd.deform(binding, out);
        if (r >= 2) runs.push(performance.now() - started);
      }
      runs.sort((a, b) => a - b);
      return { mesh: name, vertices: binding.count, deformMs: runs[2]! };
    });
  }

  /**
   * Frames for "Export animation…": the view's picture of `scene` at a time (its mesh, lattice,
   * lights and the camera as the user left it, at the export's aspect ratio), rendered by a
   * second WebGLRenderer at the export size, without the gizmo and the explained-vertex marker,
   * and copied onto the export canvas. The on-screen view follows the exported frames; the lab
   * shows its own time again after dispose().
   */
  frameRenderer(
    width: number,
    height: number,
  ): { draw(context: CanvasRenderingContext2D, scene: FfdScene, time: number): void; dispose(): void } {
    const canvas = document.createElement("canvas");
    canvas.width = width;
    canvas.height = height;
    const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    const camera = this.stage.camera.clone();
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    return {
      draw: (context, scene, time) => {
        this.exporting = true;
        // Exported frames show the lattice as the scene has it: no selection, no hover highlight.
        const hovered = this.hoveredPoint;
        this.hoveredPoint = null;
        try {
          this.show(scene, time, [], false, null);
        } finally {
          this.exporting = false;
          this.hoveredPoint = hovered;
        }
        if (!this.built) throw new Error(t("ffd:view.noMeshToDraw"));
        const helper = this.stage.transform.getHelper();
        const shown = [helper.visible, this.marker.visible] as const;
        helper.visible = false;
        this.marker.visible = false;
        renderer.render(this.stage.scene, camera);
        [helper.visible, this.marker.visible] = shown;
        context.drawImage(canvas, 0, 0, width, height);
      },
      dispose: () => {
        renderer.dispose();
        renderer.forceContextLoss();
      },
    };
  }

  /** The canvas as PNG. */
  png(): Promise<Blob> {
    this.renderNow();
    return new Promise((resolve, reject) =>
      this.canvas.toBlob(
        (blob) => (blob ? resolve(blob) : reject(new Error(t("ffd:view.noPng")))),
        "image/png",
      ),
    );
  }

  fit(): void {
    if (this.shownScene && this.built) this.frameCamera(this.shownScene);
    this.requestRender();
  }

  requestRender(): void {
    this.stage.requestRender();
  }

  renderNow(): void {
    this.stage.renderer.render(this.stage.scene, this.stage.camera);
    this.publishScreenPoints();
    this.publishGizmo();
  }

  /**
   * After a render, for tests and tools (data-gizmo): where the gizmo's arrows were drawn and
   * where the point it moves was drawn in the same frame (CSS px from the canvas's top left).
   * The gizmo follows its point while the lattice animates (playback, scrubbing).
   */
  private publishGizmo(): void {
    const gizmo = this.stage.gizmoPosition();
    const object = this.stage.transform.object;
    if (!gizmo || !object) {
      delete this.canvas.dataset.gizmo;
      return;
    }
    const rect = this.canvas.getBoundingClientRect();
    const toScreen = (v: Vector3) => {
      v.project(this.stage.camera);
      return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height];
    };
    this.canvas.dataset.gizmo = JSON.stringify({
      index: object.userData.index as number,
      gizmo: toScreen(gizmo),
      point: toScreen(object.getWorldPosition(new Vector3())),
    });
  }
}
