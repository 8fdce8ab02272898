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
 * Today version 1 is the current format: a v1 file maps to itself (no step runs). When the format
 * moves on to version 2, SCENE_FORMAT_VERSION becomes 2, the schema describes v2, and
 * `SCENE_MIGRATIONS[1]` turns a v1 document into the v2 document it means (new fields with their
 * v1 meaning, renamed fields moved); packages/core/test/migrations.test.ts keeps frozen v1
 * documents of every kind and checks that they keep opening, with the same meaning.
 */

/** A JSON document of a scene, before validation. */
export type SceneDocument = Record<string, unknown>;

/** Turns a document of version N into the equivalent document of version N + 1. Must not mutate its input. */
export type SceneMigration = (document: Readonly<SceneDocument>) => SceneDocument;

/** The oldest scene format version this animlab opens. */
export const OLDEST_SCENE_FORMAT_VERSION = 1;

/** `SCENE_MIGRATIONS[n]` migrates version n to n + 1; one entry per version below the current. */
export const SCENE_MIGRATIONS: Readonly<Record<number, SceneMigration>> = Object.freeze({});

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
