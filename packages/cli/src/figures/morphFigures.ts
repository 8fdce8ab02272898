import {
  buildSceneMorph,
  fitView,
  type Morph,
  type MorphMethodName,
  type MorphScene,
  morphFrameTimes,
  morphSceneDrawing,
  type ViewTransform,
} from "@animlab/core";
import { drawingFrameSource } from "@animlab/core/animation";
import { readExample } from "./examples.js";
import { type Figure, type FigureSection, type FigureTable, formatNumber, lazyTable } from "./figureSet.js";
import { panelGrid } from "./layout.js";
import { type FiguresMessages, sceneTitle } from "./locales/index.js";

/** The course's shape pairs: example file, short name and the catalog key of its label. */
export const MORPH_PAIRS = [
  { file: "morph-rectangles.json", name: "rectangles", label: "pairRectangles" },
  { file: "morph-car.json", name: "car", label: "pairCar" },
  { file: "morph-pencil.json", name: "pencil", label: "pairPencil" },
  { file: "morph-pencil-flipped.json", name: "pencil-flipped", label: "pairPencilFlipped" },
  { file: "morph-convex-concave.json", name: "convex-concave", label: "pairConvexConcave" },
  { file: "morph-arm.json", name: "arm", label: "pairArm" },
  // The course's input shapes (issue 15) and the hand it suggests.
  { file: "morph-apple-jar.json", name: "apple-jar", label: "pairAppleJar" },
  { file: "morph-stool.json", name: "stool", label: "pairStool" },
  { file: "morph-elephant.json", name: "elephant", label: "pairElephant" },
  { file: "morph-horse.json", name: "horse", label: "pairHorse" },
  { file: "morph-hand.json", name: "hand", label: "pairHand" },
] as const;

/** The three methods, left to right in every morph figure, with their labels. */
export function morphMethods(m: FiguresMessages): readonly { method: MorphMethodName; label: string }[] {
  return [
    { method: "linear", label: m("morph.methodLinear") },
    { method: "vector", label: m("morph.methodVector") },
    { method: "intrinsic", label: m("morph.methodIntrinsic") },
  ];
}

/** Onion-skin panels and GIF panels, in pixels. */
const ONION = { width: 380, height: 330 };
const CLIP = { width: 260, height: 230 };
/** The GIF of each pair: 2 s at 8 frames per second, both ends shown (17 frames). */
export const MORPH_GIF = { fps: 8, duration: 2 } as const;
export const MORPH_GIF_FRAMES = MORPH_GIF.fps * MORPH_GIF.duration + 1;

interface MethodMorph {
  label: string;
  scene: MorphScene;
  morph: Morph;
}

/** The scene redone with each method (same keyframes, correspondence and options). */
function methodMorphs(
  scene: MorphScene,
  size: { width: number; height: number },
  m: FiguresMessages,
): MethodMorph[] {
  return morphMethods(m).map(({ method, label }) => {
    const variant: MorphScene = {
      ...scene,
      morph: { ...scene.morph, method },
      display: { ...scene.display, ...size },
    };
    return { label, scene: variant, morph: buildSceneMorph(variant) };
  });
}

/** One view for every method's frames, so the panels compare at the same scale. */
function sharedView(morphs: MethodMorph[], size: { width: number; height: number }): ViewTransform {
  const all: number[] = [];
  for (const { scene, morph } of morphs) {
    for (const { time } of morphFrameTimes(scene)) {
      const points = morph.frameAt(time).points;
      for (let i = 0; i < points.length; i++) all.push(points[i]!);
    }
  }
  return fitView(all, size.width, size.height, 24);
}

/** Lab 2, keyframe interpolation: each pair's onion skins and GIF, and the quality table. */
export function morphSection(examples: string, m: FiguresMessages): FigureSection {
  const pairs = MORPH_PAIRS.map((pair) => ({
    name: pair.name,
    label: m(`morph.${pair.label}`),
    scene: readExample(examples, pair.file, "morph"),
  }));
  const figures = pairs.flatMap(({ name, label, scene }) => morphFigures(`morph/${name}`, label, scene, m));
  return {
    id: "morph",
    title: m("morph.title"),
    reportTitle: m("morph.reportTitle"),
    discuss: m("morph.discuss", { returnObjects: true }),
    figures,
    tables: [qualityTable(pairs, m)],
  };
}

/**
 * The onion-skin picture (`<name>-onion`) and the GIF (`<name>`) of one shape pair by the three
 * methods side by side; `label` names the pair in titles and captions.
 */
export function morphFigures(name: string, label: string, scene: MorphScene, m: FiguresMessages): Figure[] {
  const methods = morphMethods(m);
  const title = m("morph.gifTitle", { label });
  const panels = (morphs: MethodMorph[], view: ViewTransform, time?: number) =>
    panelGrid(
      morphs.map((k) => ({
        drawing: morphSceneDrawing(k.scene, {
          built: k.morph,
          view,
          ...(time !== undefined ? { time } : {}),
        }),
        caption: k.label,
      })),
    );
  const onion: Figure = {
    kind: "picture",
    name: `${name}-onion`,
    title: m("morph.onionTitle", { label }),
    caption: m("morph.onionCaption", {
      label,
      title: sceneTitle(m, scene.title),
      inbetweens: String(scene.morph.steps - 1),
      steps: String(scene.morph.steps),
    }),
    draw: () => {
      const morphs = methodMorphs(scene, ONION, m);
      return panels(morphs, sharedView(morphs, ONION));
    },
  };
  const animation: Figure = {
    kind: "animation",
    name,
    title,
    caption: m("morph.gifCaption", {
      label,
      methods: methods.map((method) => method.label).join(m("morph.listSeparator")),
      duration: String(MORPH_GIF.duration),
      fps: String(MORPH_GIF.fps),
    }),
    frameCount: MORPH_GIF_FRAMES,
    source: () => {
      const morphs = methodMorphs(scene, CLIP, m);
      const view = sharedView(morphs, CLIP);
      const t0 = scene.keyframes[0]!.time;
      const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
      const first = panels(morphs, view, t0);
      return drawingFrameSource({
        settings: { width: first.width, height: first.height, ...MORPH_GIF, loop: false },
        title,
        draw: (time) => panels(morphs, view, t0 + (span * time) / MORPH_GIF.duration),
      });
    },
  };
  return [onion, animation];
}

/** Closure gap, edge-length deviation, area and self-intersections of the in-betweens. */
export function qualityTable(
  pairs: { label: string; scene: MorphScene }[],
  m: FiguresMessages,
  id = "morph-quality",
): FigureTable {
  return lazyTable(id, () => ({
    title: m("morph.qualityTitle"),
    caption: m("morph.qualityCaption"),
    header: m("morph.qualityHeader", { returnObjects: true }),
    rows: qualityRows(pairs, m),
  }));
}

/** The quality table's rows: per pair and method, the worst of the in-betweens and the middle one's areas. */
function qualityRows(pairs: { label: string; scene: MorphScene }[], m: FiguresMessages): string[][] {
  const rows: string[][] = [];
  for (const { label, scene } of pairs) {
    for (const { label: methodLabel, scene: variant, morph } of methodMorphs(scene, ONION, m)) {
      const inbetweens = morphFrameTimes(variant).filter((f) => f.keyframe === null);
      let gap = 0;
      let deviation = 0;
      let crossings = 0;
      for (const { time } of inbetweens) {
        const q = morph.qualityAt(time);
        gap = Math.max(gap, q.closureGap);
        deviation = Math.max(deviation, q.edgeLengthDeviation);
        crossings = Math.max(crossings, q.selfIntersections);
      }
      const t0 = scene.keyframes[0]!.time;
      const middle = morph.qualityAt(t0 + (scene.keyframes[scene.keyframes.length - 1]!.time - t0) / 2);
      rows.push([
        label,
        methodLabel,
        scene.closed ? formatNumber(gap, 3) : m("morph.open"),
        formatNumber(deviation, 3),
        scene.closed ? formatNumber(Math.abs(middle.area), 5) : m("morph.open"),
        scene.closed ? formatNumber(Math.abs(middle.interpolatedArea), 5) : m("morph.open"),
        String(crossings),
      ]);
    }
  }
  return rows;
}
