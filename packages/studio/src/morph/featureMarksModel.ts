import { type MorphScene, parseSceneOfKind } from "@animlab/core";
import type { SceneModel } from "../state/sceneModel.js";
import { featureSplineProblem } from "./featureMarks.js";

/** The stand-in shown for a scene (shownMorphScene), one per scene object. */
const standIns = new WeakMap<MorphScene, MorphScene>();

/**
 * What the Morph lab draws for `scene`: the scene itself, or, when it asks for the
 * feature-spline method but its keyframes' feature points do not allow it yet
 * (featureSplineProblem), its keyframes alone: the same outlines and correspondence drawn with
 * the linear method and M = 1 (no in-betweens), no correspondence lines or vertex paths. The lab
 * says why beside it; nothing is morphed by another method in its place.
 */
export function shownMorphScene(scene: MorphScene): MorphScene {
  if (!featureSplineProblem(scene)) return scene;
  // The same stand-in object for the same scene, so that its built morph is cached by identity.
  let shown = standIns.get(scene);
  if (!shown) {
    shown = {
      ...scene,
      morph: { ...scene.morph, method: "linear", steps: 1 },
      display: { ...scene.display, showCorrespondence: false, showVertexPaths: false },
    };
    standIns.set(scene, shown);
  }
  return shown;
}

function asksFeatureSpline(candidate: unknown): boolean {
  if (typeof candidate !== "object" || candidate === null) return false;
  const morph = (candidate as { morph?: unknown }).morph;
  return (
    typeof morph === "object" && morph !== null && (morph as { method?: unknown }).method === "feature-spline"
  );
}

/**
 * The Morph lab's scene model over `inner` (morphSceneModel): a feature-spline scene whose
 * feature points are still being marked (none yet, too few, or unequal counts: core's build
 * would interpolate every point, or refuse) is accepted when core's schema accepts it and its
 * keyframes alone can be drawn (shownMorphScene), so that marking points one at a time is never
 * refused halfway; every other candidate goes to `inner` unchanged.
 */
export function featureMarksModel(inner: SceneModel<MorphScene>): SceneModel<MorphScene> {
  return {
    kind: "morph",
    parse(candidate, source) {
      if (!asksFeatureSpline(candidate)) return inner.parse(candidate, source);
      const scene = parseSceneOfKind(candidate, "morph", source);
      if (!featureSplineProblem(scene)) return inner.parse(candidate, source);
      // The keyframes must still make a picture: core builds the stand-in (its refusals are the scene's).
      inner.parse(shownMorphScene(scene), source);
      return scene;
    },
    fittedView: (scene) => inner.fittedView(shownMorphScene(scene)),
  };
}
