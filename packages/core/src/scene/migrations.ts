import { describeValue } from "../errors.js";
import { SCENE_FORMAT_VERSION } from "./schema.js";

/**
 * Scene format versions and the migration path between them.
 *
 * Every scene file carries `"version": N`. parseScene runs {@link migrateSceneDocument} before
 * validation: a file of an older version is carried forward one version at a time by
 * `migrations[N]` (version N -> N + 1) until it is at {@link SCENE_FORMAT_VERSION}, then validated
 * against the current schema; a file of a newer version than this animlab knows is refused with a
 * message that says so, instead of a confusing list of schema errors.
 *
 * Version 2 (the current format) changed one thing: a morph scene's `morph.inbetweens` (the
 * number of shapes drawn strictly between two keyframes, at t = j / (inbetweens + 1)) became
 * `morph.steps`, the course's M (t = j / M; the guide's loops run j = 1 … M − 1 for linear and
 * j = 1 … M for vector interpolation, j = M being the next keyframe). `SCENE_MIGRATIONS[1]`
 * writes steps = inbetweens + 1, so an old file draws the same frames at the same times.
 * packages/core/test/migrations.test.ts keeps frozen v1 documents of every kind and checks that
 * they keep opening, with the same meaning.
 */

/** A JSON document of a scene, before validation. */
export type SceneDocument = Record<string, unknown>;

/** Turns a document of version N into the equivalent document of version N + 1. Must not mutate its input. */
export type SceneMigration = (document: Readonly<SceneDocument>) => SceneDocument;

/** The oldest scene format version this animlab opens. */
export const OLDEST_SCENE_FORMAT_VERSION = 1;

/**
 * Thrown by a migration step for a field it cannot carry forward: the issue is reported at
 * `path` (the field as the old file spells it) instead of at `version`.
 */
export class SceneMigrationError extends Error {
  readonly path: string;
  constructor(path: string, message: string) {
    super(message);
    this.name = "SceneMigrationError";
    this.path = path;
  }
}

/** Version 1's default number of in-betweens between two keyframes (its schema's default). */
const V1_DEFAULT_INBETWEENS = 8;
/** Version 1's largest number of in-betweens. */
const V1_MAX_INBETWEENS = 200;

/**
 * Version 1 -> 2. Every kind: `version` becomes 2. A morph scene: `morph.inbetweens = k` (k
 * shapes at t = j / (k + 1), j = 1 … k) becomes `morph.steps = k + 1` (the course's M: shapes at
 * t = j / M, j = 1 … M − 1), the same frames at the same times; a v1 file without the field had
 * v1's default of 8 in-betweens and gets `steps: 9` written out. A value that was not valid in
 * v1 (not a whole number from 0 to 200) is refused at `morph.inbetweens`, naming it.
 */
export const migrateV1ToV2: SceneMigration = (document) => {
  const next: SceneDocument = { ...document, version: 2 };
  if (document.kind !== "morph") return next;
  const morph = document.morph ?? {};
  // Anything but an object is left for the v2 schema to report at `morph`.
  if (morph === null || typeof morph !== "object" || Array.isArray(morph)) return next;
  const { inbetweens = V1_DEFAULT_INBETWEENS, ...rest } = morph as Record<string, unknown>;
  if (
    typeof inbetweens !== "number" ||
    !Number.isInteger(inbetweens) ||
    inbetweens < 0 ||
    inbetweens > V1_MAX_INBETWEENS
  ) {
    throw new SceneMigrationError(
      "morph.inbetweens",
      `expected a whole number from 0 to ${V1_MAX_INBETWEENS} (version 1's in-betweens between two keyframes; version 2 calls it morph.steps = in-betweens + 1, the course's M) (got ${describeValue(inbetweens)})`,
    );
  }
  next.morph = { ...rest, steps: inbetweens + 1 };
  return next;
};

/** `SCENE_MIGRATIONS[n]` migrates version n to n + 1; one entry per version below the current. */
export const SCENE_MIGRATIONS: Readonly<Record<number, SceneMigration>> = Object.freeze({ 1: migrateV1ToV2 });

/**
 * The result of migrateSceneDocument: the document at the current version, or why it cannot be
 * opened (a version newer than this animlab, older than OLDEST_SCENE_FORMAT_VERSION or not a whole
 * number, or a missing migration step), as an issue on the `version` path.
 */
export type MigrationResult =
  | {
      ok: true;
      /** The document at the current version (the input itself when nothing had to change). */
      document: unknown;
      /** The version the input was written in (undefined when it had none or not a number). */
      from: number | undefined;
    }
  | { ok: false; issue: { path: string; message: string } };

/**
 * Brings a parsed scene document to the current format version. Input that is not an object
 * with a numeric `version` is passed through unchanged for the schema to report (missing or
 * wrongly typed version, not an object) together with its other problems.
 */
export function migrateSceneDocument(
  input: unknown,
  migrations: Readonly<Record<number, SceneMigration>> = SCENE_MIGRATIONS,
  current: number = SCENE_FORMAT_VERSION,
  oldest: number = OLDEST_SCENE_FORMAT_VERSION,
): MigrationResult {
  if (input === null || typeof input !== "object" || Array.isArray(input))
    return { ok: true, document: input, from: undefined };
  const version = (input as SceneDocument).version;
  if (typeof version !== "number") return { ok: true, document: input, from: undefined };
  if (Number.isInteger(version) && version > current) {
    return {
      ok: false,
      issue: {
        path: "version",
        message: `this file is version ${version}; this animlab reads up to version ${current} (a newer animlab wrote it: update animlab to open it) (got ${version})`,
      },
    };
  }
  if (!Number.isInteger(version) || version < oldest) {
    return {
      ok: false,
      issue: {
        path: "version",
        message: `not a scene format version: this animlab reads versions ${oldest} to ${current} (got ${describeValue(version)})`,
      },
    };
  }
  let document = input as SceneDocument;
  for (let from = version; from < current; from++) {
    const step = migrations[from];
    if (!step) {
      return {
        ok: false,
        issue: {
          path: "version",
          message: `no migration from version ${from} to ${from + 1} (got ${version})`,
        },
      };
    }
    try {
      document = step(document);
    } catch (error) {
      if (error instanceof SceneMigrationError)
        return { ok: false, issue: { path: error.path, message: error.message } };
      return {
        ok: false,
        issue: {
          path: "version",
          message: `cannot migrate this version ${version} file to version ${from + 1}: ${(error as Error).message}`,
        },
      };
    }
    if (document.version !== from + 1) {
      return {
        ok: false,
        issue: {
          path: "version",
          message: `the migration from version ${from} produced version ${describeValue(document.version)}, not ${from + 1}`,
        },
      };
    }
  }
  return { ok: true, document, from: version };
}
