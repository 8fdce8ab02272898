import { parseScene, type Scene } from "@animlab/core";
import { isLabKind, LAB_KINDS, type LabKind } from "./state/editableScene.js";

/** The example scenes of the repository (examples/*.json), bundled into the studio. */
export interface Example {
  /** The file name without `.json`, e.g. `path-reference`. */
  id: string;
  title: string;
  /** The lab that opens it (the scene's kind). */
  kind: LabKind;
  scene: Scene;
}

/** The example each lab opens on when nothing was autosaved. */
export const DEFAULT_EXAMPLE_IDS: Readonly<Record<LabKind, string>> = {
  path: "path-reference",
  motion: "motion-car-road",
  ffd: "ffd-twisting-rod",
  morph: "morph-pencil-flipped",
};

const files = import.meta.glob<unknown>("../../../examples/*.json", { eager: true, import: "default" });

/**
 * Every example a lab opens, validated by core; an example that fails validation is reported,
 * not hidden (examples of kinds no lab opens yet are left out). Sorted by lab, each lab's default example first, then by file name.
 */
export function loadExamples(): { examples: Example[]; errors: string[] } {
  const examples: Example[] = [];
  const errors: string[] = [];
  for (const [path, json] of Object.entries(files)) {
    const id = path.slice(path.lastIndexOf("/") + 1).replace(/\.json$/, "");
    try {
      const scene = parseScene(json, `${id}.json`);
      if (isLabKind(scene.kind)) examples.push({ id, title: scene.title, kind: scene.kind, scene });
    } catch (error) {
      errors.push(error instanceof Error ? error.message : String(error));
    }
  }
  const rank = (example: Example) => LAB_KINDS.indexOf(example.kind);
  examples.sort(
    (a, b) =>
      rank(a) - rank(b) ||
      Number(b.id === DEFAULT_EXAMPLE_IDS[b.kind]) - Number(a.id === DEFAULT_EXAMPLE_IDS[a.kind]) ||
      a.id.localeCompare(b.id),
  );
  return { examples, errors };
}

/** The default example of a lab, or its first one. */
export function defaultExample(examples: readonly Example[], kind: LabKind): Example | undefined {
  return examples.find((e) => e.id === DEFAULT_EXAMPLE_IDS[kind]) ?? examples.find((e) => e.kind === kind);
}
