import { type ChildProcess, execFileSync, spawn } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, describe, expect, it } from "vitest";

/**
 * A newcomer's path, exactly as the README prints it, on a fresh clone of the committed tree:
 * `npm start` (installs, builds, serves the studio), then `npx animlab --help` and a render.
 * `npm ci` is told to prefer the local cache (the suite's own install has just filled it), so
 * this costs an install's time, not a download.
 */

const root = join(dirname(fileURLToPath(import.meta.url)), "../..");
const readme = readFileSync(join(root, "README.md"), "utf8");
const clone = mkdtempSync(join(tmpdir(), "animlab-newcomer-"));

afterAll(() => rmSync(clone, { recursive: true, force: true }));

function waitForOutput(child: ChildProcess, pattern: RegExp, timeoutMs: number): Promise<string> {
  return new Promise((resolve, reject) => {
    let output = "";
    const timer = setTimeout(
      () => reject(new Error(`no ${pattern} within ${timeoutMs} ms:\n${output}`)),
      timeoutMs,
    );
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      if (pattern.test(output)) {
        clearTimeout(timer);
        resolve(output);
      }
    };
    child.stdout?.on("data", onData);
    child.stderr?.on("data", onData);
    child.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`exited with ${code} before ${pattern}:\n${output}`));
    });
  });
}

describe("the README's commands on a fresh clone", () => {
  it("prints npm start, npm test and npx animlab as the way in", () => {
    expect(readme).toContain("```sh\nnpm start\n```");
    expect(readme).toContain("```sh\nnpm test\n```");
    expect(readme).toMatch(/npx animlab render examples\/path-tension-sweep\.json -o sweep\.svg/);
  });

  it("npm start serves the studio, after which npx animlab --help and a render work", async () => {
    execFileSync("git", ["clone", "--quiet", "--local", "--no-hardlinks", root, clone], { stdio: "pipe" });
    const env = { ...process.env, PORT: "5391", npm_config_prefer_offline: "true", CI: "" };
    const start = spawn("npm", ["start"], { cwd: clone, env, detached: true });
    try {
      const printed = await waitForOutput(start, /open http:\/\/localhost:5391\//, 240_000);
      expect(printed).toContain("animlab studio");
      // The line comes as Vite starts: ask until it answers.
      let page: Response | null = null;
      for (let attempt = 0; attempt < 120 && page === null; attempt += 1) {
        page = await fetch("http://127.0.0.1:5391/").catch(async () => {
          await new Promise((resolve) => setTimeout(resolve, 500));
          return null;
        });
      }
      if (page === null) throw new Error("the studio's dev server never answered on port 5391");
      expect(page.status).toBe(200);
      expect(await page.text()).toContain("animlab studio");
    } finally {
      if (start.pid) process.kill(-start.pid, "SIGTERM");
    }

    const help = execFileSync("npx", ["animlab", "--help"], { cwd: clone, encoding: "utf8" });
    expect(help).toContain("Usage: animlab");
    execFileSync("npx", ["animlab", "render", "examples/path-tension-sweep.json", "-o", "sweep.svg"], {
      cwd: clone,
      encoding: "utf8",
    });
    const svg = readFileSync(join(clone, "sweep.svg"), "utf8");
    expect(svg.startsWith("<svg") || svg.startsWith("<?xml")).toBe(true);
    expect(svg).toContain("<polyline");
    expect(existsSync(join(clone, "node_modules/.bin/animlab"))).toBe(true);
  }, 420_000);
});
