import {
  determinantMat3,
  type FfdScene,
  type LatticeFrame,
  latticeFrameCentre,
  type Mat3,
  pointsCentre,
  transformLatticeFrame,
} from "@animlab/core";
import { selectionTransformChanges, withLatticeFrame, withShownLatticeChange } from "./ffdEdits.js";
import type { TransformTarget } from "./selectionTools.js";

/** What a transform session starts from: the scene and lattice shown when the gesture began. */
export interface SessionStart {
  target: TransformTarget;
  scene: FfdScene;
  time: number;
  /** The undeformed mesh positions (the lattice's fit and the stored offsets are relative to them). */
  rest: ArrayLike<number>;
  /** The shown control points (flat xyz, after the deformers) and the selected ones (flat indices). */
  points: ArrayLike<number>;
  indices: readonly number[];
  /** [i, j, k] of a flat control-point index. */
  pointIndex(index: number): readonly [number, number, number];
  /** The lattice's box as shown. */
  frame: LatticeFrame;
}

/**
 * One move, rotation, scale (or shear) of the selection or of the lattice box about its centre,
 * from the start of a gesture (G/R/S or a gizmo drag) to its end: `sceneFor` is the scene the
 * map X ↦ c + L (X − c) + d makes of the starting scene (shown live as a preview, stored on
 * confirm through the lab's edit), so what the view previews is what the file gets.
 * - points: the selected control points of the shown lattice mapped about their centroid,
 *   stored by the lab's rule (withShownLatticeChange: at a keyframe, into a new key between
 *   keys, solved through the deformers);
 * - frame: the box X0, S, T, U mapped about its centre X0 + (S + T + U)/2, the deformed lattice
 *   carried with it (withLatticeFrame).
 */
export class TransformSession {
  readonly centre: [number, number, number];

  constructor(readonly start: SessionStart) {
    this.centre =
      start.target === "frame" ? latticeFrameCentre(start.frame) : pointsCentre(start.points, start.indices);
  }

  /**
   * The starting scene under the map (linear part `linear`, then `translation`), or null when the
   * map flattens the box (|det L| below 1e-9: a lattice must span space).
   */
  sceneFor(linear: Mat3, translation: readonly [number, number, number]): FfdScene | null {
    return this.applied(this.start.scene, linear, translation);
  }

  /** The same map applied to `scene` (the lab's scene when the edit is stored). */
  applied(scene: FfdScene, linear: Mat3, translation: readonly [number, number, number]): FfdScene | null {
    const { start } = this;
    if (start.target === "frame") {
      if (!(Math.abs(determinantMat3(linear)) > 1e-9)) return null;
      const frame = transformLatticeFrame(start.frame, this.centre, linear, translation);
      return withLatticeFrame(scene, start.rest, frame, linear);
    }
    const changes = selectionTransformChanges(
      start.points,
      start.indices,
      (index) => start.pointIndex(index),
      this.centre,
      linear,
      translation,
    );
    if (changes.length === 0) return scene;
    return withShownLatticeChange(scene, start.rest, start.time, changes);
  }
}
