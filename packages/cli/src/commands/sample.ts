import { sampleScene } from "@animlab/core";
import { readSceneFile } from "../sceneFile.js";

/** `animlab sample <scene>`: the evaluated geometry as JSON (for a motion: t, u, s, position and tangent or frame per frame). */
export function sampleCommand(sceneFile: string, pretty: boolean): string {
  const sample = sampleScene(readSceneFile(sceneFile));
  return `${JSON.stringify(sample, null, pretty ? 2 : undefined)}\n`;
}
