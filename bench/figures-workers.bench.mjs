// `animlab figures` on one thread against two worker threads (issue 17 goal 5), in one run:
// the built CLI (packages/cli/dist/bin.js; build it first) writes the whole set with
// `--workers 1` and `--workers 2`, alternating, ROUNDS times; wall time of each run and, on
// Linux, the CPU time the run took (its children's user + system time from /proc/self/stat).
// The ratio is taken within each round (one thread / two workers), so a change in the machine's
// load between rounds moves both. The files of every run are compared byte for byte with the
// first run's.
//
//   node bench/figures-workers.bench.mjs
//   FIGURES_BEFORE=/path/to/an/older/cli/dist/bin.js node bench/figures-workers.bench.mjs
//
// With FIGURES_BEFORE an older build's two runs join each round (same examples, same minute).
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync } from "node:fs";
import { loadavg, tmpdir } from "node:os";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const bin = join(root, "packages/cli/dist/bin.js");
const ROUNDS = Number(process.env.FIGURES_ROUNDS ?? 3);
const builds = [["now", bin]];
if (process.env.FIGURES_BEFORE) builds.push(["before", process.env.FIGURES_BEFORE]);

/** This process's children's CPU time so far, in seconds (Linux), or NaN elsewhere. */
function childrenCpu() {
  if (!existsSync("/proc/self/stat")) return Number.NaN;
  // Fields after the command's closing parenthesis: state is field 3; cutime 16, cstime 17.
  const fields = readFileSync("/proc/self/stat", "utf8").split(") ")[1].split(" ");
  return (Number(fields[13]) + Number(fields[14])) / 100;
}

function filesUnder(dir) {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => relative(dir, join(entry.parentPath, entry.name)))
    .sort();
}

const scratch = mkdtempSync(join(tmpdir(), "animlab-figures-bench-"));
let reference = null;
function sameAsReference(dir) {
  const files = filesUnder(dir);
  if (!reference) {
    reference = { dir, files };
    return true;
  }
  return (
    files.join("\n") === reference.files.join("\n") &&
    files.every((f) => readFileSync(join(dir, f)).equals(readFileSync(join(reference.dir, f))))
  );
}

function run(cli, workers, round) {
  const out = join(scratch, `${round}-${workers}-${builds.findIndex(([, b]) => b === cli)}`);
  const cpu = childrenCpu();
  const start = performance.now();
  const result = spawnSync(
    process.execPath,
    [cli, "figures", "-o", out, "--workers", String(workers), "-q"],
    {
      cwd: root,
      encoding: "utf8",
    },
  );
  const wall = (performance.now() - start) / 1000;
  if (result.status !== 0) throw new Error(`figures --workers ${workers} failed: ${result.stderr}`);
  const same = sameAsReference(out);
  return { wall, cpu: childrenCpu() - cpu, same, files: filesUnder(out).length };
}

if (!existsSync(bin)) throw new Error(`build the CLI first (${bin} is missing)`);
console.log(
  `load average at start: ${loadavg()
    .map((x) => x.toFixed(2))
    .join(" ")}`,
);
const rows = [];
for (let round = 0; round < ROUNDS; round++) {
  const row = { round: round + 1, load: loadavg()[0].toFixed(1) };
  for (const [label, cli] of builds) {
    const one = run(cli, 1, round);
    const two = run(cli, 2, round);
    row[`${label} 1 thread s`] = `${one.wall.toFixed(2)} (cpu ${one.cpu.toFixed(1)})`;
    row[`${label} 2 workers s`] = `${two.wall.toFixed(2)} (cpu ${two.cpu.toFixed(1)})`;
    row[`${label} ratio`] = (one.wall / two.wall).toFixed(2);
    row[`${label} same bytes`] = one.same && two.same ? `yes (${one.files} files)` : "NO";
  }
  rows.push(row);
}
console.table(rows);
console.log(
  `load average at end: ${loadavg()
    .map((x) => x.toFixed(2))
    .join(" ")}`,
);
rmSync(scratch, { recursive: true, force: true });
