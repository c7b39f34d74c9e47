/**
 * 2×2 matrices, as gl-matrix 3.4.4's `mat2`, bit for bit.
 *
 * Storage is column-major: `[m00, m01, m10, m11]` is column 0 (`m00`, `m01`)
 * then column 1, so index `2·c + r` holds column `c`, row `r`. Matrices multiply
 * column vectors from the left and `multiply(out, a, b)` is `a · b`: `b` is
 * applied first.
 *
 * Every function reads its inputs before it writes the same elements, so `out`
 * may be any of the inputs (`LDU` keeps gl-matrix's order, see there).
 * Element-wise functions write element `i` right after reading element `i`, as
 * gl-matrix does; that is alias-safe because nothing else reads element `i`.
 * @module mat2
 */
import { ARRAY_TYPE } from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { mat2, Out, ReadonlyMat2, ReadonlyVec2 } from "./types.js";

/**
 * Creates a new identity mat2, of the array type set by `glMatrix.setMatrixArrayType`
 * (Float32Array by default).
 * @returns a new 2×2 identity matrix
 */
export function create(): mat2 {
  const out = new ARRAY_TYPE(4);
  if (ARRAY_TYPE !== Float32Array) {
    out[1] = 0;
    out[2] = 0;
  }
  out[0] = 1;
  out[3] = 1;
  return out;
}

/**
 * Creates a new mat2 with the values of `a`, of the array type set by
 * `glMatrix.setMatrixArrayType`.
 * @param a the matrix to clone
 * @returns a new 2×2 matrix
 */
export function clone(a: ReadonlyMat2): mat2 {
  const out = new ARRAY_TYPE(4);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/**
 * Copies the values of one mat2 to another.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function copy<T extends mat2>(out: T, a: ReadonlyMat2): Out<T, mat2> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/**
 * Sets a mat2 to the identity matrix.
 * @param out the receiving matrix
 * @returns out
 */
export function identity<T extends mat2>(out: T): Out<T, mat2> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/**
 * Creates a new mat2 from four values in column-major order, of the array type
 * set by `glMatrix.setMatrixArrayType`.
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m10 column 1, row 0 (index 2)
 * @param m11 column 1, row 1 (index 3)
 * @returns a new 2×2 matrix
 */
export function fromValues(m00: number, m01: number, m10: number, m11: number): mat2 {
  const out = new ARRAY_TYPE(4);
  out[0] = m00;
  out[1] = m01;
  out[2] = m10;
  out[3] = m11;
  return out;
}

/**
 * Sets the four values of a mat2, in column-major order.
 * @param out the receiving matrix
 * @param m00 column 0, row 0 (index 0)
 * @param m01 column 0, row 1 (index 1)
 * @param m10 column 1, row 0 (index 2)
 * @param m11 column 1, row 1 (index 3)
 * @returns out
 */
export function set<T extends mat2>(out: T, m00: number, m01: number, m10: number, m11: number): Out<T, mat2> {
  out[0] = m00;
  out[1] = m01;
  out[2] = m10;
  out[3] = m11;
  return out;
}

/**
 * Transposes a mat2 (rows become columns). For a rotation this is its inverse.
 * @param out the receiving matrix; may be `a`, then only the off-diagonal entries are written
 * @param a the source matrix
 * @returns out
 */
export function transpose<T extends mat2>(out: T, a: ReadonlyMat2): Out<T, mat2> {
  if (out === a) {
    const a1 = a[1];
    out[1] = a[2];
    out[2] = a1;
  } else {
    out[0] = a[0];
    out[1] = a[2];
    out[2] = a[1];
    out[3] = a[3];
  }
  return out;
}

/**
 * Inverts a mat2: its adjugate over its determinant `a0·a3 − a2·a1`.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out, or null (out not written) if the determinant is 0 or NaN; a nearly
 * singular matrix gives huge or non-finite entries
 */
export function invert<T extends mat2>(out: T, a: ReadonlyMat2): Out<T, mat2> | null {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  let det = a0 * a3 - a2 * a1;
  if (!det) return null;
  det = 1.0 / det;
  out[0] = a3 * det;
  out[1] = -a1 * det;
  out[2] = -a2 * det;
  out[3] = a0 * det;
  return out;
}

/**
 * Computes the adjugate of a mat2, `[a3, −a1, −a2, a0]`: `det(a) · a⁻¹`, defined
 * also for a singular matrix.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function adjoint<T extends mat2>(out: T, a: ReadonlyMat2): Out<T, mat2> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  out[0] = a3;
  out[1] = -a1;
  out[2] = -a2;
  out[3] = a0;
  return out;
}

/**
 * Computes the determinant of a mat2, `a0·a3 − a2·a1`.
 * @param a the source matrix
 * @returns the determinant (0 for a singular matrix, up to rounding)
 */
export function determinant(a: ReadonlyMat2): number {
  return a[0] * a[3] - a[2] * a[1];
}

/**
 * Multiplies two mat2s: `out = a · b`, the transform that applies `b` first,
 * then `a`.
 * @param out the receiving matrix
 * @param a the left operand
 * @param b the right operand
 * @returns out
 */
export function multiply<T extends mat2>(out: T, a: ReadonlyMat2, b: ReadonlyMat2): Out<T, mat2> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  out[0] = a0 * b0 + a2 * b1;
  out[1] = a1 * b0 + a3 * b1;
  out[2] = a0 * b2 + a2 * b3;
  out[3] = a1 * b2 + a3 * b3;
  return out;
}

/**
 * Rotates a mat2: `out = a · R(rad)`, with `R` the counter-clockwise rotation in
 * the plane (`Rz` of eqs. 4–7), applied before `a`.
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotate<T extends mat2>(out: T, a: ReadonlyMat2, rad: number): Out<T, mat2> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = a0 * c + a2 * s;
  out[1] = a1 * c + a3 * s;
  out[2] = a0 * -s + a2 * c;
  out[3] = a1 * -s + a3 * c;
  return out;
}

/**
 * Scales a mat2: `out = a · S(v)` (eqs. 24–26 in the plane): column 0 times
 * `v[0]`, column 1 times `v[1]`.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param v the scale factors (x, y)
 * @returns out
 */
export function scale<T extends mat2>(out: T, a: ReadonlyMat2, v: ReadonlyVec2): Out<T, mat2> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const v0 = v[0];
  const v1 = v[1];
  out[0] = a0 * v0;
  out[1] = a1 * v0;
  out[2] = a2 * v1;
  out[3] = a3 * v1;
  return out;
}

/**
 * Sets a mat2 to the counter-clockwise rotation by `rad` in the plane (`Rz` of
 * eqs. 4–7); the same as `rotate(identity(out), out, rad)`, faster.
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromRotation<T extends mat2>(out: T, rad: number): Out<T, mat2> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c;
  out[1] = s;
  out[2] = -s;
  out[3] = c;
  return out;
}

/**
 * Sets a mat2 to the scaling `S(v)` (eqs. 24–26 in the plane); the same as
 * `scale(identity(out), out, v)`, faster.
 * @param out the receiving matrix
 * @param v the scale factors (x, y)
 * @returns out
 */
export function fromScaling<T extends mat2>(out: T, v: ReadonlyVec2): Out<T, mat2> {
  out[0] = v[0];
  out[1] = 0;
  out[2] = 0;
  out[3] = v[1];
  return out;
}

/**
 * Formats a mat2 as `"mat2(a0, a1, a2, a3)"`, in storage (column-major) order.
 * @param a the matrix
 * @returns the string
 */
export function str(a: ReadonlyMat2): string {
  return `mat2(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]})`;
}

/**
 * Computes the Frobenius norm of a mat2, `√(Σ aᵢ²)`, without rescaling: entries
 * beyond about 1e154 overflow to Infinity.
 * @param a the matrix
 * @returns the norm
 */
export function frob(a: ReadonlyMat2): number {
  return Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
}

/**
 * gl-matrix's partial "LDU" step, kept as gl-matrix 3.4.4 has it; it is not a
 * complete L·D·U factorization. It writes exactly `L[2] = a[2] / a[0]`,
 * `U[0] = a[0]`, `U[1] = a[1]` and then `U[3] = a[3] − L[2] · U[1]`, reading
 * `L[2]` and `U[1]` back from the arrays (so rounded to their precision); `D`
 * and the other entries of `L` and `U` are left as they were. `a[0] = 0` gives
 * ±Infinity or NaN in `L[2]` and `U[3]`.
 * @param L the receiving "lower" matrix (only index 2 is written)
 * @param D the "diagonal" matrix (not written)
 * @param U the receiving "upper" matrix (indices 0, 1 and 3 are written)
 * @param a the matrix to factorize
 * @returns the array `[L, D, U]` of the three argument objects
 */
export function LDU<TL extends mat2, TD extends ReadonlyMat2, TU extends mat2>(
  L: TL,
  D: TD,
  U: TU,
  a: ReadonlyMat2,
): [Out<TL, mat2>, Out<TD, ReadonlyMat2>, Out<TU, mat2>] {
  L[2] = a[2] / a[0];
  U[0] = a[0];
  U[1] = a[1];
  U[3] = a[3] - L[2] * U[1];
  return [L, D, U];
}

/**
 * Adds two mat2s element-wise.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends mat2>(out: T, a: ReadonlyMat2, b: ReadonlyMat2): Out<T, mat2> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  return out;
}

/**
 * Subtracts `b` from `a` element-wise.
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the matrix to subtract
 * @returns out
 */
export function subtract<T extends mat2>(out: T, a: ReadonlyMat2, b: ReadonlyMat2): Out<T, mat2> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  out[3] = a[3] - b[3];
  return out;
}

/**
 * Whether two mat2s have exactly the same elements (`===`: NaN equals nothing,
 * `0` equals `−0`).
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if all four elements are `===`
 */
export function exactEquals(a: ReadonlyMat2, b: ReadonlyMat2): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
}

/**
 * Whether two mat2s are approximately equal: each pair of elements within
 * `glMatrix.EPSILON` absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)` for every element
 */
export function equals(a: ReadonlyMat2, b: ReadonlyMat2): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  return nearlyEqual(a0, b0) && nearlyEqual(a1, b1) && nearlyEqual(a2, b2) && nearlyEqual(a3, b3);
}

/**
 * Multiplies each element of a mat2 by a scalar.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param b the scalar
 * @returns out
 */
export function multiplyScalar<T extends mat2>(out: T, a: ReadonlyMat2, b: number): Out<T, mat2> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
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
export function multiplyScalarAndAdd<T extends mat2>(
  out: T,
  a: ReadonlyMat2,
  b: ReadonlyMat2,
  scale: number,
): Out<T, mat2> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  out[3] = a[3] + b[3] * scale;
  return out;
}

/** Alias for {@link multiply}: `out = a · b`. */
export const mul = multiply;

/** Alias for {@link subtract}: `out = a − b`. */
export const sub = subtract;
