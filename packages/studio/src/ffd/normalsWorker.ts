/// <reference lib="webworker" />
import { vertexNormals } from "@animlab/core";

/**
 * The FFD lab's normals worker: core's vertexNormals of a large deformed mesh off the main
 * thread (normalsPipeline.ts). Messages: { indices } sets the mesh's triangles; { id, positions,
 * normals } computes the normals of `positions` into `normals` and sends both buffers back.
 */
let indices: Uint32Array = new Uint32Array(0);

self.onmessage = (event: MessageEvent) => {
  const message = event.data as
    | { indices: Uint32Array }
    | { id: number; positions: Float32Array; normals: Float32Array<ArrayBuffer> };
  if ("indices" in message) {
    indices = message.indices;
    return;
  }
  const started = performance.now();
  vertexNormals(message.positions, indices, message.normals);
  const ms = performance.now() - started;
  (self as unknown as DedicatedWorkerGlobalScope).postMessage(
    { id: message.id, positions: message.positions, normals: message.normals, ms },
    [message.positions.buffer, message.normals.buffer],
  );
};
