import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { dirname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";

/**
 * Docs that can't drift: every file the documentation names in `code` exists, and every
 * function or identifier it names in `code` exists in animlab's source. A rename or a removal
 * then fails here instead of leaving a page that points nowhere.
 *
 * What counts as a name:
 * - a file: a `token` ending in .ts, .mjs, .js, .json, .md, .wat or .css (optionally :line); with
 *   a slash it must be a path of the repository (from the root, from the page's folder, or the
 *   end of a path), without one the name of some file;
 * - a function: `name(…)` or `Class.name()`; a camelCase identifier: `parameterAtLength`. Both
 *   must occur in packages/∗/src (functions exported, or at least defined there).
 * Names of other projects' APIs and of files animlab writes are listed below, each with why.
 */

const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const tracked = execFileSync("git", ["ls-files"], { cwd: root, encoding: "utf8" }).trim().split("\n");
const files = new Set(tracked);

/** Names a page may use that are not animlab's files or identifiers. */
const FOREIGN: Readonly<Record<string, string>> = {
  "report.md": "the report skeleton `animlab figures` writes (an output, not a source file)",
  "sw.js": "the service worker the studio's build writes (build/offlineServiceWorker.ts)",
  extrudePath: "three.js ExtrudeGeometry option",
  noRestrictedImports: "a biome lint rule",
  noRestrictedGlobals: "a biome lint rule",
  getPoint: "three.js Curve API (the peer docs/performance.md compares with)",
  getPointAt: "three.js Curve API",
  getTangent: "three.js Curve API",
  getPoints: "three.js Curve API",
  codeSplitting: "a rolldown output option (packages/studio/vite.config.ts)",
};

const docs = tracked.filter(
  (path) => path.endsWith(".md") && (path.startsWith("docs/") || /(^|\/)README\.md$/.test(path)),
);
const sourceText = tracked
  .filter((path) => /^packages\/[^/]+\/src\/.*\.ts$/.test(path))
  .map((path) => readFileSync(join(root, path), "utf8"))
  .join("\n");
const identifiers = new Set(sourceText.match(/[A-Za-z_$][\w$]*/g));
const exported = new Set<string>();
for (const match of sourceText.matchAll(
  /export\s+(?:declare\s+)?(?:async\s+)?(?:function\*?|const|let|class|interface|type|enum|abstract\s+class)\s+([A-Za-z_$][\w$]*)/g,
)) {
  exported.add(match[1]!);
}

/** The package subpaths (`@animlab/core/scene-schema.json`) from the packages' exports maps. */
const packageSubpaths = new Set<string>();
for (const path of tracked.filter((p) => /^packages\/[^/]+\/package\.json$/.test(p))) {
  const manifest = JSON.parse(readFileSync(join(root, path), "utf8")) as { name: string; exports?: unknown };
  const exportsMap = manifest.exports;
  if (exportsMap && typeof exportsMap === "object") {
    for (const key of Object.keys(exportsMap)) packageSubpaths.add(join(manifest.name, key));
  }
}

function fileExists(doc: string, path: string): boolean {
  const clean = path.replace(/^\.\//, "");
  if (packageSubpaths.has(clean)) return true;
  if (!clean.includes("/")) return tracked.some((file) => file.split("/").pop() === clean);
  if (files.has(clean)) return true;
  if (files.has(normalize(join(dirname(doc), clean)))) return true;
  return tracked.some((file) => file.endsWith(`/${clean}`));
}

/** Every problem of one page: "<what> `token`". */
function problemsOf(doc: string): string[] {
  const problems: string[] = [];
  const text = readFileSync(join(root, doc), "utf8");
  for (const match of text.matchAll(/`([^`\n]+)`/g)) {
    const token = match[1]!.trim();
    if (token in FOREIGN) continue;
    const file = /^([\w./@-]+\.(?:ts|mjs|js|json|md|wat|css))(?::\d+)?$/.exec(token);
    if (file) {
      if (!(file[1]! in FOREIGN) && !fileExists(doc, file[1]!)) problems.push(`file \`${token}\``);
      continue;
    }
    const call = /^([a-z][\w$]*)\(.*\)$/.exec(token) ?? /^(?:[A-Z][\w$]*\.)?([a-z][\w$]*)\(\)$/.exec(token);
    if (call) {
      const name = call[1]!;
      if (!(name in FOREIGN) && !exported.has(name) && !identifiers.has(name))
        problems.push(`function \`${token}\``);
      continue;
    }
    if (/^[a-z]+[A-Z]\w*$/.test(token) && !identifiers.has(token)) problems.push(`name \`${token}\``);
  }
  return problems;
}

describe("the documentation names only what exists", () => {
  it("finds the pages and the source", () => {
    expect(docs).toContain("docs/math/arclength.md");
    expect(docs).toContain("packages/studio/README.md");
    expect(exported.has("traceInversion")).toBe(true);
  });

  for (const doc of docs) {
    it(`${doc}: every file and function it names exists`, () => {
      expect(problemsOf(doc)).toEqual([]);
    });
  }

  it("catches a page that names a moved file or a removed function", () => {
    // The check itself, on names that do not exist (so a broken matcher cannot pass silently).
    expect(fileExists("packages/studio/README.md", "motion/playbackClock.ts")).toBe(false);
    expect(fileExists("packages/studio/README.md", "state/playbackClock.ts")).toBe(true);
    expect(fileExists("packages/studio/README.md", "../core/src/index.ts")).toBe(true);
    expect(identifiers.has("traceInversionSteps")).toBe(false);
  });
});
