#!/usr/bin/env node
// The `animlab` command's launcher. npm links a workspace's bin only if the file exists when it
// installs, and the CLI itself is compiled to dist/ by the build, so this committed file is the
// bin: it runs the built CLI, or says how to build it.
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";

const built = new URL("../dist/bin.js", import.meta.url);
if (!existsSync(fileURLToPath(built))) {
  console.error(
    "animlab: the command is not built yet. Run `npm run build` at the repository's root " +
      "(`npm start` and `npm test` build it too), then run animlab again.",
  );
  process.exit(1);
}
await import(built.href);
