import { sceneJsonSchema } from "@animlab/core";
import { Command, CommanderError, InvalidArgumentError, Option } from "commander";
import { renderCommand } from "./commands/render.js";
import { sampleCommand } from "./commands/sample.js";
import { CliError, EXIT_BAD_INPUT, EXIT_OK, EXIT_RUNTIME } from "./exitCodes.js";
import { sceneFileProblems } from "./sceneFile.js";

function positiveNumber(value: string): number {
  const parsed = Number(value);
  if (!Number.isFinite(parsed) || parsed <= 0 || parsed > 16) {
    throw new InvalidArgumentError(`expected a number in (0, 16], got "${value}"`);
  }
  return parsed;
}

export function buildProgram(write: (text: string) => void, writeError: (text: string) => void): Command {
  const program = new Command("animlab")
    .description("Render, sample and validate animlab scene files.")
    .version("0.1.0")
    .showHelpAfterError("(run with --help for usage)")
    .configureOutput({ writeOut: write, writeErr: writeError })
    .exitOverride();

  program
    .command("render")
    .description("Draw a scene to an SVG or PNG picture (the same picture as the studio's export).")
    .argument("<scene>", "scene file (.json)")
    .requiredOption("-o, --output <file>", "output picture: .svg or .png")
    .addOption(
      new Option("--scale <factor>", "PNG pixels per SVG pixel").argParser(positiveNumber).default(1),
    )
    .option("-f, --force", "overwrite an existing output file", false)
    .action((scene: string, options: { output: string; force: boolean; scale: number }) => {
      const file = renderCommand(scene, options);
      writeError(`wrote ${file}\n`);
    });

  program
    .command("sample")
    .description(
      "Print the evaluated geometry of a scene as JSON (for a path: the emitted points and per-segment data).",
    )
    .argument("<scene>", "scene file (.json)")
    .option("--pretty", "indent the JSON", false)
    .action((scene: string, options: { pretty: boolean }) => {
      write(sampleCommand(scene, options.pretty));
    });

  program
    .command("validate")
    .description("Check scene files against the scene format; print every problem with its JSON path.")
    .argument("<scenes...>", "scene files (.json)")
    .action((scenes: string[]) => {
      let problems = 0;
      for (const scene of scenes) {
        const found = sceneFileProblems(scene);
        problems += found.length;
        if (found.length === 0) write(`ok ${scene}\n`);
        for (const line of found) writeError(`${line}\n`);
      }
      if (problems > 0)
        throw new CliError(`${problems} problem${problems === 1 ? "" : "s"} found`, EXIT_BAD_INPUT);
    });

  program
    .command("schema")
    .description("Print the JSON Schema of scene files (for editors).")
    .action(() => {
      write(`${JSON.stringify(sceneJsonSchema(), null, 2)}\n`);
    });

  return program;
}

/** Runs the CLI; returns the exit code instead of exiting (so tests can call it in-process). */
export async function runCli(
  argv: string[],
  write: (text: string) => void = (t) => process.stdout.write(t),
  writeError: (text: string) => void = (t) => process.stderr.write(t),
): Promise<number> {
  const program = buildProgram(write, writeError);
  try {
    await program.parseAsync(argv, { from: "user" });
    return EXIT_OK;
  } catch (error) {
    if (error instanceof CommanderError) {
      // Help and version exit 0; usage errors were already printed by commander.
      return error.exitCode === 0 ? EXIT_OK : EXIT_BAD_INPUT;
    }
    if (error instanceof CliError) {
      writeError(`animlab: ${error.message}\n`);
      return error.exitCode;
    }
    writeError(`animlab: ${(error as Error).message ?? String(error)}\n`);
    return EXIT_RUNTIME;
  }
}
