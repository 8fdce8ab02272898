import type { Scene } from "@animlab/core";
import type { SceneAnimation } from "@animlab/core/animation";
import type { ExportFrameSource } from "./animationEncoder.js";

/**
 * An animation the studio exports besides core's registry (sceneAnimations): one whose frames a
 * lab draws itself, as the FFD lab's WebGL view does. Same fields as core's SceneAnimation.
 */
export interface StudioAnimation extends Omit<SceneAnimation, "create"> {
  create(scene: Scene, settings: Parameters<SceneAnimation["create"]>[1]): ExportFrameSource;
}

type Provider = (scene: Scene) => readonly StudioAnimation[];

const providers = new Map<Scene["kind"], Provider>();

/** A lab offers its own animations of its kind of scene to "Export animation…". */
export function registerStudioAnimations(kind: Scene["kind"], provider: Provider): void {
  providers.set(kind, provider);
}

/** The animations a lab offers for `scene` (none for the kinds core's registry covers alone). */
export function studioAnimations(scene: Scene): readonly StudioAnimation[] {
  return providers.get(scene.kind)?.(scene) ?? [];
}
