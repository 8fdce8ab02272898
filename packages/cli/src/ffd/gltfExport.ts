import { Document, NodeIO } from "@gltf-transform/core";
import type { DeformedFrame } from "./deformedFrames.js";

/** What goes into a glTF export: the mesh's triangles and one or more deformed frames. */
export interface GltfExportInput {
  name: string;
  indices: Uint32Array;
  /** One frame: a static mesh. More: an animation with one morph target per frame. */
  frames: readonly DeformedFrame[];
  /** The mesh's colour (sRGB hex like #8fb3d9), as the material's base colour. */
  color: string;
}

/**
 * The deformed mesh as a glTF 2.0 document, built with glTF Transform (Document):
 *
 * - one frame: a mesh with POSITION (float32 rounding of core's values), NORMAL and indices;
 * - several frames: the mesh at frame 0 with one morph target per frame (POSITION and NORMAL
 *   displacements from frame 0, so target 0 is zero) and an animation "ffd" whose single
 *   channel drives the node's `weights` with STEP interpolation: at the time of frame i the
 *   weights are the unit vector e_i, so exactly one target is shown at a time and the mesh is
 *   frame i. The keyframe times are the frame times (core's frameTiming).
 *
 * A morph target stores a displacement, so frame i is base + (frame_i − base) summed in
 * float32 by the reader: within one float32 rounding step of each coordinate of core's values.
 * The channel and sampler carry no name (glTF 2.0 defines none for them; the Khronos validator
 * warns UNEXPECTED_PROPERTY).
 */
export function ffdGltfDocument(input: GltfExportInput): Document {
  const document = new Document();
  const buffer = document.createBuffer("ffd");
  const first = input.frames[0];
  if (!first) throw new Error("a glTF export needs at least one frame");
  const accessor = (array: Float32Array | Uint32Array, type: "VEC3" | "SCALAR", name: string) =>
    document.createAccessor(name).setType(type).setArray(array).setBuffer(buffer);
  const material = document
    .createMaterial("mesh")
    .setBaseColorFactor([...srgbToLinear(input.color), 1])
    .setMetallicFactor(0)
    .setRoughnessFactor(0.6)
    .setDoubleSided(true);
  const primitive = document
    .createPrimitive()
    .setIndices(accessor(input.indices, "SCALAR", "indices"))
    .setAttribute("POSITION", accessor(Float32Array.from(first.positions), "VEC3", "position"))
    .setAttribute("NORMAL", accessor(Float32Array.from(first.normals), "VEC3", "normal"))
    .setMaterial(material);
  const mesh = document.createMesh(input.name).addPrimitive(primitive);
  const node = document.createNode(input.name).setMesh(mesh);
  document.createScene(input.name).addChild(node);
  document.getRoot().setDefaultScene(document.getRoot().listScenes()[0]!);
  if (input.frames.length === 1) return document;

  const base = primitive.getAttribute("POSITION")!.getArray() as Float32Array;
  const baseNormal = primitive.getAttribute("NORMAL")!.getArray() as Float32Array;
  const count = input.frames.length;
  input.frames.forEach((frame, f) => {
    const dp = new Float32Array(base.length);
    const dn = new Float32Array(base.length);
    for (let i = 0; i < base.length; i++) {
      dp[i] = Math.fround(frame.positions[i]!) - base[i]!;
      dn[i] = frame.normals[i]! - baseNormal[i]!;
    }
    primitive.addTarget(
      document
        .createPrimitiveTarget(`frame ${f}`)
        .setAttribute("POSITION", accessor(dp, "VEC3", `frame ${f} position`))
        .setAttribute("NORMAL", accessor(dn, "VEC3", `frame ${f} normal`)),
    );
  });
  const weights = new Array<number>(count).fill(0);
  weights[0] = 1;
  mesh.setWeights(weights);
  mesh.setExtras({ targetNames: input.frames.map((_, f) => `frame ${f}`) });
  const times = Float32Array.from(input.frames, (frame) => frame.time);
  const values = new Float32Array(count * count);
  for (let f = 0; f < count; f++) values[f * count + f] = 1;
  const sampler = document
    .createAnimationSampler()
    .setInput(document.createAccessor("times").setType("SCALAR").setArray(times).setBuffer(buffer))
    .setOutput(document.createAccessor("weights").setType("SCALAR").setArray(values).setBuffer(buffer))
    .setInterpolation("STEP");
  const channel = document
    .createAnimationChannel()
    .setTargetNode(node)
    .setTargetPath("weights")
    .setSampler(sampler);
  document.createAnimation("ffd").addSampler(sampler).addChannel(channel);
  return document;
}

/** A binary glTF (.glb). */
export async function gltfToGlb(document: Document): Promise<Uint8Array> {
  return new NodeIO().writeBinary(document);
}

/** A self-contained .gltf: the JSON with its one buffer embedded as a base64 data URI. */
export async function gltfToJson(document: Document): Promise<string> {
  const { json, resources } = await new NodeIO().writeJSON(document);
  for (const buffer of json.buffers ?? []) {
    const data = buffer.uri ? resources[buffer.uri] : undefined;
    if (data && buffer.uri)
      buffer.uri = `data:application/octet-stream;base64,${Buffer.from(data).toString("base64")}`;
  }
  return `${JSON.stringify(json)}\n`;
}

/** #rrggbb to linear RGB (glTF colour factors are linear). */
function srgbToLinear(hex: string): [number, number, number] {
  const value = Number.parseInt(hex.slice(1, 7), 16);
  const channel = (c: number) => {
    const x = c / 255;
    return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
  };
  return [channel((value >> 16) & 255), channel((value >> 8) & 255), channel(value & 255)];
}
