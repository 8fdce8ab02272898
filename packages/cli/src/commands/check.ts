import { extname } from "node:path";
import { type CheckKind, checkOverlayDrawing, drawingToSvg } from "@animlab/core";
import { type CheckSettings, checkText, prepareCheck, readOutputFile } from "../check/checkInput.js";
import { formatReport, reportJson } from "../check/formatReport.js";
import { checkSubmissions } from "../check/submissions.js";
import { CliError, EXIT_BAD_INPUT, EXIT_OK, EXIT_RUNTIME } from "../exitCodes.js";
import { t } from "../i18n/index.js";
import { writeFileAtomic } from "../output.js";
import { svgToPng } from "../rasterize.js";

/** The lab outputs `animlab check` compares, in the order its help lists them. */
export const CHECK_KINDS: readonly CheckKind[] = ["path", "morph", "ffd", "arclength"];

/** Options of `animlab check` as commander parses them. */
export interface CheckCommandOptions {
  tolerance?: string;
  tension?: string;
  grain?: string;
  endpoints?: string;
  time?: string;
  figure?: string;
  submissions?: string;
  csv?: string;
  workers?: string;
  json: boolean;
  force: boolean;
  quiet: boolean;
}

function numberOption(
  name: string,
  value: string | undefined,
  ok: (x: number) => boolean,
  allowed: string,
): number | undefined {
  if (value === undefined) return undefined;
  const x = Number(value);
  if (value.trim() === "" || !ok(x))
    throw new CliError(t("messages:check.expects", { option: name, allowed, value }), EXIT_BAD_INPUT);
  return x;
}

/** The settings of a check run from the command line (every flag checked, named as typed). */
export function checkSettings(kind: string, sceneFile: string, options: CheckCommandOptions): CheckSettings {
  if (!CHECK_KINDS.includes(kind as CheckKind)) {
    throw new CliError(
      t("messages:check.unknownKind", { kind, kinds: CHECK_KINDS.join(", ") }),
      EXIT_BAD_INPUT,
    );
  }
  const settings: CheckSettings = { kind: kind as CheckKind, sceneFile };
  const tolerance = numberOption(
    "tolerance",
    options.tolerance,
    (x) => Number.isFinite(x) && x > 0,
    t("messages:check.positive"),
  );
  const tension = numberOption(
    "tension",
    options.tension,
    (x) => x >= 0 && x <= 1,
    t("messages:check.tension"),
  );
  const grain = numberOption(
    "grain",
    options.grain,
    (x) => Number.isInteger(x) && x >= 1 && x <= 10_000,
    t("messages:check.grain"),
  );
  const time = numberOption("time", options.time, Number.isFinite, t("messages:check.seconds"));
  if (tolerance !== undefined) settings.tolerance = tolerance;
  if (tension !== undefined) settings.tension = tension;
  if (grain !== undefined) settings.grain = grain;
  if (time !== undefined) settings.time = time;
  if (options.endpoints !== undefined) {
    if (options.endpoints !== "duplicate" && options.endpoints !== "reflect") {
      throw new CliError(t("messages:check.endpoints", { value: options.endpoints }), EXIT_BAD_INPUT);
    }
    settings.endpoints = options.endpoints;
  }
  if (tension !== undefined && settings.kind !== "path" && settings.kind !== "arclength") {
    throw new CliError(t("messages:check.tensionKinds"), EXIT_BAD_INPUT);
  }
  for (const [flag, given] of [
    ["grain", grain],
    ["endpoints", options.endpoints],
  ] as const) {
    if (given !== undefined && settings.kind !== "path")
      throw new CliError(t("messages:check.pathOnly", { option: flag }), EXIT_BAD_INPUT);
  }
  if (time !== undefined && settings.kind !== "ffd")
    throw new CliError(t("messages:check.timeFfd"), EXIT_BAD_INPUT);
  return settings;
}

/**
 * `animlab check <kind> <scene> <output>`: prints the report (or JSON), writes the overlay figure,
 * and returns the exit code: 0 when the output passes, 1 when it does not. With --submissions, a
 * class's files are checked on worker threads and the CSV summary is printed or written.
 */
export async function checkCommand(
  kind: string,
  sceneFile: string,
  output: string | undefined,
  options: CheckCommandOptions,
  write: (text: string) => void,
  writeError: (text: string) => void,
): Promise<number> {
  const settings = checkSettings(kind, sceneFile, options);
  if (options.submissions !== undefined) {
    if (output !== undefined)
      throw new CliError(t("messages:check.outputAndSubmissions", { file: output }), EXIT_BAD_INPUT);
    if (options.figure !== undefined) throw new CliError(t("messages:check.figureOne"), EXIT_BAD_INPUT);
    const workers = numberOption(
      "workers",
      options.workers,
      (x) => Number.isInteger(x) && x >= 1 && x <= 256,
      t("messages:check.workers"),
    );
    prepareCheck(settings); // a bad scene is one error, not one per file
    const done = await checkSubmissions(settings, options.submissions, workers);
    if (options.csv !== undefined) writeFileAtomic(options.csv, done.csv, options.force);
    else write(done.csv);
    if (!options.quiet) {
      const { files, passed, failed, errors } = done;
      const summary = t("messages:check.summary", { count: done.workers, files, passed, failed, errors });
      writeError(
        `${options.csv ? t("messages:check.summaryWrote", { summary, file: options.csv }) : summary}\n`,
      );
    }
    return EXIT_OK;
  }
  if (output === undefined) throw new CliError(t("messages:check.nameOutput"), EXIT_BAD_INPUT);
  if (options.csv !== undefined) throw new CliError(t("messages:check.csvOnly"), EXIT_BAD_INPUT);
  const prepared = prepareCheck(settings);
  const report = checkText(prepared, readOutputFile(output), output);
  if (options.json) write(`${JSON.stringify(reportJson(report, output), null, 2)}\n`);
  else write(formatReport(report, output));
  if (options.figure !== undefined) {
    const extension = extname(options.figure).toLowerCase();
    if (extension !== ".svg" && extension !== ".png") {
      throw new CliError(t("messages:check.figureType", { file: options.figure }), EXIT_BAD_INPUT);
    }
    const svg = drawingToSvg(checkOverlayDrawing(report), t("check:overlayTitle", { kind: report.kind }));
    writeFileAtomic(options.figure, extension === ".svg" ? svg : svgToPng(svg, 1), options.force);
    if (!options.quiet) writeError(`${t("messages:check.wrote", { file: options.figure })}\n`);
  }
  return report.pass ? EXIT_OK : EXIT_RUNTIME;
}
