import type { CheckReport } from "@animlab/core";
import { t } from "../i18n/index.js";

function num(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  return String(Number(x.toPrecision(10)));
}

/** A list of numbers as the report prints it (at most 8, then the count). */
function values(v: number[] | null): string {
  return v === null
    ? t("check:none")
    : v.length > 8
      ? t("check:manyValues", { first: v.slice(0, 8).map(num).join(", "), count: v.length })
      : v.map(num).join(", ");
}

/**
 * The human-readable report of one check, as `animlab check` prints it, in the CLI's language.
 * Core's report is data; the mismatch's label and each diagnosis's message are core's English
 * (zh-CN names each diagnosis by its code and a short Chinese name, then core's explanation).
 */
export function formatReport(report: CheckReport, source: string): string {
  const lines: string[] = [
    t("check:headline", {
      kind: report.kind,
      source,
      verdict: report.pass ? t("check:pass") : t("check:fail"),
      tolerance: report.tolerance,
      expected: report.expectedCount,
      got: report.gotCount,
      maxError: num(report.maxError),
    }),
  ];
  const m = report.firstMismatch;
  if (m) {
    lines.push(t("check:firstMismatch", { label: m.label }));
    lines.push(t("check:expected", { values: values(m.expected) }));
    const got = t("check:got", { values: values(m.got) });
    lines.push(Number.isFinite(m.error) ? t("check:offBy", { line: got, error: num(m.error) }) : got);
  }
  if (report.diagnoses.length > 0) {
    lines.push(t("check:diagnosisHeading"));
    for (const d of report.diagnoses)
      lines.push(t("check:diagnosisItem", { code: d.code, message: d.message }));
  } else if (!report.pass) {
    lines.push(t("check:diagnosisNone"));
  }
  for (const note of report.notes) lines.push(t("check:note", { note }));
  return `${lines.join("\n")}\n`;
}

/** The report without its overlay data (for --json). */
export function reportJson(report: CheckReport, source: string): Record<string, unknown> {
  const { overlay: _overlay, ...rest } = report;
  return { source, ...rest };
}

/**
 * Header of the teacher's CSV summary. The CSV is data for a spreadsheet or a script: its column
 * names and its result values (pass, fail, error) are the same in every language; only the
 * `message` of an unreadable file is in the CLI's language.
 */
export const CSV_HEADER = [
  "file",
  "result",
  "expected_count",
  "got_count",
  "max_error",
  "first_mismatch",
  "expected",
  "got",
  "diagnoses",
  "message",
];

/** One CSV field, quoted when it holds a comma, quote or line break (RFC 4180). */
export function csvField(value: string): string {
  return /[",\r\n]/.test(value) ? `"${value.replaceAll('"', '""')}"` : value;
}

/** The CSV row of a check (or of a file that could not be checked: `error`). */
export function csvRow(file: string, report: CheckReport | null, error?: string): string {
  const fields = report
    ? [
        file,
        report.pass ? "pass" : "fail",
        String(report.expectedCount),
        String(report.gotCount),
        num(report.maxError),
        report.firstMismatch?.label ?? "",
        report.firstMismatch ? values(report.firstMismatch.expected) : "",
        report.firstMismatch ? values(report.firstMismatch.got) : "",
        report.diagnoses.map((d) => d.code).join(" "),
        report.diagnoses.map((d) => d.message).join(" | "),
      ]
    : [file, "error", "", "", "", "", "", "", "", error ?? ""];
  return fields.map(csvField).join(",");
}
