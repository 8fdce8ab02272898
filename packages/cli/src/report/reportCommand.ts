import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { basename, join, relative, resolve, sep } from "node:path";
import { type Zippable, zipSync } from "fflate";
import type { ProgressMode } from "../animation/progress.js";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { figuresCommand } from "../figures/figuresCommand.js";
import { figuresLanguage } from "../figures/locales/index.js";
import { reportMarkdown } from "../figures/reportMarkdown.js";
import { reportMessages } from "./locales/index.js";

export interface ReportOptions {
  /** 学号姓名: the student number and name, also the archive's default name. */
  student?: string;
  /** The student's source tree (a directory or one file). */
  source?: string;
  /** The student's own scenes, added to the figures. */
  scene: string[];
  /** The archive (default `<student>.zip`). */
  output?: string;
  lang?: string;
  force: boolean;
  progress: ProgressMode;
  workers?: number;
}

export interface ReportResult {
  output: string;
  /** Every entry of the archive, in order. */
  entries: string[];
}

/** Directories of a source tree that are not sources: version control, installed packages. */
const SKIPPED = new Set(["node_modules", "__pycache__"]);

/**
 * Every file under `root` (sorted by name, relative, `/`-separated); a single file is itself.
 * Hidden files and directories (a leading `.`: .git, .vs) and node_modules are left out.
 */
export function sourceFiles(root: string): string[] {
  if (statSync(root).isFile()) return [basename(root)];
  const found: string[] = [];
  const walk = (dir: string) => {
    const entries = readdirSync(dir, { withFileTypes: true }).sort((a, b) =>
      a.name < b.name ? -1 : a.name > b.name ? 1 : 0,
    );
    for (const entry of entries) {
      if (entry.name.startsWith(".") || SKIPPED.has(entry.name)) continue;
      const path = join(dir, entry.name);
      if (entry.isDirectory()) walk(path);
      else if (entry.isFile()) found.push(relative(root, path).split(sep).join("/"));
    }
  };
  walk(root);
  return found;
}

/** 学号姓名 split at the end of its leading digits: "3200101234张三" → 3200101234, 张三. */
export function splitStudent(student: string): { studentNumber?: string; name?: string } {
  const match = /^(\d+)\s*(.*)$/u.exec(student);
  if (!match) return { name: student };
  return { studentNumber: match[1]!, ...(match[2] ? { name: match[2] } : {}) };
}

/**
 * `animlab report --student 学号姓名 --source src/ [--scene mine.json …] [-o 学号姓名.zip]`:
 * one zip archive with a top directory `学号姓名/` holding report.md (the report skeleton in the
 * guide's structure, the cover's 姓名 and 学号 filled in, the figures placed, the sources
 * listed), figures/ (the `animlab figures` set with the student's scenes, and its index.html)
 * and the source tree (源代码/ in Chinese, source/ in English). The course guide asks for
 * 学号姓名.rar; RAR archives can only be written by the proprietary rar program, so a .zip is
 * made; every entry's name is UTF-8 and flagged as such (bit 11), so Chinese names survive.
 */
export async function reportCommand(
  options: ReportOptions,
  writeError: (text: string) => void,
): Promise<ReportResult> {
  const r = reportMessages(figuresLanguage(options.lang));
  const student = options.student?.trim();
  if (!student) throw new CliError(r("errors.studentRequired"), EXIT_BAD_INPUT);
  if (/[/\\\0]/.test(student) || student === "." || student === "..")
    throw new CliError(r("errors.studentPlain", { student }), EXIT_BAD_INPUT);
  if (options.source === undefined) throw new CliError(r("errors.sourceRequired"), EXIT_BAD_INPUT);
  const source = resolve(options.source);
  if (!existsSync(source))
    throw new CliError(r("errors.sourceMissing", { source: options.source }), EXIT_BAD_INPUT);
  const sources = sourceFiles(source);
  if (sources.length === 0)
    throw new CliError(r("errors.sourceEmpty", { source: options.source }), EXIT_BAD_INPUT);
  const outputName = options.output ?? `${student}.zip`;
  const output = resolve(outputName);
  if (existsSync(output) && !options.force)
    throw new CliError(r("errors.outputExists", { output: outputName }), EXIT_BAD_INPUT);
  if (existsSync(output) && !statSync(output).isFile())
    throw new CliError(r("errors.outputNotFile", { output: outputName }), EXIT_BAD_INPUT);

  const work = mkdtempSync(join(tmpdir(), "animlab-report-"));
  try {
    const figuresDir = join(work, "figures");
    const figures = await figuresCommand(
      {
        out: figuresDir,
        force: false,
        progress: options.progress,
        scenes: options.scene,
        ...(options.lang !== undefined ? { lang: options.lang } : {}),
        ...(options.workers !== undefined ? { workers: options.workers } : {}),
      },
      writeError,
    );
    const r = reportMessages(figures.language);
    const files: Zippable = {};
    const entries: string[] = [];
    const add = (name: string, data: Uint8Array) => {
      // PNG and GIF are compressed already: stored as they are.
      files[`${student}/${name}`] = [data, { level: /\.(png|gif)$/.test(name) ? 0 : 6 }];
      entries.push(`${student}/${name}`);
    };
    const report = reportMarkdown(figures.sections, {
      language: figures.language,
      ...splitStudent(student),
      figuresPrefix: "figures/",
      sources: { directory: r("sourceDirectory"), files: sources },
    });
    add("report.md", new TextEncoder().encode(report));
    // The set's own report.md is the same skeleton without the student: left out.
    for (const file of figures.files)
      if (file !== "report.md") add(`figures/${file}`, readFileSync(join(figuresDir, file)));
    const single = statSync(source).isFile();
    for (const file of sources)
      add(`${r("sourceDirectory")}/${file}`, readFileSync(single ? source : join(source, file)));
    // A fixed time stamp (the zip format's earliest, 1980-01-01): the same inputs, the same archive.
    writeFileSync(output, zipSync(files, { mtime: new Date(1980, 0, 1) }));
    return { output: outputName, entries };
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(r("errors.failed", { message: (error as Error).message }), EXIT_RUNTIME);
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}
