import { readdirSync, statSync } from "node:fs";
import { availableParallelism } from "node:os";
import { join } from "node:path";
import { Worker } from "node:worker_threads";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { currentLanguage, t } from "../i18n/index.js";
import type { CheckSettings } from "./checkInput.js";
import { CSV_HEADER } from "./formatReport.js";

/** The result of a class's batch: the CSV text and the counts. */
export interface SubmissionsResult {
  csv: string;
  files: number;
  passed: number;
  failed: number;
  errors: number;
  workers: number;
}

/** The files of a submissions directory: regular, not hidden, sorted by name. */
export function submissionFiles(directory: string): string[] {
  let names: string[];
  try {
    names = readdirSync(directory);
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    throw new CliError(
      code === "ENOENT"
        ? t("messages:check.submissionsNoDirectory", { directory })
        : code === "ENOTDIR"
          ? t("messages:check.submissionsNotDirectory", { directory })
          : t("messages:check.submissionsUnreadable", { directory, reason: (error as Error).message }),
      EXIT_BAD_INPUT,
    );
  }
  const files = names
    .filter((name) => !name.startsWith("."))
    .filter((name) => statSync(join(directory, name)).isFile())
    .sort();
  if (files.length === 0)
    throw new CliError(t("messages:check.submissionsEmpty", { directory }), EXIT_BAD_INPUT);
  return files;
}

/**
 * Checks every file of `directory` on worker threads (node:worker_threads, one per core, at most
 * one per file): each worker loads the scene once and takes the next file when it is done.
 * Rows come back in file-name order, whatever order the workers finish in.
 */
export async function checkSubmissions(
  settings: CheckSettings,
  directory: string,
  workerCount = availableParallelism(),
): Promise<SubmissionsResult> {
  const files = submissionFiles(directory);
  const rows: string[] = new Array(files.length);
  const results: string[] = new Array(files.length);
  const count = Math.max(1, Math.min(workerCount, files.length));
  let next = 0;
  const url = new URL("./checkWorker.js", import.meta.url);
  await Promise.all(
    Array.from(
      { length: count },
      () =>
        new Promise<void>((resolve, reject) => {
          // The worker speaks the CLI's language (its CSV's error column): LC_ALL as chosen here.
          const worker = new Worker(url, {
            workerData: settings,
            env: { ...process.env, LC_ALL: currentLanguage() },
          });
          const feed = (): void => {
            if (next >= files.length) {
              worker.postMessage(null);
              return;
            }
            const index = next++;
            worker.postMessage({ index, file: join(directory, files[index]!), name: files[index]! });
          };
          worker.on("message", (message: { index: number; row: string; result: string }) => {
            rows[message.index] = message.row;
            results[message.index] = message.result;
            feed();
          });
          worker.on("error", reject);
          worker.on("exit", (code) =>
            code === 0
              ? resolve()
              : reject(new Error(t("messages:runtime.checkWorkerExit", { code: String(code) }))),
          );
          feed();
        }),
    ),
  );
  return {
    csv: `${[CSV_HEADER.join(","), ...rows].join("\n")}\n`,
    files: files.length,
    passed: results.filter((r) => r === "pass").length,
    failed: results.filter((r) => r === "fail").length,
    errors: results.filter((r) => r === "error").length,
    workers: count,
  };
}
