import type { Diagnosis } from "./checkReport.js";

/** Relative agreement below which a fitted τ is taken to be a named conversion of the scene's. */
const SAME_TAU = 1e-4;

/**
 * What a Cardinal τ fitted to a student's points says about their program when the scene has τ.
 * The course's matrix M(τ) takes τ itself (the tangent at P(i) is τ (P(i+1) − P(i−1))); the other
 * common convention (d3's curveCardinal.tension, Kochanek–Bartels' T) writes the tangent as
 * ((1 − c)/2)(P(i+1) − P(i−1)), so τ = (1 − c)/2 and c = 1 − 2τ (docs/math/cardinal.md §7).
 */
export function tensionDiagnosis(fitted: number, tau: number): Diagnosis {
  const near = (value: number): boolean =>
    Math.abs(fitted - value) <= SAME_TAU * Math.max(1, Math.abs(value));
  const found = `your points are the Cardinal spline with τ = ${round(fitted)}, the scene's τ is ${round(tau)}`;
  let why: string;
  if (near((1 - tau) / 2)) {
    why = `(1 − τ)/2 = ${round((1 - tau) / 2)}: the scene's τ was taken as the other convention's c and converted (τ = (1 − c)/2); the course's M(τ) takes τ directly`;
  } else if (near(1 - 2 * tau)) {
    why = `1 − 2τ = ${round(1 - 2 * tau)}: that is c, the other convention's tension, used as τ; the course's M(τ) takes τ = (1 − c)/2`;
  } else if (near(1 - tau)) {
    why = `1 − τ = ${round(1 - tau)}: c = 1 − τ is not the conversion between the two conventions; it is c = 1 − 2τ, τ = (1 − c)/2`;
  } else if (near(2 * tau)) {
    why = `2τ: the tangent τ (P(i+1) − P(i−1)) was doubled (each half of it counted twice)`;
  } else if (near(tau / 2)) {
    why = `τ/2: the tangent τ (P(i+1) − P(i−1)) was halved ((1 − c)/2 applied to τ itself?)`;
  } else {
    why = "check the tension passed to the Cardinal matrix (m[0] = −τ, m[1] = 2 − τ, …)";
  }
  return { code: "tension-convention", message: `${found}; ${why}` };
}

function round(x: number): string {
  return String(Number(x.toPrecision(6)));
}
