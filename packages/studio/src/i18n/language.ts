/**
 * Which language the studio speaks: the one the user chose (remembered in localStorage), else
 * the browser's (`navigator.languages`: any zh* → 简体中文), else English.
 */

/** The languages the studio speaks. */
export const LANGUAGES = ["en", "zh-CN"] as const;
export type StudioLanguage = (typeof LANGUAGES)[number];

/** localStorage key of the chosen language. */
export const LANGUAGE_KEY = "animlab.language";

/** zh-CN if any of the browser's languages is Chinese (zh, zh-CN, zh-Hans, zh-TW, …), else en. */
export function browserLanguage(languages: readonly string[]): StudioLanguage {
  return languages.some((tag) => /^zh\b/i.test(tag)) ? "zh-CN" : "en";
}

function isLanguage(value: unknown): value is StudioLanguage {
  return (LANGUAGES as readonly unknown[]).includes(value);
}

function localStorageOrNull(): Storage | null {
  try {
    return typeof window === "undefined" ? null : window.localStorage;
  } catch {
    return null;
  }
}

/** The remembered choice, else the browser's language. */
export function initialLanguage(): StudioLanguage {
  let remembered: string | null | undefined;
  try {
    remembered = localStorageOrNull()?.getItem(LANGUAGE_KEY);
  } catch {
    remembered = null;
  }
  if (isLanguage(remembered)) return remembered;
  const languages = typeof navigator === "undefined" ? [] : (navigator.languages ?? [navigator.language]);
  return browserLanguage(languages);
}

/** Remembers `language` for the next visits; false if this browser refuses storage here. */
export function rememberLanguage(language: StudioLanguage): boolean {
  try {
    const storage = localStorageOrNull();
    if (!storage) return false;
    storage.setItem(LANGUAGE_KEY, language);
    return true;
  } catch {
    return false;
  }
}
