import type { Scene } from "@animlab/core";
import { t } from "../i18n/index.js";

/** The File System Access API's open picker (Chromium-based browsers; absent elsewhere). */
interface OpenFilePicker {
  showOpenFilePicker?: (options: {
    types: { description: string; accept: Record<string, string[]> }[];
    multiple: false;
  }) => Promise<FileSystemFileHandle[]>;
}

/** The browser can open a file so that Save writes back to it (the File System Access API). */
export function canWriteBack(): boolean {
  return typeof window !== "undefined" && typeof (window as OpenFilePicker).showOpenFilePicker === "function";
}

/** Asks for a scene file with the browser's picker; null when the user cancels. */
export async function pickSceneFile(): Promise<{ file: File; handle: FileSystemFileHandle } | null> {
  const picker = (window as OpenFilePicker).showOpenFilePicker;
  if (!picker) throw new Error(t("files.noPicker"));
  let handles: FileSystemFileHandle[];
  try {
    handles = await picker.call(window, {
      types: [{ description: t("files.pickerDescription"), accept: { "application/json": [".json"] } }],
      multiple: false,
    });
  } catch (error) {
    if (error instanceof DOMException && error.name === "AbortError") return null;
    throw error;
  }
  const handle = handles[0];
  if (!handle) return null;
  return { file: await handle.getFile(), handle };
}

/**
 * A scene file's text, as Save writes it: 2-space JSON and a final newline, without a relative
 * "$schema" (it would not resolve next to the saved file; the format is in "version", "kind").
 */
export function sceneFileText(scene: Scene): string {
  const { $schema: _relativeSchema, ...saved } = scene;
  return `${JSON.stringify(saved, null, 2)}\n`;
}

/**
 * Writes `text` over the file of `handle` (asking the browser's write permission when it has
 * not got it). The browser writes to a temporary file and swaps it in on close, so the file
 * is never left half written.
 */
export async function writeBack(handle: FileSystemFileHandle, text: string): Promise<void> {
  const permissions = handle as FileSystemFileHandle & {
    queryPermission?: (options: { mode: "readwrite" }) => Promise<PermissionState>;
    requestPermission?: (options: { mode: "readwrite" }) => Promise<PermissionState>;
  };
  if (
    permissions.queryPermission &&
    (await permissions.queryPermission({ mode: "readwrite" })) !== "granted"
  ) {
    const answer = await permissions.requestPermission?.({ mode: "readwrite" });
    if (answer !== "granted") throw new Error(t("files.noPermission", { name: handle.name }));
  }
  const writable = await handle.createWritable();
  await writable.write(text);
  await writable.close();
}
