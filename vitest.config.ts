import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    projects: [
      {
        // Property suites run thousands of cases: generous per-test time for a loaded machine.
        test: {
          name: "core",
          include: ["packages/core/test/**/*.test.ts"],
          environment: "node",
          testTimeout: 30_000,
        },
      },
      {
        resolve: {
          alias: { "@animlab/core": fileURLToPath(new URL("./packages/core/src/index.ts", import.meta.url)) },
        },
        test: {
          name: "three",
          include: ["packages/three/test/**/*.test.ts"],
          environment: "node",
          testTimeout: 30_000,
        },
      },
      {
        test: {
          name: "cli",
          include: ["packages/cli/test/**/*.test.ts"],
          environment: "node",
          testTimeout: 90_000,
          // beforeAll hooks run the built CLI too (e.g. ffd-export's reference sample).
          hookTimeout: 90_000,
        },
      },
      {
        extends: "./packages/studio/vite.config.ts",
        test: { name: "studio", include: ["packages/studio/test/**/*.test.ts"], environment: "node" },
      },
      {
        test: {
          name: "repo",
          include: ["scripts/test/**/*.test.ts"],
          environment: "node",
          testTimeout: 90_000,
          hookTimeout: 90_000,
        },
      },
    ],
  },
});
