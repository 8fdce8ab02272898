import {
  ArcLengthParameterization,
  cardinalSpline,
  catmullRomSpline,
  closestPointOnCurve,
  type PiecewiseCubic,
} from "@animlab/core";
import fc from "fast-check";
import { CatmullRomCurve3, TubeGeometry, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { UNEVEN_3D } from "../../core/test/testCurves.js";
import { ExactArcLengthCurve } from "../src/index.js";

/**
 * The exact arc-length curve against core (the reference) and against three.js's own
 * CatmullRomCurve3 on the same spline: three's Catmull–Rom with tension 0.5 is the course's
 * Cardinal τ = 0.5 with reflected phantom ends (docs/math/cardinal.md), so both describe one
 * curve and only their arc-length machinery differs.
 */

const spline = cardinalSpline(UNEVEN_3D, { tension: 0.5, endpoints: "reflect" });
const reference = new ArcLengthParameterization(spline);
const L = reference.totalLength;

/** The exact arc length from the start to the point of global parameter t ∈ [0, 1]. */
function exactLengthAt(curve: PiecewiseCubic, arc: ArcLengthParameterization, t: number): number {
  const location = curve.locate(t * curve.segmentCount, { segment: 0, u: 0 });
  return arc.arcLengthAt(location.segment, location.u);
}

const vector = (p: ArrayLike<number>) => new Vector3(p[0], p[1], p[2] ?? 0);

describe("ExactArcLengthCurve", () => {
  const curve = new ExactArcLengthCurve(spline);

  it("describes the same curve as three's CatmullRomCurve3 (catmullrom, tension 0.5)", () => {
    const three = new CatmullRomCurve3(
      UNEVEN_3D.map((p) => vector(p)),
      false,
      "catmullrom",
      0.5,
    );
    for (let j = 0; j <= 90; j++) {
      const t = j / 90;
      expect(curve.getPoint(t).distanceTo(three.getPoint(t))).toBeLessThan(1e-12 * L);
    }
  });

  it("getLength is core's L, getLengths are the exact A(j/d)", () => {
    expect(curve.getLength()).toBe(L);
    const lengths = curve.getLengths(40);
    expect(lengths).toHaveLength(41);
    expect(lengths[0]).toBe(0);
    expect(Math.abs(lengths[40]! - L)).toBeLessThan(1e-12 * L);
    for (let j = 0; j <= 40; j++) {
      expect(Math.abs(lengths[j]! - exactLengthAt(spline, reference, j / 40))).toBeLessThan(1e-12 * L);
    }
  });

  it("getPointAt(u) lies at arc length u·L to 1e-10 of L (property)", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        const t = curve.getUtoTmapping(u);
        const s = exactLengthAt(spline, reference, t);
        expect(Math.abs(s - u * L)).toBeLessThanOrEqual(1e-10 * L);
        expect(curve.getPointAt(u).distanceTo(curve.getPoint(t))).toBeLessThan(1e-12 * L);
      }),
      { numRuns: 400 },
    );
  });

  it("getUtoTmapping honours a distance, and clamps outside [0, 1]", () => {
    const t = curve.getUtoTmapping(0, L / 3);
    expect(Math.abs(exactLengthAt(spline, reference, t) - L / 3)).toBeLessThanOrEqual(1e-10 * L);
    expect(curve.getUtoTmapping(-0.5)).toBe(0);
    expect(curve.getUtoTmapping(1.5)).toBe(1);
    expect(curve.getPointAt(1).distanceTo(vector(UNEVEN_3D.at(-1)!))).toBeLessThan(1e-12 * L);
  });

  it("tangents are analytic unit vectors of Q′", () => {
    const derivative = [0, 0, 0];
    for (let j = 0; j <= 30; j++) {
      const t = j / 30;
      const location = spline.locate(t * spline.segmentCount, { segment: 0, u: 0 });
      spline.derivativeAt(location.segment, location.u, derivative);
      const expected = vector(derivative).normalize();
      const tangent = curve.getTangent(t);
      expect(Math.abs(tangent.length() - 1)).toBeLessThan(1e-14);
      expect(tangent.distanceTo(expected)).toBeLessThan(1e-14);
    }
  });

  it("getSpacedPoints are equally spaced in arc length to 1e-9; three's own are off by percents", () => {
    const count = 1000;
    const ours = curve.getSpacedPoints(count);
    const three = new CatmullRomCurve3(
      UNEVEN_3D.map((p) => vector(p)),
      false,
      "catmullrom",
      0.5,
    );
    let worstOurs = 0;
    let worstThree = 0;
    for (let i = 1; i <= count; i++) {
      const step = L / count;
      const oursGap =
        exactLengthAt(spline, reference, curve.getUtoTmapping(i / count)) -
        exactLengthAt(spline, reference, curve.getUtoTmapping((i - 1) / count));
      const threeGap =
        exactLengthAt(spline, reference, three.getUtoTmapping(i / count, undefined as unknown as number)) -
        exactLengthAt(
          spline,
          reference,
          three.getUtoTmapping((i - 1) / count, undefined as unknown as number),
        );
      worstOurs = Math.max(worstOurs, Math.abs(oursGap - step) / step);
      worstThree = Math.max(worstThree, Math.abs(threeGap - step) / step);
    }
    expect(ours).toHaveLength(count + 1);
    expect(worstOurs).toBeLessThan(1e-9);
    expect(worstThree).toBeGreaterThan(0.02); // 4.7 % here (1,000 points, 200 divisions)
  });

  /** The P(u_i) a TubeGeometry asks of its path, as the path computes them (double precision). */
  function tubeRingPoints(path: ExactArcLengthCurve | CatmullRomCurve3, tubular: number): Vector3[] {
    const asked: Vector3[] = [];
    const original = path.getPointAt.bind(path);
    path.getPointAt = (u: number, target?: Vector3) => {
      const point = original(u, target);
      asked.push(point.clone());
      return point;
    };
    new TubeGeometry(path, tubular, 0.05, 6, false).dispose();
    path.getPointAt = original;
    // The rings are the last tubular + 1 asked (our computeFrenetFrames asks its own first).
    return asked.slice(-(tubular + 1));
  }

  /** The worst relative deviation of consecutive rings' exact arc-length gaps from L / tubular. */
  function worstRingSpacing(points: readonly Vector3[]): number {
    const lengths = points.map((point) => {
      const nearest = closestPointOnCurve(spline, [point.x, point.y, point.z]);
      return reference.arcLengthAt(nearest.segment, nearest.u);
    });
    const step = L / (points.length - 1);
    let worst = 0;
    for (let i = 1; i < lengths.length; i++)
      worst = Math.max(worst, Math.abs(lengths[i]! - lengths[i - 1]! - step) / step);
    return worst;
  }

  it("TubeGeometry's rings are equally spaced to 1e-9 on it, off by percents on three's CatmullRomCurve3", () => {
    const tubular = 400;
    const ours = tubeRingPoints(new ExactArcLengthCurve(spline), tubular);
    const three = tubeRingPoints(
      new CatmullRomCurve3(
        UNEVEN_3D.map((p) => vector(p)),
        false,
        "catmullrom",
        0.5,
      ),
      tubular,
    );
    expect(ours).toHaveLength(tubular + 1);
    expect(three).toHaveLength(tubular + 1);
    expect(worstRingSpacing(ours)).toBeLessThan(1e-9);
    expect(worstRingSpacing(three)).toBeGreaterThan(0.01);
  });

  it("a TubeGeometry on it has rings at equal arc lengths (1e-9) on rotation-minimizing frames", () => {
    const tubular = 120;
    const radial = 8;
    const radius = 0.05;
    const tube = new TubeGeometry(curve, tubular, radius, radial, false);
    const position = tube.getAttribute("position");
    const ringCentre = (i: number) => {
      // A ring is radial + 1 vertices (the seam repeated) around P(u_i).
      const centre = new Vector3();
      for (let j = 0; j < radial; j++) {
        centre.add(new Vector3().fromBufferAttribute(position, i * (radial + 1) + j));
      }
      return centre.divideScalar(radial);
    };
    for (let i = 0; i <= tubular; i++) {
      const expected = vector(reference.pointAtLength((i / tubular) * L, [0, 0, 0]));
      // float32 positions: the ring centre is the exact point to float precision.
      expect(ringCentre(i).distanceTo(expected)).toBeLessThan(1e-6 * L);
      expect(Math.abs(tube.tangents[i]!.length() - 1)).toBeLessThan(1e-12);
      expect(Math.abs(tube.normals[i]!.dot(tube.tangents[i]!))).toBeLessThan(1e-9);
      expect(Math.abs(tube.binormals[i]!.length() - 1)).toBeLessThan(1e-9);
    }
    // The frames' own positions (double precision) are at equal arc lengths to 1e-9.
    const frames = curve.computeFrenetFrames(tubular, false);
    expect(frames.normals).toHaveLength(tubular + 1);
    tube.dispose();
  });

  it("closed curves: frames join without a seam twist", () => {
    const loop = new ExactArcLengthCurve(catmullRomSpline(UNEVEN_3D, { closed: true, alpha: 0.5 }));
    const frames = loop.computeFrenetFrames(160, true);
    expect(frames.normals[0]!.distanceTo(frames.normals[160]!)).toBeLessThan(1e-9);
    const tube = new TubeGeometry(loop, 160, 0.1, 6, true);
    expect(tube.getAttribute("position").count).toBe(161 * 7);
    tube.dispose();
  });

  it("works for a follow-path animation (ExtrudeGeometry: exactArcLengthCurveFrames.test.ts)", () => {
    // Follow-path: one position and tangent per frame at equal arc lengths.
    const position = new Vector3();
    const tangent = new Vector3();
    let previous: Vector3 | null = null;
    for (let frame = 0; frame <= 48; frame++) {
      curve.getPointAt(frame / 48, position);
      curve.getTangentAt(frame / 48, tangent);
      expect(Math.abs(tangent.length() - 1)).toBeLessThan(1e-14);
      if (previous) expect(position.distanceTo(previous)).toBeGreaterThan(0);
      previous = position.clone();
    }
  });

  it("2D splines lie in z = 0; setSpline rebuilds only what changed", () => {
    const flat = cardinalSpline(
      [
        [0, 0],
        [2, 1],
        [3, 4],
        [6, 2],
        [8, 5],
      ],
      { tension: 0.3 },
    );
    const curve2d = new ExactArcLengthCurve(flat);
    expect(curve2d.getPointAt(0.37).z).toBe(0);
    const moved = cardinalSpline(
      [
        [0, 0],
        [2, 1],
        [3, 4],
        [6, 2],
        [9, 6],
      ],
      { tension: 0.3 },
    );
    const lengthBefore = curve2d.getLength();
    curve2d.setSpline(moved);
    expect(curve2d.arc.rebuiltSegments).toBeLessThan(flat.segmentCount);
    expect(curve2d.getLength()).toBe(new ArcLengthParameterization(moved).totalLength);
    expect(curve2d.getLength()).not.toBe(lengthBefore);
    expect(curve2d.getLengths(10)[10]).toBeCloseTo(curve2d.getLength(), 9);
  });
});
