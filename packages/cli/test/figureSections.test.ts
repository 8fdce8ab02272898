import { copyFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { examplesDirectory } from "../src/figures/examples.js";
import { type Figure, type FigureTable, lazyTable } from "../src/figures/figureSet.js";
import { figureSection, figureSections } from "../src/figures/figuresCommand.js";
import { readStudentScenes } from "../src/figures/sceneFigures.js";
import { root, scratch } from "./runAnimlab.js";

// Issue 17 goal 5: a worker of `animlab figures --workers n` builds only the sections of the
// figures it is given (figureSection), and no section's tables (lazyTable); what it builds must be
// what the whole set (figureSections) holds, figure for figure, so that its files are the same.

/** What a figure is, short of drawing it: kind, name, title, caption, frame count. */
const outline = (figure: Figure) => ({
  kind: figure.kind,
  name: figure.name,
  title: figure.title,
  caption: figure.caption,
  frames: figure.kind === "animation" ? figure.frameCount : 0,
});

describe("figure sections on their own", () => {
  it("figureSection(id) holds the figures of figureSections' section of that id, in order, student scenes joined", () => {
    const dir = scratch("figure-sections");
    const scenes = [
      ["morph-house-star.json", "house star.json"],
      ["ffd-twisting-rod.json", "rod.json"],
      ["path-closed-3d.json", "mine.json"],
      ["motion-car-road.json", "road.json"],
    ].map(([example, name]) => {
      copyFileSync(join(root, "examples", example!), join(dir, name!));
      return join(dir, name!);
    });
    for (const language of ["en", "zh-CN"] as const) {
      for (const files of [[], scenes]) {
        const whole = figureSections(examplesDirectory(), language, files);
        const students = readStudentScenes(files);
        expect(whole.map((s) => s.id)).toEqual(["path", "morph", "ffd", "arclength"]);
        for (const section of whole) {
          const alone = figureSection(section.id, examplesDirectory(), language, students);
          expect(alone.figures.map(outline)).toEqual(section.figures.map(outline));
          expect(alone.tables.map((t) => t.id)).toEqual(section.tables.map((t) => t.id));
        }
        // The student's scenes add figures to their sections.
        const count = whole.reduce((n, s) => n + s.figures.length, 0);
        expect(count).toBe(files.length === 0 ? 38 : 38 + 2 + 2 + 1 + 3);
      }
    }
  });

  it("a lazy table is computed once, on its first read, and not for its id", () => {
    let builds = 0;
    const table: FigureTable = lazyTable("t-1", () => {
      builds++;
      return { title: "T", caption: "C", header: ["a", "b"], rows: [["1", "2"]] };
    });
    expect(table.id).toBe("t-1");
    expect(builds).toBe(0);
    expect(table.rows).toEqual([["1", "2"]]);
    expect(table.header).toEqual(["a", "b"]);
    expect([table.title, table.caption]).toEqual(["T", "C"]);
    expect(builds).toBe(1);
  });

  it("the built-in tables are the same when read in any order (each computed on its own)", () => {
    const read = (tables: FigureTable[]) =>
      tables.map((t) => ({ id: t.id, title: t.title, caption: t.caption, header: t.header, rows: t.rows }));
    const first = figureSections(examplesDirectory(), "en").flatMap((s) => s.tables);
    const second = figureSections(examplesDirectory(), "en").flatMap((s) => s.tables);
    const forwards = read(first);
    const backwards = read([...second].reverse()).reverse();
    expect(backwards).toEqual(forwards);
    expect(forwards.map((t) => t.id)).toEqual([
      "morph-quality",
      "ffd-twisting-rod-local",
      "ffd-teapot-local",
      "arclength-error",
    ]);
    for (const table of forwards) {
      expect(table.rows.length).toBeGreaterThan(0);
      for (const row of table.rows) expect(row.length).toBe(table.header.length);
    }
  });
});
