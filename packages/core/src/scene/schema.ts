import { z } from "zod";
import { MAX_GRAIN } from "../curves/sampling.js";
import { AnimlabInputError } from "../errors.js";
import { VelocityCurve } from "../motion/velocityCurve.js";
import { EASE_NAMES } from "../timing/cubicBezierEase.js";
import { MIN_PHASE } from "../timing/profiles.js";

/**
 * animlab scene format, version 2 (version 1 files open through scene/migrations.ts).
 *
 * A scene file is JSON: `{ "version": 2, "kind": "path", ... }`. Objects are strict: an unknown
 * field is an error that names it, never silently dropped. The JSON Schema for editors is
 * generated from these definitions (`animlab schema`, docs/scene.schema.json).
 */
export const SCENE_FORMAT_VERSION = 2;

// No code generation: zod's JIT compiles object parsers with `new Function`, which a strict
// Content-Security-Policy (the studio's: script-src 'self') refuses and reports as a violation.
// Scenes are small, so the interpreted parser costs nothing noticeable.
z.config({ jitless: true });

const finite = z.number().refine(Number.isFinite, { message: "expected a finite number" });
/**
 * Largest coordinate magnitude in a scene. Spline coefficients, speeds (squared) and curvatures
 * (cubed speeds) of larger coordinates overflow double precision (docs/reliability.md).
 */
export const MAX_COORDINATE = 1e12;
const coordinate = finite
  .min(-MAX_COORDINATE, { message: "expected a coordinate in [-1e12, 1e12]" })
  .max(MAX_COORDINATE, { message: "expected a coordinate in [-1e12, 1e12]" });
const unit = (description: string) => finite.min(0).max(1).describe(description);
const signedUnit = (description: string) => finite.min(-1).max(1).describe(description);
const color = z
  .string()
  .regex(/^#[0-9a-fA-F]{6}$/, { message: 'expected a colour like "#1f77b4"' })
  .describe("A colour as #rrggbb.");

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

const positiveSeconds = finite.gt(0, { message: "expected a positive number of seconds" });

export const speedProfileSchema = z.discriminatedUnion("type", [
  z.strictObject({ type: z.literal("constant") }).describe("Constant speed."),
  z.strictObject({ type: z.literal("sine") }).describe("Sine ease-in/ease-out: s = (1 - cos(pi t)) / 2."),
  z
    .strictObject({
      type: z.literal("sine-cruise"),
      easeIn: unit("End of the sine acceleration, as a fraction of the duration.").default(0.2),
      easeOut: unit("Start of the sine deceleration, as a fraction of the duration.").default(0.8),
    })
    .describe("Sine ease with a constant-speed middle (Parent eqs. 3.23-3.24)."),
  z
    .strictObject({
      type: z.literal("accelerate-cruise-decelerate"),
      accelerateUntil: unit("End of the constant acceleration, as a fraction of the duration.").default(0.25),
      decelerateFrom: unit("Start of the constant deceleration, as a fraction of the duration.").default(
        0.75,
      ),
    })
    .describe("From rest to a cruise speed, cruise, back to rest (Parent's parabolic ease)."),
  z
    .strictObject({
      type: z.literal("velocity-curve"),
      keys: z
        .array(z.strictObject({ t: unit("Normalised time."), s: unit("Normalised distance.") }))
        .min(2)
        .describe("Keys of the distance-time curve V(u) = (T(u), s(u)), from t = 0 to t = 1."),
      tension: unit("Cardinal tau of the distance-time spline.").default(0.5),
    })
    .describe("The course's velocity curve: a spline through (time, distance) keys."),
]);

export const motionSchema = z
  .strictObject({
    duration: positiveSeconds.max(3600).default(5).describe("Seconds."),
    fps: z.number().int({ message: "expected an integer" }).min(1).max(240).default(30),
    profile: speedProfileSchema.default({
      type: "accelerate-cruise-decelerate",
      accelerateUntil: 0.25,
      decelerateFrom: 0.75,
    }),
    distance: z
      .strictObject({
        unit: z
          .enum(["fraction", "absolute"])
          .default("fraction")
          .describe("Fractions of the path length, or lengths."),
        from: finite.min(0).default(0),
        to: finite.min(0).optional().describe("Default: the end of the path."),
      })
      .default({ unit: "fraction", from: 0 }),
    inversion: z
      .enum(["table", "newton", "bisection"])
      .default("table")
      .describe(
        "How u = A^-1(s) is solved per frame: real-time table, Newton-bisection, or the course's bisection.",
      ),
    orientation: z
      .strictObject({
        mode: z
          .enum(["rmf", "up"])
          .default("rmf")
          .describe("3D: rotation-minimizing frames, or stay upright."),
        up: z.tuple([finite, finite, finite]).default([0, 1, 0]),
        banking: unit("Roll into turns: atan(banking * v^2 * kappa / g).").default(0),
      })
      .default({ mode: "rmf", up: [0, 1, 0], banking: 0 }),
    object: z
      .strictObject({
        model: z.enum(["car", "arrow"]).default("car"),
        size: finite
          .min(0)
          .default(0)
          .describe("Length of the object in scene units; 0 = 6% of the path's extent."),
      })
      .default({ model: "car", size: 0 }),
  })
  .superRefine((motion, context) => {
    const { distance, profile } = motion;
    if (distance.unit === "fraction") {
      for (const key of ["from", "to"] as const) {
        const value = distance[key];
        if (value !== undefined && value > 1) {
          context.addIssue({
            code: "custom",
            path: ["distance", key],
            message: `a fraction must be in [0, 1], got ${value}`,
            input: value,
          });
        }
      }
    }
    // Refinements run even when an inner check failed: keys may be shorter than min(2) here.
    if (profile.type === "velocity-curve" && profile.keys.length >= 2) {
      const { keys } = profile;
      if (keys[0]!.t !== 0) {
        context.addIssue({
          code: "custom",
          path: ["profile", "keys", 0, "t"],
          message: `the first key must be at t = 0, got ${keys[0]!.t}`,
          input: keys[0]!.t,
        });
      }
      const last = keys.length - 1;
      if (keys[last]!.t !== 1) {
        context.addIssue({
          code: "custom",
          path: ["profile", "keys", last, "t"],
          message: `the last key must be at t = 1, got ${keys[last]!.t}`,
          input: keys[last]!.t,
        });
      }
      for (let i = 1; i < keys.length; i++) {
        if (!(keys[i]!.t > keys[i - 1]!.t)) {
          context.addIssue({
            code: "custom",
            path: ["profile", "keys", i, "t"],
            message: `times must increase: ${keys[i]!.t} follows ${keys[i - 1]!.t}`,
            input: keys[i]!.t,
          });
        }
      }
    }
    if (profile.type === "velocity-curve" && context.issues.length === 0) {
      // The spline through the keys must keep time increasing (VelocityCurve checks T'(u) > 0).
      try {
        new VelocityCurve(profile.keys, profile.tension);
      } catch (error) {
        if (error instanceof AnimlabInputError) {
          // The curve names the failing segment structurally: ["keys", i] for keys i and i + 1.
          const [name, segment] = error.path;
          const backInTime = name === "keys" && typeof segment === "number";
          context.addIssue({
            code: "custom",
            path: backInTime ? ["profile", "keys", segment] : ["profile", "keys"],
            message: backInTime
              ? `between keys ${segment} and ${segment + 1} the distance-time spline runs back in time; move the keys apart in time or lower the tension`
              : error.message,
            input: profile.keys,
          });
        } else throw error;
      }
    }
    const phases: [string, number, number][] =
      profile.type === "sine-cruise"
        ? [
            ["easeIn", profile.easeIn, profile.easeIn],
            ["easeOut", profile.easeOut, 1 - profile.easeOut],
          ]
        : profile.type === "accelerate-cruise-decelerate"
          ? [
              ["accelerateUntil", profile.accelerateUntil, profile.accelerateUntil],
              ["decelerateFrom", profile.decelerateFrom, 1 - profile.decelerateFrom],
            ]
          : [];
    for (const [key, value, length] of phases) {
      if (length > 0 && length < MIN_PHASE) {
        context.addIssue({
          code: "custom",
          path: ["profile", key],
          message: `an ease phase must last 0 or at least ${MIN_PHASE} of the duration (its accelerations would overflow), got ${value}`,
          input: value,
        });
      }
    }
    if (profile.type === "sine-cruise" && profile.easeIn > profile.easeOut) {
      context.addIssue({
        code: "custom",
        path: ["profile", "easeOut"],
        message: `must be at least easeIn (${profile.easeIn}), got ${profile.easeOut}`,
        input: profile.easeOut,
      });
    }
    if (profile.type === "accelerate-cruise-decelerate" && profile.accelerateUntil > profile.decelerateFrom) {
      context.addIssue({
        code: "custom",
        path: ["profile", "decelerateFrom"],
        message: `must be at least accelerateUntil (${profile.accelerateUntil}), got ${profile.decelerateFrom}`,
        input: profile.decelerateFrom,
      });
    }
  });

export const motionDisplaySchema = pathDisplaySchema.extend({
  showArcLengthMarkers: z
    .boolean()
    .default(true)
    .describe("Mark the object's position at every frame (equal time steps)."),
  showUniformMarkers: z
    .boolean()
    .default(true)
    .describe("Mark the positions of naive uniform-u sampling, for comparison."),
  markerCount: z.number().int().min(2).max(500).default(24).describe("How many markers of each kind."),
  showSamples: z.boolean().default(false),
});

export const motionSceneSchema = z.strictObject({
  $schema: z.string().optional(),
  version: z.literal(SCENE_FORMAT_VERSION),
  kind: z.literal("motion"),
  title: z.string().max(200).default("Untitled motion"),
  description: z.string().max(4000).optional(),
  path: pathSchema,
  motion: motionSchema.default(motionSchema.parse({})),
  display: motionDisplaySchema.default(motionDisplaySchema.parse({})),
});

/**
 * Largest M (`morph.steps`): 201, so that version 1's largest in-between count (200, at
 * t = j / 201) migrates to a valid file.
 */
export const MAX_MORPH_STEPS = 201;

/** Smallest time between two keyframes (rates of change divide by it; docs/reliability.md). */
export const MIN_KEYFRAME_GAP = 1e-9;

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

export const morphKeyframeSchema = z.strictObject({
  time: finite.describe("Seconds (or any increasing unit); the first keyframe is the start shape."),
  shape: morphShapeSchema,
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

const vector3 = z.tuple([coordinate, coordinate, coordinate]);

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

const keyEase = z.enum(EASE_NAMES as [EaseNameOf, ...EaseNameOf[]]);
type EaseNameOf = (typeof EASE_NAMES)[number];

/** Keys with increasing times, at least MIN_KEYFRAME_GAP apart: an issue per key that is not. */
function checkKeyTimes(
  keys: readonly { time: number }[],
  path: readonly (string | number)[],
  context: z.RefinementCtx,
): void {
  keys.forEach((key, k) => {
    const previous = keys[k - 1];
    if (previous && !(key.time > previous.time)) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "time"],
        message: `times must increase: ${key.time} follows ${previous.time}`,
        input: key.time,
      });
    } else if (previous && key.time - previous.time < MIN_KEYFRAME_GAP) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "time"],
        message: `keyframes must be at least ${MIN_KEYFRAME_GAP} apart (the timing divides by the gap): ${key.time} follows ${previous.time}`,
        input: key.time,
      });
    }
  });
}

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
