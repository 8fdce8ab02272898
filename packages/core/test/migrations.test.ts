import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { morphFrameTimes } from "../src/build/morphBuild.js";
import {
  migrateSceneDocument,
  migrateV1ToV2,
  OLDEST_SCENE_FORMAT_VERSION,
  SCENE_MIGRATIONS,
  type SceneMigration,
} from "../src/scene/migrations.js";
import { parseScene, parseSceneText, validateScene } from "../src/scene/parseScene.js";
import { type MorphScene, SCENE_FORMAT_VERSION } from "../src/scene/schema.js";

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
  it("has one step per version below the current one (today: version 2 is current, one step from 1)", () => {
    const expected = [];
    for (let v = OLDEST_SCENE_FORMAT_VERSION; v < SCENE_FORMAT_VERSION; v++) expected.push(String(v));
    expect(Object.keys(SCENE_MIGRATIONS).sort()).toEqual(expected);
    // Version 2 (issue 13): morph.inbetweens became morph.steps, the course's M.
    expect(SCENE_FORMAT_VERSION).toBe(2);
    expect(OLDEST_SCENE_FORMAT_VERSION).toBe(1);
  });

  it("v1 -> v2: only the version changes for path, motion and ffd; the input is not mutated", () => {
    for (const fixture of [V1_FIXTURES.path, V1_FIXTURES.motion, V1_FIXTURES.ffd]) {
      const before = JSON.stringify(fixture);
      const result = migrateSceneDocument(fixture);
      expect(result).toEqual({ ok: true, document: { ...fixture, version: 2 }, from: 1 });
      expect(JSON.stringify(fixture)).toBe(before);
    }
  });

  it("v1 -> v2: a morph's inbetweens = k becomes steps = k + 1; a missing one was v1's default 8 (steps 9)", () => {
    const before = JSON.stringify(V1_FIXTURES.morph);
    expect(migrateV1ToV2(V1_FIXTURES.morph)).toEqual({
      ...V1_FIXTURES.morph,
      version: 2,
      morph: { method: "linear", steps: 4 },
    });
    expect(JSON.stringify(V1_FIXTURES.morph)).toBe(before);
    const { morph: _, ...noMorph } = V1_FIXTURES.morph;
    expect(migrateV1ToV2(noMorph)).toEqual({ ...noMorph, version: 2, morph: { steps: 9 } });
    expect(migrateV1ToV2({ ...noMorph, morph: { method: "vector" } })).toEqual({
      ...noMorph,
      version: 2,
      morph: { method: "vector", steps: 9 },
    });
    expect(migrateV1ToV2({ ...noMorph, morph: { inbetweens: 0 } }).morph).toEqual({ steps: 1 });
    expect(migrateV1ToV2({ ...noMorph, morph: { inbetweens: 200 } }).morph).toEqual({ steps: 201 });
    // Not an object: left for the v2 schema to report at morph.
    expect(migrateV1ToV2({ ...noMorph, morph: 5 }).morph).toBe(5);
  });

  it("v1 -> v2: an inbetweens that v1 refused is an issue at morph.inbetweens naming the value", () => {
    for (const [bad, shown] of [
      [-1, "-1"],
      [201, "201"],
      [2.5, "2.5"],
      ["8", '"8"'],
      [null, "null"],
    ] as const) {
      const issues = validateScene({ ...V1_FIXTURES.morph, morph: { inbetweens: bad } });
      expect(issues).toEqual([
        {
          path: "morph.inbetweens",
          message: `expected a whole number from 0 to 200 (version 1's in-betweens between two keyframes; version 2 calls it morph.steps = in-betweens + 1, the course's M) (got ${shown})`,
        },
      ]);
    }
  });

  it("v1 files draw the same in-between times in v2 (k at j/(k+1) is M = k + 1 at j/M), to 1e-12", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 200 }),
        fc.array(fc.double({ min: 0.001, max: 100, noNaN: true }), { minLength: 1, maxLength: 4 }),
        (k, gaps) => {
          const times = [0];
          for (const gap of gaps) times.push(times[times.length - 1]! + gap);
          const doc = {
            ...V1_FIXTURES.morph,
            keyframes: times.map((time) => ({ time, shape: V1_FIXTURES.morph.keyframes[0].shape })),
            morph: { method: "linear", inbetweens: k },
          };
          const scene = parseScene(doc) as MorphScene;
          expect(scene.morph.steps).toBe(k + 1);
          // What version 1 drew: every keyframe, then k shapes at t_i + (t_{i+1} - t_i) j / (k + 1).
          const v1Times: number[] = [];
          times.forEach((time, i) => {
            v1Times.push(time);
            if (i + 1 < times.length)
              for (let j = 1; j <= k; j++) v1Times.push(time + ((times[i + 1]! - time) * j) / (k + 1));
          });
          const v2Times = morphFrameTimes(scene).map((frame) => frame.time);
          expect(v2Times.length).toBe(v1Times.length);
          v2Times.forEach((t, i) => {
            expect(Math.abs(t - v1Times[i]!)).toBeLessThanOrEqual(1e-12 * (1 + Math.abs(t)));
          });
        },
      ),
      { numRuns: 200 },
    );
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
    // v1's inbetweens = 3 (t = j/4, j = 1 … 3) is v2's steps M = 4 (t = j/M, j = 1 … M - 1).
    expect(morph.kind === "morph" && [morph.closed, morph.morph.method, morph.morph.steps]).toEqual([
      true,
      "linear",
      4,
    ]);
    expect(morph.kind === "morph" && morphFrameTimes(morph)).toEqual([
      { time: 0, keyframe: 0 },
      { time: 0.25, keyframe: null },
      { time: 0.5, keyframe: null },
      { time: 0.75, keyframe: null },
      { time: 1, keyframe: 1 },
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
          "this file is version 7; this animlab reads up to version 2 (a newer animlab wrote it: update animlab to open it) (got 7)",
      },
    ]);
    expect(() => parseSceneText(JSON.stringify(future), "future.json")).toThrow(
      /^future\.json: invalid scene: version: this file is version 7; this animlab reads up to version 2/,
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
          message: `not a scene format version: this animlab reads versions 1 to 2 (got ${shown})`,
        },
      ]);
    }
    const { version: _, ...unversioned } = V1_FIXTURES.path;
    expect(validateScene(unversioned)).toEqual([
      { path: "version", message: "Invalid input: expected 2 (missing)" },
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
