/** The Export animation dialog: fields, summary, progress and messages; the encoders' errors. */
import { courseTerms } from "@animlab/core";

const { keyframe } = courseTerms;

export const exportDialog = {
  title: "Export animation",
  animation: "Animation",
  format: "Format",
  fps: "Frames per second",
  duration: "Duration (s)",
  size: "Size (px)",
  width: "Width in pixels",
  height: "Height in pixels",
  loop: "Loop",
  loopHint: "cyclic: the end frame is left out; a GIF repeats forever",
  export: "Export",
  close: "Close",
  cancel: "Cancel",
  animations: {
    tension: "τ sweep (0 → 1)",
    motion: "The motion (the object along the path)",
    morph: `The morph (${keyframe.en} to ${keyframe.en})`,
  },
  formats: {
    gif: "GIF",
    webm: "WebM (VP9)",
    mp4: "MP4 (H.264)",
    avi: "AVI (Motion JPEG)",
    "png-zip": "PNG sequence (.zip)",
    svg: "Animated SVG (SMIL)",
  },
  noAnimation: "A {{kind}} scene has no animation to export yet.",
  newScene: "new",
  summary_one: "{{count}} frame · {{width}} × {{height}} px · {{duration}} s at {{fps}} fps",
  summary_other: "{{count}} frames · {{width}} × {{height}} px · {{duration}} s at {{fps}} fps",
  gifWarning:
    "GIF players show frames shorter than 20 ms ({{fps}} fps) at about 100 ms each; use at most 50 fps for a GIF, or a video format",
  withWarning: "{{summary}}. {{warning}}",
  exporting: "Exporting {{name}}…",
  progress: "{{done}} / {{total}} frames",
  progressLeft: "{{done}} / {{total}} frames · {{left}}",
  exported_one: "Exported {{name}} ({{count}} frame, {{width}} × {{height}} px)",
  exported_other: "Exported {{name}} ({{count}} frames, {{width}} × {{height}} px)",
  cancelled: "Export cancelled: nothing was downloaded.",
  failed: "Export failed: {{message}}",
  timeLeft: {
    lessThanSecond: "less than 1 s left",
    seconds: "about {{seconds}} s left",
    minutes: "about {{minutes}} min left",
    minutesSeconds: "about {{minutes}} min {{seconds}} s left",
  },
  errors: {
    unknownFormat: "unknown animation format {{id}}",
    aviFps: "fps must be a positive number; got {{fps}}",
    aviSize: "{{field}} must be a whole number of pixels in [1, 65535]; got {{value}}",
    aviNotJpeg: "frame {{index}} is not a JPEG picture (no FF D8 start marker)",
    aviTooLarge: "the AVI would pass 4 GiB, RIFF's limit: export fewer or smaller frames",
    aviLayout: "AVI layout error: wrote {{at}} of {{total}} bytes",
    animatedSvgKind: "an animated SVG shows a morph or a motion; this is a {{kind}} scene",
    noJpeg: "the canvas produced no JPEG",
    aviCancelled: "the AVI export was cancelled",
    noPng: "the canvas produced no PNG",
    noCanvas: "this browser gives no 2D canvas",
    noWebCodecs:
      "{{name}} is unavailable: this browser has no WebCodecs VideoEncoder. Export a GIF or PNG frames instead.",
    evenSize: "{{name}} needs an even width and height; {{width}} × {{height}} is not.",
    codecUnsupported:
      "{{name}} is unavailable: this browser's VideoEncoder does not support {{codec}} at {{width}} × {{height}}, {{fps}} fps.",
    noMuxerFile: "the {{name}} muxer produced no file",
  },
} as const;
