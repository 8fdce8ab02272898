import { sampleFfdScene, sampleScene } from "@animlab/core";
import { loadFfdMeshAsync } from "../meshes.js";
import { readSceneFile } from "../sceneFile.js";

/**
 * `animlab sample <scene>`: the evaluated geometry as JSON — for a path the emitted points and
 * per-segment data; for a motion t, u, s, position and tangent or frame per frame; for a morph
 * every in-between with its quality figures; for an FFD the lattice and deformed vertices per
 * frame (only bounds and fold-over counts with `summary`).
 */
export async function sampleCommand(sceneFile: string, pretty: boolean, summary = false): Promise<string> {
  const scene = readSceneFile(sceneFile);
  const sample =
    scene.kind === "ffd"
      ? sampleFfdScene(scene, await loadFfdMeshAsync(scene.mesh, sceneFile), { summary })
      : sampleScene(scene);
  return `${JSON.stringify(sample, null, pretty ? 2 : undefined)}\n`;
}
