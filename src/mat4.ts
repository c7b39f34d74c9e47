/**
 * 4×4 matrices, bit for bit as gl-matrix 3.4.4's `mat4`.
 *
 * Conventions: column-major storage (`m[12..14]` is the translation), points are
 * column vectors multiplied from the left (`p' = M · p`), so `multiply(out, a, b)`
 * is `a · b` and applies `b` first. Angles are in radians. `perspectiveNO` and
 * `orthoNO` map depth to NDC z ∈ [−1, 1] (WebGL/OpenGL); the `ZO` variants map it
 * to [0, 1] (WebGPU/Vulkan/Metal/DirectX).
 *
 * Where glmx differs from 3.4.4 (docs/compat.md): `getRotation` and `decompose`
 * divide each column by its own scale (upstream gl-matrix PR #501), and `frustum`
 * gives the finite limit for `far = Infinity` instead of NaN.
 * @module mat4
 */
import { ARRAY_TYPE, EPSILON } from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { mat4, Out, quat, ReadonlyMat4, ReadonlyQuat, ReadonlyQuat2, ReadonlyVec3, vec3 } from "./types.js";

/** Field of view of `perspectiveFromFieldOfView`, each half-angle in degrees from the view axis. */
export interface FieldOfView {
  /** Angle from the view axis up to the top plane, in degrees. */
  upDegrees: number;
  /** Angle from the view axis down to the bottom plane, in degrees. */
  downDegrees: number;
  /** Angle from the view axis to the left plane, in degrees. */
  leftDegrees: number;
  /** Angle from the view axis to the right plane, in degrees. */
  rightDegrees: number;
}

/**
 * Creates a new identity matrix, of the current `glMatrix.ARRAY_TYPE`.
 * @returns a new 4×4 identity matrix
 */
export function create(): mat4 {
  const out = new ARRAY_TYPE(16);
  // A new Float32Array is zeroed already; Array and Float64Array get the zeros written.
  if (ARRAY_TYPE !== Float32Array) (out as number[]).fill(0);
  out[0] = 1;
  out[5] = 1;
  out[10] = 1;
  out[15] = 1;
  return out;
}

/**
 * Creates a new matrix, of the current `glMatrix.ARRAY_TYPE`, with the values of `a`.
 * @param a matrix to clone
 * @returns a new 4×4 matrix
 */
export function clone(a: ReadonlyMat4): mat4 {
  const out = new ARRAY_TYPE(16);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  out[6] = a[6];
  out[7] = a[7];
  out[8] = a[8];
  out[9] = a[9];
  out[10] = a[10];
  out[11] = a[11];
  out[12] = a[12];
  out[13] = a[13];
  out[14] = a[14];
  out[15] = a[15];
  return out;
}

/**
 * Copies the values of `a` into `out`.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function copy<T extends mat4>(out: T, a: ReadonlyMat4): Out<T, mat4> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  out[6] = a[6];
  out[7] = a[7];
  out[8] = a[8];
  out[9] = a[9];
  out[10] = a[10];
  out[11] = a[11];
  out[12] = a[12];
  out[13] = a[13];
  out[14] = a[14];
  out[15] = a[15];
  return out;
}

/**
 * Creates a new matrix, of the current `glMatrix.ARRAY_TYPE`, from 16 values in
 * column-major order (`mCR` is column C, row R).
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m02 column 0, row 2 (index 2)
 * @param m03 column 0, row 3 (index 3)
 * @param m10 column 1, row 0 (index 4)
 * @param m11 column 1, row 1 (index 5)
 * @param m12 column 1, row 2 (index 6)
 * @param m13 column 1, row 3 (index 7)
 * @param m20 column 2, row 0 (index 8)
 * @param m21 column 2, row 1 (index 9)
 * @param m22 column 2, row 2 (index 10)
 * @param m23 column 2, row 3 (index 11)
 * @param m30 column 3, row 0 (index 12)
 * @param m31 column 3, row 1 (index 13)
 * @param m32 column 3, row 2 (index 14)
 * @param m33 column 3, row 3 (index 15)
 * @returns a new 4×4 matrix
 */
export function fromValues(
  m00: number,
  m01: number,
  m02: number,
  m03: number,
  m10: number,
  m11: number,
  m12: number,
  m13: number,
  m20: number,
  m21: number,
  m22: number,
  m23: number,
  m30: number,
  m31: number,
  m32: number,
  m33: number,
): mat4 {
  const out = new ARRAY_TYPE(16);
  out[0] = m00;
  out[1] = m01;
  out[2] = m02;
  out[3] = m03;
  out[4] = m10;
  out[5] = m11;
  out[6] = m12;
  out[7] = m13;
  out[8] = m20;
  out[9] = m21;
  out[10] = m22;
  out[11] = m23;
  out[12] = m30;
  out[13] = m31;
  out[14] = m32;
  out[15] = m33;
  return out;
}

/**
 * Sets the 16 values of `out`, in column-major order (`mCR` is column C, row R).
 * @param out the receiving matrix
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m02 column 0, row 2 (index 2)
 * @param m03 column 0, row 3 (index 3)
 * @param m10 column 1, row 0 (index 4)
 * @param m11 column 1, row 1 (index 5)
 * @param m12 column 1, row 2 (index 6)
 * @param m13 column 1, row 3 (index 7)
 * @param m20 column 2, row 0 (index 8)
 * @param m21 column 2, row 1 (index 9)
 * @param m22 column 2, row 2 (index 10)
 * @param m23 column 2, row 3 (index 11)
 * @param m30 column 3, row 0 (index 12)
 * @param m31 column 3, row 1 (index 13)
 * @param m32 column 3, row 2 (index 14)
 * @param m33 column 3, row 3 (index 15)
 * @returns out
 */
export function set<T extends mat4>(
  out: T,
  m00: number,
  m01: number,
  m02: number,
  m03: number,
  m10: number,
  m11: number,
  m12: number,
  m13: number,
  m20: number,
  m21: number,
  m22: number,
  m23: number,
  m30: number,
  m31: number,
  m32: number,
  m33: number,
): Out<T, mat4> {
  out[0] = m00;
  out[1] = m01;
  out[2] = m02;
  out[3] = m03;
  out[4] = m10;
  out[5] = m11;
  out[6] = m12;
  out[7] = m13;
  out[8] = m20;
  out[9] = m21;
  out[10] = m22;
  out[11] = m23;
  out[12] = m30;
  out[13] = m31;
  out[14] = m32;
  out[15] = m33;
  return out;
}

/**
 * Sets `out` to the identity matrix.
 * @param out the receiving matrix
 * @returns out
 */
export function identity<T extends mat4>(out: T): Out<T, mat4> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = 1;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = 1;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Transposes `a`: `out[4c + r] = a[4r + c]`. `out` may be `a`.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function transpose<T extends mat4>(out: T, a: ReadonlyMat4): Out<T, mat4> {
  // gl-matrix's two paths: copying element by element keeps nothing live (12 locals spill)
  if (out === a) {
    const a01 = a[1];
    const a02 = a[2];
    const a03 = a[3];
    const a12 = a[6];
    const a13 = a[7];
    const a23 = a[11];
    out[1] = a[4];
    out[2] = a[8];
    out[3] = a[12];
    out[4] = a01;
    out[6] = a[9];
    out[7] = a[13];
    out[8] = a02;
    out[9] = a12;
    out[11] = a[14];
    out[12] = a03;
    out[13] = a13;
    out[14] = a23;
    return out;
  }
  out[0] = a[0];
  out[1] = a[4];
  out[2] = a[8];
  out[3] = a[12];
  out[4] = a[1];
  out[5] = a[5];
  out[6] = a[9];
  out[7] = a[13];
  out[8] = a[2];
  out[9] = a[6];
  out[10] = a[10];
  out[11] = a[14];
  out[12] = a[3];
  out[13] = a[7];
  out[14] = a[11];
  out[15] = a[15];
  return out;
}

/**
 * Inverts `a` by cofactors (the adjugate divided by the determinant).
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out, or null (out untouched) if the determinant is exactly 0 or NaN;
 *   a nearly singular matrix gives huge or non-finite entries
 */
export function invert<T extends mat4>(out: T, a: ReadonlyMat4): Out<T, mat4> | null {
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
  if (!det) return null;
  det = 1.0 / det;
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * det;
  out[1] = (a02 * b10 - a01 * b11 - a03 * b09) * det;
  out[2] = (a31 * b05 - a32 * b04 + a33 * b03) * det;
  out[3] = (a22 * b04 - a21 * b05 - a23 * b03) * det;
  out[4] = (a12 * b08 - a10 * b11 - a13 * b07) * det;
  out[5] = (a00 * b11 - a02 * b08 + a03 * b07) * det;
  out[6] = (a32 * b02 - a30 * b05 - a33 * b01) * det;
  out[7] = (a20 * b05 - a22 * b02 + a23 * b01) * det;
  out[8] = (a10 * b10 - a11 * b08 + a13 * b06) * det;
  out[9] = (a01 * b08 - a00 * b10 - a03 * b06) * det;
  out[10] = (a30 * b04 - a31 * b02 + a33 * b00) * det;
  out[11] = (a21 * b02 - a20 * b04 - a23 * b00) * det;
  out[12] = (a11 * b07 - a10 * b09 - a12 * b06) * det;
  out[13] = (a00 * b09 - a01 * b07 + a02 * b06) * det;
  out[14] = (a31 * b01 - a30 * b03 - a32 * b00) * det;
  out[15] = (a20 * b03 - a21 * b01 + a22 * b00) * det;
  return out;
}

/**
 * Computes the adjugate (classical adjoint, the transposed cofactor matrix) of `a`:
 * `adj(a) = det(a) · a⁻¹`. Defined for every matrix; a singular one gives a singular adjugate.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function adjoint<T extends mat4>(out: T, a: ReadonlyMat4): Out<T, mat4> {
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
  out[0] = a11 * b11 - a12 * b10 + a13 * b09;
  out[1] = a02 * b10 - a01 * b11 - a03 * b09;
  out[2] = a31 * b05 - a32 * b04 + a33 * b03;
  out[3] = a22 * b04 - a21 * b05 - a23 * b03;
  out[4] = a12 * b08 - a10 * b11 - a13 * b07;
  out[5] = a00 * b11 - a02 * b08 + a03 * b07;
  out[6] = a32 * b02 - a30 * b05 - a33 * b01;
  out[7] = a20 * b05 - a22 * b02 + a23 * b01;
  out[8] = a10 * b10 - a11 * b08 + a13 * b06;
  out[9] = a01 * b08 - a00 * b10 - a03 * b06;
  out[10] = a30 * b04 - a31 * b02 + a33 * b00;
  out[11] = a21 * b02 - a20 * b04 - a23 * b00;
  out[12] = a11 * b07 - a10 * b09 - a12 * b06;
  out[13] = a00 * b09 - a01 * b07 + a02 * b06;
  out[14] = a31 * b01 - a30 * b03 - a32 * b00;
  out[15] = a20 * b03 - a21 * b01 + a22 * b00;
  return out;
}

/**
 * Computes the determinant of `a` (Laplace expansion along 2×2 minors).
 * @param a the source matrix
 * @returns det(a); 0 for a singular matrix (up to rounding)
 */
export function determinant(a: ReadonlyMat4): number {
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
  const b0 = a00 * a11 - a01 * a10;
  const b1 = a00 * a12 - a02 * a10;
  const b2 = a01 * a12 - a02 * a11;
  const b3 = a20 * a31 - a21 * a30;
  const b4 = a20 * a32 - a22 * a30;
  const b5 = a21 * a32 - a22 * a31;
  const b6 = a00 * b5 - a01 * b4 + a02 * b3;
  const b7 = a10 * b5 - a11 * b4 + a12 * b3;
  const b8 = a20 * b2 - a21 * b1 + a22 * b0;
  const b9 = a30 * b2 - a31 * b1 + a32 * b0;
  return a13 * b6 - a03 * b7 + a33 * b8 - a23 * b9;
}

/**
 * Multiplies two matrices: `out = a · b`, the transform that applies `b` first,
 * then `a`. `out` may be `a` or `b`.
 * @param out the receiving matrix
 * @param a the left operand
 * @param b the right operand
 * @returns out
 */
export function multiply<T extends mat4>(out: T, a: ReadonlyMat4, b: ReadonlyMat4): Out<T, mat4> {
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
  // One column of b at a time: a column is read before the same column of out is written.
  let b0 = b[0];
  let b1 = b[1];
  let b2 = b[2];
  let b3 = b[3];
  out[0] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[1] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[2] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[3] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[4];
  b1 = b[5];
  b2 = b[6];
  b3 = b[7];
  out[4] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[5] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[6] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[7] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[8];
  b1 = b[9];
  b2 = b[10];
  b3 = b[11];
  out[8] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[9] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[10] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[11] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  b0 = b[12];
  b1 = b[13];
  b2 = b[14];
  b3 = b[15];
  out[12] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
  out[13] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
  out[14] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
  out[15] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  return out;
}

/**
 * Translates `a` by `v`: `out = a · T(v)` (eqs. 1–3), so `v` is applied before `a`.
 * Only the last column changes.
 * @param out the receiving matrix
 * @param a the matrix to translate
 * @param v the translation vector
 * @returns out
 */
export function translate<T extends mat4>(out: T, a: ReadonlyMat4, v: ReadonlyVec3): Out<T, mat4> {
  const x = v[0];
  const y = v[1];
  const z = v[2];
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
  // One path for both cases keeps the bytecode small enough for V8 to inline.
  if (a !== out) {
    out[0] = a00;
    out[1] = a01;
    out[2] = a02;
    out[3] = a03;
    out[4] = a10;
    out[5] = a11;
    out[6] = a12;
    out[7] = a13;
    out[8] = a20;
    out[9] = a21;
    out[10] = a22;
    out[11] = a23;
  }
  out[12] = a00 * x + a10 * y + a20 * z + a[12];
  out[13] = a01 * x + a11 * y + a21 * z + a[13];
  out[14] = a02 * x + a12 * y + a22 * z + a[14];
  out[15] = a03 * x + a13 * y + a23 * z + a[15];
  return out;
}

/**
 * Scales `a` by `v` along the axes: `out = a · S(v)` (eqs. 24–26), i.e. column i
 * of `a` times `v[i]`; the last column is copied. A zero factor gives a singular matrix.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param v the scale factors along x, y, z
 * @returns out
 */
export function scale<T extends mat4>(out: T, a: ReadonlyMat4, v: ReadonlyVec3): Out<T, mat4> {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  out[0] = a[0] * x;
  out[1] = a[1] * x;
  out[2] = a[2] * x;
  out[3] = a[3] * x;
  out[4] = a[4] * y;
  out[5] = a[5] * y;
  out[6] = a[6] * y;
  out[7] = a[7] * y;
  out[8] = a[8] * z;
  out[9] = a[9] * z;
  out[10] = a[10] * z;
  out[11] = a[11] * z;
  out[12] = a[12];
  out[13] = a[13];
  out[14] = a[14];
  out[15] = a[15];
  return out;
}

/**
 * Rotates `a` by `rad` about `axis` through the origin: `out = a · R(rad, axis)`,
 * the axis–angle matrix of (eq. 23) without its translations. The axis is normalized first.
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians, counter-clockwise looking from the axis' tip to the origin
 * @param axis the axis to rotate about (any nonzero length)
 * @returns out, or null (out untouched) if `|axis| < EPSILON` (1e-6); the declared
 *   type is gl-matrix's (`out`), so code typed against gl-matrix compiles unchanged
 */
export function rotate<T extends mat4>(out: T, a: ReadonlyMat4, rad: number, axis: ReadonlyVec3): Out<T, mat4>;
export function rotate<T extends mat4>(out: T, a: ReadonlyMat4, rad: number, axis: ReadonlyVec3): Out<T, mat4> | null {
  let x = axis[0];
  let y = axis[1];
  let z = axis[2];
  let len = Math.sqrt(x * x + y * y + z * z);
  if (len < EPSILON) return null;
  len = 1 / len;
  x *= len;
  y *= len;
  z *= len;
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  const t = 1 - c;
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
  const b00 = x * x * t + c;
  const b01 = y * x * t + z * s;
  const b02 = z * x * t - y * s;
  const b10 = x * y * t - z * s;
  const b11 = y * y * t + c;
  const b12 = z * y * t + x * s;
  const b20 = x * z * t + y * s;
  const b21 = y * z * t - x * s;
  const b22 = z * z * t + c;
  out[0] = a00 * b00 + a10 * b01 + a20 * b02;
  out[1] = a01 * b00 + a11 * b01 + a21 * b02;
  out[2] = a02 * b00 + a12 * b01 + a22 * b02;
  out[3] = a03 * b00 + a13 * b01 + a23 * b02;
  out[4] = a00 * b10 + a10 * b11 + a20 * b12;
  out[5] = a01 * b10 + a11 * b11 + a21 * b12;
  out[6] = a02 * b10 + a12 * b11 + a22 * b12;
  out[7] = a03 * b10 + a13 * b11 + a23 * b12;
  out[8] = a00 * b20 + a10 * b21 + a20 * b22;
  out[9] = a01 * b20 + a11 * b21 + a21 * b22;
  out[10] = a02 * b20 + a12 * b21 + a22 * b22;
  out[11] = a03 * b20 + a13 * b21 + a23 * b22;
  if (a !== out) {
    out[12] = a[12];
    out[13] = a[13];
    out[14] = a[14];
    out[15] = a[15];
  }
  return out;
}

/**
 * Rotates `a` by `rad` about the x axis: `out = a · Rx(rad)` (eqs. 4–7).
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateX<T extends mat4>(out: T, a: ReadonlyMat4, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  const a10 = a[4];
  const a11 = a[5];
  const a12 = a[6];
  const a13 = a[7];
  const a20 = a[8];
  const a21 = a[9];
  const a22 = a[10];
  const a23 = a[11];
  if (a !== out) {
    out[0] = a[0];
    out[1] = a[1];
    out[2] = a[2];
    out[3] = a[3];
    out[12] = a[12];
    out[13] = a[13];
    out[14] = a[14];
    out[15] = a[15];
  }
  out[4] = a10 * c + a20 * s;
  out[5] = a11 * c + a21 * s;
  out[6] = a12 * c + a22 * s;
  out[7] = a13 * c + a23 * s;
  out[8] = a20 * c - a10 * s;
  out[9] = a21 * c - a11 * s;
  out[10] = a22 * c - a12 * s;
  out[11] = a23 * c - a13 * s;
  return out;
}

/**
 * Rotates `a` by `rad` about the y axis: `out = a · Ry(rad)` (eqs. 4–7).
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateY<T extends mat4>(out: T, a: ReadonlyMat4, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a03 = a[3];
  const a20 = a[8];
  const a21 = a[9];
  const a22 = a[10];
  const a23 = a[11];
  if (a !== out) {
    out[4] = a[4];
    out[5] = a[5];
    out[6] = a[6];
    out[7] = a[7];
    out[12] = a[12];
    out[13] = a[13];
    out[14] = a[14];
    out[15] = a[15];
  }
  out[0] = a00 * c - a20 * s;
  out[1] = a01 * c - a21 * s;
  out[2] = a02 * c - a22 * s;
  out[3] = a03 * c - a23 * s;
  out[8] = a00 * s + a20 * c;
  out[9] = a01 * s + a21 * c;
  out[10] = a02 * s + a22 * c;
  out[11] = a03 * s + a23 * c;
  return out;
}

/**
 * Rotates `a` by `rad` about the z axis: `out = a · Rz(rad)` (eqs. 4–7).
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateZ<T extends mat4>(out: T, a: ReadonlyMat4, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a03 = a[3];
  const a10 = a[4];
  const a11 = a[5];
  const a12 = a[6];
  const a13 = a[7];
  if (a !== out) {
    out[8] = a[8];
    out[9] = a[9];
    out[10] = a[10];
    out[11] = a[11];
    out[12] = a[12];
    out[13] = a[13];
    out[14] = a[14];
    out[15] = a[15];
  }
  out[0] = a00 * c + a10 * s;
  out[1] = a01 * c + a11 * s;
  out[2] = a02 * c + a12 * s;
  out[3] = a03 * c + a13 * s;
  out[4] = a10 * c - a00 * s;
  out[5] = a11 * c - a01 * s;
  out[6] = a12 * c - a02 * s;
  out[7] = a13 * c - a03 * s;
  return out;
}

/**
 * Sets `out` to the translation `T(v)` (eqs. 1–3): the identity with `v` in the
 * last column. Same as `translate(out, identity(out), v)`, faster.
 * @param out the receiving matrix
 * @param v the translation vector
 * @returns out
 */
export function fromTranslation<T extends mat4>(out: T, v: ReadonlyVec3): Out<T, mat4> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = 1;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = 1;
  out[11] = 0;
  out[12] = v[0];
  out[13] = v[1];
  out[14] = v[2];
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the scaling `S(v)` about the origin (eqs. 24–26): `diag(v[0], v[1], v[2], 1)`.
 * @param out the receiving matrix
 * @param v the scale factors along x, y, z
 * @returns out
 */
export function fromScaling<T extends mat4>(out: T, v: ReadonlyVec3): Out<T, mat4> {
  out[0] = v[0];
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = v[1];
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = v[2];
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rotation by `rad` about `axis` through the origin, the
 * axis–angle matrix of (eq. 23) without its translations. The axis is normalized first.
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @param axis the axis to rotate about (any nonzero length)
 * @returns out, or null (out untouched) if `|axis| < EPSILON` (1e-6); the declared
 *   type is gl-matrix's (`out`), so code typed against gl-matrix compiles unchanged
 */
export function fromRotation<T extends mat4>(out: T, rad: number, axis: ReadonlyVec3): Out<T, mat4>;
export function fromRotation<T extends mat4>(out: T, rad: number, axis: ReadonlyVec3): Out<T, mat4> | null {
  let x = axis[0];
  let y = axis[1];
  let z = axis[2];
  let len = Math.sqrt(x * x + y * y + z * z);
  if (len < EPSILON) return null;
  len = 1 / len;
  x *= len;
  y *= len;
  z *= len;
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  const t = 1 - c;
  out[0] = x * x * t + c;
  out[1] = y * x * t + z * s;
  out[2] = z * x * t - y * s;
  out[3] = 0;
  out[4] = x * y * t - z * s;
  out[5] = y * y * t + c;
  out[6] = z * y * t + x * s;
  out[7] = 0;
  out[8] = x * z * t + y * s;
  out[9] = y * z * t - x * s;
  out[10] = z * z * t + c;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rotation `Rx(rad)` about the x axis (eqs. 4–7).
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromXRotation<T extends mat4>(out: T, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = c;
  out[6] = s;
  out[7] = 0;
  out[8] = 0;
  out[9] = -s;
  out[10] = c;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rotation `Ry(rad)` about the y axis (eqs. 4–7).
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromYRotation<T extends mat4>(out: T, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c;
  out[1] = 0;
  out[2] = -s;
  out[3] = 0;
  out[4] = 0;
  out[5] = 1;
  out[6] = 0;
  out[7] = 0;
  out[8] = s;
  out[9] = 0;
  out[10] = c;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rotation `Rz(rad)` about the z axis (eq. 4).
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromZRotation<T extends mat4>(out: T, rad: number): Out<T, mat4> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c;
  out[1] = s;
  out[2] = 0;
  out[3] = 0;
  out[4] = -s;
  out[5] = c;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = 1;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to `T(v) · R(q)`: the rotation matrix of `q` (eq. 51) with `v` in the
 * last column. `q` is not normalized: a non-unit quaternion gives a matrix that
 * also scales and shears.
 * @param out the receiving matrix
 * @param q the rotation quaternion [x, y, z, w]
 * @param v the translation vector
 * @returns out
 */
export function fromRotationTranslation<T extends mat4>(out: T, q: ReadonlyQuat, v: ReadonlyVec3): Out<T, mat4> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  out[0] = 1 - (yy + zz);
  out[1] = xy + wz;
  out[2] = xz - wy;
  out[3] = 0;
  out[4] = xy - wz;
  out[5] = 1 - (xx + zz);
  out[6] = yz + wx;
  out[7] = 0;
  out[8] = xz + wy;
  out[9] = yz - wx;
  out[10] = 1 - (xx + yy);
  out[11] = 0;
  out[12] = v[0];
  out[13] = v[1];
  out[14] = v[2];
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rigid transform of the dual quaternion `a` = [real, dual]:
 * the rotation of the real part (eq. 51) and the translation `2 · dual · real*`
 * divided by `|real|²`. As in gl-matrix, the translation passes through a
 * `glMatrix.ARRAY_TYPE` vector, so with the default Float32Array it is rounded
 * to float32 even when `out` is a Float64Array. A non-unit real part gives a
 * matrix that also scales and shears; a zero one gives the identity.
 * @param out the receiving matrix
 * @param a the dual quaternion
 * @returns out
 */
export function fromQuat2<T extends mat4>(out: T, a: ReadonlyQuat2): Out<T, mat4> {
  const bx = -a[0];
  const by = -a[1];
  const bz = -a[2];
  const bw = a[3];
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  const magnitude = bx * bx + by * by + bz * bz + bw * bw;
  let tx = (ax * bw + aw * bx + ay * bz - az * by) * 2;
  let ty = (ay * bw + aw * by + az * bx - ax * bz) * 2;
  let tz = (az * bw + aw * bz + ax * by - ay * bx) * 2;
  if (magnitude > 0) {
    tx /= magnitude;
    ty /= magnitude;
    tz /= magnitude;
  }
  if (ARRAY_TYPE === Float32Array) {
    // gl-matrix stores the translation in a new ARRAY_TYPE(3) first.
    tx = Math.fround(tx);
    ty = Math.fround(ty);
    tz = Math.fround(tz);
  }
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  out[0] = 1 - (yy + zz);
  out[1] = xy + wz;
  out[2] = xz - wy;
  out[3] = 0;
  out[4] = xy - wz;
  out[5] = 1 - (xx + zz);
  out[6] = yz + wx;
  out[7] = 0;
  out[8] = xz + wy;
  out[9] = yz - wx;
  out[10] = 1 - (xx + yy);
  out[11] = 0;
  out[12] = tx;
  out[13] = ty;
  out[14] = tz;
  out[15] = 1;
  return out;
}

/**
 * Reads the translation of a transform: its last column, `mat[12..14]`.
 * @param out the receiving vector
 * @param mat the matrix to read
 * @returns out
 */
export function getTranslation<T extends vec3>(out: T, mat: ReadonlyMat4): Out<T, vec3> {
  out[0] = mat[12];
  out[1] = mat[13];
  out[2] = mat[14];
  return out;
}

/**
 * Reads the scale of a transform: the length of each of the first three columns.
 * For a matrix from `fromRotationTranslationScale` with a unit quaternion this is
 * the scale given; a reflection's negative factor comes out positive.
 * @param out the receiving vector
 * @param mat the matrix to read
 * @returns out
 */
export function getScaling<T extends vec3>(out: T, mat: ReadonlyMat4): Out<T, vec3> {
  const m11 = mat[0];
  const m12 = mat[1];
  const m13 = mat[2];
  const m21 = mat[4];
  const m22 = mat[5];
  const m23 = mat[6];
  const m31 = mat[8];
  const m32 = mat[9];
  const m33 = mat[10];
  out[0] = Math.sqrt(m11 * m11 + m12 * m12 + m13 * m13);
  out[1] = Math.sqrt(m21 * m21 + m22 * m22 + m23 * m23);
  out[2] = Math.sqrt(m31 * m31 + m32 * m32 + m33 * m33);
  return out;
}

/**
 * Reads the rotation of a transform as a quaternion: each of the first three
 * columns is divided by its length (`getScaling`), then (eq. 51) is inverted. For
 * a matrix from `fromRotationTranslation(Scale)` with a unit quaternion `q` this
 * gives `q` or `−q` (the same rotation), up to rounding.
 *
 * Deviation from gl-matrix 3.4.4 (upstream PR #501): 3.4.4 divided `mat[1]`,
 * `mat[2]`, `mat[4]`, `mat[8]` by another column's scale, which is wrong when the
 * scales differ; glmx divides each column by its own. Uniform scale gives
 * 3.4.4's bits. As in gl-matrix, the scales pass through a `glMatrix.ARRAY_TYPE`
 * vector (float32 by default) before being inverted.
 * @param out the receiving quaternion
 * @param mat the matrix to read (rotation × scale in its upper 3×3)
 * @returns out; a zero column or a sheared/projective matrix gives NaN or a
 *   non-unit quaternion
 */
export function getRotation<T extends quat>(out: T, mat: ReadonlyMat4): Out<T, quat> {
  const m11 = mat[0];
  const m12 = mat[1];
  const m13 = mat[2];
  const m21 = mat[4];
  const m22 = mat[5];
  const m23 = mat[6];
  const m31 = mat[8];
  const m32 = mat[9];
  const m33 = mat[10];
  let s1 = Math.sqrt(m11 * m11 + m12 * m12 + m13 * m13);
  let s2 = Math.sqrt(m21 * m21 + m22 * m22 + m23 * m23);
  let s3 = Math.sqrt(m31 * m31 + m32 * m32 + m33 * m33);
  if (ARRAY_TYPE === Float32Array) {
    // gl-matrix stores the scaling in a new ARRAY_TYPE(3) first.
    s1 = Math.fround(s1);
    s2 = Math.fround(s2);
    s3 = Math.fround(s3);
  }
  const is1 = 1 / s1;
  const is2 = 1 / s2;
  const is3 = 1 / s3;
  // Each column divided by its own scale (PR #501; 3.4.4 paired mat[1], mat[2] with is2, is3
  // and mat[4], mat[8] with is1). Kept inline: a call would box these doubles.
  const sm11 = m11 * is1;
  const sm12 = m12 * is1;
  const sm13 = m13 * is1;
  const sm21 = m21 * is2;
  const sm22 = m22 * is2;
  const sm23 = m23 * is2;
  const sm31 = m31 * is3;
  const sm32 = m32 * is3;
  const sm33 = m33 * is3;
  const trace = sm11 + sm22 + sm33;
  let S: number;
  if (trace > 0) {
    S = Math.sqrt(trace + 1.0) * 2;
    out[3] = 0.25 * S;
    out[0] = (sm23 - sm32) / S;
    out[1] = (sm31 - sm13) / S;
    out[2] = (sm12 - sm21) / S;
  } else if (sm11 > sm22 && sm11 > sm33) {
    S = Math.sqrt(1.0 + sm11 - sm22 - sm33) * 2;
    out[3] = (sm23 - sm32) / S;
    out[0] = 0.25 * S;
    out[1] = (sm12 + sm21) / S;
    out[2] = (sm31 + sm13) / S;
  } else if (sm22 > sm33) {
    S = Math.sqrt(1.0 + sm22 - sm11 - sm33) * 2;
    out[3] = (sm31 - sm13) / S;
    out[0] = (sm12 + sm21) / S;
    out[1] = 0.25 * S;
    out[2] = (sm23 + sm32) / S;
  } else {
    S = Math.sqrt(1.0 + sm33 - sm11 - sm22) * 2;
    out[3] = (sm12 - sm21) / S;
    out[0] = (sm31 + sm13) / S;
    out[1] = (sm23 + sm32) / S;
    out[2] = 0.25 * S;
  }
  return out;
}

/**
 * Splits a transform `T(t) · R(q) · S(s)` into its translation, scale (column
 * lengths, as `getScaling`) and rotation (as `getRotation`, from the scales as
 * stored in `out_s`).
 *
 * Deviation from gl-matrix 3.4.4 (upstream PR #501): each column is divided by
 * its own scale; 3.4.4 mixed them up, which is wrong when the scales differ.
 * Uniform scale gives 3.4.4's bits.
 * @param out_r the receiving rotation quaternion
 * @param out_t the receiving translation vector
 * @param out_s the receiving scale vector (always ≥ 0: a reflection shows up in the rotation)
 * @param mat the matrix to decompose
 * @returns out_r; a zero scale gives NaN in the rotation
 */
export function decompose<T extends quat>(out_r: T, out_t: vec3, out_s: vec3, mat: ReadonlyMat4): Out<T, quat> {
  out_t[0] = mat[12];
  out_t[1] = mat[13];
  out_t[2] = mat[14];
  const m11 = mat[0];
  const m12 = mat[1];
  const m13 = mat[2];
  const m21 = mat[4];
  const m22 = mat[5];
  const m23 = mat[6];
  const m31 = mat[8];
  const m32 = mat[9];
  const m33 = mat[10];
  out_s[0] = Math.sqrt(m11 * m11 + m12 * m12 + m13 * m13);
  out_s[1] = Math.sqrt(m21 * m21 + m22 * m22 + m23 * m23);
  out_s[2] = Math.sqrt(m31 * m31 + m32 * m32 + m33 * m33);
  // Read back: the scales are inverted as stored (float32 in a Float32Array).
  const is1 = 1 / out_s[0];
  const is2 = 1 / out_s[1];
  const is3 = 1 / out_s[2];
  // Each column divided by its own scale (PR #501; 3.4.4 paired mat[1], mat[2] with is2, is3
  // and mat[4], mat[8] with is1). Kept inline: a call would box these doubles.
  const sm11 = m11 * is1;
  const sm12 = m12 * is1;
  const sm13 = m13 * is1;
  const sm21 = m21 * is2;
  const sm22 = m22 * is2;
  const sm23 = m23 * is2;
  const sm31 = m31 * is3;
  const sm32 = m32 * is3;
  const sm33 = m33 * is3;
  const trace = sm11 + sm22 + sm33;
  let S: number;
  if (trace > 0) {
    S = Math.sqrt(trace + 1.0) * 2;
    out_r[3] = 0.25 * S;
    out_r[0] = (sm23 - sm32) / S;
    out_r[1] = (sm31 - sm13) / S;
    out_r[2] = (sm12 - sm21) / S;
  } else if (sm11 > sm22 && sm11 > sm33) {
    S = Math.sqrt(1.0 + sm11 - sm22 - sm33) * 2;
    out_r[3] = (sm23 - sm32) / S;
    out_r[0] = 0.25 * S;
    out_r[1] = (sm12 + sm21) / S;
    out_r[2] = (sm31 + sm13) / S;
  } else if (sm22 > sm33) {
    S = Math.sqrt(1.0 + sm22 - sm11 - sm33) * 2;
    out_r[3] = (sm31 - sm13) / S;
    out_r[0] = (sm12 + sm21) / S;
    out_r[1] = 0.25 * S;
    out_r[2] = (sm23 + sm32) / S;
  } else {
    S = Math.sqrt(1.0 + sm33 - sm11 - sm22) * 2;
    out_r[3] = (sm12 - sm21) / S;
    out_r[0] = (sm31 + sm13) / S;
    out_r[1] = (sm23 + sm32) / S;
    out_r[2] = 0.25 * S;
  }
  return out_r;
}

/**
 * Sets `out` to `T(v) · R(q) · S(s)`: scale first, then rotate (eq. 51), then
 * translate. `q` is not normalized.
 * @param out the receiving matrix
 * @param q the rotation quaternion [x, y, z, w]
 * @param v the translation vector
 * @param s the scale factors along x, y, z
 * @returns out
 */
export function fromRotationTranslationScale<T extends mat4>(
  out: T,
  q: ReadonlyQuat,
  v: ReadonlyVec3,
  s: ReadonlyVec3,
): Out<T, mat4> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  const sx = s[0];
  const sy = s[1];
  const sz = s[2];
  out[0] = (1 - (yy + zz)) * sx;
  out[1] = (xy + wz) * sx;
  out[2] = (xz - wy) * sx;
  out[3] = 0;
  out[4] = (xy - wz) * sy;
  out[5] = (1 - (xx + zz)) * sy;
  out[6] = (yz + wx) * sy;
  out[7] = 0;
  out[8] = (xz + wy) * sz;
  out[9] = (yz - wx) * sz;
  out[10] = (1 - (xx + yy)) * sz;
  out[11] = 0;
  out[12] = v[0];
  out[13] = v[1];
  out[14] = v[2];
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to `T(v) · T(o) · R(q) · S(s) · T(−o)`: scale and rotate about the
 * point `o` (the fixed-point form of eq. 27 and eq. 53), then translate by `v`.
 * `q` is not normalized.
 * @param out the receiving matrix
 * @param q the rotation quaternion [x, y, z, w]
 * @param v the translation vector
 * @param s the scale factors along x, y, z
 * @param o the origin to scale and rotate about
 * @returns out
 */
export function fromRotationTranslationScaleOrigin<T extends mat4>(
  out: T,
  q: ReadonlyQuat,
  v: ReadonlyVec3,
  s: ReadonlyVec3,
  o: ReadonlyVec3,
): Out<T, mat4> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  const sx = s[0];
  const sy = s[1];
  const sz = s[2];
  const ox = o[0];
  const oy = o[1];
  const oz = o[2];
  const out0 = (1 - (yy + zz)) * sx;
  const out1 = (xy + wz) * sx;
  const out2 = (xz - wy) * sx;
  const out4 = (xy - wz) * sy;
  const out5 = (1 - (xx + zz)) * sy;
  const out6 = (yz + wx) * sy;
  const out8 = (xz + wy) * sz;
  const out9 = (yz - wx) * sz;
  const out10 = (1 - (xx + yy)) * sz;
  out[0] = out0;
  out[1] = out1;
  out[2] = out2;
  out[3] = 0;
  out[4] = out4;
  out[5] = out5;
  out[6] = out6;
  out[7] = 0;
  out[8] = out8;
  out[9] = out9;
  out[10] = out10;
  out[11] = 0;
  out[12] = v[0] + ox - (out0 * ox + out4 * oy + out8 * oz);
  out[13] = v[1] + oy - (out1 * ox + out5 * oy + out9 * oz);
  out[14] = v[2] + oz - (out2 * ox + out6 * oy + out10 * oz);
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the rotation matrix of `q` (eq. 51), with no translation. `q` is
 * not normalized: a non-unit quaternion gives a matrix that also scales and shears.
 * @param out the receiving matrix
 * @param q the quaternion [x, y, z, w]
 * @returns out
 */
export function fromQuat<T extends mat4>(out: T, q: ReadonlyQuat): Out<T, mat4> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const yx = y * x2;
  const yy = y * y2;
  const zx = z * x2;
  const zy = z * y2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  out[0] = 1 - yy - zz;
  out[1] = yx + wz;
  out[2] = zx - wy;
  out[3] = 0;
  out[4] = yx - wz;
  out[5] = 1 - xx - zz;
  out[6] = zy + wx;
  out[7] = 0;
  out[8] = zx + wy;
  out[9] = zy - wx;
  out[10] = 1 - xx - yy;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to the perspective projection of the view frustum with the given
 * bounds on the near plane (OpenGL's glFrustum, NDC z ∈ [−1, 1]).
 *
 * Deviation from gl-matrix 3.4.4: `far = Infinity` (with a finite `near`) gives
 * the infinite-far limit `out[10] = −1`, `out[14] = −2·near`, as `perspective`
 * does, where 3.4.4 gives NaN in those two entries. Finite `far` gives 3.4.4's bits.
 * @param out the receiving matrix
 * @param left left bound on the near plane
 * @param right right bound on the near plane
 * @param bottom bottom bound on the near plane
 * @param top top bound on the near plane
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane (> near), or Infinity
 * @returns out; `left = right`, `bottom = top` or `near = far` give ±Infinity or NaN entries
 */
export function frustum<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  const rl = 1 / (right - left);
  const tb = 1 / (top - bottom);
  out[0] = near * 2 * rl;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = near * 2 * tb;
  out[6] = 0;
  out[7] = 0;
  out[8] = (right + left) * rl;
  out[9] = (top + bottom) * tb;
  out[11] = -1;
  out[12] = 0;
  out[13] = 0;
  out[15] = 0;
  if (far === Number.POSITIVE_INFINITY && Number.isFinite(near)) {
    out[10] = -1;
    out[14] = -2 * near;
  } else {
    const nf = 1 / (near - far);
    out[10] = (far + near) * nf;
    out[14] = far * near * 2 * nf;
  }
  return out;
}

/**
 * Sets `out` to a perspective projection for WebGL/OpenGL (NDC z ∈ [−1, 1]).
 * `far` null, undefined or Infinity gives the infinite projection
 * (`out[10] = −1`, `out[14] = −2·near`), exactly as gl-matrix.
 * @param out the receiving matrix
 * @param fovy vertical field of view in radians
 * @param aspect aspect ratio, width / height
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane, or null/undefined/Infinity for none
 * @returns out; `fovy = 0`, `aspect = 0` or `near = far` give ±Infinity or NaN entries
 */
export function perspectiveNO<T extends mat4>(
  out: T,
  fovy: number,
  aspect: number,
  near: number,
  far?: number | null,
): Out<T, mat4> {
  const f = 1.0 / Math.tan(fovy / 2);
  out[0] = f / aspect;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = f;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[11] = -1;
  out[12] = 0;
  out[13] = 0;
  out[15] = 0;
  if (far != null && far !== Number.POSITIVE_INFINITY) {
    const nf = 1 / (near - far);
    out[10] = (far + near) * nf;
    out[14] = 2 * far * near * nf;
  } else {
    out[10] = -1;
    out[14] = -2 * near;
  }
  return out;
}

/** Alias for {@link perspectiveNO}. */
export const perspective = perspectiveNO;

/**
 * Sets `out` to a perspective projection for WebGPU/Vulkan/Metal/DirectX
 * (NDC z ∈ [0, 1]). `far` null, undefined or Infinity gives the infinite
 * projection (`out[10] = −1`, `out[14] = −near`), exactly as gl-matrix.
 * @param out the receiving matrix
 * @param fovy vertical field of view in radians
 * @param aspect aspect ratio, width / height
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane, or null/undefined/Infinity for none
 * @returns out; `fovy = 0`, `aspect = 0` or `near = far` give ±Infinity or NaN entries
 */
export function perspectiveZO<T extends mat4>(
  out: T,
  fovy: number,
  aspect: number,
  near: number,
  far?: number | null,
): Out<T, mat4> {
  const f = 1.0 / Math.tan(fovy / 2);
  out[0] = f / aspect;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = f;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[11] = -1;
  out[12] = 0;
  out[13] = 0;
  out[15] = 0;
  if (far != null && far !== Number.POSITIVE_INFINITY) {
    const nf = 1 / (near - far);
    out[10] = far * nf;
    out[14] = far * near * nf;
  } else {
    out[10] = -1;
    out[14] = -near;
  }
  return out;
}

/**
 * Sets `out` to a perspective projection from four half-angles in degrees (the
 * WebVR field-of-view object), with NDC z ∈ [0, 1] as in gl-matrix.
 * @param out the receiving matrix
 * @param fov half-angles from the view axis, in degrees: upDegrees, downDegrees, leftDegrees, rightDegrees
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane (finite: Infinity gives NaN, as in gl-matrix)
 * @returns out; opposite angles that cancel (`left = −right`) give ±Infinity or NaN entries
 */
export function perspectiveFromFieldOfView<T extends mat4>(
  out: T,
  fov: FieldOfView,
  near: number,
  far: number,
): Out<T, mat4> {
  const upTan = Math.tan((fov.upDegrees * Math.PI) / 180.0);
  const downTan = Math.tan((fov.downDegrees * Math.PI) / 180.0);
  const leftTan = Math.tan((fov.leftDegrees * Math.PI) / 180.0);
  const rightTan = Math.tan((fov.rightDegrees * Math.PI) / 180.0);
  const xScale = 2.0 / (leftTan + rightTan);
  const yScale = 2.0 / (upTan + downTan);
  out[0] = xScale;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = yScale;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = -((leftTan - rightTan) * xScale * 0.5);
  out[9] = (upTan - downTan) * yScale * 0.5;
  out[10] = far / (near - far);
  out[11] = -1.0;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = (far * near) / (near - far);
  out[15] = 0.0;
  return out;
}

/**
 * Sets `out` to an orthographic projection for WebGL/OpenGL (NDC z ∈ [−1, 1]).
 *
 * `far = Infinity` gives `out[14] = NaN` (and `out[10] = −0`), as in gl-matrix
 * 3.4.4. Its limit, −1, would send every depth to the near plane, a projection
 * with no depth left in it, so glmx keeps 3.4.4's bits (and its speed: the check
 * cost 8% of a call). Use a finite far plane; `perspective` and `frustum` take
 * `Infinity`.
 * @param out the receiving matrix
 * @param left left bound
 * @param right right bound
 * @param bottom bottom bound
 * @param top top bound
 * @param near near bound
 * @param far far bound
 * @returns out; equal opposite bounds give ±Infinity or NaN entries
 */
export function orthoNO<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  const lr = 1 / (left - right);
  const bt = 1 / (bottom - top);
  const nf = 1 / (near - far);
  out[0] = -2 * lr;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = -2 * bt;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = 2 * nf;
  out[11] = 0;
  out[12] = (left + right) * lr;
  out[13] = (top + bottom) * bt;
  out[14] = (far + near) * nf;
  out[15] = 1;
  return out;
}

/** Alias for {@link orthoNO}. */
export const ortho = orthoNO;

/**
 * Sets `out` to an orthographic projection for WebGPU/Vulkan/Metal/DirectX
 * (NDC z ∈ [0, 1]). `far = Infinity` with a finite `near` gives `out[10] = −0`,
 * `out[14] = ∓0` (every depth at the near plane), as in gl-matrix 3.4.4.
 * @param out the receiving matrix
 * @param left left bound
 * @param right right bound
 * @param bottom bottom bound
 * @param top top bound
 * @param near near bound
 * @param far far bound
 * @returns out; equal opposite bounds give ±Infinity or NaN entries
 */
export function orthoZO<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  const lr = 1 / (left - right);
  const bt = 1 / (bottom - top);
  const nf = 1 / (near - far);
  out[0] = -2 * lr;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = -2 * bt;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = nf;
  out[11] = 0;
  out[12] = (left + right) * lr;
  out[13] = (top + bottom) * bt;
  out[14] = near * nf;
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to a view matrix: the camera at `eye` looking at `center`, with `up`
 * as the screen's up direction (the inverse of `targetTo`). The camera looks down its −z.
 * @param out the receiving matrix
 * @param eye position of the viewer
 * @param center point the viewer looks at
 * @param up the up direction (need not be unit or orthogonal to the view direction)
 * @returns out; `eye` within EPSILON (1e-6) of `center` on every axis gives the
 *   identity; `up` parallel to the view direction gives zero x and y axes
 */
export function lookAt<T extends mat4>(
  out: T,
  eye: ReadonlyVec3,
  center: ReadonlyVec3,
  up: ReadonlyVec3,
): Out<T, mat4> {
  const eyex = eye[0];
  const eyey = eye[1];
  const eyez = eye[2];
  const upx = up[0];
  const upy = up[1];
  const upz = up[2];
  const centerx = center[0];
  const centery = center[1];
  const centerz = center[2];
  // glMatrix.EPSILON as a literal: V8 folds it, where a bundled module variable is reloaded at every use
  const e = 0.000001;
  if (Math.abs(eyex - centerx) < e && Math.abs(eyey - centery) < e && Math.abs(eyez - centerz) < e) {
    return identity(out);
  }
  let z0 = eyex - centerx;
  let z1 = eyey - centery;
  let z2 = eyez - centerz;
  let len = 1 / Math.sqrt(z0 * z0 + z1 * z1 + z2 * z2);
  z0 *= len;
  z1 *= len;
  z2 *= len;
  let x0 = upy * z2 - upz * z1;
  let x1 = upz * z0 - upx * z2;
  let x2 = upx * z1 - upy * z0;
  len = Math.sqrt(x0 * x0 + x1 * x1 + x2 * x2);
  if (!len) {
    x0 = 0;
    x1 = 0;
    x2 = 0;
  } else {
    len = 1 / len;
    x0 *= len;
    x1 *= len;
    x2 *= len;
  }
  let y0 = z1 * x2 - z2 * x1;
  let y1 = z2 * x0 - z0 * x2;
  let y2 = z0 * x1 - z1 * x0;
  len = Math.sqrt(y0 * y0 + y1 * y1 + y2 * y2);
  if (!len) {
    y0 = 0;
    y1 = 0;
    y2 = 0;
  } else {
    len = 1 / len;
    y0 *= len;
    y1 *= len;
    y2 *= len;
  }
  out[0] = x0;
  out[1] = y0;
  out[2] = z0;
  out[3] = 0;
  out[4] = x1;
  out[5] = y1;
  out[6] = z1;
  out[7] = 0;
  out[8] = x2;
  out[9] = y2;
  out[10] = z2;
  out[11] = 0;
  out[12] = -(x0 * eyex + x1 * eyey + x2 * eyez);
  out[13] = -(y0 * eyex + y1 * eyey + y2 * eyez);
  out[14] = -(z0 * eyex + z1 * eyey + z2 * eyez);
  out[15] = 1;
  return out;
}

/**
 * Sets `out` to a model matrix that places an object at `eye` with its +z axis
 * pointing away from `target` (so its −z faces the target), `up` as its up
 * direction: the inverse of `lookAt`.
 * @param out the receiving matrix
 * @param eye position of the object
 * @param target point the object faces
 * @param up the up direction (need not be unit or orthogonal to the view direction)
 * @returns out; `eye = target` gives a zero 3×3 block with `eye` as translation
 *   (no identity fallback, unlike `lookAt`), and `up` parallel to the view
 *   direction gives zero x and y axes
 */
export function targetTo<T extends mat4>(
  out: T,
  eye: ReadonlyVec3,
  target: ReadonlyVec3,
  up: ReadonlyVec3,
): Out<T, mat4> {
  const eyex = eye[0];
  const eyey = eye[1];
  const eyez = eye[2];
  const upx = up[0];
  const upy = up[1];
  const upz = up[2];
  let z0 = eyex - target[0];
  let z1 = eyey - target[1];
  let z2 = eyez - target[2];
  let len = z0 * z0 + z1 * z1 + z2 * z2;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
    z0 *= len;
    z1 *= len;
    z2 *= len;
  }
  let x0 = upy * z2 - upz * z1;
  let x1 = upz * z0 - upx * z2;
  let x2 = upx * z1 - upy * z0;
  len = x0 * x0 + x1 * x1 + x2 * x2;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
    x0 *= len;
    x1 *= len;
    x2 *= len;
  }
  out[0] = x0;
  out[1] = x1;
  out[2] = x2;
  out[3] = 0;
  out[4] = z1 * x2 - z2 * x1;
  out[5] = z2 * x0 - z0 * x2;
  out[6] = z0 * x1 - z1 * x0;
  out[7] = 0;
  out[8] = z0;
  out[9] = z1;
  out[10] = z2;
  out[11] = 0;
  out[12] = eyex;
  out[13] = eyey;
  out[14] = eyez;
  out[15] = 1;
  return out;
}

/**
 * Formats `a` as gl-matrix does: `"mat4(a0, a1, …, a15)"`, column-major.
 * @param a the matrix to format
 * @returns the string
 */
export function str(a: ReadonlyMat4): string {
  return `mat4(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]}, ${a[4]}, ${a[5]}, ${a[6]}, ${a[7]}, ${a[8]}, ${a[9]}, ${a[10]}, ${a[11]}, ${a[12]}, ${a[13]}, ${a[14]}, ${a[15]})`;
}

/**
 * Computes the Frobenius norm of `a`: the square root of the sum of its squared entries.
 * @param a the matrix
 * @returns the norm (summed in index order, no overflow protection: 1e200 entries give Infinity)
 */
export function frob(a: ReadonlyMat4): number {
  return Math.sqrt(
    a[0] * a[0] +
      a[1] * a[1] +
      a[2] * a[2] +
      a[3] * a[3] +
      a[4] * a[4] +
      a[5] * a[5] +
      a[6] * a[6] +
      a[7] * a[7] +
      a[8] * a[8] +
      a[9] * a[9] +
      a[10] * a[10] +
      a[11] * a[11] +
      a[12] * a[12] +
      a[13] * a[13] +
      a[14] * a[14] +
      a[15] * a[15],
  );
}

/**
 * Adds two matrices entry by entry.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends mat4>(out: T, a: ReadonlyMat4, b: ReadonlyMat4): Out<T, mat4> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  out[4] = a[4] + b[4];
  out[5] = a[5] + b[5];
  out[6] = a[6] + b[6];
  out[7] = a[7] + b[7];
  out[8] = a[8] + b[8];
  out[9] = a[9] + b[9];
  out[10] = a[10] + b[10];
  out[11] = a[11] + b[11];
  out[12] = a[12] + b[12];
  out[13] = a[13] + b[13];
  out[14] = a[14] + b[14];
  out[15] = a[15] + b[15];
  return out;
}

/**
 * Subtracts `b` from `a` entry by entry.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the operand to subtract
 * @returns out
 */
export function subtract<T extends mat4>(out: T, a: ReadonlyMat4, b: ReadonlyMat4): Out<T, mat4> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  out[3] = a[3] - b[3];
  out[4] = a[4] - b[4];
  out[5] = a[5] - b[5];
  out[6] = a[6] - b[6];
  out[7] = a[7] - b[7];
  out[8] = a[8] - b[8];
  out[9] = a[9] - b[9];
  out[10] = a[10] - b[10];
  out[11] = a[11] - b[11];
  out[12] = a[12] - b[12];
  out[13] = a[13] - b[13];
  out[14] = a[14] - b[14];
  out[15] = a[15] - b[15];
  return out;
}

/**
 * Multiplies every entry of `a` by the scalar `b`.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param b the factor
 * @returns out
 */
export function multiplyScalar<T extends mat4>(out: T, a: ReadonlyMat4, b: number): Out<T, mat4> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
  out[4] = a[4] * b;
  out[5] = a[5] * b;
  out[6] = a[6] * b;
  out[7] = a[7] * b;
  out[8] = a[8] * b;
  out[9] = a[9] * b;
  out[10] = a[10] * b;
  out[11] = a[11] * b;
  out[12] = a[12] * b;
  out[13] = a[13] * b;
  out[14] = a[14] * b;
  out[15] = a[15] * b;
  return out;
}

/**
 * Computes `a + b · scale` entry by entry (rounded twice, not fused).
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the operand to scale
 * @param scale the factor for `b`
 * @returns out
 */
export function multiplyScalarAndAdd<T extends mat4>(
  out: T,
  a: ReadonlyMat4,
  b: ReadonlyMat4,
  scale: number,
): Out<T, mat4> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  out[3] = a[3] + b[3] * scale;
  out[4] = a[4] + b[4] * scale;
  out[5] = a[5] + b[5] * scale;
  out[6] = a[6] + b[6] * scale;
  out[7] = a[7] + b[7] * scale;
  out[8] = a[8] + b[8] * scale;
  out[9] = a[9] + b[9] * scale;
  out[10] = a[10] + b[10] * scale;
  out[11] = a[11] + b[11] * scale;
  out[12] = a[12] + b[12] * scale;
  out[13] = a[13] + b[13] * scale;
  out[14] = a[14] + b[14] * scale;
  out[15] = a[15] + b[15] * scale;
  return out;
}

/**
 * Whether two matrices have exactly the same entries (`===`: −0 equals 0, NaN equals nothing).
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if all 16 entries are `===`
 */
export function exactEquals(a: ReadonlyMat4, b: ReadonlyMat4): boolean {
  return (
    a[0] === b[0] &&
    a[1] === b[1] &&
    a[2] === b[2] &&
    a[3] === b[3] &&
    a[4] === b[4] &&
    a[5] === b[5] &&
    a[6] === b[6] &&
    a[7] === b[7] &&
    a[8] === b[8] &&
    a[9] === b[9] &&
    a[10] === b[10] &&
    a[11] === b[11] &&
    a[12] === b[12] &&
    a[13] === b[13] &&
    a[14] === b[14] &&
    a[15] === b[15]
  );
}

/**
 * Whether two matrices are approximately equal: every entry within EPSILON (1e-6)
 * absolutely up to magnitude 1, relatively above (as `glMatrix.equals`).
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if all 16 entries are close; NaN entries make it false
 */
export function equals(a: ReadonlyMat4, b: ReadonlyMat4): boolean {
  // A loop: sixteen inlined nearlyEqual calls would exceed V8's cumulative inlining budget.
  for (let i = 0; i < 16; i++) if (!nearlyEqual(a[i], b[i])) return false;
  return true;
}

/** Alias for {@link multiply}. */
export const mul = multiply;

/** Alias for {@link subtract}. */
export const sub = subtract;

// Extensions beyond gl-matrix for visibility: the frustum planes (docs/picking.md).
export * from "./extensions/frustum.js";
// Extensions beyond gl-matrix: the lecture's constructions (docs/lecture.md).
export * from "./extensions/mat4.js";
// Extensions beyond gl-matrix for WebGPU: the ZO frustum and reverse-Z (docs/webgpu.md).
export * from "./extensions/webgpu.js";
