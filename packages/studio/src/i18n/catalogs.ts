/**
 * Both languages' catalogs, for the catalog test and the e2e specs (the studio itself loads only
 * the language it shows: i18n/index.ts). The zh-CN catalogs are typed against the English ones:
 * a namespace or key missing in 简体中文 is a type error here.
 */
import * as en from "./locales/en/index.js";
import * as zhCN from "./locales/zh-CN/index.js";
import type { Messages } from "./messages.js";

/** The English catalogs: the source of the message keys (i18next's CustomTypeOptions). */
export type EnglishCatalogs = typeof en;

/** One language's catalogs: every namespace of the English ones, with the same keys. */
export type StudioCatalogs = { readonly [N in keyof EnglishCatalogs]: Messages<EnglishCatalogs[N]> };

/** The English catalogs. */
export const enCatalogs: EnglishCatalogs = { ...en };
/** The 简体中文 catalogs: same namespaces, same keys. */
export const zhCatalogs: StudioCatalogs = { ...zhCN };
