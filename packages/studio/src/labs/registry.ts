import { createFfdLab } from "./ffdLab.js";
import type { LabFactory } from "./labContext.js";
import { createMorphLab } from "./morphLab.js";
import { createMotionLab } from "./motionLab.js";
import { createPathLab } from "./pathLab.js";

/**
 * The studio's labs, in switcher order. A new lab (Morph, FFD) is one module exporting a
 * LabFactory, its kind in state/editableScene.ts, and a line here.
 */
export const LAB_FACTORIES: readonly LabFactory[] = [
  createPathLab,
  createMotionLab,
  createMorphLab,
  createFfdLab,
];
