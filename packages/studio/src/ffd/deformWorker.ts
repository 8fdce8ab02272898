/// <reference lib="webworker" />
import { RangeDeformer, type RangeSpec } from "./rangeDeformer.js";

/**
 * The FFD lab's deformation worker (deformPipeline.ts): one vertex range of a large mesh's
 * step, evaluated by core's deform (RangeDeformer). Messages: { bind, spec } binds the range
 * (bind numbers the binding); { bind, id, controlPoints, out } deforms it into `out` and sends
 * `out` back by transfer with the range's bounds and the milliseconds.
 */
let deformer: RangeDeformer | null = null;
let bound = -1;

export interface DeformRequest {
  bind: number;
  id: number;
  controlPoints: Float64Array;
  out: Float32Array<ArrayBuffer>;
}

export interface DeformReply {
  bind: number;
  id: number;
  out: Float32Array<ArrayBuffer>;
  bounds: Float64Array | null;
  ms: number;
  /** When the worker started and finished the step (performance.timeOrigin + now, ms). */
  startedAt: number;
  endedAt: number;
}

self.onmessage = (event: MessageEvent) => {
  const message = event.data as { bind: number; spec: RangeSpec } | DeformRequest;
  if ("spec" in message) {
    deformer = new RangeDeformer(message.spec);
    bound = message.bind;
    return;
  }
  const started = performance.now();
  const bounds =
    deformer && bound === message.bind && message.out.length === 3 * deformer.count
      ? deformer.deform(message.controlPoints, message.out)
      : null;
  const reply: DeformReply = {
    bind: message.bind,
    id: message.id,
    out: message.out,
    bounds,
    ms: performance.now() - started,
    startedAt: performance.timeOrigin + started,
    endedAt: performance.timeOrigin + performance.now(),
  };
  (self as unknown as DedicatedWorkerGlobalScope).postMessage(reply, [message.out.buffer]);
};
