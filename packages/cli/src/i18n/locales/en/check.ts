/**
 * The human-readable report of `animlab check` (English). Core's check report is data: its kind,
 * counts, errors, the first mismatch's label and values, and each diagnosis's code and English
 * message; this namespace frames them. A diagnosis is named by its code (the `diagnosis` keys
 * below give a short name per code), followed by core's English explanation.
 */
export const check = {
  headline:
    "check {{kind}} {{source}}: {{verdict}} at tolerance {{tolerance}} ({{expected, number}} expected, {{got, number}} got, max error {{maxError}})",
  pass: "PASS",
  fail: "FAIL",
  firstMismatch: "first mismatch: {{label}}",
  expected: "  expected {{values}}",
  got: "  got      {{values}}",
  offBy: "{{line}} (off by {{error}})",
  diagnosisHeading: "diagnosis:",
  diagnosisItem: "  - {{code}}: {{message}}",
  diagnosisNone: "diagnosis: none of the usual causes reproduces these numbers",
  note: "note: {{note}}",
  none: "(none)",
  manyValues: "[{{first}}, … {{count, number}} numbers]",
  overlayTitle: "animlab check {{kind}}",
  /** A short name per diagnosis code (zh-CN prints it beside the code, before core's English). */
  diagnosis: {
    "last-point-missing": "the last point is missing",
    "read-past-array": "reads past the control-point array",
    "tension-convention": "another tension convention",
    "phantom-reflected": "phantom points reflected",
    "frame-times": "in-betweens at other times",
    "degrees-radians": "degrees and radians mixed up",
    "angle-not-unwrapped": "angle not unwrapped",
    "cross-product-order": "cross products in the wrong order",
    "bisection-early": "bisection stopped too early",
  },
} as const;
