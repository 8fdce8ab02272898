/**
 * The English texts core's drawings write (motionSceneDrawing's legend): the `coreTexts` part of
 * the `studio` namespace (en/studio.ts), in a module of its own so that render/coreTexts.ts can
 * look the English up without loading the rest of the English catalog in a 简体中文 studio.
 */
import { courseTerms } from "@animlab/core";

export const studioCoreTexts = {
  uniformMarkers: "equal steps of u (naive)",
  arcLengthMarkers: `the object at equal time steps (${courseTerms.arcLength.en})`,
};
