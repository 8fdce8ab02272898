import { type ChildProcess, spawn, spawnSync } from "node:child_process";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

// The built `animlab` executable, run as a user would from the repository's root, for the CLI
// tests (build it first: npm run build -w @animlab/core && npm run build -w @animlab/cli).
export const root = join(__dirname, "../../..");
export const bin = join(root, "packages/cli/dist/bin.js");

/** Runs `animlab ...args` to its end; `env` adds to the environment. stdout may be large (sample). */
export function animlab(
  args: string[],
  env: NodeJS.ProcessEnv = {},
): { code: number | null; stdout: string; stderr: string } {
  const result = spawnSync(process.execPath, [bin, ...args], {
    encoding: "utf8",
    cwd: root,
    env: { ...process.env, ...env },
    maxBuffer: 512 * 1024 * 1024,
  });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

/** A new empty directory in the system's temporary directory, named `animlab-<name>-XXXXXX`. */
export function scratch(name: string): string {
  return mkdtempSync(join(tmpdir(), `animlab-${name}-`));
}

/** An `animlab` run under way in the background. */
export interface RunningAnimlab {
  child: ChildProcess;
  /** Sends SIGINT (Ctrl-C) and waits for the exit: its code and all the run wrote to stderr. */
  interrupt(): Promise<{ code: number | null; stderr: string }>;
}

/** Starts `animlab ...args` and resolves once it prints its first progress line ("… frames ("). */
export async function startAnimlab(args: string[]): Promise<RunningAnimlab> {
  const child = spawn(process.execPath, [bin, ...args], { cwd: root });
  let stderr = "";
  child.stderr.setEncoding("utf8");
  const exited = new Promise<number | null>((resolve) => child.on("close", resolve));
  await new Promise<void>((resolve) => {
    child.stderr.on("data", (text: string) => {
      stderr += text;
      if (stderr.includes("frames (")) resolve();
    });
  });
  return {
    child,
    interrupt: async () => {
      child.kill("SIGINT");
      const code = await exited;
      return { code, stderr };
    },
  };
}
