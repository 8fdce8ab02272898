/** What `animlab check` compares: a lab's output, by the course's four labs. */
export type CheckKind = "path" | "morph" | "ffd" | "arclength";

/** The usual causes of a mismatch that the checks recognise (each from a tested wrong program). */
export type DiagnosisCode =
  /** The last grain point (the last control point) is not printed. */
  | "last-point-missing"
  /** One segment too many, computed from memory past the control-point array. */
  | "read-past-array"
  /** The curve is a Cardinal spline with another τ: the c convention or a wrong conversion. */
  | "tension-convention"
  /** Phantom points reflected (2P0 − P1) where the course duplicates them (P0). */
  | "phantom-reflected"
  /** In-betweens at other times than t = j/M, j = 1 … M − 1 (e.g. j/(M + 1)). */
  | "frame-times"
  /** Angles in degrees given to cos/sin (which take radians), or the other way round. */
  | "degrees-radians"
  /** The vector method's θ interpolated as atan2 gives it, across the ±π cut. */
  | "angle-not-unwrapped"
  /** s, t or u with the cross products of the course's formula in the wrong order. */
  | "cross-product-order"
  /** Points on the curve but not at the asked arc length: the inversion stopped too early. */
  | "bisection-early";

/** One recognised cause of the mismatch, with what it means for the student's program. */
export interface Diagnosis {
  code: DiagnosisCode;
  message: string;
}

/** The first item (point, vertex, row) that differs by more than the tolerance, or is missing. */
export interface Mismatch {
  /** Index of the item in the reference's order (0-based). */
  index: number;
  /** What the item is, e.g. "point 10 (segment 1, u = 0)" or "frame 2 point 3". */
  label: string;
  /** The reference's value, or null if the reference has no such item. */
  expected: number[] | null;
  /** The student's value, or null if their output stops before it. */
  got: number[] | null;
  /** Distance between the two (Infinity when one is missing). */
  error: number;
}

/** The points an overlay figure draws (flat coordinates, `dim` per point), in world units. */
export interface CheckOverlay {
  dim: number;
  /** The reference's items. */
  expected: number[];
  /** The student's items. */
  got: number[];
  /** A dense polyline of the reference curve or outlines, to draw under the points. */
  reference?: number[][];
  /** The student's outlines (morph: one per frame), drawn as polylines. */
  theirs?: number[][];
  /** Whether the outlines are closed polygons. */
  closed?: boolean;
}

/** The result of one check: pass or fail at the stated tolerance, where and why. */
export interface CheckReport {
  kind: CheckKind;
  pass: boolean;
  /** Largest allowed distance between a reference item and the student's, in scene units. */
  tolerance: number;
  expectedCount: number;
  gotCount: number;
  /** Largest distance over the items both have. */
  maxError: number;
  firstMismatch: Mismatch | null;
  /** Causes that explain the student's numbers exactly (within the tolerance). */
  diagnoses: Diagnosis[];
  /** Remarks that do not fail the check (e.g. the end keyframe printed as a last frame). */
  notes: string[];
  overlay: CheckOverlay;
}

/** Options every check takes. */
export interface CheckOptions {
  /** Largest allowed distance per item, in scene units (default {@link DEFAULT_CHECK_TOLERANCE}). */
  tolerance?: number;
}

/**
 * Default tolerance: 1e-3 scene units. A C program printing `%f` (6 decimals) in double is
 * within 5e-7; one computing in `float` (the guide's data type for lab 2) is within about
 * 1e-7 of the coordinates' size, 6e-5 at 600 px.
 */
export const DEFAULT_CHECK_TOLERANCE = 1e-3;
