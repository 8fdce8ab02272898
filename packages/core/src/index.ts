/**
 * @animlab/core: exact animation math and the animlab scene model.
 * Pure TypeScript: no DOM, no Node built-ins, no three.js.
 */

export { type AnimatedSvg, animatedSceneSvg, animatedSvgSettings } from "./animation/animatedSvg.js";
export { morphAnimation, morphAnimationSettings } from "./animation/morphAnimation.js";
export { motionAnimation, motionAnimationSettings } from "./animation/motionAnimation.js";
export {
  type ArcLengthOptions,
  ArcLengthParameterization,
  type CurveLocation,
  INVERSION_MODES,
  type InversionMode,
  type OutOfRangePolicy,
} from "./arclength/arcLengthParameterization.js";
export { arcLengthSamples } from "./arclength/arcLengthSamples.js";
export { chordTableLength } from "./arclength/chordTableLength.js";
export { GAUSS_LEGENDRE_8, gaussLegendreRule, type QuadratureRule } from "./arclength/gaussLegendre.js";
export { type IntegralEstimate, integrateSpeed } from "./arclength/integrateSpeed.js";
export {
  type InversionStep,
  type InversionStepKind,
  type InversionTrace,
  traceInversion,
} from "./arclength/inversionTrace.js";
export {
  invertByBisection,
  invertByNewton,
  MAX_INVERSION_ITERATIONS,
  type SegmentArcLength,
} from "./arclength/invertArcLength.js";
export {
  buildSceneMorph,
  DEFAULT_KEY_STROKE_WIDTH,
  morphFrameTimes,
  type SceneMorphStyle,
} from "./build/morphBuild.js";
export {
  effectiveFeatureCount,
  type FeatureSplineProblem,
  featureSplineError,
  featureSplineProblem,
  requireFeatureSplineFeatures,
} from "./build/morphFeatureSpline.js";
export {
  buildSceneMotion,
  controlPointLength,
  pathKeyLengths,
  type SceneMotion,
  speedProfileFunction,
} from "./build/motionBuild.js";
export { buildPathCurve } from "./build/pathCurve.js";
export { type FfdSampleFrame, type FfdSampleResult, sampleFfdScene } from "./build/sampleFfd.js";
export { type MorphSampleFrame, type MorphSampleResult, sampleMorphScene } from "./build/sampleMorph.js";
export {
  type MotionFrameSample,
  type MotionSampleResult,
  sampleMotionScene,
  uniformParameterPositions,
} from "./build/sampleMotion.js";
export {
  type PathSample,
  type PathSegmentSample,
  samplePathScene,
  samplePathSegment,
} from "./build/samplePath.js";
export { type PathQueries, type PathQueryPoint, samplePathQueries } from "./build/samplePathQueries.js";
export { sampleScene } from "./build/sampleScene.js";
export * from "./check/index.js";
export {
  formatHexColor,
  mixColorsOklab,
  type Oklab,
  oklabToSrgb,
  parseHexColor,
  type Rgba,
  srgbToOklab,
} from "./color/oklab.js";
export { type CardinalOptions, cardinalSpline } from "./curves/cardinal.js";
export { cardinalMatrix, cardinalTensionFromTau, tauFromCardinalTension } from "./curves/cardinalMatrix.js";
export { type CatmullRomOptions, catmullRomSpline } from "./curves/catmullRom.js";
export { type ClosestPoint, closestPointOnCurve } from "./curves/closestPoint.js";
export { type ControlTangents, controlTangents } from "./curves/controlTangents.js";
export type { SplineOptions } from "./curves/curveOptions.js";
export {
  ENDPOINT_MODES,
  type EndpointMode,
  segmentControlPoints,
  segmentCountFor,
} from "./curves/endpoints.js";
export { hermiteToPowerForm } from "./curves/hermite.js";
export {
  type KochanekBartelsKey,
  type KochanekBartelsOptions,
  kochanekBartelsSpline,
} from "./curves/kochanekBartels.js";
export { curveWithoutPhantoms, type PhantomPoints, phantomPoints } from "./curves/phantomPoints.js";
export { PiecewiseCubic } from "./curves/piecewiseCubic.js";
export { MAX_GRAIN, MAX_SAMPLES, sampleCount, sampleCurve, tessellateCurve } from "./curves/sampling.js";
export { tangentHandles } from "./curves/tangentHandles.js";
export { AnimlabInputError, describeValue } from "./errors.js";
export {
  type BasisKind,
  basisAbscissae,
  basisDerivatives,
  basisWeights,
  bernsteinDerivatives,
  bernsteinWeights,
  bsplineWeights,
} from "./ffd/basis.js";
export { deformerAmountAt, keyedAmountAt } from "./ffd/deformerAmount.js";
export { controlPointsBeforeDeformers, deformerProgress, deformersAt } from "./ffd/deformerInverse.js";
export { applyDeformer, type DeformerKind, type DeformerSpec, type LatticeAxis } from "./ffd/deformers.js";
export type {
  AnimatedDeformerSpec,
  DeformerKeySpec,
  FfdAnimationOptions,
  FfdAnimationSpec,
  FfdLatticeOptions,
  LatticeKeyframeSpec,
  Triple,
} from "./ffd/ffdAnimationSpec.js";
export {
  type FfdBinding,
  type FfdOptions,
  FreeFormDeformation,
  type OutsidePolicy,
} from "./ffd/freeFormDeformation.js";
export {
  controlIndex,
  controlPointCount,
  fitLattice,
  initialControlPoints,
  type Lattice,
  type LocalFrame,
  localCoordinates,
  localFrame,
  type Vec3,
  validateLattice,
} from "./ffd/lattice.js";
export { LatticeAnimation } from "./ffd/latticeAnimation.js";
export { latticeEdges } from "./ffd/latticeEdges.js";
export {
  applyMat3,
  determinantMat3,
  frameLinearMap,
  IDENTITY_MAT3,
  type LatticeFrame,
  latticeFrameCentre,
  type Mat3,
  multiplyMat3,
  pointsCentre,
  rotationMat3,
  scaleMat3,
  shearMat3,
  transformAbout,
  transformLatticeFrame,
  transformPointsAbout,
} from "./ffd/latticeFrameTransform.js";
export { vertexNormals } from "./ffd/meshNormals.js";
export { emptyBounds, growBounds } from "./ffd/positionBounds.js";
export { cylinderMesh, planeMesh, type TriangleMesh } from "./ffd/proceduralMeshes.js";
export { angleAbout, rotateAbout, rotationMinimizingNormals } from "./frames/rotationMinimizingFrames.js";
export { type Affine2D, applyAffine, composeAffine, IDENTITY_AFFINE } from "./geometry/affine2d.js";
export {
  bezierPointAt,
  bezierSubdivisions,
  type FlatSubpath,
  type FlattenOptions,
  flattenPathSegments,
} from "./geometry/flattenBezier.js";
export { type NearestEdge, nearestEdge } from "./geometry/nearestEdge.js";
export {
  type Dimension,
  type PointList,
  type PointsInput,
  toNestedArrays,
  toPointList,
} from "./geometry/pointList.js";
export { type SimplifyOptions, simplifyPolyline } from "./geometry/simplifyPolyline.js";
export { arcToCubics } from "./geometry/svgArc.js";
export {
  type PathCommand,
  type PathSegment,
  parseSvgPathData,
  pathControlBounds,
  transformPathSegments,
} from "./geometry/svgPathData.js";
export { parseSvgTransform } from "./geometry/svgTransform.js";
export { type WeldedVertices, weldVertices } from "./geometry/weldVertices.js";
export {
  type CourseTerm,
  type CourseTermKey,
  courseTerm,
  courseTerms,
  type Language,
} from "./glossary/courseTerms.js";
export type { Anchor } from "./morph/anchor.js";
export {
  bestCyclicAlignment,
  type CyclicAlignment,
  type Outline,
  resampleOutline,
} from "./morph/correspondence.js";
export { cyclicCorrelation, fftInPlace } from "./morph/fft.js";
export {
  type InterpolatePathsOptions,
  interpolatePaths,
  type PathMorphOutline,
  type PathShape,
  pathMorph,
  pathMorphData,
  pathMorphPoints,
} from "./morph/interpolatePaths.js";
export {
  Morph,
  type MorphFrame,
  type MorphKeyframeInput,
  type MorphMethodName,
  type MorphOptions,
} from "./morph/morph.js";
export { type MorphStyle, MorphStyleTrack } from "./morph/morphStyle.js";
export { edgePolar, perimeter, signedArea, vertexCentroid, wrapAngle } from "./morph/polygon.js";
export { type MorphQuality, morphQuality } from "./morph/quality.js";
export { meanRotation } from "./morph/rotationRule.js";
export { countSelfIntersections } from "./morph/selfIntersections.js";
export {
  type KeyInterpolation,
  keyedDistanceTime,
  keySpeed,
  keySpeedIntervals,
  keysWithKeySpeed,
} from "./motion/keySpeed.js";
export {
  Motion,
  type MotionKinematics,
  type MotionOptions,
  type MotionSample,
  STANDARD_GRAVITY,
} from "./motion/motion.js";
export { MAX_SERIES_SAMPLES, type SpeedSeries, speedSeries } from "./motion/speedSeries.js";
export { VelocityCurve } from "./motion/velocityCurve.js";
export { cameraDirection } from "./render/cameraDirection.js";
export type { CircleShape, Drawing, PolylineShape, Shape, ShapeRole, TextShape } from "./render/drawing.js";
export {
  type FfdDrawing,
  type FfdDrawingInput,
  ffdDrawing,
  ffdFitView,
  meshWireTrails,
} from "./render/ffdDrawing.js";
export {
  type GridLines,
  type GridRange,
  gridLines,
  niceStepAtLeast,
  snapToGrid,
} from "./render/gridLines.js";
export { type MorphDrawing, type MorphDrawingOptions, morphSceneDrawing } from "./render/morphDrawing.js";
export {
  ARC_LENGTH_MARKER_COLOR,
  type MotionDrawingOptions,
  motionSceneDrawing,
  OBJECT_COLOR,
  UNIFORM_MARKER_COLOR,
} from "./render/motionDrawing.js";
export {
  CONTROL_POINT_COLOR,
  GUIDE_COLOR,
  HIGHLIGHT_COLOR,
  SAMPLE_COLOR,
  SELECTED_POINT_FILL,
  SERIES_COLORS,
  seriesColor,
  TANGENT_COLOR,
} from "./render/palette.js";
export {
  type PathDrawing,
  type PathDrawingOptions,
  pathSceneCurves,
  pathSceneDrawing,
} from "./render/pathDrawing.js";
export { PathDrawingBuilder } from "./render/pathDrawingBuilder.js";
export { pinchView, type ViewPoint } from "./render/pinchView.js";
export {
  type AxisRange,
  axisTicks,
  niceRange,
  niceStep,
  PLOT_MARGIN,
  type PlotDrawing,
  type PlotLayout,
  type PlotMargin,
  type PlotRect,
  type PlotSeries,
  type PlotSpec,
  type PlotStyle,
  plotDrawing,
  plotShapes,
  tickLabel,
} from "./render/plotDrawing.js";
export { type PlotFrame, plotDataX, plotDataY, plotPixelX, plotPixelY } from "./render/plotFrame.js";
export { sceneDrawing } from "./render/sceneDrawing.js";
export {
  drawingToSvg,
  escapeXml,
  SVG_FONT_FAMILY,
  type SvgElementSpec,
  shapeSvgSpec,
  shapeToSvg,
  svgNumber,
  svgPoints,
} from "./render/svg.js";
export {
  fitView,
  type OrthographicView,
  projectPoints,
  toScene,
  toView,
  toViewFlat,
  type ViewTransform,
} from "./render/viewTransform.js";
export {
  type MigrationResult,
  migrateSceneDocument,
  migrateV1ToV2,
  OLDEST_SCENE_FORMAT_VERSION,
  SCENE_MIGRATIONS,
  type SceneDocument,
  type SceneMigration,
  SceneMigrationError,
} from "./scene/migrations.js";
export {
  formatIssue,
  formatJsonPath,
  parseScene,
  parseSceneOfKind,
  parseSceneText,
  type SceneIssue,
  SceneValidationError,
  validateScene,
} from "./scene/parseScene.js";
export {
  type CurveSpec,
  type FfdMeshSpec,
  type FfdScene,
  MAX_COORDINATE,
  MAX_MORPH_STEPS,
  MAX_MORPH_STROKE_WIDTH,
  MIN_KEYFRAME_GAP,
  type MorphDisplay,
  type MorphScene,
  type MorphShapeSpec,
  type MorphSpec,
  type MotionDisplay,
  type MotionScene,
  type MotionSpec,
  type PathDisplay,
  type PathScene,
  type PathSpec,
  SCENE_FORMAT_VERSION,
  type Scene,
  type SceneInput,
  type SpeedProfileSpec,
  sceneJsonSchema,
  sceneSchema,
} from "./scene/schema.js";
export { cubicBezierEase, EASE_NAMES, type EaseName, easeByName } from "./timing/cubicBezierEase.js";
export type { DistanceTimeFunction, DistanceTimeKey } from "./timing/distanceTime.js";
export { easeCurve } from "./timing/easeCurves.js";
export { KeyedLengthTime, type LengthKey, type LengthTimeFunction } from "./timing/keyedLengthTime.js";
export { MonotoneDistanceTime, pchipSlopes } from "./timing/monotoneDistanceTime.js";
export {
  accelerateCruiseDecelerate,
  constantSpeed,
  cruiseSpeed,
  sineEase,
  sineEaseWithCruise,
  sineInOut,
} from "./timing/profiles.js";
