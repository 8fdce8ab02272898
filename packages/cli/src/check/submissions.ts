import { readdirSync, statSync } from "node:fs";
import { availableParallelism } from "node:os";
import { join } from "node:path";
import { Worker } from "node:worker_threads";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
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
    const reason =
      code === "ENOENT"
        ? "no such directory"
        : code === "ENOTDIR"
          ? "not a directory"
          : (error as Error).message;
    throw new CliError(`--submissions ${directory}: ${reason}`, EXIT_BAD_INPUT);
  }
  const files = names
    .filter((name) => !name.startsWith("."))
    .filter((name) => statSync(join(directory, name)).isFile())
    .sort();
  if (files.length === 0) throw new CliError(`--submissions ${directory}: no files to check`, EXIT_BAD_INPUT);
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
          const worker = new Worker(url, { workerData: settings });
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
            code === 0 ? resolve() : reject(new Error(`a check worker exited with code ${code}`)),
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
