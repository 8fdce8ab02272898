import type { MorphQuality } from "../morph/quality.js";
import type { MorphScene } from "../scene/schema.js";
import { buildSceneMorph, morphFrameTimes } from "./morphBuild.js";

/** One frame of sampleMorphScene: a keyframe or in-between outline with its quality figures. */
export interface MorphSampleFrame extends MorphQuality {
  /** Time of the frame in seconds. */
  time: number;
  /** Index of the keyframe this frame is, or null for an in-between. */
  keyframe: number | null;
  /** The outline's points [x, y]. */
  points: number[][];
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
  const frames = morphFrameTimes(scene).map(({ time, keyframe }) => {
    const { points } = morph.frameAt(time);
    const nested: number[][] = [];
    for (let i = 0; i < points.length; i += 2) nested.push([points[i]!, points[i + 1]!]);
    return { time, keyframe, points: nested, ...morph.qualityAt(time) };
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
