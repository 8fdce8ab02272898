import { cameraDirection } from "@animlab/core";
import type { CameraPlacement } from "./cameraPlacement.js";

/** A lattice's frame: origin X0 and axes S, T, U (core's Lattice has these). */
export interface LatticeBox {
  readonly origin: ArrayLike<number>;
  readonly s: ArrayLike<number>;
  readonly t: ArrayLike<number>;
  readonly u: ArrayLike<number>;
}

/** An FFD scene's camera (`display.camera`): degrees about y and above the x-z plane, distance in lattice diagonals. */
export interface FfdCameraView {
  readonly azimuth: number;
  readonly elevation: number;
  readonly distance: number;
}

/**
 * The FFD picture's camera for a lattice and a scene's `display.camera`, the same in the studio
 * and in `animlab render`: it looks at the lattice's centre c = X0 + (S + T + U) / 2 from
 *
 *   position = c + (distance · |S + T + U|) · d(azimuth, elevation),
 *
 * d being core's cameraDirection, with near and far planes at 1/100 and 100 times that
 * distance. This file uses core at run time, so it is not part of the `picture/index.ts` set
 * that `animlab render`'s page loads; the CLI computes the placement in Node and sends it.
 */
export function ffdCameraPlacement(lattice: LatticeBox, view: FfdCameraView): CameraPlacement {
  const { origin: o, s, t, u } = lattice;
  const diagonal = [0, 1, 2].map((a) => s[a]! + t[a]! + u[a]!);
  const target: [number, number, number] = [0, 1, 2].map((a) => o[a]! + diagonal[a]! * 0.5) as [
    number,
    number,
    number,
  ];
  const distance = view.distance * Math.hypot(diagonal[0]!, diagonal[1]!, diagonal[2]!);
  const d = cameraDirection(view.azimuth, view.elevation);
  const position: [number, number, number] = [0, 1, 2].map((a) => target[a]! + d[a]! * distance) as [
    number,
    number,
    number,
  ];
  return { target, position, near: distance / 100, far: distance * 100 };
}
