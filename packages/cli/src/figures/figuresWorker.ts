import { parentPort, workerData } from "node:worker_threads";
import type { Language } from "@animlab/core";
import { serveQueue } from "../batch/workerQueue.js";
import { figureSections, writeFigure } from "./figuresCommand.js";

/**
 * A worker thread of `animlab figures --workers n`: builds the figure set's sections once from
 * the examples (workerData.examples), in workerData.language with the student's workerData.scenes, then writes each figure it is given (its index in the set)
 * into workerData.directory, reporting every picture or frame done.
 */
const { examples, directory, language, scenes } = workerData as {
  examples: string;
  directory: string;
  language: Language;
  scenes: string[];
};
const figures = figureSections(examples, language, scenes).flatMap((section) => section.figures);
serveQueue<number, null>(parentPort, async (index, progress) => {
  const figure = figures[index];
  if (!figure) throw new Error(`no figure ${index} (the set has ${figures.length})`);
  await writeFigure(figure, directory, async () => progress());
  return null;
});
