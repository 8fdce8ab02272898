/** The morph scene (`kind: "morph"`, the Morph lab): shapes, keyframes, the morph settings, the display. */
import { z } from "zod";
import { color, coordinate, finite, MIN_KEYFRAME_GAP, SCENE_FORMAT_VERSION, unit } from "./schemaCommon.js";

/**
 * Largest M (`morph.steps`): 201, so that version 1's largest in-between count (200, at
 * t = j / 201) migrates to a valid file.
 */
export const MAX_MORPH_STEPS = 201;

const point2 = z.tuple([coordinate, coordinate]).describe("A point [x, y].");

export const morphShapeSchema = z
  .strictObject({
    name: z.string().max(100).optional(),
    points: z
      .array(point2)
      .min(2)
      .describe("Vertices in order; a closed shape's last vertex joins the first."),
    features: z
      .array(z.number().int().min(0))
      .optional()
      .describe(
        "Indices of feature points (kept when resampling; the feature-spline method interpolates only these).",
      ),
  })
  .superRefine((shape, context) => {
    (shape.features ?? []).forEach((index, i) => {
      if (index >= shape.points.length) {
        context.addIssue({
          code: "custom",
          path: ["features", i],
          message: `no point ${index} (the shape has ${shape.points.length})`,
          input: index,
        });
      }
    });
  });

/** Widest pen (`keyframes[i].strokeWidth`), in view pixels. */
export const MAX_MORPH_STROKE_WIDTH = 64;

export const morphKeyframeSchema = z.strictObject({
  time: finite.describe("Seconds (or any increasing unit); the first keyframe is the start shape."),
  shape: morphShapeSchema,
  stroke: color
    .optional()
    .describe(
      "Pen colour of this keyframe's outline (default its role colour: display.startColor, middleColor or endColor). Once any keyframe sets a stroke, the in-betweens blend the keys' strokes in OKLab instead of display.inbetweenColor.",
    ),
  strokeWidth: z
    .number()
    .min(0)
    .max(MAX_MORPH_STROKE_WIDTH)
    .optional()
    .describe(
      "Pen width in view pixels (default 2.5). Once any keyframe sets a width, the in-betweens interpolate it linearly in the morph's timing instead of the thin 1.2 px.",
    ),
  fill: z
    .union([color, z.literal("none")])
    .optional()
    .describe(
      'Brush: the fill colour inside this keyframe\'s closed outline, or "none" (the default; open outlines are not filled). In-betweens blend the fills in OKLab; a "none" end fades the other colour in or out (premultiplied alpha, as CSS color-mix).',
    ),
});

export const morphSchema = z.strictObject({
  method: z
    .enum(["linear", "vector", "intrinsic", "feature-spline"])
    .default("vector")
    .describe(
      "linear: lerp the points; vector: lerp edge lengths and angles (the course); intrinsic: lengths and turning angles with closure (Sederberg et al. 1993); feature-spline: interpolate feature points, draw a Cardinal spline through them.",
    ),
  anchor: z
    .union([z.enum(["first", "centroid"]), z.number().int().min(0)])
    .default("first")
    .describe(
      "Where the chain of edge vectors starts: the first point, the centroid, or a point index (interpolated linearly).",
    ),
  turn: z
    .enum(["auto", "flip"])
    .default("auto")
    .describe(
      "auto: every edge turns by the shape's mean rotation plus its own deviation (within half a turn); flip: the mean rotation goes the other way round.",
    ),
  timing: z
    .enum(["linear", "smooth"])
    .default("linear")
    .describe("Between more than two keyframes: piecewise linear, or a C1 spline through the key states."),
  steps: z
    .number()
    .int()
    .min(1)
    .max(MAX_MORPH_STEPS)
    .default(9)
    .describe(
      "The course's M: each pair of keyframes is cut into M equal time steps; the in-betweens are drawn at t = j/M for j = 1 ... M-1 (M - 1 shapes between the two keyframes, j = M is the next keyframe), as the guide's loops compute t = j/M. Default 9: 8 in-betweens. (Version 1 files had inbetweens = M - 1; they are migrated.)",
    ),
  fps: z.number().int().min(1).max(240).default(24),
  correspondence: z
    .strictObject({
      mode: z
        .enum(["index", "auto"])
        .default("index")
        .describe(
          "index: point i matches point i; auto: resample along the length and choose the start point and direction.",
        ),
      samples: z
        .number()
        .int()
        .min(3)
        .max(100000)
        .optional()
        .describe("Points after resampling (auto); default the larger count."),
      hints: z
        .array(z.tuple([z.number().int().min(0), z.number().int().min(0)]))
        .default([])
        .describe("Pairs [i, j]: point i of each keyframe matches point j of the next."),
    })
    .default({ mode: "index", hints: [] }),
  spline: z
    .strictObject({
      tension: unit("Cardinal tau of the feature-spline method.").default(0.5),
      grain: z.number().int().min(1).max(1000).default(12),
    })
    .default({ tension: 0.5, grain: 12 }),
});

export const morphDisplaySchema = z.strictObject({
  width: z.number().int().min(16).max(8192).default(800),
  height: z.number().int().min(16).max(8192).default(600),
  background: color.default("#ffffff"),
  startColor: color.default("#e377c2").describe("The course draws the start shape pink."),
  endColor: color.default("#1f77b4").describe("... and the end shape blue."),
  middleColor: color
    .default("#9467bd")
    .describe("Keyframes between the first and the last (violet, so they are not taken for the end)."),
  inbetweenColor: color.default("#8c8c8c"),
  showPoints: z.boolean().default(true),
  showCorrespondence: z.boolean().default(false).describe("Lines between matched points."),
  showVertexPaths: z.boolean().default(false).describe("The path each vertex takes through the in-betweens."),
});

export const morphSceneSchema = z
  .strictObject({
    $schema: z.string().optional(),
    version: z.literal(SCENE_FORMAT_VERSION),
    kind: z.literal("morph"),
    title: z.string().max(200).default("Untitled morph"),
    description: z.string().max(4000).optional(),
    closed: z.boolean().default(true).describe("Closed outlines (polygons) or open polylines."),
    keyframes: z.array(morphKeyframeSchema).min(2).describe("Two or more keyframes at increasing times."),
    morph: morphSchema.default(morphSchema.parse({})),
    display: morphDisplaySchema.default(morphDisplaySchema.parse({})),
  })
  .superRefine((scene, context) => {
    scene.keyframes.forEach((key, i) => {
      if (i > 0 && !(key.time > scene.keyframes[i - 1]!.time)) {
        context.addIssue({
          code: "custom",
          path: ["keyframes", i, "time"],
          message: `times must increase: ${key.time} follows ${scene.keyframes[i - 1]!.time}`,
          input: key.time,
        });
      } else if (i > 0 && key.time - scene.keyframes[i - 1]!.time < MIN_KEYFRAME_GAP) {
        context.addIssue({
          code: "custom",
          path: ["keyframes", i, "time"],
          message: `keyframes must be at least ${MIN_KEYFRAME_GAP} apart (the timing spline divides by the gap): ${key.time} follows ${scene.keyframes[i - 1]!.time}`,
          input: key.time,
        });
      }
      if (scene.closed && key.shape.points.length < 3) {
        context.addIssue({
          code: "custom",
          path: ["keyframes", i, "shape", "points"],
          message: `a closed shape needs at least 3 points, got ${key.shape.points.length}`,
          input: key.shape.points,
        });
      }
    });
    if (scene.morph.correspondence.mode === "index" && scene.keyframes.length > 0) {
      const count = scene.keyframes[0]!.shape.points.length;
      scene.keyframes.forEach((key, i) => {
        if (key.shape.points.length !== count) {
          context.addIssue({
            code: "custom",
            path: ["keyframes", i, "shape", "points"],
            message: `with correspondence "index" every keyframe needs ${count} points like keyframe 0, got ${key.shape.points.length} (use correspondence "auto" to resample)`,
            input: key.shape.points,
          });
        }
      });
    }
    if (typeof scene.morph.anchor === "number") {
      const count = Math.min(...scene.keyframes.map((k) => k.shape.points.length));
      if (scene.morph.anchor >= count) {
        context.addIssue({
          code: "custom",
          path: ["morph", "anchor"],
          message: `no point ${scene.morph.anchor} in every keyframe (smallest has ${count})`,
          input: scene.morph.anchor,
        });
      }
    }
  });
