// @animlab/three: animlab's exact math in three.js's own types.
export { ExactArcLengthCurve } from "./exactArcLengthCurve.js";
export { FfdGpuDeformer, type FfdGpuDeformerOptions, patchVertexShader } from "./ffdGpuDeformer.js";
export { FfdLatticeHelper, type FfdLatticeHelperOptions } from "./ffdLatticeHelper.js";
export { FfdModifier, type FfdModifierOptions } from "./ffdModifier.js";
export {
  FFD_ATTRIBUTES,
  FFD_GLSL_MAX_DEGREE,
  FFD_UNIFORMS,
  type FfdGlslShape,
  ffdGlsl,
  ffdGlslKey,
} from "./gpu/ffdGlsl.js";
export * from "./meshes/index.js";
export { MorphLineGeometry } from "./morphLineGeometry.js";
export { MorphShapeGeometry } from "./morphShapeGeometry.js";
export { type FfdCameraView, ffdCameraPlacement, type LatticeBox } from "./picture/ffdCameraPlacement.js";
export * from "./picture/index.js";
