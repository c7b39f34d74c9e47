/**
 * `mat3.normalFromMat4`, in a module of its own: src/mat3.ts re-exports it, and
 * src/extensions/wgsl.ts (which mat3 also re-exports) imports it from here, so that the
 * import graph has no cycle.
 * @module normal-matrix
 */
import type { mat3, Out, ReadonlyMat4 } from "./types.js";

/**
 * Computes the normal matrix of a mat4: the upper-left 3×3 of `(M⁻¹)ᵀ`, the
 * matrix that transforms normals, `G = (M⁻¹)ᵀ` (lecture, "Transforming direction
 * vectors and normals"). For an affine `M` (last row `0, 0, 0, 1`) that is the
 * inverse transpose of `M`'s upper-left 3×3; for a rotation it equals that 3×3.
 * @param out the receiving 3×3 matrix
 * @param a the 4×4 matrix
 * @returns out, or null (out not written) if the 4×4 determinant is 0 or NaN,
 * e.g. when the upper-left 3×3 of an affine `M` is singular. The declared type
 * is `T`, not `T | null`, because gl-matrix 3.4.4 declares it so and code typed
 * against gl-matrix must compile unchanged: check for null yourself.
 */
export function normalFromMat4<T extends mat3>(out: T, a: ReadonlyMat4): Out<T, mat3> {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a03 = a[3];
  const a10 = a[4];
  const a11 = a[5];
  const a12 = a[6];
  const a13 = a[7];
  const a20 = a[8];
  const a21 = a[9];
  const a22 = a[10];
  const a23 = a[11];
  const a30 = a[12];
  const a31 = a[13];
  const a32 = a[14];
  const a33 = a[15];
  const b00 = a00 * a11 - a01 * a10;
  const b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10;
  const b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11;
  const b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30;
  const b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30;
  const b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31;
  const b11 = a22 * a33 - a23 * a32;
  let det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (!det) return null as unknown as T; // see @returns: declared T, as in gl-matrix
  det = 1.0 / det;
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * det;
  out[1] = (a12 * b08 - a10 * b11 - a13 * b07) * det;
  out[2] = (a10 * b10 - a11 * b08 + a13 * b06) * det;
  out[3] = (a02 * b10 - a01 * b11 - a03 * b09) * det;
  out[4] = (a00 * b11 - a02 * b08 + a03 * b07) * det;
  out[5] = (a01 * b08 - a00 * b10 - a03 * b06) * det;
  out[6] = (a31 * b05 - a32 * b04 + a33 * b03) * det;
  out[7] = (a32 * b02 - a30 * b05 - a33 * b01) * det;
  out[8] = (a30 * b04 - a31 * b02 + a33 * b00) * det;
  return out;
}
