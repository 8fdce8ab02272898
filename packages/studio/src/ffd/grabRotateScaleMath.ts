import { IDENTITY_MAT3, type Mat3, rotationMat3, scaleMat3 } from "@animlab/core";

/**
 * The keyboard transform of the FFD view, in the manner of Blender: G grabs (moves), R rotates,
 * S scales the selection (or the lattice box) about its centre; X, Y, Z constrain to a world
 * axis (the same key again frees it); typed numbers give the amount exactly (grab: scene units
 * along the axis, rotate: degrees, scale: the factor). This file holds the pure rules: what a
 * key does to the typed text, and the affine map (core's Mat3 and a translation) of a gesture's
 * state. The view (grabRotateScale.ts) turns the mouse into the state's measured amounts.
 */

/** G, R or S. */
export type GestureKind = "grab" | "rotate" | "scale";
/** The constraint: world x, y or z, or none. */
export type GestureAxis = 0 | 1 | 2 | null;

/** What a gesture has measured from the mouse, and what was typed. */
export interface GestureState {
  kind: GestureKind;
  axis: GestureAxis;
  /** The typed text ("", "0.5", "-90"): when it reads as a number it replaces the mouse. */
  typed: string;
  /** Grab: the mouse's motion in the plane through the centre facing the camera (world units). */
  motion: readonly [number, number, number];
  /** Rotate: the mouse's turn about the centre on the screen (radians, clockwise as seen). */
  turn: number;
  /** Scale: the mouse's distance from the centre over its distance at the start. */
  factor: number;
  /** The camera's forward direction (into the picture): a free rotation turns about it. */
  view: readonly [number, number, number];
}

/** The map X ↦ c + L (X − c) + d of a gesture (c: the centre, kept by the caller). */
export interface GestureTransform {
  linear: Mat3;
  translation: [number, number, number];
}

const UNIT: readonly (readonly [number, number, number])[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** The typed text as a number, or null while it reads as none ("", "-", "."). */
export function typedNumber(text: string): number | null {
  if (!/^-?(\d+\.?\d*|\.\d+)$/.test(text)) return null;
  return Number(text);
}

/**
 * The typed text after `key`: a digit or "." is appended (one "." at most), "-" toggles the
 * sign, Backspace takes the last character back. Null when the key is not part of a number.
 */
export function typedAfterKey(text: string, key: string): string | null {
  if (key === "Backspace") return text.slice(0, -1);
  if (key === "-") return text.startsWith("-") ? text.slice(1) : `-${text}`;
  if (key === "." || key === ",") return text.includes(".") ? text : `${text}.`;
  if (/^\d$/.test(key)) return text + key;
  return null;
}

/**
 * The gesture's affine map:
 * - grab: L = I, d = the typed amount along the axis (x without one), or the mouse's motion
 *   (projected on the axis when constrained);
 * - rotate: a rotation (Rodrigues, core's rotationMat3) by the typed degrees about the axis (the
 *   view direction without one), or by the mouse's turn, signed so the picture turns with the
 *   mouse (about the axis pointing into the picture: clockwise on screen is positive);
 * - scale: the typed factor or the mouse's, on the axis alone when constrained, else uniform.
 */
export function gestureTransform(state: GestureState): GestureTransform {
  const typed = typedNumber(state.typed);
  const none: [number, number, number] = [0, 0, 0];
  if (state.kind === "grab") {
    if (typed !== null) {
      const e = UNIT[state.axis ?? 0]!;
      return { linear: IDENTITY_MAT3, translation: [e[0] * typed, e[1] * typed, e[2] * typed] };
    }
    const m = state.motion;
    if (state.axis === null) return { linear: IDENTITY_MAT3, translation: [m[0], m[1], m[2]] };
    const translation: [number, number, number] = [0, 0, 0];
    translation[state.axis] = m[state.axis];
    return { linear: IDENTITY_MAT3, translation };
  }
  if (state.kind === "rotate") {
    const axis = state.axis === null ? state.view : UNIT[state.axis]!;
    if (typed !== null) return { linear: rotationMat3(axis, (typed * Math.PI) / 180), translation: none };
    // The turn is about the view direction; about a world axis pointing out of the picture the
    // same on-screen turn is the opposite angle.
    const facing = state.axis === null ? 1 : Math.sign(state.view[state.axis]!) || 1;
    return { linear: rotationMat3(axis, facing * state.turn), translation: none };
  }
  const k = typed ?? state.factor;
  if (state.axis === null) return { linear: scaleMat3(k, k, k), translation: none };
  const factors: [number, number, number] = [1, 1, 1];
  factors[state.axis] = k;
  return { linear: scaleMat3(...factors), translation: none };
}
