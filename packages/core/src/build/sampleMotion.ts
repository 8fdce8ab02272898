import type { PiecewiseCubic } from "../curves/piecewiseCubic.js";
import type { MotionSample } from "../motion/motion.js";
import type { MotionScene } from "../scene/schema.js";
import { frameTimes, frameTiming } from "../timing/frameTiming.js";
import { buildSceneMotion } from "./motionBuild.js";

/**
 * One frame of sampleMotionScene: where the object is and how fast it goes (a MotionSample) at that
 * frame.
 */
export interface MotionFrameSample extends MotionSample {
  /** Index of the frame, from 0. */
  frame: number;
}

/**
 * What `animlab sample` reports for a motion scene (sampleMotionScene): the timing, the path's
 * length and the stretch covered, every frame, and the naive equal-parameter positions beside them.
 */
export interface MotionSampleResult {
  kind: "motion";
  title: string;
  dimension: 2 | 3;
  duration: number;
  fps: number;
  frameCount: number;
  /** Length of the path and the estimated error of that length. */
  length: number;
  lengthError: number;
  fromLength: number;
  toLength: number;
  /** Per frame: t, s, segment and u, position, unit tangent, speed, acceleration, and heading (2D) or frame (3D). */
  frames: MotionFrameSample[];
  /**
   * For comparison, the positions naive sampling would give: the same number of frames at equal
   * steps of the global curve parameter (segment + u), which are not equal distances.
   */
  uniformParameterPositions: number[][];
  /**
   * The scene's followers (motion.followers), when it has some: each one's offset and, per frame
   * of the motion, where it is: the first object's sample at t − offset (its `time`), held at
   * the ends.
   */
  followers?: { offset: number; frames: MotionFrameSample[] }[];
}

/** Every frame of a motion scene (what `animlab sample` prints for a motion scene). */
export function sampleMotionScene(scene: MotionScene): MotionSampleResult {
  const { curve, arc, motion } = buildSceneMotion(scene);
  const timing = frameTiming({ duration: scene.motion.duration, fps: scene.motion.fps });
  const times = frameTimes(timing);
  const frames = motion.sampleFrames(times).map((sample, frame) => ({ frame, ...sample }));
  const followers = scene.motion.followers?.map(({ offset }) => ({
    offset,
    frames: motion
      .sampleFrames(Array.from(times, (time) => time - offset))
      .map((sample, frame) => ({ frame, ...sample })),
  }));
  return {
    kind: "motion",
    title: scene.title,
    dimension: scene.path.dimension,
    duration: scene.motion.duration,
    fps: scene.motion.fps,
    frameCount: timing.frameCount,
    length: arc.totalLength,
    lengthError: arc.lengthError,
    fromLength: motion.fromLength,
    toLength: motion.toLength,
    frames,
    uniformParameterPositions: uniformParameterPositions(curve, timing.frameCount),
    ...(followers ? { followers } : {}),
  };
}

/** `count` points at equal steps of the global parameter t in [0, segmentCount]. */
export function uniformParameterPositions(curve: PiecewiseCubic, count: number): number[][] {
  const out: number[][] = [];
  const p = new Float64Array(curve.dim);
  for (let i = 0; i < count; i++) {
    const t = count === 1 ? 0 : (i / (count - 1)) * curve.segmentCount;
    out.push(Array.from(curve.pointAtParameter(t, p)));
  }
  return out;
}
