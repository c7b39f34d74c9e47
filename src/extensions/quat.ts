/**
 * glmx extensions to `quat` from the lecture (see docs/lecture.md): rotation about the line
 * through two points (eqs. 8–10, 40), the heading–pitch–roll quaternion and its extraction
 * (eqs. 29, 31), angular displacement `d = b·a⁻¹`, the 3D angle between two orientations, the
 * rotation from one vector to another, and nlerp. Quaternions are stored `[x, y, z, w]` as in
 * gl-matrix (the lecture's `(s, v)` is `[v, s]`); products are Hamilton products (eq. 38).
 * @module
 */
import { EPSILON } from "../common.js";
import type { Out, quat, ReadonlyQuat, ReadonlyVec3, vec3 } from "../types.js";
import { headingPitchRollFromEntries } from "./euler.js";

/**
 * `|(s̃, ṽ)|` of unit a, b at or below which {@link rotationBetween} treats a and b as
 * antiparallel: √(float64 ε) ≈ 1.5e-8 rad from antiparallel, where the rounding error of the
 * computed axis (≈ ε/angle) and the error of the 180° fallback (≈ angle) are equal.
 */
const ANTIPARALLEL = 1.4901161193847656e-8;

/**
 * The rotation by `rad` about the direction of the line through p1 and p2 (eq. 40 with the
 * direction cosines u = (p2 − p1)/|p2 − p1| of eqs. 8–10): `(sin(θ/2)·u, cos(θ/2))`,
 * counter-clockwise looking from p2 towards p1. A quaternion has no position: combine it with
 * p1 through `mat4.fromQuatAboutPoint(out, q, p1)` (eq. 53) to get `mat4.fromRotationAboutLine`.
 * @param out the receiving quaternion
 * @param p1 a point on the axis
 * @param p2 a second point on the axis; p2 − p1 is the positive direction
 * @param rad the angle θ in radians
 * @returns out (unit), or null if |p2 − p1| < glMatrix.EPSILON (coincident points: no axis)
 * @group Lecture extensions
 */
export function fromRotationAboutLine<T extends quat>(
  out: T,
  p1: ReadonlyVec3,
  p2: ReadonlyVec3,
  rad: number,
): Out<T, quat> | null {
  const a = p2[0] - p1[0];
  const b = p2[1] - p1[1];
  const c = p2[2] - p1[2];
  const len = Math.sqrt(a * a + b * b + c * c);
  if (len < EPSILON) return null;
  const half = rad * 0.5;
  const s = Math.sin(half) / len;
  out[0] = s * a;
  out[1] = s * b;
  out[2] = s * c;
  out[3] = Math.cos(half);
  return out;
}

/**
 * The quaternion of the heading–pitch–roll orientation E(h, p, r) of eq. 29: its matrix
 * (`mat3.fromQuat`) is matrix (29). Matrix (29) equals `Rz(r) · Rx(−p) · Ry(−h)` in the
 * right-handed rotations of eqs. 4–7, so `q = qz(r) · qx(−p) · qy(−h)` with
 * `qz(r) = (0, 0, sin r/2, cos r/2)` etc. (eq. 40, Hamilton products, eq. 38). Note: the
 * slide's expansion of `qz(r)·qy(h)·qx(p)` is `Rz(r)·Ry(h)·Rx(p)`, not matrix (29); that one is
 * gl-matrix's `quat.fromEuler(out, p°, h°, r°)` (degrees, order "zyx").
 * @param out the receiving quaternion
 * @param heading h in radians (−π < h ≤ π)
 * @param pitch p in radians (−π/2 ≤ p ≤ π/2)
 * @param roll r in radians (−π < r ≤ π)
 * @returns out (unit)
 * @group Lecture extensions
 */
export function fromHeadingPitchRoll<T extends quat>(
  out: T,
  heading: number,
  pitch: number,
  roll: number,
): Out<T, quat> {
  const h = heading * 0.5;
  const p = pitch * 0.5;
  const r = roll * 0.5;
  const ch = Math.cos(h);
  const sh = Math.sin(h);
  const cp = Math.cos(p);
  const sp = Math.sin(p);
  const cr = Math.cos(r);
  const sr = Math.sin(r);
  out[0] = sr * cp * sh - cr * sp * ch;
  out[1] = -(cr * cp * sh + sr * sp * ch);
  out[2] = sr * cp * ch + cr * sp * sh;
  out[3] = cr * cp * ch - sr * sp * sh;
  return out;
}

/**
 * Heading, pitch and roll of the orientation q (eq. 31 applied to q's matrix, eq. 51), the
 * inverse of {@link fromHeadingPitchRoll} up to the sign of q. Gimbal lock (pitch within
 * ~1e-9 rad of ±π/2): `h = 0` and r from eq. 30, as `mat3.getHeadingPitchRoll`.
 * q need not be unit: only its direction matters (the matrix is taken in the homogeneous form
 * `|q|²·E`); the zero quaternion gives [0, 0, 0].
 * @param out receives `[heading, pitch, roll]` in radians, `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`
 * @param q the orientation
 * @returns out
 * @group Lecture extensions
 */
export function getHeadingPitchRoll<V extends vec3>(out: V, q: ReadonlyQuat): Out<V, vec3> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const ww = w * w;
  const xx = x * x;
  const yy = y * y;
  const zz = z * z;
  return headingPitchRollFromEntries(
    out,
    ww + xx - yy - zz, // e11
    2 * (x * y + w * z), // e21
    2 * (x * z - w * y), // e31
    2 * (y * z + w * x), // e32
    2 * (x * z + w * y), // e13
    2 * (y * z - w * x), // e23
    ww - xx - yy + zz, // e33
  );
}

/**
 * The angular displacement from orientation a to orientation b (lecture, "angular
 * displacement"): `d = b · a⁻¹` (eq. 45 inverse, eq. 38 product), so that `d · a = b`.
 * The lecture's "always the shortest path": d is negated when its scalar part is negative, so
 * its angle is at most π (270° one way comes out as 90° the other); then `d · a = ±b`, the same
 * orientation. For unit a and b, d is unit and its scalar part is |a·b|.
 * @param out the receiving quaternion
 * @param a the starting orientation (need not be unit)
 * @param b the final orientation
 * @returns out, or null if a is zero (no inverse)
 * @group Lecture extensions
 */
export function angularDisplacement<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat): Out<T, quat> | null {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  let inv = 1 / (ax * ax + ay * ay + az * az + aw * aw);
  if (inv === Infinity) return null;
  const w = bw * aw + bx * ax + by * ay + bz * az;
  if (w < 0) inv = -inv;
  out[0] = (bx * aw - bw * ax - by * az + bz * ay) * inv;
  out[1] = (by * aw - bw * ay - bz * ax + bx * az) * inv;
  out[2] = (bz * aw - bw * az - bx * ay + by * ax) * inv;
  out[3] = w * inv;
  return out;
}

/**
 * The 3D rotation angle between orientations a and b (lecture, "dot product of quaternions"):
 * the angle of `d = b·a*`, `θ = 2·atan2(|vec(d)|, |a·b|)`, in [0, π]; equal to gl-matrix's
 * `quat.getAngle(a, b) = acos(2(a·b)² − 1)` for unit inputs, but accurate for small angles and
 * never NaN when rounding pushes |a·b| past 1. q and −q give the same angle; a and b need not
 * be unit (only their directions matter); a zero quaternion gives 0.
 * @param a the first orientation
 * @param b the second orientation
 * @returns the angle in radians, in [0, π]
 * @group Lecture extensions
 */
export function orientationAngle(a: ReadonlyQuat, b: ReadonlyQuat): number {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  const x = bx * aw - bw * ax - by * az + bz * ay;
  const y = by * aw - bw * ay - bz * ax + bx * az;
  const z = bz * aw - bw * az - bx * ay + by * ax;
  const w = bw * aw + bx * ax + by * ay + bz * az;
  return 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w));
}

/**
 * The shortest rotation taking the direction of a to the direction of b (lecture, "quaternion
 * between two vectors"): `ṽ = a × b`, `s̃ = a·b + |a||b|`, `d = (s̃, ṽ)/|(s̃, ṽ)|`, computed on
 * a/|a| and b/|b| (the same d, without overflow). Unlike gl-matrix's `quat.rotationTo`, a and
 * b need not be unit. Antiparallel a, b (within ~1.5e-8 rad): the formula gives 0, so d is the
 * 180° rotation `(u, 0)` about the unit axis `u = a/|a| × e`, e the coordinate axis least
 * aligned with a (the first such of x, y, z).
 * @param out the receiving quaternion
 * @param a the start vector, any non-zero length
 * @param b the target vector, any non-zero length
 * @returns out (unit), or null if a or b is the zero vector (no direction)
 * @group Lecture extensions
 */
export function rotationBetween<T extends quat>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, quat> | null {
  let ax = a[0];
  let ay = a[1];
  let az = a[2];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  const la = Math.sqrt(ax * ax + ay * ay + az * az);
  const lb = Math.sqrt(bx * bx + by * by + bz * bz);
  if (la === 0 || lb === 0) return null;
  ax /= la;
  ay /= la;
  az /= la;
  bx /= lb;
  by /= lb;
  bz /= lb;
  let vx = ay * bz - az * by;
  let vy = az * bx - ax * bz;
  let vz = ax * by - ay * bx;
  let s = ax * bx + ay * by + az * bz + 1;
  let n = Math.sqrt(s * s + vx * vx + vy * vy + vz * vz);
  if (n <= ANTIPARALLEL) {
    const mx = Math.abs(ax);
    const my = Math.abs(ay);
    const mz = Math.abs(az);
    if (mx <= my && mx <= mz) {
      // a × x̂
      vx = 0;
      vy = az;
      vz = -ay;
    } else if (my <= mz) {
      // a × ŷ
      vx = -az;
      vy = 0;
      vz = ax;
    } else {
      // a × ẑ
      vx = ay;
      vy = -ax;
      vz = 0;
    }
    s = 0;
    n = Math.sqrt(vx * vx + vy * vy + vz * vz);
  }
  out[0] = vx / n;
  out[1] = vy / n;
  out[2] = vz / n;
  out[3] = s / n;
  return out;
}

/**
 * Normalized linear interpolation (lecture, "lerp": `q(t) = ((1−t)q0 + t·q1)/‖…‖`) along the
 * shorter arc: b is negated when `a·b < 0`, as gl-matrix's slerp does. Each component is
 * `a + t·(±b − a)` as in gl-matrix's `quat.lerp`, then normalized like `quat.normalize`.
 * Cheaper than slerp, same path, but not constant speed (fastest at t = ½).
 * If the interpolated quaternion is zero (a and b both zero, or t far outside [0, 1]),
 * out is the zero quaternion, as `quat.normalize` gives for zero.
 * @param out the receiving quaternion
 * @param a the start (t = 0)
 * @param b the end (t = 1)
 * @param t the interpolation parameter, usually in [0, 1]
 * @returns out (unit unless zero, see above)
 * @group Lecture extensions
 */
export function nlerp<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number): Out<T, quat> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  if (ax * bx + ay * by + az * bz + aw * bw < 0) {
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  const x = ax + t * (bx - ax);
  const y = ay + t * (by - ay);
  const z = az + t * (bz - az);
  const w = aw + t * (bw - aw);
  let len = x * x + y * y + z * z + w * w;
  if (len > 0) len = 1 / Math.sqrt(len);
  out[0] = x * len;
  out[1] = y * len;
  out[2] = z * len;
  out[3] = w * len;
  return out;
}
