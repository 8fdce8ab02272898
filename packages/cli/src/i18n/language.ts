import type { Language } from "@animlab/core";

/** The languages the CLI speaks, as `--lang` takes them. */
export const LANGUAGES: readonly Language[] = ["en", "zh-CN"];

/**
 * The language a POSIX locale name asks for, or null when it names none the CLI speaks.
 *
 * A locale is `language[_territory][.codeset][@modifier]` (POSIX.1-2017 §8.2, e.g. `zh_CN.UTF-8`);
 * the codeset and modifier are dropped and `_` is read as `-`, so `zh_CN.UTF-8`, `zh_CN`,
 * `zh-CN`, `zh_SG`, `zh-Hans` and a bare `zh` are 简体中文. Traditional-Chinese locales (`zh_TW`,
 * `zh_HK`, `zh_MO`, `zh-Hant`) are 简体中文 too: the CLI has no Traditional catalog, a reader of
 * Traditional Chinese reads Simplified far more easily than English, and the course's terms are
 * the guide's (mainland) terms; `--lang en` gives English. `C`, `POSIX`, an empty value and every
 * other language are null (the caller falls back to English).
 */
export function languageOfLocale(locale: string): Language | null {
  const name = locale.split(/[.@]/, 1)[0]!.replaceAll("_", "-").toLowerCase();
  if (name === "en" || name.startsWith("en-")) return "en";
  if (name === "zh" || name.startsWith("zh-")) return "zh-CN";
  return null;
}

/**
 * The language the environment asks for: the first of LC_ALL, LC_MESSAGES and LANG that is set
 * and not empty decides (POSIX precedence for message catalogs); a locale the CLI has no catalog
 * for, or none set, is English. GNU's LANGUAGE priority list is not read.
 */
export function languageOfEnvironment(env: Readonly<Record<string, string | undefined>>): Language {
  for (const name of ["LC_ALL", "LC_MESSAGES", "LANG"] as const) {
    const value = env[name];
    if (value !== undefined && value !== "") return languageOfLocale(value) ?? "en";
  }
  return "en";
}

/** `--lang`'s value when it is one the CLI speaks, else null (the caller names the choices). */
export function languageOfOption(value: string): Language | null {
  return (LANGUAGES as readonly string[]).includes(value) ? (value as Language) : null;
}

/**
 * The value of a global `--lang` in `argv` (`--lang zh-CN` or `--lang=zh-CN`) before the program
 * is built (its help text is in that language), or undefined; arguments after `--` are operands.
 * A `--lang` with no value is left to commander ("argument missing").
 */
export function langArgument(argv: readonly string[]): string | undefined {
  let found: string | undefined;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (arg === "--") break;
    if (arg === "--lang" && i + 1 < argv.length) found = argv[++i];
    else if (arg.startsWith("--lang=")) found = arg.slice("--lang=".length);
  }
  return found;
}
