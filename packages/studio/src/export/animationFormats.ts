/** The files the studio's "Export animation…" dialog writes. */
export type AnimationFormat = "gif" | "webm" | "mp4" | "avi" | "png-zip" | "svg";

export interface AnimationFormatInfo {
  id: AnimationFormat;
  label: string;
  /** File name ending, with the dot. */
  extension: string;
  mimeType: string;
}

export const ANIMATION_FORMATS: readonly AnimationFormatInfo[] = [
  { id: "gif", label: "GIF", extension: ".gif", mimeType: "image/gif" },
  { id: "webm", label: "WebM (VP9)", extension: ".webm", mimeType: "video/webm" },
  { id: "mp4", label: "MP4 (H.264)", extension: ".mp4", mimeType: "video/mp4" },
  { id: "avi", label: "AVI (Motion JPEG)", extension: ".avi", mimeType: "video/x-msvideo" },
  { id: "png-zip", label: "PNG sequence (.zip)", extension: "-frames.zip", mimeType: "application/zip" },
  { id: "svg", label: "Animated SVG (SMIL)", extension: ".svg", mimeType: "image/svg+xml" },
];

export function formatInfo(id: AnimationFormat): AnimationFormatInfo {
  const info = ANIMATION_FORMATS.find((format) => format.id === id);
  if (!info) throw new Error(`unknown animation format ${id}`);
  return info;
}
