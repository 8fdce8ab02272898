import type { FfdScene, LatticeFrame } from "@animlab/core";
import { t } from "../i18n/index.js";
import { el } from "../ui/dom.js";
import { ThreeStage } from "../view3d/threeStage.js";
import { buildKeys, builtFor, rebuild } from "./ffdBuild.js";
import { DeformStep } from "./ffdDeformStep.js";
import { DirectDragging } from "./ffdDirectDrag.js";
import { latticeFrameOf, withLatticeFrame } from "./ffdEdits.js";
import {
  canvasPng,
  type ExportedMesh,
  type FrameRenderer,
  frameRenderer,
  glbBytes,
  objText,
} from "./ffdExports.js";
import { FoldOver } from "./ffdFoldOver.js";
import { GizmoDragging } from "./ffdGizmoDrag.js";
import { PointerHover } from "./ffdHover.js";
import { type MeasuredMesh, measureDeform } from "./ffdMeasure.js";
import { clickedSelection, pickControlPoint } from "./ffdPicking.js";
import { FfdSceneGraph } from "./ffdSceneGraph.js";
import { ffdTestHooks, publishGizmo, publishScreenPoints } from "./ffdTestHooks.js";
import { latticePointIndex, vertexInfo } from "./ffdVertexInfo.js";
import { FfdViewState } from "./ffdViewState.js";
import type { DeformStats, FfdViewEvents, VertexInfo } from "./ffdViewTypes.js";
import { SelectionGestures } from "./selectionGestures.js";
import type { FfdSelectionTools, FfdToolsView } from "./selectionTools.js";

export type {
  DeformStats,
  DirectDragState,
  FfdTestHooks,
  FfdViewEvents,
  VertexInfo,
} from "./ffdViewTypes.js";

/**
 * The FFD lab's three.js view: the lit mesh, deformed by core's FreeFormDeformation, inside its
 * lattice (control points as spheres drawn on top, edges between neighbours). Click a sphere to
 * select it (shift+click adds), drag it with TransformControls: during the drag the mesh follows
 * through core's incremental applyControlPointMove on the binding computed once per mesh and
 * lattice; on release the lab stores the move in the scene (one undo step). In direct-
 * manipulation mode (or with Alt) a press on the mesh picks the vertex under the cursor and
 * the drag moves it in the plane facing the camera: core's directManipulation (ΔP = B⁺ΔX,
 * Hsu, Hughes, Kaufman 1992) changes the lattice live, and the release stores the change.
 *
 * This class only composes the view's parts, which share one FfdViewState: the scene graph
 * (ffdSceneGraph.ts), what a scene builds (ffdBuild.ts), the deformation step with its worker
 * pipelines and the fold-over test (ffdDeformStep.ts, ffdFoldOver.ts), picking and hover
 * (ffdPicking.ts, ffdHover.ts), the gizmo and direct drags (ffdGizmoDrag.ts, ffdDirectDrag.ts),
 * the Explain panel's numbers (ffdVertexInfo.ts), exports (ffdExports.ts), the benchmark
 * (ffdMeasure.ts) and what tests and tools read on the canvas (ffdTestHooks.ts: ffdTestHooks,
 * data-control-points, data-direct-drag, data-lattice, data-normals-pending, data-gizmo), and
 * the selection gestures (selectionGestures.ts: box select, G/R/S, the gizmo on the centre of
 * the selection or of the lattice box), which show their scene as a preview until stored.
 */
export class FfdView implements FfdToolsView {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly state = new FfdViewState();
  private readonly stage: ThreeStage;
  private readonly graph: FfdSceneGraph;
  private readonly step: DeformStep;
  private readonly gizmo: GizmoDragging;
  private readonly hover: PointerHover;
  private readonly gestures: SelectionGestures;
  /** What the lab last asked to show (a gesture's preview is shown instead while it lasts). */
  private asked: {
    scene: FfdScene;
    time: number;
    selection: readonly number[];
    marked: number | null;
  } | null = null;
  private preview: FfdScene | null = null;

  constructor(private readonly events: FfdViewEvents) {
    this.canvas = el("canvas", {
      testId: "ffd-canvas",
      attrs: { "aria-label": t("ffd:view.ariaLabel") },
    });
    // How to use the view is the lab's hint line (labs/ffdLab.ts), not an overlay that repeats it.
    this.element = el("div", { className: "path-view-3d ffd-view", testId: "ffd-view" }, [this.canvas]);
    this.stage = new ThreeStage(this.canvas, this.element, {
      render: () => this.renderNow(),
      dragging: (dragging) => {
        if (!this.gestures.pivotDragging(dragging)) this.gizmo.dragging(dragging);
      },
      objectChange: () => {
        if (!this.gestures.pivotChanged()) this.gizmo.objectChanged();
      },
      click: (event) => this.onClick(event),
    });
    this.graph = new FfdSceneGraph(this.stage);
    this.step = new DeformStep(this.state, this.graph, new FoldOver(), this.canvas, {
      redrawn: () => events.redrawn(),
      requestRender: () => this.requestRender(),
    });
    const latticeMoved = (scene: FfdScene) => this.syncLattice(scene);
    this.gizmo = new GizmoDragging(this.state, this.stage, this.graph, this.step, {
      moved: (indices, delta) => events.moved(indices, delta),
      latticeMoved: (scene) => {
        latticeMoved(scene);
        this.requestRender();
      },
    });
    new DirectDragging(this.state, this.stage, this.canvas, this.graph, this.step, events, {
      latticeMoved,
      requestRender: () => this.requestRender(),
    });
    this.hover = new PointerHover(this.state, this.stage, this.canvas, this.element, this.graph, events, {
      hoveredPointChanged: () => {
        this.styleControlPoints(this.state.shownScene!);
        this.requestRender();
      },
      pointerMoved: () => this.publishScreenPoints(),
    });
    this.gestures = new SelectionGestures(this.state, this.stage, this.canvas, this.element, {
      preview: (scene) => this.setPreview(scene),
      selected: (indices) => events.selected(indices),
      moved: (indices, delta) => events.moved(indices, delta),
      screenPoints: () => this.screenPoints(),
    });
    Object.defineProperty(this.canvas, "ffdTestHooks", {
      value: ffdTestHooks(
        this.state,
        () => this.graph.positions,
        () => this.step.busy,
      ),
    });
  }

  /** The last deformation step's figures (null before the first). */
  get stats(): DeformStats | null {
    return this.state.stats;
  }

  /** The undeformed mesh positions (for the lab's edits, which fit the lattice to them). */
  get restPositions(): Float32Array {
    return this.state.built?.mesh.positions ?? new Float32Array(0);
  }

  get dragging(): boolean {
    return this.state.dragging;
  }

  /** Drag mode: true drags points of the mesh (direct manipulation), false control points. */
  setDirectMode(on: boolean): void {
    this.state.directMode = on;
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
    if (!this.state.exporting) this.asked = { scene, time, selection, marked };
    this.showScene(this.preview ?? scene, time, selection, refit, marked);
  }

  /**
   * The selection and placement tools (the lab's: their target, the gizmo's mode and the edit
   * that stores rotations, scales and box placements); the view redraws when they change.
   */
  connectTools(tools: FfdSelectionTools): void {
    this.gestures.tools = tools;
    tools.view = this;
    tools.changed.on(() => {
      if (this.state.shownScene) this.syncLattice(this.state.shownScene);
      this.requestRender();
    });
  }

  /** `scene`'s lattice box: its frame, or the box fitted around the shown mesh (ffdEdits' latticeFrameOf). */
  frameOf(scene: FfdScene): LatticeFrame | null {
    if (scene.lattice.frame) return scene.lattice.frame;
    return this.state.built ? latticeFrameOf(scene, this.restPositions) : null;
  }

  /** `scene` with its box at `frame`, the deformed lattice carried with it (ffdEdits' withLatticeFrame). */
  placeFrame(scene: FfdScene, frame: LatticeFrame): FfdScene {
    return withLatticeFrame(scene, this.restPositions, frame);
  }

  /** Shows a gesture's scene instead of the lab's (null: the lab's scene again, as it was). */
  private setPreview(scene: FfdScene | null): void {
    this.preview = scene;
    const asked = this.asked;
    if (asked) this.showScene(scene ?? asked.scene, asked.time, asked.selection, false, asked.marked);
  }

  private showScene(
    scene: FfdScene,
    time: number,
    selection: readonly number[],
    refit: boolean,
    marked: number | null,
  ): void {
    const { state } = this;
    const rebuilt = this.ensure(scene);
    if (!state.built) return;
    if (rebuilt.mesh || rebuilt.lattice) this.gestures.tools?.rebuilt.emit();
    state.selection.set(selection);
    state.marked = marked;
    if (rebuilt.lattice || scene !== state.shownScene || time !== state.shownTime) {
      if (!state.dragging) this.step.deformAll(scene, time);
    }
    if (rebuilt.mesh) state.direct = null;
    if (rebuilt.mesh || refit) this.graph.frameCamera(state.built.animation.lattice, scene.display.camera);
    state.shownScene = scene;
    state.shownTime = time;
    this.syncLattice(scene);
    this.requestRender();
  }

  /** The mesh, animation and binding of `scene` (ffdBuild.ts); a new mesh or lattice is set up. */
  private ensure(scene: FfdScene): { mesh: boolean; lattice: boolean } {
    const { state } = this;
    const keys = buildKeys(scene);
    if (builtFor(state.built, scene, keys)) return { mesh: false, lattice: false };
    try {
      const next = rebuild(state.built, scene, keys);
      state.built = next.built;
      if (next.mesh) this.setMesh();
      if (next.lattice) {
        this.buildLattice();
        this.step.setBinding(next.built);
      }
      return { mesh: next.mesh, lattice: next.lattice };
    } catch (error) {
      this.events.error(error instanceof Error ? error.message : String(error));
      return { mesh: false, lattice: false };
    }
  }

  /** A new mesh: its geometry, normals and fold-over flags; no gizmo, no pointer, no figures yet. */
  private setMesh(): void {
    const built = this.state.built!;
    this.graph.setMesh(built.mesh);
    this.step.setMesh(built);
    this.stage.transform.detach();
    this.hover.clear();
    this.state.stats = null;
  }

  /** A new lattice: its spheres and edges, no gizmo and no hovered point. */
  private buildLattice(): void {
    this.graph.removeLattice();
    // The pivot (the centre of the selection or the box) outlives a new lattice: a box drag rebuilds it.
    if (this.stage.transform.object !== this.gestures.pivot) this.stage.transform.detach();
    this.hover.setHoveredPoint(null);
    this.graph.buildLattice(this.state.built!.animation);
  }

  /** Spheres and edges at the current control points; selection and hover colours; the gizmo. */
  private syncLattice(scene: FfdScene): void {
    const { state, stage } = this;
    const built = state.built!;
    this.graph.placeLattice(built.animation.ffd.controlPoints, scene.display, state.gizmoDrag?.indices ?? []);
    this.styleControlPoints(scene);
    const primary = state.selection.primary;
    const pivot = this.gestures.pivotWanted();
    const target = pivot ? this.gestures.pivot : primary === null ? undefined : this.graph.spheres[primary];
    if (target && scene.display.showLattice) {
      if (pivot) this.gestures.placePivot();
      stage.transform.setMode(pivot ? (this.gestures.tools?.gizmoMode ?? "translate") : "translate");
      if (stage.transform.object !== target) stage.transform.attach(target);
    } else if (stage.transform.object) stage.transform.detach();
    this.graph.placeMarker(state.marked, built.binding.count);
    const { origin, s, t, u } = built.animation.lattice;
    this.canvas.dataset.lattice = JSON.stringify({ origin, s, t, u });
    this.publishScreenPoints();
  }

  private styleControlPoints(scene: FfdScene): void {
    this.graph.styleControlPoints(
      scene.display.latticeColor,
      this.state.selection.indices,
      this.state.hoveredPoint,
    );
  }

  /** A click selects the control point under it (shift+click adds or removes it). */
  private onClick(event: PointerEvent): void {
    if (this.gestures.busy) return;
    const index = pickControlPoint(this.stage, this.graph.spheres);
    this.events.selected(clickedSelection(this.state.selection.indices, index, event.shiftKey));
  }

  /** The control points' canvas positions (CSS px), null where the lattice is hidden. */
  private screenPoints(): (readonly [number, number] | null)[] {
    const rect = this.canvas.getBoundingClientRect();
    return this.graph.spheres.map((sphere) => {
      if (!sphere.visible) return null;
      const v = sphere.position.clone().project(this.stage.camera);
      return [((v.x + 1) / 2) * rect.width, ((1 - v.y) / 2) * rect.height] as const;
    });
  }

  /** The Explain panel's numbers for `vertex`: (s, t, u), the control points' weights. */
  vertexInfo(vertex: number): VertexInfo | null {
    return vertexInfo(this.state.built, this.graph.positions, vertex);
  }

  /** [i, j, k] of a flat control-point index. */
  pointIndex(index: number): [number, number, number] {
    return latticePointIndex(this.state.built!.animation.lattice, index);
  }

  /** The shown mesh, complete (a split step still out is finished now), with its normals. */
  private exportedMesh(): ExportedMesh {
    this.step.settle();
    this.step.normals.update(this.graph.positions, true);
    return {
      positions: this.graph.positions,
      normals: this.graph.normals,
      indices: this.state.built!.mesh.indices,
      scene: this.state.shownScene,
    };
  }

  /** The deformed mesh as OBJ text (three's OBJExporter), without the fold-over colours. */
  exportObj(): string {
    return objText(this.exportedMesh());
  }

  /** The deformed mesh as binary glTF (three's GLTFExporter). */
  exportGlb(): Promise<ArrayBuffer> {
    return glbBytes(this.exportedMesh());
  }

  /** "Measure deform": core's deform timed on the teapot, the bunny and a 200k-vertex plane (ffdMeasure.ts). */
  measure(scene: FfdScene, time: number): { mesh: MeasuredMesh; vertices: number; deformMs: number }[] {
    return measureDeform(scene, time);
  }

  /**
   * Frames for "Export animation…": the view's picture of `scene` at a time, at the export's
   * size (ffdExports.ts), without selection, hover highlight, gizmo and explained-vertex marker.
   * The on-screen view follows the exported frames; the lab shows its own time again after
   * dispose().
   */
  frameRenderer(width: number, height: number): FrameRenderer {
    return frameRenderer(this.stage, this.graph.marker, width, height, (scene, time) => {
      const { state } = this;
      state.exporting = true;
      // Exported frames show the lattice as the scene has it: no selection, no hover highlight.
      const hovered = state.hoveredPoint;
      state.hoveredPoint = null;
      try {
        this.show(scene, time, [], false, null);
      } finally {
        state.exporting = false;
        state.hoveredPoint = hovered;
      }
      if (!state.built) throw new Error(t("ffd:view.noMeshToDraw"));
    });
  }

  /** The canvas as PNG. */
  png(): Promise<Blob> {
    this.renderNow();
    return canvasPng(this.canvas);
  }

  fit(): void {
    const { shownScene, built } = this.state;
    if (shownScene && built) this.graph.frameCamera(built.animation.lattice, shownScene.display.camera);
    this.requestRender();
  }

  requestRender(): void {
    this.stage.requestRender();
  }

  renderNow(): void {
    this.stage.renderer.render(this.stage.scene, this.stage.camera);
    this.publishScreenPoints();
    publishGizmo(this.canvas, this.stage);
  }

  private publishScreenPoints(): void {
    publishScreenPoints(
      this.canvas,
      this.stage,
      this.graph.spheres,
      () => this.graph.positions,
      this.state,
      this.step.normals.waiting,
    );
  }
}
