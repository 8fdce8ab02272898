/** The motion scene (`kind: "motion"`, the Motion lab): the speed profile, the motion along the path, its display. */
import { z } from "zod";
import { AnimlabInputError } from "../errors.js";
import { VelocityCurve } from "../motion/velocityCurve.js";
import { MIN_PHASE } from "../timing/profiles.js";
import { pathDisplaySchema, pathSchema } from "./pathSchema.js";
import {
  checkKeyTimes,
  finite,
  keyEase,
  positiveSeconds,
  SCENE_FORMAT_VERSION,
  unit,
} from "./schemaCommon.js";

/**
 * A timing key tied to the path: at `time` seconds the object is at control point `point` or
 * at `distance` along the path (one of the two), and leaves towards the next key with `ease`.
 */
export const pathTimingKeySchema = z
  .strictObject({
    time: finite.min(0).describe("Seconds, from 0 to the motion's duration."),
    point: z
      .number()
      .int({ message: "expected an integer" })
      .min(0)
      .optional()
      .describe("Index of the control point to be at (the curve passes through it)."),
    distance: finite
      .min(0)
      .optional()
      .describe(
        "Distance along the path to be at, in motion.distance.unit (a fraction of the length, or a length).",
      ),
    ease: keyEase
      .optional()
      .describe("Ease of the interval from this key to the next (absent: linear, constant speed)."),
  })
  .describe("At this time be at this control point (or distance); ease towards the next key.");

/** Most objects that may follow the first one on the path (motion.followers). */
export const MAX_FOLLOWERS = 20;
/** Most points of a custom object's outline. */
export const MAX_OUTLINE_POINTS = 2000;

/**
 * A moving object: the car, an arrow, or (2D) the user's own outline (an SVG shape, made a
 * polygon), drawn `size` long along the path's tangent.
 */
export const movingObjectSchema = z.strictObject({
  model: z.enum(["car", "arrow"]).default("car").describe("The model; 3D views always draw it."),
  size: finite
    .min(0)
    .default(0)
    .describe("Length of the object in scene units; 0 = 6% of the path's extent."),
  outline: z
    .array(z.tuple([finite, finite]))
    .min(3)
    .max(MAX_OUTLINE_POINTS)
    .optional()
    .describe(
      "2D: the user's own outline in the object's frame, nose along +x, y up (scaled so its x extent is `size`); replaces the model's picture.",
    ),
});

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
      interpolation: z
        .enum(["cardinal", "monotone"])
        .optional()
        .describe(
          "cardinal (absent): the course's Cardinal spline V(u); monotone: Fritsch-Carlson, never runs backwards (tension unused).",
        ),
    })
    .describe("The course's velocity curve: a spline through (time, distance) keys."),
  z
    .strictObject({ type: z.literal("ease"), ease: keyEase.describe("One of the standard eases.") })
    .describe("A standard ease over the whole motion: s = ease(t) (CSS's keywords, linear, smooth)."),
  z
    .strictObject({
      type: z.literal("path-keys"),
      keys: z
        .array(pathTimingKeySchema)
        .min(1)
        .describe(
          "Increasing times; the object waits at the first key's place before it and at the last's after it.",
        ),
    })
    .describe(
      "Keys tied to the path: at time t be at control point i (or a distance), eased per key; motion.distance.from/to are not used.",
    ),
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
    object: movingObjectSchema.default({ model: "car", size: 0 }),
    followers: z
      .array(
        movingObjectSchema.extend({
          offset: finite.describe(
            "Seconds behind the first object: it is where the first object was at t − offset (held at the ends).",
          ),
        }),
      )
      .max(MAX_FOLLOWERS)
      .optional()
      .describe("More objects on the same path, each with a time offset."),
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
    if (profile.type === "path-keys") checkPathKeys(profile.keys, motion.duration, distance.unit, context);
    if (
      profile.type === "velocity-curve" &&
      profile.interpolation !== "monotone" &&
      context.issues.length === 0
    ) {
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

/**
 * The rules of path timing keys that need only the motion: exactly one of point and distance,
 * times increasing and within [0, duration], a fraction at most 1. (A point index beyond the
 * path's points is refused by the scene, which knows the path: motionSceneSchema.)
 */
function checkPathKeys(
  keys: readonly z.output<typeof pathTimingKeySchema>[],
  duration: number,
  unitOfDistance: "fraction" | "absolute",
  context: z.RefinementCtx,
): void {
  const path = ["profile", "keys"] as const;
  keys.forEach((key, k) => {
    const hasPoint = key.point !== undefined;
    const hasDistance = key.distance !== undefined;
    if (hasPoint === hasDistance) {
      context.addIssue({
        code: "custom",
        path: [...path, k],
        message: hasPoint
          ? "a key is at a control point (point) or at a distance (distance), not both"
          : "a key needs a place: a control point (point) or a distance (distance)",
        input: key,
      });
    }
    if (key.time > duration) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "time"],
        message: `a key must be within the motion's duration (${duration} s), got ${key.time}`,
        input: key.time,
      });
    }
    if (unitOfDistance === "fraction" && key.distance !== undefined && key.distance > 1) {
      context.addIssue({
        code: "custom",
        path: [...path, k, "distance"],
        message: `a fraction must be in [0, 1] (motion.distance.unit is "fraction"), got ${key.distance}`,
        input: key.distance,
      });
    }
  });
  checkKeyTimes(keys, path, context);
}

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

export const motionSceneSchema = z
  .strictObject({
    $schema: z.string().optional(),
    version: z.literal(SCENE_FORMAT_VERSION),
    kind: z.literal("motion"),
    title: z.string().max(200).default("Untitled motion"),
    description: z.string().max(4000).optional(),
    path: pathSchema,
    motion: motionSchema.default(motionSchema.parse({})),
    display: motionDisplaySchema.default(motionDisplaySchema.parse({})),
  })
  .superRefine((scene, context) => {
    // A key's control point must be one of the path's points.
    const { profile } = scene.motion;
    if (profile.type !== "path-keys") return;
    const count = scene.path.points.length;
    profile.keys.forEach((key, k) => {
      if (key.point !== undefined && key.point >= count) {
        context.addIssue({
          code: "custom",
          path: ["motion", "profile", "keys", k, "point"],
          message: `the path has ${count} control points (0 to ${count - 1}), got ${key.point}`,
          input: key.point,
        });
      }
    });
  });
