import { type CurveSpec, type PathScene, type PathSegmentSample, samplePathSegment } from "@animlab/core";
import { t } from "../i18n/index.js";
import { cardinalEquivalentTau } from "../state/curveConversion.js";
import { curveOfPath } from "../state/curveOfScene.js";
import { formatIndex, formatNumber } from "../ui/format.js";

/** Which Cardinal matrix M(tau) explains the current curve, and how. */
export interface MatrixExplanation {
  /** The tau whose M(tau) draws this curve exactly, or undefined when no single matrix does. */
  tau: number | undefined;
  note: string;
}

export function explainMatrix(curve: CurveSpec): MatrixExplanation {
  const tau = cardinalEquivalentTau(curve);
  switch (curve.type) {
    case "cardinal":
      return { tau, note: t("path:explain.cardinal", { tau: formatNumber(curve.tension) }) };
    case "catmull-rom":
      return tau === undefined
        ? {
            tau,
            note: t("path:explain.catmullRomNoMatrix", { alpha: formatNumber(curve.alpha) }),
          }
        : { tau, note: t("path:explain.catmullRomUniform") };
    case "kochanek-bartels":
      return tau === undefined
        ? {
            tau,
            note: t("path:explain.kbNoMatrix"),
          }
        : {
            tau,
            note: t("path:explain.kbCardinal", { tau: formatNumber(tau) }),
          };
  }
}

/** One of the four control points P(i−1) .. P(i+2) of a segment, as the Explain panel lists it. */
export interface GeometryRow {
  /** "P(i−1)", "P(i)", "P(i+1)", "P(i+2)". */
  role: string;
  /** "P0", or for phantom / wrapped points e.g. "P(−1) = P0 (duplicated)". */
  source: string;
  phantom: boolean;
  point: number[];
}

const ROLES = ["P(i−1)", "P(i)", "P(i+1)", "P(i+2)"];

/**
 * The four points of a segment (`data`, from segmentOf) with their indices, marking the
 * phantom points of an open path (index −1 and n) and the wrapped indices of a closed one.
 */
export function geometryRows(scene: PathScene, data: PathSegmentSample): GeometryRow[] {
  const segment = data.index;
  const n = scene.path.points.length;
  const reflect = scene.path.endpoints === "reflect";
  return data.controlIndices.map((index, j) => {
    const raw = segment - 1 + j;
    const point = data.controlPoints[j]!;
    let source = `P${index}`;
    let phantom = false;
    if (scene.path.closed) {
      if (raw !== index) source = t("path:explain.wrapped", { raw: formatIndex(raw), index });
    } else if (index < 0) {
      phantom = true;
      source = reflect ? t("path:explain.reflectedFirst") : t("path:explain.duplicatedFirst");
    } else if (index >= n) {
      phantom = true;
      source = reflect
        ? t("path:explain.reflectedLast", { n, last: n - 1, before: n - 2 })
        : t("path:explain.duplicatedLast", { n, last: n - 1 });
    }
    return { role: ROLES[j]!, source, phantom, point };
  });
}

/**
 * core's samplePathSegment of segment `segment` (its control points, coefficients, end
 * tangents), or undefined when the scene has no such segment. Only that segment is evaluated,
 * on the scene's cached curve, so following the pointer costs the same on any path length.
 */
export function segmentOf(scene: PathScene, segment: number): PathSegmentSample | undefined {
  const curve = curveOfPath(scene.path);
  if (!Number.isInteger(segment) || segment < 0 || segment >= curve.segmentCount) return undefined;
  return samplePathSegment(scene, segment, curve);
}
