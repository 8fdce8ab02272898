import { t } from "../i18n/index.js";
/** The files the studio's "Export animation…" dialog writes (their names: the export catalog's `formats`). */
export type AnimationFormat = "gif" | "webm" | "mp4" | "avi" | "png-zip" | "svg";

export interface AnimationFormatInfo {
  id: AnimationFormat;
  /** File name ending, with the dot. */
  extension: string;
  mimeType: string;
}

export const ANIMATION_FORMATS: readonly AnimationFormatInfo[] = [
  { id: "gif", extension: ".gif", mimeType: "image/gif" },
  { id: "webm", extension: ".webm", mimeType: "video/webm" },
  { id: "mp4", extension: ".mp4", mimeType: "video/mp4" },
  { id: "avi", extension: ".avi", mimeType: "video/x-msvideo" },
  { id: "png-zip", extension: "-frames.zip", mimeType: "application/zip" },
  { id: "svg", extension: ".svg", mimeType: "image/svg+xml" },
];

export function formatInfo(id: AnimationFormat): AnimationFormatInfo {
  const info = ANIMATION_FORMATS.find((format) => format.id === id);
  if (!info) throw new Error(t("export:errors.unknownFormat", { id }));
  return info;
}
