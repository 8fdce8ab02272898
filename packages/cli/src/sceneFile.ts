import { readFileSync, statSync } from "node:fs";
import {
  featureSplineError,
  featureSplineProblem,
  parseSceneText,
  type Scene,
  SceneValidationError,
} from "@animlab/core";
import { CliError, EXIT_BAD_INPUT } from "./exitCodes.js";
import { inputErrorText, invalidSceneText, issueText } from "./i18n/coreErrors.js";
import { t } from "./i18n/index.js";

/** Scene files larger than this are refused before they are read (they are hand-edited JSON). */
export const MAX_SCENE_BYTES = 64 * 1024 * 1024;

/** Reads and validates a scene file; every failure is a {@link CliError} with exit code 2. */
export function readSceneFile(file: string): Scene {
  let text: string;
  try {
    const size = statSync(file).size;
    if (size > MAX_SCENE_BYTES)
      throw new CliError(
        t("messages:file.sceneTooLarge", { file, size, limit: MAX_SCENE_BYTES }),
        EXIT_BAD_INPUT,
      );
    text = readFileSync(file, "utf8");
  } catch (error) {
    if (error instanceof CliError) throw error;
    const code = (error as NodeJS.ErrnoException).code;
    const reason =
      code === "ENOENT"
        ? t("messages:file.noSuchFile")
        : code === "EISDIR"
          ? t("messages:file.isDirectory")
          : (error as Error).message;
    throw new CliError(t("messages:file.cannotReadScene", { file, reason }), EXIT_BAD_INPUT);
  }
  try {
    return parseSceneText(text, file);
  } catch (error) {
    if (error instanceof SceneValidationError)
      throw new CliError(invalidSceneText(error, file), EXIT_BAD_INPUT);
    throw error;
  }
}

/**
 * All problems of a scene file, one line each (for `animlab validate`): the schema's, and for a
 * valid morph scene that asks for the feature-spline method without the feature points it needs,
 * the refusal `render` and `sample` would give (core's rule, build/morphFeatureSpline.ts) — so
 * a file validate calls ok is one the other commands accept.
 */
export function sceneFileProblems(file: string): string[] {
  try {
    const scene = readSceneFile(file);
    const problem = scene.kind === "morph" ? featureSplineProblem(scene) : null;
    if (scene.kind === "morph" && problem) {
      const issue = inputErrorText(featureSplineError(scene, problem));
      return [t("messages:core.problemLine", { file, issue })];
    }
    return [];
  } catch (error) {
    if (error instanceof CliError) {
      // Re-read to list every issue rather than the summary line.
      try {
        parseSceneText(readFileSync(file, "utf8"), file);
      } catch (inner) {
        if (inner instanceof SceneValidationError)
          return inner.issues.map((issue) =>
            t("messages:core.problemLine", { file, issue: issueText(issue) }),
          );
      }
      return [error.message];
    }
    throw error;
  }
}
