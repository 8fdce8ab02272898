import type { FfdScene, LatticeFrame } from "@animlab/core";
import { Emitter } from "../state/emitter.js";
import type { ProposeOptions } from "../state/sceneStore.js";

/** How the FFD view's tools store what they make: the lab's edit (editScene: validated by core, one undo step). */
export interface FfdEditHost {
  /** One scene edit; `mergeKey` merges a typed entry's edits into one undo step (closeGroup ends it). */
  edit(what: string, make: (scene: FfdScene) => FfdScene, options?: ProposeOptions): boolean;
  closeGroup(): void;
}

/** What G, R, S and the gizmo act on: the selected control points, or the lattice's box (its frame X0, S, T, U). */
export type TransformTarget = "points" | "frame";

/** The gizmo's mode for the selection or the box (TransformControls' translate, rotate, scale). */
export type GizmoMode = "translate" | "rotate" | "scale";

/** What the connected FFD view tells the tools (ffdView.ts). */
export interface FfdToolsView {
  /** `scene`'s lattice box: its explicit frame, or the box fitted around the shown mesh (null before one is shown). */
  frameOf(scene: FfdScene): LatticeFrame | null;
  /** `scene` with its lattice box placed at `frame`, the deformed lattice carried with it (withLatticeFrame). */
  placeFrame(scene: FfdScene, frame: LatticeFrame): FfdScene;
}

/**
 * The FFD lab's selection and placement tools, shared by the 3D view (box select, G/R/S, the
 * gizmo's modes) and the Parameters panel (the Lattice frame fields, the target and gizmo
 * menus): what the tools act on, the gizmo's mode, and the lab's edit through which the view's
 * rotations, scales and box placements are stored. The lab makes one and hands it to both
 * (FfdView.connectTools, FfdSettingsPanel's third argument).
 */
export class FfdSelectionTools {
  target: TransformTarget = "points";
  gizmoMode: GizmoMode = "translate";
  /** The target or the gizmo mode changed. */
  readonly changed = new Emitter<void>();
  /** The view built a new mesh or lattice (a fitted box can be said now). */
  readonly rebuilt = new Emitter<void>();
  /** The view once it is loaded. */
  view: FfdToolsView | null = null;

  constructor(readonly host: FfdEditHost) {}

  setTarget(target: TransformTarget): void {
    if (target === this.target) return;
    this.target = target;
    this.changed.emit();
  }

  setGizmoMode(mode: GizmoMode): void {
    if (mode === this.gizmoMode) return;
    this.gizmoMode = mode;
    this.changed.emit();
  }
}
