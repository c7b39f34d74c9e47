/**
 * 2D affine transforms in six numbers, as gl-matrix 3.4.4's `mat2d`, bit for bit.
 *
 * A mat2d `[a, b, c, d, tx, ty]` stands for the 3×3 matrix with columns
 * `(a, b, 0)`, `(c, d, 0)` and `(tx, ty, 1)` (column-major, like mat3): it maps
 * the point `(x, y)` to `(a·x + c·y + tx, b·x + d·y + ty)`. The last row
 * `(0, 0, 1)` is not stored. `multiply(out, a, b)` is `a · b`: `b` is applied first.
 *
 * Every function reads its inputs before it writes the same elements, so `out`
 * may be any of the inputs. Element-wise functions write element `i` right after
 * reading element `i`, as gl-matrix does; that is alias-safe because nothing
 * else reads element `i`.
 * @module mat2d
 */
import { ARRAY_TYPE } from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { mat2d, Out, ReadonlyMat2d, ReadonlyVec2 } from "./types.js";

/**
 * Creates a new identity mat2d, of the array type set by `glMatrix.setMatrixArrayType`
 * (Float32Array by default).
 * @returns a new identity `[1, 0, 0, 1, 0, 0]`
 */
export function create(): mat2d {
  const out = new ARRAY_TYPE(6);
  if (ARRAY_TYPE !== Float32Array) {
    out[1] = 0;
    out[2] = 0;
    out[4] = 0;
    out[5] = 0;
  }
  out[0] = 1;
  out[3] = 1;
  return out;
}

/**
 * Creates a new mat2d with the values of `a`, of the array type set by
 * `glMatrix.setMatrixArrayType`.
 * @param a the matrix to clone
 * @returns a new mat2d
 */
export function clone(a: ReadonlyMat2d): mat2d {
  const out = new ARRAY_TYPE(6);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  return out;
}

/**
 * Copies the values of one mat2d to another.
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out
 */
export function copy<T extends mat2d>(out: T, a: ReadonlyMat2d): Out<T, mat2d> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  return out;
}

/**
 * Sets a mat2d to the identity `[1, 0, 0, 1, 0, 0]`.
 * @param out the receiving matrix
 * @returns out
 */
export function identity<T extends mat2d>(out: T): Out<T, mat2d> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  out[4] = 0;
  out[5] = 0;
  return out;
}

/**
 * Creates a new mat2d `[a, b, c, d, tx, ty]`, of the array type set by
 * `glMatrix.setMatrixArrayType`.
 * @param a component a (index 0)
 * @param b component b (index 1)
 * @param c component c (index 2)
 * @param d component d (index 3)
 * @param tx translation x (index 4)
 * @param ty translation y (index 5)
 * @returns a new mat2d
 */
export function fromValues(a: number, b: number, c: number, d: number, tx: number, ty: number): mat2d {
  const out = new ARRAY_TYPE(6);
  out[0] = a;
  out[1] = b;
  out[2] = c;
  out[3] = d;
  out[4] = tx;
  out[5] = ty;
  return out;
}

/**
 * Sets the six values of a mat2d to `[a, b, c, d, tx, ty]`.
 * @param out the receiving matrix
 * @param a component a (index 0)
 * @param b component b (index 1)
 * @param c component c (index 2)
 * @param d component d (index 3)
 * @param tx translation x (index 4)
 * @param ty translation y (index 5)
 * @returns out
 */
export function set<T extends mat2d>(
  out: T,
  a: number,
  b: number,
  c: number,
  d: number,
  tx: number,
  ty: number,
): Out<T, mat2d> {
  out[0] = a;
  out[1] = b;
  out[2] = c;
  out[3] = d;
  out[4] = tx;
  out[5] = ty;
  return out;
}

/**
 * Inverts a mat2d: the inverse of its linear part `[a, b, c, d]`, and the
 * translation that undoes `(tx, ty)` (a pure translation `T(t)` gives `T(−t)`,
 * eqs. 1–3).
 * @param out the receiving matrix
 * @param a the source matrix
 * @returns out, or null (out not written) if the determinant `a·d − b·c` is 0 or
 * NaN; a nearly singular matrix gives huge or non-finite entries
 */
export function invert<T extends mat2d>(out: T, a: ReadonlyMat2d): Out<T, mat2d> | null {
  const aa = a[0];
  const ab = a[1];
  const ac = a[2];
  const ad = a[3];
  const atx = a[4];
  const aty = a[5];
  let det = aa * ad - ab * ac;
  if (!det) return null;
  det = 1.0 / det;
  out[0] = ad * det;
  out[1] = -ab * det;
  out[2] = -ac * det;
  out[3] = aa * det;
  out[4] = (ac * aty - ad * atx) * det;
  out[5] = (ab * atx - aa * aty) * det;
  return out;
}

/**
 * Computes the determinant of a mat2d, `a·d − b·c` (that of its 3×3 form).
 * @param a the source matrix
 * @returns the determinant (0 for a singular linear part, up to rounding)
 */
export function determinant(a: ReadonlyMat2d): number {
  return a[0] * a[3] - a[1] * a[2];
}

/**
 * Multiplies two mat2ds as their 3×3 forms: `out = a · b`, the transform that
 * applies `b` first, then `a`.
 * @param out the receiving matrix
 * @param a the left operand
 * @param b the right operand
 * @returns out
 */
export function multiply<T extends mat2d>(out: T, a: ReadonlyMat2d, b: ReadonlyMat2d): Out<T, mat2d> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  out[0] = a0 * b0 + a2 * b1;
  out[1] = a1 * b0 + a3 * b1;
  out[2] = a0 * b2 + a2 * b3;
  out[3] = a1 * b2 + a3 * b3;
  out[4] = a0 * b4 + a2 * b5 + a4;
  out[5] = a1 * b4 + a3 * b5 + a5;
  return out;
}

/**
 * Rotates a mat2d: `out = a · R(rad)`, with `R` the counter-clockwise rotation
 * about the origin (`Rz` of eqs. 4–7), applied before `a`; the translation is kept.
 * @param out the receiving matrix
 * @param a the matrix to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotate<T extends mat2d>(out: T, a: ReadonlyMat2d, rad: number): Out<T, mat2d> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = a0 * c + a2 * s;
  out[1] = a1 * c + a3 * s;
  out[2] = a0 * -s + a2 * c;
  out[3] = a1 * -s + a3 * c;
  out[4] = a4;
  out[5] = a5;
  return out;
}

/**
 * Scales a mat2d: `out = a · S(v)` (eqs. 24–26 in the plane), applied before
 * `a`; the translation is kept.
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param v the scale factors (x, y)
 * @returns out
 */
export function scale<T extends mat2d>(out: T, a: ReadonlyMat2d, v: ReadonlyVec2): Out<T, mat2d> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const v0 = v[0];
  const v1 = v[1];
  out[0] = a0 * v0;
  out[1] = a1 * v0;
  out[2] = a2 * v1;
  out[3] = a3 * v1;
  out[4] = a4;
  out[5] = a5;
  return out;
}

/**
 * Translates a mat2d: `out = a · T(v)` (eqs. 1–3 in the plane), so `v` is
 * applied before `a`: the new translation is `a` applied to the point `v`.
 * @param out the receiving matrix
 * @param a the matrix to translate
 * @param v the translation (x, y)
 * @returns out
 */
export function translate<T extends mat2d>(out: T, a: ReadonlyMat2d, v: ReadonlyVec2): Out<T, mat2d> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const v0 = v[0];
  const v1 = v[1];
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a0 * v0 + a2 * v1 + a4;
  out[5] = a1 * v0 + a3 * v1 + a5;
  return out;
}

/**
 * Sets a mat2d to the counter-clockwise rotation by `rad` about the origin
 * (`Rz` of eqs. 4–7); the same as `rotate(identity(out), out, rad)`, faster.
 * @param out the receiving matrix
 * @param rad the angle in radians
 * @returns out
 */
export function fromRotation<T extends mat2d>(out: T, rad: number): Out<T, mat2d> {
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  out[0] = c;
  out[1] = s;
  out[2] = -s;
  out[3] = c;
  out[4] = 0;
  out[5] = 0;
  return out;
}

/**
 * Sets a mat2d to the scaling `S(v)` about the origin (eqs. 24–26 in the plane);
 * the same as `scale(identity(out), out, v)`, faster.
 * @param out the receiving matrix
 * @param v the scale factors (x, y)
 * @returns out
 */
export function fromScaling<T extends mat2d>(out: T, v: ReadonlyVec2): Out<T, mat2d> {
  out[0] = v[0];
  out[1] = 0;
  out[2] = 0;
  out[3] = v[1];
  out[4] = 0;
  out[5] = 0;
  return out;
}

/**
 * Sets a mat2d to the translation `T(v)` (eqs. 1–3 in the plane); the same as
 * `translate(identity(out), out, v)`, faster.
 * @param out the receiving matrix
 * @param v the translation (x, y)
 * @returns out
 */
export function fromTranslation<T extends mat2d>(out: T, v: ReadonlyVec2): Out<T, mat2d> {
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  out[4] = v[0];
  out[5] = v[1];
  return out;
}

/**
 * Formats a mat2d as `"mat2d(a, b, c, d, tx, ty)"`.
 * @param a the matrix
 * @returns the string
 */
export function str(a: ReadonlyMat2d): string {
  return `mat2d(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]}, ${a[4]}, ${a[5]})`;
}

/**
 * Computes the Frobenius norm of the 3×3 form of a mat2d, `√(Σ aᵢ² + 1)` (the 1
 * is the implicit bottom-right entry), without rescaling: entries beyond about
 * 1e154 overflow to Infinity.
 * @param a the matrix
 * @returns the norm, at least 1 for finite input
 */
export function frob(a: ReadonlyMat2d): number {
  return Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3] + a[4] * a[4] + a[5] * a[5] + 1);
}

/**
 * Adds two mat2ds element-wise (all six stored values).
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends mat2d>(out: T, a: ReadonlyMat2d, b: ReadonlyMat2d): Out<T, mat2d> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  out[4] = a[4] + b[4];
  out[5] = a[5] + b[5];
  return out;
}

/**
 * Subtracts `b` from `a` element-wise (all six stored values).
 * @param out the receiving matrix
 * @param a the first operand
 * @param b the matrix to subtract
 * @returns out
 */
export function subtract<T extends mat2d>(out: T, a: ReadonlyMat2d, b: ReadonlyMat2d): Out<T, mat2d> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  out[3] = a[3] - b[3];
  out[4] = a[4] - b[4];
  out[5] = a[5] - b[5];
  return out;
}

/**
 * Multiplies each of the six stored values of a mat2d by a scalar (the
 * translation too).
 * @param out the receiving matrix
 * @param a the matrix to scale
 * @param b the scalar
 * @returns out
 */
export function multiplyScalar<T extends mat2d>(out: T, a: ReadonlyMat2d, b: number): Out<T, mat2d> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
  out[4] = a[4] * b;
  out[5] = a[5] * b;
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
export function multiplyScalarAndAdd<T extends mat2d>(
  out: T,
  a: ReadonlyMat2d,
  b: ReadonlyMat2d,
  scale: number,
): Out<T, mat2d> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  out[3] = a[3] + b[3] * scale;
  out[4] = a[4] + b[4] * scale;
  out[5] = a[5] + b[5] * scale;
  return out;
}

/**
 * Whether two mat2ds have exactly the same elements (`===`: NaN equals nothing,
 * `0` equals `−0`).
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if all six elements are `===`
 */
export function exactEquals(a: ReadonlyMat2d, b: ReadonlyMat2d): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3] && a[4] === b[4] && a[5] === b[5];
}

/**
 * Whether two mat2ds are approximately equal: each pair of elements within
 * `glMatrix.EPSILON` absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first matrix
 * @param b the second matrix
 * @returns true if `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)` for every element
 */
export function equals(a: ReadonlyMat2d, b: ReadonlyMat2d): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  return (
    nearlyEqual(a0, b0) &&
    nearlyEqual(a1, b1) &&
    nearlyEqual(a2, b2) &&
    nearlyEqual(a3, b3) &&
    nearlyEqual(a4, b4) &&
    nearlyEqual(a5, b5)
  );
}

/** Alias for {@link multiply}: `out = a · b`. */
export const mul = multiply;

/** Alias for {@link subtract}: `out = a − b`. */
export const sub = subtract;
