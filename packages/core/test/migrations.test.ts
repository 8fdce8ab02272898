import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  migrateSceneDocument,
  OLDEST_SCENE_FORMAT_VERSION,
  SCENE_MIGRATIONS,
  type SceneMigration,
} from "../src/scene/migrations.js";
import { parseScene, parseSceneText, validateScene } from "../src/scene/parseScene.js";
import { SCENE_FORMAT_VERSION } from "../src/scene/schema.js";

const root = join(__dirname, "../../..");

/**
 * Frozen version-1 documents, one per kind, written as a v1 animlab wrote them. They must keep
 * opening with the same meaning whatever the current version is: when the format moves on,
 * these stay as they are and the expectations below (what they mean) stay true.
 */
const V1_FIXTURES = {
  path: {
    version: 1,
    kind: "path",
    title: "v1 path",
    path: {
      points: [
        [0, 0],
        [100, 50],
        [200, 0],
      ],
      curve: { type: "cardinal", tension: 0.25 },
      grain: 4,
    },
  },
  motion: {
    version: 1,
    kind: "motion",
    path: {
      dimension: 3,
      points: [
        [0, 0, 0],
        [1, 2, 3],
        [4, 0, 1],
      ],
    },
    motion: { duration: 2, fps: 10, profile: { type: "sine" } },
  },
  morph: {
    version: 1,
    kind: "morph",
    keyframes: [
      {
        time: 0,
        shape: {
          points: [
            [0, 0],
            [1, 0],
            [0, 1],
          ],
        },
      },
      {
        time: 1,
        shape: {
          points: [
            [0, 0],
            [2, 0],
            [0, 2],
          ],
        },
      },
    ],
    morph: { method: "linear", inbetweens: 3 },
  },
  ffd: {
    version: 1,
    kind: "ffd",
    mesh: { type: "builtin", name: "plane", resolution: 4 },
    lattice: { divisions: [1, 2, 1] },
    animation: {
      duration: 1,
      keyframes: [{ time: 0 }, { time: 1, moves: [{ point: [1, 2, 1], offset: [0, 1, 0] }] }],
    },
  },
} as const;

describe("scene format migrations", () => {
  it("has one step per version below the current one (today: version 1 is current, no step)", () => {
    const expected = [];
    for (let v = OLDEST_SCENE_FORMAT_VERSION; v < SCENE_FORMAT_VERSION; v++) expected.push(String(v));
    expect(Object.keys(SCENE_MIGRATIONS).sort()).toEqual(expected);
    expect(SCENE_FORMAT_VERSION).toBe(1);
    expect(OLDEST_SCENE_FORMAT_VERSION).toBe(1);
  });

  it("a v1 document maps to itself under the current format: same object, not mutated", () => {
    for (const fixture of Object.values(V1_FIXTURES)) {
      const before = JSON.stringify(fixture);
      const result = migrateSceneDocument(fixture);
      expect(result).toEqual({ ok: true, document: fixture, from: 1 });
      if (result.ok) expect(result.document).toBe(fixture);
      expect(JSON.stringify(fixture)).toBe(before);
    }
  });

  it("frozen v1 documents of every kind keep opening with their v1 meaning", () => {
    const path = parseScene(V1_FIXTURES.path);
    expect(path.kind === "path" && path.path.curve).toEqual({ type: "cardinal", tension: 0.25 });
    expect(path.kind === "path" && [path.path.grain, path.path.closed, path.path.endpoints]).toEqual([
      4,
      false,
      "duplicate",
    ]);
    const motion = parseScene(V1_FIXTURES.motion);
    expect(motion.kind === "motion" && [motion.path.dimension, motion.motion.fps]).toEqual([3, 10]);
    expect(motion.kind === "motion" && motion.motion.profile).toEqual({ type: "sine" });
    const morph = parseScene(V1_FIXTURES.morph);
    expect(morph.kind === "morph" && [morph.closed, morph.morph.method, morph.morph.inbetweens]).toEqual([
      true,
      "linear",
      3,
    ]);
    const ffd = parseScene(V1_FIXTURES.ffd);
    expect(ffd.kind === "ffd" && ffd.lattice.divisions).toEqual([1, 2, 1]);
    expect(ffd.kind === "ffd" && ffd.animation.keyframes[0]!.moves).toEqual([]);
    for (const scene of [path, motion, morph, ffd]) expect(scene.version).toBe(SCENE_FORMAT_VERSION);
  });

  it("every shipped example is a current-version file that migrates to itself", () => {
    const files = readdirSync(join(root, "examples")).filter((name) => name.endsWith(".json"));
    expect(files.length).toBeGreaterThanOrEqual(20);
    for (const name of files) {
      const json = JSON.parse(readFileSync(join(root, "examples", name), "utf8"));
      expect(json.version, name).toBe(SCENE_FORMAT_VERSION);
      const result = migrateSceneDocument(json);
      expect(result.ok && result.document === json, name).toBe(true);
    }
  });

  it("refuses a newer version with 'this file is version N; this animlab reads up to M'", () => {
    const future = { ...V1_FIXTURES.path, version: 7, somethingNew: true };
    expect(validateScene(future)).toEqual([
      {
        path: "version",
        message:
          "this file is version 7; this animlab reads up to version 1 (a newer animlab wrote it: update animlab to open it) (got 7)",
      },
    ]);
    expect(() => parseSceneText(JSON.stringify(future), "future.json")).toThrow(
      /^future\.json: invalid scene: version: this file is version 7; this animlab reads up to version 1/,
    );
  });

  it("refuses numbers that are no version, naming the value; a missing or string version is the schema's", () => {
    for (const [version, shown] of [
      [0, "0"],
      [-3, "-3"],
      [1.5, "1.5"],
      [Number.NaN, "NaN"],
      [Number.POSITIVE_INFINITY, "Infinity"],
    ] as const) {
      expect(validateScene({ ...V1_FIXTURES.path, version })).toEqual([
        {
          path: "version",
          message: `not a scene format version: this animlab reads versions 1 to 1 (got ${shown})`,
        },
      ]);
    }
    const { version: _, ...unversioned } = V1_FIXTURES.path;
    expect(validateScene(unversioned)).toEqual([
      { path: "version", message: "Invalid input: expected 1 (missing)" },
    ]);
    expect(validateScene({ ...V1_FIXTURES.path, version: "1" })[0]!.path).toBe("version");
    for (const input of [null, 3, "scene", [1, 2]]) {
      expect(migrateSceneDocument(input)).toEqual({ ok: true, document: input, from: undefined });
      expect(validateScene(input).length).toBeGreaterThan(0);
    }
  });

  describe("the pipeline (a registry given explicitly)", () => {
    // A v1 -> v2 -> v3 history of a made-up format change: v2 renamed grain to samplesPerSegment,
    // v3 moved it under path.sampling. Each step is checked on its own fixture, then chained.
    const v1 = { version: 1, kind: "path", path: { points: [[0, 0]], grain: 5 } };
    const v2 = { version: 2, kind: "path", path: { points: [[0, 0]], samplesPerSegment: 5 } };
    const v3 = { version: 3, kind: "path", path: { points: [[0, 0]], sampling: { perSegment: 5 } } };
    const step1: SceneMigration = (doc) => {
      const { grain, ...rest } = doc.path as Record<string, unknown>;
      return { ...doc, version: 2, path: { ...rest, samplesPerSegment: grain } };
    };
    const step2: SceneMigration = (doc) => {
      const { samplesPerSegment, ...rest } = doc.path as Record<string, unknown>;
      return { ...doc, version: 3, path: { ...rest, sampling: { perSegment: samplesPerSegment } } };
    };
    const registry = { 1: step1, 2: step2 };

    it("each step maps its fixture to the next version's fixture", () => {
      expect(step1(v1)).toEqual(v2);
      expect(step2(v2)).toEqual(v3);
    });

    it("chains the steps from the file's version to the current one, without mutating the input", () => {
      const input = structuredClone(v1);
      expect(migrateSceneDocument(input, registry, 3)).toEqual({ ok: true, document: v3, from: 1 });
      expect(input).toEqual(v1);
      expect(migrateSceneDocument(structuredClone(v2), registry, 3)).toEqual({
        ok: true,
        document: v3,
        from: 2,
      });
      expect(migrateSceneDocument(v3, registry, 3)).toEqual({ ok: true, document: v3, from: 3 });
    });

    it("a missing, failing or wrongly versioned step is a clear issue at version", () => {
      expect(migrateSceneDocument(v1, { 1: step1 }, 3)).toEqual({
        ok: false,
        issue: { path: "version", message: "no migration from version 2 to 3 (got 1)" },
      });
      const failing: SceneMigration = () => {
        throw new Error("path.grain is not a number");
      };
      expect(migrateSceneDocument(v1, { 1: failing }, 2)).toEqual({
        ok: false,
        issue: {
          path: "version",
          message: "cannot migrate this version 1 file to version 2: path.grain is not a number",
        },
      });
      expect(migrateSceneDocument(v1, { 1: (doc) => ({ ...doc }) }, 2)).toEqual({
        ok: false,
        issue: { path: "version", message: "the migration from version 1 produced version 1, not 2" },
      });
      expect(migrateSceneDocument(v1, registry, 3, 2)).toEqual({
        ok: false,
        issue: {
          path: "version",
          message: "not a scene format version: this animlab reads versions 2 to 3 (got 1)",
        },
      });
    });
  });
});
