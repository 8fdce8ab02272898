// @animlab/three: animlab's exact math in three.js's own types.
export { ExactArcLengthCurve } from "./exactArcLengthCurve.js";
