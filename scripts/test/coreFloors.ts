import { readdirSync, readFileSync } from "node:fs";
import { dirname, join, normalize, relative } from "node:path";
import ts from "typescript";

/**
 * Core's floors (docs/architecture.md, "Floors"), lowest first. A file may import files of its
 * own folder, of any lower floor, and of its own floor only along SAME_FLOOR_EDGES; the peers of
 * the top floor (check/, animation/) do not import each other. biome.json holds the same floors
 * as one noRestrictedImports override each; this table is what the import-graph test checks.
 */
export const FLOORS: readonly { name: string; folders: readonly string[] }[] = [
  { name: "ground", folders: ["errors.ts", "geometry", "tracks", "timing", "color", "glossary"] },
  { name: "math", folders: ["curves", "arclength", "frames", "morph", "ffd", "motion"] },
  { name: "scene", folders: ["scene"] },
  { name: "build", folders: ["build"] },
  { name: "render", folders: ["render"] },
  { name: "check and animation", folders: ["check", "animation"] },
  { name: "public index", folders: ["index.ts"] },
];

/**
 * The edges allowed inside a floor (importer → imported), an order without cycles:
 * ground: everything → errors.ts; math: arclength → curves, morph → curves,
 * motion → curves, arclength, frames (frames, curves and ffd import no other math folder).
 */
export const SAME_FLOOR_EDGES: Readonly<Record<string, readonly string[]>> = {
  geometry: ["errors.ts"],
  tracks: ["errors.ts"],
  timing: ["errors.ts"],
  color: ["errors.ts"],
  glossary: ["errors.ts"],
  arclength: ["curves"],
  morph: ["curves"],
  motion: ["curves", "arclength", "frames"],
};

export interface ImportEdge {
  /** Importing file, relative to packages/core/src (posix separators). */
  from: string;
  /** Imported file, relative to packages/core/src, with its .ts extension. */
  to: string;
  /** `import type` / `export type` / every named element `type` / `import("…")` in a type. */
  typeOnly: boolean;
}

function walk(directory: string): string[] {
  return readdirSync(directory, { withFileTypes: true }).flatMap((entry) => {
    const path = join(directory, entry.name);
    if (entry.isDirectory()) return walk(path);
    return entry.name.endsWith(".ts") ? [path] : [];
  });
}

function importIsTypeOnly(node: ts.ImportDeclaration): boolean {
  const clause = node.importClause;
  if (!clause) return false; // `import "./x.js"` runs the module
  if (clause.isTypeOnly) return true;
  if (clause.name) return false;
  const bindings = clause.namedBindings;
  return (
    bindings !== undefined &&
    ts.isNamedImports(bindings) &&
    bindings.elements.length > 0 &&
    bindings.elements.every((element) => element.isTypeOnly)
  );
}

function exportIsTypeOnly(node: ts.ExportDeclaration): boolean {
  if (node.isTypeOnly) return true;
  const clause = node.exportClause;
  return (
    clause !== undefined &&
    ts.isNamedExports(clause) &&
    clause.elements.length > 0 &&
    clause.elements.every((element) => element.isTypeOnly)
  );
}

/**
 * Every relative import of every .ts file under `sourceRoot`, read with TypeScript's parser:
 * import and export declarations, `import("…")` calls and `import("…")` types.
 */
export function coreImportEdges(sourceRoot: string): ImportEdge[] {
  const edges: ImportEdge[] = [];
  for (const file of walk(sourceRoot)) {
    const from = relative(sourceRoot, file).split("\\").join("/");
    const source = ts.createSourceFile(file, readFileSync(file, "utf8"), ts.ScriptTarget.ES2022, true);
    const add = (specifier: string, typeOnly: boolean) => {
      if (!specifier.startsWith(".")) return;
      const target = normalize(join(dirname(from), specifier))
        .split("\\")
        .join("/");
      edges.push({ from, to: target.replace(/\.js$/, ".ts"), typeOnly });
    };
    const visit = (node: ts.Node) => {
      if (ts.isImportDeclaration(node) && ts.isStringLiteral(node.moduleSpecifier)) {
        add(node.moduleSpecifier.text, importIsTypeOnly(node));
      } else if (
        ts.isExportDeclaration(node) &&
        node.moduleSpecifier &&
        ts.isStringLiteral(node.moduleSpecifier)
      ) {
        add(node.moduleSpecifier.text, exportIsTypeOnly(node));
      } else if (
        ts.isImportTypeNode(node) &&
        ts.isLiteralTypeNode(node.argument) &&
        ts.isStringLiteral(node.argument.literal)
      ) {
        add(node.argument.literal.text, true);
      } else if (
        ts.isCallExpression(node) &&
        node.expression.kind === ts.SyntaxKind.ImportKeyword &&
        node.arguments[0] &&
        ts.isStringLiteral(node.arguments[0])
      ) {
        add(node.arguments[0].text, false);
      }
      ts.forEachChild(node, visit);
    };
    visit(source);
  }
  return edges;
}

/** The folder of a core file (`curves/cardinal.ts` → `curves`); a file at the root is its own. */
export function folderOf(path: string): string {
  const slash = path.indexOf("/");
  return slash < 0 ? path : path.slice(0, slash);
}

/** The floor index of a folder (FLOORS order), or -1 for a folder on no floor. */
export function floorOf(folder: string): number {
  return FLOORS.findIndex((floor) => floor.folders.includes(folder));
}

/** Why an edge between two folders breaks the floors, or undefined if it is allowed. */
export function floorViolation(fromFolder: string, toFolder: string): string | undefined {
  if (fromFolder === toFolder) return undefined;
  const from = floorOf(fromFolder);
  const to = floorOf(toFolder);
  if (from < 0) return `${fromFolder} is on no floor`;
  if (to < 0) return `${toFolder} is on no floor`;
  if (to < from) return undefined;
  if (to > from) return `upward: ${fromFolder} (${FLOORS[from]!.name}) imports ${FLOORS[to]!.name}`;
  if (SAME_FLOOR_EDGES[fromFolder]?.includes(toFolder)) return undefined;
  return `same floor (${FLOORS[from]!.name}) outside the stated order: ${fromFolder} → ${toFolder}`;
}

/** The cycles of a directed graph (one per strongly connected component larger than a node). */
export function cyclesOf(edges: Iterable<readonly [string, string]>): string[][] {
  const next = new Map<string, Set<string>>();
  for (const [a, b] of edges) {
    if (a === b) continue;
    if (!next.has(a)) next.set(a, new Set());
    if (!next.has(b)) next.set(b, new Set());
    next.get(a)!.add(b);
  }
  // Tarjan's strongly connected components.
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const components: string[][] = [];
  let counter = 0;
  const connect = (node: string) => {
    index.set(node, counter);
    low.set(node, counter);
    counter++;
    stack.push(node);
    onStack.add(node);
    for (const other of next.get(node)!) {
      if (!index.has(other)) {
        connect(other);
        low.set(node, Math.min(low.get(node)!, low.get(other)!));
      } else if (onStack.has(other)) {
        low.set(node, Math.min(low.get(node)!, index.get(other)!));
      }
    }
    if (low.get(node) === index.get(node)) {
      const component: string[] = [];
      let member: string;
      do {
        member = stack.pop()!;
        onStack.delete(member);
        component.push(member);
      } while (member !== node);
      if (component.length > 1) components.push(component.sort());
    }
  };
  for (const node of [...next.keys()].sort()) if (!index.has(node)) connect(node);
  return components;
}
