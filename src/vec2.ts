/**
 * 2D vectors, gl-matrix 3.4.4's `vec2` namespace bit for bit. A point is `[x, y]`,
 * transformed as a column vector multiplied from the left (`p' = M · p`). Angles
 * are in radians, counter-clockwise positive (x towards y).
 * @module vec2
 */
import * as glMatrix from "./common.js";
import { nearlyEqual } from "./internal.js";
import type {
  IndexedCollection,
  Out,
  ReadonlyMat2,
  ReadonlyMat2d,
  ReadonlyMat3,
  ReadonlyMat4,
  ReadonlyVec2,
  vec2,
  vec3,
} from "./types.js";

/**
 * Creates a new vector `[0, 0]`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @returns a new 2D vector
 */
export function create(): vec2 {
  const out = new glMatrix.ARRAY_TYPE(2);
  if (glMatrix.ARRAY_TYPE !== Float32Array) {
    out[0] = 0;
    out[1] = 0;
  }
  return out;
}

/**
 * Creates a new vector with the components of `a`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param a vector to clone
 * @returns a new 2D vector
 */
export function clone(a: ReadonlyVec2): vec2 {
  const out = new glMatrix.ARRAY_TYPE(2);
  out[0] = a[0];
  out[1] = a[1];
  return out;
}

/**
 * Creates a new vector from its components, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param x X component
 * @param y Y component
 * @returns a new 2D vector
 */
export function fromValues(x: number, y: number): vec2 {
  const out = new glMatrix.ARRAY_TYPE(2);
  out[0] = x;
  out[1] = y;
  return out;
}

/**
 * Copies the components of `a` into `out`.
 * @param out the receiving vector
 * @param a the source vector
 * @returns out
 */
export function copy<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = a[0];
  out[1] = a[1];
  return out;
}

/**
 * Sets the components of `out`.
 * @param out the receiving vector
 * @param x X component
 * @param y Y component
 * @returns out
 */
export function set<T extends vec2>(out: T, x: number, y: number): Out<T, vec2> {
  out[0] = x;
  out[1] = y;
  return out;
}

/**
 * Component-wise sum `a + b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  return out;
}

/**
 * Component-wise difference `a − b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function subtract<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  return out;
}

/**
 * Component-wise product `a ∘ b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function multiply<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  return out;
}

/**
 * Component-wise quotient `a / b`; a zero component of `b` gives ±Infinity (or NaN for 0/0).
 * @param out the receiving vector
 * @param a the dividend
 * @param b the divisor
 * @returns out
 */
export function divide<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = a[0] / b[0];
  out[1] = a[1] / b[1];
  return out;
}

/**
 * Component-wise `Math.ceil`.
 * @param out the receiving vector
 * @param a vector to ceil
 * @returns out
 */
export function ceil<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = Math.ceil(a[0]);
  out[1] = Math.ceil(a[1]);
  return out;
}

/**
 * Component-wise `Math.floor`.
 * @param out the receiving vector
 * @param a vector to floor
 * @returns out
 */
export function floor<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = Math.floor(a[0]);
  out[1] = Math.floor(a[1]);
  return out;
}

/**
 * Component-wise minimum (`Math.min`: a NaN component gives NaN, −0 is below +0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function min<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = Math.min(a[0], b[0]);
  out[1] = Math.min(a[1], b[1]);
  return out;
}

/**
 * Component-wise maximum (`Math.max`: a NaN component gives NaN, +0 is above −0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function max<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec2> {
  out[0] = Math.max(a[0], b[0]);
  out[1] = Math.max(a[1], b[1]);
  return out;
}

/**
 * Component-wise symmetric rounding ({@link glMatrix.round}: halves round away from zero).
 * @param out the receiving vector
 * @param a vector to round
 * @returns out
 */
export function round<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = glMatrix.round(a[0]);
  out[1] = glMatrix.round(a[1]);
  return out;
}

/**
 * Scalar multiple `b · a`.
 * @param out the receiving vector
 * @param a the vector to scale
 * @param b the factor
 * @returns out
 */
export function scale<T extends vec2>(out: T, a: ReadonlyVec2, b: number): Out<T, vec2> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  return out;
}

/**
 * `a + scale · b`, component-wise.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @param scale the factor applied to `b` before adding
 * @returns out
 */
export function scaleAndAdd<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2, scale: number): Out<T, vec2> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  return out;
}

/**
 * Euclidean distance `|b − a|`.
 * @param a the first point
 * @param b the second point
 * @returns the distance between `a` and `b`
 */
export function distance(a: ReadonlyVec2, b: ReadonlyVec2): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  return Math.sqrt(x * x + y * y);
}

/**
 * Squared Euclidean distance `|b − a|²` (cheaper than {@link distance} for comparisons).
 * @param a the first point
 * @param b the second point
 * @returns the squared distance between `a` and `b`
 */
export function squaredDistance(a: ReadonlyVec2, b: ReadonlyVec2): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  return x * x + y * y;
}

/**
 * Euclidean length `√(x² + y²)` (no overflow protection: a component above ~1e154 gives Infinity).
 * @param a the vector
 * @returns the length of `a`
 */
export function length(a: ReadonlyVec2): number {
  const x = a[0];
  const y = a[1];
  return Math.sqrt(x * x + y * y);
}

/**
 * Squared length `x² + y²`.
 * @param a the vector
 * @returns the squared length of `a`
 */
export function squaredLength(a: ReadonlyVec2): number {
  const x = a[0];
  const y = a[1];
  return x * x + y * y;
}

/**
 * Negation `−a`.
 * @param out the receiving vector
 * @param a vector to negate
 * @returns out
 */
export function negate<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = -a[0];
  out[1] = -a[1];
  return out;
}

/**
 * Component-wise reciprocal `1 / a`; a zero component gives ±Infinity.
 * @param out the receiving vector
 * @param a vector to invert
 * @returns out
 */
export function inverse<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  out[0] = 1.0 / a[0];
  out[1] = 1.0 / a[1];
  return out;
}

/**
 * Unit vector `a / |a|`. The zero vector, and one so small that its squared length
 * underflows to 0, gives zeros (signs kept); a squared length that overflows to
 * Infinity gives zeros, or NaN for infinite components.
 * @param out the receiving vector
 * @param a vector to normalize
 * @returns out
 */
export function normalize<T extends vec2>(out: T, a: ReadonlyVec2): Out<T, vec2> {
  const x = a[0];
  const y = a[1];
  let len = x * x + y * y;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
  }
  out[0] = x * len;
  out[1] = y * len;
  return out;
}

/**
 * Dot product `a · b`.
 * @param a the first operand
 * @param b the second operand
 * @returns the dot product of `a` and `b`
 */
export function dot(a: ReadonlyVec2, b: ReadonlyVec2): number {
  return a[0] * b[0] + a[1] * b[1];
}

/**
 * Cross product of the vectors `(a, 0)` and `(b, 0)`: the 3D vector `(0, 0, ax·by − ay·bx)`.
 * @param out the receiving 3D vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function cross<T extends vec3>(out: T, a: ReadonlyVec2, b: ReadonlyVec2): Out<T, vec3> {
  const z = a[0] * b[1] - a[1] * b[0];
  out[0] = out[1] = 0;
  out[2] = z;
  return out;
}

/**
 * Linear interpolation `a + t · (b − a)`; `t` outside [0, 1] extrapolates.
 * @param out the receiving vector
 * @param a the value at t = 0
 * @param b the value at t = 1
 * @param t interpolation parameter
 * @returns out
 */
export function lerp<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2, t: number): Out<T, vec2> {
  const ax = a[0];
  const ay = a[1];
  out[0] = ax + t * (b[0] - ax);
  out[1] = ay + t * (b[1] - ay);
  return out;
}

/**
 * A random vector of length `|scale|` at a uniformly distributed angle, drawn with
 * {@link glMatrix.RANDOM}.
 * @param out the receiving vector
 * @param scale the length of the result; 1 by default (a negative scale gives length |scale|)
 * @returns out
 */
export function random<T extends vec2>(out: T, scale?: number): Out<T, vec2> {
  // not a default parameter: that would make random.length 1, gl-matrix's is 2
  if (scale === undefined) scale = 1.0;
  const r = glMatrix.RANDOM() * 2.0 * Math.PI;
  out[0] = Math.cos(r) * scale;
  out[1] = Math.sin(r) * scale;
  return out;
}

/**
 * Transforms a vector by a 2×2 matrix, `v' = M · v`.
 * @param out the receiving vector
 * @param a the vector to transform
 * @param m the column-major 2×2 matrix
 * @returns out
 */
export function transformMat2<T extends vec2>(out: T, a: ReadonlyVec2, m: ReadonlyMat2): Out<T, vec2> {
  const x = a[0];
  const y = a[1];
  out[0] = m[0] * x + m[2] * y;
  out[1] = m[1] * x + m[3] * y;
  return out;
}

/**
 * Transforms the point `(x, y, 1)` by a 2D affine matrix `[a, b, c, d, tx, ty]`.
 * @param out the receiving vector
 * @param a the point to transform
 * @param m the 2D affine matrix
 * @returns out
 */
export function transformMat2d<T extends vec2>(out: T, a: ReadonlyVec2, m: ReadonlyMat2d): Out<T, vec2> {
  const x = a[0];
  const y = a[1];
  out[0] = m[0] * x + m[2] * y + m[4];
  out[1] = m[1] * x + m[3] * y + m[5];
  return out;
}

/**
 * Transforms the point `(x, y, 1)` by a 3×3 matrix, keeping x and y of the result
 * (the third row is ignored: no division by w).
 * @param out the receiving vector
 * @param a the point to transform
 * @param m the column-major 3×3 matrix
 * @returns out
 */
export function transformMat3<T extends vec2>(out: T, a: ReadonlyVec2, m: ReadonlyMat3): Out<T, vec2> {
  const x = a[0];
  const y = a[1];
  out[0] = m[0] * x + m[3] * y + m[6];
  out[1] = m[1] * x + m[4] * y + m[7];
  return out;
}

/**
 * Transforms the point `(x, y, 0, 1)` by a 4×4 matrix, keeping x and y of the result
 * (no division by w).
 * @param out the receiving vector
 * @param a the point to transform
 * @param m the column-major 4×4 matrix
 * @returns out
 */
export function transformMat4<T extends vec2>(out: T, a: ReadonlyVec2, m: ReadonlyMat4): Out<T, vec2> {
  const x = a[0];
  const y = a[1];
  out[0] = m[0] * x + m[4] * y + m[12];
  out[1] = m[1] * x + m[5] * y + m[13];
  return out;
}

/**
 * Rotates the point `a` by `rad` about the point `b` (eqs. 4–7 in the plane:
 * `x' = x cos θ − y sin θ`, `y' = x sin θ + y cos θ`, relative to `b`).
 * @param out the receiving vector
 * @param a the point to rotate
 * @param b the origin of the rotation
 * @param rad the angle in radians, counter-clockwise positive
 * @returns out
 */
export function rotate<T extends vec2>(out: T, a: ReadonlyVec2, b: ReadonlyVec2, rad: number): Out<T, vec2> {
  const b0 = b[0];
  const b1 = b[1];
  const p0 = a[0] - b0;
  const p1 = a[1] - b1;
  const sinC = Math.sin(rad);
  const cosC = Math.cos(rad);
  out[0] = p0 * cosC - p1 * sinC + b0;
  out[1] = p0 * sinC + p1 * cosC + b1;
  return out;
}

/**
 * The unsigned angle between two vectors, `|atan2(a × b, a · b)|`, in [0, π] radians.
 * Inputs need not be unit. A zero vector gives 0 or π, depending on the signs of the zeros.
 * @param a the first vector
 * @param b the second vector
 * @returns the angle in radians
 */
export function angle(a: ReadonlyVec2, b: ReadonlyVec2): number {
  const ax = a[0];
  const ay = a[1];
  const bx = b[0];
  const by = b[1];
  return Math.abs(Math.atan2(ay * bx - ax * by, ax * bx + ay * by));
}

/**
 * The signed angle from `a` to `b`, `atan2(a × b, a · b)`, in [−π, π] radians:
 * positive when `b` is counter-clockwise from `a`. A zero vector gives ±0 or ±π,
 * depending on the signs of the zeros.
 * @param a the first vector
 * @param b the second vector
 * @returns the signed angle in radians
 */
export function signedAngle(a: ReadonlyVec2, b: ReadonlyVec2): number {
  const ax = a[0];
  const ay = a[1];
  const bx = b[0];
  const by = b[1];
  return Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
}

/**
 * Sets every component of `out` to 0.
 * @param out the receiving vector
 * @returns out
 */
export function zero<T extends vec2>(out: T): Out<T, vec2> {
  out[0] = 0.0;
  out[1] = 0.0;
  return out;
}

/**
 * A readable form, `"vec2(x, y)"`, with JavaScript's number formatting.
 * @param a the vector
 * @returns the string
 */
export function str(a: ReadonlyVec2): string {
  return `vec2(${a[0]}, ${a[1]})`;
}

/**
 * Whether the components are equal by `===` (so NaN is never equal, and −0 equals +0).
 * @param a the first vector
 * @param b the second vector
 * @returns true if all components are `===`
 */
export function exactEquals(a: ReadonlyVec2, b: ReadonlyVec2): boolean {
  return a[0] === b[0] && a[1] === b[1];
}

/**
 * Whether the components are approximately equal: each within {@link glMatrix.EPSILON}
 * absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first vector
 * @param b the second vector
 * @returns true if every `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)`
 */
export function equals(a: ReadonlyVec2, b: ReadonlyVec2): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const b0 = b[0];
  const b1 = b[1];
  return nearlyEqual(a0, b0) && nearlyEqual(a1, b1);
}

/** Alias for {@link length}. */
export const len = length;

/** Alias for {@link subtract}. */
export const sub = subtract;

/** Alias for {@link multiply}. */
export const mul = multiply;

/** Alias for {@link divide}. */
export const div = divide;

/** Alias for {@link distance}. */
export const dist = distance;

/** Alias for {@link squaredDistance}. */
export const sqrDist = squaredDistance;

/** Alias for {@link squaredLength}. */
export const sqrLen = squaredLength;

let scratch: Float32Array | undefined;

/**
 * Applies `fn(v, v, arg)` to each vec2 stored in the flat array `a`, in place. Each
 * vector is copied into one shared Float32Array scratch vector (so values are rounded
 * to float32, as in gl-matrix), passed to `fn`, and copied back.
 * Starts at `offset`, steps by `stride`, and stops after `count` vectors or at the end
 * of `a`. A last, partial vector is read with its missing component as NaN and written
 * back whole (typed arrays ignore the extra write; a `number[]` grows), as in gl-matrix.
 * @param a the flat array of vectors
 * @param stride elements between the starts of consecutive vectors; 0 means 2 (tightly packed)
 * @param offset elements to skip at the start of `a`
 * @param count number of vectors to visit; 0 means all
 * @param fn called as `fn(v, v, arg)`; writes the new value into its first argument
 * @param arg additional argument passed to `fn`
 * @returns a
 */
export function forEach<A extends IndexedCollection, U>(
  a: A,
  stride: number,
  offset: number,
  count: number,
  fn: (out: vec2, a: vec2, arg: U) => unknown,
  arg?: U,
): Out<A, IndexedCollection> {
  if (scratch === undefined) scratch = new Float32Array(2);
  const vec = scratch;
  if (!stride) stride = 2;
  if (!offset) offset = 0;
  const l = count ? Math.min(count * stride + offset, a.length) : a.length;
  for (let i = offset; i < l; i += stride) {
    vec[0] = a[i];
    vec[1] = a[i + 1];
    fn(vec, vec, arg as U);
    a[i] = vec[0];
    a[i + 1] = vec[1];
  }
  return a;
}
