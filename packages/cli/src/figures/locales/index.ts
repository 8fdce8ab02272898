/**
 * The texts of `animlab figures` (captions, titles, legends, tables, index.html): the `figures`
 * namespace of the CLI's catalogs (i18n/locales/en/figures.ts and zh-CN/figures.ts, one
 * i18next instance with typed keys: i18n/index.ts). A figure module takes the namespace with
 * its language fixed (`m("path.referenceCaption", { tau, points, grain })`), so a figure set is
 * written in the language asked for whatever the process's language is.
 */
import type { Drawing, Language } from "@animlab/core";
import type { TFunction } from "i18next";
import { CliError, EXIT_BAD_INPUT } from "../../exitCodes.js";
import { fixedT } from "../../i18n/index.js";
import { languageOfEnvironment, languageOfOption } from "../../i18n/language.js";
import { figures as english } from "../../i18n/locales/en/figures.js";

/** The figures' texts in one language: the `figures` namespace with that language fixed. */
export type FiguresMessages = TFunction<"figures">;

/** The figures' texts in `language`. */
export function figuresMessages(language: Language): FiguresMessages {
  return fixedT(language, "figures");
}

/** `--lang` as given (en or zh-CN), else the environment's language; another value is refused. */
export function figuresLanguage(
  option: string | undefined,
  env: Readonly<Record<string, string | undefined>> = process.env,
): Language {
  if (option === undefined) return languageOfEnvironment(env);
  const language = languageOfOption(option);
  if (language !== null) return language;
  throw new CliError(
    figuresMessages(languageOfEnvironment(env))("errors.language", { option }),
    EXIT_BAD_INPUT,
  );
}

type ExampleTitle = keyof typeof english.exampleTitles;
const EXAMPLE_OF_TITLE = new Map<string, ExampleTitle>(
  (Object.entries(english.exampleTitles) as [ExampleTitle, string][]).map(([id, title]) => [title, id]),
);

/** A scene's title as the figures show it: a built-in example's in `m`'s language, else as written. */
export function sceneTitle(m: FiguresMessages, title: string): string {
  const id = EXAMPLE_OF_TITLE.get(title);
  return id === undefined ? title : m(`exampleTitles.${id}`);
}

type CoreText = keyof typeof english.coreTexts;
const CORE_TEXT_KEY = new Map<string, CoreText>(
  (Object.entries(english.coreTexts) as [CoreText, string][]).map(([key, text]) => [text, key]),
);

/**
 * The drawing with the English texts core draws (the `coreTexts` messages, looked up by their
 * English) in `m`'s language. Core's drawings take no option for these labels, so they are
 * replaced in the display list; other texts (point labels, numbers) stay as they are.
 */
export function translateCoreTexts<D extends Drawing>(drawing: D, m: FiguresMessages): D {
  return {
    ...drawing,
    shapes: drawing.shapes.map((shape) => {
      const key = shape.type === "text" ? CORE_TEXT_KEY.get(shape.text) : undefined;
      return key === undefined ? shape : { ...shape, text: m(`coreTexts.${key}`) };
    }),
  };
}
