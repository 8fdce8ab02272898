import type { MotionScene, PathScene } from "@animlab/core";

const views = new WeakMap<MotionScene, PathScene>();

/**
 * A motion scene's path as a path scene (title, path and display: the same view of it that
 * core's motionSceneDrawing draws the path from), for the Path lab's components that read a
 * path scene (the 3D path objects, the Explain panel). One object per scene, so their per-scene
 * caches work.
 */
export function pathSceneOf(scene: MotionScene): PathScene {
  let view = views.get(scene);
  if (!view) {
    view = {
      version: scene.version,
      kind: "path",
      title: scene.title,
      path: scene.path,
      display: scene.display,
    };
    views.set(scene, view);
  }
  return view;
}
