import type { MorphStyle } from "../morph/morphStyle.js";
import type { MorphQuality } from "../morph/quality.js";
import type { MorphScene } from "../scene/schema.js";
import { buildSceneMorph, buildSceneMorphStyle, morphFrameStyle, morphFrameTimes } from "./morphBuild.js";

/** One frame of sampleMorphScene: a keyframe or in-between outline with its quality figures. */
export interface MorphSampleFrame extends MorphQuality {
  /** Time of the frame in seconds. */
  time: number;
  /** Index of the keyframe this frame is, or null for an in-between. */
  keyframe: number | null;
  /** The outline's points [x, y]. */
  points: number[][];
  /**
   * The pen and brush it is drawn with in the onion skin (morphFrameStyle: a keyframe's own, an
   * in-between's OKLab blend), present when a keyframe of the scene sets a stroke, width or fill.
   */
  style?: MorphStyle;
}

/**
 * What `animlab sample` reports for a morph scene (sampleMorphScene): the method, the outline kind
 * and size, and every frame.
 */
export interface MorphSampleResult {
  kind: "morph";
  title: string;
  method: string;
  closed: boolean;
  pointCount: number;
  frames: MorphSampleFrame[];
}

/** Every keyframe and in-between of a morph scene with its quality figures (`animlab sample`). */
export function sampleMorphScene(scene: MorphScene): MorphSampleResult {
  const morph = buildSceneMorph(scene);
  const style = buildSceneMorphStyle(scene);
  const styled = style.set.stroke || style.set.strokeWidth || style.set.fill;
  const frames = morphFrameTimes(scene).map(({ time, keyframe }): MorphSampleFrame => {
    const { points } = morph.frameAt(time);
    const nested: number[][] = [];
    for (let i = 0; i < points.length; i += 2) nested.push([points[i]!, points[i + 1]!]);
    return {
      time,
      keyframe,
      points: nested,
      ...morph.qualityAt(time),
      ...(styled ? { style: morphFrameStyle(scene, style, time, keyframe) } : {}),
    };
  });
  return {
    kind: "morph",
    title: scene.title,
    method: scene.morph.method,
    closed: scene.closed,
    pointCount: morph.pointCount,
    frames,
  };
}
