import { join } from "node:path";
import { type FfdScene, ffdFitView } from "@animlab/core";
import { drawingFrameSource } from "@animlab/core/animation";
import { loadFfdMesh } from "../meshes.js";
import { readExample } from "./examples.js";
import { type FfdLineModel, ffdLineModel, ffdLinePicture } from "./ffdLineDrawing.js";
import { type Figure, type FigureSection, type FigureTable, formatNumber, lazyTable } from "./figureSet.js";
import { panelGrid } from "./layout.js";
import { type FiguresMessages, sceneTitle } from "./locales/index.js";

export const FFD_EXAMPLES = [
  { file: "ffd-twisting-rod.json", name: "twisting-rod", label: "exampleTwistingRod" },
  { file: "ffd-teapot-squash.json", name: "teapot", label: "exampleTeapot" },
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
export function ffdSection(examples: string, m: FiguresMessages): FigureSection {
  const figures: Figure[] = [];
  const tables: FigureTable[] = [];
  for (const { file, name, label } of FFD_EXAMPLES) {
    const scene = readExample(examples, file, "ffd");
    const part = ffdFigures(
      `ffd/${name}`,
      m(`ffd.${label}`),
      scene,
      join(examples, file),
      m,
      (title, end, fps) => m("ffd.gifCaption", { title, end, fps }),
    );
    figures.push(...part.figures);
    tables.push(part.table);
  }
  return {
    id: "ffd",
    title: m("ffd.title"),
    reportTitle: m("ffd.reportTitle"),
    discuss: m("ffd.discuss", { returnObjects: true }),
    figures,
    tables,
  };
}

/**
 * One FFD scene's figures: lattice and mesh before and after (`<name>-before-after`), the GIF
 * (`<name>`) and the local-coordinate table (id `ffd-<last part of name>-local`). The mesh is
 * read (relative to `sceneFile`) once, when the first of them is built.
 */
export function ffdFigures(
  name: string,
  label: string,
  scene: FfdScene,
  sceneFile: string,
  m: FiguresMessages,
  gifCaption: (title: string, end: string, fps: string) => string,
): { figures: Figure[]; table: FigureTable } {
  let cached: FfdModel | undefined;
  const model = () => {
    cached ??= ffdModel(scene, sceneFile);
    return cached;
  };
  const [l, mm, n] = scene.lattice.divisions;
  const camera = scene.display.camera;
  const end = scene.animation.duration;
  const lattice = `${l + 1} × ${mm + 1} × ${n + 1}`;
  const title = sceneTitle(m, scene.title);
  const figures: Figure[] = [
    {
      kind: "picture",
      name: `${name}-before-after`,
      title: m("ffd.beforeAfterTitle", { label }),
      caption: m("ffd.beforeAfterCaption", {
        title,
        lattice,
        basis: scene.lattice.basis === "bernstein" ? m("ffd.bernstein") : m("ffd.bspline"),
        end: String(end),
        azimuth: String(camera.azimuth),
        elevation: String(camera.elevation),
      }),
      draw: () => {
        const states = [model().stateAt(0), model().stateAt(end)];
        const view = ffdFitView(
          states.flatMap((s) => [s.controlPoints, s.positions]),
          camera,
          PANEL.width,
          PANEL.height,
        );
        return panelGrid(
          states.map((state, index) => ({
            drawing: ffdLinePicture(model(), state, PANEL, { view }),
            caption: index === 0 ? m("ffd.before") : m("ffd.after", { end: String(end) }),
          })),
        );
      },
    },
    {
      kind: "animation",
      name,
      title: m("ffd.gifTitle", { label }),
      caption: gifCaption(title, String(end), String(FFD_GIF_FPS)),
      frameCount: ffdGifFrames(scene),
      source: () => {
        const all = fitTimes(end).flatMap((t) => {
          const state = model().stateAt(t);
          return [state.controlPoints, state.positions];
        });
        const view = ffdFitView(all, camera, CLIP.width, CLIP.height);
        return drawingFrameSource({
          settings: { ...CLIP, fps: FFD_GIF_FPS, duration: end, loop: false },
          title: m("ffd.gifTitle", { label }),
          draw: (time) =>
            ffdLinePicture(model(), model().stateAt(time), CLIP, {
              view,
              caption: m("ffd.frameCaption", { time: time.toFixed(2) }),
            }),
        });
      },
    },
  ];
  const tableName = name.slice(name.lastIndexOf("/") + 1);
  return { figures, table: localCoordinateTable(tableName, label, model, end, m) };
}

/** (s, t, u) of a few vertices spread over the mesh, with their rest and deformed positions. */
function localCoordinateTable(
  name: string,
  label: string,
  modelOf: () => FfdModel,
  end: number,
  m: FiguresMessages,
): FigureTable {
  return lazyTable(`ffd-${name}-local`, () => {
    const model = modelOf();
    const count = model.mesh.positions.length / 3;
    return {
      title: m("ffd.localTitle", { label, count: String(TABLE_VERTICES) }),
      caption: m("ffd.localCaption", { label, count: String(count), end: String(end) }),
      header: m("ffd.localHeader", { end: String(end), returnObjects: true }),
      rows: localCoordinateRows(model, end),
    };
  });
}

/** The local-coordinate table's rows: vertex, rest position, (s, t, u), deformed position. */
function localCoordinateRows(model: FfdModel, end: number): string[][] {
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
  return rows;
}
