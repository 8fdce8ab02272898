import { buildSceneMotion, type Motion, type MotionScene, motionAnimationSettings } from "@animlab/core";
import { type AnimationSettings, frameTimes, frameTiming } from "@animlab/core/animation";
import { Document } from "@gltf-transform/core";
import { Matrix4, Quaternion, Vector3 } from "three";

/** Interpolation of the translation channel: LINEAR between frames, or CUBICSPLINE with the exact velocity at every frame. */
export type TranslationInterpolation = "LINEAR" | "CUBICSPLINE";

/**
 * A low car, nose along +X, roof along +Y, its left along +Z: length 1, width 0.5, height 0.3,
 * the outline of the car the 2D pictures draw (motionSceneDrawing), extruded from y = 0.
 */
const CAR_OUTLINE = [-0.5, -0.22, 0.38, -0.25, 0.5, -0.14, 0.5, 0.14, 0.38, 0.25, -0.5, 0.22];
const ARROW_OUTLINE = [-0.5, -0.25, 0.5, 0, -0.5, 0.25, -0.3, 0];
const HEIGHT = 0.3;

/**
 * The object's mesh in its own axes (X forward, Y up, Z lateral): the outline's (x, y) at
 * (x, 0, y) and (x, HEIGHT, y), times `size`; floor and roof are fans from the first point (both
 * outlines are star-shaped from it), the walls quads. The outlines are symmetric in y, so which
 * side is +Z does not show.
 */
function objectMesh(
  outline: readonly number[],
  size: number,
): { positions: Float32Array; indices: Uint32Array } {
  const n = outline.length / 2;
  const positions = new Float32Array(n * 2 * 3);
  for (let i = 0; i < n; i++) {
    for (let level = 0; level < 2; level++) {
      const o = 3 * (level * n + i);
      positions[o] = outline[2 * i]! * size;
      positions[o + 1] = level * HEIGHT * size;
      positions[o + 2] = outline[2 * i + 1]! * size;
    }
  }
  const indices: number[] = [];
  for (let i = 1; i + 1 < n; i++) {
    indices.push(0, i + 1, i); // floor, facing −Y
    indices.push(n, n + i, n + i + 1); // roof, facing +Y
  }
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    indices.push(i, j, n + j, i, n + j, n + i);
  }
  return { positions, indices: Uint32Array.from(indices) };
}

function extent(points: readonly (readonly number[])[]): number {
  let sum = 0;
  for (let axis = 0; axis < points[0]!.length; axis++) {
    const values = points.map((p) => p[axis]!);
    sum += (Math.max(...values) - Math.min(...values)) ** 2;
  }
  return Math.sqrt(sum) || 1;
}

/** One object's animation per frame: positions, velocities dQ/dt and rotations, float32. */
interface ObjectTrack {
  translations: Float32Array;
  velocities: Float32Array;
  rotations: Float32Array;
}

/**
 * The frames of an object `offset` seconds behind the first: at export time t it is where
 * core's motion is at content time t · timeScale − offset, held at the ends (velocity 0 there).
 */
function objectTrack(
  motion: Motion,
  times: Float64Array,
  timeScale: number,
  offset: number,
  dim: number,
): ObjectTrack {
  const count = times.length;
  const translations = new Float32Array(3 * count);
  const velocities = new Float32Array(3 * count);
  const rotations = new Float32Array(4 * count);
  const along = motion.toLength >= motion.fromLength ? 1 : -1;
  const basis = new Matrix4();
  const q = new Quaternion();
  const [x, y, z] = [new Vector3(), new Vector3(), new Vector3()];
  for (let k = 0; k < count; k++) {
    const time = times[k]! * timeScale - offset;
    const sample = motion.sampleAt(time);
    const p = sample.position;
    translations.set([p[0]!, p[1]!, dim === 3 ? p[2]! : 0], 3 * k);
    // dQ/dt = (ds/dt) dQ/ds; the sample's tangent is the direction of travel, dQ/ds times `along`.
    // Held before its start or after its end, the object stands still.
    const held = time < 0 || time > motion.duration;
    const t = sample.tangent;
    const v = sample.speed * along * timeScale;
    if (!held) velocities.set([v * t[0]!, v * t[1]!, dim === 3 ? v * t[2]! : 0], 3 * k);
    x.set(t[0]!, t[1]!, dim === 3 ? t[2]! : 0);
    if (dim === 3) y.set(sample.normal![0]!, sample.normal![1]!, sample.normal![2]!);
    else y.set(0, 0, 1);
    z.crossVectors(x, y);
    q.setFromRotationMatrix(basis.makeBasis(x, y, z));
    if (k > 0) {
      const o = 4 * (k - 1);
      const dot =
        q.x * rotations[o]! + q.y * rotations[o + 1]! + q.z * rotations[o + 2]! + q.w * rotations[o + 3]!;
      if (dot < 0) q.set(-q.x, -q.y, -q.z, -q.w);
    }
    rotations.set([q.x, q.y, q.z, q.w], 4 * k);
  }
  return { translations, velocities, rotations };
}

/**
 * A motion scene as a glTF 2.0 document: a node "object" holding the scene's object (car or
 * arrow), and for each of motion.followers a node "follower-i" (i from 1) with its own model
 * and size, and an animation "motion" with two channels on each node, sampled at every frame
 * of frameTiming (the export's fps and duration; content time scaled to the scene's duration as
 * the other animations do):
 *
 * - translation: the object's position from core's Motion (arc-length timing: at time t the
 *   distance is the speed profile's s(t), the point Q(A^-1(s))), a 2D scene in the plane z = 0;
 *   a follower's at t − offset, held at the ends (as core's sampleMotionScene gives it);
 *   LINEAR, or CUBICSPLINE with the tangents a_k = b_k = the velocity dQ/dt = (ds/dt) dQ/ds at
 *   frame k (glTF 2.0, Appendix C: the Hermite form with tangents scaled by the key interval), so
 *   the curve through the frames has the motion's own velocity at each;
 * - rotation: the object's frame as a unit quaternion, LINEAR (slerp between frames): its X axis
 *   along the direction of travel, its Y axis the up (2D: +Z, out of the picture; 3D: core's
 *   rotation-minimizing or up-vector normal, with banking) and Z = X × Y. Consecutive quaternions
 *   are kept in the same hemisphere so that each slerp takes the short way.
 *
 * The key times are float32 (one input accessor shared by every sampler); positions and
 * quaternions float32 roundings of core's doubles.
 */
export function motionGltfDocument(
  scene: MotionScene,
  settings: AnimationSettings = motionAnimationSettings(scene),
  interpolation: TranslationInterpolation = "LINEAR",
): Document {
  const { motion } = buildSceneMotion(scene);
  const times = frameTimes(frameTiming({ duration: settings.duration, fps: settings.fps }));
  const timeScale = scene.motion.duration / settings.duration;
  const dim = scene.path.dimension;
  const count = times.length;

  const document = new Document();
  const buffer = document.createBuffer("motion");
  const accessor = (array: Float32Array | Uint32Array, type: "VEC3" | "VEC4" | "SCALAR", name: string) =>
    document.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
  const defaultSize = 0.06 * extent(scene.path.points);
  const material = document
    .createMaterial("object")
    .setBaseColorFactor([0.604, 0.019, 0.007, 1])
    .setMetallicFactor(0)
    .setRoughnessFactor(0.6)
    .setDoubleSided(true);
  const root = document.createScene(scene.title);
  document.getRoot().setDefaultScene(root);
  const input = accessor(Float32Array.from(times), "SCALAR", "times");
  const animation = document.createAnimation("motion");

  const movers = [
    { name: "object", object: scene.motion.object, offset: 0 },
    ...(scene.motion.followers ?? []).map((follower, i) => ({
      name: `follower-${i + 1}`,
      object: follower,
      offset: follower.offset,
    })),
  ];
  for (const { name, object, offset } of movers) {
    const track = objectTrack(motion, times, timeScale, offset, dim);
    const size = object.size > 0 ? object.size : defaultSize;
    const mesh = objectMesh(object.model === "car" ? CAR_OUTLINE : ARROW_OUTLINE, size);
    const primitive = document
      .createPrimitive()
      .setIndices(accessor(mesh.indices, "SCALAR", `${name}-indices`))
      .setAttribute("POSITION", accessor(mesh.positions, "VEC3", `${name}-position`))
      .setMaterial(material);
    const { translations, velocities, rotations } = track;
    const node = document
      .createNode(name)
      .setMesh(document.createMesh(object.model).addPrimitive(primitive))
      .setTranslation([translations[0]!, translations[1]!, translations[2]!])
      .setRotation([rotations[0]!, rotations[1]!, rotations[2]!, rotations[3]!]);
    if (offset !== 0) node.setExtras({ offset });
    root.addChild(node);

    let translationOutput = translations;
    if (interpolation === "CUBICSPLINE") {
      // Per key: in-tangent, value, out-tangent (glTF 2.0, 3.11 "Animations", cubic spline).
      translationOutput = new Float32Array(9 * count);
      for (let k = 0; k < count; k++) {
        translationOutput.set(velocities.subarray(3 * k, 3 * k + 3), 9 * k);
        translationOutput.set(translations.subarray(3 * k, 3 * k + 3), 9 * k + 3);
        translationOutput.set(velocities.subarray(3 * k, 3 * k + 3), 9 * k + 6);
      }
    }
    for (const [path, output, type, mode] of [
      ["translation", translationOutput, "VEC3", interpolation],
      ["rotation", rotations, "VEC4", "LINEAR"],
    ] as const) {
      const sampler = document
        .createAnimationSampler()
        .setInput(input)
        .setOutput(accessor(output, type, `${name}-${path}`))
        .setInterpolation(mode);
      animation
        .addSampler(sampler)
        .addChannel(
          document.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler),
        );
    }
  }
  return document;
}
