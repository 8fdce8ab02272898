import { spawnSync } from "node:child_process";
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, describe, expect, it } from "vitest";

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
