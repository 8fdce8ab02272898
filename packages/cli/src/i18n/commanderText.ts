/**
 * commander 14 in the CLI's language. What commander allows, and how:
 *
 * - Help headings ("Usage:", "Options:", "Arguments:", "Commands:", "Global Options:") go
 *   through `Help.styleTitle`, which `configureHelp` replaces (localizedHelp).
 * - The "(default: …)", "(choices: …)" notes come from `Help.optionDescription` and
 *   `argumentDescription`, replaced the same way.
 * - The help option's, the help command's and `--version`'s descriptions are arguments of
 *   `helpOption`, `helpCommand` and `version` (main.ts passes catalog text).
 * - The line after an error is `showHelpAfterError`'s text (catalog text).
 * - Column widths and wrapping: `Help.displayWidth` counts a CJK character as two columns (a
 *   terminal draws it so) and `Help.boxWrap` may break between CJK characters, which have no
 *   spaces between them (both replaced).
 *
 * What commander does not allow through a public hook: its parse errors ("error: unknown option
 * '--x'", missing arguments, too many arguments, invalid option values) are English sentences
 * built inside undocumented methods of Command. LocalizedCommand overrides those methods
 * (`unknownOption`, `unknownCommand`, `missingArgument`, `optionMissingArgument`,
 * `missingMandatoryOptionValue`, `_excessArguments`, `_callParseArg`), with the same
 * conditions and error codes, and builds the sentence from the catalog and the structured
 * values commander hands them (the flag, the Option, the Argument), never from commander's
 * English text. They are commander 14.0.3 internals (the version is pinned); the CLI tests of
 * each error in zh-CN and en fail if a commander update renames them. Not translated: the
 * usage line's tokens `[options]`, `[command]`, `<scene>` (syntax the user types).
 */
import { type Argument, Command, type Help, Option } from "commander";
import { t } from "./index.js";
import { suggestSimilar } from "./suggestSimilar.js";

/** The private fields of commander's Command that the error methods read (commander 14.0.3). */
interface CommandInternals {
  _allowUnknownOption: boolean;
  _allowExcessArguments: boolean;
  _showSuggestionAfterError: boolean;
  _enablePositionalOptions: boolean;
}

function internals(command: Command): CommandInternals {
  return command as unknown as CommandInternals;
}

function didYouMean(similar: readonly string[]): string {
  return similar.length === 0
    ? ""
    : `\n${t("help:commander.didYouMean", { count: similar.length, candidates: similar.join(", ") })}`;
}

/** A commander Command whose parse errors are the catalog's (see the module comment). */
export class LocalizedCommand extends Command {
  override createCommand(name?: string): Command {
    return new LocalizedCommand(name);
  }

  unknownOption(flag: string): void {
    if (internals(this)._allowUnknownOption) return;
    let similar: string[] = [];
    if (flag.startsWith("--") && internals(this)._showSuggestionAfterError) {
      // The options of this command and of its ancestors (as commander looks them up).
      const candidates: string[] = [];
      let command: Command | null = this;
      do {
        for (const option of command.createHelp().visibleOptions(command))
          if (option.long) candidates.push(option.long);
        command = internals(command)._enablePositionalOptions ? null : command.parent;
      } while (command);
      similar = suggestSimilar(flag, candidates);
    }
    this.error(`${t("help:commander.unknownOption", { flag })}${didYouMean(similar)}`, {
      code: "commander.unknownOption",
    });
  }

  unknownCommand(): void {
    const name = this.args[0] ?? "";
    let similar: string[] = [];
    if (internals(this)._showSuggestionAfterError) {
      const candidates: string[] = [];
      for (const command of this.createHelp().visibleCommands(this)) {
        candidates.push(command.name());
        if (command.alias()) candidates.push(command.alias());
      }
      similar = suggestSimilar(name, candidates);
    }
    this.error(`${t("help:commander.unknownCommand", { name })}${didYouMean(similar)}`, {
      code: "commander.unknownCommand",
    });
  }

  missingArgument(name: string): void {
    this.error(t("help:commander.missingArgument", { name }), { code: "commander.missingArgument" });
  }

  optionMissingArgument(option: Option): void {
    this.error(t("help:commander.optionMissingArgument", { flags: option.flags }), {
      code: "commander.optionMissingArgument",
    });
  }

  missingMandatoryOptionValue(option: Option): void {
    this.error(t("help:commander.missingMandatoryOptionValue", { flags: option.flags }), {
      code: "commander.missingMandatoryOptionValue",
    });
  }

  _excessArguments(received: readonly string[]): void {
    if (internals(this)._allowExcessArguments) return;
    const expected = this.registeredArguments.length;
    const where = this.parent ? t("help:commander.excessArgumentsFor", { name: this.name() }) : "";
    // Plural by the number expected, as commander's "Expected 1 argument" / "2 arguments".
    this.error(
      t("help:commander.excessArguments", { count: expected, expected, where, received: received.length }),
      { code: "commander.excessArguments" },
    );
  }

  /** commander's parse of an option or argument value; a refusal names it in the catalog's words. */
  _callParseArg(target: Option | Argument, value: string, previous: unknown, _english: string): unknown {
    try {
      return target.parseArg?.(value, previous);
    } catch (error) {
      const failure = error as { code?: string; exitCode?: number; message: string };
      if (failure.code !== "commander.invalidArgument") throw error;
      const message =
        target instanceof Option
          ? t("help:commander.invalidOptionArgument", { flags: target.flags, value, reason: failure.message })
          : t("help:commander.invalidArgument", { name: target.name(), value, reason: failure.message });
      this.error(message, {
        code: failure.code,
        ...(failure.exitCode ? { exitCode: failure.exitCode } : {}),
      });
    }
  }
}

/**
 * East Asian Wide and Fullwidth characters (Unicode UAX #11): Hangul Jamo, CJK radicals to Yi,
 * Hangul syllables, CJK compatibility ideographs, vertical and compatibility forms, fullwidth
 * forms, and the supplementary ideographic planes. A terminal draws each in two columns.
 */
const WIDE =
  /[\u1100-\u115F\u2E80-\u303E\u3041-\uA4CF\uAC00-\uD7A3\uF900-\uFAFF\uFE30-\uFE4F\uFF00-\uFF60\uFFE0-\uFFE6\u{20000}-\u{3FFFD}]/u;
const WIDE_ALL = new RegExp(WIDE.source, "gu");
/** SGR escape sequences (colours), which take no columns. */
const SGR = new RegExp(`${String.fromCharCode(27)}\\[\\d*(;\\d*)*m`, "g");

/** Columns `text` takes on a terminal: a wide character counts 2, an SGR sequence 0. */
export function displayWidth(text: string): number {
  const plain = text.replace(SGR, "");
  return [...plain].length + (plain.match(WIDE_ALL)?.length ?? 0);
}

/**
 * Chunks a line may break between: a run of non-wide, non-space characters, or one wide
 * character, with the closing punctuation after it (a line never starts with ，。、：）…) and
 * the spaces before it.
 */
const CHUNK = new RegExp(
  `\\s*(?:${WIDE.source}|[^\\s\\u1100-\\u115F\\u2E80-\\uA4CF\\uAC00-\\uD7A3\\uF900-\\uFAFF\\uFE30-\\uFE4F\\uFF00-\\uFF60\\uFFE0-\\uFFE6]+)[，。、；：！？）」』]*`,
  "gu",
);

/** commander's boxWrap (greedy, by display width), breaking between CJK characters too. */
export function boxWrap(text: string, width: number, minWidthToWrap = 40): string {
  if (width < minWidthToWrap) return text;
  const lines: string[] = [];
  for (const line of text.split(/\r\n|\n/)) {
    const chunks = line.match(CHUNK);
    if (chunks === null) {
      lines.push("");
      continue;
    }
    let current = chunks[0]!;
    let currentWidth = displayWidth(current);
    for (const chunk of chunks.slice(1)) {
      const chunkWidth = displayWidth(chunk);
      if (currentWidth + chunkWidth <= width) {
        current += chunk;
        currentWidth += chunkWidth;
        continue;
      }
      lines.push(current);
      current = chunk.trimStart();
      currentWidth = displayWidth(current);
    }
    lines.push(current);
  }
  return lines.join("\n");
}

const HEADINGS: Record<string, () => string> = {
  "Usage:": () => t("help:headings.usage"),
  "Options:": () => t("help:headings.options"),
  "Arguments:": () => t("help:headings.arguments"),
  "Commands:": () => t("help:headings.commands"),
  "Global Options:": () => t("help:headings.globalOptions"),
};

/** The notes after a description: "(default: 1)" and "(choices: …)", in the catalog's words. */
function withNotes(description: string, notes: string[]): string {
  if (notes.length === 0) return description;
  const extra = `(${notes.join(", ")})`;
  return description ? `${description} ${extra}` : extra;
}

/** `configureHelp`'s settings: headings, notes, widths and wrapping in the CLI's language. */
export function localizedHelp(): Partial<Help> {
  return {
    // A command's help lists the program's options too (--lang), under "Global Options:".
    showGlobalOptions: true,
    styleTitle: (title: string) => HEADINGS[title]?.() ?? title,
    displayWidth,
    boxWrap(this: Help, text: string, width: number) {
      return boxWrap(text, width, this.minWidthToWrap);
    },
    optionDescription(option: Option) {
      const notes: string[] = [];
      if (option.argChoices)
        notes.push(
          t("help:extra.choices", { values: option.argChoices.map((c) => JSON.stringify(c)).join(", ") }),
        );
      const showDefault =
        option.required ||
        option.optional ||
        (option.isBoolean() && typeof option.defaultValue === "boolean");
      if (option.defaultValue !== undefined && showDefault)
        notes.push(
          t("help:extra.default", {
            value: option.defaultValueDescription || JSON.stringify(option.defaultValue),
          }),
        );
      if (option.presetArg !== undefined && option.optional)
        notes.push(t("help:extra.preset", { value: JSON.stringify(option.presetArg) }));
      if (option.envVar !== undefined) notes.push(t("help:extra.env", { name: option.envVar }));
      return withNotes(option.description, notes);
    },
    argumentDescription(argument: Argument) {
      const notes: string[] = [];
      if (argument.argChoices)
        notes.push(
          t("help:extra.choices", { values: argument.argChoices.map((c) => JSON.stringify(c)).join(", ") }),
        );
      if (argument.defaultValue !== undefined)
        notes.push(
          t("help:extra.default", {
            value: argument.defaultValueDescription || JSON.stringify(argument.defaultValue),
          }),
        );
      return withNotes(argument.description, notes);
    },
  };
}
