// The curve the curve and arc-length benchmarks share: ten unevenly spaced 3D control points
// (the shape of the ANCHORS.md test curve).
export const UNEVEN_POINTS_3D = [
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
