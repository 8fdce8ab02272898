import { execFileSync, spawnSync } from "node:child_process";
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { ArcLengthParameterization, cardinalSpline } from "../../packages/core/src/index.js";
import { consumerLockfile } from "./consumerLockfile.js";

/**
 * animlab in someone else's project: the public packages are packed (`npm pack`), installed
 * from their tarballs into a blank project strictly offline (`npm ci --offline` over a lockfile
 * built from the monorepo's: the cli's @animlab/core is the packed one, the third-party
 * dependencies come from npm's cache, which the suite's own install filled, and npm asks the
 * registry nothing), a TypeScript consumer and the
 * core and three READMEs' examples are type-checked against the shipped .d.ts files, the consumer
 * is run, and every `npx animlab` command of the cli README runs with the installed bin. Needs
 * the packages built (`npm test` builds first).
 */

const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const work = mkdtempSync(join(tmpdir(), "animlab-packages-"));
const project = join(work, "consumer");
const tsc = join(root, "node_modules/typescript/bin/tsc");
const run = (command: string, args: string[], cwd: string) =>
  execFileSync(command, args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

let tarballs: string[] = [];
/** What npm printed installing the tarballs (its warnings). */
let installOutput = "";

beforeAll(() => {
  for (const pkg of ["core", "three", "cli"]) {
    if (!existsSync(join(root, `packages/${pkg}/dist`)))
      throw new Error(`packages/${pkg} is not built: run npm run build`);
  }
  run(
    "npm",
    [
      "pack",
      "--silent",
      "--pack-destination",
      work,
      "-w",
      "@animlab/core",
      "-w",
      "@animlab/three",
      "-w",
      "@animlab/cli",
    ],
    root,
  );
  tarballs = readdirSync(work).filter((name) => name.endsWith(".tgz"));
  mkdirSync(project);
  const packed = [
    ["@animlab/core", "core"],
    ["@animlab/three", "three"],
    ["@animlab/cli", "cli"],
  ].map(([name, dir]) => {
    const file = tarballs.find((tarball) => tarball.startsWith(`animlab-${dir}-`));
    if (!file) throw new Error(`npm pack wrote no tarball of ${name}`);
    return { name: name!, folder: `packages/${dir}`, tarball: join(work, file), spec: `file:../${file}` };
  });
  const { dependencies, lockfile } = consumerLockfile(
    readFileSync(join(root, "package-lock.json"), "utf8"),
    packed,
    { three: "0.187.0", "@types/three": "0.187.0" },
  );
  writeFileSync(
    join(project, "package.json"),
    JSON.stringify({ name: "consumer", private: true, type: "module", dependencies }),
  );
  writeFileSync(join(project, "package-lock.json"), JSON.stringify(lockfile));
  // Strictly offline: npm may not ask the registry anything (no metadata, no tarball).
  const install = spawnSync("npm", ["ci", "--offline", "--no-audit", "--no-fund"], {
    cwd: project,
    encoding: "utf8",
  });
  if (install.status !== 0) throw new Error(`npm ci --offline failed:\n${install.stderr}`);
  installOutput = `${install.stdout}${install.stderr}`;
}, 300_000);

afterAll(() => rmSync(work, { recursive: true, force: true }));

/**
 * The inputs the core README's examples take as given (a user's own data), declared for the
 * type-check: the examples are checked against the shipped types, not run.
 */
const README_INPUTS = [
  'import type { PiecewiseCubic } from "@animlab/core";',
  "declare const text: string;",
  "declare const movedCurve: PiecewiseCubic;",
  "declare const pencil: [number, number][];",
  "declare const pencilTurned: [number, number][];",
  "declare const positions: Float64Array;",
  "declare const out: Float64Array;",
  "declare const index: number;",
  "declare const vertex: number;",
  "declare const dx: number;",
  "declare const dy: number;",
  "declare const dz: number;",
].join("\n");

/** The ```ts blocks of a README as one module: imports hoisted and merged, each block nested in the one before. */
function readmeModule(markdown: string): string {
  const blocks = [...markdown.matchAll(/```ts\n([\s\S]*?)```/g)].map((match) => match[1]!);
  const imports = new Map<string, Set<string>>();
  const bodies = blocks.map((block) =>
    block.replace(/import\s*\{([^}]*)\}\s*from\s*"([^"]+)";?\n?/g, (_all, names: string, from: string) => {
      const set = imports.get(from) ?? new Set<string>();
      for (const name of names.split(",")) if (name.trim()) set.add(name.trim());
      imports.set(from, set);
      return "";
    }),
  );
  const header = [...imports].map(([from, names]) => `import { ${[...names].join(", ")} } from "${from}";`);
  return `${header.join("\n")}\n${README_INPUTS}\n${bodies.map((body) => `{\n${body}`).join("\n")}${"}\n".repeat(bodies.length)}export {};\n`;
}

describe("the packed packages in a blank project", () => {
  it("pack core and cli with what a user expects in them", () => {
    expect(tarballs.sort()).toEqual([
      "animlab-cli-0.1.0.tgz",
      "animlab-core-0.1.0.tgz",
      "animlab-three-0.1.0.tgz",
    ]);
    for (const [dir, name] of [
      ["core", "@animlab/core"],
      ["three", "@animlab/three"],
      ["cli", "@animlab/cli"],
    ] as const) {
      const installed = join(project, "node_modules", name);
      const manifest = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
      expect(manifest.license).toBe("MIT");
      expect(manifest.engines.node).toBe(">=20.19");
      expect(manifest.keywords.length).toBeGreaterThan(3);
      expect(typeof manifest.sideEffects).toBe("boolean");
      // Where the package's source lives: npm's page links it, and `npm repo` opens it.
      expect(manifest.repository).toEqual({
        type: "git",
        url: "git+https://github.com/animlab/animlab.git",
        directory: `packages/${dir}`,
      });
      expect(manifest.bugs.url).toBe("https://github.com/animlab/animlab/issues");
      expect(readFileSync(join(installed, "LICENSE"), "utf8")).toContain("MIT License");
      expect(readFileSync(join(installed, "README.md"), "utf8")).toContain(`# ${name}`);
      expect(existsSync(join(installed, "src")), `${dir} ships no sources`).toBe(false);
    }
    const core = JSON.parse(readFileSync(join(project, "node_modules/@animlab/core/package.json"), "utf8"));
    expect(core.sideEffects).toBe(false);
    expect(core.exports["."].types).toBe("./dist/index.d.ts");
    expect(existsSync(join(project, "node_modules/@animlab/core/dist/index.d.ts"))).toBe(true);
    const three = JSON.parse(readFileSync(join(project, "node_modules/@animlab/three/package.json"), "utf8"));
    expect(three.sideEffects).toBe(false);
    expect(three.exports["."].types).toBe("./dist/index.d.ts");
    expect(existsSync(join(project, "node_modules/@animlab/three/dist/index.d.ts"))).toBe(true);
    // The cli is a command, not a library: its package exports only its manifest and the bin.
    // Every dependency runs on the engines the packages declare (node >= 20.19): npm warns
    // EBADENGINE otherwise (i18next 27 wants node 22, so the cli uses 26).
    expect(installOutput).not.toContain("EBADENGINE");
    const cli = JSON.parse(readFileSync(join(project, "node_modules/@animlab/cli/package.json"), "utf8"));
    expect(Object.keys(cli.bin)).toEqual(["animlab"]);
  });

  it("a TypeScript consumer type-checks against the shipped .d.ts and computes what core computes", () => {
    writeFileSync(
      join(project, "tsconfig.json"),
      JSON.stringify({
        compilerOptions: {
          target: "ES2022",
          module: "NodeNext",
          moduleResolution: "NodeNext",
          strict: true,
          skipLibCheck: true,
          outDir: "out",
          types: [],
        },
        include: ["consumer.ts", "readme.ts", "readme-three.ts"],
      }),
    );
    writeFileSync(
      join(project, "consumer.ts"),
      [
        'import { ArcLengthParameterization, cardinalSpline, type PiecewiseCubic } from "@animlab/core";',
        'import { ExactArcLengthCurve } from "@animlab/three";',
        "const points: [number, number][] = [[0, 0], [100, 40], [180, 160], [300, 120]];",
        "const curve: PiecewiseCubic = cardinalSpline(points, { tension: 0.5 });",
        "const arc = new ArcLengthParameterization(curve);",
        "const middle = arc.parameterAtLength(arc.totalLength / 2, { segment: 0, u: 0 });",
        "const threeLength = new ExactArcLengthCurve(curve).getLength();",
        "console.log(JSON.stringify({ length: arc.totalLength, segment: middle.segment, u: middle.u, threeLength }));",
      ].join("\n"),
    );
    writeFileSync(
      join(project, "readme.ts"),
      readmeModule(readFileSync(join(root, "packages/core/README.md"), "utf8")),
    );
    writeFileSync(
      join(project, "readme-three.ts"),
      readmeModule(readFileSync(join(root, "packages/three/README.md"), "utf8")),
    );
    const typeErrors = (() => {
      try {
        run("node", [tsc, "-p", "tsconfig.json"], project);
        return "";
      } catch (error) {
        return String((error as { stdout?: string }).stdout ?? error);
      }
    })();
    expect(typeErrors).toBe("");

    const printed = JSON.parse(run("node", ["out/consumer.js"], project));
    const reference = new ArcLengthParameterization(
      cardinalSpline(
        [
          [0, 0],
          [100, 40],
          [180, 160],
          [300, 120],
        ],
        { tension: 0.5 },
      ),
    );
    const middle = reference.parameterAtLength(reference.totalLength / 2, { segment: 0, u: 0 });
    expect(printed).toEqual({
      length: reference.totalLength,
      segment: middle.segment,
      u: middle.u,
      threeLength: reference.totalLength,
    });
  }, 240_000);

  it("the installed animlab bin answers --help and renders a shipped example", () => {
    const bin = join(project, "node_modules/.bin/animlab");
    expect(run(bin, ["--help"], project)).toContain("Usage: animlab");
    run(
      bin,
      ["render", "node_modules/@animlab/cli/examples/path-tension-sweep.json", "-o", "sweep.svg"],
      project,
    );
    const svg = readFileSync(join(project, "sweep.svg"), "utf8");
    expect(svg).toContain("<polyline");
    expect(
      run(bin, ["validate", "node_modules/@animlab/cli/examples/path-reference.json"], project),
    ).toContain("ok");
  }, 120_000);

  it("every npx animlab command of the cli README runs as printed, with the installed bin", () => {
    const readme = readFileSync(join(root, "packages/cli/README.md"), "utf8");
    const commands = [...readme.matchAll(/```sh\n([\s\S]*?)```/g)]
      .flatMap((block) => block[1]!.split("\n"))
      .map((line) => line.replace(/\s+#\s.*$/, "").trim())
      .filter((line) => /^(\w+=\S+\s+)*npx animlab(\s|$)/.test(line));
    // The README's commands, the install line aside (this project installed the tarballs).
    expect(commands.length).toBeGreaterThanOrEqual(20);
    // A directory of its own (the test above wrote sweep.svg), with the project's node_modules.
    const user = join(work, "readme-user");
    mkdirSync(user);
    symlinkSync(join(project, "node_modules"), join(user, "node_modules"), "dir");
    const examples = join(user, "node_modules/@animlab/cli/examples");
    const example = (name: string) => readFileSync(join(examples, name), "utf8");
    // The files the README names as the user's own: scenes, point lists, a student's output.
    const sceneOfKind: Record<string, string> = {
      path: "path-reference.json",
      arclength: "path-reference.json",
      morph: "morph-rectangles.json",
      ffd: "ffd-twisting-rod.json",
    };
    // A student's output of each kind: the shipped passing one for path, readable failing ones
    // (a square for the rectangles, two vertices for the rod, a wrong length) for the others.
    const student = example("check/path-reference-student.txt");
    const studentOutput: Record<string, string> = {
      path: student,
      morph: "0 0\n1 0\n1 1\n0 1\n",
      ffd: "0 0 0\n1 1 1\n",
      arclength: "785\n0 0\n1 785\n",
    };
    writeFileSync(join(user, "a.json"), example("path-reference.json"));
    writeFileSync(join(user, "b.json"), example("path-tension-sweep.json"));
    writeFileSync(join(user, "c.json"), example("path-closed-3d.json"));
    writeFileSync(join(user, "ffd.json"), example("ffd-twisting-rod.json"));
    writeFileSync(join(user, "points.csv"), "x,y,z\n0,0,0\n0.1,0.2,0.3\n");
    writeFileSync(join(user, "points.json"), "[[0, 0, 0], [0.1, 0.2, 0.3]]");
    mkdirSync(join(user, "class"), { recursive: true });
    writeFileSync(join(user, "class/student-a.txt"), student);
    writeFileSync(join(user, "class/student-b.txt"), student.split("\n").slice(0, 5).join("\n"));
    const bin = join(user, "node_modules/.bin/animlab");
    for (const command of commands) {
      const words = command.split(/\s+/);
      const env: Record<string, string> = {};
      while (/^\w+=/.test(words[0]!)) {
        const [name, value] = words.shift()!.split("=");
        env[name!] = value!;
      }
      const args = words.slice(2);
      // A check's scene is of the kind it checks; its output file is a student's (a pass or a fail).
      const kind = args[0] === "check" ? args[1]! : "path";
      writeFileSync(join(user, "scene.json"), example(sceneOfKind[kind]!));
      writeFileSync(join(user, "out.txt"), studentOutput[kind]!);
      const result = spawnSync(bin, args, {
        cwd: user,
        encoding: "utf8",
        env: { ...process.env, ...env },
        timeout: 240_000,
        maxBuffer: 512 * 1024 * 1024, // sample prints every vertex of every frame
      });
      const said = `${command}\nexit ${result.status} ${result.error ?? ""}\n${result.stderr}${result.stdout.slice(0, 2000)}`;
      // A check of a wrong output exits 1 with its report; everything else exits 0.
      expect(args[0] === "check" ? [0, 1] : [0], said).toContain(result.status);
      expect(`${result.stdout}${result.stderr}`.trim().length, said).toBeGreaterThan(0);
    }
    // What the commands wrote, where they said.
    for (const file of [
      "sweep.svg",
      "car.gif",
      "rod.glb",
      "car.svg",
      "out/a.png",
      "out/c.png",
      "overlay.png",
      "summary.csv",
    ])
      expect(existsSync(join(user, file)), file).toBe(true);
    expect(readdirSync(join(user, "figures")).length).toBeGreaterThan(3);
  }, 900_000);
});
