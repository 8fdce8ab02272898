import type { MotionScene, SceneMotion } from "@animlab/core";
import type { PathActions } from "../app/pathActions.js";
import { objectMeshStore } from "../motion/objectMesh.js";
import { pathSceneOf } from "../motion/pathSceneOf.js";
import { MotionObjects } from "./motionObjects.js";
import { PathView3d } from "./pathView3d.js";

/**
 * The Motion lab's 3D view: the Path lab's 3D view (the same component: path, control points,
 * TransformControls, orbit camera) with the moving objects (the first one, the user's mesh in
 * its place when one is chosen, and the followers) and the markers in its overlay. The view's
 * element carries where each object was placed last, as JSON in `data-objects` (kind, offset,
 * size, position: core's sample, for tests and tools).
 */
export class MotionView3d {
  readonly path: PathView3d<MotionScene>;
  private readonly objects = new MotionObjects();
  private shown: { scene: MotionScene; built: SceneMotion } | null = null;
  private time = 0;
  private readonly mesh = objectMeshStore;

  constructor(actions: PathActions<MotionScene>) {
    this.path = new PathView3d(actions);
    this.path.overlay.add(this.objects.group);
    // A mesh chosen (or restored from an earlier visit) replaces the first object at once.
    this.mesh.changed.on(() => {
      const shown = this.shown;
      if (!shown) return;
      this.objects.setScene(shown.scene, shown.built, this.path.radius, this.mesh.mesh);
      this.place(shown.built, this.time);
    });
    void this.mesh.restore();
  }

  get element(): HTMLElement {
    return this.path.element;
  }

  /** Shows the scene (after every change of it); frames the camera when `refit`. */
  update(
    scene: MotionScene,
    built: SceneMotion,
    selected: number | null,
    hoverSegment: number | null,
    refit: boolean,
  ): void {
    this.path.update(pathSceneOf(scene), selected, hoverSegment, refit);
    this.objects.setScene(scene, built, this.path.radius, this.mesh.mesh);
    this.shown = { scene, built };
  }

  /** Moves the objects to `time` seconds (every frame while playing). */
  place(built: SceneMotion, time: number): void {
    this.time = time;
    const placed = this.objects.place(built.motion, time);
    this.element.dataset.objects = JSON.stringify(placed);
    this.path.requestRender();
  }
}
