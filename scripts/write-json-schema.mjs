// Writes the scene JSON Schema, generated from the zod definitions in @animlab/core, to
// packages/core/dist/scene-schema.json and docs/scene.schema.json (run after building core).
import { mkdirSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const { sceneJsonSchema } = await import(join(root, "packages/core/dist/index.js"));
const text = `${JSON.stringify(sceneJsonSchema(), null, 2)}\n`;
for (const target of ["packages/core/dist/scene-schema.json", "docs/scene.schema.json"]) {
  mkdirSync(dirname(join(root, target)), { recursive: true });
  writeFileSync(join(root, target), text);
}
