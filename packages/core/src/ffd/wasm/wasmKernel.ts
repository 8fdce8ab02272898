/**
 * The part of the WebAssembly JavaScript API core's FFD kernels use, typed locally (core's
 * TypeScript library is ES2022 alone: no DOM, no Node types, and WebAssembly's declarations live
 * in those), and the lazy compilation both kernels share.
 */
export interface WasmMemory {
  readonly buffer: ArrayBuffer;
}
export interface WasmApi {
  validate(bytes: Uint8Array): boolean;
  Module: new (bytes: Uint8Array) => object;
  Instance: new (module: object, imports: object) => { readonly exports: object };
  Memory: new (descriptor: { initial: number }) => WasmMemory;
}
/** The engine's WebAssembly, where it has one. */
export const wasm = (globalThis as { WebAssembly?: WasmApi }).WebAssembly;

/** Bytes of one WebAssembly memory page. */
export const PAGE_BYTES = 65536;

/**
 * A kernel compiled on first use: `module()` is the compiled module, or null where WebAssembly
 * SIMD is missing or compiling is refused (for example a content security policy without
 * 'wasm-unsafe-eval'); the JavaScript loop is used then.
 */
export function lazyKernel(bytes: Uint8Array): () => object | null {
  let compiled: object | null | undefined;
  return () => {
    if (compiled !== undefined) return compiled;
    try {
      compiled = wasm?.validate(bytes) === true ? new wasm.Module(bytes) : null;
    } catch {
      compiled = null;
    }
    return compiled;
  };
}
