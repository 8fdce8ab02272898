#!/usr/bin/env node
// The `animlab` executable: runs the CLI and exits with its code (see exitCodes.ts).
import { runCli } from "./main.js";

// A closed pipe (`animlab sample x.json | head`) is the reader's choice, not a failure.
process.stdout.on("error", (error: NodeJS.ErrnoException) => {
  if (error.code === "EPIPE") process.exit(0);
  throw error;
});

process.exitCode = await runCli(process.argv.slice(2));
