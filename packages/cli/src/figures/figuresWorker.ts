import { parentPort, workerData } from "node:worker_threads";
import type { Language } from "@animlab/core";
import { serveQueue } from "../batch/workerQueue.js";
import type { FigureSection } from "./figureSet.js";
import { type FigureTask, figureSection, writeFigure } from "./figuresCommand.js";
import { readStudentScenes } from "./sceneFigures.js";

/**
 * A worker thread of `animlab figures --workers n`: writes each figure it is given (its section
 * and its index there) into workerData.directory, reporting every picture or frame done. It
 * builds a section from the examples (workerData.examples, in workerData.language, with the
 * student's workerData.scenes) when it is first given one of its figures, and only then: the
 * sections' tables are left to the main thread.
 */
const { examples, directory, language, scenes } = workerData as {
  examples: string;
  directory: string;
  language: Language;
  scenes: string[];
};
const students = readStudentScenes(scenes);
const built = new Map<FigureSection["id"], FigureSection>();
serveQueue<FigureTask, null>(parentPort, async ({ section, index }, progress) => {
  let figures = built.get(section)?.figures;
  if (!figures) {
    const made = figureSection(section, examples, language, students);
    built.set(section, made);
    figures = made.figures;
  }
  const figure = figures[index];
  if (!figure) throw new Error(`no figure ${index} (the set has ${figures.length})`);
  await writeFigure(figure, directory, async () => progress());
  return null;
});
