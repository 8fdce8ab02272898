import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { cameraDirection, projectPoints } from "../src/index.js";

const angle = (min: number, max: number) => fc.double({ min, max, noNaN: true });

describe("cameraDirection", () => {
  it("the axes: azimuth 0 looks from +z, azimuth 90 from +x, azimuth 180 from -z, elevation 90 from +y", () => {
    expect(cameraDirection(0, 0)).toEqual([0, 0, 1]);
    const fromX = cameraDirection(90, 0);
    expect(fromX[0]).toBe(1);
    expect(fromX[1]).toBe(0);
    expect(Math.abs(fromX[2])).toBeLessThan(1e-15);
    const fromBehind = cameraDirection(180, 0);
    expect(Math.abs(fromBehind[0])).toBeLessThan(1e-15);
    expect(fromBehind[2]).toBe(-1);
    const above = cameraDirection(35, 90);
    expect(above[1]).toBe(1);
    expect(Math.hypot(above[0], above[2])).toBeLessThan(1e-15);
  });

  it("the FFD scenes' default camera (azimuth 35, elevation 20): (cos 20° sin 35°, sin 20°, cos 20° cos 35°)", () => {
    const d = cameraDirection(35, 20);
    const [phi, theta] = [(20 * Math.PI) / 180, (35 * Math.PI) / 180];
    expect(d[0]).toBeCloseTo(Math.cos(phi) * Math.sin(theta), 15);
    expect(d[1]).toBeCloseTo(Math.sin(phi), 15);
    expect(d[2]).toBeCloseTo(Math.cos(phi) * Math.cos(theta), 15);
    // Numerically (Python's math, float64): 0.53898554…, 0.34202014…, 0.76975113…
    expect(Math.abs(d[0] - 0.5389855446957562)).toBeLessThan(1e-15);
    expect(Math.abs(d[1] - 0.3420201433256687)).toBeLessThan(1e-15);
    expect(Math.abs(d[2] - 0.7697511313200572)).toBeLessThan(1e-15);
  });

  it("is a unit vector, and OrthographicView projects it to the screen's centre (the viewing direction)", () => {
    fc.assert(
      fc.property(angle(-720, 720), angle(-89, 89), (azimuth, elevation) => {
        const d = cameraDirection(azimuth, elevation);
        expect(Math.abs(Math.hypot(...d) - 1)).toBeLessThan(1e-12);
        // projectPoints uses the screen axes right and up; both are orthogonal to d.
        const [x, y] = projectPoints(d, 3, { azimuth, elevation });
        expect(Math.abs(x!)).toBeLessThan(1e-12);
        expect(Math.abs(y!)).toBeLessThan(1e-12);
        // Elevation above zero puts the camera above the x-z plane; a full turn of azimuth is the same camera.
        if (Math.abs(elevation) > 1e-9) expect(Math.sign(d[1])).toBe(Math.sign(elevation));
        const turned = cameraDirection(azimuth + 360, elevation);
        for (let a = 0; a < 3; a++) expect(Math.abs(turned[a]! - d[a]!)).toBeLessThan(1e-12);
      }),
    );
  });

  it("writes into out and returns it", () => {
    const out: [number, number, number] = [9, 9, 9];
    expect(cameraDirection(0, 0, out)).toBe(out);
    expect(out).toEqual([0, 0, 1]);
  });
});
