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
import { type Figure, type FigureSection, type FigureTable, formatNumber } from "./figureSet.js";
import { panelGrid } from "./layout.js";

/** The course's shape pairs: example file and short name. */
export const MORPH_PAIRS = [
  { file: "morph-rectangles.json", name: "rectangles", label: "Rectangles at two angles" },
  { file: "morph-car.json", name: "car", label: "Car" },
  { file: "morph-pencil.json", name: "pencil", label: "Pencil" },
  { file: "morph-pencil-flipped.json", name: "pencil-flipped", label: "Pencil facing the other way" },
  { file: "morph-convex-concave.json", name: "convex-concave", label: "Convex and concave polygon" },
  { file: "morph-arm.json", name: "arm", label: "Rotating arm" },
] as const;

export const MORPH_METHODS: readonly { method: MorphMethodName; label: string }[] = [
  { method: "linear", label: "linear" },
  { method: "vector", label: "vector (polar)" },
  { method: "intrinsic", label: "intrinsic" },
];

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
function methodMorphs(scene: MorphScene, size: { width: number; height: number }): MethodMorph[] {
  return MORPH_METHODS.map(({ method, label }) => {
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
export function morphSection(examples: string): FigureSection {
  const pairs = MORPH_PAIRS.map((pair) => ({ ...pair, scene: readExample(examples, pair.file, "morph") }));
  const figures: Figure[] = [];
  for (const { name, label, scene } of pairs) {
    figures.push({
      kind: "picture",
      name: `morph/${name}-onion`,
      title: `${label}: linear, vector and intrinsic interpolation`,
      caption: `${label} (${scene.title}): the start shape (pink), the M − 1 = ${scene.morph.steps - 1} in-betweens at t = j/M, M = ${scene.morph.steps} (grey) and the end shape (blue) by linear, vector and intrinsic interpolation, side by side in one scale.`,
      draw: () => {
        const morphs = methodMorphs(scene, ONION);
        const view = sharedView(morphs, ONION);
        return panelGrid(
          morphs.map((m) => ({
            drawing: morphSceneDrawing(m.scene, { built: m.morph, view }),
            caption: m.label,
          })),
        );
      },
    });
    figures.push({
      kind: "animation",
      name: `morph/${name}`,
      title: `${label}: the three methods animated`,
      caption: `${label}: the in-between at each frame by the three methods (left to right: ${MORPH_METHODS.map((m) => m.label).join(", ")}), keyframes dashed; ${MORPH_GIF.duration} s at ${MORPH_GIF.fps} fps.`,
      frameCount: MORPH_GIF_FRAMES,
      source: () => {
        const morphs = methodMorphs(scene, CLIP);
        const view = sharedView(morphs, CLIP);
        const t0 = scene.keyframes[0]!.time;
        const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
        const first = panelGrid(
          morphs.map((m) => ({
            drawing: morphSceneDrawing(m.scene, { built: m.morph, view, time: t0 }),
            caption: m.label,
          })),
        );
        return drawingFrameSource({
          settings: { width: first.width, height: first.height, ...MORPH_GIF, loop: false },
          title: `${label}: the three methods animated`,
          draw: (time) =>
            panelGrid(
              morphs.map((m) => ({
                drawing: morphSceneDrawing(m.scene, {
                  built: m.morph,
                  view,
                  time: t0 + (span * time) / MORPH_GIF.duration,
                }),
                caption: m.label,
              })),
            ),
        });
      },
    });
  }
  return {
    id: "morph",
    title: "Keyframe interpolation: linear, vector and intrinsic",
    reportTitle: "关键帧动画系统 Keyframe animation (linear and vector interpolation)",
    discuss: [
      "Why linear interpolation shrinks a rotating shape (the pencil at t = 0.5 is cos 45° of its length; turned by 180° it collapses to a point).",
      "What vector (polar) interpolation keeps (edge lengths and directions) and why its chain of edges may not close (the closure gap).",
      "How the intrinsic method closes the outline exactly, and what the quality table says for each pair.",
    ],
    figures,
    tables: [qualityTable(pairs)],
  };
}

/** Closure gap, edge-length deviation, area and self-intersections of the in-betweens. */
function qualityTable(pairs: { label: string; scene: MorphScene }[]): FigureTable {
  const rows: string[][] = [];
  for (const { label, scene } of pairs) {
    for (const { label: methodLabel, scene: variant, morph } of methodMorphs(scene, ONION)) {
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
        scene.closed ? formatNumber(gap, 3) : "— (open)",
        formatNumber(deviation, 3),
        scene.closed ? formatNumber(Math.abs(middle.area), 5) : "— (open)",
        scene.closed ? formatNumber(Math.abs(middle.interpolatedArea), 5) : "— (open)",
        String(crossings),
      ]);
    }
  }
  return {
    id: "morph-quality",
    title: "Quality of the in-betweens",
    caption:
      "For each pair and method, over its in-betweens: the largest closure gap (how far the chain of interpolated edges misses its start, a fraction of the perimeter), the largest edge-length deviation (|L_i − ((1 − t) L_Ai + t L_Bi)| over the mean edge length), the area at t = ½ against the interpolated area (1 − t) A_A + t A_B, and the most self-intersections of any in-between.",
    header: [
      "pair",
      "method",
      "closure gap (max)",
      "edge-length deviation (max)",
      "area at t = ½",
      "interpolated area at t = ½",
      "self-intersections (max)",
    ],
    rows,
  };
}
