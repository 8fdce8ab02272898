import { spawnSync } from "node:child_process";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import ts from "typescript";
import { describe, expect, it } from "vitest";

/**
 * Every public export has a doc comment, so the API reference (`npm run docs:api`, TypeDoc into
 * docs/api/) has no blank entries. The public API is what the packages' entry points export;
 * for each export the symbol it stands for (through any re-export) must carry a JSDoc comment
 * with text, as the TypeScript compiler sees it (getDocumentationComment: tags alone don't
 * count). The test fails with the list of undocumented exports.
 */

const root = join(dirname(fileURLToPath(import.meta.url)), "../..");

/** The packages' public entry points (their package.json `exports`), from the root. */
const ENTRY_POINTS = [
  "packages/core/src/index.ts",
  "packages/core/src/animation/index.ts",
  "packages/three/src/index.ts",
];

/**
 * The exports of `entries` in `program` that have no doc comment, as `entry: name`. An export's
 * comment is the one on the declaration it re-exports (what an editor's hover and TypeDoc show).
 */
function undocumentedExports(program: ts.Program, entries: readonly string[]): string[] {
  const checker = program.getTypeChecker();
  const missing: string[] = [];
  for (const entry of entries) {
    const sourceFile = program.getSourceFile(entry);
    if (!sourceFile) throw new Error(`entry point ${entry} is not in the program`);
    const moduleSymbol = checker.getSymbolAtLocation(sourceFile);
    if (!moduleSymbol) throw new Error(`entry point ${entry} is not a module`);
    for (const exported of checker.getExportsOfModule(moduleSymbol)) {
      const symbol = exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
      const comment = ts.displayPartsToString(symbol.getDocumentationComment(checker)).trim();
      if (comment === "") missing.push(`${entry}: ${exported.name}`);
    }
  }
  return missing;
}

/** The repository's program: the three entry points with package three's compiler options. */
function repositoryProgram(): { program: ts.Program; entries: string[] } {
  const configPath = join(root, "packages/three/tsconfig.json");
  const config = ts.readConfigFile(configPath, ts.sys.readFile);
  if (config.error) throw new Error(ts.flattenDiagnosticMessageText(config.error.messageText, "\n"));
  const parsed = ts.parseJsonConfigFileContent(config.config, ts.sys, dirname(configPath));
  const entries = ENTRY_POINTS.map((entry) => join(root, entry));
  return { program: ts.createProgram(entries, { ...parsed.options, noEmit: true }), entries };
}

/** A program over in-memory files (name → text), for checking the check itself. */
function memoryProgram(files: Readonly<Record<string, string>>): ts.Program {
  const options: ts.CompilerOptions = {
    target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    noLib: true,
    types: [],
  };
  const host = ts.createCompilerHost(options);
  host.fileExists = (name) => name in files;
  host.readFile = (name) => files[name];
  host.getSourceFile = (name, languageVersion) => {
    const text = files[name];
    return text === undefined ? undefined : ts.createSourceFile(name, text, languageVersion);
  };
  host.getCurrentDirectory = () => "/";
  return ts.createProgram(Object.keys(files), options, host);
}

describe("API documentation", () => {
  it("finds exactly the undocumented exports of a small program", () => {
    const program = memoryProgram({
      "/lib/shapes.ts": [
        "/** A documented function. */",
        "export function area(r: number): number { return r * r; }",
        "export function perimeter(r: number): number { return 4 * r; }",
        "/** A documented interface. */",
        "export interface Circle { r: number }",
        "export interface Square { side: number }",
        "/** A documented constant. */",
        "export const UNIT = 1;",
        "export const HALF = 0.5;",
        "/** @deprecated */",
        "export type OnlyTags = number;",
        "// A line comment is not documentation.",
        "export class Plain {}",
        "",
      ].join("\n"),
      "/lib/more.ts":
        "/** Documented, reached through export *. */\nexport const starred = 1;\nexport const bare = 2;\n",
      "/index.ts": [
        'export { area, perimeter, type Circle, type Square, UNIT, HALF as half } from "./lib/shapes";',
        'export { type OnlyTags, Plain } from "./lib/shapes";',
        'export * from "./lib/more";',
        "",
      ].join("\n"),
    });
    expect(
      program.getSemanticDiagnostics().map((d) => ts.flattenDiagnosticMessageText(d.messageText, "\n")),
    ).toEqual([]);
    expect(undocumentedExports(program, ["/index.ts"]).sort()).toEqual(
      [
        "/index.ts: OnlyTags",
        "/index.ts: Plain",
        "/index.ts: Square",
        "/index.ts: bare",
        "/index.ts: half",
        "/index.ts: perimeter",
      ].sort(),
    );
  });

  it("every public export of @animlab/core, @animlab/core/animation and @animlab/three has a doc comment", () => {
    const { program, entries } = repositoryProgram();
    const checker = program.getTypeChecker();
    const exportCount = entries.reduce((count, entry) => {
      const moduleSymbol = checker.getSymbolAtLocation(program.getSourceFile(entry)!);
      return count + checker.getExportsOfModule(moduleSymbol!).length;
    }, 0);
    // A broken program (an entry that resolves to nothing) would have no exports to check.
    expect(exportCount).toBeGreaterThan(250);
    const missing = undocumentedExports(program, entries).map((line) => line.slice(root.length + 1));
    expect(missing, `${missing.length} public exports have no doc comment:\n${missing.join("\n")}`).toEqual(
      [],
    );
  }, 120_000);

  it("npm run docs:api's TypeDoc finds nothing to warn about: members documented, every referenced type exported", () => {
    // TypeDoc checks what the export list above cannot: class and interface members (a setter
    // with no comment), and types a public signature uses but no entry point exports. Its
    // configuration (typedoc.json) turns warnings into errors; --emit none writes no files.
    const typedoc = join(root, "node_modules/typedoc/bin/typedoc");
    const run = spawnSync(process.execPath, [typedoc, "--emit", "none"], { cwd: root, encoding: "utf8" });
    const output = `${run.stdout}${run.stderr}`;
    // TypeDoc prints a "[warning]"/"[error]" line per finding, in colour on a terminal (and a
    // count only when there are some).
    expect(output.split("\n").filter((line) => /\[(warning|error)\]/.test(line))).toEqual([]);
    expect(output).toContain("Merging converted projects");
    expect(run.status, output).toBe(0);
  }, 300_000);
});
