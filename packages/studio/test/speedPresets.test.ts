import { speedProfileFunction } from "@animlab/core";
import { describe, expect, it } from "vitest";
import { presetProfile, SPEED_PRESETS } from "../src/motion/speedPresets.js";

describe("speed presets", () => {
  it("lists every profile type of core's scene format once", () => {
    expect(SPEED_PRESETS.map((p) => p.type)).toEqual([
      "constant",
      "sine",
      "sine-cruise",
      "accelerate-cruise-decelerate",
      "velocity-curve",
      "ease",
      "path-keys",
    ]);
  });

  it("starts a standard ease at ease-in-out and timing keys from the seed it is given", () => {
    expect(presetProfile("ease", { type: "constant" })).toEqual({ type: "ease", ease: "ease-in-out" });
    const keys = [
      { time: 0, point: 0 },
      { time: 4, distance: 1 },
    ];
    expect(presetProfile("path-keys", { type: "sine" }, { seedKeys: () => keys })).toEqual({
      type: "path-keys",
      keys,
    });
  });

  it("carries the two ease times between the eased profiles", () => {
    const acd = { type: "accelerate-cruise-decelerate", accelerateUntil: 0.3, decelerateFrom: 0.6 } as const;
    expect(presetProfile("sine-cruise", acd)).toEqual({ type: "sine-cruise", easeIn: 0.3, easeOut: 0.6 });
    expect(
      presetProfile("accelerate-cruise-decelerate", { type: "sine-cruise", easeIn: 0.1, easeOut: 0.9 }),
    ).toEqual({ type: "accelerate-cruise-decelerate", accelerateUntil: 0.1, decelerateFrom: 0.9 });
    expect(presetProfile("sine-cruise", { type: "constant" })).toEqual({
      type: "sine-cruise",
      easeIn: 0.2,
      easeOut: 0.8,
    });
    expect(presetProfile("constant", acd)).toEqual({ type: "constant" });
    expect(presetProfile(acd.type, acd)).toBe(acd);
  });

  it("seeds a velocity curve with keys on the previous profile's curve, which core accepts", () => {
    const acd = {
      type: "accelerate-cruise-decelerate",
      accelerateUntil: 0.25,
      decelerateFrom: 0.75,
    } as const;
    const curve = presetProfile("velocity-curve", acd);
    expect(curve.type).toBe("velocity-curve");
    if (curve.type !== "velocity-curve") return;
    const f = speedProfileFunction(acd);
    expect(curve.keys.map((k) => k.t)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    for (const key of curve.keys) expect(key.s).toBeCloseTo(f.distance(key.t), 3);
    expect(() => speedProfileFunction(curve)).not.toThrow();
  });
});
