/**
 * glmx extensions to `quat` from the lecture (see docs/lecture.md): rotation about the line
 * through two points (eqs. 8–10, 40), the heading–pitch–roll quaternion and its extraction
 * (eqs. 29, 31), angular displacement `d = b·a⁻¹`, the 3D angle between two orientations, the
 * rotation from one vector to another, and nlerp. Quaternions are stored `[x, y, z, w]` as in
 * gl-matrix (the lecture's `(s, v)` is `[v, s]`); products are Hamilton products (eq. 38).
 * @module
 */
import { EPSILON } from "../common.js";
import { differenceOfProducts, outOfSquareRange, rangeDivisor, scaledDiff, scaledDifference } from "../internal.js";
import type { EulerSequence, Out, quat, ReadonlyQuat, ReadonlyVec3, vec3 } from "../types.js";
import { eulerAnglesFromQuat, headingPitchRollFromEntries, quatFromEulerAngles } from "./euler.js";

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
 * Any finite points at least glMatrix.EPSILON apart: beyond |p2 − p1| ≈ 1e135 the difference is
 * first divided by its largest component (taken from halves if it overflows), below it the plain
 * formula bit for bit; every component within 2 ε (2^-52) of the exact value (test/line-functions.test.ts).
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
  let a = p2[0] - p1[0];
  let b = p2[1] - p1[1];
  let c = p2[2] - p1[2];
  const ss = a * a + b * b + c * c;
  let len: number;
  if (outOfSquareRange(ss)) {
    // |p2 − p1| beyond ~1e±135 (a rare path): scaled, so that neither |v|² nor u over- or underflows
    if (scaledDifference(p1, p2) < EPSILON) return null;
    a = scaledDiff[0] as number;
    b = scaledDiff[1] as number;
    c = scaledDiff[2] as number;
    len = scaledDiff[3] as number;
  } else {
    len = Math.sqrt(ss);
    if (len < EPSILON) return null;
  }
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
 * `qz(r) = (0, 0, sin r/2, cos r/2)` etc. (eq. 40, Hamilton products, eq. 38): the intrinsic
 * Euler sequence `fromEulerAngles(out, r, −p, −h, "ZXY")`. Note: the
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
 * `|q|²·E`, after dividing q by its largest component when |q| is outside ~1e±135), so any
 * finite length works; the zero quaternion gives [0, 0, 0].
 * @param out receives `[heading, pitch, roll]` in radians, `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`
 * @param q the orientation
 * @returns out
 * @group Lecture extensions
 */
export function getHeadingPitchRoll<V extends vec3>(out: V, q: ReadonlyQuat): Out<V, vec3> {
  let x = q[0];
  let y = q[1];
  let z = q[2];
  let w = q[3];
  let ww = w * w;
  let xx = x * x;
  let yy = y * y;
  let zz = z * z;
  if (outOfSquareRange(ww + xx + yy + zz)) {
    const d = rangeDivisor(x, y, z, w);
    x /= d;
    y /= d;
    z /= d;
    w /= d;
    ww = w * w;
    xx = x * x;
    yy = y * y;
    zz = z * z;
  }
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
 * @param a the starting orientation (need not be unit; any finite non-zero length)
 * @param b the final orientation (any finite length)
 * @returns out, or null if a is zero (no inverse); |out| = |b|/|a|, which overflows to
 *   Infinity only when that ratio is beyond float64
 * @group Lecture extensions
 */
export function angularDisplacement<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat): Out<T, quat> | null {
  let ax = a[0];
  let ay = a[1];
  let az = a[2];
  let aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  let n = ax * ax + ay * ay + az * az + aw * aw;
  let scale = 1;
  if (outOfSquareRange(n) || outOfSquareRange(bx * bx + by * by + bz * bz + bw * bw)) {
    // d = (b/db)·(a/da)⁻¹ · (db/da): no product or square over- or underflows
    const da = rangeDivisor(ax, ay, az, aw);
    const db = rangeDivisor(bx, by, bz, bw);
    ax /= da;
    ay /= da;
    az /= da;
    aw /= da;
    bx /= db;
    by /= db;
    bz /= db;
    bw /= db;
    scale = db / da;
    n = ax * ax + ay * ay + az * az + aw * aw;
  }
  if (n === 0) return null;
  let inv = scale / n;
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
 * be unit (only their directions matter; any finite length works, a length outside ~1e±135
 * being first divided by the largest component); a zero quaternion gives 0.
 * @param a the first orientation
 * @param b the second orientation
 * @returns the angle in radians, in [0, π]
 * @group Lecture extensions
 */
export function orientationAngle(a: ReadonlyQuat, b: ReadonlyQuat): number {
  const angle = orientationAngleOf(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
  if (!Number.isNaN(angle)) return angle;
  // |a|·|b| so large or small that the products over- or underflowed, a zero, or a NaN:
  // divide each by its largest component and try again (a rare path)
  const da = rangeDivisor(a[0], a[1], a[2], a[3]);
  const db = rangeDivisor(b[0], b[1], b[2], b[3]);
  const again = orientationAngleOf(
    a[0] / da,
    a[1] / da,
    a[2] / da,
    a[3] / da,
    b[0] / db,
    b[1] / db,
    b[2] / db,
    b[3] / db,
  );
  if (!Number.isNaN(again)) return again;
  const zero = (q: ReadonlyQuat) => q[0] === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0;
  return zero(a) || zero(b) ? 0 : Number.NaN;
}

/** `2·atan2(|vec(b·a*)|, |w|)`, or NaN when |b·a*|² is outside [2^-900, 2^900] (0 included). */
function orientationAngleOf(
  ax: number,
  ay: number,
  az: number,
  aw: number,
  bx: number,
  by: number,
  bz: number,
  bw: number,
): number {
  const x = bx * aw - bw * ax - by * az + bz * ay;
  const y = by * aw - bw * ay - bz * ax + bx * az;
  const z = bz * aw - bw * az - bx * ay + by * ax;
  const w = bw * aw + bx * ax + by * ay + bz * az;
  const vv = x * x + y * y + z * z;
  const n = vv + w * w;
  if (!(n > 1.2e-271 && n < 8.5e270)) return Number.NaN;
  return 2 * Math.atan2(Math.sqrt(vv), Math.abs(w));
}

/**
 * The shortest rotation taking the direction of a to the direction of b (lecture, "quaternion
 * between two vectors"): `ṽ = a × b`, `s̃ = a·b + |a||b|`, `d = (s̃, ṽ)/|(s̃, ṽ)|`. Unlike
 * gl-matrix's `quat.rotationTo`, a and b need not be unit: any finite non-zero length works (a
 * length outside ~1e±135 is first divided by the largest component). Accurate to a few ulps
 * (measured against a 40-digit reference in test/rotations.test.ts) also near parallel and
 * antiparallel: there `a × b` is computed with compensated products, and for `a·b < 0` the
 * cancelling `a·b + |a||b|` is evaluated as `|ṽ|²/(|a||b| − a·b)`. Antiparallel a, b (within
 * ~1.5e-8 rad): d is the 180° rotation `(u, 0)` about the unit axis `u = a/|a| × e`, e the
 * coordinate axis least aligned with a (the first such of x, y, z).
 * @param out the receiving quaternion
 * @param a the start vector, any non-zero length
 * @param b the target vector, any non-zero length
 * @returns out (unit), or null if a or b is the zero vector (no direction); NaN for a NaN or
 *   infinite component
 * @group Lecture extensions
 */
export function rotationBetween<T extends quat>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, quat> | null {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const aa = ax * ax + ay * ay + az * az;
  const bb = bx * bx + by * by + bz * bz;
  // zero, tiny or huge lengths: a rare path, kept out of line so this one stays inlinable
  if (outOfSquareRange(aa) || outOfSquareRange(bb)) return rotationBetweenRescaled(out, a, b);
  const lab = Math.sqrt(aa) * Math.sqrt(bb);
  let vx = (ay * bz - az * by) / lab;
  let vy = (az * bx - ax * bz) / lab;
  let vz = (ax * by - ay * bx) / lab;
  let vv = vx * vx + vy * vy + vz * vz;
  if (vv < 0.0625) {
    // within ~14° of parallel or antiparallel, where the products of a × b cancel
    vx = differenceOfProducts(ay, bz, az, by) / lab;
    vy = differenceOfProducts(az, bx, ax, bz) / lab;
    vz = differenceOfProducts(ax, by, ay, bx) / lab;
    vv = vx * vx + vy * vy + vz * vz;
  }
  const c = (ax * bx + ay * by + az * bz) / lab; // cos of the angle
  const s = c >= 0 ? 1 + c : vv / (1 - c); // 1 + c = sin²/(1 − c), without cancellation
  const n = Math.sqrt(s * s + vv);
  if (n <= ANTIPARALLEL) return halfTurnPerpendicularTo(out, ax, ay, az);
  out[0] = vx / n;
  out[1] = vy / n;
  out[2] = vz / n;
  out[3] = s / n;
  return out;
}

/** Scratch for {@link rotationBetweenRescaled}: a and b divided by their largest components. */
const rescaledA = /*@__PURE__*/ new Float64Array(3);
const rescaledB = /*@__PURE__*/ new Float64Array(3);

/** rotationBetween of a and b whose squared lengths over- or underflow (or are zero). */
function rotationBetweenRescaled<T extends quat>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, quat> | null {
  const da = rangeDivisor(a[0], a[1], a[2], 0);
  const db = rangeDivisor(b[0], b[1], b[2], 0);
  for (let i = 0; i < 3; i++) {
    rescaledA[i] = (a[i] as number) / da;
    rescaledB[i] = (b[i] as number) / db;
  }
  const aa = rescaledA[0] ** 2 + rescaledA[1] ** 2 + rescaledA[2] ** 2;
  const bb = rescaledB[0] ** 2 + rescaledB[1] ** 2 + rescaledB[2] ** 2;
  if (aa === 0 || bb === 0) return null;
  // non-finite input stays out of range: NaN, as from the formula
  if (outOfSquareRange(aa) || outOfSquareRange(bb) || Number.isNaN(aa + bb)) {
    out[0] = Number.NaN;
    out[1] = Number.NaN;
    out[2] = Number.NaN;
    out[3] = Number.NaN;
    return out;
  }
  return rotationBetween(out, rescaledA, rescaledB);
}

/**
 * The 180° rotation `(u, 0)` about `u = a/|a| × e`, e the coordinate axis least aligned with a
 * (the first such of x, y, z): rotationBetween's answer for antiparallel vectors.
 */
function halfTurnPerpendicularTo<T extends quat>(out: T, ax: number, ay: number, az: number): Out<T, quat> {
  const mx = Math.abs(ax);
  const my = Math.abs(ay);
  const mz = Math.abs(az);
  let vx: number;
  let vy: number;
  let vz: number;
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
  const n = Math.sqrt(vx * vx + vy * vy + vz * vz);
  out[0] = vx / n;
  out[1] = vy / n;
  out[2] = vz / n;
  out[3] = 0;
  return out;
}

/**
 * Normalized linear interpolation (lecture, "lerp": `q(t) = ((1−t)q0 + t·q1)/‖…‖`) along the
 * shorter arc: b is negated when `a·b < 0`, as gl-matrix's slerp does. Each component is
 * `a + t·(±b − a)` as in gl-matrix's `quat.lerp`, then normalized like `quat.normalize`.
 * Cheaper than slerp, same path, but not constant speed (fastest at t = ½).
 * If the interpolated quaternion is zero (a and b both zero, or t far outside [0, 1]),
 * out is the zero quaternion, as `quat.normalize` gives for zero. Any finite length of the
 * interpolated quaternion normalizes (outside ~1e±135 it is first divided by its largest
 * component); the sign test `a·b < 0` needs |a||b| below ~1e308.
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
  let x = ax + t * (bx - ax);
  let y = ay + t * (by - ay);
  let z = az + t * (bz - az);
  let w = aw + t * (bw - aw);
  let len = x * x + y * y + z * z + w * w;
  if (outOfSquareRange(len)) {
    const d = rangeDivisor(x, y, z, w);
    x /= d;
    y /= d;
    z /= d;
    w /= d;
    len = x * x + y * y + z * z + w * w;
  }
  if (len > 0) len = 1 / Math.sqrt(len);
  out[0] = x * len;
  out[1] = y * len;
  out[2] = z * len;
  out[3] = w * len;
  return out;
}

/**
 * The quaternion of Euler angles (a1, a2, a3) in radians in any of the 24 sequences.
 * Convention (docs/euler.md): `sequence` names the three axes in the order the angles are
 * applied, first angle first; lowercase is extrinsic (fixed axes: `"xyz"` is
 * `Rz(a3)·Ry(a2)·Rx(a1)`), uppercase intrinsic (turned axes: `"XYZ"` is `Rx(a1)·Ry(a2)·Rz(a3)`).
 * Right-handed rotations, radians.
 * gl-matrix's `quat.fromEuler(out, x°, y°, z°, order)` is this function with the uppercase
 * (intrinsic) `order` and the angles in radians in the order of its letters (for `"zyx"`:
 * z, y, x), bit for bit; so is three.js's `Euler(x, y, z, order)`.
 * @param out the receiving quaternion
 * @param a1 the first angle applied, in radians
 * @param a2 the second angle
 * @param a3 the third angle
 * @param sequence the axes, e.g. `"XYZ"` (intrinsic) or `"zxz"` (extrinsic)
 * @returns out (unit)
 * @throws RangeError if `sequence` is not one of the 24 names
 * @group Lecture extensions
 */
export function fromEulerAngles<T extends quat>(
  out: T,
  a1: number,
  a2: number,
  a3: number,
  sequence: EulerSequence,
): Out<T, quat> {
  return quatFromEulerAngles(out, a1, a2, a3, sequence);
}

/**
 * The Euler angles of orientation q in `sequence` (the inverse of {@link fromEulerAngles}),
 * read from q directly, not through its matrix. Ranges: first and third angle in (−π, π];
 * the middle one in [−π/2, π/2] (Tait–Bryan, e.g. `"XYZ"`) or [0, π] (proper, e.g. `"ZXZ"`).
 * Gimbal lock (the middle angle within about 1e-9 rad of a limit): the third angle is 0 and
 * the first carries the whole rotation about the locked axis; the middle one is not rounded
 * to the limit. The angles then reproduce q within 5e-9 rad (tested; measured at most 1.8e-9:
 * docs/euler.md), and
 * everywhere else to a few ulps. q need not be unit (only its direction matters; q and −q give
 * the same angles); the zero quaternion gives [0, 0, 0].
 * @param out receives `[a1, a2, a3]` in radians
 * @param q the orientation
 * @param sequence the axes, as for fromEulerAngles
 * @returns out
 * @throws RangeError if `sequence` is not one of the 24 names
 * @group Lecture extensions
 */
export function getEulerAngles<V extends vec3>(out: V, q: ReadonlyQuat, sequence: EulerSequence): Out<V, vec3> {
  return eulerAnglesFromQuat(out, q, sequence);
}
