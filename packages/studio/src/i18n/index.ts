/**
 * The studio's two languages, 简体中文 and English (issue 13 §1), through i18next.
 *
 * - Catalogs are TypeScript modules, one namespace per area: `locales/en/<area>.ts` and
 *   `locales/zh-CN/<area>.ts`; the zh-CN module is typed `Messages<typeof en.<area>>`, so a
 *   missing key is a type error, and the English catalogs are declared as i18next's
 *   `CustomTypeOptions.resources` below, so `t("motion:wrong.key")` is a type error too.
 * - Adding a namespace (e.g. `ffd`): the two catalog files, one export line in
 *   `locales/en/index.ts` and the same in `locales/zh-CN/index.ts`, and the namespace in the
 *   `namespaces` of the labs whose code uses it (labs/registry.ts), or in START_NAMESPACES
 *   when the shell's does.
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
 * language's start namespaces, START_NAMESPACES, before any module importing it runs), so
 * module-level code may call `t` too. Each lab's own namespaces are fetched with the lab
 * (`loadNamespaces`, called by labs/labSet.ts with the namespaces labs/registry.ts lists), so a
 * first visit carries one language's shell messages and the opened lab's, not every lab's
 * (issue 17: the load budget, e2e/load-budget.spec.ts); `t` stays synchronous, for code that
 * runs once its lab's namespaces are in. A key looked up in a namespace not loaded yet is
 * logged as a console error (the e2e specs fail on those); test/labNamespaces.test.ts checks
 * that every namespace the shell and each lab's code use is loaded with them. Without a
 * document (the unit tests, in Node) every namespace is loaded at once. Both languages'
 * catalogs, for tests and tools: i18n/catalogs.ts.
 */
import i18next from "i18next";
import { setNumberLanguage } from "../ui/format.js";
import type { EnglishCatalogs } from "./catalogs.js";
import { initialLanguage, rememberLanguage, type StudioLanguage } from "./language.js";

export type { StudioLanguage } from "./language.js";

declare module "i18next" {
  interface CustomTypeOptions {
    defaultNS: "shell";
    resources: EnglishCatalogs;
  }
}

/** A catalog namespace: `locales/<language>/<namespace>.ts`. */
export type Namespace = keyof EnglishCatalogs;

/**
 * The namespaces loaded before the studio starts: the shell's (toolbar, status, dialogs) and the
 * stored state's (autosave, versions, storage). The labs' come with each lab
 * (labs/registry.ts), the Export animation dialog's when it opens (app/lazyStudioCommands.ts).
 */
export const START_NAMESPACES = ["shell", "studio", "examples"] as const satisfies readonly Namespace[];

const language: StudioLanguage = initialLanguage();
setNumberLanguage(language);

// One chunk per language and namespace: only the shown language's are fetched, each when needed.
const catalogFiles = import.meta.glob<Record<string, unknown>>(["./locales/*/*.ts", "!./locales/*/index.ts"]);
const prefix = `./locales/${language}/`;

/** The shown language's catalog of `namespace` (the one export of its module). */
async function fetchCatalog(namespace: string): Promise<Record<string, unknown>> {
  const load = catalogFiles[`${prefix}${namespace}.ts`];
  if (!load) throw new Error(`animlab studio: no ${language} catalog "${namespace}"`);
  const exported = Object.values(await load());
  const catalog = exported[0];
  if (exported.length !== 1 || typeof catalog !== "object" || catalog === null)
    throw new Error(`animlab studio: ${prefix}${namespace}.ts must export one catalog object`);
  return catalog as Record<string, unknown>;
}

const startNamespaces: readonly string[] =
  typeof document === "undefined"
    ? Object.keys(catalogFiles)
        .filter((file) => file.startsWith(prefix))
        .map((file) => file.slice(prefix.length, -".ts".length))
    : START_NAMESPACES;
const startCatalogs = Object.fromEntries(
  await Promise.all(
    startNamespaces.map(async (namespace) => [namespace, await fetchCatalog(namespace)] as const),
  ),
);

void i18next.init({
  lng: language,
  fallbackLng: false,
  supportedLngs: ["en", "zh-CN"],
  ns: [...startNamespaces],
  defaultNS: "shell",
  resources: { [language]: startCatalogs },
  initAsync: false,
  // Text goes through textContent, never innerHTML (ui/dom.ts): no HTML escaping.
  interpolation: { escapeValue: false },
  returnNull: false,
  // Only to report a lookup in a namespace not loaded yet (nothing is saved anywhere).
  saveMissing: true,
  missingKeyHandler: (_languages: readonly string[], namespace: string, key: string) => {
    if (!i18next.hasResourceBundle(language, namespace))
      console.error(
        `animlab i18n: "${namespace}:${key}" was looked up before the "${namespace}" catalog was loaded (labs/registry.ts lists each lab's namespaces)`,
      );
  },
});

const loading = new Map<string, Promise<void>>();

/**
 * Fetches the shown language's catalogs of `namespaces` not loaded yet and adds them to
 * i18next; resolves when all are in. A failed fetch is not remembered (the next call tries
 * again).
 */
export function loadNamespaces(namespaces: readonly Namespace[]): Promise<void> {
  return Promise.all(
    namespaces.map((namespace) => {
      if (i18next.hasResourceBundle(language, namespace)) return undefined;
      let pending = loading.get(namespace);
      if (!pending) {
        pending = fetchCatalog(namespace).then((catalog) => {
          i18next.addResourceBundle(language, namespace, catalog);
        });
        pending.catch(() => loading.delete(namespace));
        loading.set(namespace, pending);
      }
      return pending;
    }),
  ).then(() => undefined);
}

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
