import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync, writeFileSync } from "node:fs";
import { basename, dirname, join, relative, resolve } from "node:path";
import { drawingToSvg, type Language } from "@animlab/core";
import { gifWriter } from "../animation/gifWriter.js";
import { type ProgressMode, progressReporter } from "../animation/progress.js";
import { runOnWorkers } from "../batch/workerQueue.js";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { currentLanguage } from "../i18n/index.js";
import { rasterizeSvg, svgToPng } from "../rasterize.js";
import { arcLengthSection } from "./arcLengthFigures.js";
import { examplesDirectory } from "./examples.js";
import { ffdSection } from "./ffdFigures.js";
import { type Figure, type FigureSection, figureFiles, figureWork } from "./figureSet.js";
import { indexHtml } from "./indexHtml.js";
import { type FiguresMessages, figuresLanguage, figuresMessages } from "./locales/index.js";
import { morphSection } from "./morphFigures.js";
import { pathSection } from "./pathFigures.js";
import { reportMarkdown } from "./reportMarkdown.js";
import { readStudentScenes, type StudentScene, withStudentScenes } from "./sceneFigures.js";

export interface FiguresOptions {
  out: string;
  force: boolean;
  progress: ProgressMode;
  /** Worker threads that write the figures (default 1: this thread). */
  workers?: number;
  /** The student's own scene files, added to the set. */
  scenes?: string[];
  /** Language of the texts: "en" or "zh-CN" (default: from LANG). */
  lang?: string;
}

export interface FiguresResult {
  out: string;
  files: string[];
  /** The set's sections (what report.md and index.html show). */
  sections: FigureSection[];
  language: Language;
}

/** The builders of the set's sections, in the set's order. */
const SECTIONS: Record<FigureSection["id"], (examples: string, m: FiguresMessages) => FigureSection> = {
  path: pathSection,
  morph: morphSection,
  ffd: ffdSection,
  arclength: arcLengthSection,
};

/**
 * Every section of the set in `language`, built from the examples in `examples`, with the
 * student's scene files joined (nothing is rendered yet, and the tables are computed when read).
 */
export function figureSections(
  examples: string,
  language: Language = "en",
  scenes: readonly string[] = [],
): FigureSection[] {
  const m = figuresMessages(language);
  const students = readStudentScenes(scenes);
  const sections = Object.values(SECTIONS).map((build) => build(examples, m));
  return students.length > 0 ? withStudentScenes(sections, students, m) : sections;
}

/**
 * One section of the set, as figureSections builds it (the student's scenes of its kind joined
 * after the examples'): what a worker thread builds for the figures it is given. The names were
 * checked against each other when the whole set was built.
 */
export function figureSection(
  id: FigureSection["id"],
  examples: string,
  language: Language,
  students: readonly StudentScene[],
): FigureSection {
  const m = figuresMessages(language);
  const section = SECTIONS[id](examples, m);
  return students.length > 0 ? withStudentScenes([section], students, m)[0]! : section;
}

/** Computes every table of the sections (each is computed once, when first read: lazyTable). */
function computeTables(sections: readonly FigureSection[]): void {
  for (const section of sections) for (const table of section.tables) void table.rows;
}

/** Every file the set writes, relative to the output directory, in index order. */
export function figureSetFiles(sections: FigureSection[]): string[] {
  return [...sections.flatMap((s) => s.figures.flatMap(figureFiles)), "index.html", "report.md"];
}

/**
 * `animlab figures [--out dir]`: every figure, animation and table of the lab report from the
 * built-in examples, with index.html and report.md. The set is built in a hidden directory
 * beside the output and moved into place when complete, so a failure or Ctrl-C leaves nothing
 * half-written. An existing non-empty output directory is refused (exit 2) unless `force`,
 * which writes the set's files into it (other files there are left alone).
 */
export async function figuresCommand(
  options: FiguresOptions,
  writeError: (text: string) => void,
): Promise<FiguresResult> {
  const language = figuresLanguage(options.lang);
  const m = figuresMessages(language);
  const out = resolve(options.out);
  const existing = existsSync(out);
  if (existing && !statSync(out).isDirectory()) {
    throw new CliError(m("errors.notDirectory", { out: options.out }), EXIT_BAD_INPUT);
  }
  const empty = !existing || readdirSync(out).length === 0;
  if (!empty && !options.force) {
    throw new CliError(m("errors.notEmpty", { out: options.out }), EXIT_BAD_INPUT);
  }
  const scenes = (options.scenes ?? []).map((file) => resolve(file));
  const sections = figureSections(examplesDirectory(), language, options.scenes ?? []);
  const files = figureSetFiles(sections);
  const figures = sections.flatMap((s) => s.figures);
  if (!empty) checkTargets(out, files, m);

  const temporary = join(dirname(out), `.${basename(out)}.${process.pid}.figures.tmp`);
  let interrupted: NodeJS.Signals | null = null;
  const onSignal = (signal: NodeJS.Signals) => {
    interrupted = signal;
  };
  process.once("SIGINT", onSignal);
  process.once("SIGTERM", onSignal);
  const progress = progressReporter(options.progress, writeError, m("progress", { out: options.out }));
  const checkInterrupt = async () => {
    await new Promise<void>((done) => setImmediate(done));
    if (interrupted) throw new CliError(m("errors.interrupted", { signal: interrupted }), EXIT_RUNTIME);
  };
  let done = 0;
  progress.start(figures.reduce((sum, f) => sum + figureWork(f), 0));
  try {
    mkdirSync(temporary, { recursive: true });
    const workers = Math.min(options.workers ?? 1, figures.length);
    if (workers > 1) {
      // The workers draw the figures; this thread computes the tables meanwhile (they are
      // lazy: figureSections builds only their ids), once the workers are on their way.
      const drawn = writeFiguresOnWorkers(
        sections,
        { language, scenes },
        temporary,
        workers,
        () => progress.update(++done),
        () => interrupted,
        m,
      );
      await new Promise<void>((done) => setImmediate(done));
      let tablesFailed: { error: unknown } | null = null;
      try {
        computeTables(sections);
      } catch (error) {
        tablesFailed = { error };
      }
      await drawn;
      if (tablesFailed) throw tablesFailed.error;
    } else {
      computeTables(sections);
      for (const figure of figures) {
        await writeFigure(figure, temporary, async () => {
          await checkInterrupt();
          progress.update(++done);
        });
      }
    }
    writeFileSync(join(temporary, "index.html"), indexHtml(sections, files, m));
    writeFileSync(join(temporary, "report.md"), reportMarkdown(sections, { language }));
    await checkInterrupt();
    commit(temporary, out, files, empty, m);
  } catch (error) {
    rmSync(temporary, { recursive: true, force: true });
    if (error instanceof CliError) throw error;
    throw new CliError(m("errors.failed", { message: (error as Error).message }), EXIT_RUNTIME);
  } finally {
    progress.stop();
    process.off("SIGINT", onSignal);
    process.off("SIGTERM", onSignal);
  }
  return { out: options.out, files, sections, language };
}

/** A figure of the set as a worker is given it: its section and its index there. */
export interface FigureTask {
  section: FigureSection["id"];
  index: number;
}

/**
 * Writes the figures on `count` worker threads (figuresWorker.ts: each builds only the sections
 * of the figures it is given, from the same examples, and writes them into `directory`), the
 * largest first so that the last to finish is a small one. Each file is the one this thread
 * would write.
 */
async function writeFiguresOnWorkers(
  sections: readonly FigureSection[],
  set: { language: Language; scenes: string[] },
  directory: string,
  count: number,
  step: () => void,
  interrupted: () => NodeJS.Signals | null,
  m: FiguresMessages,
): Promise<void> {
  const tasks = sections.flatMap((section) =>
    section.figures.map((figure, index) => ({
      task: { section: section.id, index },
      work: figureWork(figure),
    })),
  );
  const order = tasks
    .map((_, i) => i)
    .sort((a, b) => tasks[b]!.work - tasks[a]!.work || a - b)
    .map((i) => tasks[i]!.task);
  const stop = new AbortController();
  const poll = setInterval(() => {
    const signal = interrupted();
    if (signal) stop.abort(new CliError(m("errors.interrupted", { signal }), EXIT_RUNTIME));
  }, 100);
  try {
    await runOnWorkers<FigureTask, null>({
      script: new URL("./figuresWorker.js", import.meta.url),
      workerData: { examples: examplesDirectory(), directory, ...set },
      tasks: order,
      count,
      onProgress: step,
      signal: stop.signal,
    });
  } finally {
    clearInterval(poll);
  }
}

/** Renders one figure into `directory`; `step` is called after each unit of work. */
export async function writeFigure(
  figure: Figure,
  directory: string,
  step: () => Promise<void>,
): Promise<void> {
  const base = join(directory, figure.name);
  mkdirSync(dirname(base), { recursive: true });
  if (figure.kind === "picture") {
    await step();
    const svg = drawingToSvg(figure.draw(), figure.title);
    writeFileSync(`${base}.svg`, svg);
    writeFileSync(`${base}.png`, svgToPng(svg));
    return;
  }
  const source = figure.source();
  if (source.frameCount !== figure.frameCount) {
    throw new Error(
      figuresMessages(currentLanguage())("errors.frameCount", {
        name: figure.name,
        frames: String(source.frameCount),
        expected: String(figure.frameCount),
      }),
    );
  }
  const writer = gifWriter(`${base}.gif`, false, source);
  try {
    for (let index = 0; index < source.frameCount; index++) {
      await step();
      await writer.write(rasterizeSvg(source.frameSvg(index)), index);
    }
    await writer.commit();
  } catch (error) {
    await writer.abort();
    throw error;
  }
}

/** Every file of the set can go into `out`: no directory where a file goes, no file where a directory goes. */
function checkTargets(out: string, files: string[], m: FiguresMessages): void {
  for (const file of files) {
    const target = join(out, file);
    if (existsSync(target) && !statSync(target).isFile()) {
      throw new CliError(m("errors.inTheWayFile", { out, file }), EXIT_RUNTIME);
    }
    for (let dir = dirname(target); dir.length > out.length; dir = dirname(dir)) {
      if (existsSync(dir) && !statSync(dir).isDirectory()) {
        throw new CliError(
          m("errors.inTheWayDirectory", { out, directory: relative(out, dir) }),
          EXIT_RUNTIME,
        );
      }
    }
  }
}

/** Moves the finished set into place: the whole directory, or (with --force) file by file. */
function commit(temporary: string, out: string, files: string[], empty: boolean, m: FiguresMessages): void {
  try {
    if (empty) {
      if (existsSync(out)) rmSync(out, { recursive: true });
      mkdirSync(dirname(out), { recursive: true });
      renameSync(temporary, out);
      return;
    }
    // Checked again before anything moves: nothing is moved unless everything can be.
    checkTargets(out, files, m);
    for (const file of files) {
      mkdirSync(dirname(join(out, file)), { recursive: true });
      renameSync(join(temporary, file), join(out, file));
    }
    rmSync(temporary, { recursive: true, force: true });
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(m("errors.cannotWrite", { out, message: (error as Error).message }), EXIT_RUNTIME);
  }
}
