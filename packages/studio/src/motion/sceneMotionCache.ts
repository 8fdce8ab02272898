import { buildSceneMotion, type MotionScene, type SceneMotion } from "@animlab/core";

/**
 * core's buildSceneMotion (path curve, arc-length parameterization, motion) for the latest
 * scene only: validation, the 2D drawing, the 3D view, the plots and the numbers of one scene
 * share one build. Scenes are immutable, so identity is the cache key.
 *
 * The previous build's arc-length parameterization is handed to core, which may update it in
 * place for the next curve (only the segments that changed); that is why a single entry is
 * kept and an older build is never reused.
 */
export class SceneMotionCache {
  private last: { scene: MotionScene; built: SceneMotion } | null = null;

  get(scene: MotionScene): SceneMotion {
    if (this.last?.scene === scene) return this.last.built;
    const previous = this.last?.built.arc;
    this.last = null; // a build that throws leaves nothing half-made behind
    const built = buildSceneMotion(scene, previous);
    this.last = { scene, built };
    return built;
  }
}
