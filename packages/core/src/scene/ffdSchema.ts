/** The free-form deformation scene (`kind: "ffd"`, the FFD lab): mesh, lattice, animation, display. */
import { z } from "zod";
import {
  checkKeyTimes,
  color,
  finite,
  keyEase,
  MIN_KEYFRAME_GAP,
  positiveSeconds,
  SCENE_FORMAT_VERSION,
  vector3,
} from "./schemaCommon.js";

export const ffdMeshSchema = z.discriminatedUnion("type", [
  z.strictObject({
    type: z.literal("builtin"),
    name: z
      .enum(["cylinder", "plane", "teapot", "bunny"])
      .describe(
        "A built-in model: a finely tessellated cylinder or plane, the Utah teapot, the Stanford bunny.",
      ),
    resolution: z
      .number()
      .int()
      .min(1)
      .max(512)
      .default(48)
      .describe("Tessellation of the cylinder and plane."),
  }),
  z.strictObject({
    type: z.literal("file"),
    path: z
      .string()
      .min(1)
      .max(1000)
      .describe("A mesh file (OBJ, STL, PLY, glTF/GLB), relative to the scene file."),
  }),
]);

const divisions = z.number().int().min(1).max(16);

export const ffdLatticeSchema = z.strictObject({
  divisions: z
    .tuple([divisions, divisions, divisions])
    .default([2, 2, 2])
    .describe("l, m, n: the control planes along S, T, U number l + 1, m + 1, n + 1."),
  basis: z.enum(["bernstein", "bspline"]).default("bernstein"),
  fit: z
    .strictObject({
      margin: finite.min(0).max(2).default(0.05).describe("Fraction of each side added around the mesh."),
    })
    .optional()
    .describe("Fit an axis-aligned lattice around the mesh (the default when no frame is given)."),
  frame: z
    .strictObject({ origin: vector3, s: vector3, t: vector3, u: vector3 })
    .optional()
    .describe("An explicit parallelepiped X0 + sS + tT + uU (any non-coplanar axes)."),
  outside: z.enum(["unchanged", "clamp", "falloff"]).default("unchanged"),
  falloff: finite.gt(0).default(0.25).describe("Falloff distance outside the lattice, in local units."),
});

const latticeIndex = z.tuple([z.number().int().min(0), z.number().int().min(0), z.number().int().min(0)]);

export const ffdAnimationSchema = z.strictObject({
  duration: positiveSeconds.max(3600).default(4),
  fps: z.number().int().min(1).max(240).default(24),
  timing: z
    .enum(["linear", "smooth"])
    .default("smooth")
    .describe("Between lattice keyframes: linear or a C1 spline."),
  keyframes: z
    .array(
      z.strictObject({
        time: finite.min(0),
        moves: z
          .array(
            z.strictObject({
              point: latticeIndex.describe("[i, j, k] of the control point."),
              offset: vector3,
            }),
          )
          .default([]),
        ease: keyEase
          .optional()
          .describe(
            "Ease of the interval from this key to the next (absent: linear in time; the animation's timing still interpolates the states).",
          ),
      }),
    )
    .default([])
    .describe("Lattice states: control-point offsets from rest at times."),
  deformers: z
    .array(
      z
        .strictObject({
          type: z.enum(["twist", "taper", "squash", "bend"]),
          axis: z.enum(["s", "t", "u"]).default("t"),
          from: finite.default(0).describe("Amount at time 0 (twist, bend: radians; taper, squash: factor)."),
          to: finite.optional().describe("Amount at the end (required without keys)."),
          keys: z
            .array(
              z.strictObject({
                time: finite.min(0),
                amount: finite.describe("Twist, bend: radians; taper, squash: factor."),
                ease: keyEase
                  .optional()
                  .describe(
                    "Ease of the interval from this key to the next (absent: smooth, the sine ease).",
                  ),
              }),
            )
            .min(1)
            .optional()
            .describe("Keys of the amount (held before the first and after the last); replace from/to."),
        })
        .superRefine((deformer, context) => {
          if (deformer.keys === undefined && deformer.to === undefined)
            context.addIssue({
              code: "custom",
              path: ["to"],
              message: "give `to` (or `keys`) for the amount",
              input: deformer,
            });
          if (deformer.keys !== undefined && deformer.to !== undefined)
            context.addIssue({
              code: "custom",
              path: ["keys"],
              message: "give either from/to or keys for the amount, not both",
              input: deformer.keys,
            });
          if (deformer.keys) checkKeyTimes(deformer.keys, ["keys"], context);
        }),
    )
    .default([])
    .describe(
      "Procedural deformers on the control points: each amount keyed, or eased from `from` to `to` over the duration.",
    ),
});

export const ffdDisplaySchema = z.strictObject({
  width: z.number().int().min(16).max(8192).default(800),
  height: z.number().int().min(16).max(8192).default(600),
  background: color.default("#f4f5f7"),
  meshColor: color.default("#8fb3d9"),
  latticeColor: color.default("#d62728"),
  showLattice: z.boolean().default(true),
  showFoldOver: z
    .boolean()
    .default(true)
    .describe("Highlight vertices where the Jacobian determinant is <= 0."),
  camera: z
    .strictObject({
      azimuth: finite.min(-1e6).max(1e6).default(35),
      elevation: finite.min(-89).max(89).default(20),
      distance: finite.gt(0).default(2.2).describe("In units of the lattice's size."),
    })
    .default({ azimuth: 35, elevation: 20, distance: 2.2 }),
});

export const ffdSceneSchema = z
  .strictObject({
    $schema: z.string().optional(),
    version: z.literal(SCENE_FORMAT_VERSION),
    kind: z.literal("ffd"),
    title: z.string().max(200).default("Untitled deformation"),
    description: z.string().max(4000).optional(),
    mesh: ffdMeshSchema.default({ type: "builtin", name: "cylinder", resolution: 48 }),
    lattice: ffdLatticeSchema.default(ffdLatticeSchema.parse({})),
    animation: ffdAnimationSchema.default(ffdAnimationSchema.parse({})),
    display: ffdDisplaySchema.default(ffdDisplaySchema.parse({})),
  })
  .superRefine((scene, context) => {
    const [l, m, n] = scene.lattice.divisions;
    scene.animation.keyframes.forEach((key, k) => {
      const previous = scene.animation.keyframes[k - 1];
      if (previous && !(key.time > previous.time)) {
        context.addIssue({
          code: "custom",
          path: ["animation", "keyframes", k, "time"],
          message: `times must increase: ${key.time} follows ${previous.time}`,
          input: key.time,
        });
      } else if (previous && key.time - previous.time < MIN_KEYFRAME_GAP) {
        context.addIssue({
          code: "custom",
          path: ["animation", "keyframes", k, "time"],
          message: `keyframes must be at least ${MIN_KEYFRAME_GAP} apart (the timing spline divides by the gap): ${key.time} follows ${previous.time}`,
          input: key.time,
        });
      }
      key.moves.forEach((move, index) => {
        const [i, j, kk] = move.point;
        if (i > l || j > m || kk > n) {
          context.addIssue({
            code: "custom",
            path: ["animation", "keyframes", k, "moves", index, "point"],
            message: `no control point [${i}, ${j}, ${kk}] in a ${l + 1} x ${m + 1} x ${n + 1} lattice`,
            input: move.point,
          });
        }
      });
    });
    if (scene.lattice.fit && scene.lattice.frame) {
      context.addIssue({
        code: "custom",
        path: ["lattice", "frame"],
        message: "give either fit or frame, not both",
        input: scene.lattice.frame,
      });
    }
  });
