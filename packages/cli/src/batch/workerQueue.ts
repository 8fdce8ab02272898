import { availableParallelism } from "node:os";
import { Worker } from "node:worker_threads";
import { currentLanguage, t } from "../i18n/index.js";

/** Messages a queue worker sends: progress while a task runs, then its result. */
export type QueueWorkerMessage<R> =
  | { type: "progress"; task: number }
  | { type: "done"; task: number; result: R };

/** The default number of worker threads: one per core (os.availableParallelism). */
export function defaultWorkerCount(): number {
  return availableParallelism();
}

/**
 * Runs `tasks` on `count` worker threads (node:worker_threads) started from `script` with
 * `workerData`: each worker is sent `{ task: index, input }`, answers with progress messages and
 * one `done` message, and is then sent the next task not yet taken (so a slow task does not hold
 * up the others); `null` tells it to exit. Results come back in task order, whatever order the
 * workers finish in. A worker that fails or exits early rejects the whole run once every worker
 * has stopped. `signal` stops every worker (the run rejects with the signal's reason).
 */
export async function runOnWorkers<T, R>(options: {
  script: URL;
  workerData?: unknown;
  tasks: readonly T[];
  count: number;
  onProgress?: (task: number) => void;
  onDone?: (task: number, result: R) => void;
  signal?: AbortSignal;
}): Promise<R[]> {
  const { script, tasks, onProgress, onDone, signal } = options;
  const results: R[] = new Array(tasks.length);
  const count = Math.max(1, Math.min(options.count, tasks.length));
  const workers: Worker[] = [];
  let next = 0;
  // Waits until every worker has stopped, so none writes anything after the run has failed
  // (a caller then removes its temporary files knowing no worker recreates them).
  const stopAll = () => Promise.all(workers.map((worker) => worker.terminate()));
  try {
    await Promise.all(
      Array.from(
        { length: count },
        () =>
          new Promise<void>((resolve, reject) => {
            // The worker speaks the CLI's language: `--lang`'s choice goes on as its LC_ALL.
            const worker = new Worker(script, {
              workerData: options.workerData,
              env: { ...process.env, LC_ALL: currentLanguage() },
            });
            workers.push(worker);
            let finished = false;
            const feed = () => {
              if (signal?.aborted) {
                reject(signal.reason);
                return;
              }
              if (next >= tasks.length) {
                finished = true;
                worker.postMessage(null);
                return;
              }
              const task = next++;
              worker.postMessage({ task, input: tasks[task] });
            };
            signal?.addEventListener("abort", () => reject(signal.reason), { once: true });
            worker.on("message", (message: QueueWorkerMessage<R>) => {
              if (message.type === "progress") {
                onProgress?.(message.task);
                return;
              }
              results[message.task] = message.result;
              onDone?.(message.task, message.result);
              feed();
            });
            worker.on("error", reject);
            worker.on("exit", (code) =>
              finished && code === 0
                ? resolve()
                : reject(new Error(t("messages:runtime.workerExit", { code: String(code) }))),
            );
            feed();
          }),
      ),
    );
  } catch (error) {
    await stopAll();
    throw error;
  }
  return results;
}

/**
 * The worker side of {@link runOnWorkers}: answers each `{ task, input }` from the parent with
 * `handle(input, progress)`'s result; `progress()` reports one unit of work done. A handler that
 * throws fails the worker (the parent's run rejects with its error).
 */
export function serveQueue<T, R>(
  port: import("node:worker_threads").MessagePort | null,
  handle: (input: T, progress: () => void) => Promise<R>,
): void {
  if (port === null) throw new Error("this module runs as a worker thread of animlab");
  let chain = Promise.resolve();
  port.on("message", (message: { task: number; input: T } | null) => {
    chain = chain.then(async () => {
      if (message === null) {
        port.close();
        return;
      }
      const { task, input } = message;
      const result = await handle(input, () => port.postMessage({ type: "progress", task }));
      port.postMessage({ type: "done", task, result } satisfies QueueWorkerMessage<R>);
    });
    chain.catch((error: unknown) => {
      // Rethrown outside the promise chain: the worker's 'error' event carries it to the parent.
      setImmediate(() => {
        throw error;
      });
    });
  });
}
