// Runs every benchmark in bench/ in turn (each side by side with its peer in one process).
import { readdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
for (const file of readdirSync(here)
  .filter((f) => f.endsWith(".bench.mjs"))
  .sort()) {
  console.log(`\n=== ${file} ===`);
  await import(join(here, file));
}
