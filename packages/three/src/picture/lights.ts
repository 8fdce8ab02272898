import { AmbientLight, DirectionalLight, Group } from "three";

/**
 * The FFD picture's lights, the same in the studio's FFD view and in `animlab render`: a white
 * ambient light (intensity 1.2), a key light from above, right and front (2.4, from (3, 5, 4))
 * and a fill light from below, left and behind (0.8, from (−4, −2, −3)). The directional lights
 * shine at the origin (their default target), so only their directions matter.
 */
export const FFD_LIGHTS: Readonly<{
  ambient: number;
  key: Readonly<{ intensity: number; position: readonly [number, number, number] }>;
  fill: Readonly<{ intensity: number; position: readonly [number, number, number] }>;
}> = Object.freeze({
  ambient: 1.2,
  key: Object.freeze({ intensity: 2.4, position: [3, 5, 4] as const }),
  fill: Object.freeze({ intensity: 0.8, position: [-4, -2, -3] as const }),
});

/** A group holding the FFD picture's three lights ({@link FFD_LIGHTS}), named "ffd-lights". */
export function createFfdLights(): Group {
  const group = new Group();
  group.name = "ffd-lights";
  group.add(new AmbientLight(0xffffff, FFD_LIGHTS.ambient));
  for (const { intensity, position } of [FFD_LIGHTS.key, FFD_LIGHTS.fill]) {
    const light = new DirectionalLight(0xffffff, intensity);
    light.position.set(...position);
    group.add(light);
  }
  return group;
}
