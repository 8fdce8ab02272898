import { AnimlabInputError, sceneJsonSchema } from "@animlab/core";
import { ANIMATION_DEFAULTS } from "@animlab/core/animation";
import { Command, CommanderError, InvalidArgumentError, Option } from "commander";
import { ANIMATION_ONLY_OPTIONS } from "./animation/animationOptions.js";
import { ANIMATION_OUTPUTS, animationOutputKind } from "./animation/outputKind.js";
import { progressMode } from "./animation/progress.js";
import { renderAnimationCommand } from "./animation/renderAnimation.js";
import { BATCH_FORMATS, renderBatchCommand } from "./batch/renderBatch.js";
import { defaultWorkerCount } from "./batch/workerQueue.js";
import { CHECK_KINDS, type CheckCommandOptions, checkCommand } from "./commands/check.js";
import { EXPORT_FORMATS, exportCommand } from "./commands/export.js";
import { renderCommand, renderFfdSvgIfAsked } from "./commands/render.js";
import { sampleCommand } from "./commands/sample.js";
import { CliError, EXIT_BAD_INPUT, EXIT_OK, EXIT_RUNTIME } from "./exitCodes.js";
import { figuresCommand } from "./figures/figuresCommand.js";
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
      throw new InvalidArgumentError(
        `${option} expects comma-separated numbers, got "${items[bad]}" in "${value}"`,
      );
    }
    return numbers;
  };
}

function significantDigits(value: string): number {
  const digits = Number(value);
  if (!Number.isInteger(digits) || digits < 1 || digits > 17) {
    throw new InvalidArgumentError(`--digits expects an integer from 1 to 17, got "${value}"`);
  }
  return digits;
}

function weldTolerance(value: string): number {
  const tolerance = Number(value);
  if (value.trim() === "" || !Number.isFinite(tolerance) || tolerance < 0)
    throw new InvalidArgumentError(`--weld expects a distance >= 0 in scene units, got "${value}"`);
  return tolerance;
}

function positiveNumber(value: string): number {
  const parsed = Number(value);
  if (!Number.isFinite(parsed) || parsed <= 0 || parsed > 16) {
    throw new InvalidArgumentError(`expected a number in (0, 16], got "${value}"`);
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
    throw new CliError(`--workers ${text}: expected a whole number of threads from 1 to 256`, EXIT_BAD_INPUT);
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
    throw new CliError(
      `--${given === "loop" && command.getOptionValue("loop") === false ? "no-loop" : given} applies to an animated output (${ANIMATION_OUTPUTS}) only`,
      EXIT_BAD_INPUT,
    );
  }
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
    .description(
      "Draw a scene to an SVG or PNG picture (the same picture as the studio's export), or render its animation to a GIF, MP4, WebM, AVI (Motion JPEG) or PNG sequence. FFD scenes are drawn in 3D by three.js in headless Chromium (CHROMIUM_PATH, default /usr/bin/chromium): .png (time 0, or --frames N) or an animation; an FFD .svg is the line drawing of `animlab figures` (mesh wire, lattice; time 0 or --frames N).",
    )
    .argument(
      "<scenes...>",
      "scene file (.json); several scenes go into the directory -o names (see --format)",
    )
    .requiredOption(
      "-o, --output <file>",
      `output: a picture (.svg or .png) or an animation (${ANIMATION_OUTPUTS}); for several scenes, a directory`,
    )
    .option(
      "--format <type>",
      `several scenes: write each as <dir>/<name>.<type>, one of ${BATCH_FORMATS.join(", ")} (default svg)`,
    )
    .option("--workers <n>", "several scenes: worker threads (default: one per core)")
    .addOption(
      new Option("--scale <factor>", "PNG pixels per SVG pixel").argParser(positiveNumber).default(1),
    )
    .option(
      "--animate <animation>",
      "animate a path: tension (its Cardinal τ swept from 0 to 1); motion and morph scenes are animated by default",
    )
    .option(
      "--fps <number>",
      `animation: frames per second (default: the scene's own, else ${ANIMATION_DEFAULTS.fps})`,
    )
    .option(
      "--duration <seconds>",
      `animation: length in seconds (default: the scene's own, else ${ANIMATION_DEFAULTS.duration})`,
    )
    .option("--frames <first:last>", "animation: output only these frames (indices from 0, inclusive)")
    .option("--size <WxH>", "animation: frame size in pixels (default the scene's display size)")
    .option("--loop", "animation: cyclic; the end frame is left out and a GIF repeats forever")
    .option("--no-loop", "animation: plays once and shows both ends (the default)")
    .option("-q, --quiet", "print no progress and no closing line", false)
    .option("-f, --force", "overwrite an existing output file", false)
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
        if (code !== EXIT_OK) throw new CliError("some scenes were not rendered (see above)", code);
        return;
      }
      const scene = scenes[0]!;
      for (const name of ["format", "workers"] as const)
        if (options[name] !== undefined)
          throw new CliError(
            `--${name} applies to several scenes (render a.json b.json … -o dir/)`,
            EXIT_BAD_INPUT,
          );
      if (await renderFfdSvgIfAsked(scene, options, command, writeError)) return;
      if (await renderIfFfd(scene, options, command, writeError)) return;
      const kind = animationOutputKind(options.output);
      if (kind === null && options.animate === undefined) {
        rejectAnimationOptions(command);
        const file = renderCommand(scene, options);
        if (!options.quiet) writeError(`wrote ${file}\n`);
        return;
      }
      if (kind === null) {
        throw new CliError(
          `-o ${options.output}: --animate needs an animated output: ${ANIMATION_OUTPUTS}`,
          EXIT_BAD_INPUT,
        );
      }
      if (command.getOptionValueSource("scale") === "cli") {
        throw new CliError("--scale applies to .png pictures; use --size for an animation", EXIT_BAD_INPUT);
      }
      const progress = progressMode(options.quiet, process.stderr.isTTY === true);
      const done = await renderAnimationCommand(scene, { ...options, kind, progress }, writeError);
      if (!options.quiet) {
        writeError(
          `wrote ${done.output} (${done.frameCount} frames, ${done.width} × ${done.height} px, ${done.fps} fps)\n`,
        );
      }
    });

  program
    .command("sample")
    .description(
      "Print the evaluated geometry of a scene as JSON: a path's emitted points and segments, a motion's frames (t, u, s, position, tangent or frame), a morph's in-betweens with quality figures, an FFD's lattice and deformed vertices per frame.",
    )
    .argument("<scene>", "scene file (.json)")
    .option("--pretty", "indent the JSON", false)
    .option("--summary", "FFD: per frame only the bounds and fold-over count, not every vertex", false)
    .option(
      "--at-t <list>",
      "path or motion: only the points at these global parameters t = i + u (comma-separated, in [0, segments]), with the lengths",
      numberList("--at-t"),
    )
    .option(
      "--at-s <list>",
      "path or motion: only the points at these arc lengths s (comma-separated, in [0, L]), with the lengths",
      numberList("--at-s"),
    )
    .option(
      "--digits <n>",
      "round every number to n significant digits (default: the shortest decimal that reads back as the same double)",
      significantDigits,
    )
    .option(
      "--points <file>",
      "FFD: deform this point list (.json [[x,y,z],...] or .csv x,y,z lines; no faces needed) or mesh file instead of the scene's mesh",
    )
    .option(
      "--weld <distance>",
      "FFD: join vertices closer than this (scene units); default: none, but a triangle soup (STL, glTF) joins identical corners",
      weldTolerance,
    )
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
    .description(
      "Write an FFD scene's deformed mesh (OBJ, GLB or glTF, with normals) at one time, or its whole animation as a glTF with one morph target per frame. A morph or motion scene: its animation as a self-contained animated SVG (.svg, SMIL, no script) or a glTF animation (.glb/.gltf: a motion's translation and rotation channels, a morph's morph targets).",
    )
    .argument("<scene>", "FFD, morph or motion scene file (.json)")
    .requiredOption("-o, --output <file>", `output: ${EXPORT_FORMATS} (morph or motion: .svg, .glb or .gltf)`)
    .option("--time <seconds>", "the deformed mesh at this time (default 0)")
    .option("--frame <index>", "the deformed mesh at this frame (from 0, at the scene's fps or --fps)")
    .option(
      "--animation",
      "every frame as a glTF animation (.glb or .gltf): morph targets shown one at a time by a STEP weights channel",
      false,
    )
    .option("--fps <number>", "frames per second for --animation and --frame (default: the scene's)")
    .option("--duration <seconds>", "length for --animation and --frame (default: the scene's)")
    .option(
      "--interpolation <linear|cubic>",
      "a motion's glTF translation channel: LINEAR (default) or CUBICSPLINE with the motion's velocity at every frame",
    )
    .option("-q, --quiet", "print no closing line", false)
    .option("-f, --force", "overwrite an existing output file", false)
    .action(async (scene: string, options: Parameters<typeof exportCommand>[1] & { quiet: boolean }) => {
      const done = await exportCommand(scene, options);
      if ("summary" in done) {
        if (!options.quiet) writeError(`wrote ${done.output} (${done.summary})\n`);
        return;
      }
      if (!options.quiet) {
        const what = done.frames > 1 ? `${done.frames} frames as morph targets` : "1 frame";
        writeError(
          `wrote ${done.output} (${done.vertices} vertices, ${done.triangles} triangles, ${what})\n`,
        );
      }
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
    .command("figures")
    .description(
      "Write every figure, animation and table of the lab report from the built-in examples (SVG + PNG pictures, GIF animations), with index.html and a Markdown report skeleton.",
    )
    .option("-o, --out <dir>", "output directory", "figures")
    .option("-q, --quiet", "print no progress and no closing line", false)
    .option("-f, --force", "write into an existing non-empty directory (replacing the set's files)", false)
    .option(
      "--workers <n>",
      "worker threads that write the figures (default: one per core; 1 writes them in this thread)",
    )
    .option(
      "--scene <file>",
      "add a scene of your own (its figures, animations and tables, named after the file); repeatable",
      (value: string, previous: string[]) => [...previous, value],
      [] as string[],
    )
    .option("--lang <code>", "language of captions, legends and tables: en or zh-CN (default: from LANG)")
    .action(
      async (options: {
        out: string;
        quiet: boolean;
        force: boolean;
        workers?: string;
        scene: string[];
        lang?: string;
      }) => {
        const progress = progressMode(options.quiet, process.stderr.isTTY === true);
        const workers = workerCount(options.workers);
        const done = await figuresCommand(
          {
            out: options.out,
            force: options.force,
            progress,
            workers,
            scenes: options.scene,
            ...(options.lang !== undefined ? { lang: options.lang } : {}),
          },
          writeError,
        );
        if (!options.quiet) writeError(`wrote ${done.files.length} files to ${done.out} (open index.html)\n`);
      },
    );

  program
    .command("report")
    .description(
      "Pack the lab report into one archive: the report skeleton (report.md, the guide's cover and sections), the figures (as `animlab figures`, with your --scene files) and your source tree. The course guide asks for 学号姓名.rar; RAR can only be written by the proprietary rar program, so a .zip is made (Chinese file names kept, UTF-8).",
    )
    .option("--student <学号姓名>", "your student number and name, e.g. 3200101234张三 (names the archive)")
    .option("--source <dir>", "your program's source directory (packed under 源代码/)")
    .option(
      "--scene <file>",
      "a scene of your own to add to the figures; repeatable",
      (value: string, previous: string[]) => [...previous, value],
      [] as string[],
    )
    .option("-o, --output <file>", "the archive (default <学号姓名>.zip)")
    .option("--lang <code>", "language of the report and figures: zh-CN or en (default: from LANG)")
    .option("--workers <n>", "worker threads that write the figures (default: one per core)")
    .option("-q, --quiet", "print no progress and no closing line", false)
    .option("-f, --force", "replace an existing archive", false)
    .action(
      async (options: Omit<ReportOptions, "progress" | "workers"> & { workers?: string; quiet: boolean }) => {
        const progress = progressMode(options.quiet, process.stderr.isTTY === true);
        const { quiet, workers, ...rest } = options;
        const done = await reportCommand({ ...rest, progress, workers: workerCount(workers) }, writeError);
        if (!quiet) writeError(`wrote ${done.output} (${done.entries.length} files)\n`);
      },
    );

  program
    .command("check")
    .description(
      "Compare a student's own program's output with animlab's reference: path (grain points), morph (the in-betweens), ffd (deformed vertices), arclength (the length, A(u) rows, points at arc lengths s). Prints pass/fail at the tolerance, the first mismatch and the usual causes; exit 0 on pass, 1 on fail. See docs/check.md.",
    )
    .argument("<kind>", CHECK_KINDS.join(", "))
    .argument("<scene>", "scene file (.json) with the parameters")
    .argument("[output]", "the student's output: whitespace/CSV columns as a C program prints them, or JSON")
    .option("--tolerance <distance>", "largest allowed distance per item, in scene units (default 0.001)")
    .option("--tension <tau>", "path, arclength: the Cardinal τ instead of the scene's")
    .option("--grain <n>", "path: points per segment instead of the scene's")
    .option("--endpoints <rule>", "path: phantom points duplicate or reflect instead of the scene's")
    .option("--time <seconds>", "ffd: time of the compared frame (default: the end of the animation)")
    .option("--figure <file>", "write an overlay of reference and output (.svg or .png)")
    .option("--submissions <dir>", "check every file of a directory on worker threads; print a CSV summary")
    .option("--csv <file>", "with --submissions: write the CSV summary to this file")
    .option("--workers <n>", "with --submissions: worker threads (default: one per core)")
    .option("--json", "print the report as JSON", false)
    .option("-q, --quiet", "print no closing line", false)
    .option("-f, --force", "overwrite an existing --figure or --csv file", false)
    .action(async (kind: string, scene: string, output: string | undefined, options: CheckCommandOptions) => {
      const code = await checkCommand(kind, scene, output, options, write, writeError);
      if (code !== EXIT_OK) throw new CliError("the output does not match the reference (see above)", code);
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
    if (error instanceof AnimlabInputError) {
      // Input the scene allows but the command cannot take (e.g. a 2D picture of an FFD scene).
      writeError(`animlab: ${error.message}\n`);
      return EXIT_BAD_INPUT;
    }
    writeError(`animlab: ${(error as Error).message ?? String(error)}\n`);
    return EXIT_RUNTIME;
  }
}
