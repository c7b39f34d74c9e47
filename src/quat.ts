/**
 * Quaternions `[x, y, z, w]` (vector part first, scalar `w` last), gl-matrix
 * 3.4.4's `quat` namespace bit for bit. A unit quaternion is a rotation
 * (lecture eq. 40); `q` and `−q` are the same rotation. Angles are in radians,
 * except {@link fromEuler}, which takes degrees as gl-matrix does.
 *
 * Deviations from 3.4.4 (upstream fixes, see docs/compat.md): {@link getAngle}
 * and {@link getAxisAngle} clamp their `acos` argument to [−1, 1], so they give
 * an angle where 3.4.4 gives NaN; every other result is unchanged.
 * @module quat
 */
import * as glMatrix from "./common.js";
import type { Out, quat, ReadonlyMat3, ReadonlyQuat, ReadonlyVec3, vec3 } from "./types.js";
import * as vec4 from "./vec4.js";

/**
 * Creates a new identity quaternion `[0, 0, 0, 1]`, of the current {@link glMatrix.ARRAY_TYPE}.
 * @returns a new quaternion
 */
export function create(): quat {
  const out = new glMatrix.ARRAY_TYPE(4);
  if (glMatrix.ARRAY_TYPE !== Float32Array) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
  }
  out[3] = 1;
  return out;
}

/**
 * Sets `out` to the identity quaternion `[0, 0, 0, 1]`.
 * @param out the receiving quaternion
 * @returns out
 */
export function identity<T extends quat>(out: T): Out<T, quat> {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/**
 * Sets `out` to the rotation by `rad` about `axis`: `(sin(rad/2) · axis, cos(rad/2))` (eq. 40).
 * The axis is used as given: a non-unit axis gives a non-unit quaternion, a zero axis `[0, 0, 0, cos(rad/2)]`.
 * @param out the receiving quaternion
 * @param axis the rotation axis, expected unit length
 * @param rad the angle in radians
 * @returns out
 */
export function setAxisAngle<T extends quat>(out: T, axis: ReadonlyVec3, rad: number): Out<T, quat> {
  rad = rad * 0.5;
  const s = Math.sin(rad);
  out[0] = s * axis[0];
  out[1] = s * axis[1];
  out[2] = s * axis[2];
  out[3] = Math.cos(rad);
  return out;
}

/**
 * Decomposes a unit quaternion into its rotation axis (written to `out_axis`) and angle
 * `2 · acos(w)` in [0, 2π] (so the rotation by −90° about z comes back as 270° about z).
 * When `sin(angle/2) ≤ EPSILON` (no rotation) the axis is `[1, 0, 0]`.
 * Deviation from 3.4.4 (upstream PR #502): `w` is clamped to [−1, 1], so a `w` rounded
 * just above 1 gives angle 0 where 3.4.4 gives NaN. A non-unit quaternion gives a meaningless
 * result (the zero quaternion: axis `[0, 0, 0]`, angle π).
 * @param out_axis the receiving axis
 * @param q the quaternion to decompose, expected unit length
 * @returns the angle in radians
 */
export function getAxisAngle(out_axis: vec3, q: ReadonlyQuat): number {
  let w: number = q[3];
  // clamp (upstream PR #502); NaN stays NaN
  if (w > 1) w = 1;
  else if (w < -1) w = -1;
  const half = Math.acos(w); // gl-matrix's rad / 2.0, exactly: rad = half · 2
  const s = Math.sin(half);
  if (s > glMatrix.EPSILON) {
    out_axis[0] = q[0] / s;
    out_axis[1] = q[1] / s;
    out_axis[2] = q[2] / s;
  } else {
    // no rotation: any axis will do
    out_axis[0] = 1;
    out_axis[1] = 0;
    out_axis[2] = 0;
  }
  return half * 2.0;
}

/**
 * The angle of the rotation that takes unit quaternion `a` to `b`: `acos(2 (a·b)² − 1)`, in [0, π].
 * Deviation from 3.4.4 (upstream PR #499): the `acos` argument is clamped to at most 1, so
 * `getAngle(q, q)` is 0 where 3.4.4 often gives NaN (the argument is never below −1).
 * Non-unit quaternions give a meaningless result.
 * @param a the first unit quaternion
 * @param b the second unit quaternion
 * @returns the angle in radians
 */
export function getAngle(a: ReadonlyQuat, b: ReadonlyQuat): number {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  let c = 2 * d * d - 1;
  // clamp (upstream PR #499); c ≥ −1 always, and NaN stays NaN
  if (c > 1) c = 1;
  return Math.acos(c);
}

/**
 * Hamilton product `a · b` (eq. 38): the rotation `b` followed by `a`.
 * @param out the receiving quaternion
 * @param a the first operand
 * @param b the second operand
 * @returns out
 */
export function multiply<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat): Out<T, quat> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/**
 * Rotates `a` by `rad` about the X axis: `a · (sin(rad/2), 0, 0, cos(rad/2))` (eqs. 38, 40).
 * @param out the receiving quaternion
 * @param a the quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateX<T extends quat>(out: T, a: ReadonlyQuat, rad: number): Out<T, quat> {
  rad *= 0.5;
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bx = Math.sin(rad);
  const bw = Math.cos(rad);
  out[0] = ax * bw + aw * bx;
  out[1] = ay * bw + az * bx;
  out[2] = az * bw - ay * bx;
  out[3] = aw * bw - ax * bx;
  return out;
}

/**
 * Rotates `a` by `rad` about the Y axis: `a · (0, sin(rad/2), 0, cos(rad/2))` (eqs. 38, 40).
 * @param out the receiving quaternion
 * @param a the quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateY<T extends quat>(out: T, a: ReadonlyQuat, rad: number): Out<T, quat> {
  rad *= 0.5;
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const by = Math.sin(rad);
  const bw = Math.cos(rad);
  out[0] = ax * bw - az * by;
  out[1] = ay * bw + aw * by;
  out[2] = az * bw + ax * by;
  out[3] = aw * bw - ay * by;
  return out;
}

/**
 * Rotates `a` by `rad` about the Z axis: `a · (0, 0, sin(rad/2), cos(rad/2))` (eqs. 38, 40).
 * @param out the receiving quaternion
 * @param a the quaternion to rotate
 * @param rad the angle in radians
 * @returns out
 */
export function rotateZ<T extends quat>(out: T, a: ReadonlyQuat, rad: number): Out<T, quat> {
  rad *= 0.5;
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  const bz = Math.sin(rad);
  const bw = Math.cos(rad);
  out[0] = ax * bw + ay * bz;
  out[1] = ay * bw - ax * bz;
  out[2] = az * bw + aw * bz;
  out[3] = aw * bw - az * bz;
  return out;
}

/**
 * Copies x, y, z of `a` and sets `w = √|1 − x² − y² − z²|`, the non-negative `w` of a unit
 * quaternion (the input `w` is ignored). If `x² + y² + z² > 1` the result is not unit.
 * @param out the receiving quaternion
 * @param a the quaternion whose x, y, z are used
 * @returns out
 */
export function calculateW<T extends quat>(out: T, a: ReadonlyQuat): Out<T, quat> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = Math.sqrt(Math.abs(1.0 - x * x - y * y - z * z));
  return out;
}

/**
 * Quaternion exponential: `e^w · (sin r · v/r, cos r)` with `v = (x, y, z)`, `r = |v|`
 * (for `r = 0`: `(0, 0, 0, e^w)`). Defined for any quaternion.
 * @param out the receiving quaternion
 * @param a the quaternion to exponentiate
 * @returns out
 */
export function exp<T extends quat>(out: T, a: ReadonlyQuat): Out<T, quat> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  const r = Math.sqrt(x * x + y * y + z * z);
  const et = Math.exp(w);
  const s = r > 0 ? (et * Math.sin(r)) / r : 0;
  out[0] = x * s;
  out[1] = y * s;
  out[2] = z * s;
  out[3] = et * Math.cos(r);
  return out;
}

/**
 * Quaternion natural logarithm: `(atan2(r, w) · v/r, ln |q|)` with `v = (x, y, z)`, `r = |v|`
 * (for `r = 0`: `(0, 0, 0, ln |w|)`). The zero quaternion gives `w = −Infinity`.
 * @param out the receiving quaternion
 * @param a the quaternion to take the logarithm of
 * @returns out
 */
export function ln<T extends quat>(out: T, a: ReadonlyQuat): Out<T, quat> {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = a[3];
  const r = Math.sqrt(x * x + y * y + z * z);
  const t = r > 0 ? Math.atan2(r, w) / r : 0;
  out[0] = x * t;
  out[1] = y * t;
  out[2] = z * t;
  out[3] = 0.5 * Math.log(x * x + y * y + z * z + w * w);
  return out;
}

/**
 * Scalar power `a^b = exp(b · ln a)`; for a unit quaternion, the rotation angle scaled by `b`.
 * As in gl-matrix, the intermediate `ln a` and `b · ln a` are stored in `out` (and so rounded to its precision).
 * @param out the receiving quaternion
 * @param a the quaternion to raise
 * @param b the exponent
 * @returns out
 */
export function pow<T extends quat>(out: T, a: ReadonlyQuat, b: number): Out<T, quat> {
  ln(out, a);
  vec4.scale(out, out, b);
  exp(out, out);
  return out;
}

/**
 * Spherical linear interpolation from `a` (t = 0) to `b` (t = 1) along the shorter arc
 * (`b` is negated when `a·b < 0`): `sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b`, `θ = acos |a·b|`.
 * Falls back to linear interpolation when `1 − |a·b| ≤ EPSILON`. Inputs are expected unit length.
 * @param out the receiving quaternion
 * @param a the start quaternion
 * @param b the end quaternion
 * @param t interpolation amount, usually in [0, 1]
 * @returns out
 */
export function slerp<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number): Out<T, quat> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  let cosom = ax * bx + ay * by + az * bz + aw * bw;
  if (cosom < 0.0) {
    cosom = -cosom;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  let scale0: number;
  let scale1: number;
  if (1.0 - cosom > glMatrix.EPSILON) {
    const omega = Math.acos(cosom);
    const sinom = Math.sin(omega);
    scale0 = Math.sin((1.0 - t) * omega) / sinom;
    scale1 = Math.sin(t * omega) / sinom;
  } else {
    // nearly the same rotation: linear interpolation
    scale0 = 1.0 - t;
    scale1 = t;
  }
  out[0] = scale0 * ax + scale1 * bx;
  out[1] = scale0 * ay + scale1 * by;
  out[2] = scale0 * az + scale1 * bz;
  out[3] = scale0 * aw + scale1 * bw;
  return out;
}

/**
 * Sets `out` to a uniformly distributed random unit quaternion (Shoemake's method,
 * three calls of {@link glMatrix.RANDOM}).
 * @param out the receiving quaternion
 * @returns out
 */
export function random<T extends quat>(out: T): Out<T, quat> {
  const u1 = glMatrix.RANDOM();
  const u2 = glMatrix.RANDOM();
  const u3 = glMatrix.RANDOM();
  const sqrt1MinusU1 = Math.sqrt(1 - u1);
  const sqrtU1 = Math.sqrt(u1);
  out[0] = sqrt1MinusU1 * Math.sin(2.0 * Math.PI * u2);
  out[1] = sqrt1MinusU1 * Math.cos(2.0 * Math.PI * u2);
  out[2] = sqrtU1 * Math.sin(2.0 * Math.PI * u3);
  out[3] = sqrtU1 * Math.cos(2.0 * Math.PI * u3);
  return out;
}

/**
 * Inverse `q* / |q|²` (eq. 45). The zero quaternion gives `[−0, −0, −0, 0]` (not NaN).
 * @param out the receiving quaternion
 * @param a the quaternion to invert
 * @returns out
 */
export function invert<T extends quat>(out: T, a: ReadonlyQuat): Out<T, quat> {
  const a0 = a[0];
  const a1 = a[1];
  const a2 = a[2];
  const a3 = a[3];
  const dot = a0 * a0 + a1 * a1 + a2 * a2 + a3 * a3;
  const invDot = dot ? 1.0 / dot : 0;
  out[0] = -a0 * invDot;
  out[1] = -a1 * invDot;
  out[2] = -a2 * invDot;
  out[3] = a3 * invDot;
  return out;
}

/**
 * Conjugate `(−x, −y, −z, w)` (eq. 44); the inverse for a unit quaternion.
 * @param out the receiving quaternion
 * @param a the quaternion to conjugate
 * @returns out
 */
export function conjugate<T extends quat>(out: T, a: ReadonlyQuat): Out<T, quat> {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  out[3] = a[3];
  return out;
}

/**
 * Quaternion of a 3×3 rotation matrix (Shoemake's method), the inverse of eq. 51. The result
 * is not normalized: for a rotation matrix it is unit up to rounding; a scaled matrix gives a
 * non-unit quaternion that is not simply a multiple of the rotation's; the zero matrix gives `[0.5, 0, 0, 0]`.
 * @param out the receiving quaternion
 * @param m the rotation matrix, column-major
 * @returns out
 */
export function fromMat3<T extends quat>(out: T, m: ReadonlyMat3): Out<T, quat> {
  const fTrace = m[0] + m[4] + m[8];
  let fRoot: number;
  if (fTrace > 0.0) {
    // |w| > 1/2
    fRoot = Math.sqrt(fTrace + 1.0); // 2w
    out[3] = 0.5 * fRoot;
    fRoot = 0.5 / fRoot; // 1/(4w)
    out[0] = (m[5] - m[7]) * fRoot;
    out[1] = (m[6] - m[2]) * fRoot;
    out[2] = (m[1] - m[3]) * fRoot;
  } else {
    // |w| <= 1/2: start from the largest diagonal element m[i·3 + i]. (Unrolling the three
    // cases measured ~15% slower in V8 than this index arithmetic.)
    let i = 0;
    if (m[4] > m[0]) i = 1;
    if (m[8] > m[i * 3 + i]) i = 2;
    const j = (i + 1) % 3;
    const k = (i + 2) % 3;
    fRoot = Math.sqrt(m[i * 3 + i] - m[j * 3 + j] - m[k * 3 + k] + 1.0);
    out[i] = 0.5 * fRoot;
    fRoot = 0.5 / fRoot;
    out[3] = (m[j * 3 + k] - m[k * 3 + j]) * fRoot;
    out[j] = (m[j * 3 + i] + m[i * 3 + j]) * fRoot;
    out[k] = (m[k * 3 + i] + m[i * 3 + k]) * fRoot;
  }
  return out;
}

/**
 * Quaternion of Euler angles in DEGREES (as gl-matrix), for the intrinsic rotation order
 * `order`: `"abc"` gives the product `qa · qb · qc` of the single-axis rotations (eq. 40), so the
 * default `"zyx"` ({@link glMatrix.ANGLE_ORDER}) is `qz · qy · qx`, x applied first.
 * This is not the lecture's heading–pitch–roll `E(h, p, r)` (eq. 28).
 * @param out the receiving quaternion
 * @param x angle about the X axis, in degrees
 * @param y angle about the Y axis, in degrees
 * @param z angle about the Z axis, in degrees
 * @param order intrinsic order, `"zyx"` by default
 * @returns out
 * @throws Error `Unknown angle order <order>` for any other order string
 */
export function fromEuler<T extends quat>(
  out: T,
  x: number,
  y: number,
  z: number,
  order: "xyz" | "xzy" | "yxz" | "yzx" | "zxy" | "zyx" = glMatrix.ANGLE_ORDER,
): Out<T, quat> {
  const halfToRad = 0.008726646259971648; // Math.PI / 360, the same double
  x *= halfToRad;
  z *= halfToRad;
  y *= halfToRad;
  const sx = Math.sin(x);
  const cx = Math.cos(x);
  const sy = Math.sin(y);
  const cy = Math.cos(y);
  const sz = Math.sin(z);
  const cz = Math.cos(z);
  // Every order uses the same eight triple products, only the signs differ; gl-matrix's
  // `sx * cy * cz` is `(sx * cy) * cz`, so sharing the pair products keeps the bits.
  const sxcy = sx * cy;
  const cxsy = cx * sy;
  const cxcy = cx * cy;
  const sxsy = sx * sy;
  const a = sxcy * cz;
  const b = cxsy * sz;
  const c = cxsy * cz;
  const d = sxcy * sz;
  const e = cxcy * sz;
  const f = sxsy * cz;
  const g = cxcy * cz;
  const h = sxsy * sz;
  if (order === "zyx") {
    out[0] = a - b;
    out[1] = c + d;
    out[2] = e - f;
    out[3] = g + h;
    return out;
  }
  // The other orders live in their own function: this one stays under V8's 460-byte
  // bytecode inlining limit, and an inlined default order folds the comparison (108 → 87 ns).
  return fromEulerOrder(out, order, a, b, c, d, e, f, g, h);
}

/** fromEuler's non-default orders: the signs of the shared triple products. */
function fromEulerOrder<T extends quat>(
  out: T,
  order: string,
  a: number,
  b: number,
  c: number,
  d: number,
  e: number,
  f: number,
  g: number,
  h: number,
): T {
  switch (order) {
    case "xyz":
      out[0] = a + b;
      out[1] = c - d;
      out[2] = e + f;
      out[3] = g - h;
      break;
    case "xzy":
      out[0] = a - b;
      out[1] = c - d;
      out[2] = e + f;
      out[3] = g + h;
      break;
    case "yxz":
      out[0] = a + b;
      out[1] = c - d;
      out[2] = e - f;
      out[3] = g + h;
      break;
    case "yzx":
      out[0] = a + b;
      out[1] = c + d;
      out[2] = e - f;
      out[3] = g - h;
      break;
    case "zxy":
      out[0] = a - b;
      out[1] = c + d;
      out[2] = e + f;
      out[3] = g - h;
      break;
    default:
      throw new Error(`Unknown angle order ${order}`);
  }
  return out;
}

/**
 * A string `quat(x, y, z, w)`.
 * @param a the quaternion
 * @returns its string form
 */
export function str(a: ReadonlyQuat): string {
  return `quat(${a[0]}, ${a[1]}, ${a[2]}, ${a[3]})`;
}

/** Creates a new quaternion with the components of `a` ({@link vec4.clone}, the same function). */
export const clone = vec4.clone;

/** Creates a new quaternion `[x, y, z, w]` ({@link vec4.fromValues}, the same function). */
export const fromValues = vec4.fromValues;

/** Copies `a` into `out` ({@link vec4.copy}, the same function). */
export const copy = vec4.copy;

/** Sets the components of `out` to `x, y, z, w` ({@link vec4.set}, the same function). */
export const set = vec4.set;

/** Componentwise sum `a + b` (eq. 37; {@link vec4.add}, the same function). */
export const add = vec4.add;

/** Alias of {@link multiply}. */
export const mul = multiply;

/** Scalar multiple `b · a` (eq. 36; {@link vec4.scale}, the same function). */
export const scale = vec4.scale;

/** Dot product `a·b`, the cosine of half the angle between unit rotations ({@link vec4.dot}, the same function). */
export const dot = vec4.dot;

/** Componentwise linear interpolation, not normalized ({@link vec4.lerp}, the same function). */
export const lerp = vec4.lerp;

/** Norm `|q|` (eqs. 41, 42; {@link vec4.length}, the same function). */
export const length = vec4.length;

/** Alias of {@link length}. */
export const len = length;

/** Squared norm `|q|²` ({@link vec4.squaredLength}, the same function). */
export const squaredLength = vec4.squaredLength;

/** Alias of {@link squaredLength}. */
export const sqrLen = squaredLength;

/** Scales `a` to unit length; the zero quaternion stays zero ({@link vec4.normalize}, the same function). */
export const normalize = vec4.normalize;

/** Whether all four components are `===` ({@link vec4.exactEquals}, the same function). */
export const exactEquals = vec4.exactEquals;

/**
 * Whether two unit quaternions are approximately the same rotation: `|a·b| ≥ 1 − EPSILON`,
 * so `q` and `−q` are equal. Non-unit inputs compare by their dot product all the same.
 * @param a the first unit quaternion
 * @param b the second unit quaternion
 * @returns true if they represent nearly the same rotation
 */
export function equals(a: ReadonlyQuat, b: ReadonlyQuat): boolean {
  return Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) >= 1 - glMatrix.EPSILON;
}

/**
 * The shortest rotation taking unit vector `a` to unit vector `b`: `normalize(a × b, 1 + a·b)`
 * (the lecture's quaternion between two vectors). Parallel (`a·b > 0.999999`) gives the identity;
 * antiparallel (`a·b < −0.999999`) gives a 180° turn about `x̂ × a` (or `ŷ × a` if that is ~0).
 * Zero or non-unit vectors give a meaningless result.
 * @param out the receiving quaternion
 * @param a the initial unit vector
 * @param b the destination unit vector
 * @returns out
 */
export function rotationTo<T extends quat>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, quat> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const dot = ax * bx + ay * by + az * bz;
  // The rare antiparallel case lives in its own function: this one stays under V8's
  // 460-byte bytecode inlining limit (27 → 22 ns per call).
  if (dot < -0.999999) return rotationHalfTurn(out, ax, ay, az);
  if (dot > 0.999999) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    out[3] = 1;
    return out;
  }
  // gl-matrix keeps the cross product in a Float32Array scratch vector: Math.fround where it stores.
  const x = Math.fround(ay * bz - az * by);
  const y = Math.fround(az * bx - ax * bz);
  const z = Math.fround(ax * by - ay * bx);
  // gl-matrix normalizes out in place: w is read back at out's precision.
  out[3] = 1 + dot;
  const w: number = out[3];
  let l = x * x + y * y + z * z + w * w;
  if (l > 0) l = 1 / Math.sqrt(l);
  out[0] = x * l;
  out[1] = y * l;
  out[2] = z * l;
  out[3] = w * l;
  return out;
}

/** rotationTo's a ≈ −b case: a half turn about x̂ × a (or ŷ × a), as gl-matrix computes it. */
function rotationHalfTurn<T extends quat>(out: T, ax: number, ay: number, az: number): T {
  // gl-matrix keeps the cross product in a Float32Array scratch vector: Math.fround where it stores.
  // x̂ × a, literally (the 0· and 1· terms keep gl-matrix's NaN and signed-zero results)
  let x = Math.fround(0 * az - 0 * ay);
  let y = Math.fround(0 * ax - 1 * az);
  let z = Math.fround(1 * ay - 0 * ax);
  if (Math.sqrt(x * x + y * y + z * z) < 0.000001) {
    // ŷ × a
    x = Math.fround(1 * az - 0 * ay);
    y = Math.fround(0 * ax - 0 * az);
    z = Math.fround(0 * ay - 1 * ax);
  }
  let l = x * x + y * y + z * z;
  if (l > 0) l = 1 / Math.sqrt(l);
  // setAxisAngle(out, normalized axis, π)
  const s = Math.sin(Math.PI * 0.5);
  out[0] = s * Math.fround(x * l);
  out[1] = s * Math.fround(y * l);
  out[2] = s * Math.fround(z * l);
  out[3] = Math.cos(Math.PI * 0.5);
  return out;
}

/**
 * Spherical quadrangle interpolation (squad) with control points: `slerp(slerp(a, d, t),
 * slerp(b, c, t), 2t(1 − t))`. Inputs are expected unit length.
 * As in gl-matrix, the two inner results are rounded to float32 (its scratch quaternions are Float32Array).
 * @param out the receiving quaternion
 * @param a the start quaternion
 * @param b the first control point
 * @param c the second control point
 * @param d the end quaternion
 * @param t interpolation amount, in [0, 1]
 * @returns out
 */
export function sqlerp<T extends quat>(
  out: T,
  a: ReadonlyQuat,
  b: ReadonlyQuat,
  c: ReadonlyQuat,
  d: ReadonlyQuat,
  t: number,
): Out<T, quat> {
  // p = slerp(a, d, t), stored as float32
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let dx = d[0];
  let dy = d[1];
  let dz = d[2];
  let dw = d[3];
  let cosom = ax * dx + ay * dy + az * dz + aw * dw;
  if (cosom < 0.0) {
    cosom = -cosom;
    dx = -dx;
    dy = -dy;
    dz = -dz;
    dw = -dw;
  }
  let s0 = 1.0 - t;
  let s1 = t;
  if (1.0 - cosom > glMatrix.EPSILON) {
    const omega = Math.acos(cosom);
    const sinom = Math.sin(omega);
    s0 = Math.sin((1.0 - t) * omega) / sinom;
    s1 = Math.sin(t * omega) / sinom;
  }
  const px = Math.fround(s0 * ax + s1 * dx);
  const py = Math.fround(s0 * ay + s1 * dy);
  const pz = Math.fround(s0 * az + s1 * dz);
  const pw = Math.fround(s0 * aw + s1 * dw);
  // r = slerp(b, c, t), stored as float32
  const bx = b[0];
  const by = b[1];
  const bz = b[2];
  const bw = b[3];
  let cx = c[0];
  let cy = c[1];
  let cz = c[2];
  let cw = c[3];
  cosom = bx * cx + by * cy + bz * cz + bw * cw;
  if (cosom < 0.0) {
    cosom = -cosom;
    cx = -cx;
    cy = -cy;
    cz = -cz;
    cw = -cw;
  }
  s0 = 1.0 - t;
  s1 = t;
  if (1.0 - cosom > glMatrix.EPSILON) {
    const omega = Math.acos(cosom);
    const sinom = Math.sin(omega);
    s0 = Math.sin((1.0 - t) * omega) / sinom;
    s1 = Math.sin(t * omega) / sinom;
  }
  let rx = Math.fround(s0 * bx + s1 * cx);
  let ry = Math.fround(s0 * by + s1 * cy);
  let rz = Math.fround(s0 * bz + s1 * cz);
  let rw = Math.fround(s0 * bw + s1 * cw);
  // out = slerp(p, r, 2t(1 − t))
  const u = 2 * t * (1 - t);
  cosom = px * rx + py * ry + pz * rz + pw * rw;
  if (cosom < 0.0) {
    cosom = -cosom;
    rx = -rx;
    ry = -ry;
    rz = -rz;
    rw = -rw;
  }
  s0 = 1.0 - u;
  s1 = u;
  if (1.0 - cosom > glMatrix.EPSILON) {
    const omega = Math.acos(cosom);
    const sinom = Math.sin(omega);
    s0 = Math.sin((1.0 - u) * omega) / sinom;
    s1 = Math.sin(u * omega) / sinom;
  }
  out[0] = s0 * px + s1 * rx;
  out[1] = s0 * py + s1 * ry;
  out[2] = s0 * pz + s1 * rz;
  out[3] = s0 * pw + s1 * rw;
  return out;
}

/** setAxes' float32 matrix, created on first use. */
let axesMatrix: Float32Array | undefined;

/**
 * The rotation whose matrix has rows `right`, `up`, `−view` (a camera basis), via
 * {@link fromMat3} and then normalized. The axes are expected unit length and mutually
 * perpendicular; other input gives the nearest quaternion Shoemake's method finds.
 * As in gl-matrix, the matrix is rounded to float32 (its scratch is a Float32Array) and
 * {@link fromMat3}'s result is normalized in place (at `out`'s precision).
 * @param out the receiving quaternion
 * @param view the viewing direction
 * @param right the local "right" direction
 * @param up the local "up" direction
 * @returns out
 */
export function setAxes<T extends quat>(
  out: T,
  view: ReadonlyVec3,
  right: ReadonlyVec3,
  up: ReadonlyVec3,
): Out<T, quat> {
  let m = axesMatrix;
  if (m === undefined) {
    m = new Float32Array(9);
    axesMatrix = m;
  }
  m[0] = right[0];
  m[3] = right[1];
  m[6] = right[2];
  m[1] = up[0];
  m[4] = up[1];
  m[7] = up[2];
  m[2] = -view[0];
  m[5] = -view[1];
  m[8] = -view[2];
  return vec4.normalize(out, fromMat3(out, m));
}

export * from "./extensions/interpolation.js";
// Extensions beyond gl-matrix: the lecture's constructions (docs/lecture.md).
export * from "./extensions/quat.js";
