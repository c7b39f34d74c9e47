/**
 * Dual quaternions `[x, y, z, w, dx, dy, dz, dw]`: a real part `r` (the rotation, a unit
 * quaternion) and a dual part `d = ½ · (t, 0) · r` (the translation `t` applied after the
 * rotation), gl-matrix 3.4.4's `quat2` namespace bit for bit. Products use the Hamilton
 * product of lecture eq. 38. Most functions expect normalized input, as in gl-matrix.
 *
 * Deviation from 3.4.4: {@link fromMat4} uses glmx's `mat4.getRotation`, which divides each
 * column by its own scale (upstream PR #501), so a non-uniformly scaled matrix gives its
 * rotation; with equal column scales the bits are unchanged.
 * @module quat2
 */
import * as glMatrix from "./common.js";
import { nearlyEqual } from "./internal.js";
import * as mat4 from "./mat4.js";
import * as quat from "./quat.js";
import type {
  Out,
  quat as Quat,
  quat2,
  ReadonlyMat4,
  ReadonlyQuat,
  ReadonlyQuat2,
  ReadonlyVec3,
  vec3,
} from "./types.js";

/**
 * Creates a new identity dual quaternion `[0, 0, 0, 1, 0, 0, 0, 0]`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @returns a new dual quaternion
 */
export function create(): quat2 {
  const dq = new glMatrix.ARRAY_TYPE(8);
  if (glMatrix.ARRAY_TYPE !== Float32Array) {
    dq[0] = 0;
    dq[1] = 0;
    dq[2] = 0;
    dq[4] = 0;
    dq[5] = 0;
    dq[6] = 0;
    dq[7] = 0;
  }
  dq[3] = 1;
  return dq;
}

/**
 * Creates a new dual quaternion with the components of `a`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param a the dual quaternion to clone
 * @returns a new dual quaternion
 */
export function clone(a: ReadonlyQuat2): quat2 {
  const dq = new glMatrix.ARRAY_TYPE(8);
  dq[0] = a[0];
  dq[1] = a[1];
  dq[2] = a[2];
  dq[3] = a[3];
  dq[4] = a[4];
  dq[5] = a[5];
  dq[6] = a[6];
  dq[7] = a[7];
  return dq;
}

/**
 * Creates a new dual quaternion from its eight components, of the current {@link glMatrix.ARRAY_TYPE}.
 * @param x1 real X component
 * @param y1 real Y component
 * @param z1 real Z component
 * @param w1 real W component
 * @param x2 dual X component
 * @param y2 dual Y component
 * @param z2 dual Z component
 * @param w2 dual W component
 * @returns a new dual quaternion
 */
export function fromValues(
  x1: number,
  y1: number,
  z1: number,
  w1: number,
  x2: number,
  y2: number,
  z2: number,
  w2: number,
): quat2 {
  const dq = new glMatrix.ARRAY_TYPE(8);
  dq[0] = x1;
  dq[1] = y1;
  dq[2] = z1;
  dq[3] = w1;
  dq[4] = x2;
  dq[5] = y2;
  dq[6] = z2;
  dq[7] = w2;
  return dq;
}

/**
 * Creates a new dual quaternion for the rotation `(x1, y1, z1, w1)` followed by the translation
 * `(x2, y2, z2)`: real part `q`, dual part `½ · (t, 0) · q` (eq. 38). `q` is expected unit length.
 * @param x1 rotation X component
 * @param y1 rotation Y component
 * @param z1 rotation Z component
 * @param w1 rotation W component
 * @param x2 translation X
 * @param y2 translation Y
 * @param z2 translation Z
 * @returns a new dual quaternion
 */
export function fromRotationTranslationValues(
  x1: number,
  y1: number,
  z1: number,
  w1: number,
  x2: number,
  y2: number,
  z2: number,
): quat2 {
  const dq = new glMatrix.ARRAY_TYPE(8);
  dq[0] = x1;
  dq[1] = y1;
  dq[2] = z1;
  dq[3] = w1;
  const ax = x2 * 0.5;
  const ay = y2 * 0.5;
  const az = z2 * 0.5;
  dq[4] = ax * w1 + ay * z1 - az * y1;
  dq[5] = ay * w1 + az * x1 - ax * z1;
  dq[6] = az * w1 + ax * y1 - ay * x1;
  dq[7] = -ax * x1 - ay * y1 - az * z1;
  return dq;
}

/**
 * Sets `out` to the rotation `q` followed by the translation `t`: real part `q`, dual part
 * `½ · (t, 0) · q` (eq. 38). `q` is expected unit length.
 * @param out the receiving dual quaternion
 * @param q the rotation, a unit quaternion
 * @param t the translation
 * @returns out
 */
export function fromRotationTranslation<T extends quat2>(out: T, q: ReadonlyQuat, t: ReadonlyVec3): Out<T, quat2> {
  const ax = t[0] * 0.5;
  const ay = t[1] * 0.5;
  const az = t[2] * 0.5;
  const bx = q[0];
  const by = q[1];
  const bz = q[2];
  const bw = q[3];
  out[0] = bx;
  out[1] = by;
  out[2] = bz;
  out[3] = bw;
  out[4] = ax * bw + ay * bz - az * by;
  out[5] = ay * bw + az * bx - ax * bz;
  out[6] = az * bw + ax * by - ay * bx;
  out[7] = -ax * bx - ay * by - az * bz;
  return out;
}

/**
 * Sets `out` to the pure translation by `t`: `[0, 0, 0, 1, t/2, 0]`.
 * @param out the receiving dual quaternion
 * @param t the translation
 * @returns out
 */
export function fromTranslation<T extends quat2>(out: T, t: ReadonlyVec3): Out<T, quat2> {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  out[4] = t[0] * 0.5;
  out[5] = t[1] * 0.5;
  out[6] = t[2] * 0.5;
  out[7] = 0;
  return out;
}

/**
 * Sets `out` to the pure rotation `q`: `[q, 0, 0, 0, 0]`.
 * @param out the receiving dual quaternion
 * @param q the rotation, expected unit length
 * @returns out
 */
export function fromRotation<T extends quat2>(out: T, q: ReadonlyQuat): Out<T, quat2> {
  out[0] = q[0];
  out[1] = q[1];
  out[2] = q[2];
  out[3] = q[3];
  out[4] = 0;
  out[5] = 0;
  out[6] = 0;
  out[7] = 0;
  return out;
}

/** fromMat4's rotation, one per precision, created on first use. */
let rotation32: Float32Array | undefined;
let rotation64: Float64Array | undefined;

/**
 * Sets `out` to the rigid transform of a 4×4 matrix: its rotation (`mat4.getRotation`, each
 * column divided by its own scale) and its translation (column 3). Shear and projection are
 * ignored; a singular matrix gives NaN components.
 * Deviation from 3.4.4 (upstream PR #501): a non-uniformly scaled matrix gives its rotation,
 * where 3.4.4 gives a wrong, non-unit one. As in gl-matrix, the rotation and translation pass
 * through arrays of the current {@link glMatrix.ARRAY_TYPE} (float32 by default) and are rounded so.
 * @param out the receiving dual quaternion
 * @param a the matrix, column-major
 * @returns out
 */
export function fromMat4<T extends quat2>(out: T, a: ReadonlyMat4): Out<T, quat2> {
  let r: Float32Array | Float64Array;
  let tx = a[12];
  let ty = a[13];
  let tz = a[14];
  if (glMatrix.ARRAY_TYPE === Float32Array) {
    if (rotation32 === undefined) rotation32 = new Float32Array(4);
    r = rotation32;
    tx = Math.fround(tx);
    ty = Math.fround(ty);
    tz = Math.fround(tz);
  } else {
    if (rotation64 === undefined) rotation64 = new Float64Array(4);
    r = rotation64;
  }
  mat4.getRotation(r, a);
  const ax = tx * 0.5;
  const ay = ty * 0.5;
  const az = tz * 0.5;
  const bx = r[0];
  const by = r[1];
  const bz = r[2];
  const bw = r[3];
  out[0] = bx;
  out[1] = by;
  out[2] = bz;
  out[3] = bw;
  out[4] = ax * bw + ay * bz - az * by;
  out[5] = ay * bw + az * bx - ax * bz;
  out[6] = az * bw + ax * by - ay * bx;
  out[7] = -ax * bx - ay * by - az * bz;
  return out;
}

/**
 * Copies `a` into `out`.
 * @param out the receiving dual quaternion
 * @param a the source dual quaternion
 * @returns out
 */
export function copy<T extends quat2>(out: T, a: ReadonlyQuat2): Out<T, quat2> {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  out[4] = a[4];
  out[5] = a[5];
  out[6] = a[6];
  out[7] = a[7];
  return out;
}

/**
 * Sets `out` to the identity `[0, 0, 0, 1, 0, 0, 0, 0]`.
 * @param out the receiving dual quaternion
 * @returns out
 */
export function identity<T extends quat2>(out: T): Out<T, quat2> {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  out[4] = 0;
  out[5] = 0;
  out[6] = 0;
  out[7] = 0;
  return out;
}

/**
 * Sets the eight components of `out`.
 * @param out the receiving dual quaternion
 * @param x1 real X component
 * @param y1 real Y component
 * @param z1 real Z component
 * @param w1 real W component
 * @param x2 dual X component
 * @param y2 dual Y component
 * @param z2 dual Z component
 * @param w2 dual W component
 * @returns out
 */
export function set<T extends quat2>(
  out: T,
  x1: number,
  y1: number,
  z1: number,
  w1: number,
  x2: number,
  y2: number,
  z2: number,
  w2: number,
): Out<T, quat2> {
  out[0] = x1;
  out[1] = y1;
  out[2] = z1;
  out[3] = w1;
  out[4] = x2;
  out[5] = y2;
  out[6] = z2;
  out[7] = w2;
  return out;
}

/** The real part (the rotation): copies `a[0..3]` into the quaternion `out` ({@link quat.copy}, the same function). */
export const getReal = quat.copy;

/**
 * The dual part: copies `a[4..7]` into the quaternion `out`.
 * @param out the receiving quaternion
 * @param a the dual quaternion
 * @returns out
 */
export function getDual<T extends Quat>(out: T, a: ReadonlyQuat2): Out<T, Quat> {
  out[0] = a[4];
  out[1] = a[5];
  out[2] = a[6];
  out[3] = a[7];
  return out;
}

/** Sets the real part: copies the quaternion `q` into `out[0..3]` ({@link quat.copy}, the same function). */
export const setReal = quat.copy;

/**
 * Sets the dual part: copies the quaternion `q` into `out[4..7]`.
 * @param out the receiving dual quaternion
 * @param q the new dual part
 * @returns out
 */
export function setDual<T extends quat2>(out: T, q: ReadonlyQuat): Out<T, quat2> {
  out[4] = q[0];
  out[5] = q[1];
  out[6] = q[2];
  out[7] = q[3];
  return out;
}

/**
 * The translation of a normalized dual quaternion: the vector part of `2 · d · r*` (eq. 38).
 * A non-normalized input gives the translation scaled by `|r|²`.
 * @param out the receiving vector
 * @param a the dual quaternion, expected normalized
 * @returns out
 */
export function getTranslation<T extends vec3>(out: T, a: ReadonlyQuat2): Out<T, vec3> {
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  const bx = -a[0];
  const by = -a[1];
  const bz = -a[2];
  const bw = a[3];
  out[0] = (ax * bw + aw * bx + ay * bz - az * by) * 2;
  out[1] = (ay * bw + aw * by + az * bx - ax * bz) * 2;
  out[2] = (az * bw + aw * bz + ax * by - ay * bx) * 2;
  return out;
}

/**
 * Translates `a` by `v` after its transform (the real part is kept): dual part `½ · (v, 0) · r + d`.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to translate
 * @param v the translation
 * @returns out
 */
export function translate<T extends quat2>(out: T, a: ReadonlyQuat2, v: ReadonlyVec3): Out<T, quat2> {
  const ax1 = a[0];
  const ay1 = a[1];
  const az1 = a[2];
  const aw1 = a[3];
  const bx1 = v[0] * 0.5;
  const by1 = v[1] * 0.5;
  const bz1 = v[2] * 0.5;
  const ax2 = a[4];
  const ay2 = a[5];
  const az2 = a[6];
  const aw2 = a[7];
  out[0] = ax1;
  out[1] = ay1;
  out[2] = az1;
  out[3] = aw1;
  out[4] = aw1 * bx1 + ay1 * bz1 - az1 * by1 + ax2;
  out[5] = aw1 * by1 + az1 * bx1 - ax1 * bz1 + ay2;
  out[6] = aw1 * bz1 + ax1 * by1 - ay1 * bx1 + az2;
  out[7] = -ax1 * bx1 - ay1 * by1 - az1 * bz1 + aw2;
  return out;
}

/**
 * Rotates `a` by `rad` about the X axis, before its transform (`a · Rx`), keeping its translation.
 * As in gl-matrix, the new real part is read back from `out` (at its precision) for the dual part.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateX<T extends quat2>(out: T, a: ReadonlyQuat2, rad: number): Out<T, quat2> {
  let bx = -a[0];
  let by = -a[1];
  let bz = -a[2];
  let bw = a[3];
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  const ax1 = ax * bw + aw * bx + ay * bz - az * by;
  const ay1 = ay * bw + aw * by + az * bx - ax * bz;
  const az1 = az * bw + aw * bz + ax * by - ay * bx;
  const aw1 = aw * bw - ax * bx - ay * by - az * bz;
  quat.rotateX(out, a, rad);
  bx = out[0];
  by = out[1];
  bz = out[2];
  bw = out[3];
  out[4] = ax1 * bw + aw1 * bx + ay1 * bz - az1 * by;
  out[5] = ay1 * bw + aw1 * by + az1 * bx - ax1 * bz;
  out[6] = az1 * bw + aw1 * bz + ax1 * by - ay1 * bx;
  out[7] = aw1 * bw - ax1 * bx - ay1 * by - az1 * bz;
  return out;
}

/**
 * Rotates `a` by `rad` about the Y axis, before its transform (`a · Ry`), keeping its translation.
 * As in gl-matrix, the new real part is read back from `out` (at its precision) for the dual part.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateY<T extends quat2>(out: T, a: ReadonlyQuat2, rad: number): Out<T, quat2> {
  let bx = -a[0];
  let by = -a[1];
  let bz = -a[2];
  let bw = a[3];
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  const ax1 = ax * bw + aw * bx + ay * bz - az * by;
  const ay1 = ay * bw + aw * by + az * bx - ax * bz;
  const az1 = az * bw + aw * bz + ax * by - ay * bx;
  const aw1 = aw * bw - ax * bx - ay * by - az * bz;
  quat.rotateY(out, a, rad);
  bx = out[0];
  by = out[1];
  bz = out[2];
  bw = out[3];
  out[4] = ax1 * bw + aw1 * bx + ay1 * bz - az1 * by;
  out[5] = ay1 * bw + aw1 * by + az1 * bx - ax1 * bz;
  out[6] = az1 * bw + aw1 * bz + ax1 * by - ay1 * bx;
  out[7] = aw1 * bw - ax1 * bx - ay1 * by - az1 * bz;
  return out;
}

/**
 * Rotates `a` by `rad` about the Z axis, before its transform (`a · Rz`), keeping its translation.
 * As in gl-matrix, the new real part is read back from `out` (at its precision) for the dual part.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateZ<T extends quat2>(out: T, a: ReadonlyQuat2, rad: number): Out<T, quat2> {
  let bx = -a[0];
  let by = -a[1];
  let bz = -a[2];
  let bw = a[3];
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  const ax1 = ax * bw + aw * bx + ay * bz - az * by;
  const ay1 = ay * bw + aw * by + az * bx - ax * bz;
  const az1 = az * bw + aw * bz + ax * by - ay * bx;
  const aw1 = aw * bw - ax * bx - ay * by - az * bz;
  quat.rotateZ(out, a, rad);
  bx = out[0];
  by = out[1];
  bz = out[2];
  bw = out[3];
  out[4] = ax1 * bw + aw1 * bx + ay1 * bz - az1 * by;
  out[5] = ay1 * bw + aw1 * by + az1 * bx - ax1 * bz;
  out[6] = az1 * bw + aw1 * bz + ax1 * by - ay1 * bx;
  out[7] = aw1 * bw - ax1 * bx - ay1 * by - az1 * bz;
  return out;
}

/**
 * Multiplies both parts of `a` by the quaternion `q` on the right (`a · q`): the rotation `q`
 * applied before `a`'s transform.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to rotate
 * @param q the rotation, expected unit length
 * @returns out
 */
export function rotateByQuatAppend<T extends quat2>(out: T, a: ReadonlyQuat2, q: ReadonlyQuat): Out<T, quat2> {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  let ax = a[0];
  let ay = a[1];
  let az = a[2];
  let aw = a[3];
  const dx = a[4];
  const dy = a[5];
  const dz = a[6];
  const dw = a[7];
  out[0] = ax * qw + aw * qx + ay * qz - az * qy;
  out[1] = ay * qw + aw * qy + az * qx - ax * qz;
  out[2] = az * qw + aw * qz + ax * qy - ay * qx;
  out[3] = aw * qw - ax * qx - ay * qy - az * qz;
  ax = dx;
  ay = dy;
  az = dz;
  aw = dw;
  out[4] = ax * qw + aw * qx + ay * qz - az * qy;
  out[5] = ay * qw + aw * qy + az * qx - ax * qz;
  out[6] = az * qw + aw * qz + ax * qy - ay * qx;
  out[7] = aw * qw - ax * qx - ay * qy - az * qz;
  return out;
}

/**
 * Multiplies both parts of `a` by the quaternion `q` on the left (`q · a`): the rotation `q`
 * applied after `a`'s transform (its translation turns too).
 * @param out the receiving dual quaternion
 * @param q the rotation, expected unit length
 * @param a the dual quaternion to rotate
 * @returns out
 */
export function rotateByQuatPrepend<T extends quat2>(out: T, q: ReadonlyQuat, a: ReadonlyQuat2): Out<T, quat2> {
  const qx = q[0];
  const qy = q[1];
  const qz = q[2];
  const qw = q[3];
  let bx = a[0];
  let by = a[1];
  let bz = a[2];
  let bw = a[3];
  const dx = a[4];
  const dy = a[5];
  const dz = a[6];
  const dw = a[7];
  out[0] = qx * bw + qw * bx + qy * bz - qz * by;
  out[1] = qy * bw + qw * by + qz * bx - qx * bz;
  out[2] = qz * bw + qw * bz + qx * by - qy * bx;
  out[3] = qw * bw - qx * bx - qy * by - qz * bz;
  bx = dx;
  by = dy;
  bz = dz;
  bw = dw;
  out[4] = qx * bw + qw * bx + qy * bz - qz * by;
  out[5] = qy * bw + qw * by + qz * bx - qx * bz;
  out[6] = qz * bw + qw * bz + qx * by - qy * bx;
  out[7] = qw * bw - qx * bx - qy * by - qz * bz;
  return out;
}

/**
 * Rotates `a` by `rad` about `axis` (normalized here), before its transform (`a · q`).
 * `|rad| < EPSILON` copies `a`; a zero axis gives NaN components.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to rotate
 * @param axis the rotation axis, any length
 * @param rad the angle in radians
 * @returns out
 */
export function rotateAroundAxis<T extends quat2>(
  out: T,
  a: ReadonlyQuat2,
  axis: ReadonlyVec3,
  rad: number,
): Out<T, quat2> {
  if (Math.abs(rad) < glMatrix.EPSILON) {
    return copy(out, a);
  }
  const axisLength = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  rad = rad * 0.5;
  const s = Math.sin(rad);
  const bx = (s * axis[0]) / axisLength;
  const by = (s * axis[1]) / axisLength;
  const bz = (s * axis[2]) / axisLength;
  const bw = Math.cos(rad);
  const ax1 = a[0];
  const ay1 = a[1];
  const az1 = a[2];
  const aw1 = a[3];
  const ax = a[4];
  const ay = a[5];
  const az = a[6];
  const aw = a[7];
  out[0] = ax1 * bw + aw1 * bx + ay1 * bz - az1 * by;
  out[1] = ay1 * bw + aw1 * by + az1 * bx - ax1 * bz;
  out[2] = az1 * bw + aw1 * bz + ax1 * by - ay1 * bx;
  out[3] = aw1 * bw - ax1 * bx - ay1 * by - az1 * bz;
  out[4] = ax * bw + aw * bx + ay * bz - az * by;
  out[5] = ay * bw + aw * by + az * bx - ax * bz;
  out[6] = az * bw + aw * bz + ax * by - ay * bx;
  out[7] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/**
 * Componentwise sum `a + b`.
 * @param out the receiving dual quaternion
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function add<T extends quat2>(out: T, a: ReadonlyQuat2, b: ReadonlyQuat2): Out<T, quat2> {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  out[3] = a[3] + b[3];
  out[4] = a[4] + b[4];
  out[5] = a[5] + b[5];
  out[6] = a[6] + b[6];
  out[7] = a[7] + b[7];
  return out;
}

/**
 * Dual quaternion product `a · b = (ar · br, ar · bd + ad · br)` (eq. 38 for each product):
 * the transform `b` followed by `a`, like the matrix product `A · B`.
 * @param out the receiving dual quaternion
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function multiply<T extends quat2>(out: T, a: ReadonlyQuat2, b: ReadonlyQuat2): Out<T, quat2> {
  const ax0 = a[0];
  const ay0 = a[1];
  const az0 = a[2];
  const aw0 = a[3];
  const bx1 = b[4];
  const by1 = b[5];
  const bz1 = b[6];
  const bw1 = b[7];
  const ax1 = a[4];
  const ay1 = a[5];
  const az1 = a[6];
  const aw1 = a[7];
  const bx0 = b[0];
  const by0 = b[1];
  const bz0 = b[2];
  const bw0 = b[3];
  out[0] = ax0 * bw0 + aw0 * bx0 + ay0 * bz0 - az0 * by0;
  out[1] = ay0 * bw0 + aw0 * by0 + az0 * bx0 - ax0 * bz0;
  out[2] = az0 * bw0 + aw0 * bz0 + ax0 * by0 - ay0 * bx0;
  out[3] = aw0 * bw0 - ax0 * bx0 - ay0 * by0 - az0 * bz0;
  out[4] = ax0 * bw1 + aw0 * bx1 + ay0 * bz1 - az0 * by1 + ax1 * bw0 + aw1 * bx0 + ay1 * bz0 - az1 * by0;
  out[5] = ay0 * bw1 + aw0 * by1 + az0 * bx1 - ax0 * bz1 + ay1 * bw0 + aw1 * by0 + az1 * bx0 - ax1 * bz0;
  out[6] = az0 * bw1 + aw0 * bz1 + ax0 * by1 - ay0 * bx1 + az1 * bw0 + aw1 * bz0 + ax1 * by0 - ay1 * bx0;
  out[7] = aw0 * bw1 - ax0 * bx1 - ay0 * by1 - az0 * bz1 + aw1 * bw0 - ax1 * bx0 - ay1 * by0 - az1 * bz0;
  return out;
}

/** Alias of {@link multiply}. */
export const mul = multiply;

/**
 * Scales all eight components by `b`.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to scale
 * @param b the scale factor
 * @returns out
 */
export function scale<T extends quat2>(out: T, a: ReadonlyQuat2, b: number): Out<T, quat2> {
  out[0] = a[0] * b;
  out[1] = a[1] * b;
  out[2] = a[2] * b;
  out[3] = a[3] * b;
  out[4] = a[4] * b;
  out[5] = a[5] * b;
  out[6] = a[6] * b;
  out[7] = a[7] * b;
  return out;
}

/** Dot product of the real parts ({@link quat.dot}, the same function). */
export const dot = quat.dot;

/**
 * Componentwise linear interpolation from `a` (t = 0) to `b` (t = 1), with `b` negated when the
 * real parts' dot product is negative (the shorter way). The result is not normalized.
 * @param out the receiving dual quaternion
 * @param a the first operand
 * @param b the second operand
 * @param t interpolation amount, usually in [0, 1]
 * @returns out
 */
export function lerp<T extends quat2>(out: T, a: ReadonlyQuat2, b: ReadonlyQuat2, t: number): Out<T, quat2> {
  const mt = 1 - t;
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const a6 = a[6];
  const a7 = a[7];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  const b6 = b[6];
  const b7 = b[7];
  if (a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3 < 0) t = -t;
  out[0] = a0 * mt + b0 * t;
  out[1] = a1 * mt + b1 * t;
  out[2] = a2 * mt + b2 * t;
  out[3] = a3 * mt + b3 * t;
  out[4] = a4 * mt + b4 * t;
  out[5] = a5 * mt + b5 * t;
  out[6] = a6 * mt + b6 * t;
  out[7] = a7 * mt + b7 * t;
  return out;
}

/**
 * Inverse: all components divided by the real part's squared length, vector parts negated.
 * For a normalized input this equals {@link conjugate}. A zero real part gives NaN or ±Infinity.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to invert
 * @returns out
 */
export function invert<T extends quat2>(out: T, a: ReadonlyQuat2): Out<T, quat2> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const sqlen = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  out[0] = -a0 / sqlen;
  out[1] = -a1 / sqlen;
  out[2] = -a2 / sqlen;
  out[3] = a3 / sqlen;
  out[4] = -a[4] / sqlen;
  out[5] = -a[5] / sqlen;
  out[6] = -a[6] / sqlen;
  out[7] = a[7] / sqlen;
  return out;
}

/**
 * Conjugate: both parts' vector components negated (eq. 44 on each part); the inverse of a
 * normalized dual quaternion.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to conjugate
 * @returns out
 */
export function conjugate<T extends quat2>(out: T, a: ReadonlyQuat2): Out<T, quat2> {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  out[3] = a[3];
  out[4] = -a[4];
  out[5] = -a[5];
  out[6] = -a[6];
  out[7] = a[7];
  return out;
}

/** Length of the real part ({@link quat.length}, the same function). */
export const length = quat.length;

/** Alias of {@link length}. */
export const len = length;

/** Squared length of the real part ({@link quat.squaredLength}, the same function). */
export const squaredLength = quat.squaredLength;

/** Alias of {@link squaredLength}. */
export const sqrLen = squaredLength;

/**
 * Normalizes: the real part to unit length, the dual part divided by the same length and made
 * orthogonal to the real part. A zero (or NaN) real part leaves `out` unchanged, as in gl-matrix.
 * @param out the receiving dual quaternion
 * @param a the dual quaternion to normalize
 * @returns out
 */
export function normalize<T extends quat2>(out: T, a: ReadonlyQuat2): Out<T, quat2> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  let magnitude = x * x + y * y + z * z + w * w;
  if (magnitude > 0) {
    magnitude = Math.sqrt(magnitude);
    const a0 = x / magnitude;
    const a1 = y / magnitude;
    const a2 = z / magnitude;
    const a3 = w / magnitude;
    const b0 = a[4];
    const b1 = a[5];
    const b2 = a[6];
    const b3 = a[7];
    const aDotB = a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3;
    out[0] = a0;
    out[1] = a1;
    out[2] = a2;
    out[3] = a3;
    out[4] = (b0 - a0 * aDotB) / magnitude;
    out[5] = (b1 - a1 * aDotB) / magnitude;
    out[6] = (b2 - a2 * aDotB) / magnitude;
    out[7] = (b3 - a3 * aDotB) / magnitude;
  }
  return out;
}

/**
 * A string `quat2(x1, y1, z1, w1, x2, y2, z2, w2)`.
 * @param a the dual quaternion
 * @returns its string form
 */
export function str(a: ReadonlyQuat2): string {
  return `quat2(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]}, ${a[4]}, ${a[5]}, ${a[6]}, ${a[7]})`;
}

/**
 * Whether all eight components are `===` (so NaN differs from itself, 0 equals −0).
 * @param a the first dual quaternion
 * @param b the second dual quaternion
 * @returns true if the components are exactly equal
 */
export function exactEquals(a: ReadonlyQuat2, b: ReadonlyQuat2): boolean {
  return (
    a[0] === b[0] &&
    a[1] === b[1] &&
    a[2] === b[2] &&
    a[3] === b[3] &&
    a[4] === b[4] &&
    a[5] === b[5] &&
    a[6] === b[6] &&
    a[7] === b[7]
  );
}

/**
 * Whether all eight components are approximately equal: `|a − b| ≤ EPSILON · max(1, |a|, |b|)`
 * each. Componentwise, so `q` and `−q` (the same transform) are not equal. NaN equals nothing.
 * @param a the first dual quaternion
 * @param b the second dual quaternion
 * @returns true if the components are approximately equal
 */
export function equals(a: ReadonlyQuat2, b: ReadonlyQuat2): boolean {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const a4 = a[4];
  const a5 = a[5];
  const a6 = a[6];
  const a7 = a[7];
  const b0 = b[0];
  const b1 = b[1];
  const b2 = b[2];
  const b3 = b[3];
  const b4 = b[4];
  const b5 = b[5];
  const b6 = b[6];
  const b7 = b[7];
  return (
    nearlyEqual(a0, b0) &&
    nearlyEqual(a1, b1) &&
    nearlyEqual(a2, b2) &&
    nearlyEqual(a3, b3) &&
    nearlyEqual(a4, b4) &&
    nearlyEqual(a5, b5) &&
    nearlyEqual(a6, b6) &&
    nearlyEqual(a7, b7)
  );
}
