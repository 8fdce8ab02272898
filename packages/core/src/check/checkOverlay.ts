import type { Drawing, Shape } from "../render/drawing.js";
import { GUIDE_COLOR, HIGHLIGHT_COLOR } from "../render/palette.js";
import { fitView, toView } from "../render/viewTransform.js";
import type { CheckReport } from "./checkReport.js";

/** Colour of the reference's points and outlines in a check overlay. */
export const CHECK_REFERENCE_COLOR = "#1f77b4";
/** Colour of the student's points and outlines in a check overlay. */
export const CHECK_THEIRS_COLOR = "#d62728";

const HEADER = 56;
const PADDING = 24;

/**
 * The overlay figure of a check (`animlab check … --figure out.svg`): the reference's curve or
 * outlines in grey, its points in blue, the student's in red on top, and the first mismatch ringed
 * in orange with a line from the reference's point to theirs, under a two-line caption (pass or
 * fail at the tolerance, the first mismatch). 3D points (FFD vertices, 3D paths) are drawn in the
 * front view (x to the right, y up).
 */
export function checkOverlayDrawing(report: CheckReport, width = 900, height = 640): Drawing {
  const { overlay } = report;
  const dim = overlay.dim;
  const xy = (flat: readonly number[]): number[] => {
    if (dim === 2) return [...flat];
    const out: number[] = [];
    for (let i = 0; i + dim <= flat.length; i += dim) out.push(flat[i]!, flat[i + 1]!);
    return out;
  };
  const expected = xy(overlay.expected);
  const got = xy(overlay.got);
  const reference = (overlay.reference ?? []).map(xy);
  const theirs = (overlay.theirs ?? []).map(xy);
  // The view fits the reference and those of the student's points near it: garbage read past an
  // array (1e300) must not shrink the picture to a dot.
  const view = fitView(
    nearReference([...expected, ...reference.flat()], got),
    width,
    height - HEADER,
    PADDING,
  );
  const p = [0, 0];
  const project = (flat: readonly number[]): number[] => {
    const out: number[] = [];
    for (let i = 0; i + 1 < flat.length; i += 2) {
      toView(view, flat[i]!, flat[i + 1]!, p);
      out.push(p[0]!, p[1]! + HEADER);
    }
    return out;
  };
  const shapes: Shape[] = [];
  const closed = overlay.closed ?? false;
  for (const line of reference) {
    shapes.push({
      type: "polyline",
      role: "curve",
      points: project(line),
      closed,
      stroke: GUIDE_COLOR,
      strokeWidth: 1.5,
    });
  }
  for (const line of theirs) {
    shapes.push({
      type: "polyline",
      role: "compare-curve",
      points: project(line),
      closed,
      stroke: CHECK_THEIRS_COLOR,
      strokeWidth: 1,
      dash: "4 3",
    });
  }
  const radius = expected.length / 2 > 400 ? 1.5 : 3;
  const dots = (flat: number[], fill: string, r: number, role: "sample" | "control-point"): void => {
    const v = project(flat);
    for (let i = 0; i + 1 < v.length; i += 2) {
      // Points far outside the picture (NaN, garbage) are left out; the caption counts them.
      if (!(Math.abs(v[i]!) < 4 * width && Math.abs(v[i + 1]!) < 4 * height)) continue;
      shapes.push({ type: "circle", role, cx: v[i]!, cy: v[i + 1]!, r, fill, index: i / 2 });
    }
  };
  dots(expected, CHECK_REFERENCE_COLOR, radius + 1, "sample");
  dots(got, CHECK_THEIRS_COLOR, radius, "control-point");
  const mismatch = report.firstMismatch;
  const mark = (values: number[] | null): number[] | null =>
    values && values.length === dim && values.every(Number.isFinite)
      ? project([values[0]!, values[1]!])
      : null;
  const e = mismatch && report.kind !== "morph" ? mark(mismatch.expected) : null;
  const g = mismatch && report.kind !== "morph" ? mark(mismatch.got) : null;
  if (mismatch && report.kind === "morph") {
    const a = mark(mismatch.expected);
    const b = mark(mismatch.got);
    if (a) shapes.push(ring(a));
    if (a && b) shapes.push(segment(a, b));
  } else {
    if (e) shapes.push(ring(e));
    if (e && g) shapes.push(segment(e, g));
  }
  const verdict = `${report.kind}: ${report.pass ? "PASS" : "FAIL"} at tolerance ${report.tolerance} (max error ${Number(report.maxError.toPrecision(3))}, ${report.gotCount} of ${report.expectedCount} items)`;
  const detail = mismatch
    ? `first mismatch: ${mismatch.label}${report.diagnoses.length ? ` — ${report.diagnoses.map((d) => d.code).join(", ")}` : ""}`
    : "every point within the tolerance";
  shapes.push({ type: "text", role: "label", x: 12, y: 22, text: verdict, size: 15, fill: "#1f2328" });
  shapes.push({ type: "text", role: "legend", x: 12, y: 44, text: detail, size: 12, fill: "#444444" });
  const legend = `blue: animlab's reference · red: yours${mismatch ? " · orange: the first mismatch" : ""}${dim === 3 ? " · front view (x, y)" : ""}`;
  shapes.push({
    type: "text",
    role: "legend",
    x: 12,
    y: height - 10,
    text: legend,
    size: 12,
    fill: "#444444",
  });
  return { width, height, background: "#ffffff", shapes };
}

/** The reference's xy plus the student's points inside its bounding box grown by half its size. */
function nearReference(reference: number[], got: number[]): number[] {
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (let i = 0; i + 1 < reference.length; i += 2) {
    minX = Math.min(minX, reference[i]!);
    maxX = Math.max(maxX, reference[i]!);
    minY = Math.min(minY, reference[i + 1]!);
    maxY = Math.max(maxY, reference[i + 1]!);
  }
  const grow = Math.max(maxX - minX, maxY - minY) / 2;
  const out = [...reference];
  for (let i = 0; i + 1 < got.length; i += 2) {
    const x = got[i]!;
    const y = got[i + 1]!;
    if (x >= minX - grow && x <= maxX + grow && y >= minY - grow && y <= maxY + grow) out.push(x, y);
  }
  return out;
}

function ring(at: number[]): Shape {
  return {
    type: "circle",
    role: "highlight",
    cx: at[0]!,
    cy: at[1]!,
    r: 9,
    fill: "none",
    stroke: HIGHLIGHT_COLOR,
    strokeWidth: 2,
  };
}

function segment(a: number[], b: number[]): Shape {
  return {
    type: "polyline",
    role: "highlight",
    points: [a[0]!, a[1]!, b[0]!, b[1]!],
    closed: false,
    stroke: HIGHLIGHT_COLOR,
    strokeWidth: 1.5,
  };
}
