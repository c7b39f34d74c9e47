/**
 * glmx extensions to `mat3` for WGSL buffers (see docs/webgpu.md): a WGSL `mat3x3<f32>`
 * takes 12 floats (48 bytes), each column padded to 4 floats, where a glmx mat3 is 9.
 * These write a mat3, or the normal matrix of a mat4, into that layout at a float offset
 * of a Float32Array (the contents of a uniform or storage buffer, as `writeBuffer` takes
 * them) and read it back.
 * Each writes all 12 floats, the padding as 0, or nothing at all: a destination with fewer
 * than `offset + 12` elements gives null and is left as it was.
 * @module
 */
import { fits } from "../internal.js";
import { normalFromMat4 } from "../normal-matrix.js";
import type { mat3, Out, ReadonlyMat3, ReadonlyMat4 } from "../types.js";

/** Floats in a WGSL `mat3x3<f32>`: three columns of vec3, each padded to 4. */
export const WGSL_MAT3_FLOATS = 12;

/** mat3.normalFromMat4's result, before it is padded (float64: `out` rounds once). */
const normalScratch = /*@__PURE__*/ new Float64Array(9);

/**
 * Writes the mat3 `m` into `out` in the layout of a WGSL `mat3x3<f32>`: column j at
 * `out[offset + 4j … offset + 4j + 2]`, and 0 in the padding `out[offset + 4j + 3]`.
 * Values are copied (a Float32Array rounds them once).
 * @param out the receiving buffer: 12 floats from `offset` are written
 * @param m the matrix, column-major
 * @param offset index in `out` of the first float (default 0)
 * @returns out, or null (nothing written) if `offset` is not an integer ≥ 0 or `out` has
 *   fewer than `offset + 12` elements
 * @group WebGPU extensions
 */
export function toPadded<T extends Float32Array>(out: T, m: ReadonlyMat3, offset = 0): Out<T, Float32Array> | null {
  if (!fits(out, offset, WGSL_MAT3_FLOATS)) return null;
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8];
  out[offset] = m0;
  out[offset + 1] = m1;
  out[offset + 2] = m2;
  out[offset + 3] = 0;
  out[offset + 4] = m3;
  out[offset + 5] = m4;
  out[offset + 6] = m5;
  out[offset + 7] = 0;
  out[offset + 8] = m6;
  out[offset + 9] = m7;
  out[offset + 10] = m8;
  out[offset + 11] = 0;
  return out;
}

/**
 * Reads a WGSL `mat3x3<f32>` (12 floats from `offset`, padding ignored) into the mat3 `out`:
 * the inverse of {@link toPadded}.
 * @param out the receiving matrix
 * @param padded the buffer holding the padded matrix
 * @param offset index in `padded` of the first float (default 0)
 * @returns out, or null (out unchanged) if `offset` is not an integer ≥ 0 or `padded` has
 *   fewer than `offset + 11` elements (the last padding float need not be there)
 * @group WebGPU extensions
 */
export function fromPadded<T extends mat3>(out: T, padded: Float32Array, offset = 0): Out<T, mat3> | null {
  if (!fits(padded, offset, WGSL_MAT3_FLOATS - 1)) return null;
  const m0 = padded[offset],
    m1 = padded[offset + 1],
    m2 = padded[offset + 2],
    m3 = padded[offset + 4],
    m4 = padded[offset + 5],
    m5 = padded[offset + 6],
    m6 = padded[offset + 8],
    m7 = padded[offset + 9],
    m8 = padded[offset + 10];
  out[0] = m0;
  out[1] = m1;
  out[2] = m2;
  out[3] = m3;
  out[4] = m4;
  out[5] = m5;
  out[6] = m6;
  out[7] = m7;
  out[8] = m8;
  return out;
}

/**
 * Writes the normal matrix of the mat4 `a` (the inverse transpose of its upper-left 3×3, as
 * `mat3.normalFromMat4`, the same values bit for bit) into `out` in the layout of a WGSL
 * `mat3x3<f32>`, in one call: `toPadded(out, normalFromMat4(m3, a), offset)` with no mat3
 * to allocate.
 * @param out the receiving buffer: 12 floats from `offset` are written
 * @param a the matrix (a model or model-view matrix)
 * @param offset index in `out` of the first float (default 0)
 * @returns out, or null (nothing written) if `a` is singular (its 4×4 determinant is 0, as
 *   in `mat3.normalFromMat4`), `offset` is not an integer ≥ 0, or `out` has fewer than
 *   `offset + 12` elements
 * @group WebGPU extensions
 */
export function normalFromMat4Padded<T extends Float32Array>(
  out: T,
  a: ReadonlyMat4,
  offset = 0,
): Out<T, Float32Array> | null {
  if (!fits(out, offset, WGSL_MAT3_FLOATS)) return null;
  if (normalFromMat4(normalScratch, a) === null) return null;
  return toPadded(out, normalScratch, offset);
}
