import { join } from "node:path";
import { type FfdScene, ffdFitView } from "@animlab/core";
import { drawingFrameSource } from "@animlab/core/animation";
import { loadFfdMesh } from "../meshes.js";
import { readExample } from "./examples.js";
import { type FfdLineModel, ffdLineModel, ffdLinePicture } from "./ffdLineDrawing.js";
import { type Figure, type FigureSection, type FigureTable, formatNumber } from "./figureSet.js";
import { panelGrid } from "./layout.js";

export const FFD_EXAMPLES = [
  { file: "ffd-twisting-rod.json", name: "twisting-rod", label: "Twisting rod" },
  { file: "ffd-teapot-squash.json", name: "teapot", label: "Teapot" },
] as const;

const PANEL = { width: 420, height: 360 };
const CLIP = { width: 360, height: 300 };
/** The GIF of each example: 6 frames per second over the scene's duration, both ends shown. */
export const FFD_GIF_FPS = 6;
/** Vertices listed in the local-coordinate table (spread over the mesh). */
const TABLE_VERTICES = 6;

type FfdModel = FfdLineModel;

function ffdModel(scene: FfdScene, sceneFile: string): FfdModel {
  return ffdLineModel(scene, loadFfdMesh(scene.mesh, sceneFile));
}

/** The frame count of an FFD example's GIF (fixed by its duration). */
export function ffdGifFrames(scene: FfdScene): number {
  return Math.round(scene.animation.duration * FFD_GIF_FPS) + 1;
}

/** Times sampled to fit one view around the whole animation. */
function fitTimes(duration: number): number[] {
  return Array.from({ length: 9 }, (_, i) => (duration * i) / 8);
}

/** Lab 3, free-form deformation: lattice and mesh before and after, the GIF, local coordinates. */
export function ffdSection(examples: string): FigureSection {
  const figures: Figure[] = [];
  const tables: FigureTable[] = [];
  const models = new Map<string, FfdModel>();
  const modelOf = (file: string, scene: FfdScene) => {
    let model = models.get(file);
    if (!model) {
      model = ffdModel(scene, join(examples, file));
      models.set(file, model);
    }
    return model;
  };
  for (const { file, name, label } of FFD_EXAMPLES) {
    const scene = readExample(examples, file, "ffd");
    const [l, m, n] = scene.lattice.divisions;
    const camera = scene.display.camera;
    const end = scene.animation.duration;
    const lattice = `${l + 1} × ${m + 1} × ${n + 1}`;
    figures.push({
      kind: "picture",
      name: `ffd/${name}-before-after`,
      title: `${label}: lattice and mesh before and after`,
      caption: `${scene.title}: the ${lattice} ${scene.lattice.basis === "bernstein" ? "Bernstein" : "B-spline"} lattice (red) and the mesh's wire edges (blue) at rest (t = 0) and deformed (t = ${end} s), orthographic view from azimuth ${camera.azimuth}°, elevation ${camera.elevation}°.`,
      draw: () => {
        const model = modelOf(file, scene);
        const states = [model.stateAt(0), model.stateAt(end)];
        const view = ffdFitView(
          states.flatMap((s) => [s.controlPoints, s.positions]),
          camera,
          PANEL.width,
          PANEL.height,
        );
        return panelGrid(
          states.map((state, index) => ({
            drawing: ffdLinePicture(model, state, PANEL, { view }),
            caption: index === 0 ? "before (t = 0)" : `after (t = ${end} s)`,
          })),
        );
      },
    });
    figures.push({
      kind: "animation",
      name: `ffd/${name}`,
      title: `${label}: the FFD animation`,
      caption: `${scene.title}: the example animation, ${end} s at ${FFD_GIF_FPS} fps; the lattice moves and the mesh follows.`,
      frameCount: ffdGifFrames(scene),
      source: () => {
        const model = modelOf(file, scene);
        const all = fitTimes(end).flatMap((t) => {
          const state = model.stateAt(t);
          return [state.controlPoints, state.positions];
        });
        const view = ffdFitView(all, camera, CLIP.width, CLIP.height);
        return drawingFrameSource({
          settings: { ...CLIP, fps: FFD_GIF_FPS, duration: end, loop: false },
          title: `${label}: the FFD animation`,
          draw: (time) =>
            ffdLinePicture(model, model.stateAt(time), CLIP, { view, caption: `t = ${time.toFixed(2)} s` }),
        });
      },
    });
    tables.push(localCoordinateTable(name, label, modelOf(file, scene), end));
  }
  return {
    id: "ffd",
    title: "Free-form deformation",
    reportTitle: "三维 Free Form Deformation (FFD)",
    discuss: [
      "How the local coordinates (s, t, u) of a vertex are found from the lattice frame X0 + sS + tT + uU.",
      "How a deformed vertex is the Bernstein-weighted sum of the moved control points, and why a vertex with s, t, u in [0, 1] stays inside their convex hull.",
      "How the animation is designed (which control points move, and when).",
    ],
    figures,
    tables,
  };
}

/** (s, t, u) of a few vertices spread over the mesh, with their rest and deformed positions. */
function localCoordinateTable(name: string, label: string, model: FfdModel, end: number): FigureTable {
  const { mesh } = model;
  const count = mesh.positions.length / 3;
  const binding = model.animation.ffd.bind(mesh.positions);
  const deformed = model.stateAt(end).positions;
  const rows: string[][] = [];
  for (let r = 0; r < TABLE_VERTICES; r++) {
    const v = Math.round((r * (count - 1)) / (TABLE_VERTICES - 1));
    const triple = (values: ArrayLike<number>) =>
      `(${[0, 1, 2].map((a) => formatNumber(values[3 * v + a]!, 4)).join(", ")})`;
    rows.push([String(v), triple(mesh.positions), triple(binding.local), triple(deformed)]);
  }
  return {
    id: `ffd-${name}-local`,
    title: `${label}: local coordinates of ${TABLE_VERTICES} vertices`,
    caption: `${label} (${count} vertices): the rest position X, the local coordinates (s, t, u) with X = X0 + sS + tT + uU, and the deformed position at t = ${end} s.`,
    header: ["vertex", "rest X (x, y, z)", "(s, t, u)", `deformed at t = ${end} s`],
    rows,
  };
}
