import { parseScene, type Scene } from "@animlab/core";
import { t } from "../i18n/index.js";

/** Scene files larger than this are refused before reading (a scene is a few kilobytes). */
export const MAX_SCENE_FILE_BYTES = 5 * 1024 * 1024;

/**
 * Reads and validates a scene file of any kind with core (the studio then opens it in the lab
 * of its kind, which may check more). Throws core's SceneValidationError (its message names the
 * JSON path of the problem and the value found) or an Error for unreadable files.
 */
export async function readSceneFile(file: File): Promise<Scene> {
  if (file.size > MAX_SCENE_FILE_BYTES) {
    throw new Error(t("files.tooLarge", { size: file.size, max: MAX_SCENE_FILE_BYTES }));
  }
  const text = await file.text();
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new Error(t("files.notJson", { message: (error as Error).message }));
  }
  return parseScene(json);
}
