import { samplePathScene } from "@animlab/core";
import { readSceneFile } from "../sceneFile.js";

/** `animlab sample <scene>`: the evaluated geometry as JSON. */
export function sampleCommand(sceneFile: string, pretty: boolean): string {
  const sample = samplePathScene(readSceneFile(sceneFile));
  return `${JSON.stringify(sample, null, pretty ? 2 : undefined)}\n`;
}
