import type { Drawing, Language } from "@animlab/core";
import { CliError, EXIT_BAD_INPUT } from "../../exitCodes.js";
import { en, type FiguresMessages } from "./en.js";
import { zhCN } from "./zh-CN.js";

export type { FiguresMessages } from "./en.js";

/** The figures' catalogs by language. */
export const FIGURES_CATALOGS: Readonly<Record<Language, FiguresMessages>> = { en, "zh-CN": zhCN };

/**
 * The language a POSIX locale (`zh_CN.UTF-8`, `en_US`, `C`) asks for: zh… is 简体中文, anything
 * else English. The first of LC_ALL, LC_MESSAGES and LANG that is set and not empty decides.
 */
export function languageOfEnvironment(env: Readonly<Record<string, string | undefined>>): Language {
  for (const name of ["LC_ALL", "LC_MESSAGES", "LANG"] as const) {
    const value = env[name];
    if (value === undefined || value === "") continue;
    const language = value.split(/[.@]/, 1)[0]!.replaceAll("_", "-").toLowerCase();
    return language === "zh" || language.startsWith("zh-") ? "zh-CN" : "en";
  }
  return "en";
}

/** `--lang` as given (en or zh-CN), else the environment's language; another value is refused. */
export function figuresLanguage(
  option: string | undefined,
  env: Readonly<Record<string, string | undefined>> = process.env,
): Language {
  if (option === undefined) return languageOfEnvironment(env);
  if (option === "en" || option === "zh-CN") return option;
  throw new CliError(FIGURES_CATALOGS[languageOfEnvironment(env)].errors.language(option), EXIT_BAD_INPUT);
}

/**
 * The drawing with the English texts core draws (en.ts `coreTexts`) in the catalog's language.
 * Core's drawings take no option for these labels, so they are replaced in the display list;
 * in English the drawing is returned as it is.
 */
export function translateCoreTexts<D extends Drawing>(drawing: D, m: FiguresMessages): D {
  if (m === en) return drawing;
  return {
    ...drawing,
    shapes: drawing.shapes.map((shape) =>
      shape.type === "text" && Object.hasOwn(m.coreTexts, shape.text)
        ? { ...shape, text: m.coreTexts[shape.text]! }
        : shape,
    ),
  };
}
