/**
 * The `animlab` CLI in 简体中文 and English (issue 13 §1), through one i18next instance.
 *
 * - Catalogs are TypeScript modules, one namespace per area: `locales/en/<namespace>.ts` and
 *   `locales/zh-CN/<namespace>.ts`; the zh-CN module is typed `Messages<typeof en.<namespace>>`
 *   (messages.ts), so a missing or extra key is a type error, and the English catalogs are
 *   i18next's `CustomTypeOptions.resources` below, so `t("check:wrong.key")` is a type error too.
 * - Adding a namespace (e.g. `gltf`) is a two-line change: one export line in
 *   `locales/en/index.ts` and the same in `locales/zh-CN/index.ts` (plus the two catalog files).
 *   The catalog test (test/i18nCatalog.test.ts) checks every namespace it finds.
 * - The course's terms come from @animlab/core's glossary (`courseTerms`): the `terms`
 *   namespace is built from it, and other texts nest a term as `$t(terms:tension)`.
 * - Plurals use i18next's plural keys (`key_one`, `key_other`, chosen by `{ count }` through
 *   Intl.PluralRules); the zh-CN catalogs carry both forms (Chinese uses only `_other`) so both
 *   languages have the same keys, as in the studio.
 * - Numbers: `{{n, number}}` formats with the language's Intl.NumberFormat, without digit
 *   grouping (English output stays as it was, `24001 frames`, which scripts and tests read);
 *   only whole counts go through it. Measured values (times, fps, sizes in pixels, errors) are
 *   printed as the shortest decimal that reads back as the same double (String(x)), exact in
 *   both languages.
 * - The language: `--lang` (main.ts), else LC_ALL, LC_MESSAGES, LANG (language.ts). The instance
 *   starts in the environment's language when this module is imported (worker threads too: they
 *   inherit the environment, and runOnWorkers passes `--lang`'s choice on as LC_ALL).
 */
import type { Language } from "@animlab/core";
import i18next, { type TFunction } from "i18next";
import { languageOfEnvironment } from "./language.js";
import * as en from "./locales/en/index.js";
import * as zhCN from "./locales/zh-CN/index.js";
import type { Messages } from "./messages.js";

/** The English catalogs: the source of the message keys. */
export const enCatalogs = { ...en };
/** A namespace of the catalogs. */
export type Namespace = keyof typeof enCatalogs;
/** The 简体中文 catalogs: same namespaces, same keys. */
export const zhCatalogs: { readonly [N in keyof typeof enCatalogs]: Messages<(typeof enCatalogs)[N]> } = {
  ...zhCN,
};

declare module "i18next" {
  interface CustomTypeOptions {
    defaultNS: "messages";
    resources: typeof enCatalogs;
  }
}

const i18n = i18next.createInstance();
void i18n.init({
  lng: languageOfEnvironment(process.env),
  fallbackLng: false,
  supportedLngs: ["en", "zh-CN"],
  ns: Object.keys(enCatalogs),
  defaultNS: "messages",
  resources: { en: enCatalogs, "zh-CN": zhCatalogs },
  initAsync: false,
  // Terminal text, not HTML: nothing to escape.
  interpolation: { escapeValue: false },
  returnNull: false,
});
i18n.services.formatter?.add("number", (value: number, lng: string | undefined) =>
  new Intl.NumberFormat(lng, { useGrouping: false, maximumFractionDigits: 0 }).format(value),
);

/** Translates a message key (`"namespace:key.path"`, or a `messages` key without a namespace). */
export const t: TFunction<Namespace[]> = i18n.t.bind(i18n);

/**
 * The namespace `ns` in `language`, whatever the CLI speaks now: `animlab figures` and
 * `animlab report` write their files in the language asked for (figures/locales/index.ts).
 */
export function fixedT<N extends Namespace>(language: Language, ns: N): TFunction<N> {
  return i18n.getFixedT(language, ns);
}

/** The language the CLI speaks now. */
export function currentLanguage(): Language {
  return i18n.language === "zh-CN" ? "zh-CN" : "en";
}

/** Speaks `language` from now on (runCli calls it with `--lang`'s or the environment's choice). */
export function setLanguage(language: Language): void {
  void i18n.changeLanguage(language);
}
