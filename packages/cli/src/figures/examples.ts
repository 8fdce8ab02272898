import { existsSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import type { Scene } from "@animlab/core";
import { CliError, EXIT_RUNTIME } from "../exitCodes.js";
import { currentLanguage } from "../i18n/index.js";
import { readSceneFile } from "../sceneFile.js";
import { figuresMessages } from "./locales/index.js";

/**
 * Where the built-in example scenes are. The figures are made from the repository's
 * `examples/` directory, found relative to this package: `<cli package>/examples` if a packed
 * CLI ships a copy there, otherwise `examples/` at the root of the workspace the CLI is built
 * in (packages/cli/dist/figures → ../../../../examples). Not found is a runtime failure (exit 1)
 * naming both places.
 */
export function examplesDirectory(): string {
  const here = dirname(fileURLToPath(import.meta.url));
  const packageRoot = resolve(here, "../..");
  const candidates = [join(packageRoot, "examples"), resolve(packageRoot, "../../examples")];
  for (const candidate of candidates) {
    if (existsSync(join(candidate, "path-reference.json"))) return candidate;
  }
  throw new CliError(
    figuresMessages(currentLanguage())("errors.examplesMissing", { candidates: candidates.join(", ") }),
    EXIT_RUNTIME,
  );
}

/** Reads and validates an example scene, checking its kind. */
export function readExample<K extends Scene["kind"]>(
  directory: string,
  file: string,
  kind: K,
): Extract<Scene, { kind: K }> {
  const path = join(directory, file);
  const scene = readSceneFile(path);
  if (scene.kind !== kind) {
    throw new CliError(
      figuresMessages(currentLanguage())("errors.exampleKind", { path, kind, found: scene.kind }),
      EXIT_RUNTIME,
    );
  }
  return scene as Extract<Scene, { kind: K }>;
}
