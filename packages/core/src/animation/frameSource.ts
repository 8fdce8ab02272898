import type { Drawing } from "../render/drawing.js";
import { drawingToSvg } from "../render/svg.js";
import { type AnimationSettings, validateAnimationSettings } from "./settings.js";

/**
 * The frames of an animation, as every output (GIF, video, PNG sequence; studio and CLI) reads
 * them. A frame is a standalone SVG document built by core's one picture pipeline (a `Drawing`
 * turned into SVG by `drawingToSvg`), so each output rasterises the same picture the studio
 * shows. Frames are deterministic: the same index always gives the same SVG.
 */
export interface FrameSource {
  /** Frames to output; indices run from 0 to frameCount − 1. */
  readonly frameCount: number;
  /** Picture size in pixels; every frame has it. */
  readonly width: number;
  readonly height: number;
  /** The rate the frames are shown at (a video's frame rate, a GIF's delays). */
  readonly fps: number;
  /** A cyclic animation: players repeat it (a GIF loops forever; otherwise it plays once). */
  readonly loop: boolean;
  /** The content time in seconds of frame `index`. */
  frameTime(index: number): number;
  /** Frame `index` as an SVG document of width × height pixels. */
  frameSvg(index: number): string;
}

/**
 * What drawingFrameSource needs: the export settings (size, fps, duration, range, loop) and the
 * function that draws one frame.
 */
export interface DrawingFrameSourceOptions {
  settings: AnimationSettings;
  /** The SVG documents' accessible title. */
  title?: string;
  /**
   * Draws the frame at `time` seconds (`index` is the frame's index in the whole animation).
   * Must return a drawing of the settings' size.
   */
  draw(time: number, index: number): Drawing;
}

/**
 * A FrameSource from a function that draws the picture at a time: the way every lab makes its
 * animation (validates the settings; throws AnimlabInputError naming a bad field).
 */
export function drawingFrameSource(options: DrawingFrameSourceOptions): FrameSource {
  const { width, height, timing } = validateAnimationSettings(options.settings);
  const { draw, title } = options;
  return {
    frameCount: timing.frameCount,
    width,
    height,
    fps: timing.fps,
    loop: timing.loop,
    frameTime: (index) => timing.frameTime(index),
    frameSvg(index) {
      const drawing = draw(timing.frameTime(index), timing.firstFrame + index);
      if (drawing.width !== width || drawing.height !== height) {
        throw new Error(
          `frame ${index} was drawn at ${drawing.width} × ${drawing.height} px, not the animation's ${width} × ${height}`,
        );
      }
      return drawingToSvg(drawing, title);
    },
  };
}
