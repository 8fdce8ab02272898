import { z } from "zod";
import type { ffdMeshSchema } from "./ffdSchema.js";
import { ffdSceneSchema } from "./ffdSchema.js";
import type { morphDisplaySchema, morphSchema, morphShapeSchema } from "./morphSchema.js";
import { morphSceneSchema } from "./morphSchema.js";
import type { motionDisplaySchema, motionSchema, speedProfileSchema } from "./motionSchema.js";
import { motionSceneSchema } from "./motionSchema.js";
import type { curveSchema, pathDisplaySchema, pathSchema } from "./pathSchema.js";
import { pathSceneSchema } from "./pathSchema.js";

export * from "./ffdSchema.js";
export * from "./morphSchema.js";
export * from "./motionSchema.js";
export * from "./pathSchema.js";
/**
 * animlab scene format, version 2 (version 1 files open through scene/migrations.ts).
 *
 * A scene file is JSON: `{ "version": 2, "kind": "path", ... }`. Objects are strict: an unknown
 * field is an error that names it, never silently dropped. The JSON Schema for editors is
 * generated from these definitions (`animlab schema`, docs/scene.schema.json).
 */
export { MAX_COORDINATE, MIN_KEYFRAME_GAP, SCENE_FORMAT_VERSION } from "./schemaCommon.js";

/**
 * The zod schema of a scene file (any kind, told apart by `kind`: path, motion, morph or ffd).
 * Parsing applies the defaults and refuses unknown fields; parseScene wraps it (migration, then a
 * SceneValidationError listing every issue by JSON path), sceneJsonSchema turns it into JSON
 * Schema.
 */
export const sceneSchema = z.discriminatedUnion("kind", [
  pathSceneSchema,
  motionSceneSchema,
  morphSceneSchema,
  ffdSceneSchema,
]);

/**
 * The curve of a path, by `type`: `cardinal` (tension τ), `catmull-rom` (α) or `kochanek-bartels`
 * (keys); default Cardinal τ = 0.5.
 */
export type CurveSpec = z.output<typeof curveSchema>;
/**
 * A scene's path: the dimension (2 or 3), the control points, the curve, the grain (points emitted
 * per segment), whether it is closed and its end points.
 */
export type PathSpec = z.output<typeof pathSchema>;
/**
 * How a path scene is drawn: picture size in pixels (16 to 8192), colours, which guides are shown
 * (control points, grain points, control polygon, tangents, labels, compared tensions) and the 3D
 * view.
 */
export type PathDisplay = z.output<typeof pathDisplaySchema>;
/** A path scene (`kind: "path"`, the Path lab): a title, the path and how it is drawn. */
export type PathScene = z.output<typeof pathSceneSchema>;
/**
 * The distance-time profile of a motion, by `type`: `constant`, `sine`, `sine-cruise`,
 * `accelerate-cruise-decelerate` or `velocity-curve` (speedProfileFunction builds it).
 */
export type SpeedProfileSpec = z.output<typeof speedProfileSchema>;
/**
 * A motion along the scene's path: its duration in seconds (up to 3600) and frame rate (1 to 240
 * fps), the speed profile, the distances it covers, the arc-length inversion, the 3D orientation
 * and the object drawn (a car or an arrow).
 */
export type MotionSpec = z.output<typeof motionSchema>;
/**
 * How a motion scene is drawn: a path display plus the markers at equal times and at equal steps of
 * u, and how many of each.
 */
export type MotionDisplay = z.output<typeof motionDisplaySchema>;
/**
 * A motion scene (`kind: "motion"`, the Motion lab): a title, the path, the motion along it and how
 * it is drawn.
 */
export type MotionScene = z.output<typeof motionSceneSchema>;
/**
 * One keyframe's outline: its points [x, y] in order and, optionally, a name and the indices of its
 * feature points.
 */
export type MorphShapeSpec = z.output<typeof morphShapeSchema>;
/**
 * How a morph interpolates (the Morph's options): the method (default `vector`), the anchor, the
 * rotation rule, the timing between keys, the in-betweens drawn and their frame rate, the
 * correspondence and the feature-spline's spline.
 */
export type MorphSpec = z.output<typeof morphSchema>;
/**
 * How a morph scene is drawn: picture size in pixels, the colours of the start, middle, in-between
 * and end shapes, and which guides are shown (points, correspondence lines, vertex paths).
 */
export type MorphDisplay = z.output<typeof morphDisplaySchema>;
/**
 * A morph scene (`kind: "morph"`, the Morph lab): a title, closed or open outlines, two or more
 * keyframes at increasing times, the morph settings and how it is drawn.
 */
export type MorphScene = z.output<typeof morphSceneSchema>;
/**
 * A free-form deformation scene (`kind: "ffd"`, the FFD lab): a title, the mesh, the lattice, its
 * animation (keyframed control points and deformers) and how it is drawn.
 */
export type FfdScene = z.output<typeof ffdSceneSchema>;
/**
 * The mesh an FFD scene deforms: a built-in model (cylinder, plane, Utah teapot, Stanford bunny) or
 * a mesh file (OBJ, STL, PLY, glTF/GLB) relative to the scene file.
 */
export type FfdMeshSpec = z.output<typeof ffdMeshSchema>;
/**
 * A parsed scene of any kind, defaults applied (what parseScene returns); `kind` tells them apart.
 */
export type Scene = z.output<typeof sceneSchema>;
/** What a scene file may contain (defaults not yet applied). */
export type SceneInput = z.input<typeof sceneSchema>;

/** The JSON Schema (draft 2020-12) of a scene file, for editors and other tools. */
export function sceneJsonSchema(): Record<string, unknown> {
  return z.toJSONSchema(sceneSchema, { io: "input", target: "draft-2020-12" }) as Record<string, unknown>;
}
