// Control points of the curves several tests share.

/** The course's reference curve: the eight 2D control points of examples/path-reference.json. */
export const REFERENCE = [
  [40, 120],
  [110, 260],
  [220, 300],
  [300, 180],
  [390, 110],
  [480, 170],
  [560, 300],
  [660, 240],
];

/**
 * Ten unevenly spaced 3D control points (the benchmarks' test curve; bench/testCurve.mjs holds
 * the same list, as the .mjs benchmarks cannot import a TypeScript file).
 */
export const UNEVEN_3D = [
  [0, 0, 0],
  [1, 2, 0.5],
  [1.5, 2.2, 1],
  [4, 1, 0.2],
  [5, -1, -1],
  [5.2, -1.1, -0.8],
  [7, 0, 0],
  [8, 3, 1],
  [11, 2, 2],
  [12, 0, 0],
];
