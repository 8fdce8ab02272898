import type { Morph } from "@animlab/core";
import { BufferAttribute, BufferGeometry, ShapeUtils, Vector2 } from "three";
import { writeOutline } from "./morphLineGeometry.js";

/**
 * The in-between of a closed core Morph as a filled three.js shape: setTime(t) writes the
 * outline of morph.frameAt(t) into the positions (z = 0, or `z`) and fills it with the
 * triangles three's own ShapeGeometry would make of that outline (ShapeUtils.triangulateShape,
 * earcut, on the outline turned clockwise as ShapeGeometry turns it), re-triangulated every
 * frame because a triangulation of one in-between can fold over in the next. Normals (0, 0, 1)
 * and world uvs (x, y) as ShapeGeometry's. Unlike ShapeGeometry, vertex i is point i of the
 * morph at every time (a clockwise outline is not reversed: its triangles' corners are
 * renumbered instead), so the vertices keep their identity through the animation.
 */
export class MorphShapeGeometry extends BufferGeometry {
  override readonly type: string = "MorphShapeGeometry";
  readonly morph: Morph;
  readonly z: number;
  /** The in-between's points of the last setTime, flat [x0, y0, ...], as core computed them. */
  points: Float64Array;
  time: number;
  private contour: Vector2[] = [];

  constructor(morph: Morph, time = morph.times[0]!, options: { z?: number } = {}) {
    super();
    if (!morph.closed)
      throw new TypeError(
        "MorphShapeGeometry needs a closed morph (an open outline has no inside); use MorphLineGeometry",
      );
    this.morph = morph;
    this.z = options.z ?? 0;
    this.points = new Float64Array(morph.method === "feature-spline" ? 0 : 2 * morph.pointCount);
    this.time = time;
    this.setTime(time);
  }

  /** Shows the in-between at `time`: positions, normals, uvs and a new triangulation. */
  setTime(time: number): this {
    this.time = time;
    this.points =
      this.morph.method === "feature-spline"
        ? this.morph.frameAt(time).points
        : this.morph.frameAt(time, this.points).points;
    const points = this.points;
    const count = points.length / 2;
    const position = writeOutline(this, points, this.z);
    let normal = this.getAttribute("normal") as BufferAttribute | undefined;
    let uv = this.getAttribute("uv") as BufferAttribute | undefined;
    if (!normal || normal.count !== count) {
      normal = new BufferAttribute(new Float32Array(3 * count), 3);
      for (let i = 0; i < count; i++) normal.setXYZ(i, 0, 0, 1);
      this.setAttribute("normal", normal);
      uv = new BufferAttribute(new Float32Array(2 * count), 2);
      this.setAttribute("uv", uv);
    }
    const uvs = uv!.array as Float32Array;
    const xyz = position.array as Float32Array;
    for (let i = 0; i < count; i++) {
      uvs[2 * i] = xyz[3 * i]!;
      uvs[2 * i + 1] = xyz[3 * i + 1]!;
    }
    uv!.needsUpdate = true;
    if (this.contour.length !== count) this.contour = Array.from({ length: count }, () => new Vector2());
    for (let i = 0; i < count; i++) this.contour[i]!.set(points[2 * i]!, points[2 * i + 1]!);
    // ShapeGeometry's order: the outline clockwise (reversed when it is counter-clockwise).
    const reversed = !ShapeUtils.isClockWise(this.contour);
    const ordered = reversed ? this.contour.slice().reverse() : this.contour.slice();
    const faces = ShapeUtils.triangulateShape(ordered, []);
    const corners = new Uint32Array(3 * faces.length);
    for (let f = 0; f < faces.length; f++) {
      for (let c = 0; c < 3; c++) {
        const i = faces[f]![c]!;
        corners[3 * f + c] = reversed ? count - 1 - i : i;
      }
    }
    const index = this.getIndex();
    if (index && index.count === corners.length) {
      (index.array as Uint32Array).set(corners);
      index.needsUpdate = true;
    } else this.setIndex(new BufferAttribute(corners, 1));
    return this;
  }
}
