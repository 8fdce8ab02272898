import {
  buildSceneMorph,
  buildSceneMorphStyle,
  morphFrameStyle,
  morphFrameTimes,
  type SceneMorphStyle,
} from "../build/morphBuild.js";
import type { Morph } from "../morph/morph.js";
import type { MorphScene } from "../scene/schema.js";
import type { Drawing, Shape } from "./drawing.js";
import { fitView, toViewFlat as mapToView, type ViewTransform } from "./viewTransform.js";

/** Options of morphSceneDrawing: one frame or the whole onion skin, and the view to draw in. */
export interface MorphDrawingOptions {
  /** Draw only the shape at this time (an animation frame); default the onion skin of every frame. */
  time?: number;
  /**
   * Keep this transform (every frame of an animation in one view); default fitted to every frame.
   */
  view?: ViewTransform;
  /** Reuse a built morph of this scene (buildSceneMorph) instead of building it again. */
  built?: Morph;
  /** Reuse the scene's built pens and brushes (buildSceneMorphStyle). */
  builtStyle?: SceneMorphStyle;
  /** Pixels kept free on each side when the view is fitted; default 40. */
  padding?: number;
}

/** The picture of a morph scene (morphSceneDrawing), with the view transform it was drawn with. */
export interface MorphDrawing extends Drawing {
  view: ViewTransform;
}

/**
 * The course's figure: start shape (pink), in-betweens (grey), middle keyframes (violet) and end
 * shape (blue) in one picture — or, with `time`, the single shape of an animation frame with the keyframes faint
 * behind it. Correspondence lines and vertex paths on request (display options).
 *
 * Pens and brushes (keyframes' `stroke`, `strokeWidth`, `fill`; buildSceneMorphStyle): each
 * keyframe is drawn with its own, each in-between and animation frame with the blend at its time
 * (MorphStyleTrack: OKLab colours, linear width, in the morph's timing); a property no keyframe
 * sets keeps the look above. In the onion skin every fill is painted first (in-betweens, then
 * keyframes; shapes tagged "fill t = …" / "fill keyframe k") and every outline over them, so no
 * fill hides an outline.
 */
export function morphSceneDrawing(scene: MorphScene, options: MorphDrawingOptions = {}): MorphDrawing {
  const { display } = scene;
  const morph = options.built ?? buildSceneMorph(scene);
  const times = morphFrameTimes(scene);
  const frames = times.map(({ time }) => morph.frameAt(time).points);
  let view = options.view;
  if (!view) {
    const all: number[] = [];
    for (const f of frames) for (let i = 0; i < f.length; i++) all.push(f[i]!);
    view = fitView(all, display.width, display.height, options.padding ?? 40);
  }
  const fixedView = view;
  const toViewFlat = (points: ArrayLike<number>): number[] => mapToView(fixedView, points);
  const shapes: Shape[] = [];
  const lastKey = scene.keyframes.length - 1;
  const style = options.builtStyle ?? buildSceneMorphStyle(scene);
  const { set } = style;
  const styleOf = (time: number, keyframe: number | null, frame = false) =>
    morphFrameStyle(scene, style, time, keyframe, frame);
  const outline = (
    points: Float64Array,
    color: string,
    width: number,
    tag: string,
    dash?: string,
    fill?: string | null,
  ) => {
    shapes.push({
      type: "polyline",
      role: "curve",
      points: toViewFlat(points),
      closed: scene.closed,
      stroke: color,
      strokeWidth: width,
      tag,
      ...(dash ? { dash } : {}),
      ...(fill ? { fill } : {}),
    });
  };
  /** A fill painted under every outline of the onion skin (no stroke of its own). */
  const fillOnly = (points: Float64Array, fill: string | null, tag: string) => {
    if (!fill) return;
    shapes.push({
      type: "polyline",
      role: "curve",
      points: toViewFlat(points),
      closed: scene.closed,
      stroke: "none",
      strokeWidth: 0,
      fill,
      tag: `fill ${tag}`,
    });
  };
  if (display.showVertexPaths && options.time === undefined) {
    const n = morph.pointCount;
    const dense = Array.from({ length: 33 }, (_, j) => {
      const t0 = scene.keyframes[0]!.time;
      const t1 = scene.keyframes[lastKey]!.time;
      return morph.method === "feature-spline" ? null : morph.frameAt(t0 + ((t1 - t0) * j) / 32).points;
    });
    if (dense[0]) {
      for (let i = 0; i < n; i++) {
        const path: number[] = [];
        for (const f of dense) path.push(f![2 * i]!, f![2 * i + 1]!);
        shapes.push({
          type: "polyline",
          role: "tangent",
          points: toViewFlat(path),
          closed: false,
          stroke: "#2ca02c",
          strokeWidth: 1,
          tag: `vertex ${i}`,
        });
      }
    }
  }
  if (display.showCorrespondence && options.time === undefined) {
    const a = morph.keys[0]!.xy;
    const b = morph.keys[lastKey]!.xy;
    for (let i = 0; i < a.length; i += 2) {
      shapes.push({
        type: "polyline",
        role: "control-polygon",
        points: toViewFlat([a[i]!, a[i + 1]!, b[i]!, b[i + 1]!]),
        closed: false,
        stroke: "#9a9a9a",
        strokeWidth: 1,
        dash: "3 3",
      });
    }
  }
  if (options.time === undefined) {
    // In-betweens first, keyframes on top; every fill under every outline.
    const styles = times.map(({ time, keyframe }) => styleOf(time, keyframe));
    const tagOf = (f: number) => {
      const { time, keyframe } = times[f]!;
      return keyframe === null ? `t = ${round(time)}` : `keyframe ${keyframe}`;
    };
    if (set.fill) {
      for (const inbetween of [true, false]) {
        times.forEach(({ keyframe }, f) => {
          // morphFrameStyle gives an open outline no fill.
          if ((keyframe === null) === inbetween) fillOnly(frames[f]!, styles[f]!.fill, tagOf(f));
        });
      }
    }
    for (const inbetween of [true, false]) {
      times.forEach(({ keyframe }, f) => {
        if ((keyframe === null) === inbetween)
          outline(frames[f]!, styles[f]!.stroke, styles[f]!.strokeWidth, tagOf(f));
      });
    }
  } else {
    scene.keyframes.forEach((_, k) => {
      outline(morph.keys[k]!.xy, style.track.keys[k]!.stroke, 1, `keyframe ${k}`, "4 4");
    });
    const current = styleOf(options.time, null, true);
    outline(
      morph.frameAt(options.time).points,
      current.stroke,
      current.strokeWidth,
      `t = ${round(options.time)}`,
      undefined,
      current.fill,
    );
  }
  if (display.showPoints) {
    const pointFrames =
      options.time === undefined
        ? times.map((t, f) => [frames[f]!, t.keyframe] as const).filter(([, k]) => k !== null)
        : [[morph.frameAt(options.time).points, null] as const];
    for (const [points, keyframe] of pointFrames) {
      const v = toViewFlat(points);
      for (let i = 0; i < v.length; i += 2) {
        shapes.push({
          type: "circle",
          role: "sample",
          cx: v[i]!,
          cy: v[i + 1]!,
          r: 2.5,
          fill: keyframe === null ? "#222222" : style.track.keys[keyframe]!.stroke,
          index: i / 2,
        });
      }
    }
  }
  return { width: display.width, height: display.height, background: display.background, shapes, view };
}

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}
