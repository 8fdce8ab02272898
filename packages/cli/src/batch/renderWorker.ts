import { parentPort } from "node:worker_threads";
import { runCli } from "../main.js";
import { serveQueue } from "./workerQueue.js";

/**
 * A worker thread of `animlab render a.json b.json … -o dir/`: renders one scene per task by
 * running the same `animlab render <scene> -o <file> …` as one thread would (runCli, in this
 * thread), and answers with its exit code and what it wrote to stderr.
 */
serveQueue<{ argv: string[] }, { code: number; stderr: string }>(parentPort, async ({ argv }) => {
  let stderr = "";
  const code = await runCli(
    argv,
    () => {},
    (text) => {
      stderr += text;
    },
  );
  return { code, stderr };
});
