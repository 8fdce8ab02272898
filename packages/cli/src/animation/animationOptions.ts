import { AnimlabInputError } from "@animlab/core";
import { ANIMATION_DEFAULTS, type AnimationSettings, type FrameSource } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";

/** The animation options of `animlab render` as commander gives them (unparsed text). */
export interface AnimationOptionText {
  fps?: string;
  duration?: string;
  frames?: string;
  size?: string;
  loop?: boolean;
}

/** Command-line option of each settings field, for error messages. */
const OPTION_OF_FIELD: Record<string, string> = {
  fps: "--fps",
  duration: "--duration",
  firstFrame: "--frames",
  lastFrame: "--frames",
  frame: "--frames",
  width: "--size",
  height: "--size",
  loop: "--loop",
};

/** The options that only an animated output takes, by their commander attribute names. */
export const ANIMATION_ONLY_OPTIONS = ["fps", "duration", "frames", "size", "loop", "animate"] as const;

/**
 * Parses the option text into settings (defaults: the scene's own timing where its animation has
 * one (a motion's duration and fps), else ANIMATION_DEFAULTS; the scene's display size). Text that is not a number or a WIDTHxHEIGHT / first:last pair is refused here; the
 * values themselves are checked by core when the frame source is built (see {@link buildSource}).
 */
export function parseAnimationOptions(
  options: AnimationOptionText,
  sceneSize: { width: number; height: number },
  sceneTiming: Partial<Pick<AnimationSettings, "fps" | "duration" | "loop">> = {},
): AnimationSettings {
  const defaults = { ...ANIMATION_DEFAULTS, ...sceneTiming };
  const settings: AnimationSettings = {
    width: sceneSize.width,
    height: sceneSize.height,
    fps: options.fps === undefined ? defaults.fps : number("--fps", options.fps),
    duration: options.duration === undefined ? defaults.duration : number("--duration", options.duration),
    loop: options.loop ?? defaults.loop,
  };
  if (options.size !== undefined) {
    const match = /^(\d+)[x×](\d+)$/i.exec(options.size.trim());
    if (!match) throw badOption("--size", options.size, "WIDTHxHEIGHT in pixels, like 640x480");
    settings.width = Number(match[1]);
    settings.height = Number(match[2]);
  }
  if (options.frames !== undefined) {
    const text = options.frames.trim();
    const match = /^(\d*):(\d*)$/.exec(text) ?? /^(\d+)$/.exec(text);
    if (!match || (match[1] === "" && match[2] === "")) {
      throw badOption(
        "--frames",
        options.frames,
        "first:last frame numbers like 0:23 (either may be left out), or one frame",
      );
    }
    const first = match[1]!;
    const last = match[2] ?? first;
    if (first !== "") settings.firstFrame = Number(first);
    if (last !== "") settings.lastFrame = Number(last);
  }
  return settings;
}

/**
 * Builds a frame source; core's AnimlabInputError (which names the field and value) becomes a
 * one-line CliError naming the command-line option too, with exit code 2.
 */
export function buildSource(build: () => FrameSource): FrameSource {
  try {
    return build();
  } catch (error) {
    if (error instanceof AnimlabInputError) {
      const option = OPTION_OF_FIELD[error.field];
      throw new CliError(option ? `${option}: ${error.message}` : error.message, EXIT_BAD_INPUT);
    }
    throw error;
  }
}

function number(option: string, text: string): number {
  const value = text.trim() === "" ? Number.NaN : Number(text);
  if (!Number.isFinite(value)) throw badOption(option, text, "a number");
  return value;
}

function badOption(option: string, text: string, expected: string): CliError {
  return new CliError(`${option}: expected ${expected}; got ${JSON.stringify(text)}`, EXIT_BAD_INPUT);
}
