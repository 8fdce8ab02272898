import type { FfdBinding, FfdScene, LatticeAnimation, TriangleMesh } from "@animlab/core";
import type { Plane, Vector3 } from "three";
import { FfdSelection } from "../state/ffdSelection.js";
import type { DeformStats, DirectDragState } from "./ffdViewTypes.js";

/** The mesh, its lattice animation and binding the view shows (ffdBuild.ts rebuilds them when they change). */
export interface Built {
  meshKey: string;
  bindKey: string;
  mesh: TriangleMesh;
  animationOf: FfdScene["animation"] | null;
  animation: LatticeAnimation;
  binding: FfdBinding;
}

/** A drag of control points with the gizmo (TransformControls): where it started, where it was last. */
export interface GizmoDrag {
  start: Vector3;
  last: Vector3;
  indices: number[];
}

/** A press on the mesh in direct-manipulation mode (Hsu, Hughes, Kaufman 1992). */
export interface MeshDrag {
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

/**
 * What the FFD view's parts share (ffdView.ts composes them): the built mesh and binding, the
 * scene and time shown, the selection and what the pointer is over, the gestures in progress,
 * whether an exported frame is being drawn, and the last step's figures.
 */
export class FfdViewState {
  built: Built | null = null;
  shownScene: FfdScene | null = null;
  shownTime = Number.NaN;
  /** The selected control points (the lab's selection, state/ffdSelection.ts). */
  readonly selection = new FfdSelection();
  /** The control point under the pointer (highlighted before a click picks it), or null. */
  hoveredPoint: number | null = null;
  /** The vertex of the mesh under the pointer now (null off the mesh), shown in the tooltip. */
  pointedVertex: number | null = null;
  /** The vertex the Explain panel explains, marked by a small dark sphere. */
  marked: number | null = null;
  gizmoDrag: GizmoDrag | null = null;
  meshDrag: MeshDrag | null = null;
  direct: DirectDragState | null = null;
  /** True during a G/R/S gesture or a box select (selectionGestures.ts): presses are theirs. */
  gesturing = false;
  /** Drag mode: false = control points with the gizmo, true = points of the mesh (also Alt+drag). */
  directMode = false;
  /** While an exported frame is drawn: every part of the step runs now (the frame must be complete). */
  exporting = false;
  stats: DeformStats | null = null;

  /** True while control points or a point of the mesh are being dragged. */
  get dragging(): boolean {
    return this.gizmoDrag !== null || this.meshDrag !== null;
  }
}
