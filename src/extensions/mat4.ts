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
import { outOfSquareRange, rangeDivisor, scaledDiff, scaledDifference } from "../internal.js";
import type { EulerSequence, mat4, Out, quat, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3, vec3 } from "../types.js";
import { eulerAnglesFromMatrix, headingPitchRollFromEntries, matrixFromEulerAngles } from "./euler.js";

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
 * Any finite points at least glMatrix.EPSILON apart: a difference whose squared length leaves
 * [2^-900, 2^900] (|p2 − p1| beyond ~1e135) is first divided by its largest component, one that
 * overflows is taken from halves (as the look-at functions do); below, the plain formula, bit for
 * bit. Against a 40-digit reference (test/line-functions.test.ts) the 3×3 entries are within
 * 6 ε (2^-52) and the translation `p1 − R·p1` within 8 ε·max|p1ᵢ|; the translation is ±Infinity
 * where its exact value exceeds float64, and can also overflow when |p1| itself does (~1.8e308).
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
  const ss = a * a + b * b + c * c;
  let len: number;
  if (outOfSquareRange(ss)) {
    // |p2 − p1| beyond ~1e±135 (a rare path): scaled, so that u neither over- nor underflows
    if (scaledDifference(p1, p2) < EPSILON) return null;
    a = scaledDiff[0] as number;
    b = scaledDiff[1] as number;
    c = scaledDiff[2] as number;
    len = scaledDiff[3] as number;
  } else {
    len = Math.sqrt(ss);
    if (len < EPSILON) return null;
  }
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
 * Below d = 1e-150, where b and c as components of u can be subnormals with bits lost, or 0,
 * α comes from the differences themselves, so `cos α = c/d` holds to a few ulps for any non-zero
 * b, c. Any finite points at least glMatrix.EPSILON apart, as {@link fromRotationAboutLine}:
 * the 3×3 entries are within 6 ε of the exact ones and the translation `−M·p1` within
 * 8 ε·max|p1ᵢ|; its z, `−u·p1`, is ±Infinity where the exact value exceeds float64.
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
  const ss = a * a + b * b + c * c;
  let len: number;
  if (outOfSquareRange(ss)) {
    // |p2 − p1| beyond ~1e±135 (a rare path): scaled, so that u neither over- nor underflows
    if (scaledDifference(p1, p2) < EPSILON) return null;
    a = scaledDiff[0] as number;
    b = scaledDiff[1] as number;
    c = scaledDiff[2] as number;
    len = scaledDiff[3] as number;
  } else {
    len = Math.sqrt(ss);
    if (len < EPSILON) return null;
  }
  a /= len;
  b /= len;
  c /= len;
  let d = Math.sqrt(b * b + c * c);
  let ca = c / d; // cos α (eq. 12)
  let sa = b / d; // sin α (eq. 15)
  let alongX = false;
  if (d < 1e-150) {
    // b² + c² underflows, and b, c, as components of u, may be subnormals with bits lost, or 0:
    // d through the larger of |b|, |c|, and α from the differences themselves (the same ratio)
    if (b !== 0 || c !== 0) {
      const m = Math.max(Math.abs(b), Math.abs(c));
      d = m * Math.sqrt((b / m) * (b / m) + (c / m) * (c / m));
    }
    const vb = p2[1] - y1;
    const vc = p2[2] - z1;
    const m = Math.max(Math.abs(vb), Math.abs(vc));
    alongX = m === 0;
    const n = Math.sqrt((vb / m) * (vb / m) + (vc / m) * (vc / m));
    ca = vc / m / n;
    sa = vb / m / n;
  }
  // Ry(β)·Rx(α), rows: [d, −a·sin α, −a·cos α], [0, cos α, −sin α], [a, b, c]; Rx = I along ±x.
  let r01 = 0;
  let r02 = -a;
  let r11 = 1;
  let r12 = 0;
  if (!alongX) {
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
  let nn = nx * nx + ny * ny + nz * nz;
  let d = 1;
  if (outOfSquareRange(nn)) {
    // any length: divide by the largest component first
    d = rangeDivisor(nx, ny, nz, 0);
    nx /= d;
    ny /= d;
    nz /= d;
    nn = nx * nx + ny * ny + nz * nz;
  }
  const len = Math.sqrt(nn);
  if (len * d < EPSILON) return null;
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
 * Any finite points at least glMatrix.EPSILON apart, with the accuracy and overflow rules of
 * {@link fromRotationAboutLine} (the entries `2uᵢuⱼ − δᵢⱼ` within 6 ε of the exact ones).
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
  const ss = a * a + b * b + c * c;
  let len: number;
  if (outOfSquareRange(ss)) {
    // |p2 − p1| beyond ~1e±135 (a rare path): scaled, so that u neither over- nor underflows
    if (scaledDifference(p1, p2) < EPSILON) return null;
    a = scaledDiff[0] as number;
    b = scaledDiff[1] as number;
    c = scaledDiff[2] as number;
    len = scaledDiff[3] as number;
  } else {
    len = Math.sqrt(ss);
    if (len < EPSILON) return null;
  }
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
 * rotations of eqs. 4–7 it equals `Rz(roll) · Rx(−pitch) · Ry(−heading)`, the intrinsic
 * Euler sequence `"ZXY"` with `(roll, −pitch, −heading)`; at pitch = ±π/2 it is the gimbal-lock
 * matrix of eq. 30.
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

/**
 * The 4×4 rotation (no translation) of Euler angles (a1, a2, a3) in radians in any of the 24 sequences;
 * the same rotation as `quat.fromEulerAngles` (computed from the angles directly).
 * Convention (docs/euler.md): `sequence` names the three axes in the order the angles are
 * applied, first angle first; lowercase is extrinsic (fixed axes: `"xyz"` is
 * `Rz(a3)·Ry(a2)·Rx(a1)`), uppercase intrinsic (turned axes: `"XYZ"` is `Rx(a1)·Ry(a2)·Rz(a3)`).
 * Right-handed rotations, radians.
 * @param out the receiving matrix
 * @param a1 the first angle applied, in radians
 * @param a2 the second angle
 * @param a3 the third angle
 * @param sequence the axes, e.g. `"XYZ"` (intrinsic) or `"zxz"` (extrinsic)
 * @returns out
 * @throws RangeError if `sequence` is not one of the 24 names
 * @group Lecture extensions
 */
export function fromEulerAngles<T extends mat4>(
  out: T,
  a1: number,
  a2: number,
  a3: number,
  sequence: EulerSequence,
): Out<T, mat4> {
  // biome-ignore format: one matrix row per line
  setAffine(out,
    1, 0, 0, 0,
    0, 1, 0, 0,
    0, 0, 1, 0,
  );
  matrixFromEulerAngles(out, 4, a1, a2, a3, sequence);
  return out;
}

/**
 * The Euler angles in `sequence` of the rotation in m's upper-left 3×3 (the inverse of {@link fromEulerAngles}). Translation is ignored.
 * Ranges: first and third angle in (−π, π]; the middle one in [−π/2, π/2] (Tait–Bryan, e.g.
 * `"XYZ"`) or [0, π] (proper, e.g. `"ZXZ"`). Gimbal lock (the middle angle within about 1e-9
 * rad of a limit): the third angle is 0 and the first carries the whole rotation about the
 * locked axis; the angles then reproduce m within 5e-9 rad (tested; measured at most 1.8e-9:
 * docs/euler.md), elsewhere
 * to a few ulps. A uniform positive scale does not change the result. Any other matrix (a
 * non-uniform scale, a shear, a mirror) gives finite angles of no particular meaning: remove
 * the scale first (`mat4.decomposeWithMirror`). The zero matrix gives [0, 0, 0].
 * @param out receives `[a1, a2, a3]` in radians
 * @param m the matrix
 * @param sequence the axes, as for fromEulerAngles
 * @returns out
 * @throws RangeError if `sequence` is not one of the 24 names
 * @group Lecture extensions
 */
export function getEulerAngles<V extends vec3>(out: V, m: ReadonlyMat4, sequence: EulerSequence): Out<V, vec3> {
  return eulerAnglesFromMatrix(out, m, 4, sequence);
}

/**
 * `|up × view|` at or below which {@link targetToWithFallbackUp} and
 * {@link lookAtWithFallbackUp} treat up as parallel to the view direction (relative to |up|:
 * up within about 1e-9 rad of it), or up as zero.
 */
const PARALLEL_UP = 1e-9;

/** Scratch for the camera axes x, y, z (float64, so that a Float32Array out is rounded once). */
const cameraAxes = /*@__PURE__*/ new Float64Array(9);

/**
 * Writes the unit axes x, y, z of a camera at `eye` facing `target` into {@link cameraAxes}
 * (z = (eye − target)/|…|, x = up × z normalized, y = z × x), with the fallback up of
 * {@link targetToWithFallbackUp}; false if eye and target are within EPSILON on every axis.
 */
function cameraBasis(eye: ReadonlyVec3, target: ReadonlyVec3, up: ReadonlyVec3): boolean {
  let ux = up[0];
  let uy = up[1];
  let uz = up[2];
  let z0 = eye[0] - target[0];
  let z1 = eye[1] - target[1];
  let z2 = eye[2] - target[2];
  if (Math.abs(z0) < EPSILON && Math.abs(z1) < EPSILON && Math.abs(z2) < EPSILON) return false;
  const zz = z0 * z0 + z1 * z1 + z2 * z2;
  let zl: number;
  if (outOfSquareRange(zz)) {
    // any distance (a rare path): scaled, and from halves when a difference overflows
    scaledDifference(target, eye);
    z0 = scaledDiff[0] as number;
    z1 = scaledDiff[1] as number;
    z2 = scaledDiff[2] as number;
    zl = scaledDiff[3] as number;
  } else {
    zl = Math.sqrt(zz);
  }
  z0 /= zl;
  z1 /= zl;
  z2 /= zl;
  let uu = ux * ux + uy * uy + uz * uz;
  if (outOfSquareRange(uu)) {
    const d = rangeDivisor(ux, uy, uz, 0);
    ux /= d;
    uy /= d;
    uz /= d;
    uu = ux * ux + uy * uy + uz * uz;
  }
  let x0 = uy * z2 - uz * z1;
  let x1 = uz * z0 - ux * z2;
  let x2 = ux * z1 - uy * z0;
  let xx = x0 * x0 + x1 * x1 + x2 * x2;
  if (!(xx > PARALLEL_UP * PARALLEL_UP * uu)) {
    // up ∥ view or zero: up = the coordinate axis least aligned with z, x = up × z
    const a0 = Math.abs(z0);
    const a1 = Math.abs(z1);
    const a2 = Math.abs(z2);
    if (a0 <= a1 && a0 <= a2) {
      // x̂ × z
      x0 = 0;
      x1 = -z2;
      x2 = z1;
    } else if (a1 <= a2) {
      // ŷ × z
      x0 = z2;
      x1 = 0;
      x2 = -z0;
    } else {
      // ẑ × z
      x0 = -z1;
      x1 = z0;
      x2 = 0;
    }
    xx = x0 * x0 + x1 * x1 + x2 * x2;
  }
  let xl = Math.sqrt(xx);
  x0 /= xl;
  x1 /= xl;
  x2 /= xl;
  // up × z is orthogonal to z only to rounding relative to |up||z|/|up × z|, large when up is
  // nearly parallel: one Gram–Schmidt step takes out the residue along z.
  const xz = x0 * z0 + x1 * z1 + x2 * z2;
  x0 -= xz * z0;
  x1 -= xz * z1;
  x2 -= xz * z2;
  xl = Math.sqrt(x0 * x0 + x1 * x1 + x2 * x2);
  x0 /= xl;
  x1 /= xl;
  x2 /= xl;
  const a = cameraAxes;
  a[0] = x0;
  a[1] = x1;
  a[2] = x2;
  a[3] = z1 * x2 - z2 * x1;
  a[4] = z2 * x0 - z0 * x2;
  a[5] = z0 * x1 - z1 * x0;
  a[6] = z0;
  a[7] = z1;
  a[8] = z2;
  return true;
}

/**
 * A model matrix that places an object at `eye` facing `target` (its −z towards the target, +y
 * as close to `up` as possible): gl-matrix's `targetTo`, but never degenerate.
 * - `up` parallel to the view direction (within ~1e-9 rad, gl-matrix #466) or zero: the
 *   fallback up is the coordinate axis least aligned with the view direction (the first of x,
 *   y, z on ties), so looking straight down with up = +y uses +x as up.
 * - `eye` within glMatrix.EPSILON of `target` on every axis: the identity (no direction to
 *   face), as `lookAt` gives.
 * Any finite coordinates work (lengths beyond ~1e±135 are first divided by their largest
 * component); the result is then a rigid transform (orthonormal 3×3, det 1). NaN in, NaN out.
 * @param out the receiving matrix
 * @param eye position of the object
 * @param target point the object faces
 * @param up the up direction (any length, need not be orthogonal to the view direction)
 * @returns out
 * @group Lecture extensions
 */
export function targetToWithFallbackUp<T extends mat4>(
  out: T,
  eye: ReadonlyVec3,
  target: ReadonlyVec3,
  up: ReadonlyVec3,
): Out<T, mat4> {
  const ex = eye[0];
  const ey = eye[1];
  const ez = eye[2];
  if (!cameraBasis(eye, target, up)) {
    // biome-ignore format: one matrix row per line
    return setAffine(out,
      1, 0, 0, 0,
      0, 1, 0, 0,
      0, 0, 1, 0,
    );
  }
  const a = cameraAxes;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    a[0], a[3], a[6], ex,
    a[1], a[4], a[7], ey,
    a[2], a[5], a[8], ez,
  );
}

/**
 * A view matrix for a camera at `eye` looking at `center`: gl-matrix's `lookAt`, but never
 * degenerate; the rigid inverse of {@link targetToWithFallbackUp} (the same axes as rows,
 * translation `−Rᵀ·eye`), with the same rules:
 * - `up` parallel to the view direction (within ~1e-9 rad) or zero: the fallback up is the
 *   coordinate axis least aligned with the view direction (first of x, y, z on ties);
 * - `eye` within glMatrix.EPSILON of `center` on every axis: the identity, as `lookAt`.
 * The 3×3 part is a rotation for any finite coordinates; the translation `−Rᵀ·eye` can
 * overflow only when `eye` itself is near the float64 limit (~1e308). Where `up` is well away
 * from the view direction it equals `lookAt` within 1e-12.
 * @param out the receiving matrix
 * @param eye position of the viewer
 * @param center point the viewer looks at
 * @param up the up direction (any length, need not be orthogonal to the view direction)
 * @returns out
 * @group Lecture extensions
 */
export function lookAtWithFallbackUp<T extends mat4>(
  out: T,
  eye: ReadonlyVec3,
  center: ReadonlyVec3,
  up: ReadonlyVec3,
): Out<T, mat4> {
  const ex = eye[0];
  const ey = eye[1];
  const ez = eye[2];
  if (!cameraBasis(eye, center, up)) {
    // biome-ignore format: one matrix row per line
    return setAffine(out,
      1, 0, 0, 0,
      0, 1, 0, 0,
      0, 0, 1, 0,
    );
  }
  const a = cameraAxes;
  const x0 = a[0] as number;
  const x1 = a[1] as number;
  const x2 = a[2] as number;
  const y0 = a[3] as number;
  const y1 = a[4] as number;
  const y2 = a[5] as number;
  const z0 = a[6] as number;
  const z1 = a[7] as number;
  const z2 = a[8] as number;
  // biome-ignore format: one matrix row per line
  return setAffine(out,
    x0, x1, x2, -(x0 * ex + x1 * ey + x2 * ez),
    y0, y1, y2, -(y0 * ex + y1 * ey + y2 * ez),
    z0, z1, z2, -(z0 * ex + z1 * ey + z2 * ez),
  );
}

/**
 * Decomposes m = T·R·S (as `fromRotationTranslationScale` composes it) also when m mirrors:
 * gl-matrix's `decompose` returns positive scales, so for det < 0 its rotation is not one. Here
 * a negative determinant negates the **x** scale (`sx < 0`), as three.js's
 * `Matrix4.decompose` does, so the two libraries give the same R and S for the same matrix;
 * any axis would do (they differ by a 180° turn of R), and x keeps sy, sz positive.
 * R comes from the columns divided by their scales, as a unit quaternion (Shepperd's method on
 * the largest of the trace and the diagonal, then normalized).
 * Degenerate input: a zero column (scale 0) has its axis completed as the cross product of the
 * other two (so R is still a rotation, and no scale is negative); two or three zero columns give
 * the identity quaternion. Any finite entries work (the lengths use Math.hypot; the sign of the
 * determinant is taken from the unit columns).
 * A shear has no slot in T·R·S: R is then the rotation nearest the normalized columns only
 * roughly, and the three do not recompose to m.
 * @param outR receives the rotation (unit quaternion)
 * @param outT receives the translation
 * @param outS receives the scale, with `sx < 0` when det m < 0
 * @param m the matrix (affine; the last row is ignored)
 * @returns outR
 * @group Lecture extensions
 */
export function decomposeWithMirror<T extends quat>(outR: T, outT: vec3, outS: vec3, m: ReadonlyMat4): Out<T, quat> {
  let r00 = m[0];
  let r10 = m[1];
  let r20 = m[2];
  let r01 = m[4];
  let r11 = m[5];
  let r21 = m[6];
  let r02 = m[8];
  let r12 = m[9];
  let r22 = m[10];
  const tx = m[12];
  const ty = m[13];
  const tz = m[14];
  let sx = Math.hypot(r00, r10, r20);
  const sy = Math.hypot(r01, r11, r21);
  const sz = Math.hypot(r02, r12, r22);
  outT[0] = tx;
  outT[1] = ty;
  outT[2] = tz;
  const zeros = (sx === 0 ? 1 : 0) + (sy === 0 ? 1 : 0) + (sz === 0 ? 1 : 0);
  if (zeros >= 2) {
    outS[0] = sx;
    outS[1] = sy;
    outS[2] = sz;
    outR[0] = 0;
    outR[1] = 0;
    outR[2] = 0;
    outR[3] = 1;
    return outR;
  }
  // unit columns; a zero one is the cross product of the other two
  if (sx !== 0) {
    r00 /= sx;
    r10 /= sx;
    r20 /= sx;
  }
  if (sy !== 0) {
    r01 /= sy;
    r11 /= sy;
    r21 /= sy;
  }
  if (sz !== 0) {
    r02 /= sz;
    r12 /= sz;
    r22 /= sz;
  }
  if (sx === 0) {
    r00 = r11 * r22 - r21 * r12;
    r10 = r21 * r02 - r01 * r22;
    r20 = r01 * r12 - r11 * r02;
  } else if (sy === 0) {
    r01 = r12 * r20 - r22 * r10;
    r11 = r22 * r00 - r02 * r20;
    r21 = r02 * r10 - r12 * r00;
  } else if (sz === 0) {
    r02 = r10 * r21 - r20 * r11;
    r12 = r20 * r01 - r00 * r21;
    r22 = r00 * r11 - r10 * r01;
  } else if (r00 * (r11 * r22 - r21 * r12) - r01 * (r10 * r22 - r20 * r12) + r02 * (r10 * r21 - r20 * r11) < 0) {
    // a mirror (det of the unit columns < 0, no overflow): negate x
    sx = -sx;
    r00 = -r00;
    r10 = -r10;
    r20 = -r20;
  }
  outS[0] = sx;
  outS[1] = sy;
  outS[2] = sz;
  // Shepperd: the largest of 1 + trace and 1 + 2·r_ii − trace gives the best-conditioned root
  const trace = r00 + r11 + r22;
  let x: number;
  let y: number;
  let z: number;
  let w: number;
  if (trace >= r00 && trace >= r11 && trace >= r22) {
    w = 1 + trace;
    x = r21 - r12;
    y = r02 - r20;
    z = r10 - r01;
  } else if (r00 >= r11 && r00 >= r22) {
    x = 1 + r00 - r11 - r22;
    y = r01 + r10;
    z = r02 + r20;
    w = r21 - r12;
  } else if (r11 >= r22) {
    x = r01 + r10;
    y = 1 + r11 - r00 - r22;
    z = r12 + r21;
    w = r02 - r20;
  } else {
    x = r02 + r20;
    y = r12 + r21;
    z = 1 + r22 - r00 - r11;
    w = r10 - r01;
  }
  const n = Math.sqrt(x * x + y * y + z * z + w * w);
  outR[0] = x / n;
  outR[1] = y / n;
  outR[2] = z / n;
  outR[3] = w / n;
  return outR;
}
