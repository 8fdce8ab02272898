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
 * i18next is initialized synchronously when this module is first imported, so module-level
 * code may call `t` as well.
 */
import i18next from "i18next";
import { initialLanguage, rememberLanguage, type StudioLanguage } from "./language.js";
import * as en from "./locales/en/index.js";
import * as zhCN from "./locales/zh-CN/index.js";
import type { Messages } from "./messages.js";

export type { StudioLanguage } from "./language.js";

/** The English catalogs: the source of the message keys. */
export const enCatalogs = { ...en };
/** The 简体中文 catalogs: same namespaces, same keys. */
export const zhCatalogs: { readonly [N in keyof typeof enCatalogs]: Messages<(typeof enCatalogs)[N]> } = {
  ...zhCN,
};

declare module "i18next" {
  interface CustomTypeOptions {
    defaultNS: "shell";
    resources: typeof enCatalogs;
  }
}

const language: StudioLanguage = initialLanguage();

void i18next.init({
  lng: language,
  fallbackLng: false,
  supportedLngs: ["en", "zh-CN"],
  ns: Object.keys(enCatalogs),
  defaultNS: "shell",
  resources: { en: enCatalogs, "zh-CN": zhCatalogs },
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
