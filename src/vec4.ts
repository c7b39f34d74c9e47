/**
 * 4D vectors, gl-matrix 3.4.4's `vec4` namespace bit for bit. A homogeneous point is
 * `[x, y, z, w]`, transformed as a column vector multiplied from the left
 * (`p' = M · p`). `quat` re-uses many of these functions as the same objects.
 * @module vec4
 */
import * as glMatrix from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { IndexedCollection, Out, ReadonlyMat4, ReadonlyQuat, ReadonlyVec4, vec4 } from "./types.js";

/**
 * Creates a new vector `[0, 0, 0, 0]`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @returns a new 4D vector
 */
export function create(): vec4 {
  const out = new glMatrix.ARRAY_TYPE(4);
  if (glMatrix.ARRAY_TYPE !== Float32Array) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    out[3] = 0;
  }
  return out;
}

/**
 * Creates a new vector with the components of `a`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param a vector to clone
 * @returns a new 4D vector
 */
export function clone(a: ReadonlyVec4): vec4 {
  const out = new glMatrix.ARRAY_TYPE(4);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/**
 * Creates a new vector from its components, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param x X component
 * @param y Y component
 * @param z Z component
 * @param w W component
 * @returns a new 4D vector
 */
export function fromValues(x: number, y: number, z: number, w: number): vec4 {
  const out = new glMatrix.ARRAY_TYPE(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/**
 * Copies the components of `a` into `out`.
 * @param out the receiving vector
 * @param a the source vector
 * @returns out
 */
export function copy<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/**
 * Sets the components of `out`.
 * @param out the receiving vector
 * @param x X component
 * @param y Y component
 * @param z Z component
 * @param w W component
 * @returns out
 */
export function set<T extends vec4>(out: T, x: number, y: number, z: number, w: number): Out<T, vec4> {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/**
 * Component-wise sum `a + b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  return out;
}

/**
 * Component-wise difference `a − b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function subtract<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  out[3] = a[3] - b[3];
  return out;
}

/**
 * Component-wise product `a ∘ b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function multiply<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  out[2] = a[2] * b[2];
  out[3] = a[3] * b[3];
  return out;
}

/**
 * Component-wise quotient `a / b`; a zero component of `b` gives ±Infinity (or NaN for 0/0).
 * @param out the receiving vector
 * @param a the dividend
 * @param b the divisor
 * @returns out
 */
export function divide<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = a[0] / b[0];
  out[1] = a[1] / b[1];
  out[2] = a[2] / b[2];
  out[3] = a[3] / b[3];
  return out;
}

/**
 * Component-wise `Math.ceil`.
 * @param out the receiving vector
 * @param a vector to ceil
 * @returns out
 */
export function ceil<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = Math.ceil(a[0]);
  out[1] = Math.ceil(a[1]);
  out[2] = Math.ceil(a[2]);
  out[3] = Math.ceil(a[3]);
  return out;
}

/**
 * Component-wise `Math.floor`.
 * @param out the receiving vector
 * @param a vector to floor
 * @returns out
 */
export function floor<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = Math.floor(a[0]);
  out[1] = Math.floor(a[1]);
  out[2] = Math.floor(a[2]);
  out[3] = Math.floor(a[3]);
  return out;
}

/**
 * Component-wise minimum (`Math.min`: a NaN component gives NaN, −0 is below +0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function min<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = Math.min(a[0], b[0]);
  out[1] = Math.min(a[1], b[1]);
  out[2] = Math.min(a[2], b[2]);
  out[3] = Math.min(a[3], b[3]);
  return out;
}

/**
 * Component-wise maximum (`Math.max`: a NaN component gives NaN, +0 is above −0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function max<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4): Out<T, vec4> {
  out[0] = Math.max(a[0], b[0]);
  out[1] = Math.max(a[1], b[1]);
  out[2] = Math.max(a[2], b[2]);
  out[3] = Math.max(a[3], b[3]);
  return out;
}

/**
 * Component-wise symmetric rounding ({@link glMatrix.round}: halves round away from zero).
 * @param out the receiving vector
 * @param a vector to round
 * @returns out
 */
export function round<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = glMatrix.round(a[0]);
  out[1] = glMatrix.round(a[1]);
  out[2] = glMatrix.round(a[2]);
  out[3] = glMatrix.round(a[3]);
  return out;
}

/**
 * Scalar multiple `b · a` (for a quaternion: eq. 36).
 * @param out the receiving vector
 * @param a the vector to scale
 * @param b the factor
 * @returns out
 */
export function scale<T extends vec4>(out: T, a: ReadonlyVec4, b: number): Out<T, vec4> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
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
export function scaleAndAdd<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4, scale: number): Out<T, vec4> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  out[3] = a[3] + b[3] * scale;
  return out;
}

/**
 * Euclidean distance `|b − a|`.
 * @param a the first point
 * @param b the second point
 * @returns the distance between `a` and `b`
 */
export function distance(a: ReadonlyVec4, b: ReadonlyVec4): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  const z = b[2] - a[2];
  const w = b[3] - a[3];
  return Math.sqrt(x * x + y * y + z * z + w * w);
}

/**
 * Squared Euclidean distance `|b − a|²` (cheaper than {@link distance} for comparisons).
 * @param a the first point
 * @param b the second point
 * @returns the squared distance between `a` and `b`
 */
export function squaredDistance(a: ReadonlyVec4, b: ReadonlyVec4): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  const z = b[2] - a[2];
  const w = b[3] - a[3];
  return x * x + y * y + z * z + w * w;
}

/**
 * Euclidean length `√(x² + y² + z² + w²)` (for a quaternion, its norm: eqs. 41–42).
 * No overflow protection: a component above ~1e154 gives Infinity.
 * @param a the vector
 * @returns the length of `a`
 */
export function length(a: ReadonlyVec4): number {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  return Math.sqrt(x * x + y * y + z * z + w * w);
}

/**
 * Squared length `x² + y² + z² + w²`.
 * @param a the vector
 * @returns the squared length of `a`
 */
export function squaredLength(a: ReadonlyVec4): number {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  return x * x + y * y + z * z + w * w;
}

/**
 * Negation `−a`.
 * @param out the receiving vector
 * @param a vector to negate
 * @returns out
 */
export function negate<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  out[3] = -a[3];
  return out;
}

/**
 * Component-wise reciprocal `1 / a`; a zero component gives ±Infinity.
 * @param out the receiving vector
 * @param a vector to invert
 * @returns out
 */
export function inverse<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  out[0] = 1.0 / a[0];
  out[1] = 1.0 / a[1];
  out[2] = 1.0 / a[2];
  out[3] = 1.0 / a[3];
  return out;
}

/**
 * Unit vector `a / |a|` (for a quaternion: the unit quaternion of the same rotation).
 * The zero vector, and one so small that its squared length underflows to 0, gives
 * zeros (signs kept); a squared length that overflows to Infinity gives zeros, or NaN
 * for infinite components.
 * @param out the receiving vector
 * @param a vector to normalize
 * @returns out
 */
export function normalize<T extends vec4>(out: T, a: ReadonlyVec4): Out<T, vec4> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  let len = x * x + y * y + z * z + w * w;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
  }
  out[0] = x * len;
  out[1] = y * len;
  out[2] = z * len;
  out[3] = w * len;
  return out;
}

/**
 * Dot product `a · b` (for unit quaternions, the cosine of half the angle between the rotations).
 * @param a the first operand
 * @param b the second operand
 * @returns the dot product of `a` and `b`
 */
export function dot(a: ReadonlyVec4, b: ReadonlyVec4): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/**
 * The 4D cross product of three vectors: the vector orthogonal to `u`, `v` and `w`
 * whose components are the signed 3×3 minors of the matrix with rows `u, v, w`.
 * Linearly dependent inputs give the zero vector.
 * @param out the receiving vector
 * @param u the first vector
 * @param v the second vector
 * @param w the third vector
 * @returns out
 */
export function cross<T extends vec4>(out: T, u: ReadonlyVec4, v: ReadonlyVec4, w: ReadonlyVec4): Out<T, vec4> {
  const v0 = v[0];
  const v1 = v[1];
  const v2 = v[2];
  const v3 = v[3];
  const w0 = w[0];
  const w1 = w[1];
  const w2 = w[2];
  const w3 = w[3];
  const A = v0 * w1 - v1 * w0;
  const B = v0 * w2 - v2 * w0;
  const C = v0 * w3 - v3 * w0;
  const D = v1 * w2 - v2 * w1;
  const E = v1 * w3 - v3 * w1;
  const F = v2 * w3 - v3 * w2;
  const G = u[0];
  const H = u[1];
  const I = u[2];
  const J = u[3];
  out[0] = H * F - I * E + J * D;
  out[1] = -(G * F) + I * C - J * B;
  out[2] = G * E - H * C + J * A;
  out[3] = -(G * D) + H * B - I * A;
  return out;
}

/**
 * Linear interpolation `a + t · (b − a)`; `t` outside [0, 1] extrapolates. For
 * quaternions the result is not normalized (the lecture's lerp normalizes after).
 * @param out the receiving vector
 * @param a the value at t = 0
 * @param b the value at t = 1
 * @param t interpolation parameter
 * @returns out
 */
export function lerp<T extends vec4>(out: T, a: ReadonlyVec4, b: ReadonlyVec4, t: number): Out<T, vec4> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  out[0] = ax + t * (b[0] - ax);
  out[1] = ay + t * (b[1] - ay);
  out[2] = az + t * (b[2] - az);
  out[3] = aw + t * (b[3] - aw);
  return out;
}

/**
 * A random vector of length `|scale|`, drawn with {@link glMatrix.RANDOM} by gl-matrix's
 * variant of Marsaglia's method: two points `(v1, v2)`, `(v3, v4)` in the unit disk give
 * `(v1, v2, v3·d, v4·d)`, `d = √((1 − s1)/s2)`. Not uniform on the 3-sphere: v1 and v3
 * are uniform in [−1, 1] (so x is, with mean x² = 1/3 rather than 1/4). If RANDOM gives
 * 0.5 for both draws of the second point, z and w are NaN.
 * @param out the receiving vector
 * @param scale the length of the result; 1 by default (a negative scale gives length |scale|)
 * @returns out
 */
export function random<T extends vec4>(out: T, scale?: number): Out<T, vec4> {
  // not a default parameter: that would make random.length 1, gl-matrix's is 2
  if (scale === undefined) scale = 1.0;
  let rand = glMatrix.RANDOM();
  const v1 = rand * 2 - 1;
  const v2 = (4 * glMatrix.RANDOM() - 2) * Math.sqrt(rand * -rand + rand);
  const s1 = v1 * v1 + v2 * v2;
  rand = glMatrix.RANDOM();
  const v3 = rand * 2 - 1;
  const v4 = (4 * glMatrix.RANDOM() - 2) * Math.sqrt(rand * -rand + rand);
  const s2 = v3 * v3 + v4 * v4;
  const d = Math.sqrt((1 - s1) / s2);
  out[0] = scale * v1;
  out[1] = scale * v2;
  out[2] = scale * v3 * d;
  out[3] = scale * v4 * d;
  return out;
}

/**
 * Transforms a homogeneous vector by a 4×4 matrix, `p' = M · p` (no division by w).
 * @param out the receiving vector
 * @param a the vector to transform
 * @param m the column-major 4×4 matrix
 * @returns out
 */
export function transformMat4<T extends vec4>(out: T, a: ReadonlyVec4, m: ReadonlyMat4): Out<T, vec4> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12] * w;
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13] * w;
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14] * w;
  out[3] = m[3] * x + m[7] * y + m[11] * z + m[15] * w;
  return out;
}

/**
 * Rotates the xyz part of `a` by a unit quaternion, `p' = q p q⁻¹` (eqs. 48–50),
 * as vec3.transformQuat does; w is copied unchanged. A non-unit `q` is not
 * normalized: the result is then not a pure rotation.
 * @param out the receiving vector
 * @param a the vector to rotate
 * @param q the unit quaternion `[x, y, z, w]`
 * @returns out
 */
export function transformQuat<T extends vec4>(out: T, a: ReadonlyVec4, q: ReadonlyQuat): Out<T, vec4> {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const vx = a[0];
  const vy = a[1];
  const vz = a[2];
  const vw = a[3];
  // t = 2 (q × v)
  let tx = qy * vz - qz * vy;
  let ty = qz * vx - qx * vz;
  let tz = qx * vy - qy * vx;
  tx = tx + tx;
  ty = ty + ty;
  tz = tz + tz;
  // v + w t + q × t
  out[0] = vx + qw * tx + qy * tz - qz * ty;
  out[1] = vy + qw * ty + qz * tx - qx * tz;
  out[2] = vz + qw * tz + qx * ty - qy * tx;
  out[3] = vw;
  return out;
}

/**
 * Sets every component of `out` to 0.
 * @param out the receiving vector
 * @returns out
 */
export function zero<T extends vec4>(out: T): Out<T, vec4> {
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  return out;
}

/**
 * A readable form, `"vec4(x, y, z, w)"`, with JavaScript's number formatting.
 * @param a the vector
 * @returns the string
 */
export function str(a: ReadonlyVec4): string {
  return `vec4(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]})`;
}

/**
 * Whether the components are equal by `===` (so NaN is never equal, and −0 equals +0).
 * @param a the first vector
 * @param b the second vector
 * @returns true if all components are `===`
 */
export function exactEquals(a: ReadonlyVec4, b: ReadonlyVec4): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
}

/**
 * Whether the components are approximately equal: each within {@link glMatrix.EPSILON}
 * absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first vector
 * @param b the second vector
 * @returns true if every `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)`
 */
export function equals(a: ReadonlyVec4, b: ReadonlyVec4): boolean {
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

/** Alias for {@link length}. */
export const len = length;

/** Alias for {@link squaredLength}. */
export const sqrLen = squaredLength;

let scratch: Float32Array | undefined;

/**
 * Applies `fn(v, v, arg)` to each vec4 stored in the flat array `a`, in place. Each
 * vector is copied into one shared Float32Array scratch vector (so values are rounded
 * to float32, as in gl-matrix), passed to `fn`, and copied back.
 * Starts at `offset`, steps by `stride`, and stops after `count` vectors or at the end
 * of `a`. A last, partial vector is read with missing components as NaN and written
 * back whole (typed arrays ignore the extra writes; a `number[]` grows), as in gl-matrix.
 * @param a the flat array of vectors
 * @param stride elements between the starts of consecutive vectors; 0 means 4 (tightly packed)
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
  fn: (out: vec4, a: vec4, arg: U) => unknown,
  arg?: U,
): Out<A, IndexedCollection> {
  if (scratch === undefined) scratch = new Float32Array(4);
  const vec = scratch;
  if (!stride) stride = 4;
  if (!offset) offset = 0;
  const l = count ? Math.min(count * stride + offset, a.length) : a.length;
  for (let i = offset; i < l; i += stride) {
    vec[0] = a[i];
    vec[1] = a[i + 1];
    vec[2] = a[i + 2];
    vec[3] = a[i + 3];
    fn(vec, vec, arg as U);
    a[i] = vec[0];
    a[i + 1] = vec[1];
    a[i + 2] = vec[2];
    a[i + 3] = vec[3];
  }
  return a;
}
