/**
 * The studio's two languages, 简体中文 and English (issue 13 §1), through i18next.
 *
 * - Catalogs are TypeScript modules, one namespace per area: `locales/en/<area>.ts` and
 *   `locales/zh-CN/<area>.ts`; the zh-CN module is typed `Messages<typeof en.<area>>`, so a
 *   missing key is a type error, and the English catalogs are declared as i18next's
 *   `CustomTypeOptions.resources` below, so `t("motion:wrong.key")` is a type error too.
 * - Adding a namespace (e.g. `ffd`) is a two-line change: one export line in
 *   `locales/en/index.ts` and the same in `locales/zh-CN/index.ts` (plus the two catalog files).
 * - The course's terms are written once, in @animlab/core's glossary (`courseTerms.x.en/.zh`);
 *   the catalogs interpolate them into their sentences.
 * - Plurals use i18next's plural keys (`key_one`, `key_other`, chosen with `{ count }`); the
 *   zh-CN catalogs carry both forms too (Chinese uses only `_other`) so both languages have the
 *   same keys. Numbers go through `formatNumber`/`formatFixed` (ui/format.ts), which format with
 *   the language's Intl.NumberFormat.
 * - The language is read once at start (language.ts); switching it remembers the choice and
 *   reloads the page: every lab autosaves on `pagehide`, so the open work comes back as it was.
 *
 * i18next is initialized when this module is evaluated (after a top-level await for the shown
 * language's catalogs, before any module importing it runs), so module-level code may call `t`
 * too. Both languages' catalogs, for tests and tools: i18n/catalogs.ts.
 */
import i18next from "i18next";
import type { EnglishCatalogs, StudioCatalogs } from "./catalogs.js";
import { initialLanguage, rememberLanguage, type StudioLanguage } from "./language.js";

export type { StudioLanguage } from "./language.js";

declare module "i18next" {
  interface CustomTypeOptions {
    defaultNS: "shell";
    resources: EnglishCatalogs;
  }
}

const language: StudioLanguage = initialLanguage();

// Only the language shown is fetched (a chunk of its own): the first load carries one
// language's catalogs, not both (the labs' load budget, e2e/load-budget.spec.ts).
const catalogs: StudioCatalogs =
  language === "zh-CN"
    ? { ...(await import("./locales/zh-CN/index.js")) }
    : { ...(await import("./locales/en/index.js")) };

void i18next.init({
  lng: language,
  fallbackLng: false,
  supportedLngs: ["en", "zh-CN"],
  ns: Object.keys(catalogs),
  defaultNS: "shell",
  resources: { [language]: catalogs },
  initAsync: false,
  // Text goes through textContent, never innerHTML (ui/dom.ts): no HTML escaping.
  interpolation: { escapeValue: false },
  returnNull: false,
});

/** Translates a message key (`"namespace:key.path"`, or a `shell` key without a namespace). */
export const t: typeof i18next.t = i18next.t.bind(i18next);

/** The language the studio speaks now. */
export function currentLanguage(): StudioLanguage {
  return language;
}

/** Sets `<html lang>` to the studio's language. */
export function applyDocumentLanguage(doc: Document = document): void {
  doc.documentElement.lang = language;
}

/**
 * Switches to `next`: remembers it and reloads (each lab's autosave flushes on `pagehide`, so
 * the open scene, its selection and its undo history come back). Returns false, without
 * reloading, when the browser refuses storage (the choice could not survive the reload and the
 * work would not either).
 */
export function switchLanguage(
  next: StudioLanguage,
  reload: () => void = () => window.location.reload(),
): boolean {
  if (next === language) return true;
  if (!rememberLanguage(next)) return false;
  reload();
  return true;
}
