import type { Drawing } from "@animlab/core";
import type { FrameSource } from "@animlab/core/animation";

/**
 * What `animlab figures` writes: captioned pictures (SVG + PNG), animations (GIF) and tables,
 * grouped by lab. Each entry builds its content only when it is written, so the progress bar
 * moves while the work is done.
 */

/** A still picture, written as `<name>.svg` and `<name>.png` (the PNG is the SVG drawn by resvg). */
export interface PictureFigure {
  kind: "picture";
  /** Path without extension, relative to the output directory: "path/tension-sweep". */
  name: string;
  /** Accessible title of the SVG and the figure's heading. */
  title: string;
  caption: string;
  draw(): Drawing;
}

/** An animation, written as `<name>.gif`; its frame count is fixed (the same file every run). */
export interface AnimationFigure {
  kind: "animation";
  name: string;
  title: string;
  caption: string;
  /** Frames the GIF must have (checked when it is built). */
  frameCount: number;
  source(): FrameSource;
}

export type Figure = PictureFigure | AnimationFigure;

/** A table of numbers for the report, written into index.html and report.md. */
export interface FigureTable {
  id: string;
  title: string;
  caption: string;
  header: string[];
  rows: string[][];
}

/**
 * A table whose content is computed when first read (its id at once, for the name checks): a
 * worker thread that only writes figures never computes the set's tables, and with workers the
 * main thread computes them while the workers draw.
 */
export function lazyTable(id: string, build: () => Omit<FigureTable, "id">): FigureTable {
  let built: Omit<FigureTable, "id"> | undefined;
  const content = () => {
    built ??= build();
    return built;
  };
  return {
    id,
    get title() {
      return content().title;
    },
    get caption() {
      return content().caption;
    },
    get header() {
      return content().header;
    },
    get rows() {
      return content().rows;
    },
  };
}

/** One lab's part of the set. */
export interface FigureSection {
  id: "path" | "morph" | "ffd" | "arclength";
  title: string;
  /** The report heading of the lab, Chinese alongside (the course guide's name). */
  reportTitle: string;
  /** What the course asks the report to discuss about these figures. */
  discuss: string[];
  figures: Figure[];
  tables: FigureTable[];
}

/** The files a figure produces, relative to the output directory. */
export function figureFiles(figure: Figure): string[] {
  return figure.kind === "picture" ? [`${figure.name}.svg`, `${figure.name}.png`] : [`${figure.name}.gif`];
}

/** Work units of a figure for the progress bar: one per rasterised picture or frame. */
export function figureWork(figure: Figure): number {
  return figure.kind === "picture" ? 1 : figure.frameCount;
}

/** A number for a table: `digits` significant digits, exponent form for tiny values, "0" for 0. */
export function formatNumber(value: number, digits = 4): string {
  if (value === 0) return "0";
  if (!Number.isFinite(value)) return String(value);
  const magnitude = Math.abs(value);
  if (magnitude < 1e-3 || magnitude >= 1e7) return value.toExponential(digits - 1).replace(/^-/, "−");
  return Number(value.toPrecision(digits)).toString().replace(/^-/, "−");
}
