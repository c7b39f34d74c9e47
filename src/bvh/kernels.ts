/**
 * The compiled glmx/bvh kernel module (src/bvh/*.wat, embedded by scripts/build-bvh-wasm.mjs),
 * shared by the resident queries (src/bvh/wasm.ts) and the builder (src/bvh/build.ts).
 * @module
 */
import { BVH_WASM_BASE64 } from "./wasm.generated.js";

let compiled: WebAssembly.Module | null | undefined;

/**
 * The compiled kernel module, or null where WebAssembly SIMD is missing (or forbidden by a
 * Content Security Policy without `'wasm-unsafe-eval'`); checked once.
 */
export function kernelModule(): WebAssembly.Module | null {
  if (compiled === undefined) {
    compiled = null;
    try {
      if (typeof WebAssembly === "object") {
        const s = atob(BVH_WASM_BASE64);
        const b = new Uint8Array(s.length);
        for (let i = 0; i < s.length; i++) b[i] = s.charCodeAt(i);
        if (WebAssembly.validate(b)) compiled = new WebAssembly.Module(b);
      }
    } catch {
      compiled = null;
    }
  }
  return compiled;
}
