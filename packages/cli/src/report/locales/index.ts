import type { Language } from "@animlab/core";
import { en, type ReportMessages } from "./en.js";
import { zhCN } from "./zh-CN.js";

export type { ReportMessages } from "./en.js";

/** The report skeleton's catalogs by language. */
export const REPORT_CATALOGS: Readonly<Record<Language, ReportMessages>> = { en, "zh-CN": zhCN };
