import { AnimlabInputError, describeValue } from "@animlab/core";
import { ANIMATION_DEFAULTS, type AnimationSettings, type FrameSource } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { inputErrorText, optionErrorText } from "../i18n/coreErrors.js";
import { t } from "../i18n/index.js";

/** The animation options of `animlab render` as commander gives them (unparsed text). */
export interface AnimationOptionText {
  fps?: string;
  duration?: string;
  frames?: string;
  size?: string;
  loop?: boolean;
}

/**
 * The command-line option of each settings field, for error messages: the option as the user
 * typed it (its name, and its text when the field's own name is not the option's), and the field
 * in words ("--frames 36:36: the first frame must be …", not "firstFrame must be …").
 */
const OPTION_OF_FIELD: Record<
  string,
  { option: string; text: keyof AnimationOptionText; words?: () => string; bare?: () => string }
> = {
  fps: { option: "--fps", text: "fps" },
  duration: { option: "--duration", text: "duration" },
  firstFrame: {
    option: "--frames",
    text: "frames",
    words: () => t("messages:options.fieldFirstFrame"),
    bare: () => t("messages:options.bareFirstFrame"),
  },
  lastFrame: {
    option: "--frames",
    text: "frames",
    words: () => t("messages:options.fieldLastFrame"),
    bare: () => t("messages:options.bareLastFrame"),
  },
  frame: {
    option: "--frames",
    text: "frames",
    words: () => t("messages:options.fieldFrame"),
    bare: () => t("messages:options.bareFrame"),
  },
  width: {
    option: "--size",
    text: "size",
    words: () => t("messages:options.fieldWidth"),
    bare: () => t("messages:options.bareWidth"),
  },
  height: {
    option: "--size",
    text: "size",
    words: () => t("messages:options.fieldHeight"),
    bare: () => t("messages:options.bareHeight"),
  },
  loop: { option: "--loop", text: "loop" },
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
    if (!match) throw badOption("--size", options.size, t("messages:options.sizeShape"));
    settings.width = Number(match[1]);
    settings.height = Number(match[2]);
  }
  if (options.frames !== undefined) {
    const text = options.frames.trim();
    const match = /^(\d*):(\d*)$/.exec(text) ?? /^(\d+)$/.exec(text);
    if (!match || (match[1] === "" && match[2] === "")) {
      throw badOption("--frames", options.frames, t("messages:options.framesShape"));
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
 * one-line CliError naming the command-line option as the user typed it, with exit code 2.
 */
export function buildSource(build: () => FrameSource, options: AnimationOptionText = {}): FrameSource {
  try {
    return build();
  } catch (error) {
    if (error instanceof AnimlabInputError) throw animationOptionError(error, options);
    throw error;
  }
}

/**
 * The CliError (exit 2) for core's refusal of an animation setting, in the user's terms: a field
 * whose name is the option's (fps, duration) reads `--fps: fps must be …`; the others name the
 * option with the text typed and the field in words: `--frames 36:36: the first frame must be an
 * integer in [0, 24]; got 36`, `--size 8x8: the width must be …`. A field no option sets (the
 * scene's own display size when --size was not given) is named as the scene's.
 */
export function animationOptionError(error: AnimlabInputError, options: AnimationOptionText): CliError {
  const known = OPTION_OF_FIELD[error.field];
  if (!known) return new CliError(inputErrorText(error), EXIT_BAD_INPUT);
  const typed = options[known.text];
  if (known.words === undefined) return new CliError(optionErrorText(known.option, error), EXIT_BAD_INPUT);
  const facts = { allowed: error.allowed, value: describeValue(error.value) };
  if (typeof typed !== "string")
    return new CliError(
      t("messages:options.displayMustBe", { field: known.bare?.() ?? known.words(), ...facts }),
      EXIT_BAD_INPUT,
    );
  return new CliError(
    t("messages:options.mustBe", { option: known.option, typed, field: known.words(), ...facts }),
    EXIT_BAD_INPUT,
  );
}

function number(option: string, text: string): number {
  const value = text.trim() === "" ? Number.NaN : Number(text);
  if (!Number.isFinite(value)) throw badOption(option, text, t("messages:options.aNumber"));
  return value;
}

function badOption(option: string, text: string, expected: string): CliError {
  return new CliError(
    t("messages:options.expected", { option, expected, value: JSON.stringify(text) }),
    EXIT_BAD_INPUT,
  );
}
