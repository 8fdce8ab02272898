import { parseScene, type Scene } from "@animlab/core";
import { t } from "./i18n/index.js";
import type { examples as englishExamples } from "./i18n/locales/en/examples.js";
import { isLabKind, LAB_KINDS, type LabKind } from "./state/editableScene.js";

/**
 * An example scene of the repository (examples/*.json), bundled into the studio. Its lab is named
 * by its file name (`path-…`, `motion-…`, `morph-…`, `ffd-…`; test/examples.test.ts checks that
 * each file's kind agrees), so the Examples menu is listed without reading the files: the scenes
 * are fetched when opened (issue 17: a first visit fetches its lab's default example only, not
 * the 26 files' 11 kB).
 */
export interface Example {
  /** The file name without `.json`, e.g. `path-reference`. */
  id: string;
  /** Its title in the studio's language (exampleTitle), as the Examples menu and messages show it. */
  title: string;
  /** The lab that opens it (the scene's kind). */
  kind: LabKind;
  /** The scene, validated by core (a refusal names the file and the field). */
  load(): Promise<Scene>;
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

const files = import.meta.glob<unknown>("../../../examples/*.json", { import: "default" });
/** The labs' default examples (DEFAULT_EXAMPLE_IDS), in the first chunk: a first visit opens one. */
const defaultFiles = import.meta.glob<unknown>(
  [
    "../../../examples/path-reference.json",
    "../../../examples/motion-car-road.json",
    "../../../examples/ffd-twisting-rod.json",
    "../../../examples/morph-pencil-flipped.json",
  ],
  { eager: true, import: "default" },
);

const idOf = (path: string) => path.slice(path.lastIndexOf("/") + 1).replace(/\.json$/, "");

/** The lab an example's file name names (`motion-car-road` → "motion"), or null. */
export function exampleKind(id: string): LabKind | null {
  const prefix = id.slice(0, id.indexOf("-"));
  return isLabKind(prefix) ? prefix : null;
}

/** Parses an example's JSON with core, and checks that its kind is the one its name says. */
function parseExample(id: string, kind: LabKind, json: unknown): Scene {
  const scene = parseScene(json, `${id}.json`);
  if (scene.kind !== kind)
    throw new Error(t("examples:kindMismatch", { file: `${id}.json`, kind: scene.kind, named: kind }));
  return scene;
}

/**
 * Every example a lab opens (examples of kinds no lab opens yet are left out), sorted by lab,
 * each lab's default example first, then by file name; and the labs' default scenes, parsed now
 * (a lab starts on one when nothing was autosaved). A default example that fails validation is
 * reported in `errors`, not hidden; any other is reported when it is opened.
 */
export function loadExamples(): {
  examples: Example[];
  defaults: ReadonlyMap<LabKind, Scene>;
  errors: string[];
} {
  const examples: Example[] = [];
  for (const [path, load] of Object.entries(files)) {
    const id = idOf(path);
    const kind = exampleKind(id);
    if (!kind) continue;
    examples.push({
      id,
      kind,
      title: exampleTitle(id, id),
      load: () => load().then((json) => parseExample(id, kind, json)),
    });
  }
  const rank = (example: Example) => LAB_KINDS.indexOf(example.kind);
  examples.sort(
    (a, b) =>
      rank(a) - rank(b) ||
      Number(b.id === DEFAULT_EXAMPLE_IDS[b.kind]) - Number(a.id === DEFAULT_EXAMPLE_IDS[a.kind]) ||
      a.id.localeCompare(b.id),
  );
  const defaults = new Map<LabKind, Scene>();
  const errors: string[] = [];
  for (const [path, json] of Object.entries(defaultFiles)) {
    const id = idOf(path);
    const kind = exampleKind(id);
    if (!kind) continue;
    try {
      defaults.set(kind, parseExample(id, kind, json));
    } catch (error) {
      errors.push(error instanceof Error ? error.message : String(error));
    }
  }
  return { examples, defaults, errors };
}

/**
 * Fetches every example's file once the studio is idle, so that opening one from the menu later
 * is immediate (and works offline before the service worker has cached it). Nothing is parsed.
 */
export function prefetchExamples(): void {
  const fetchAll = () => {
    for (const load of Object.values(files)) load().catch(() => undefined);
  };
  if ("requestIdleCallback" in window) requestIdleCallback(fetchAll, { timeout: 3000 });
  else setTimeout(fetchAll, 1000);
}
