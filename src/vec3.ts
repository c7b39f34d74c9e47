/**
 * 3D vectors, gl-matrix 3.4.4's `vec3` namespace bit for bit. A point or direction
 * is `[x, y, z]`; points transform as the column vector `(x, y, z, 1)`,
 * multiplied from the left (`p' = M · p`). Angles are in radians.
 * @module vec3
 */
import * as glMatrix from "./common.js";
import { nearlyEqual } from "./internal.js";
import type { IndexedCollection, Out, ReadonlyMat3, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3, vec3 } from "./types.js";

/**
 * Creates a new vector `[0, 0, 0]`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @returns a new 3D vector
 */
export function create(): vec3 {
  const out = new glMatrix.ARRAY_TYPE(3);
  if (glMatrix.ARRAY_TYPE !== Float32Array) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
  }
  return out;
}

/**
 * Creates a new vector with the components of `a`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param a vector to clone
 * @returns a new 3D vector
 */
export function clone(a: ReadonlyVec3): vec3 {
  const out = new glMatrix.ARRAY_TYPE(3);
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/**
 * Euclidean length `√(x² + y² + z²)` (no overflow protection: a component above ~1e154 gives Infinity).
 * @param a the vector
 * @returns the length of `a`
 */
export function length(a: ReadonlyVec3): number {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/**
 * Creates a new vector from its components, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param x X component
 * @param y Y component
 * @param z Z component
 * @returns a new 3D vector
 */
export function fromValues(x: number, y: number, z: number): vec3 {
  const out = new glMatrix.ARRAY_TYPE(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/**
 * Copies the components of `a` into `out`.
 * @param out the receiving vector
 * @param a the source vector
 * @returns out
 */
export function copy<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/**
 * Sets the components of `out`.
 * @param out the receiving vector
 * @param x X component
 * @param y Y component
 * @param z Z component
 * @returns out
 */
export function set<T extends vec3>(out: T, x: number, y: number, z: number): Out<T, vec3> {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/**
 * Component-wise sum `a + b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

/**
 * Component-wise difference `a − b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function subtract<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/**
 * Component-wise product `a ∘ b`.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function multiply<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  out[2] = a[2] * b[2];
  return out;
}

/**
 * Component-wise quotient `a / b`; a zero component of `b` gives ±Infinity (or NaN for 0/0).
 * @param out the receiving vector
 * @param a the dividend
 * @param b the divisor
 * @returns out
 */
export function divide<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = a[0] / b[0];
  out[1] = a[1] / b[1];
  out[2] = a[2] / b[2];
  return out;
}

/**
 * Component-wise `Math.ceil`.
 * @param out the receiving vector
 * @param a vector to ceil
 * @returns out
 */
export function ceil<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = Math.ceil(a[0]);
  out[1] = Math.ceil(a[1]);
  out[2] = Math.ceil(a[2]);
  return out;
}

/**
 * Component-wise `Math.floor`.
 * @param out the receiving vector
 * @param a vector to floor
 * @returns out
 */
export function floor<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = Math.floor(a[0]);
  out[1] = Math.floor(a[1]);
  out[2] = Math.floor(a[2]);
  return out;
}

/**
 * Component-wise minimum (`Math.min`: a NaN component gives NaN, −0 is below +0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function min<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = Math.min(a[0], b[0]);
  out[1] = Math.min(a[1], b[1]);
  out[2] = Math.min(a[2], b[2]);
  return out;
}

/**
 * Component-wise maximum (`Math.max`: a NaN component gives NaN, +0 is above −0).
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function max<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  out[0] = Math.max(a[0], b[0]);
  out[1] = Math.max(a[1], b[1]);
  out[2] = Math.max(a[2], b[2]);
  return out;
}

/**
 * Component-wise symmetric rounding ({@link glMatrix.round}: halves round away from zero).
 * @param out the receiving vector
 * @param a vector to round
 * @returns out
 */
export function round<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = glMatrix.round(a[0]);
  out[1] = glMatrix.round(a[1]);
  out[2] = glMatrix.round(a[2]);
  return out;
}

/**
 * Scalar multiple `b · a`.
 * @param out the receiving vector
 * @param a the vector to scale
 * @param b the factor
 * @returns out
 */
export function scale<T extends vec3>(out: T, a: ReadonlyVec3, b: number): Out<T, vec3> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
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
export function scaleAndAdd<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, scale: number): Out<T, vec3> {
  out[0] = a[0] + b[0] * scale;
  out[1] = a[1] + b[1] * scale;
  out[2] = a[2] + b[2] * scale;
  return out;
}

/**
 * Euclidean distance `|b − a|`.
 * @param a the first point
 * @param b the second point
 * @returns the distance between `a` and `b`
 */
export function distance(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  const z = b[2] - a[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/**
 * Squared Euclidean distance `|b − a|²` (cheaper than {@link distance} for comparisons).
 * @param a the first point
 * @param b the second point
 * @returns the squared distance between `a` and `b`
 */
export function squaredDistance(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const x = b[0] - a[0];
  const y = b[1] - a[1];
  const z = b[2] - a[2];
  return x * x + y * y + z * z;
}

/**
 * Squared length `x² + y² + z²`.
 * @param a the vector
 * @returns the squared length of `a`
 */
export function squaredLength(a: ReadonlyVec3): number {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  return x * x + y * y + z * z;
}

/**
 * Negation `−a`.
 * @param out the receiving vector
 * @param a vector to negate
 * @returns out
 */
export function negate<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  return out;
}

/**
 * Component-wise reciprocal `1 / a`; a zero component gives ±Infinity.
 * @param out the receiving vector
 * @param a vector to invert
 * @returns out
 */
export function inverse<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  out[0] = 1.0 / a[0];
  out[1] = 1.0 / a[1];
  out[2] = 1.0 / a[2];
  return out;
}

/**
 * Unit vector `a / |a|` (the direction cosines, eqs. 9–10). The zero vector, and one
 * so small that its squared length underflows to 0, gives zeros (signs kept); a squared
 * length that overflows to Infinity gives zeros, or NaN for infinite components.
 * @param out the receiving vector
 * @param a vector to normalize
 * @returns out
 */
export function normalize<T extends vec3>(out: T, a: ReadonlyVec3): Out<T, vec3> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  let len = x * x + y * y + z * z;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
  }
  out[0] = x * len;
  out[1] = y * len;
  out[2] = z * len;
  return out;
}

/**
 * Dot product `a · b`.
 * @param a the first operand
 * @param b the second operand
 * @returns the dot product of `a` and `b`
 */
export function dot(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/**
 * Cross product `a × b` (right-handed); parallel or zero inputs give the zero vector.
 * @param out the receiving vector
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function cross<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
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
export function lerp<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, t: number): Out<T, vec3> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  out[0] = ax + t * (b[0] - ax);
  out[1] = ay + t * (b[1] - ay);
  out[2] = az + t * (b[2] - az);
  return out;
}

/**
 * Spherical linear interpolation `sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b`, with
 * `θ = acos(a · b)` (the lecture's slerp, without its shortest-arc flip or lerp fallback).
 * Meant for unit vectors: `a · b` is clamped to [−1, 1] but not normalized. Where
 * `a · b` is 1 (equal unit vectors, sin θ = 0) every component is NaN; opposite vectors
 * (sin θ ≈ 1.2e−16) give an ill-conditioned result, not a half-turn.
 * @param out the receiving vector
 * @param a the unit vector at t = 0
 * @param b the unit vector at t = 1
 * @param t interpolation parameter
 * @returns out
 */
export function slerp<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, t: number): Out<T, vec3> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const angle = Math.acos(Math.min(Math.max(ax * bx + ay * by + az * bz, -1), 1));
  const sinTotal = Math.sin(angle);
  const ratioA = Math.sin((1 - t) * angle) / sinTotal;
  const ratioB = Math.sin(t * angle) / sinTotal;
  out[0] = ratioA * ax + ratioB * bx;
  out[1] = ratioA * ay + ratioB * by;
  out[2] = ratioA * az + ratioB * bz;
  return out;
}

/**
 * Cubic Hermite interpolation between `a` (t = 0) and `d` (t = 1), with `b` and `c`
 * weighted by the tangent basis functions `t³ − 2t² + t` and `t³ − t²`.
 * @param out the receiving vector
 * @param a the start point
 * @param b the weight of the start tangent
 * @param c the weight of the end tangent
 * @param d the end point
 * @param t interpolation parameter
 * @returns out
 */
export function hermite<T extends vec3>(
  out: T,
  a: ReadonlyVec3,
  b: ReadonlyVec3,
  c: ReadonlyVec3,
  d: ReadonlyVec3,
  t: number,
): Out<T, vec3> {
  const factorTimes2 = t * t;
  const factor1 = factorTimes2 * (2 * t - 3) + 1;
  const factor2 = factorTimes2 * (t - 2) + t;
  const factor3 = factorTimes2 * (t - 1);
  const factor4 = factorTimes2 * (3 - 2 * t);
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const c0 = c[0];
  const c1 = c[1];
  const c2 = c[2];
  const d0 = d[0];
  const d1 = d[1];
  const d2 = d[2];
  out[0] = a0 * factor1 + b0 * factor2 + c0 * factor3 + d0 * factor4;
  out[1] = a1 * factor1 + b1 * factor2 + c1 * factor3 + d1 * factor4;
  out[2] = a2 * factor1 + b2 * factor2 + c2 * factor3 + d2 * factor4;
  return out;
}

/**
 * Cubic Bézier curve with end points `a` (t = 0), `d` (t = 1) and control points `b`, `c`:
 * `(1−t)³a + 3t(1−t)²b + 3t²(1−t)c + t³d`.
 * @param out the receiving vector
 * @param a the start point
 * @param b the first control point
 * @param c the second control point
 * @param d the end point
 * @param t interpolation parameter
 * @returns out
 */
export function bezier<T extends vec3>(
  out: T,
  a: ReadonlyVec3,
  b: ReadonlyVec3,
  c: ReadonlyVec3,
  d: ReadonlyVec3,
  t: number,
): Out<T, vec3> {
  const inverseFactor = 1 - t;
  const inverseFactorTimesTwo = inverseFactor * inverseFactor;
  const factorTimes2 = t * t;
  const factor1 = inverseFactorTimesTwo * inverseFactor;
  const factor2 = 3 * t * inverseFactorTimesTwo;
  const factor3 = 3 * factorTimes2 * inverseFactor;
  const factor4 = factorTimes2 * t;
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const c0 = c[0];
  const c1 = c[1];
  const c2 = c[2];
  const d0 = d[0];
  const d1 = d[1];
  const d2 = d[2];
  out[0] = a0 * factor1 + b0 * factor2 + c0 * factor3 + d0 * factor4;
  out[1] = a1 * factor1 + b1 * factor2 + c1 * factor3 + d1 * factor4;
  out[2] = a2 * factor1 + b2 * factor2 + c2 * factor3 + d2 * factor4;
  return out;
}

/**
 * A random vector of length `|scale|`, uniformly distributed on the sphere
 * (z uniform in [−1, 1], azimuth uniform), drawn with {@link glMatrix.RANDOM}.
 * @param out the receiving vector
 * @param scale the length of the result; 1 by default (a negative scale gives length |scale|)
 * @returns out
 */
export function random<T extends vec3>(out: T, scale?: number): Out<T, vec3> {
  // not a default parameter: that would make random.length 1, gl-matrix's is 2
  if (scale === undefined) scale = 1.0;
  const r = glMatrix.RANDOM() * 2.0 * Math.PI;
  const z = glMatrix.RANDOM() * 2.0 - 1.0;
  const zScale = Math.sqrt(1.0 - z * z) * scale;
  out[0] = Math.cos(r) * zScale;
  out[1] = Math.sin(r) * zScale;
  out[2] = z * scale;
  return out;
}

/**
 * Transforms the point `(x, y, z, 1)` by a 4×4 matrix, `p' = M · p`, and divides by
 * the resulting w (a projective transform). A w of 0 or NaN is taken as 1, so points
 * at infinity are not divided.
 * @param out the receiving vector
 * @param a the point to transform
 * @param m the column-major 4×4 matrix
 * @returns out
 */
export function transformMat4<T extends vec3>(out: T, a: ReadonlyVec3, m: ReadonlyMat4): Out<T, vec3> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = m[3] * x + m[7] * y + m[11] * z + m[15] || 1.0;
  out[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
  out[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  out[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
  return out;
}

/**
 * Transforms a vector by a 3×3 matrix, `v' = M · v` (no translation: what a
 * tangent needs; use the inverse transpose for normals).
 * @param out the receiving vector
 * @param a the vector to transform
 * @param m the column-major 3×3 matrix
 * @returns out
 */
export function transformMat3<T extends vec3>(out: T, a: ReadonlyVec3, m: ReadonlyMat3): Out<T, vec3> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  out[0] = x * m[0] + y * m[3] + z * m[6];
  out[1] = x * m[1] + y * m[4] + z * m[7];
  out[2] = x * m[2] + y * m[5] + z * m[8];
  return out;
}

/**
 * Rotates a vector by a unit quaternion, `p' = q p q⁻¹` (eqs. 48–50), computed as
 * `p + w·t + v × t` with `t = 2 v × p` (Eisele's form; `q = (v, w)`). Also rotates
 * by a dual quaternion's real part. A non-unit `q` is not normalized: the result
 * is then not a pure rotation of `a`.
 * @param out the receiving vector
 * @param a the vector to rotate
 * @param q the unit quaternion `[x, y, z, w]`
 * @returns out
 */
export function transformQuat<T extends vec3>(out: T, a: ReadonlyVec3, q: ReadonlyQuat): Out<T, vec3> {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  const vx = a[0];
  const vy = a[1];
  const vz = a[2];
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
  return out;
}

/**
 * Rotates the point `a` by `rad` about the axis through `b` parallel to x:
 * `T(b) · Rx(rad) · T(−b)` (eqs. 4–7). Positive angles turn y towards z.
 * @param out the receiving vector
 * @param a the point to rotate
 * @param b the origin of the rotation
 * @param rad the angle in radians
 * @returns out
 */
export function rotateX<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, rad: number): Out<T, vec3> {
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const p0 = a[0] - b0;
  const p1 = a[1] - b1;
  const p2 = a[2] - b2;
  const c = Math.cos(rad);
  const s = Math.sin(rad);
  out[0] = p0 + b0;
  out[1] = p1 * c - p2 * s + b1;
  out[2] = p1 * s + p2 * c + b2;
  return out;
}

/**
 * Rotates the point `a` by `rad` about the axis through `b` parallel to y:
 * `T(b) · Ry(rad) · T(−b)` (eqs. 4–7). Positive angles turn z towards x.
 * @param out the receiving vector
 * @param a the point to rotate
 * @param b the origin of the rotation
 * @param rad the angle in radians
 * @returns out
 */
export function rotateY<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, rad: number): Out<T, vec3> {
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const p0 = a[0] - b0;
  const p1 = a[1] - b1;
  const p2 = a[2] - b2;
  const c = Math.cos(rad);
  const s = Math.sin(rad);
  out[0] = p2 * s + p0 * c + b0;
  out[1] = p1 + b1;
  out[2] = p2 * c - p0 * s + b2;
  return out;
}

/**
 * Rotates the point `a` by `rad` about the axis through `b` parallel to z:
 * `T(b) · Rz(rad) · T(−b)` (eqs. 4–7). Positive angles turn x towards y.
 * @param out the receiving vector
 * @param a the point to rotate
 * @param b the origin of the rotation
 * @param rad the angle in radians
 * @returns out
 */
export function rotateZ<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3, rad: number): Out<T, vec3> {
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const p0 = a[0] - b0;
  const p1 = a[1] - b1;
  const p2 = a[2] - b2;
  const c = Math.cos(rad);
  const s = Math.sin(rad);
  out[0] = p0 * c - p1 * s + b0;
  out[1] = p0 * s + p1 * c + b1;
  out[2] = p2 + b2;
  return out;
}

/**
 * The angle between two vectors, `acos(a · b / (|a| |b|))`, in [0, π] radians.
 * Inputs need not be unit. A zero vector gives π/2; NaN input gives NaN.
 * @param a the first vector
 * @param b the second vector
 * @returns the angle in radians
 */
export function angle(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const mag = Math.sqrt((ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz));
  const cosine = mag && (ax * bx + ay * by + az * bz) / mag;
  return Math.acos(Math.min(Math.max(cosine, -1), 1));
}

/**
 * Sets every component of `out` to 0.
 * @param out the receiving vector
 * @returns out
 */
export function zero<T extends vec3>(out: T): Out<T, vec3> {
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  return out;
}

/**
 * A readable form, `"vec3(x, y, z)"`, with JavaScript's number formatting.
 * @param a the vector
 * @returns the string
 */
export function str(a: ReadonlyVec3): string {
  return `vec3(${a[0]}, ${a[1]}, ${a[2]})`;
}

/**
 * Whether the components are equal by `===` (so NaN is never equal, and −0 equals +0).
 * @param a the first vector
 * @param b the second vector
 * @returns true if all components are `===`
 */
export function exactEquals(a: ReadonlyVec3, b: ReadonlyVec3): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

/**
 * Whether the components are approximately equal: each within {@link glMatrix.EPSILON}
 * absolutely up to magnitude 1, relatively above. NaN equals nothing.
 * @param a the first vector
 * @param b the second vector
 * @returns true if every `|aᵢ − bᵢ| ≤ EPSILON · max(1, |aᵢ|, |bᵢ|)`
 */
export function equals(a: ReadonlyVec3, b: ReadonlyVec3): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  return nearlyEqual(a0, b0) && nearlyEqual(a1, b1) && nearlyEqual(a2, b2);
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
 * Applies `fn(v, v, arg)` to each vec3 stored in the flat array `a`, in place. Each
 * vector is copied into one shared Float32Array scratch vector (so values are rounded
 * to float32, as in gl-matrix), passed to `fn`, and copied back.
 * Starts at `offset`, steps by `stride`, and stops after `count` vectors or at the end
 * of `a`. A last, partial vector is read with missing components as NaN and written
 * back whole (typed arrays ignore the extra writes; a `number[]` grows), as in gl-matrix.
 * @param a the flat array of vectors
 * @param stride elements between the starts of consecutive vectors; 0 means 3 (tightly packed)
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
  fn: (out: vec3, a: vec3, arg: U) => unknown,
  arg?: U,
): Out<A, IndexedCollection> {
  if (scratch === undefined) scratch = new Float32Array(3);
  const vec = scratch;
  if (!stride) stride = 3;
  if (!offset) offset = 0;
  const l = count ? Math.min(count * stride + offset, a.length) : a.length;
  for (let i = offset; i < l; i += stride) {
    vec[0] = a[i];
    vec[1] = a[i + 1];
    vec[2] = a[i + 2];
    fn(vec, vec, arg as U);
    a[i] = vec[0];
    a[i + 1] = vec[1];
    a[i + 2] = vec[2];
  }
  return a;
}

// Extensions beyond gl-matrix for picking: project, unproject, screen rays (docs/picking.md).
export * from "./extensions/projection.js";
