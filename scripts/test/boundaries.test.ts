import { spawnSync } from "node:child_process";
import {
  copyFileSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  rmSync,
  writeFileSync,
} from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import {
  coreImportEdges,
  cyclesOf,
  FLOORS,
  floorOf,
  floorViolation,
  folderOf,
  SAME_FLOOR_EDGES,
} from "./coreFloors.js";

// The dependency direction core <- studio, core <- cli is enforced by biome's
// noRestrictedImports / noRestrictedGlobals rules on packages/core/src (biome.json). These tests
// lint probe files laid out like the repository, so the rule itself is what is tested.
const root = join(__dirname, "../..");
const sandbox = mkdtempSync(join(tmpdir(), "animlab-lint-"));
copyFileSync(join(root, "biome.json"), join(sandbox, "biome.json"));
mkdirSync(join(sandbox, "packages/core/src"), { recursive: true });
mkdirSync(join(sandbox, "packages/studio/src"), { recursive: true });
afterAll(() => rmSync(sandbox, { recursive: true, force: true }));

function lint(relativePath: string, source: string) {
  writeFileSync(join(sandbox, relativePath), source);
  const result = spawnSync(join(root, "node_modules/.bin/biome"), ["lint", relativePath], {
    cwd: sandbox,
    encoding: "utf8",
  });
  return { status: result.status, output: `${result.stdout}${result.stderr}` };
}

describe("core's dependency boundary", () => {
  it.each([
    ['import * as THREE from "three";\nexport const r = THREE.REVISION;\n', "no three.js"],
    [
      'import { Vector3 } from "three/src/math/Vector3.js";\nexport const v = new Vector3();\n',
      "no three.js",
    ],
    [
      'import { readFileSync } from "node:fs";\nexport const f = readFileSync;\n',
      "must not use Node built-ins",
    ],
    ['import { join } from "path";\nexport const j = join;\n', "must not use Node built-ins"],
    ['import { x } from "@animlab/studio";\nexport const y = x;\n', "must not depend on the studio"],
    ['import { x } from "@animlab/cli";\nexport const y = x;\n', "must not depend on the CLI"],
    ["export const w = window.innerWidth;\n", "no DOM in core"],
    ["export const d = document.body;\n", "no DOM in core"],
    ["export const e = process.env;\n", "no Node in core"],
  ])("rejects %j in packages/core/src", (source, message) => {
    const { status, output } = lint("packages/core/src/probe.ts", source);
    expect(status).not.toBe(0);
    expect(output).toContain(message);
  });

  it("accepts pure code in core and three.js in the studio", () => {
    expect(
      lint("packages/core/src/pure.ts", "export const twice = (x: number): number => 2 * x;\n").status,
    ).toBe(0);
    expect(
      lint(
        "packages/studio/src/view.ts",
        'import * as THREE from "three";\nexport const r = THREE.REVISION;\n',
      ).status,
    ).toBe(0);
  });
});

// Inside core, floors (docs/architecture.md, "Floors"): ground (errors.ts, geometry, tracks,
// timing, color, glossary) ← math (curves, arclength, frames, morph, ffd, motion) ← scene ←
// build ← render ← check | animation ← index.ts. Two proofs: the real import graph of
// packages/core/src has no upward edge and no cycle, and biome's per-floor overrides reject a
// probe file that imports a floor above. Type-only imports count as edges for the floors (a math
// file that names a scene type depends on the scene format); only the run-time file-cycle check
// leaves them out, since TypeScript erases them.
describe("core's floors: the import graph", () => {
  const edges = coreImportEdges(join(root, "packages/core/src"));
  const folderEdges = edges.map((e) => [folderOf(e.from), folderOf(e.to)] as const);

  it("reads every relative import, each to a file that exists", () => {
    expect(edges.length).toBeGreaterThan(300);
    const missing = edges.filter((e) => !existsSync(join(root, "packages/core/src", e.to)));
    expect(missing).toEqual([]);
    // the reader sees type-only edges as such (render/drawing.ts is only ever imported as types)
    expect(edges.filter((e) => e.to === "render/drawing.ts").every((e) => e.typeOnly)).toBe(true);
  });

  it("puts every folder of core on a floor", () => {
    const folders = new Set(edges.flatMap((e) => [folderOf(e.from), folderOf(e.to)]));
    expect([...folders].filter((f) => floorOf(f) < 0)).toEqual([]);
  });

  it("has no upward edge and no same-floor edge outside the stated order (type-only imports count)", () => {
    const violations = edges.flatMap((e) => {
      const why = floorViolation(folderOf(e.from), folderOf(e.to));
      return why ? [`${e.from} -> ${e.to}${e.typeOnly ? " (type)" : ""}: ${why}`] : [];
    });
    expect(violations).toEqual([]);
  });

  it("has no cycle between folders (type-only imports count) and none between files at run time", () => {
    expect(cyclesOf(folderEdges)).toEqual([]);
    expect(cyclesOf(edges.filter((e) => !e.typeOnly).map((e) => [e.from, e.to] as const))).toEqual([]);
  });

  it("has a checker that sees what it is for (upward, sideways and circular edges)", () => {
    expect(floorViolation("morph", "scene")).toBe("upward: morph (math) imports scene");
    expect(floorViolation("timing", "curves")).toBe("upward: timing (ground) imports math");
    expect(floorViolation("render", "animation")).toBe("upward: render (render) imports check and animation");
    expect(floorViolation("check", "animation")).toBe(
      "same floor (check and animation) outside the stated order: check → animation",
    );
    expect(floorViolation("curves", "arclength")).toBe(
      "same floor (math) outside the stated order: curves → arclength",
    );
    expect(floorViolation("newFolder", "errors.ts")).toBe("newFolder is on no floor");
    expect(floorViolation("arclength", "curves")).toBeUndefined();
    expect(floorViolation("render", "build")).toBeUndefined();
    expect(floorViolation("animation", "render")).toBeUndefined();
    expect(
      cyclesOf([
        ["a", "b"],
        ["b", "c"],
        ["c", "a"],
        ["c", "d"],
      ]),
    ).toEqual([["a", "b", "c"]]);
    // the stated same-floor order is itself free of cycles
    expect(
      cyclesOf(Object.entries(SAME_FLOOR_EDGES).flatMap(([a, bs]) => bs.map((b) => [a, b] as const))),
    ).toEqual([]);
    expect(FLOORS.flatMap((f) => f.folders)).toContain("build");
  });
});

describe("core's floors: the lint", () => {
  type Expected = string | "clean";
  /** One probe file per case, linted in one biome run; [folder/file, source, expected message]. */
  const cases: [string, string, Expected][] = [
    [
      "errors.ts",
      'import { Morph } from "./morph/morph.js";\nexport const m = Morph;\n',
      "core's ground floor",
    ],
    [
      "timing/floorProbe.ts",
      'import { cardinalSpline } from "../curves/cardinal.js";\nexport const c = cardinalSpline;\n',
      "core's ground floor",
    ],
    [
      "geometry/floorProbe.ts",
      'import { Motion } from "../motion/motion.js";\nexport const m = Motion;\n',
      "core's ground floor",
    ],
    [
      "morph/floorProbe.ts",
      'import type { MorphScene } from "../scene/schema.js";\nexport type S = MorphScene;\n',
      "core's math floor",
    ],
    [
      "ffd/floorProbe.ts",
      'import { sampleFfdScene } from "../build/sampleFfd.js";\nexport const s = sampleFfdScene;\n',
      "core's math floor",
    ],
    [
      "curves/floorProbe.ts",
      'import { drawingToSvg } from "../render/svg.js";\nexport const d = drawingToSvg;\n',
      "core's math floor",
    ],
    [
      "motion/floorProbe.ts",
      'import { motionAnimation } from "../animation/motionAnimation.js";\nexport const m = motionAnimation;\n',
      "core's math floor",
    ],
    [
      "scene/floorProbe.ts",
      'import { buildPathCurve } from "../build/pathCurve.js";\nexport const b = buildPathCurve;\n',
      "core's scene floor",
    ],
    [
      "build/floorProbe.ts",
      'import { pathSceneDrawing } from "../render/pathDrawing.js";\nexport const p = pathSceneDrawing;\n',
      "core's builders floor",
    ],
    [
      "render/floorProbe.ts",
      'import { frameSource } from "../animation/frameSource.js";\nexport const f = frameSource;\n',
      "core's drawings floor",
    ],
    [
      "render/floorProbe2.ts",
      'import { checkPath } from "../check/index.js";\nexport const c = checkPath;\n',
      "core's drawings floor",
    ],
    [
      "check/floorProbe.ts",
      'import { drawingFrameSource } from "../animation/frameSource.js";\nexport const d = drawingFrameSource;\n',
      "core's checks",
    ],
    [
      "animation/floorProbe.ts",
      'import { checkPath } from "../check/index.js";\nexport const c = checkPath;\n',
      "core's animation floor",
    ],
    // allowed: downward edges and the stated same-floor order
    [
      "render/floorAllowed.ts",
      'import { buildPathCurve } from "../build/pathCurve.js";\nexport const b = buildPathCurve;\n',
      "clean",
    ],
    [
      "build/floorAllowed.ts",
      'import type { PathScene } from "../scene/schema.js";\nexport type S = PathScene;\n',
      "clean",
    ],
    [
      "motion/floorAllowed.ts",
      'import { ArcLengthParameterization } from "../arclength/arcLengthParameterization.js";\nexport const a = ArcLengthParameterization;\n',
      "clean",
    ],
    [
      "ffd/floorAllowed.ts",
      'import { sineInOut } from "../timing/profiles.js";\nexport const s = sineInOut;\n',
      "clean",
    ],
    [
      "animation/floorAllowed.ts",
      'import { drawingToSvg } from "../render/svg.js";\nexport const d = drawingToSvg;\n',
      "clean",
    ],
    [
      "check/floorAllowed.ts",
      'import { GUIDE_COLOR } from "../render/palette.js";\nexport const g = GUIDE_COLOR;\n',
      "clean",
    ],
  ];
  // The core-wide rules still fire in every floor's folder (a floor override replaces the
  // base override's noRestrictedImports, so each repeats them).
  for (const folder of ["timing", "curves", "ffd", "scene", "build", "render", "check", "animation"]) {
    cases.push(
      [
        `${folder}/threeProbe.ts`,
        'import * as THREE from "three";\nexport const r = THREE.REVISION;\n',
        "no three.js",
      ],
      [
        `${folder}/nodeProbe.ts`,
        'import { readFileSync } from "node:fs";\nexport const f = readFileSync;\n',
        "must not use Node built-ins",
      ],
      [
        `${folder}/studioProbe.ts`,
        'import { x } from "@animlab/studio";\nexport const y = x;\n',
        "must not depend on the studio",
      ],
      [`${folder}/domProbe.ts`, "export const w = window.innerWidth;\n", "lint/style/noRestrictedGlobals"],
    );
  }

  it("rejects, in each floor's folder, an import of a floor above with the floor's message, and keeps core's own rules", () => {
    const paths = cases.map(([file, source]) => {
      const path = `packages/core/src/${file}`;
      mkdirSync(join(sandbox, dirname(path)), { recursive: true });
      writeFileSync(join(sandbox, path), source);
      return path;
    });
    const result = spawnSync(
      join(root, "node_modules/.bin/biome"),
      ["lint", "--reporter=github", "--max-diagnostics=none", ...paths],
      { cwd: sandbox, encoding: "utf8" },
    );
    const errors = new Map<string, string[]>();
    for (const line of result.stdout.split("\n")) {
      const match = /^::error title=([^,]+),file=([^,]+),.*?::(.*)$/.exec(line);
      if (!match) continue;
      const file = match[2]!.slice(join(sandbox, "packages/core/src").length + 1);
      errors.set(file, [...(errors.get(file) ?? []), `${match[1]} ${match[3]}`]);
    }
    const outcome = cases.map(([file, , expected]) => {
      const found = errors.get(file) ?? [];
      if (expected === "clean") return [file, found.length === 0 ? "clean" : found.join(" | ")];
      return [file, found.some((e) => e.includes(expected)) ? expected : found.join(" | ") || "clean"];
    });
    expect(outcome).toEqual(cases.map(([file, , expected]) => [file, expected]));
    expect(result.status).not.toBe(0);
  });

  it("keeps every core-wide path and pattern in each floor's override of biome.json", () => {
    type Rule = {
      options: { paths: Record<string, string>; patterns: { group: string[]; message: string }[] };
    };
    const config = JSON.parse(readFileSync(join(root, "biome.json"), "utf8")) as {
      overrides: { includes: string[]; linter?: { rules?: { style?: { noRestrictedImports?: Rule } } } }[];
    };
    const ruleOf = (o: (typeof config.overrides)[number]) => o.linter?.rules?.style?.noRestrictedImports;
    const base = config.overrides.find((o) => o.includes.join() === "packages/core/src/**");
    const floors = config.overrides.filter(
      (o) => o !== base && o.includes.every((i) => i.startsWith("packages/core/src/")),
    );
    // one override per floor below the public index, the top floor's two peers one each
    expect(floors.length).toBe(FLOORS.length);
    const coveredFolders = floors.flatMap((o) =>
      o.includes.map((i) => i.replace(/^packages\/core\/src\//, "").replace(/\/\*\*$/, "")),
    );
    expect(coveredFolders.sort()).toEqual(
      FLOORS.flatMap((f) => f.folders)
        .filter((f) => f !== "index.ts")
        .sort(),
    );
    for (const floor of floors) {
      const rule = ruleOf(floor)!;
      expect(rule.options.paths).toEqual(ruleOf(base!)!.options.paths);
      expect(rule.options.patterns.slice(0, -1)).toEqual(ruleOf(base!)!.options.patterns);
    }
  });
});
