import { Morph } from "../morph/morph.js";
import { type MorphStyle, MorphStyleTrack } from "../morph/morphStyle.js";
import type { MorphScene } from "../scene/schema.js";
import { requireFeatureSplineFeatures } from "./morphFeatureSpline.js";

/**
 * The Morph a morph scene describes. A feature-spline scene whose feature points do not allow
 * the method (none marked, too few, unequal counts) is refused with an AnimlabInputError naming
 * the keyframe's `shape.features` (morphFeatureSpline.ts), never morphed point by point instead.
 */
export function buildSceneMorph(scene: MorphScene): Morph {
  requireFeatureSplineFeatures(scene);
  const { morph } = scene;
  return new Morph(
    scene.keyframes.map((key) => ({
      time: key.time,
      points: key.shape.points,
      ...(key.shape.features ? { features: key.shape.features } : {}),
    })),
    {
      closed: scene.closed,
      method: morph.method,
      anchor: morph.anchor,
      flip: morph.turn === "flip",
      timing: morph.timing,
      correspondence: {
        mode: morph.correspondence.mode,
        hints: morph.correspondence.hints,
        ...(morph.correspondence.samples ? { samples: morph.correspondence.samples } : {}),
      },
      spline: morph.spline,
    },
  );
}

/**
 * The times of the pictures the course draws: every keyframe, and between keyframes k and k + 1
 * (times t_k, t_{k+1}) the in-betweens at t = t_k + (t_{k+1} - t_k) * j / M for j = 1 … M − 1,
 * M = `morph.steps` (the guide's loops: `for (j = 1; j < M; j++) t = (float) j / M;` for linear
 * interpolation, j = 1 … M for vector, whose j = M is the next keyframe, listed once here).
 */
export function morphFrameTimes(scene: MorphScene): { time: number; keyframe: number | null }[] {
  const out: { time: number; keyframe: number | null }[] = [];
  const { keyframes } = scene;
  const m = scene.morph.steps;
  keyframes.forEach((key, k) => {
    out.push({ time: key.time, keyframe: k });
    if (k + 1 < keyframes.length) {
      const next = keyframes[k + 1]!.time;
      for (let j = 1; j < m; j++) out.push({ time: key.time + ((next - key.time) * j) / m, keyframe: null });
    }
  });
  return out;
}

/** The pen width of a keyframe that sets none (today's keyframe outline). */
export const DEFAULT_KEY_STROKE_WIDTH = 2.5;
/** The width of an in-between outline in the onion skin when no keyframe sets a width. */
export const INBETWEEN_STROKE_WIDTH = 1.2;
/** The animation frame's outline when no keyframe sets a stroke. */
export const FRAME_STROKE = "#222222";

/**
 * The pens and brushes of a morph scene: every keyframe's resolved style in a MorphStyleTrack
 * (stroke: its own, else its role colour, display.startColor / middleColor / endColor; width: its
 * own, else 2.5; fill: its own, "none" and no fill alike being null), and which of the three any
 * keyframe sets. A property no keyframe sets keeps the course's look for in-betweens (the grey
 * display.inbetweenColor, 1.2 px, no fill); once a keyframe sets it, in-betweens blend it.
 */
export interface SceneMorphStyle {
  track: MorphStyleTrack;
  set: { stroke: boolean; strokeWidth: boolean; fill: boolean };
}

/** The pens and brushes of a morph scene (see SceneMorphStyle). */
export function buildSceneMorphStyle(scene: MorphScene): SceneMorphStyle {
  const { keyframes, display } = scene;
  const last = keyframes.length - 1;
  const styles: MorphStyle[] = keyframes.map((key, k) => ({
    stroke:
      key.stroke ?? (k === 0 ? display.startColor : k === last ? display.endColor : display.middleColor),
    strokeWidth: key.strokeWidth ?? DEFAULT_KEY_STROKE_WIDTH,
    fill: key.fill === undefined || key.fill === "none" ? null : key.fill,
  }));
  return {
    track: new MorphStyleTrack(
      keyframes.map((key) => key.time),
      styles,
      scene.morph.timing === "smooth",
    ),
    set: {
      stroke: keyframes.some((key) => key.stroke !== undefined),
      strokeWidth: keyframes.some((key) => key.strokeWidth !== undefined),
      fill: keyframes.some((key) => key.fill !== undefined && key.fill !== "none"),
    },
  };
}

/**
 * The pen and brush a morph scene draws one outline with: keyframe `keyframe` of the onion skin
 * with its own style; an in-between (keyframe null) with the blend at `time`, or, for a property
 * no keyframe sets, the course's grey display.inbetweenColor at 1.2 px and no fill; the single
 * outline of an animation frame (`frame`) with the blend, else #222222 at 2.5 px. Only a
 * closed outline is filled.
 */
export function morphFrameStyle(
  scene: MorphScene,
  style: SceneMorphStyle,
  time: number,
  keyframe: number | null,
  frame = false,
): MorphStyle {
  const { set, track } = style;
  const own = keyframe !== null && !frame ? track.keys[keyframe]! : null;
  const blended = own ?? track.styleAt(time);
  return {
    stroke: own || set.stroke ? blended.stroke : frame ? FRAME_STROKE : scene.display.inbetweenColor,
    strokeWidth:
      own || set.strokeWidth
        ? blended.strokeWidth
        : frame
          ? DEFAULT_KEY_STROKE_WIDTH
          : INBETWEEN_STROKE_WIDTH,
    fill: scene.closed && (own || set.fill) ? blended.fill : null,
  };
}
