/** The path scene (`kind: "path"`, the Path lab): its curve, path and display. */
import { z } from "zod";
import { MAX_GRAIN } from "../curves/sampling.js";
import { color, coordinate, finite, SCENE_FORMAT_VERSION, signedUnit, unit } from "./schemaCommon.js";

export const cardinalCurveSchema = z.strictObject({
  type: z.literal("cardinal"),
  tension: unit("The course's tau in [0, 1]: 0 straight segments, 0.5 Catmull-Rom, 1 roundest.").default(0.5),
});

export const catmullRomCurveSchema = z.strictObject({
  type: z.literal("catmull-rom"),
  alpha: unit("Knot exponent: 0 uniform, 0.5 centripetal, 1 chordal.").default(0.5),
});

export const kochanekBartelsKeySchema = z.strictObject({
  tension: signedUnit("Kochanek-Bartels tension T in [-1, 1].").default(0),
  continuity: signedUnit("Kochanek-Bartels continuity C in [-1, 1].").default(0),
  bias: signedUnit("Kochanek-Bartels bias B in [-1, 1].").default(0),
});

export const kochanekBartelsCurveSchema = z.strictObject({
  type: z.literal("kochanek-bartels"),
  tension: signedUnit("Tension T for keys without their own.").default(0),
  continuity: signedUnit("Continuity C for keys without their own.").default(0),
  bias: signedUnit("Bias B for keys without their own.").default(0),
  keys: z.array(kochanekBartelsKeySchema).optional().describe("One (T, C, B) per control point."),
});

export const curveSchema = z.discriminatedUnion("type", [
  cardinalCurveSchema,
  catmullRomCurveSchema,
  kochanekBartelsCurveSchema,
]);

const pointSchema = z.array(coordinate).min(2).max(3).describe("A point [x, y] or [x, y, z].");

export const pathSchema = z
  .strictObject({
    dimension: z.union([z.literal(2), z.literal(3)]).default(2),
    points: z.array(pointSchema).min(2).describe("Control points, in order."),
    curve: curveSchema.default({ type: "cardinal", tension: 0.5 }),
    grain: z
      .number()
      .int({ message: "expected an integer" })
      .min(1)
      .max(MAX_GRAIN)
      .default(16)
      .describe("Points emitted per segment (the course's grain)."),
    closed: z.boolean().default(false),
    endpoints: z
      .enum(["duplicate", "reflect"])
      .default("duplicate")
      .describe("Phantom end points of an open curve: duplicate (the course) or reflect (three.js)."),
  })
  .superRefine((path, context) => {
    path.points.forEach((point, index) => {
      if (point.length !== path.dimension) {
        context.addIssue({
          code: "custom",
          path: ["points", index],
          message: `expected ${path.dimension} coordinates (dimension is ${path.dimension}), got ${point.length}`,
          input: point,
        });
      }
    });
    if (path.closed && path.points.length < 3) {
      context.addIssue({
        code: "custom",
        path: ["points"],
        message: `a closed path needs at least 3 points, got ${path.points.length}`,
        input: path.points,
      });
    }
    if (
      path.curve.type === "kochanek-bartels" &&
      path.curve.keys &&
      path.curve.keys.length !== path.points.length
    ) {
      context.addIssue({
        code: "custom",
        path: ["curve", "keys"],
        message: `expected one key per control point (${path.points.length}), got ${path.curve.keys.length}`,
        input: path.curve.keys,
      });
    }
  });

export const pathDisplaySchema = z.strictObject({
  width: z.number().int().min(16).max(8192).default(800).describe("Picture width in pixels."),
  height: z.number().int().min(16).max(8192).default(600).describe("Picture height in pixels."),
  background: color.default("#ffffff"),
  curveColor: color.default("#1f4e9c"),
  showControlPoints: z.boolean().default(true),
  showSamples: z.boolean().default(true).describe("Mark the grain points the course emits."),
  showControlPolygon: z.boolean().default(false),
  showTangents: z.boolean().default(false).describe("Draw the tangent at every control point."),
  showLabels: z.boolean().default(true).describe("Number the control points."),
  compareTensions: z
    .array(unit("A tau to overlay."))
    .max(12)
    .optional()
    .describe("Overlay Cardinal curves at these tau values, with a legend."),
  view: z
    .strictObject({
      azimuth: finite.min(-1e6).max(1e6).default(35).describe("Degrees about the vertical (y) axis."),
      elevation: finite.min(-90).max(90).default(25).describe("Degrees above the horizontal plane."),
    })
    .default({ azimuth: 35, elevation: 25 })
    .describe("Orthographic camera for 3D paths in 2D pictures."),
});

export const pathSceneSchema = z.strictObject({
  $schema: z.string().optional(),
  version: z.literal(SCENE_FORMAT_VERSION),
  kind: z.literal("path"),
  title: z.string().max(200).default("Untitled path"),
  description: z.string().max(4000).optional(),
  path: pathSchema,
  display: pathDisplaySchema.default(pathDisplaySchema.parse({})),
});
