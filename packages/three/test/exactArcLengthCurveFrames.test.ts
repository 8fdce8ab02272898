import { ArcLengthParameterization, cardinalSpline } from "@animlab/core";
import { Curve, ExtrudeGeometry, Shape, Vector2, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { UNEVEN_3D } from "../../core/test/testCurves.js";
import { ExactArcLengthCurve } from "../src/index.js";

/**
 * The frames ExactArcLengthCurve gives three.js, checked on the three.js curve itself (core's
 * own frame tests check the double reflection in isolation): they are rotation-minimizing — the
 * normal turns only as much as the tangent makes it, with no twist about the tangent, where a
 * Frenet frame twists at the curve's torsion — and ExtrudeGeometry builds each cross-section from
 * exactly those frames at exactly equal arc lengths.
 */

const spline = cardinalSpline(UNEVEN_3D, { tension: 0.5, endpoints: "reflect" });
const L = new ArcLengthParameterization(spline).totalLength;

interface Frames {
  tangents: Vector3[];
  normals: Vector3[];
  binormals: Vector3[];
}

/**
 * The twist of frame i + 1 against frame i carried by the minimal rotation that takes tangent
 * t_i to t_{i+1} (rotation about t_i × t_{i+1} by the angle between them, Rodrigues' formula):
 * the signed angle, about t_{i+1}, from the carried normal to N_{i+1}. A rotation-minimizing
 * frame (Bishop 1975; Wang et al. 2008) has twist → 0 as the steps shrink (what remains is this
 * measure's own discretization error); a Frenet frame turns by ∫τ ds.
 */
function twists(frames: Frames): number[] {
  const out: number[] = [];
  const axis = new Vector3();
  const carried = new Vector3();
  const cross = new Vector3();
  for (let i = 0; i + 1 < frames.tangents.length; i++) {
    const t0 = frames.tangents[i]!;
    const t1 = frames.tangents[i + 1]!;
    axis.crossVectors(t0, t1);
    const sin = axis.length();
    const cos = t0.dot(t1);
    carried.copy(frames.normals[i]!);
    if (sin > 1e-15) carried.applyAxisAngle(axis.divideScalar(sin), Math.atan2(sin, cos));
    const n1 = frames.normals[i + 1]!;
    out.push(Math.atan2(cross.crossVectors(carried, n1).dot(t1), carried.dot(n1)));
  }
  return out;
}

/** The curve's Frenet normals (Q″ with its tangential part removed), for contrast. */
class FrenetOf extends Curve<Vector3> {
  constructor(private readonly inner: ExactArcLengthCurve) {
    super();
  }
  override getPoint(t: number, target = new Vector3()): Vector3 {
    return this.inner.getPoint(t, target);
  }
  frames(segments: number): Frames {
    const h = 1e-4;
    const tangents: Vector3[] = [];
    const normals: Vector3[] = [];
    const binormals: Vector3[] = [];
    for (let i = 0; i <= segments; i++) {
      const u = Math.min(Math.max(i / segments, h), 1 - h);
      const before = this.inner.getPointAt(u - h);
      const at = this.inner.getPointAt(u);
      const after = this.inner.getPointAt(u + h);
      const tangent = this.inner.getTangentAt(u);
      const curvature = after.add(before).sub(at.multiplyScalar(2));
      const normal = curvature.sub(tangent.clone().multiplyScalar(curvature.dot(tangent))).normalize();
      tangents.push(tangent);
      normals.push(normal);
      binormals.push(new Vector3().crossVectors(tangent, normal));
    }
    return { tangents, normals, binormals };
  }
}

const total = (values: number[]) => values.reduce((sum, value) => sum + Math.abs(value), 0);

describe("ExactArcLengthCurve's frames in three.js", () => {
  const curve = new ExactArcLengthCurve(spline);

  it("are orthonormal, right-handed, and tangent to the curve", () => {
    const frames = curve.computeFrenetFrames(200, false);
    for (let i = 0; i <= 200; i++) {
      const t = frames.tangents[i]!;
      const n = frames.normals[i]!;
      const b = frames.binormals[i]!;
      expect(t.distanceTo(curve.getTangentAt(i / 200))).toBeLessThan(1e-12);
      expect(Math.abs(n.length() - 1)).toBeLessThan(1e-12);
      expect(Math.abs(n.dot(t))).toBeLessThan(1e-12);
      expect(b.distanceTo(new Vector3().crossVectors(t, n))).toBeLessThan(1e-12);
    }
  });

  it("are rotation-minimizing: their twist about the tangent vanishes with the step, where Frenet frames turn by the torsion", () => {
    // A spline through 17 points of the helix (cos θ, sin θ, 0.3 θ), θ = kπ/4: nearly constant
    // torsion τ = c / (r² + c²) = 0.3 / 1.09, so a Frenet frame turns by about τ·L ≈ 3.6 rad.
    const helixPoints = Array.from({ length: 17 }, (_, k) => {
      const angle = (k * Math.PI) / 4;
      return [Math.cos(angle), Math.sin(angle), 0.3 * angle] as [number, number, number];
    });
    const helix = new ExactArcLengthCurve(
      cardinalSpline(helixPoints, { tension: 0.5, endpoints: "reflect" }),
    );
    const coarse = total(twists(helix.computeFrenetFrames(100, false)));
    const fine = total(twists(helix.computeFrenetFrames(200, false)));
    // Measured 0.0161 and 0.0046: the residue is the discrete transport's own O(h²) error, so
    // halving the step divides it by about 3.5 (a frame with real twist would not shrink at all).
    expect(coarse).toBeLessThan(0.02);
    expect(fine).toBeLessThan(coarse / 3);
    const frenet = total(twists(new FrenetOf(helix).frames(200)));
    const torsion = 0.3 / (1 + 0.3 * 0.3);
    expect(frenet).toBeGreaterThan(0.8 * torsion * helix.getLength());
    expect(frenet).toBeGreaterThan(500 * fine);
  });

  it("ExtrudeGeometry builds every cross-section from them, at equal arc lengths", () => {
    const corners = [
      new Vector2(-0.1, -0.05),
      new Vector2(0.1, -0.05),
      new Vector2(0.1, 0.05),
      new Vector2(-0.1, 0.05),
    ];
    const steps = 60;
    const extrusion = new ExtrudeGeometry(new Shape(corners), {
      steps,
      bevelEnabled: false,
      extrudePath: curve,
    });
    const position = extrusion.getAttribute("position");
    const vertices: Vector3[] = [];
    for (let i = 0; i < position.count; i++) vertices.push(new Vector3().fromBufferAttribute(position, i));
    const frames = curve.computeFrenetFrames(steps, false);
    const nearest = (target: Vector3) => Math.min(...vertices.map((vertex) => vertex.distanceTo(target)));
    let sectionsChecked = 0;
    for (let s = 0; s <= steps; s++) {
      // three.js places shape vertex (x, y) of section s at P(s/steps) + x·N_s + y·B_s
      // (ExtrudeGeometry, extrudePath branch); P at equal arc lengths is getSpacedPoints'.
      const centre = curve.getPointAt(s / steps);
      for (const corner of corners) {
        const expected = centre
          .clone()
          .addScaledVector(frames.normals[s]!, corner.x)
          .addScaledVector(frames.binormals[s]!, corner.y);
        expect(nearest(expected)).toBeLessThan(1e-6 * L);
      }
      sectionsChecked++;
    }
    expect(sectionsChecked).toBe(steps + 1);
    // Nothing else: 4 walls × steps × 2 triangles, and the two caps of 2 triangles each.
    expect(position.count).toBe((4 * steps * 2 + 2 * 2) * 3);
    extrusion.dispose();
  });
});
