#!/usr/bin/env node
// The `animlab` executable: runs the CLI and exits with its code (see exitCodes.ts).
import { runCli } from "./main.js";

process.exitCode = await runCli(process.argv.slice(2));
