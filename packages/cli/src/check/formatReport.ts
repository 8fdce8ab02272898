import type { CheckReport } from "@animlab/core";

function num(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  return String(Number(x.toPrecision(10)));
}

function values(v: number[] | null): string {
  return v === null
    ? "(none)"
    : v.length > 8
      ? `[${v.slice(0, 8).map(num).join(", ")}, … ${v.length} numbers]`
      : v.map(num).join(", ");
}

/** The human-readable report of one check, as `animlab check` prints it. */
export function formatReport(report: CheckReport, source: string): string {
  const lines = [
    `check ${report.kind} ${source}: ${report.pass ? "PASS" : "FAIL"} at tolerance ${report.tolerance} (${report.expectedCount} expected, ${report.gotCount} got, max error ${num(report.maxError)})`,
  ];
  const m = report.firstMismatch;
  if (m) {
    lines.push(`first mismatch: ${m.label}`);
    lines.push(`  expected ${values(m.expected)}`);
    lines.push(`  got      ${values(m.got)}${Number.isFinite(m.error) ? ` (off by ${num(m.error)})` : ""}`);
  }
  if (report.diagnoses.length > 0) {
    lines.push("diagnosis:");
    for (const d of report.diagnoses) lines.push(`  - ${d.code}: ${d.message}`);
  } else if (!report.pass) {
    lines.push("diagnosis: none of the usual causes reproduces these numbers");
  }
  for (const note of report.notes) lines.push(`note: ${note}`);
  return `${lines.join("\n")}\n`;
}

/** The report without its overlay data (for --json). */
export function reportJson(report: CheckReport, source: string): Record<string, unknown> {
  const { overlay: _overlay, ...rest } = report;
  return { source, ...rest };
}

/** Header of the teacher's CSV summary. */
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
