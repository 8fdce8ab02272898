import type { z } from "zod";
import { describeValue } from "../errors.js";
import { migrateSceneDocument } from "./migrations.js";
import { type Scene, sceneSchema } from "./schema.js";

/** One problem found in a scene: the JSON path of the field, and what is wrong. */
export interface SceneIssue {
  /** JSON path such as `path.points[3][1]` (empty for the whole document). */
  path: string;
  message: string;
}

/** A scene that failed validation, with every problem found. */
export class SceneValidationError extends Error {
  override readonly name = "SceneValidationError";
  readonly issues: SceneIssue[];
  constructor(issues: SceneIssue[], source?: string) {
    const where = source ? `${source}: ` : "";
    const first = issues[0];
    const more = issues.length > 1 ? ` (and ${issues.length - 1} more)` : "";
    super(`${where}invalid scene: ${first ? formatIssue(first) : "unknown problem"}${more}`);
    this.issues = issues;
  }
}

/**
 * One validation issue as a line of text: `path.points[3][1]: message`, or the message alone for
 * the document itself.
 */
export function formatIssue(issue: SceneIssue): string {
  return issue.path ? `${issue.path}: ${issue.message}` : issue.message;
}

/** `["path", "points", 3, 1]` -> `path.points[3][1]`. */
export function formatJsonPath(path: ReadonlyArray<PropertyKey>): string {
  let out = "";
  for (const key of path) {
    if (typeof key === "number") out += `[${key}]`;
    else out += out ? `.${String(key)}` : String(key);
  }
  return out;
}

function valueAt(root: unknown, path: ReadonlyArray<PropertyKey>): { found: boolean; value: unknown } {
  let node: unknown = root;
  for (const key of path) {
    if (node === null || typeof node !== "object" || !(key in (node as object)))
      return { found: false, value: undefined };
    node = (node as Record<PropertyKey, unknown>)[key];
  }
  return { found: true, value: node };
}

function toSceneIssues(error: z.ZodError, input: unknown): SceneIssue[] {
  const issues: SceneIssue[] = [];
  for (const issue of error.issues) {
    if (issue.code === "unrecognized_keys") {
      for (const key of issue.keys) {
        issues.push({ path: formatJsonPath([...issue.path, key]), message: `unknown field "${key}"` });
      }
      continue;
    }
    if (issue.code === "invalid_union" && "note" in issue && issue.note === "No matching discriminator") {
      const { value } = valueAt(input, issue.path);
      issues.push({
        path: formatJsonPath(issue.path),
        message: `${issue.message} (got ${describeValue(value)})`,
      });
      continue;
    }
    const { found, value } = valueAt(input, issue.path);
    const got = found ? ` (got ${describeValue(value)})` : " (missing)";
    issues.push({
      path: formatJsonPath(issue.path),
      message: `${issue.message}${issue.code === "custom" ? "" : got}`,
    });
  }
  return issues;
}

/**
 * Validates a parsed JSON value as a scene and applies defaults. A file of an older format
 * version is first migrated to the current one (scene/migrations.ts); a newer version is refused
 * at `version`. Throws a {@link SceneValidationError} listing every problem, each with its JSON
 * path (of the migrated document).
 */
export function parseScene(input: unknown, source?: string): Scene {
  const migrated = migrateSceneDocument(input);
  if (!migrated.ok) throw new SceneValidationError([migrated.issue], source);
  const result = sceneSchema.safeParse(migrated.document);
  if (!result.success) throw new SceneValidationError(toSceneIssues(result.error, migrated.document), source);
  return result.data;
}

/** Parses scene JSON text; a syntax error is reported as a scene issue with the position. */
export function parseSceneText(text: string, source?: string): Scene {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new SceneValidationError(
      [{ path: "", message: `not valid JSON: ${(error as Error).message}` }],
      source,
    );
  }
  return parseScene(json, source);
}

/** Validates without throwing: the problems found, empty when the scene is valid. */
export function validateScene(input: unknown): SceneIssue[] {
  const migrated = migrateSceneDocument(input);
  if (!migrated.ok) return [migrated.issue];
  const result = sceneSchema.safeParse(migrated.document);
  return result.success ? [] : toSceneIssues(result.error, migrated.document);
}

/**
 * Parses a scene and requires one kind, for a lab that opens only its own scenes: a scene of
 * another kind is a validation error at `kind` naming both.
 */
export function parseSceneOfKind<K extends Scene["kind"]>(
  input: unknown,
  kind: K,
  source?: string,
): Extract<Scene, { kind: K }> {
  const scene = parseScene(input, source);
  if (scene.kind !== kind) {
    throw new SceneValidationError(
      [{ path: "kind", message: `expected a "${kind}" scene here, got "${scene.kind}"` }],
      source,
    );
  }
  return scene as Extract<Scene, { kind: K }>;
}
