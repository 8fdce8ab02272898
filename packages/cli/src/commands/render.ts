import { drawingToSvg, sceneDrawing } from "@animlab/core";
import { outputFormat, writeFileAtomic } from "../output.js";
import { svgToPng } from "../rasterize.js";
import { readSceneFile } from "../sceneFile.js";

export interface RenderOptions {
  output: string;
  force: boolean;
  scale: number;
}

/** `animlab render <scene> -o out.svg|out.png`: the scene's picture, as the studio shows it. */
export function renderCommand(sceneFile: string, options: RenderOptions): string {
  const format = outputFormat(options.output);
  const scene = readSceneFile(sceneFile);
  const svg = drawingToSvg(sceneDrawing(scene), scene.title);
  writeFileAtomic(options.output, format === "svg" ? svg : svgToPng(svg, options.scale), options.force);
  return options.output;
}
