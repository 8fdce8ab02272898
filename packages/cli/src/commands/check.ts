import { extname } from "node:path";
import { type CheckKind, checkOverlayDrawing, drawingToSvg } from "@animlab/core";
import { type CheckSettings, checkText, prepareCheck, readOutputFile } from "../check/checkInput.js";
import { formatReport, reportJson } from "../check/formatReport.js";
import { checkSubmissions } from "../check/submissions.js";
import { CliError, EXIT_BAD_INPUT, EXIT_OK, EXIT_RUNTIME } from "../exitCodes.js";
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
    throw new CliError(`--${name} expects ${allowed}, got "${value}"`, EXIT_BAD_INPUT);
  return x;
}

/** The settings of a check run from the command line (every flag checked, named as typed). */
export function checkSettings(kind: string, sceneFile: string, options: CheckCommandOptions): CheckSettings {
  if (!CHECK_KINDS.includes(kind as CheckKind)) {
    throw new CliError(`check: unknown kind "${kind}"; use one of ${CHECK_KINDS.join(", ")}`, EXIT_BAD_INPUT);
  }
  const settings: CheckSettings = { kind: kind as CheckKind, sceneFile };
  const tolerance = numberOption(
    "tolerance",
    options.tolerance,
    (x) => Number.isFinite(x) && x > 0,
    "a positive number",
  );
  const tension = numberOption(
    "tension",
    options.tension,
    (x) => x >= 0 && x <= 1,
    "a number in [0, 1] (the course's τ)",
  );
  const grain = numberOption(
    "grain",
    options.grain,
    (x) => Number.isInteger(x) && x >= 1 && x <= 10_000,
    "an integer from 1 to 10000",
  );
  const time = numberOption("time", options.time, Number.isFinite, "a time in seconds");
  if (tolerance !== undefined) settings.tolerance = tolerance;
  if (tension !== undefined) settings.tension = tension;
  if (grain !== undefined) settings.grain = grain;
  if (time !== undefined) settings.time = time;
  if (options.endpoints !== undefined) {
    if (options.endpoints !== "duplicate" && options.endpoints !== "reflect") {
      throw new CliError(
        `--endpoints expects duplicate or reflect, got "${options.endpoints}"`,
        EXIT_BAD_INPUT,
      );
    }
    settings.endpoints = options.endpoints;
  }
  if (tension !== undefined && settings.kind !== "path" && settings.kind !== "arclength") {
    throw new CliError("--tension applies to check path and check arclength", EXIT_BAD_INPUT);
  }
  for (const [flag, given] of [
    ["grain", grain],
    ["endpoints", options.endpoints],
  ] as const) {
    if (given !== undefined && settings.kind !== "path")
      throw new CliError(`--${flag} applies to check path`, EXIT_BAD_INPUT);
  }
  if (time !== undefined && settings.kind !== "ffd")
    throw new CliError("--time applies to check ffd", EXIT_BAD_INPUT);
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
      throw new CliError(
        `check: give either an output file (${output}) or --submissions, not both`,
        EXIT_BAD_INPUT,
      );
    if (options.figure !== undefined)
      throw new CliError("--figure checks one output; it does not apply to --submissions", EXIT_BAD_INPUT);
    const workers = numberOption(
      "workers",
      options.workers,
      (x) => Number.isInteger(x) && x >= 1 && x <= 256,
      "an integer from 1 to 256",
    );
    prepareCheck(settings); // a bad scene is one error, not one per file
    const done = await checkSubmissions(settings, options.submissions, workers);
    if (options.csv !== undefined) writeFileAtomic(options.csv, done.csv, options.force);
    else write(done.csv);
    if (!options.quiet) {
      writeError(
        `checked ${done.files} files on ${done.workers} worker thread${done.workers === 1 ? "" : "s"}: ${done.passed} passed, ${done.failed} failed, ${done.errors} unreadable${options.csv ? `; wrote ${options.csv}` : ""}\n`,
      );
    }
    return EXIT_OK;
  }
  if (output === undefined)
    throw new CliError("check: name the output to check (or --submissions <dir>)", EXIT_BAD_INPUT);
  if (options.csv !== undefined) throw new CliError("--csv applies to --submissions", EXIT_BAD_INPUT);
  const prepared = prepareCheck(settings);
  const report = checkText(prepared, readOutputFile(output), output);
  if (options.json) write(`${JSON.stringify(reportJson(report, output), null, 2)}\n`);
  else write(formatReport(report, output));
  if (options.figure !== undefined) {
    const extension = extname(options.figure).toLowerCase();
    if (extension !== ".svg" && extension !== ".png") {
      throw new CliError(`--figure ${options.figure}: use .svg or .png`, EXIT_BAD_INPUT);
    }
    const svg = drawingToSvg(checkOverlayDrawing(report), `animlab check ${report.kind}`);
    writeFileAtomic(options.figure, extension === ".svg" ? svg : svgToPng(svg, 1), options.force);
    if (!options.quiet) writeError(`wrote ${options.figure}\n`);
  }
  return report.pass ? EXIT_OK : EXIT_RUNTIME;
}
