import type { MotionSample, MotionScene, SceneMotion } from "@animlab/core";
import type { StudioActions } from "../app/actions.js";
import { pathSceneOf } from "../motion/pathSceneOf.js";
import { MotionObjects } from "./motionObjects.js";
import { PathView3d } from "./pathView3d.js";

/**
 * The Motion lab's 3D view: the Path lab's 3D view (the same component: path, control points,
 * TransformControls, orbit camera) with the moving object and the markers in its overlay.
 */
export class MotionView3d {
  readonly path: PathView3d<MotionScene>;
  private readonly objects = new MotionObjects();

  constructor(actions: StudioActions<MotionScene>) {
    this.path = new PathView3d(actions);
    this.path.overlay.add(this.objects.group);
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
    this.objects.setScene(scene, built, this.path.radius);
  }

  /** Moves the object (every frame while playing). */
  place(sample: MotionSample): void {
    this.objects.place(sample);
    this.path.requestRender();
  }
}
