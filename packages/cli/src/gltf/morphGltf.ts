import { buildSceneMorph, type MorphScene, morphAnimationSettings } from "@animlab/core";
import { type AnimationSettings, frameTimes, frameTiming } from "@animlab/core/animation";
import { Document, Primitive } from "@gltf-transform/core";

/**
 * A morph scene as a glTF 2.0 document: the outline as a line primitive (LINE_LOOP when the
 * scene is closed, LINE_STRIP when open) in the plane z = 0, with one morph target per frame of
 * frameTiming (the in-between of core's Morph at that frame's content time, as morphAnimation
 * times it) and an animation "morph" whose one channel drives the node's `weights`, LINEAR: at
 * frame k's time the weights are the unit vector e_k, so between frames k and k + 1 the outline
 * is (1 − u) frame_k + u frame_(k+1), the same point-by-point blend the animated SVG plays. A
 * target stores the displacement from frame 0 (target 0 is zero), in float32.
 */
export function morphGltfDocument(
  scene: MorphScene,
  settings: AnimationSettings = morphAnimationSettings(scene),
): Document {
  const morph = buildSceneMorph(scene);
  const times = frameTimes(frameTiming({ duration: settings.duration, fps: settings.fps }));
  const t0 = scene.keyframes[0]!.time;
  const span = scene.keyframes[scene.keyframes.length - 1]!.time - t0;
  const frames = Array.from(times, (time) => morph.frameAt(t0 + (span * time) / settings.duration).points);
  const n = morph.pointCount;
  const positions = (xy: ArrayLike<number>) => {
    const out = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) {
      out[3 * i] = xy[2 * i]!;
      out[3 * i + 1] = xy[2 * i + 1]!;
    }
    return out;
  };
  const document = new Document();
  const buffer = document.createBuffer("morph");
  const accessor = (array: Float32Array, type: "VEC3" | "SCALAR", name: string) =>
    document.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
  const base = positions(frames[0]!);
  const primitive = document
    .createPrimitive()
    .setMode(scene.closed ? Primitive.Mode.LINE_LOOP! : Primitive.Mode.LINE_STRIP!)
    .setAttribute("POSITION", accessor(base, "VEC3", "position"))
    .setMaterial(document.createMaterial("outline").setBaseColorFactor([0.016, 0.016, 0.016, 1]));
  frames.forEach((xy, f) => {
    const p = positions(xy);
    for (let i = 0; i < p.length; i++) p[i] = p[i]! - base[i]!;
    primitive.addTarget(
      document
        .createPrimitiveTarget(`frame ${f}`)
        .setAttribute("POSITION", accessor(p, "VEC3", `frame ${f}`)),
    );
  });
  const count = frames.length;
  const weights = new Array<number>(count).fill(0);
  weights[0] = 1;
  const mesh = document.createMesh(scene.title).addPrimitive(primitive).setWeights(weights);
  mesh.setExtras({ targetNames: frames.map((_, f) => `frame ${f}`) });
  const node = document.createNode("outline").setMesh(mesh);
  document.createScene(scene.title).addChild(node);
  document.getRoot().setDefaultScene(document.getRoot().listScenes()[0]!);
  const values = new Float32Array(count * count);
  for (let f = 0; f < count; f++) values[f * count + f] = 1;
  const sampler = document
    .createAnimationSampler()
    .setInput(
      document.createAccessor("times").setType("SCALAR").setArray(Float32Array.from(times)).setBuffer(buffer),
    )
    .setOutput(accessor(values, "SCALAR", "weights"))
    .setInterpolation("LINEAR");
  document
    .createAnimation("morph")
    .addSampler(sampler)
    .addChannel(
      document.createAnimationChannel().setTargetNode(node).setTargetPath("weights").setSampler(sampler),
    );
  return document;
}
