import type { MotionScene, PathScene, Scene } from "@animlab/core";

/**
 * The kinds of scene the studio has a lab for, in the order the labs are listed. A lab is named
 * after the kind of scene it opens; core may know kinds no lab opens yet.
 */
export const LAB_KINDS = ["path", "motion", "morph", "ffd"] as const satisfies readonly Scene["kind"][];

export type LabKind = (typeof LAB_KINDS)[number];

export function isLabKind(kind: string): kind is LabKind {
  return (LAB_KINDS as readonly string[]).includes(kind);
}

/** The scene of kind `K`. */
export type SceneOf<K extends Scene["kind"]> = Extract<Scene, { kind: K }>;

/**
 * The scenes that carry a path, which the Path lab's editor components (2D view, parameter
 * panel, 3D view) edit: a path scene, and a motion scene's path. A later lab whose scenes
 * have no path uses its own editor.
 */
export type EditableScene = PathScene | MotionScene;
