/**
 * The texts of `animlab figures` in English: captions, titles, legends, panel captions, axis
 * titles, table headers, the index page. zh-CN/figures.ts has the same keys (typed against this file).
 *
 * A namespace of the CLI's catalogs (i18n/index.ts): a message with values interpolates them as
 * {{name}} (numbers already formatted by the caller, as strings), so every character a message
 * can produce is in its text: the CJK font subset (scripts/subset-cjk-font.py) reads it.
 */
export const figures = {
  /** The `lang` attribute of index.html. */
  htmlLang: "en",
  /**
   * The built-in examples' titles (their scene files are English data), by id: a title found
   * here in English is shown as this language's (figures/locales/index.ts `sceneTitle`); a
   * student's own scene keeps its title.
   */
  exampleTitles: {
    cardinalSplineThroughEight: "Cardinal spline through eight control points (tau = 0.5)",
    tensionSweepTau0: "Tension sweep: tau = 0, 0.25, 0.5, 0.75, 1",
    unevenlySpacedPointsCentripetal: "Unevenly spaced points: centripetal Catmull-Rom",
    twoRectangles200X: "Two rectangles: 200 x 100 at 0° to 120 x 160 at 60°",
    carMovedRotated40: "A car moved and rotated by 40°",
    pencilRotated90: "A pencil rotated by 90°",
    pencilTurnedFaceOpposite: "A pencil turned to face the opposite way (rotated 180°)",
    convexOctagonConcaveFour: "A convex octagon to a concave four-pointed star",
    armBendingElbowOpen: "An arm bending at the elbow (open polyline, forearm turned 100°)",
    rodThatTwistsBends: "A rod that twists and bends (design a simple animation with FFD)",
    teapotThatSquashesStretches: "A teapot that squashes, stretches and leans",
    equalUStepsAre: "Equal u steps are not equal distances",
    carWindingRoadAccelerate: "A car on a winding road: accelerate, cruise, decelerate",
    drawnDistanceTimeCurve: "A drawn distance-time curve",
    flightLoop3d: "A 3D flight loop with banking",
  },
  path: {
    title: "Path curves: Cardinal splines",
    reportTitle: "路径控制曲线 Path curves (Cardinal splines)",
    discuss: [
      "How the matrix M(τ) of the Cardinal spline maps to the code (which entry multiplies which control point).",
      "What τ does to the shape: τ = 0 gives straight segments, larger τ rounder curves and longer tangents.",
      "Why the first and last control points are duplicated (the phantom points) and what the grain changes.",
    ],
    alphaUniform: "uniform (α = 0)",
    alphaCentripetal: "centripetal (α = 0.5)",
    alphaChordal: "chordal (α = 1)",
    referenceCaption:
      "The reference curve: a Cardinal spline at τ = {{tau}} through {{points}} control points (red, numbered), the grain = {{grain}} points the algorithm emits per segment (black dots) and the control polygon (dashed).",
    sweepCaption:
      "The tension sweep: the same control points with the Cardinal spline at τ = {{taus}} overlaid. τ = 0 joins the points with straight segments; the tangents, and the roundness, grow with τ.",
    catmullRomTitle: "Uniform, centripetal and chordal Catmull–Rom on unevenly spaced points",
    catmullRomCaption:
      "Catmull–Rom splines through unevenly spaced control points with knot exponent α = 0 (uniform: overshoots and loops where the points crowd), α = 0.5 (centripetal: no cusps or self-intersections) and α = 1 (chordal).",
    grainTitle: "Grain from coarse to fine",
    grainCaption:
      "The reference curve emitted with grain = {{grains}} points per segment: the same spline, sampled more finely; a coarse grain shows the polyline a program would draw.",
    grainPanel: "grain = {{grain}}",
    /** A student's path scene. */
    sceneCaption:
      "{{title}}: the {{curve}} through {{points}} control points (red, numbered), with the grain = {{grain}} points emitted per segment.",
    cardinalCurve: "Cardinal spline at τ = {{tau}}",
    catmullRomCurve: "Catmull–Rom spline, α = {{alpha}}",
    kochanekBartelsCurve: "Kochanek–Bartels spline",
  },
  morph: {
    title: "Keyframe interpolation: linear, vector and intrinsic",
    reportTitle: "关键帧动画系统 Keyframe animation (linear and vector interpolation)",
    discuss: [
      "Why linear interpolation shrinks a rotating shape (the pencil at t = 0.5 is cos 45° of its length; turned by 180° it collapses to a point).",
      "What vector (polar) interpolation keeps (edge lengths and directions) and why its chain of edges may not close (the closure gap).",
      "How the intrinsic method closes the outline exactly, and what the quality table says for each pair.",
    ],
    pairRectangles: "Rectangles at two angles",
    pairCar: "Car",
    pairPencil: "Pencil",
    pairPencilFlipped: "Pencil facing the other way",
    pairConvexConcave: "Convex and concave polygon",
    pairArm: "Rotating arm",
    pairAppleJar: "Apple and jar",
    pairStool: "Stool tipping over",
    pairElephant: "Elephant raising its trunk",
    pairHorse: "Horse in two poses of a stride",
    pairHand: "Open hand and fist",
    methodLinear: "linear",
    methodVector: "vector (polar)",
    methodIntrinsic: "intrinsic",
    onionTitle: "{{label}}: linear, vector and intrinsic interpolation",
    onionCaption:
      "{{label}} ({{title}}): the start shape (pink), the M − 1 = {{inbetweens}} in-betweens at t = j/M, M = {{steps}} (grey) and the end shape (blue) by linear, vector and intrinsic interpolation, side by side in one scale.",
    gifTitle: "{{label}}: the three methods animated",
    gifCaption:
      "{{label}}: the in-between at each frame by the three methods (left to right: {{methods}}), keyframes dashed; {{duration}} s at {{fps}} fps.",
    listSeparator: ", ",
    qualityTitle: "Quality of the in-betweens",
    qualityCaption:
      "For each pair and method, over its in-betweens: the largest closure gap (how far the chain of interpolated edges misses its start, a fraction of the perimeter), the largest edge-length deviation (|L_i − ((1 − t) L_Ai + t L_Bi)| over the mean edge length), the area at t = ½ against the interpolated area (1 − t) A_A + t A_B, and the most self-intersections of any in-between.",
    qualityHeader: [
      "pair",
      "method",
      "closure gap (max)",
      "edge-length deviation (max)",
      "area at t = ½",
      "interpolated area at t = ½",
      "self-intersections (max)",
    ],
    open: "— (open)",
  },
  ffd: {
    title: "Free-form deformation",
    reportTitle: "三维 Free Form Deformation (FFD)",
    discuss: [
      "How the local coordinates (s, t, u) of a vertex are found from the lattice frame X0 + sS + tT + uU.",
      "How a deformed vertex is the Bernstein-weighted sum of the moved control points, and why a vertex with s, t, u in [0, 1] stays inside their convex hull.",
      "How the animation is designed (which control points move, and when).",
    ],
    exampleTwistingRod: "Twisting rod",
    exampleTeapot: "Teapot",
    bernstein: "Bernstein",
    bspline: "B-spline",
    beforeAfterTitle: "{{label}}: lattice and mesh before and after",
    beforeAfterCaption:
      "{{title}}: the {{lattice}} {{basis}} lattice (red) and the mesh's wire edges (blue) at rest (t = 0) and deformed (t = {{end}} s), orthographic view from azimuth {{azimuth}}°, elevation {{elevation}}°.",
    before: "before (t = 0)",
    after: "after (t = {{end}} s)",
    gifTitle: "{{label}}: the FFD animation",
    gifCaption:
      "{{title}}: the example animation, {{end}} s at {{fps}} fps; the lattice moves and the mesh follows.",
    frameCaption: "t = {{time}} s",
    localTitle: "{{label}}: local coordinates of {{count}} vertices",
    localCaption:
      "{{label}} ({{count}} vertices): the rest position X, the local coordinates (s, t, u) with X = X0 + sS + tT + uU, and the deformed position at t = {{end}} s.",
    localHeader: ["vertex", "rest X (x, y, z)", "(s, t, u)", "deformed at t = {{end}} s"],
  },
  arclength: {
    title: "Arc-length parameterization and speed control",
    reportTitle: "路径曲线弧长参数化 Arc-length parameterization",
    discuss: [
      "Why equal steps of the curve parameter u are not equal distances (the markers bunch where the curve is slow in u).",
      "How s = A(u) is integrated (adaptive Gauss–Legendre) and inverted (bisection or Newton), with the corrected signs of the course's formulas.",
      "What each speed profile does to s(t), v(t) and a(t), and how large the arc-length errors are.",
    ],
    profileConstant: "constant speed",
    profileSine: "sine ease in / ease out",
    profileSineCruise: "sine ease with cruise (0.2, 0.8)",
    profileAccelerate: "accelerate, cruise, decelerate (0.25, 0.75)",
    profileDrawn: "drawn distance–time curve",
    uniformCaption:
      "{{title}}: on the same path, {{markers}} markers at equal steps of u (orange rings) and the object at {{markers}} equal time steps at constant speed, which are equal arc-length steps (blue dots).",
    functionTitle: "The arc length A(u) against the curve parameter u",
    functionCaption:
      "{{title}}: the arc length A(U) from the start against the global curve parameter U = i + u (segment i), from animlab's adaptive Gauss–Legendre integral, with the straight line A = L·U/n that equal steps of u would need. Where A is steeper than the line, a step of u covers more distance.",
    speedTitle: "s(t), v(t), a(t): {{label}}",
    speedCaption:
      "Speed profile “{{label}}” on the car's road ({{duration}} s): distance s(t), speed v(t) and acceleration a(t), from the motion computed by animlab ({{samples}} samples).",
    carCaption: "{{title}}: the car animation, {{duration}} s at {{fps}} fps ({{width}} × {{height}} px).",
    plotDistance: "s(t): distance along the path — {{label}}",
    plotSpeed: "v(t): speed",
    plotAcceleration: "a(t): acceleration",
    axisTime: "t (s)",
    axisDistance: "s (units)",
    axisSpeed: "v (units/s)",
    axisAcceleration: "a (units/s²)",
    functionPlotTitle: "A(U): arc length against the curve parameter",
    functionAxisU: "U = i + u (segment i of {{segments}})",
    functionAxisA: "A (units)",
    functionSeries: "A(U), adaptive Gauss–Legendre",
    functionLine: "L·U / n (if u were arc length)",
    errorTitle: "Arc-length error",
    errorCaption:
      "For each example path: the length L = A(1) by adaptive Gauss–Legendre quadrature and its error estimate; the relative error (L − L_table) / L of a chord table (a polyline of {{chords}} chords per segment), and the largest |A(u(s)) − s| / L over {{checks}} evenly spaced s by each inversion of u = A⁻¹(s).",
    errorHeaderStart: ["path", "L (adaptive GL)", "error estimate of L"],
    errorHeaderChord: "chord table, {{n}}/segment: (L − L_n) / L",
    errorHeaderInversion: "max |A(u(s)) − s| / L, {{mode}}",
    /** A student's motion scene. */
    sceneCaption:
      "{{title}}: the path, the object's {{markers}} positions at equal time steps over {{duration}} s (blue dots) and the markers at equal steps of u (orange rings) the scene shows.",
    sceneSpeedCaption:
      "{{title}}: distance s(t), speed v(t) and acceleration a(t) of the scene's motion over {{duration}} s, from the motion computed by animlab ({{samples}} samples).",
    sceneGifCaption: "{{title}}: the motion animated, {{duration}} s at {{fps}} fps.",
  },
  /** A student's morph and FFD scenes. */
  scene: {
    morphLabel: "Your scene {{file}}",
    ffdGifCaption:
      "{{title}}: the scene's animation, {{end}} s at {{fps}} fps; the lattice moves and the mesh follows.",
  },
  /**
   * Texts core's drawings write in English (motionSceneDrawing's legend), keyed by the English:
   * core's drawing functions take no option for them, so the figures replace them in the display
   * list (English maps to itself).
   */
  coreTexts: {
    uniformMarkers: "equal steps of u (naive)",
    arcLengthMarkers: "the object at equal time steps (arc length)",
  },
  /** The progress line while the set is written. */
  progress: "writing {{out}}",
  /** The command's refusals and failures. */
  errors: {
    language: "--lang {{option}}: expected en or zh-CN",
    notDirectory: "--out {{out}}: exists and is not a directory",
    notEmpty: "--out {{out}}: the directory is not empty; pass --force to write the figures into it",
    interrupted: "interrupted ({{signal}}); nothing was written",
    failed: "figures: {{message}}",
    inTheWayFile: "--out {{out}}: {{file}} is in the way (not a file)",
    inTheWayDirectory: "--out {{out}}: {{directory}} is in the way (not a directory)",
    cannotWrite: "--out {{out}}: cannot write the figures: {{message}}",
    sceneClash:
      "--scene {{file}}: its figure {{name}} has the same name as one of {{other}}; rename the file",
    builtInExamples: "the built-in examples",
    examplesMissing: "cannot find the built-in examples (looked in {{candidates}})",
    exampleKind: "{{path}}: expected a {{kind}} scene, found {{found}}",
    frameCount: "{{name}}: {{frames}} frames, expected {{expected}}",
    otherScene: "--scene {{file}}",
  },
  index: {
    title: "animlab figures: the lab report's figures",
    intro:
      'Every figure, animation and table for the four computer-animation labs, made by <code>animlab figures</code> from the built-in example scenes. Pictures are SVG (vector) with a PNG beside each; animations are GIF. The same command writes the same files every time. The report skeleton is <a href="report.md">report.md</a>.',
    allFiles: "All files",
    discuss: "For the report, discuss:",
    figure: "Figure {{n}}.",
    table: "Table {{n}}. {{title}}.",
  },
};
