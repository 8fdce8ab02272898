import type { Morph } from "@animlab/core";
import { BufferAttribute, BufferGeometry } from "three";

/**
 * The in-between of a core Morph as the vertices of a three.js line: setTime(t) writes the
 * outline of morph.frameAt(t) as (x, y, z) into the position attribute (float32; the exact
 * double-precision points stay in `points`). Draw it with THREE.LineLoop for a closed morph
 * (the loop joins the last point to the first) and THREE.Line for an open one. Vertex i is
 * point i of the morph at every time, so per-vertex attributes the caller adds stay attached.
 * For every method but feature-spline a frame allocates nothing.
 */
export class MorphLineGeometry extends BufferGeometry {
  override readonly type: string = "MorphLineGeometry";
  readonly morph: Morph;
  /** The plane the outline is drawn in. */
  readonly z: number;
  /** The in-between's points of the last setTime, flat [x0, y0, x1, y1, ...], as core computed them. */
  points: Float64Array;
  /** Time of the outline shown, in seconds (clamped by core to the keyframe times). */
  time: number;

  constructor(morph: Morph, time = morph.times[0]!, options: { z?: number } = {}) {
    super();
    this.morph = morph;
    this.z = options.z ?? 0;
    this.points = new Float64Array(morph.method === "feature-spline" ? 0 : 2 * morph.pointCount);
    this.time = time;
    this.setTime(time);
  }

  /** Shows the in-between at `time`; the bounding box and sphere are cleared for three to recompute. */
  setTime(time: number): this {
    this.time = time;
    this.points =
      this.morph.method === "feature-spline"
        ? this.morph.frameAt(time).points
        : this.morph.frameAt(time, this.points).points;
    writeOutline(this, this.points, this.z);
    return this;
  }
}

/**
 * Writes a flat [x, y, ...] outline into the geometry's position attribute as (x, y, z), making
 * a new attribute when the point count changed; clears the bounds.
 */
export function writeOutline(geometry: BufferGeometry, points: Float64Array, z: number): BufferAttribute {
  const count = points.length / 2;
  let position = geometry.getAttribute("position") as BufferAttribute | undefined;
  if (!position || position.count !== count) {
    position = new BufferAttribute(new Float32Array(3 * count), 3);
    geometry.setAttribute("position", position);
  }
  const array = position.array as Float32Array;
  for (let i = 0; i < count; i++) {
    array[3 * i] = points[2 * i]!;
    array[3 * i + 1] = points[2 * i + 1]!;
    array[3 * i + 2] = z;
  }
  position.needsUpdate = true;
  geometry.boundingBox = null;
  geometry.boundingSphere = null;
  return position;
}
