/**
 * Each lab's messages are fetched with the lab (issue 17: the load budget). The studio loads
 * START_NAMESPACES at start, each lab's `namespaces` (labs/registry.ts) when the lab is first
 * opened, and EXPORT_DIALOG_NAMESPACES when the Export animation dialog first opens; a key of
 * a namespace not loaded shows as its raw key. This test reads the studio's sources, follows
 * their relative imports (static and dynamic) from each of those starting points, collects the
 * namespaces the code names in `"ns:key"` strings, and checks that each list is exactly what
 * its code uses beyond what is already loaded.
 */
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { dirname, join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { EXPORT_DIALOG_NAMESPACES } from "../src/app/lazyStudioCommands.js";
import { START_NAMESPACES } from "../src/i18n/index.js";
import { LAB_ENTRIES } from "../src/labs/registry.js";

const SRC = fileURLToPath(new URL("../src/", import.meta.url));
const NAMESPACES = readdirSync(join(SRC, "i18n/locales/en"))
  .filter((file) => file.endsWith(".ts") && file !== "index.ts")
  .map((file) => file.slice(0, -".ts".length));

/**
 * The TypeScript files `file` imports at run time by a relative path (`.js` specifiers name `.ts`
 * files): static imports and re-exports, and `import()` calls; `import type` is erased.
 */
function importsOf(text: string, file: string): string[] {
  const specifiers = [
    ...[...text.matchAll(/\b(?:import|export)\s+(type\s+)?(?:[^"';]*?\sfrom\s*)?["'](\.{1,2}\/[^"']+)["']/g)]
      .filter((match) => match[1] === undefined)
      .map((match) => match[2]!),
    ...[...text.matchAll(/\bimport\(\s*["'](\.{1,2}\/[^"']+)["']\s*\)/g)].map((match) => match[1]!),
  ];
  return specifiers
    .map((specifier) => resolve(dirname(file), specifier).replace(/\.js$/, ".ts"))
    .filter((target) => target.endsWith(".ts") && existsSync(target));
}

/** The namespaces the code names: `"motion:speed.label"`, `` `ffd:keys.${id}` ``. */
function namespacesOf(text: string): string[] {
  return [...text.matchAll(/["'`]([A-Za-z]+):[A-Za-z$]/g)]
    .map((match) => match[1]!)
    .filter((name) => NAMESPACES.includes(name));
}

/**
 * The namespaces used by the code reachable from `start`, not going into `stops` (code loaded
 * with its own namespaces) nor into i18n/ (the catalogs and their documentation).
 */
function usedFrom(start: string, stops: ReadonlySet<string> = new Set()): Set<string> {
  const seen = new Set<string>();
  const used = new Set<string>();
  const visit = (file: string) => {
    if (seen.has(file) || stops.has(file) || file.startsWith(join(SRC, "i18n"))) return;
    seen.add(file);
    const text = readFileSync(file, "utf8");
    for (const name of namespacesOf(text)) used.add(name);
    for (const target of importsOf(text, file)) visit(target);
  };
  visit(start);
  return used;
}

/** The lab modules of labs/registry.ts, by kind (its `import("./xLab.js")` calls). */
const registry = readFileSync(join(SRC, "labs/registry.ts"), "utf8");
const LAB_MODULES = new Map(
  [...registry.matchAll(/kind: "(\w+)",[^}]*?import\("\.\/(\w+)\.js"\)/g)].map(
    (match) => [match[1]!, join(SRC, "labs", `${match[2]!}.ts`)] as const,
  ),
);
const DIALOG = join(SRC, "export/animationDialog.ts");
const beyond = (used: Set<string>, loaded: readonly string[]) =>
  [...used].filter((name) => !loaded.includes(name)).sort();

describe("catalog namespaces load with the code that uses them", () => {
  it("finds the labs' modules and the namespaces", () => {
    expect([...LAB_MODULES.keys()]).toEqual(LAB_ENTRIES.map((entry) => entry.kind));
    for (const file of LAB_MODULES.values()) expect(existsSync(file), relative(SRC, file)).toBe(true);
    expect(NAMESPACES).toEqual(expect.arrayContaining(["shell", "studio", "path", "motion", "ffd"]));
    expect(existsSync(DIALOG)).toBe(true);
  });

  it("the shell uses only START_NAMESPACES until a lab or the export dialog is opened", () => {
    const shell = usedFrom(join(SRC, "main.ts"), new Set([...LAB_MODULES.values(), DIALOG]));
    expect(shell.size).toBeGreaterThan(0);
    expect(beyond(shell, START_NAMESPACES)).toEqual([]);
  });

  it("the Export animation dialog's namespaces are EXPORT_DIALOG_NAMESPACES", () => {
    const dialog = usedFrom(DIALOG, new Set(LAB_MODULES.values()));
    expect(beyond(dialog, START_NAMESPACES)).toEqual([...EXPORT_DIALOG_NAMESPACES].sort());
  });

  for (const entry of LAB_ENTRIES) {
    it(`the ${entry.kind} lab's namespaces are what its code uses`, () => {
      const lab = usedFrom(LAB_MODULES.get(entry.kind)!);
      expect(lab.has(entry.kind)).toBe(true);
      expect(beyond(lab, START_NAMESPACES)).toEqual([...entry.namespaces].sort());
    });
  }
});
