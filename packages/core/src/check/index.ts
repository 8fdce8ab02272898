/**
 * `animlab check`: a student's own program's numbers against animlab's reference, per lab, with
 * the first mismatch and the usual causes recognised (docs/check.md).
 */
export { type ArcLengthOutput, arcLengthOutputFromRows, checkArcLength } from "./checkArcLength.js";
export { checkFfd, type FfdCheckOptions } from "./checkFfd.js";
export { checkMorph } from "./checkMorph.js";
export { CHECK_REFERENCE_COLOR, CHECK_THEIRS_COLOR, checkOverlayDrawing } from "./checkOverlay.js";
export { checkPath, pathPointLabel } from "./checkPath.js";
export {
  type CheckKind,
  type CheckOptions,
  type CheckOverlay,
  type CheckReport,
  DEFAULT_CHECK_TOLERANCE,
  type Diagnosis,
  type DiagnosisCode,
  type Mismatch,
} from "./checkReport.js";
export { morphFramesFromTable } from "./morphFrames.js";
export { looksLikeJson, type NumberTable, parseNumberTable, tableBlock } from "./numberTable.js";
export {
  comparePoints,
  flatten,
  type PointComparison,
  pointDistance,
  samePoints,
} from "./pointComparison.js";
export { nestedPoints, pointsFromRows } from "./pointRows.js";
export { tensionDiagnosis } from "./tensionDiagnosis.js";
export { type AngleHandling, vectorInbetween } from "./vectorInbetween.js";
