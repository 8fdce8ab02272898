/**
 * The direction from the point a camera looks at to the camera, for a camera `azimuth` degrees
 * about the y (up) axis and `elevation` degrees above the x-z plane. With θ = azimuth and
 * φ = elevation in radians it is the unit vector
 *
 *   d(θ, φ) = (cos φ sin θ, sin φ, cos φ cos θ),
 *
 * so azimuth 0, elevation 0 looks down −z from +z, azimuth 90° from +x, elevation 90° from above.
 * It is the viewing direction of core's OrthographicView (render/viewTransform.ts: the screen
 * axes right = (cos θ, 0, −sin θ) and up = (−sin φ sin θ, cos φ, −sin φ cos θ) are orthogonal
 * to it), and the studio's and the CLI's three.js cameras sit at target + distance · d
 * (@animlab/three's ffdCameraPlacement). Writes into `out` (a new triple by default) and returns it.
 */
export function cameraDirection(
  azimuth: number,
  elevation: number,
  out: [number, number, number] = [0, 0, 0],
): [number, number, number] {
  const theta = (azimuth * Math.PI) / 180;
  const phi = (elevation * Math.PI) / 180;
  out[0] = Math.cos(phi) * Math.sin(theta);
  out[1] = Math.sin(phi);
  out[2] = Math.cos(phi) * Math.cos(theta);
  return out;
}
