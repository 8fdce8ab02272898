import { Morph } from "../morph/morph.js";
import type { MorphScene } from "../scene/schema.js";

/** The Morph a morph scene describes. */
export function buildSceneMorph(scene: MorphScene): Morph {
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
