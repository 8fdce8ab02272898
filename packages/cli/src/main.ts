import { AnimlabInputError, sceneJsonSchema } from "@animlab/core";
import { ANIMATION_DEFAULTS } from "@animlab/core/animation";
import { type Command, CommanderError, InvalidArgumentError, Option } from "commander";
import { ANIMATION_ONLY_OPTIONS } from "./animation/animationOptions.js";
import { animationOutputKind } from "./animation/outputKind.js";
import { progressMode } from "./animation/progress.js";
import { renderAnimationCommand } from "./animation/renderAnimation.js";
import { BATCH_FORMATS, renderBatchCommand } from "./batch/renderBatch.js";
import { defaultWorkerCount } from "./batch/workerQueue.js";
import { CHECK_KINDS, type CheckCommandOptions, checkCommand } from "./commands/check.js";
import { exportCommand } from "./commands/export.js";
import { renderCommand, renderFfdSvgIfAsked } from "./commands/render.js";
import { sampleCommand } from "./commands/sample.js";
import { CliError, EXIT_BAD_INPUT, EXIT_OK, EXIT_RUNTIME } from "./exitCodes.js";
import { figuresCommand } from "./figures/figuresCommand.js";
import { LocalizedCommand, localizedHelp } from "./i18n/commanderText.js";
import { inputErrorText } from "./i18n/coreErrors.js";
import { currentLanguage, setLanguage, t } from "./i18n/index.js";
import { LANGUAGES, langArgument, languageOfEnvironment, languageOfOption } from "./i18n/language.js";
import { renderIfFfd } from "./render3d/renderFfd.js";
import { type ReportOptions, reportCommand } from "./report/reportCommand.js";
import { sceneFileProblems } from "./sceneFile.js";

/** A comma-separated list of finite numbers ("0, 1.5,3"), named as the user typed the option. */
function numberList(option: string): (value: string) => number[] {
  return (value) => {
    const items = value.split(",").map((item) => item.trim());
    const numbers = items.map(Number);
    const bad = items.findIndex((item, k) => item === "" || !Number.isFinite(numbers[k]));
    if (bad >= 0) {
      throw new InvalidArgumentError(t("messages:options.numberList", { option, item: items[bad]!, value }));
    }
    return numbers;
  };
}

function significantDigits(value: string): number {
  const digits = Number(value);
  if (!Number.isInteger(digits) || digits < 1 || digits > 17) {
    throw new InvalidArgumentError(t("messages:options.digits", { value }));
  }
  return digits;
}

function weldTolerance(value: string): number {
  const tolerance = Number(value);
  if (value.trim() === "" || !Number.isFinite(tolerance) || tolerance < 0)
    throw new InvalidArgumentError(t("messages:options.weld", { value }));
  return tolerance;
}

function positiveNumber(value: string): number {
  const parsed = Number(value);
  if (!Number.isFinite(parsed) || parsed <= 0 || parsed > 16) {
    throw new InvalidArgumentError(t("messages:options.scale", { value }));
  }
  return parsed;
}

interface RenderCommandOptions {
  output: string;
  format?: string;
  workers?: string;
  force: boolean;
  quiet: boolean;
  scale: number;
  animate?: string;
  fps?: string;
  duration?: string;
  frames?: string;
  size?: string;
  loop?: boolean;
}

/** `--workers n`: a whole number from 1 to 256, or one per core when not given. */
function workerCount(text: string | undefined): number {
  if (text === undefined) return defaultWorkerCount();
  const count = Number(text);
  if (!Number.isInteger(count) || count < 1 || count > 256)
    throw new CliError(t("messages:options.workers", { value: text }), EXIT_BAD_INPUT);
  return count;
}

/** The render options given on the command line, as typed, for each scene of a batch. */
function forwardedRenderOptions(command: Command): string[] {
  const args: string[] = [];
  for (const name of ["scale", "animate", "fps", "duration", "frames", "size"] as const)
    if (command.getOptionValueSource(name) === "cli")
      args.push(`--${name}`, String(command.getOptionValue(name)));
  if (command.getOptionValueSource("loop") === "cli")
    args.push(command.getOptionValue("loop") ? "--loop" : "--no-loop");
  if (command.getOptionValue("force")) args.push("--force");
  return args;
}

/** A still picture takes no animation option: name the first one given. */
function rejectAnimationOptions(command: Command): void {
  const given = ANIMATION_ONLY_OPTIONS.find((name) => command.getOptionValueSource(name) === "cli");
  if (given !== undefined) {
    const option = `--${given === "loop" && command.getOptionValue("loop") === false ? "no-loop" : given}`;
    throw new CliError(t("messages:options.animationOnly", { option }), EXIT_BAD_INPUT);
  }
}

export function buildProgram(write: (text: string) => void, writeError: (text: string) => void): Command {
  // The help option, the help command and the help texts are set before the commands are
  // added: each command inherits them (commander's copyInheritedSettings).
  const program = new LocalizedCommand("animlab")
    .description(t("help:program.description"))
    .version("0.1.0", "-V, --version", t("help:program.version"))
    .helpOption("-h, --help", t("help:program.help"))
    .helpCommand("help [command]", t("help:program.helpCommand"))
    .option("--lang <code>", t("help:program.lang"))
    .showHelpAfterError(t("help:commander.afterError"))
    .configureHelp(localizedHelp())
    .configureOutput({ writeOut: write, writeErr: writeError })
    .exitOverride();

  program
    .command("render")
    .description(t("help:render.description"))
    .argument("<scenes...>", t("help:render.scenes"))
    .requiredOption("-o, --output <file>", t("help:render.output"))
    .option("--format <type>", t("help:render.format", { formats: BATCH_FORMATS.join(", ") }))
    .option("--workers <n>", t("help:render.workers"))
    .addOption(new Option("--scale <factor>", t("help:render.scale")).argParser(positiveNumber).default(1))
    .option("--animate <animation>", t("help:render.animate"))
    .option("--fps <number>", t("help:render.fps", { fps: ANIMATION_DEFAULTS.fps }))
    .option("--duration <seconds>", t("help:render.duration", { duration: ANIMATION_DEFAULTS.duration }))
    .option("--frames <first:last>", t("help:render.frames"))
    .option("--size <WxH>", t("help:render.size"))
    .option("--loop", t("help:render.loop"))
    .option("--no-loop", t("help:render.noLoop"))
    .option("-q, --quiet", t("help:render.quiet"), false)
    .option("-f, --force", t("help:render.force"), false)
    .action(async (scenes: string[], options: RenderCommandOptions, command: Command) => {
      if (scenes.length > 1) {
        const code = await renderBatchCommand(
          scenes,
          {
            out: options.output,
            format: options.format ?? "svg",
            workers: workerCount(options.workers),
            forwarded: forwardedRenderOptions(command),
            quiet: options.quiet,
          },
          writeError,
        );
        if (code !== EXIT_OK) throw new CliError(t("messages:render.notRendered"), code);
        return;
      }
      const scene = scenes[0]!;
      for (const name of ["format", "workers"] as const)
        if (options[name] !== undefined)
          throw new CliError(t("messages:render.severalOnly", { option: name }), EXIT_BAD_INPUT);
      if (await renderFfdSvgIfAsked(scene, options, command, writeError)) return;
      if (await renderIfFfd(scene, options, command, writeError)) return;
      const kind = animationOutputKind(options.output);
      if (kind === null && options.animate === undefined) {
        rejectAnimationOptions(command);
        const file = renderCommand(scene, options);
        if (!options.quiet) writeError(`${t("messages:render.wrote", { file })}\n`);
        return;
      }
      if (kind === null) {
        throw new CliError(
          t("messages:render.animateNeedsAnimation", { file: options.output }),
          EXIT_BAD_INPUT,
        );
      }
      if (command.getOptionValueSource("scale") === "cli") {
        throw new CliError(t("messages:render.scaleIsPng"), EXIT_BAD_INPUT);
      }
      const progress = progressMode(options.quiet, process.stderr.isTTY === true);
      const done = await renderAnimationCommand(scene, { ...options, kind, progress }, writeError);
      if (!options.quiet) {
        const { output: file, frameCount: count, width, height, fps } = done;
        writeError(`${t("messages:render.wroteAnimation", { file, count, width, height, fps })}\n`);
      }
    });

  program
    .command("sample")
    .description(t("help:sample.description"))
    .argument("<scene>", t("help:sample.scene"))
    .option("--pretty", t("help:sample.pretty"), false)
    .option("--summary", t("help:sample.summary"), false)
    .option("--at-t <list>", t("help:sample.atT"), numberList("--at-t"))
    .option("--at-s <list>", t("help:sample.atS"), numberList("--at-s"))
    .option("--digits <n>", t("help:sample.digits"), significantDigits)
    .option("--points <file>", t("help:sample.points"))
    .option("--weld <distance>", t("help:sample.weld"), weldTolerance)
    .action(
      async (
        scene: string,
        options: {
          pretty: boolean;
          summary: boolean;
          atT?: number[];
          atS?: number[];
          digits?: number;
          points?: string;
          weld?: number;
        },
      ) => {
        write(
          await sampleCommand(scene, options.pretty, options.summary, {
            ...(options.atT ? { atParameters: options.atT } : {}),
            ...(options.atS ? { atLengths: options.atS } : {}),
            ...(options.digits ? { digits: options.digits } : {}),
            ...(options.points !== undefined ? { points: options.points } : {}),
            ...(options.weld !== undefined ? { weld: options.weld } : {}),
          }),
        );
      },
    );

  program
    .command("export")
    .description(t("help:export.description"))
    .argument("<scene>", t("help:export.scene"))
    .requiredOption("-o, --output <file>", t("help:export.output"))
    .option("--time <seconds>", t("help:export.time"))
    .option("--frame <index>", t("help:export.frame"))
    .option("--animation", t("help:export.animation"), false)
    .option("--fps <number>", t("help:export.fps"))
    .option("--duration <seconds>", t("help:export.duration"))
    .option("--interpolation <linear|cubic>", t("help:export.interpolation"))
    .option("-q, --quiet", t("help:export.quiet"), false)
    .option("-f, --force", t("help:export.force"), false)
    .action(async (scene: string, options: Parameters<typeof exportCommand>[1] & { quiet: boolean }) => {
      const done = await exportCommand(scene, options);
      if ("summary" in done) {
        if (!options.quiet)
          writeError(`${t("messages:export.wroteSummary", { file: done.output, summary: done.summary })}\n`);
        return;
      }
      if (!options.quiet) {
        const what =
          done.frames > 1
            ? t("messages:export.meshFrames", { count: done.frames })
            : t("messages:export.meshOneFrame");
        const { output: file, vertices, triangles } = done;
        writeError(`${t("messages:export.wroteMesh", { file, vertices, triangles, what })}\n`);
      }
    });

  program
    .command("validate")
    .description(t("help:validate.description"))
    .argument("<scenes...>", t("help:validate.scenes"))
    .action((scenes: string[]) => {
      let problems = 0;
      for (const scene of scenes) {
        const found = sceneFileProblems(scene);
        problems += found.length;
        if (found.length === 0) write(`${t("messages:validate.ok", { file: scene })}\n`);
        for (const line of found) writeError(`${line}\n`);
      }
      if (problems > 0)
        throw new CliError(t("messages:validate.problems", { count: problems }), EXIT_BAD_INPUT);
    });

  program
    .command("figures")
    .description(t("help:figures.description"))
    .option("-o, --out <dir>", t("help:figures.out"), "figures")
    .option("-q, --quiet", t("help:figures.quiet"), false)
    .option("-f, --force", t("help:figures.force"), false)
    .option("--workers <n>", t("help:figures.workers"))
    .option(
      "--scene <file>",
      t("help:figures.scene"),
      (value: string, previous: string[]) => [...previous, value],
      [] as string[],
    )
    // The language is the program's --lang (commander gives a program option to the program
    // wherever it is typed: `animlab figures --lang zh-CN` works), else LC_ALL/LC_MESSAGES/LANG.
    .action(
      async (options: { out: string; quiet: boolean; force: boolean; workers?: string; scene: string[] }) => {
        const progress = progressMode(options.quiet, process.stderr.isTTY === true);
        const workers = workerCount(options.workers);
        const done = await figuresCommand(
          {
            out: options.out,
            force: options.force,
            progress,
            workers,
            scenes: options.scene,
            lang: currentLanguage(),
          },
          writeError,
        );
        if (!options.quiet)
          writeError(`${t("messages:figures.wrote", { count: done.files.length, directory: done.out })}\n`);
      },
    );

  program
    .command("report")
    .description(t("help:report.description"))
    .option("--student <学号姓名>", t("help:report.student"))
    .option("--source <dir>", t("help:report.source"))
    .option(
      "--scene <file>",
      t("help:report.scene"),
      (value: string, previous: string[]) => [...previous, value],
      [] as string[],
    )
    .option("-o, --output <file>", t("help:report.output"))
    .option("--workers <n>", t("help:report.workers"))
    .option("-q, --quiet", t("help:report.quiet"), false)
    .option("-f, --force", t("help:report.force"), false)
    // The language is the program's --lang, as for figures.
    .action(
      async (
        options: Omit<ReportOptions, "progress" | "workers" | "lang"> & { workers?: string; quiet: boolean },
      ) => {
        const progress = progressMode(options.quiet, process.stderr.isTTY === true);
        const { quiet, workers, ...rest } = options;
        const done = await reportCommand(
          { ...rest, lang: currentLanguage(), progress, workers: workerCount(workers) },
          writeError,
        );
        if (!quiet)
          writeError(`${t("messages:report.wrote", { file: done.output, count: done.entries.length })}\n`);
      },
    );

  program
    .command("check")
    .description(t("help:check.description"))
    .argument("<kind>", t("help:check.kind", { kinds: CHECK_KINDS.join(", ") }))
    .argument("<scene>", t("help:check.scene"))
    .argument("[output]", t("help:check.output"))
    .option("--tolerance <distance>", t("help:check.tolerance"))
    .option("--tension <tau>", t("help:check.tension"))
    .option("--grain <n>", t("help:check.grain"))
    .option("--endpoints <rule>", t("help:check.endpoints"))
    .option("--time <seconds>", t("help:check.time"))
    .option("--figure <file>", t("help:check.figure"))
    .option("--submissions <dir>", t("help:check.submissions"))
    .option("--csv <file>", t("help:check.csv"))
    .option("--workers <n>", t("help:check.workers"))
    .option("--json", t("help:check.json"), false)
    .option("-q, --quiet", t("help:check.quiet"), false)
    .option("-f, --force", t("help:check.force"), false)
    .action(async (kind: string, scene: string, output: string | undefined, options: CheckCommandOptions) => {
      const code = await checkCommand(kind, scene, output, options, write, writeError);
      if (code !== EXIT_OK) throw new CliError(t("messages:check.failed"), code);
    });

  program
    .command("schema")
    .description(t("help:schema.description"))
    .action(() => {
      write(`${JSON.stringify(sceneJsonSchema(), null, 2)}\n`);
    });

  return program;
}

/**
 * Runs the CLI; returns the exit code instead of exiting (so tests can call it in-process).
 * The language is chosen first (the help is built in it): `--lang` anywhere before `--`, else
 * LC_ALL, LC_MESSAGES, LANG (i18n/language.ts); an unknown `--lang` is exit 2, in the
 * environment's language, naming the value and the choices.
 */
export async function runCli(
  argv: string[],
  write: (text: string) => void = (text) => process.stdout.write(text),
  writeError: (text: string) => void = (text) => process.stderr.write(text),
): Promise<number> {
  const say = (message: string) => writeError(`${t("messages:prefix", { message })}\n`);
  const asked = langArgument(argv);
  const language = asked === undefined ? languageOfEnvironment(process.env) : languageOfOption(asked);
  if (language === null) {
    setLanguage(languageOfEnvironment(process.env));
    say(t("messages:lang.unknown", { value: asked ?? "", choices: LANGUAGES.join(", ") }));
    return EXIT_BAD_INPUT;
  }
  setLanguage(language);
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
      say(error.message);
      return error.exitCode;
    }
    if (error instanceof AnimlabInputError) {
      // Input the scene allows but the command cannot take (e.g. a 2D picture of an FFD scene).
      say(inputErrorText(error));
      return EXIT_BAD_INPUT;
    }
    say((error as Error).message ?? String(error));
    return EXIT_RUNTIME;
  }
}
