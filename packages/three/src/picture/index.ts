// The FFD picture that the studio's FFD view and `animlab render`'s headless page both draw.
// Every module here imports only three.js at run time (types from core are erased): the CLI's
// page loads this set with no core and no Node (test/picture.test.ts checks it). The camera's
// placement, which uses core, is ffdCameraPlacement.ts, exported from the package's index.
export { applyCameraPlacement, type CameraPlacement, FFD_FOV_DEGREES } from "./cameraPlacement.js";
export {
  CONTROL_POINT_COLORS,
  CONTROL_POINT_RADIUS,
  CONTROL_POINT_SCALE,
  type ControlPointState,
  controlPointRadius,
  controlPointState,
} from "./controlPointLook.js";
export { FfdPicture } from "./ffdPicture.js";
export { type ControlPointColors, FfdLatticeObject, LATTICE_RENDER_ORDER } from "./latticeObject.js";
export { createFfdLights, FFD_LIGHTS } from "./lights.js";
export {
  createControlPointMaterial,
  createFfdMeshMaterial,
  createLatticeEdgeMaterial,
  FOLD_OVER_COLOR,
  fillVertexColors,
} from "./materials.js";
