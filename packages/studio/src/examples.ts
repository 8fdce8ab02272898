import { parseScene, type Scene } from "@animlab/core";
import { t } from "./i18n/index.js";
import type { examples as englishExamples } from "./i18n/locales/en/examples.js";
import { isLabKind, LAB_KINDS, type LabKind } from "./state/editableScene.js";

/** The example scenes of the repository (examples/*.json), bundled into the studio. */
export interface Example {
  /** The file name without `.json`, e.g. `path-reference`. */
  id: string;
  /** Its title in the studio's language (exampleTitle), as the Examples menu and messages show it. */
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

/** The ids the `examples` catalog names (test/i18nExamples.test.ts: every example file has one). */
type CataloguedExampleId = keyof typeof englishExamples.titles;

/**
 * An example's title in the studio's language: `examples:titles.<id>` (issue 13: a 简体中文
 * studio names the examples in Chinese), else the file's own `title` for an example the catalog
 * does not name yet.
 */
export function exampleTitle(id: string, fileTitle: string): string {
  return t(`examples:titles.${id as CataloguedExampleId}`, { defaultValue: fileTitle });
}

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
      if (isLabKind(scene.kind))
        examples.push({ id, title: exampleTitle(id, scene.title), kind: scene.kind, scene });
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
