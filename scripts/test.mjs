// `npm test`: installs what is needed, lints, type-checks and builds, runs the unit tests
// (vitest) and the browser tests (Playwright driving Debian's Chromium), and ends with one line
// `N passed, N failed` counting both. Without Chromium the browser tests are skipped loudly,
// except under CI=true, where a missing browser is a failure.
import { existsSync, mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { ensureInstalled, run } from "./ensure-install.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const inCi = process.env.CI === "true" || process.env.CI === "1";
ensureInstalled(root);

let passed = 0;
let failed = 0;
const failures = [];
const step = (name, status) => {
  if (status !== 0) {
    failures.push(name);
    failed += 1;
    console.error(`animlab test: ${name} failed`);
  }
  return status === 0;
};

step("lint (biome)", run(root, "npx", ["biome", "check", "."]));
const built = step("build", run(root, "npm", ["run", "build"]));
for (const project of [
  "packages/core/tsconfig.json",
  "packages/core/test/tsconfig.json",
  "packages/cli/test/tsconfig.json",
  "packages/three/tsconfig.json",
]) {
  step(`type-check ${project}`, run(root, "npx", ["tsc", "-p", project]));
}

const reports = mkdtempSync(join(tmpdir(), "animlab-test-"));
const unitReport = join(reports, "vitest.json");
run(root, "npx", [
  "vitest",
  "run",
  "--reporter=default",
  "--reporter=json",
  `--outputFile.json=${unitReport}`,
]);
if (existsSync(unitReport)) {
  const report = JSON.parse(readFileSync(unitReport, "utf8"));
  passed += report.numPassedTests;
  failed += report.numFailedTests + (report.numTodoTests ?? 0);
  if (report.numFailedTestSuites > 0 && report.numFailedTests === 0) {
    failed += report.numFailedTestSuites;
    failures.push("unit test files that failed to load");
  }
} else {
  step("unit tests (no report written)", 1);
}

const chromium = process.env.CHROMIUM_PATH ?? "/usr/bin/chromium";
if (!existsSync(chromium)) {
  const banner = "!".repeat(78);
  console.error(`\n${banner}\n!! BROWSER TESTS SKIPPED: no Chromium at ${chromium}.`);
  console.error("!! Install it with:  sudo apt-get update && sudo apt-get install -y chromium");
  console.error(`!! (or set CHROMIUM_PATH to a Chromium binary), then run npm test again.\n${banner}\n`);
  if (inCi) step("browser tests (Chromium missing under CI)", 1);
} else if (!built) {
  step("browser tests (not run: the build failed)", 1);
} else {
  const browserReport = join(reports, "playwright.json");
  run(root, "npx", ["playwright", "test", "--reporter=list,json"], {
    env: { ...process.env, PLAYWRIGHT_JSON_OUTPUT_NAME: browserReport, CHROMIUM_PATH: chromium },
  });
  if (existsSync(browserReport)) {
    const { stats } = JSON.parse(readFileSync(browserReport, "utf8"));
    passed += stats.expected;
    failed += stats.unexpected + stats.flaky + stats.skipped;
    if (stats.expected + stats.unexpected === 0) step("browser tests (none ran)", 1);
  } else {
    step("browser tests (no report written)", 1);
  }
}

if (failures.length > 0) console.error(`animlab test: failed steps: ${failures.join("; ")}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
