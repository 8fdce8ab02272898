import type { Scene, ViewTransform } from "@animlab/core";

/**
 * What the studio needs to know about one kind of scene: how core validates it and how its
 * picture is framed. Each lab supplies one; the store, autosave and file opening use it.
 */
export interface SceneModel<S extends Scene> {
  readonly kind: S["kind"];
  /**
   * Validates a candidate with core and applies defaults. Throws core's SceneValidationError,
   * whose message names the JSON path and the value, when the candidate is not acceptable.
   */
  parse(candidate: unknown, source?: string): S;
  /** The 2D view that fits the whole scene into its picture (core's fit). */
  fittedView(scene: S): ViewTransform;
}
