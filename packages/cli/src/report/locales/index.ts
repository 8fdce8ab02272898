/**
 * The texts of the report skeleton (report.md of `animlab figures` and `animlab report`): the
 * `report` namespace of the CLI's catalogs (i18n/locales/en/report.ts and zh-CN/report.ts),
 * taken with its language fixed, as the figures' (figures/locales/index.ts).
 */
import type { Language } from "@animlab/core";
import type { TFunction } from "i18next";
import { fixedT } from "../../i18n/index.js";

/** The report's texts in one language: the `report` namespace with that language fixed. */
export type ReportMessages = TFunction<"report">;

/** The report's texts in `language`. */
export function reportMessages(language: Language): ReportMessages {
  return fixedT(language, "report");
}
