/**
 * 3×3 matrices, as gl-matrix 3.4.4's `mat3`, bit for bit.
 *
 * Storage is column-major: index `3·c + r` holds column `c`, row `r`, so
 * `[m00, m01, m02, m10, …]` lists column 0 first. Matrices multiply column
 * vectors from the left (`p' = M · p`) and `multiply(out, a, b)` is `a · b`: `b`
 * is applied first. As a 2D transform a mat3 acts on homogeneous points
 * `(x, y, 1)`, with the translation in column 2.
 *
 * Every function reads its inputs before it writes the same elements, so `out`
 * may be any of the inputs. Element-wise functions (`add`, `copy`, `scale`, …)
 * write element `i` right after reading element `i`, as gl-matrix does; that is
 * alias-safe because nothing else reads element `i`.
 * @module mat3
 */
import { ARRAY_TYPE } from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { mat3, Out, ReadonlyMat2d, ReadonlyMat3, ReadonlyMat4, ReadonlyQuat, ReadonlyVec2 } from "./types.js";

/**
 * Creates a new identity mat3, of the array type set by `glMatrix.setMatrixArrayType`
 * (Float32Array by default).
 * @returns a new 3×3 identity matrix
 */
export function create(): mat3 {
  const out = new ARRAY_TYPE(9);
  if (ARRAY_TYPE !== Float32Array) {
    out[1] = 0;
    out[2] = 0;
    out[3] = 0;
    out[5] = 0;
    out[6] = 0;
    out[7] = 0;
  }
  out[0] = 1;
  out[4] = 1;
  out[8] = 1;
  return out;
}

/**
 * Copies the upper-left 3×3 of a mat4: its linear part without the translation,
 * the matrix that transforms direction (tangent) vectors, `t' = M t` (lecture,
 * "Transforming direction vectors and normals").
 * @param out the receiving 3×3 matrix
 * @param a the source 4×4 matrix
 * @returns out
 */
export function fromMat4<T extends mat3>(out: T, a: ReadonlyMat4): Out<T, mat3> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[4];
  out[4] = a[5];
  out[5] = a[6];
  out[6] = a[8];
  out[7] = a[9];
  out[8] = a[10];
  return out;
}

/**
 * Creates a new mat3 with the values of `a`, of the array type set by
 * `glMatrix.setMatrixArrayType`.
 * @param a the matrix to clone
 * @returns a new 3×3 matrix
 */
export function clone(a: ReadonlyMat3): mat3 {
  const out = new ARRAY_TYPE(9);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  out[6] = a[6];
  out[7] = a[7];
  out[8] = a[8];
  return out;
}

/**
 * Copies the values of one mat3 to another.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function copy<T extends mat3>(out: T, a: ReadonlyMat3): Out<T, mat3> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  out[6] = a[6];
  out[7] = a[7];
  out[8] = a[8];
  return out;
}

/**
 * Creates a new mat3 from nine values in column-major order, of the array type
 * set by `glMatrix.setMatrixArrayType`.
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m02 column 0, row 2 (index 2)
 * @param m10 column 1, row 0 (index 3)
 * @param m11 column 1, row 1 (index 4)
 * @param m12 column 1, row 2 (index 5)
 * @param m20 column 2, row 0 (index 6)
 * @param m21 column 2, row 1 (index 7)
 * @param m22 column 2, row 2 (index 8)
 * @returns a new 3×3 matrix
 */
export function fromValues(
  m00: number,
  m01: number,
  m02: number,
  m10: number,
  m11: number,
  m12: number,
  m20: number,
  m21: number,
  m22: number,
): mat3 {
  const out = new ARRAY_TYPE(9);
  out[0] = m00;
  out[1] = m01;
  out[2] = m02;
  out[3] = m10;
  out[4] = m11;
  out[5] = m12;
  out[6] = m20;
  out[7] = m21;
  out[8] = m22;
  return out;
}

/**
 * Sets the nine values of a mat3, in column-major order.
 * @param out the receiving matrix
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m02 column 0, row 2 (index 2)
 * @param m10 column 1, row 0 (index 3)
 * @param m11 column 1, row 1 (index 4)
 * @param m12 column 1, row 2 (index 5)
 * @param m20 column 2, row 0 (index 6)
 * @param m21 column 2, row 1 (index 7)
 * @param m22 column 2, row 2 (index 8)
 * @returns out
 */
export function set<T extends mat3>(
  out: T,
  m00: number,
  m01: number,
  m02: number,
  m10: number,
  m11: number,
  m12: number,
  m20: number,
  m21: number,
  m22: number,
): Out<T, mat3> {
  out[0] = m00;
  out[1] = m01;
  out[2] = m02;
  out[3] = m10;
  out[4] = m11;
  out[5] = m12;
  out[6] = m20;
  out[7] = m21;
  out[8] = m22;
  return out;
}

/**
 * Sets a mat3 to the identity matrix.
 * @param out the receiving matrix
 * @returns out
 */
export function identity<T extends mat3>(out: T): Out<T, mat3> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 1;
  out[5] = 0;
  out[6] = 0;
  out[7] = 0;
  out[8] = 1;
  return out;
}

/**
 * Transposes a mat3 (rows become columns). For a rotation this is its inverse
 * (eqs. 4–7: `R(−θ) = Rᵀ`).
 * @param out the receiving matrix; may be `a`, then only the off-diagonal entries are written
 * @param a the source matrix
 * @returns out
 */
export function transpose<T extends mat3>(out: T, a: ReadonlyMat3): Out<T, mat3> {
  if (out === a) {
    const a01 = a[1];
    const a02 = a[2];
    const a12 = a[5];
    out[1] = a[3];
    out[2] = a[6];
    out[3] = a01;
    out[5] = a[7];
    out[6] = a02;
    out[7] = a12;
  } else {
    out[0] = a[0];
    out[1] = a[3];
    out[2] = a[6];
    out[3] = a[1];
    out[4] = a[4];
    out[5] = a[7];
    out[6] = a[2];
    out[7] = a[5];
    out[8] = a[8];
  }
  return out;
}

/**
 * Inverts a mat3 by its adjugate over its determinant.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out, or null (out not written) if the determinant is 0 or NaN; a nearly
 * singular matrix gives huge or non-finite entries
 */
export function invert<T extends mat3>(out: T, a: ReadonlyMat3): Out<T, mat3> | null {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  const b01 = a22 * a11 - a12 * a21;
  const b11 = -a22 * a10 + a12 * a20;
  const b21 = a21 * a10 - a11 * a20;
  let det = a00 * b01 + a01 * b11 + a02 * b21;
  if (!det) return null;
  det = 1.0 / det;
  out[0] = b01 * det;
  out[1] = (-a22 * a01 + a02 * a21) * det;
  out[2] = (a12 * a01 - a02 * a11) * det;
  out[3] = b11 * det;
  out[4] = (a22 * a00 - a02 * a20) * det;
  out[5] = (-a12 * a00 + a02 * a10) * det;
  out[6] = b21 * det;
  out[7] = (-a21 * a00 + a01 * a20) * det;
  out[8] = (a11 * a00 - a01 * a10) * det;
  return out;
}

/**
 * Computes the adjugate (transposed cofactor matrix) of a mat3: `det(a) · a⁻¹`,
 * defined also for a singular matrix.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function adjoint<T extends mat3>(out: T, a: ReadonlyMat3): Out<T, mat3> {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  out[0] = a11 * a22 - a12 * a21;
  out[1] = a02 * a21 - a01 * a22;
  out[2] = a01 * a12 - a02 * a11;
  out[3] = a12 * a20 - a10 * a22;
  out[4] = a00 * a22 - a02 * a20;
  out[5] = a02 * a10 - a00 * a12;
  out[6] = a10 * a21 - a11 * a20;
  out[7] = a01 * a20 - a00 * a21;
  out[8] = a00 * a11 - a01 * a10;
  return out;
}

/**
 * Computes the determinant of a mat3, by cofactor expansion along column 0.
 * @param a the source matrix
 * @returns the determinant (0 for a singular matrix, up to rounding)
 */
export function determinant(a: ReadonlyMat3): number {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  return a00 * (a22 * a11 - a12 * a21) + a01 * (-a22 * a10 + a12 * a20) + a02 * (a21 * a10 - a11 * a20);
}

/**
 * Multiplies two mat3s: `out = a · b`, the transform that applies `b` first,
 * then `a` (lecture, "Conventions").
 * @param out the receiving matrix
 * @param a the left operand
 * @param b the right operand
 * @returns out
 */
export function multiply<T extends mat3>(out: T, a: ReadonlyMat3, b: ReadonlyMat3): Out<T, mat3> {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  const b00 = b[0];
  const b01 = b[1];
  const b02 = b[2];
  const b10 = b[3];
  const b11 = b[4];
  const b12 = b[5];
  const b20 = b[6];
  const b21 = b[7];
  const b22 = b[8];
  out[0] = b00 * a00 + b01 * a10 + b02 * a20;
  out[1] = b00 * a01 + b01 * a11 + b02 * a21;
  out[2] = b00 * a02 + b01 * a12 + b02 * a22;
  out[3] = b10 * a00 + b11 * a10 + b12 * a20;
  out[4] = b10 * a01 + b11 * a11 + b12 * a21;
  out[5] = b10 * a02 + b11 * a12 + b12 * a22;
  out[6] = b20 * a00 + b21 * a10 + b22 * a20;
  out[7] = b20 * a01 + b21 * a11 + b22 * a21;
  out[8] = b20 * a02 + b21 * a12 + b22 * a22;
  return out;
}

/**
 * Translates a 2D transform: `out = a · T(v)`, with `T(v)` the homogeneous 2D
 * translation (eqs. 1–3 in the plane), so `v` is applied before `a`.
 * @param out the receiving matrix
 * @param a the matrix to translate
 * @param v the translation (x, y)
 * @returns out
 */
export function translate<T extends mat3>(out: T, a: ReadonlyMat3, v: ReadonlyVec2): Out<T, mat3> {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  const x = v[0];
  const y = v[1];
  out[0] = a00;
  out[1] = a01;
  out[2] = a02;
  out[3] = a10;
  out[4] = a11;
  out[5] = a12;
  out[6] = x * a00 + y * a10 + a20;
  out[7] = x * a01 + y * a11 + a21;
  out[8] = x * a02 + y * a12 + a22;
  return out;
}

/**
 * Rotates a 2D transform: `out = a · R(rad)`, with `R` the counter-clockwise
 * rotation in the xy plane (`Rz` of eqs. 4–7), applied before `a`.
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotate<T extends mat3>(out: T, a: ReadonlyMat3, rad: number): Out<T, mat3> {
  const a00 = a[0];
  const a01 = a[1];
  const a02 = a[2];
  const a10 = a[3];
  const a11 = a[4];
  const a12 = a[5];
  const a20 = a[6];
  const a21 = a[7];
  const a22 = a[8];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c * a00 + s * a10;
  out[1] = c * a01 + s * a11;
  out[2] = c * a02 + s * a12;
  out[3] = c * a10 - s * a00;
  out[4] = c * a11 - s * a01;
  out[5] = c * a12 - s * a02;
  out[6] = a20;
  out[7] = a21;
  out[8] = a22;
  return out;
}

/**
 * Scales a 2D transform: `out = a · S(v)` (eqs. 24–26 in the plane): column 0
 * times `v[0]`, column 1 times `v[1]`, column 2 unchanged.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param v the scale factors (x, y)
 * @returns out
 */
export function scale<T extends mat3>(out: T, a: ReadonlyMat3, v: ReadonlyVec2): Out<T, mat3> {
  const x = v[0];
  const y = v[1];
  out[0] = x * a[0];
  out[1] = x * a[1];
  out[2] = x * a[2];
  out[3] = y * a[3];
  out[4] = y * a[4];
  out[5] = y * a[5];
  out[6] = a[6];
  out[7] = a[7];
  out[8] = a[8];
  return out;
}

/**
 * Sets a mat3 to the homogeneous 2D translation `T(v)` (eqs. 1–3 in the plane);
 * the same as `translate(identity(out), out, v)`, faster.
 * @param out the receiving matrix
 * @param v the translation (x, y)
 * @returns out
 */
export function fromTranslation<T extends mat3>(out: T, v: ReadonlyVec2): Out<T, mat3> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 1;
  out[5] = 0;
  out[6] = v[0];
  out[7] = v[1];
  out[8] = 1;
  return out;
}

/**
 * Sets a mat3 to the counter-clockwise rotation by `rad` in the xy plane (`Rz` of
 * eqs. 4–7); the same as `rotate(identity(out), out, rad)`, faster.
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromRotation<T extends mat3>(out: T, rad: number): Out<T, mat3> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c;
  out[1] = s;
  out[2] = 0;
  out[3] = -s;
  out[4] = c;
  out[5] = 0;
  out[6] = 0;
  out[7] = 0;
  out[8] = 1;
  return out;
}

/**
 * Sets a mat3 to the 2D scaling `S(v)` (eqs. 24–26 in the plane); the same as
 * `scale(identity(out), out, v)`, faster.
 * @param out the receiving matrix
 * @param v the scale factors (x, y)
 * @returns out
 */
export function fromScaling<T extends mat3>(out: T, v: ReadonlyVec2): Out<T, mat3> {
  out[0] = v[0];
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = v[1];
  out[5] = 0;
  out[6] = 0;
  out[7] = 0;
  out[8] = 1;
  return out;
}

/**
 * Expands a mat2d `[a, b, c, d, tx, ty]` to the 3×3 matrix it stands for, with
 * the last row `(0, 0, 1)`.
 * @param out the receiving matrix
 * @param a the 2×3 matrix
 * @returns out
 */
export function fromMat2d<T extends mat3>(out: T, a: ReadonlyMat2d): Out<T, mat3> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = 0;
  out[3] = a[2];
  out[4] = a[3];
  out[5] = 0;
  out[6] = a[4];
  out[7] = a[5];
  out[8] = 1;
  return out;
}

/**
 * Sets a mat3 to the rotation of a unit quaternion `q = [x, y, z, w]` (eq. 51).
 * `q` is not normalized first: a non-unit quaternion gives a matrix that is not
 * orthogonal, and the zero quaternion gives the identity.
 * @param out the receiving matrix
 * @param q the quaternion, scalar part last
 * @returns out
 */
export function fromQuat<T extends mat3>(out: T, q: ReadonlyQuat): Out<T, mat3> {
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
  out[3] = yx - wz;
  out[6] = zx + wy;
  out[1] = yx + wz;
  out[4] = 1 - xx - zz;
  out[7] = zy - wx;
  out[2] = zx - wy;
  out[5] = zy + wx;
  out[8] = 1 - xx - yy;
  return out;
}

// Defined in its own module so that the WGSL extension imports it from there, not from here.
export { normalFromMat4 } from "./normal-matrix.js";

/**
 * Sets a mat3 to the 2D projection from pixel coordinates (origin top left, y
 * down, `0…width` × `0…height`) to clip space (`−1…1`, y up):
 * `x' = 2x/width − 1`, `y' = 1 − 2y/height`.
 * @param out the receiving matrix
 * @param width width of the drawing area
 * @param height height of the drawing area
 * @returns out; a zero width or height gives ±Infinity in that entry
 */
export function projection<T extends mat3>(out: T, width: number, height: number): Out<T, mat3> {
  out[0] = 2 / width;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = -2 / height;
  out[5] = 0;
  out[6] = -1;
  out[7] = 1;
  out[8] = 1;
  return out;
}

/**
 * Formats a mat3 as `"mat3(a0, a1, …, a8)"`, in storage (column-major) order.
 * @param a the matrix
 * @returns the string
 */
export function str(a: ReadonlyMat3): string {
  return `mat3(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]}, ${a[4]}, ${a[5]}, ${a[6]}, ${a[7]}, ${a[8]})`;
}

/**
 * Computes the Frobenius norm of a mat3, `√(Σ aᵢ²)`, without rescaling: entries
 * beyond about 1e154 overflow to Infinity.
 * @param a the matrix
 * @returns the norm
 */
export function frob(a: ReadonlyMat3): number {
  return Math.sqrt(
    a[0] * a[0] +
      a[1] * a[1] +
      a[2] * a[2] +
      a[3] * a[3] +
      a[4] * a[4] +
      a[5] * a[5] +
      a[6] * a[6] +
      a[7] * a[7] +
      a[8] * a[8],
  );
}

/**
 * Adds two mat3s element-wise.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends mat3>(out: T, a: ReadonlyMat3, b: ReadonlyMat3): Out<T, mat3> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  out[4] = a[4] + b[4];
  out[5] = a[5] + b[5];
  out[6] = a[6] + b[6];
  out[7] = a[7] + b[7];
  out[8] = a[8] + b[8];
  return out;
}

/**
 * Subtracts `b` from `a` element-wise.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the matrix to subtract
 * @returns out
 */
export function subtract<T extends mat3>(out: T, a: ReadonlyMat3, b: ReadonlyMat3): Out<T, mat3> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  out[3] = a[3] - b[3];
  out[4] = a[4] - b[4];
  out[5] = a[5] - b[5];
  out[6] = a[6] - b[6];
  out[7] = a[7] - b[7];
  out[8] = a[8] - b[8];
  return out;
}

/**
 * Multiplies each element of a mat3 by a scalar.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param b the scalar
 * @returns out
 */
export function multiplyScalar<T extends mat3>(out: T, a: ReadonlyMat3, b: number): Out<T, mat3> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
  out[4] = a[4] * b;
  out[5] = a[5] * b;
  out[6] = a[6] * b;
  out[7] = a[7] * b;
  out[8] = a[8] * b;
  return out;
}

/**
 * Adds `b · scale` to `a` element-wise: `out = a + b · scale`.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the second operand
 * @param scale the factor for `b`'s elements
 * @returns out
 */
export function multiplyScalarAndAdd<T extends mat3>(
  out: T,
  a: ReadonlyMat3,
  b: ReadonlyMat3,
  scale: number,
): Out<T, mat3> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  out[3] = a[3] + b[3] * scale;
  out[4] = a[4] + b[4] * scale;
  out[5] = a[5] + b[5] * scale;
  out[6] = a[6] + b[6] * scale;
  out[7] = a[7] + b[7] * scale;
  out[8] = a[8] + b[8] * scale;
  return out;
}

/**
 * Whether two mat3s have exactly the same elements (`===`: NaN equals nothing,
 * `0` equals `−0`).
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if all nine elements are `===`
 */
export function exactEquals(a: ReadonlyMat3, b: ReadonlyMat3): boolean {
  return (
    a[0] === b[0] &&
    a[1] === b[1] &&
    a[2] === b[2] &&
    a[3] === b[3] &&
    a[4] === b[4] &&
    a[5] === b[5] &&
    a[6] === b[6] &&
    a[7] === b[7] &&
    a[8] === b[8]
  );
}

/**
 * Whether two mat3s are approximately equal: each pair of elements within
 * `glMatrix.EPSILON` absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)` for every element
 */
export function equals(a: ReadonlyMat3, b: ReadonlyMat3): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const a6 = a[6];
  const a7 = a[7];
  const a8 = a[8];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  const b6 = b[6];
  const b7 = b[7];
  const b8 = b[8];
  return (
    nearlyEqual(a0, b0) &&
    nearlyEqual(a1, b1) &&
    nearlyEqual(a2, b2) &&
    nearlyEqual(a3, b3) &&
    nearlyEqual(a4, b4) &&
    nearlyEqual(a5, b5) &&
    nearlyEqual(a6, b6) &&
    nearlyEqual(a7, b7) &&
    nearlyEqual(a8, b8)
  );
}

/** Alias for {@link multiply}: `out = a · b`. */
export const mul = multiply;

/** Alias for {@link subtract}: `out = a − b`. */
export const sub = subtract;

// Extensions beyond gl-matrix: the lecture's constructions (docs/lecture.md).
export * from "./extensions/mat3.js";

// Extensions beyond gl-matrix for WebGPU: WGSL's padded mat3x3<f32> (docs/webgpu.md).
export * from "./extensions/wgsl.js";
