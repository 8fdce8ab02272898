import type { PerspectiveCamera } from "three";

/** The FFD picture's vertical field of view (degrees), in the studio and in `animlab render`. */
export const FFD_FOV_DEGREES = 40;

/**
 * Where a camera is and what it looks at (world coordinates), with its clipping planes: plain
 * numbers, so `animlab render` computes it in Node and sends it to its page as JSON.
 */
export interface CameraPlacement {
  /** The point looked at (the orbit's centre). */
  target: [number, number, number];
  /** The camera's position. */
  position: [number, number, number];
  /** The near clipping plane's distance from the camera. */
  near: number;
  /** The far clipping plane's distance from the camera. */
  far: number;
}

/**
 * Puts `camera` where `placement` says, looking at its target with y up, at the FFD picture's
 * field of view ({@link FFD_FOV_DEGREES}) and, if given, aspect ratio `aspect` (width / height);
 * the projection and world matrices are brought up to date.
 */
export function applyCameraPlacement(
  camera: PerspectiveCamera,
  placement: CameraPlacement,
  aspect?: number,
): void {
  camera.fov = FFD_FOV_DEGREES;
  if (aspect !== undefined) camera.aspect = aspect;
  camera.near = placement.near;
  camera.far = placement.far;
  camera.position.set(...placement.position);
  camera.up.set(0, 1, 0);
  camera.lookAt(...placement.target);
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld();
}
