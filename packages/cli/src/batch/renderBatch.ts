import { existsSync, mkdirSync, statSync } from "node:fs";
import { basename, extname, join } from "node:path";
import { CliError, EXIT_BAD_INPUT, EXIT_OK } from "../exitCodes.js";
import { t } from "../i18n/index.js";
import { runOnWorkers } from "./workerQueue.js";

/** What each scene of a batch may be written as (`--format`). */
export const BATCH_FORMATS = ["svg", "png", "gif", "mp4", "webm", "avi"] as const;
export type BatchFormat = (typeof BATCH_FORMATS)[number];

export interface RenderBatchOptions {
  /** The output directory (`-o dir/`). */
  out: string;
  format: string;
  workers: number;
  /** The other options of the command line, forwarded to every scene's render as typed. */
  forwarded: string[];
  quiet: boolean;
}

/** The file each scene is written to: `<dir>/<scene file's name without .json>.<format>`. */
export function batchOutputs(scenes: readonly string[], out: string, format: string): string[] {
  if (!(BATCH_FORMATS as readonly string[]).includes(format))
    throw new CliError(
      t("messages:batch.format", { value: format, formats: BATCH_FORMATS.join(", ") }),
      EXIT_BAD_INPUT,
    );
  if (existsSync(out) && !statSync(out).isDirectory())
    throw new CliError(t("messages:batch.outIsFile", { directory: out }), EXIT_BAD_INPUT);
  const outputs = scenes.map((scene) => join(out, `${basename(scene, extname(scene))}.${format}`));
  const seen = new Map<string, string>();
  scenes.forEach((scene, i) => {
    const earlier = seen.get(outputs[i]!);
    if (earlier !== undefined)
      throw new CliError(
        t("messages:batch.sameOutput", { first: earlier, second: scene, file: outputs[i]! }),
        EXIT_BAD_INPUT,
      );
    seen.set(outputs[i]!, scene);
  });
  return outputs;
}

/**
 * `animlab render a.json b.json … -o dir/ [--format png] [--workers n]`: every scene rendered
 * to `dir/<name>.<format>` on worker threads (one per core by default), each exactly as
 * `animlab render <scene> -o dir/<name>.<format> …` would on one thread (so the files are the
 * same bytes). Lines are printed in the scenes' order; the exit code is the first failure's.
 */
export async function renderBatchCommand(
  scenes: readonly string[],
  options: RenderBatchOptions,
  writeError: (text: string) => void,
): Promise<number> {
  const outputs = batchOutputs(scenes, options.out, options.format);
  mkdirSync(options.out, { recursive: true });
  const tasks = scenes.map((scene, i) => ({
    argv: ["render", scene, "-o", outputs[i]!, ...options.forwarded, "-q"],
  }));
  const lines: (string | undefined)[] = new Array(scenes.length);
  let printed = 0;
  const started = performance.now();
  const results = await runOnWorkers<{ argv: string[] }, { code: number; stderr: string }>({
    script: new URL("./renderWorker.js", import.meta.url),
    tasks,
    count: options.workers,
    onDone: (task, result) => {
      lines[task] =
        result.code === EXIT_OK
          ? options.quiet
            ? ""
            : `${t("messages:render.wrote", { file: outputs[task]! })}\n`
          : result.stderr;
      while (printed < lines.length && lines[printed] !== undefined) writeError(lines[printed++]!);
    },
  });
  const failed = results.filter((r) => r.code !== EXIT_OK).length;
  if (!options.quiet) {
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    const workers = Math.min(options.workers, scenes.length);
    const facts = { done: scenes.length - failed, total: scenes.length, directory: options.out, seconds };
    writeError(`${t("messages:batch.summary", { ...facts, count: workers })}\n`);
  }
  return results.find((r) => r.code !== EXIT_OK)?.code ?? EXIT_OK;
}
