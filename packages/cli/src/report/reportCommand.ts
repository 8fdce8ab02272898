import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { basename, join, relative, resolve, sep } from "node:path";
import { type Zippable, zipSync } from "fflate";
import type { ProgressMode } from "../animation/progress.js";
import { CliError, EXIT_BAD_INPUT, EXIT_RUNTIME } from "../exitCodes.js";
import { figuresCommand } from "../figures/figuresCommand.js";

export interface ReportOptions {
  /** 学号姓名: the student number and name, also the archive's default name. */
  student?: string;
  /** The student's source tree (a directory or one file), packed under `源代码/`. */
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

/** Every file under `root` (sorted, relative, `/`-separated); a single file is itself. */
function sourceFiles(root: string): string[] {
  if (statSync(root).isFile()) return [basename(root)];
  const found: string[] = [];
  const walk = (dir: string) => {
    for (const entry of readdirSync(dir, { withFileTypes: true }).sort((a, b) =>
      a.name < b.name ? -1 : 1,
    )) {
      const path = join(dir, entry.name);
      if (entry.isDirectory()) walk(path);
      else if (entry.isFile()) found.push(relative(root, path).split(sep).join("/"));
    }
  };
  walk(root);
  return found;
}

/**
 * `animlab report --student 学号姓名 --source src/ [--scene mine.json …] [-o 学号姓名.zip]`:
 * the report skeleton, the figures (the `animlab figures` set, with the student's scenes) and
 * the source tree in one zip archive. The course guide asks for 学号姓名.rar; RAR archives can
 * only be written by the proprietary rar program, so a .zip is made (every entry's name is
 * UTF-8, flagged as such, so Chinese file names survive).
 */
export async function reportCommand(
  options: ReportOptions,
  writeError: (text: string) => void,
): Promise<ReportResult> {
  const student = options.student?.trim();
  if (!student)
    throw new CliError("--student is required: your 学号姓名, e.g. --student 3200101234张三", EXIT_BAD_INPUT);
  if (/[/\\]/.test(student))
    throw new CliError(`--student ${student}: must not contain / or \\`, EXIT_BAD_INPUT);
  if (options.source === undefined)
    throw new CliError("--source is required: the directory of your program's source files", EXIT_BAD_INPUT);
  const source = resolve(options.source);
  if (!existsSync(source))
    throw new CliError(`--source ${options.source}: no such file or directory`, EXIT_BAD_INPUT);
  const output = resolve(options.output ?? `${student}.zip`);
  if (existsSync(output) && !options.force)
    throw new CliError(
      `-o ${options.output ?? `${student}.zip`}: exists; pass --force to replace it`,
      EXIT_BAD_INPUT,
    );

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
    const files: Zippable = {};
    const entries: string[] = [];
    const add = (name: string, data: Uint8Array) => {
      files[name] = [data, { level: name.endsWith(".png") || name.endsWith(".gif") ? 0 : 6 }];
      entries.push(name);
    };
    add(`${student}/report.md`, readFileSync(join(figuresDir, "report.md")));
    for (const file of figures.files) add(`${student}/figures/${file}`, readFileSync(join(figuresDir, file)));
    for (const file of sourceFiles(source)) {
      const path = statSync(source).isFile() ? source : join(source, file);
      add(`${student}/源代码/${file}`, readFileSync(path));
    }
    writeFileSync(output, zipSync(files, { mtime: new Date(1980, 0, 1) }));
    return { output: options.output ?? `${student}.zip`, entries };
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(`report: ${(error as Error).message}`, EXIT_RUNTIME);
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}
