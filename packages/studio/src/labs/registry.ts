import type { Namespace } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import type { LabFactory } from "./labContext.js";

/**
 * One lab of the studio as the shell knows it before the lab is built: its kind (the switcher's
 * name, summary and icon come from the shell catalog, `labs.<kind>.*`) and how to fetch its code.
 */
export interface LabEntry {
  readonly kind: LabKind;
  /**
   * The catalog namespaces the lab's code uses beyond i18n's START_NAMESPACES, fetched before
   * its module is evaluated (so its module-level code may call `t` too); checked by
   * test/labNamespaces.test.ts.
   */
  readonly namespaces: readonly Namespace[];
  /** Fetches the lab's module (a chunk of its own, with its CSS) and gives its factory. */
  readonly load: () => Promise<LabFactory>;
}

/**
 * The studio's labs, in switcher order. Each lab's code is a dynamic import and its messages
 * are namespaces of their own, so a first visit fetches the shell and the opened lab only (issue 17: the load budget,
 * e2e/load-budget.spec.ts); the other labs are fetched and built when first opened
 * (labs/labSet.ts). A new lab is one module exporting a LabFactory, its kind in
 * state/editableScene.ts, and a line here.
 */
export const LAB_ENTRIES: readonly LabEntry[] = [
  {
    kind: "path",
    namespaces: ["path"],
    load: async () => (await import("./pathLab.js")).createPathLab,
  },
  {
    kind: "motion",
    namespaces: ["motion", "motionKeys", "path", "explain"],
    load: async () => (await import("./motionLab.js")).createMotionLab,
  },
  {
    kind: "morph",
    namespaces: ["morph", "morphDraw", "morphStyle", "motion", "motionKeys", "explain"],
    load: async () => (await import("./morphLab.js")).createMorphLab,
  },
  {
    kind: "ffd",
    namespaces: ["ffd", "ffdGpu", "path"],
    load: async () => (await import("./ffdLab.js")).createFfdLab,
  },
];
