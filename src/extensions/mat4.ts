/**
 * glmx extensions to `mat4` from the lecture (see docs/lecture.md): rotation about an
 * arbitrary line (eq. 23) and about a line parallel to a coordinate axis, the quaternion
 * rotation about a point (eq. 53), scaling about a fixed point (eq. 27) and its inverse,
 * reflections, shears, and the Euler heading–pitch–roll matrix (eqs. 29, 31).
 * All are affine: column-major, `p' = M · p`, last row (0, 0, 0, 1). Computed in float64
 * locals, every input read before the first write (out may alias an input).
 * @module
 */
import { EPSILON } from "../common.js";
import type { mat4, Out, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3, vec3 } from "../types.js";
import { headingPitchRollFromEntries } from "./euler.js";

/** Writes the affine matrix with linear part (row-major arguments) r and translation t. */
// biome-ignore format: one matrix row per line
function setAffine<T extends mat4>(
  out: T,
  r00: number, r01: number, r02: number, tx: number,
  r10: number, r11: number, r12: number, ty: number,
  r20: number, r21: number, r22: number, tz: number,
): T {
  out[0] = r00; out[1] = r10; out[2] = r20; out[3] = 0;
  out[4] = r01; out[5] = r11; out[6] = r21; out[7] = 0;
  out[8] = r02; out[9] = r12; out[10] = r22; out[11] = 0;
  out[12] = tx; out[13] = ty; out[14] = tz; out[15] = 1;
  return out;
}

/**
 * Rotation by `rad` about the line through p1 and p2 (eq. 23), counter-clockwise when looking
 * along the line from p2 towards p1: `T⁻¹·Rx⁻¹(α)·Ry⁻¹(β)·Rz(θ)·Ry(β)·Rx(α)·T`, computed in
 * closed form as `T⁻¹ · MR · T` with MR the axis–angle matrix of eq. 52 for the direction
 * cosines u = (p2 − p1)/|p2 − p1| of eqs. 8–10 (an axis along x, d = 0, needs no special case).
 * Points on the line stay fixed; agrees with {@link fromQuatAboutPoint} of
 * `quat.fromRotationAboutLine`.
 * @param out the receiving matrix
 * @param p1 a point on the axis (moved to the origin by T, eq. 11)
 * @param p2 a second point on the axis; p2 − p1 gives the positive direction
 * @param rad the angle θ in radians
 * @returns out, or null if |p2 − p1| < glMatrix.EPSILON (coincident points: no axis)
 * @group Lecture extensions
 */
export function fromRotationAboutLine<T extends mat4>(
  out: T,
  p1: ReadonlyVec3,
  p2: ReadonlyVec3,
  rad: number,
): Out<T, mat4> | null {
  const x1 = p1[0];
  const y1 = p1[1];
  const z1 = p1[2];
  let a = p2[0] - x1;
  let b = p2[1] - y1;
  let c = p2[2] - z1;
  const len = Math.sqrt(a * a + b * b + c * c);
  if (len < EPSILON) return null;
  a /= len;
  b /= len;
  c /= len;
  const s = Math.sin(rad);
  const co = Math.cos(rad);
  const t = 1 - co;
  const r00 = a * a * t + co;
  const r01 = a * b * t - c * s;
  const r02 = a * c * t + b * s;
  const r10 = b * a * t + c * s;
  const r11 = b * b * t + co;
  const r12 = b * c * t - a * s;
  const r20 = c * a * t - b * s;
  const r21 = c * b * t + a * s;
  const r22 = c * c * t + co;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    r00, r01, r02, x1 - (r00 * x1 + r01 * y1 + r02 * z1),
    r10, r11, r12, y1 - (r10 * x1 + r11 * y1 + r12 * z1),
    r20, r21, r22, z1 - (r20 * x1 + r21 * y1 + r22 * z1),
  );
}

/**
 * The alignment `Ry(β) · Rx(α) · T` of eqs. 11, 16 and 21: moves p1 to the origin and turns
 * the direction u = (p2 − p1)/|p2 − p1| onto +z (steps 1–2 of eq. 23, so that
 * `R(θ) = M⁻¹ · Rz(θ) · M`). With `d = √(b² + c²)`: `cos α = c/d`, `sin α = b/d` (eqs. 12–15),
 * `cos β = d`, `sin β = −a` (eqs. 17–20). When d = 0 (axis along ±x) Rx(α) is the identity.
 * @param out the receiving matrix
 * @param p1 the point moved to the origin
 * @param p2 a second point on the axis; p2 − p1 is turned onto +z
 * @returns out, or null if |p2 − p1| < glMatrix.EPSILON (coincident points)
 * @group Lecture extensions
 */
export function fromLineToZAxis<T extends mat4>(out: T, p1: ReadonlyVec3, p2: ReadonlyVec3): Out<T, mat4> | null {
  const x1 = p1[0];
  const y1 = p1[1];
  const z1 = p1[2];
  let a = p2[0] - x1;
  let b = p2[1] - y1;
  let c = p2[2] - z1;
  const len = Math.sqrt(a * a + b * b + c * c);
  if (len < EPSILON) return null;
  a /= len;
  b /= len;
  c /= len;
  const d = Math.sqrt(b * b + c * c);
  // Ry(β)·Rx(α), rows: [d, −ab/d, −ac/d], [0, c/d, −b/d], [a, b, c]; Rx = I when d = 0.
  let r01 = 0;
  let r02 = -a;
  let r11 = 1;
  let r12 = 0;
  if (d !== 0) {
    const ca = c / d;
    const sa = b / d;
    r01 = -a * sa;
    r02 = -a * ca;
    r11 = ca;
    r12 = -sa;
  }
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    d, r01, r02, -(d * x1 + r01 * y1 + r02 * z1),
    0, r11, r12, -(r11 * y1 + r12 * z1),
    a, b, c, -(a * x1 + b * y1 + c * z1),
  );
}

/**
 * Rotation by quaternion q about the point `point` (eq. 53): `R = T⁻¹ · MR · T` with T the
 * translation by −point (eq. 11) and MR the matrix of q (eq. 51). The 3×3 part is bit for bit
 * `mat4.fromQuat(out, q)`; the translation is `point − MR · point`. Same as gl-matrix's
 * `fromRotationTranslationScaleOrigin(out, q, [0, 0, 0], [1, 1, 1], point)` up to rounding.
 * @param out the receiving matrix
 * @param q the rotation, assumed unit as in eq. 51 (a non-unit q gives the same non-rotation
 *   3×3 part that mat4.fromQuat gives)
 * @param point the fixed point of the rotation
 * @returns out
 * @group Lecture extensions
 */
export function fromQuatAboutPoint<T extends mat4>(out: T, q: ReadonlyQuat, point: ReadonlyVec3): Out<T, mat4> {
  const x = q[0];
  const y = q[1];
  const z = q[2];
  const w = q[3];
  const px = point[0];
  const py = point[1];
  const pz = point[2];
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
  const r00 = 1 - yy - zz;
  const r10 = yx + wz;
  const r20 = zx - wy;
  const r01 = yx - wz;
  const r11 = 1 - xx - zz;
  const r21 = zy + wx;
  const r02 = zx + wy;
  const r12 = zy - wx;
  const r22 = 1 - xx - yy;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    r00, r01, r02, px - (r00 * px + r01 * py + r02 * pz),
    r10, r11, r12, py - (r10 * px + r11 * py + r12 * pz),
    r20, r21, r22, pz - (r20 * px + r21 * py + r22 * pz),
  );
}

/**
 * Rotation by `rad` about the line through `point` parallel to the x axis:
 * `T⁻¹ · Rx(θ) · T` (lecture, "rotation about an axis parallel to a coordinate axis"),
 * counter-clockwise looking from +x towards −x.
 * @param out the receiving matrix
 * @param point a point on the axis
 * @param rad the angle in radians
 * @returns out
 * @group Lecture extensions
 */
export function fromXRotationAboutPoint<T extends mat4>(out: T, point: ReadonlyVec3, rad: number): Out<T, mat4> {
  const py = point[1];
  const pz = point[2];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, 0, 0, 0,
    0, c, -s, py - (c * py - s * pz),
    0, s, c, pz - (s * py + c * pz),
  );
}

/**
 * Rotation by `rad` about the line through `point` parallel to the y axis: `T⁻¹ · Ry(θ) · T`,
 * counter-clockwise looking from +y towards −y.
 * @param out the receiving matrix
 * @param point a point on the axis
 * @param rad the angle in radians
 * @returns out
 * @group Lecture extensions
 */
export function fromYRotationAboutPoint<T extends mat4>(out: T, point: ReadonlyVec3, rad: number): Out<T, mat4> {
  const px = point[0];
  const pz = point[2];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    c, 0, s, px - (c * px + s * pz),
    0, 1, 0, 0,
    -s, 0, c, pz - (c * pz - s * px),
  );
}

/**
 * Rotation by `rad` about the line through `point` parallel to the z axis: `T⁻¹ · Rz(θ) · T`
 * (eq. 5 conjugated by the translation), counter-clockwise looking from +z towards −z.
 * @param out the receiving matrix
 * @param point a point on the axis
 * @param rad the angle in radians
 * @returns out
 * @group Lecture extensions
 */
export function fromZRotationAboutPoint<T extends mat4>(out: T, point: ReadonlyVec3, rad: number): Out<T, mat4> {
  const px = point[0];
  const py = point[1];
  const s = Math.sin(rad);
  const c = Math.cos(rad);
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    c, -s, 0, px - (c * px - s * py),
    s, c, 0, py - (s * px + c * py),
    0, 0, 1, 0,
  );
}

/**
 * Scaling by (sx, sy, sz) about the fixed point f (eq. 27): `T(f) · S(s) · T(−f)`, diagonal
 * `(sx, sy, sz, 1)` and last column `((1 − sx)·xf, (1 − sy)·yf, (1 − sz)·zf, 1)`.
 * A zero factor gives a valid, singular matrix (flattens onto the plane through f).
 * @param out the receiving matrix
 * @param point the fixed point f
 * @param scale the factors (sx, sy, sz)
 * @returns out
 * @group Lecture extensions
 */
export function fromScalingAboutPoint<T extends mat4>(out: T, point: ReadonlyVec3, scale: ReadonlyVec3): Out<T, mat4> {
  const sx = scale[0];
  const sy = scale[1];
  const sz = scale[2];
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    sx, 0, 0, (1 - sx) * point[0],
    0, sy, 0, (1 - sy) * point[1],
    0, 0, sz, (1 - sz) * point[2],
  );
}

/**
 * The inverse of {@link fromScalingAboutPoint} (eq. 27 with each factor replaced by its
 * reciprocal): `T(f) · S(1/sx, 1/sy, 1/sz) · T(−f)`.
 * @param out the receiving matrix
 * @param point the fixed point f
 * @param scale the factors (sx, sy, sz) of the scaling to undo
 * @returns out, or null if a factor is 0 (or so small that its reciprocal overflows):
 *   the scaling is then not invertible
 * @group Lecture extensions
 */
export function fromInverseScalingAboutPoint<T extends mat4>(
  out: T,
  point: ReadonlyVec3,
  scale: ReadonlyVec3,
): Out<T, mat4> | null {
  const ix = 1 / scale[0];
  const iy = 1 / scale[1];
  const iz = 1 / scale[2];
  if (Math.abs(ix) === Infinity || Math.abs(iy) === Infinity || Math.abs(iz) === Infinity) return null;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    ix, 0, 0, (1 - ix) * point[0],
    0, iy, 0, (1 - iy) * point[1],
    0, 0, iz, (1 - iz) * point[2],
  );
}

/**
 * Reflection in the xy plane (the lecture's Mzreflect): `diag(1, 1, −1, 1)`, z → −z.
 * @param out the receiving matrix
 * @returns out
 * @group Lecture extensions
 */
export function fromReflectionXY<T extends mat4>(out: T): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, 0, 0, 0,
    0, 1, 0, 0,
    0, 0, -1, 0,
  );
}

/**
 * Reflection in the yz plane: `diag(−1, 1, 1, 1)`, x → −x.
 * @param out the receiving matrix
 * @returns out
 * @group Lecture extensions
 */
export function fromReflectionYZ<T extends mat4>(out: T): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    -1, 0, 0, 0,
    0, 1, 0, 0,
    0, 0, 1, 0,
  );
}

/**
 * Reflection in the xz plane: `diag(1, −1, 1, 1)`, y → −y.
 * @param out the receiving matrix
 * @returns out
 * @group Lecture extensions
 */
export function fromReflectionXZ<T extends mat4>(out: T): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, 0, 0, 0,
    0, -1, 0, 0,
    0, 0, 1, 0,
  );
}

/**
 * Reflection in the plane through `point` with normal `normal` (the lecture: "other planes:
 * combine rotations with the coordinate-plane reflections"; computed in closed form as the
 * Householder matrix): `x' = x − 2((x − point)·n)n` with n = normal/|normal|, i.e. linear part
 * `I − 2nnᵀ`, translation `2(point·n)n`. Involutory (its own inverse), det −1.
 * @param out the receiving matrix
 * @param point a point on the plane
 * @param normal the plane's normal, any non-zero length
 * @returns out, or null if |normal| < glMatrix.EPSILON (no plane)
 * @group Lecture extensions
 */
export function fromReflectionInPlane<T extends mat4>(
  out: T,
  point: ReadonlyVec3,
  normal: ReadonlyVec3,
): Out<T, mat4> | null {
  let nx = normal[0];
  let ny = normal[1];
  let nz = normal[2];
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (len < EPSILON) return null;
  nx /= len;
  ny /= len;
  nz /= len;
  const k = 2 * (point[0] * nx + point[1] * ny + point[2] * nz);
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1 - 2 * nx * nx, -2 * nx * ny, -2 * nx * nz, k * nx,
    -2 * ny * nx, 1 - 2 * ny * ny, -2 * ny * nz, k * ny,
    -2 * nz * nx, -2 * nz * ny, 1 - 2 * nz * nz, k * nz,
  );
}

/**
 * Reflection about the line through p1 and p2 (the lecture: equivalent to a 180° rotation
 * about it), in closed form without sin π rounding: linear part `2uuᵀ − I` with
 * u = (p2 − p1)/|p2 − p1|, translation `p1 − (2uuᵀ − I)·p1`. Involutory, det +1.
 * @param out the receiving matrix
 * @param p1 a point on the line
 * @param p2 a second point on the line
 * @returns out, or null if |p2 − p1| < glMatrix.EPSILON (coincident points: no line)
 * @group Lecture extensions
 */
export function fromReflectionAboutLine<T extends mat4>(
  out: T,
  p1: ReadonlyVec3,
  p2: ReadonlyVec3,
): Out<T, mat4> | null {
  const x1 = p1[0];
  const y1 = p1[1];
  const z1 = p1[2];
  let a = p2[0] - x1;
  let b = p2[1] - y1;
  let c = p2[2] - z1;
  const len = Math.sqrt(a * a + b * b + c * c);
  if (len < EPSILON) return null;
  a /= len;
  b /= len;
  c /= len;
  const r00 = 2 * a * a - 1;
  const r01 = 2 * a * b;
  const r02 = 2 * a * c;
  const r11 = 2 * b * b - 1;
  const r12 = 2 * b * c;
  const r22 = 2 * c * c - 1;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    r00, r01, r02, x1 - (r00 * x1 + r01 * y1 + r02 * z1),
    r01, r11, r12, y1 - (r01 * x1 + r11 * y1 + r12 * z1),
    r02, r12, r22, z1 - (r02 * x1 + r12 * y1 + r22 * z1),
  );
}

/**
 * Shear along z relative to the plane z = zRef (the lecture's Mzshear):
 * `x' = x + λx·(z − zRef)`, `y' = y + λy·(z − zRef)`, `z' = z`; rows
 * `[1, 0, λx, −λx·zRef], [0, 1, λy, −λy·zRef], [0, 0, 1, 0], [0, 0, 0, 1]`. det 1 for any λ.
 * @param out the receiving matrix
 * @param lambdaX λx, any real
 * @param lambdaY λy, any real
 * @param zRef the reference plane z = zRef, which stays fixed
 * @returns out
 * @group Lecture extensions
 */
export function fromShearZ<T extends mat4>(out: T, lambdaX: number, lambdaY: number, zRef: number): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, 0, lambdaX, -lambdaX * zRef,
    0, 1, lambdaY, -lambdaY * zRef,
    0, 0, 1, 0,
  );
}

/**
 * Shear along x relative to the plane x = xRef (Mzshear with x → y → z → x, eq. 7):
 * `y' = y + λy·(x − xRef)`, `z' = z + λz·(x − xRef)`, `x' = x`.
 * @param out the receiving matrix
 * @param lambdaY λy, any real
 * @param lambdaZ λz, any real
 * @param xRef the reference plane x = xRef, which stays fixed
 * @returns out
 * @group Lecture extensions
 */
export function fromShearX<T extends mat4>(out: T, lambdaY: number, lambdaZ: number, xRef: number): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, 0, 0, 0,
    lambdaY, 1, 0, -lambdaY * xRef,
    lambdaZ, 0, 1, -lambdaZ * xRef,
  );
}

/**
 * Shear along y relative to the plane y = yRef:
 * `x' = x + λx·(y − yRef)`, `z' = z + λz·(y − yRef)`, `y' = y`.
 * @param out the receiving matrix
 * @param lambdaX λx, any real
 * @param lambdaZ λz, any real
 * @param yRef the reference plane y = yRef, which stays fixed
 * @returns out
 * @group Lecture extensions
 */
export function fromShearY<T extends mat4>(out: T, lambdaX: number, lambdaZ: number, yRef: number): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    1, lambdaX, 0, -lambdaX * yRef,
    0, 1, 0, 0,
    0, lambdaZ, 1, -lambdaZ * yRef,
  );
}

/**
 * The heading–pitch–roll orientation E(h, p, r) of eqs. 28–29 as a 4×4 rotation (no
 * translation); the 3×3 part is bit for bit `mat3.fromHeadingPitchRoll`. In the right-handed
 * rotations of eqs. 4–7 it equals `Rz(roll) · Rx(−pitch) · Ry(−heading)`; at pitch = ±π/2 it
 * is the gimbal-lock matrix of eq. 30.
 * @param out the receiving matrix
 * @param heading h, yaw about y, in radians (−π < h ≤ π)
 * @param pitch p, about x, in radians (−π/2 ≤ p ≤ π/2)
 * @param roll r, about −z, in radians (−π < r ≤ π)
 * @returns out
 * @group Lecture extensions
 */
export function fromHeadingPitchRoll<T extends mat4>(
  out: T,
  heading: number,
  pitch: number,
  roll: number,
): Out<T, mat4> {
  const ch = Math.cos(heading);
  const sh = Math.sin(heading);
  const cp = Math.cos(pitch);
  const sp = Math.sin(pitch);
  const cr = Math.cos(roll);
  const sr = Math.sin(roll);
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    cr * ch - sr * sp * sh, -sr * cp, -sh * cr - sr * sp * ch, 0,
    sr * ch + cr * sp * sh, cr * cp, -sr * sh + cr * sp * ch, 0,
    cp * sh, -sp, cp * ch, 0,
  );
}

/**
 * Heading, pitch and roll (eq. 31) of the upper-left 3×3 of m, the inverse of
 * {@link fromHeadingPitchRoll}; translation is ignored. Same rules as
 * `mat3.getHeadingPitchRoll`: at the gimbal lock (pitch within ~1e-9 rad of ±π/2) `h = 0` and
 * r comes from eq. 30, `r = atan2(e21, e11)`. m's 3×3 is assumed to be a rotation, possibly
 * uniformly scaled (the scale does not change the result; remove a non-uniform scale first);
 * a zero 3×3 gives [0, 0, 0].
 * @param out receives `[heading, pitch, roll]` in radians, `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`
 * @param m the matrix
 * @returns out
 * @group Lecture extensions
 */
export function getHeadingPitchRoll<V extends vec3>(out: V, m: ReadonlyMat4): Out<V, vec3> {
  return headingPitchRollFromEntries(out, m[0], m[1], m[2], m[6], m[8], m[9], m[10]);
}
