import { type FfdScene, LatticeAnimation, planeMesh, type TriangleMesh } from "@animlab/core";
import { ffdMesh } from "./ffdMeshes.js";

/** The meshes "Measure deform" times (ffd:performance.meshes names them). */
export type MeasuredMesh = "teapot" | "bunny" | "plane";

/**
 * Times core's deform on the teapot, the bunny and a 200k-vertex plane (planeMesh(4, 447)) in
 * `scene`'s lattice at `time`: the median of 5 runs after 2 warm-ups (binding excluded).
 */
export function measureDeform(
  scene: FfdScene,
  time: number,
): { mesh: MeasuredMesh; vertices: number; deformMs: number }[] {
  const cases: [MeasuredMesh, () => TriangleMesh][] = [
    ["teapot", () => ffdMesh({ type: "builtin", name: "teapot", resolution: 48 })],
    ["bunny", () => ffdMesh({ type: "builtin", name: "bunny", resolution: 48 })],
    ["plane", () => planeMesh(4, 447)],
  ];
  return cases.map(([name, make]) => {
    const mesh = make();
    const animation = new LatticeAnimation(scene, mesh.positions);
    const binding = animation.ffd.bind(mesh.positions);
    animation.setTime(time);
    const out = new Float32Array(mesh.positions.length);
    const runs: number[] = [];
    for (let r = 0; r < 7; r++) {
      const started = performance.now();
      animation.ffd.deform(binding, out);
      if (r >= 2) runs.push(performance.now() - started);
    }
    runs.sort((a, b) => a - b);
    return { mesh: name, vertices: binding.count, deformMs: runs[2]! };
  });
}
