import { type PathScene, parseScene } from "@animlab/core";

/** The example scenes of the repository (examples/*.json), bundled into the studio. */
export interface Example {
  /** The file name without `.json`, e.g. `path-reference`. */
  id: string;
  title: string;
  scene: PathScene;
}

export const DEFAULT_EXAMPLE_ID = "path-reference";

const files = import.meta.glob<unknown>("../../../examples/*.json", { eager: true, import: "default" });

/** Every example, validated by core; an example that fails validation is reported, not hidden. */
export function loadExamples(): { examples: Example[]; errors: string[] } {
  const examples: Example[] = [];
  const errors: string[] = [];
  for (const [path, json] of Object.entries(files)) {
    const id = path.slice(path.lastIndexOf("/") + 1).replace(/\.json$/, "");
    try {
      const parsed = parseScene(json, `${id}.json`);
      // Scenes of other labs (motion, ...) are listed by those labs.
      if (parsed.kind !== "path") continue;
      const scene = parsed;
      examples.push({ id, title: scene.title, scene });
    } catch (error) {
      errors.push(error instanceof Error ? error.message : String(error));
    }
  }
  examples.sort((a, b) =>
    a.id === DEFAULT_EXAMPLE_ID ? -1 : b.id === DEFAULT_EXAMPLE_ID ? 1 : a.id.localeCompare(b.id),
  );
  return { examples, errors };
}
