/**
 * glmx extensions to `mat3` from the lecture (see docs/lecture.md): the Euler
 * heading–pitch–roll orientation matrix E(h, p, r) of eq. 29 and its extraction (eq. 31).
 * 3×3 here means a 3D linear map (as `mat3.fromQuat`), column-major, `p' = E · p`.
 * @module
 */
import type { EulerSequence, mat3, Out, ReadonlyMat3, vec3 } from "../types.js";
import { eulerAnglesFromMatrix, headingPitchRollFromEntries, matrixFromEulerAngles } from "./euler.js";

/**
 * The heading–pitch–roll orientation matrix E(h, p, r) of eqs. 28–29 (camera looking down −z:
 * roll about −z, pitch about x, heading about y), entry for entry as matrix (29). In the
 * right-handed rotations of eqs. 4–7 it equals `Rz(roll) · Rx(−pitch) · Ry(−heading)`.
 * A rotation for every input: `E⁻¹ = Eᵀ`, det 1. At `pitch = ±π/2` it is the gimbal-lock
 * matrix of eq. 30 (which depends on `roll ± heading` only). As Euler angles it is
 * `fromEulerAngles(out, roll, −pitch, −heading, "ZXY")` (docs/euler.md).
 * @param out the receiving matrix
 * @param heading h, yaw about y, in radians (the lecture's range: −π < h ≤ π)
 * @param pitch p, about x, in radians (−π/2 ≤ p ≤ π/2)
 * @param roll r, about −z, in radians (−π < r ≤ π)
 * @returns out
 * @group Lecture extensions
 */
export function fromHeadingPitchRoll<T extends mat3>(
  out: T,
  heading: number,
  pitch: number,
  roll: number,
): Out<T, mat3> {
  const ch = Math.cos(heading);
  const sh = Math.sin(heading);
  const cp = Math.cos(pitch);
  const sp = Math.sin(pitch);
  const cr = Math.cos(roll);
  const sr = Math.sin(roll);
  // column 1: e11, e21, e31
  out[0] = cr * ch - sr * sp * sh;
  out[1] = sr * ch + cr * sp * sh;
  out[2] = cp * sh;
  // column 2: e12, e22, e32
  out[3] = -sr * cp;
  out[4] = cr * cp;
  out[5] = -sp;
  // column 3: e13, e23, e33
  out[6] = -sh * cr - sr * sp * ch;
  out[7] = -sr * sh + cr * sp * ch;
  out[8] = cp * ch;
  return out;
}

/**
 * Heading, pitch and roll of an orientation matrix E (eq. 31), the inverse of
 * {@link fromHeadingPitchRoll}: `e32 = −sin p`, `e31/e33 = tan h`, `e12/e22 = −tan r`.
 * Gimbal lock (`cos p = 0`, pitch within ~1e-9 rad of ±π/2): `h = 0`, `p = ±π/2` and r read
 * from eq. 30 (as corrected in the lecture notes), `r = atan2(e21, e11)`; the result is then
 * one of the many angle triples with the same matrix.
 * m is assumed to be a rotation; a uniform positive scale does not change the result; other
 * matrices give finite but meaningless angles; the zero matrix gives [0, 0, 0].
 * @param out receives `[heading, pitch, roll]` in radians, `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`
 * @param m the orientation matrix
 * @returns out
 * @group Lecture extensions
 */
export function getHeadingPitchRoll<V extends vec3>(out: V, m: ReadonlyMat3): Out<V, vec3> {
  return headingPitchRollFromEntries(out, m[0], m[1], m[2], m[5], m[6], m[7], m[8]);
}

/**
 * The matrix of Euler angles (a1, a2, a3) in radians in any of the 24 sequences;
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
export function fromEulerAngles<T extends mat3>(
  out: T,
  a1: number,
  a2: number,
  a3: number,
  sequence: EulerSequence,
): Out<T, mat3> {
  matrixFromEulerAngles(out, 3, a1, a2, a3, sequence);
  return out;
}

/**
 * The Euler angles in `sequence` of the rotation m (the inverse of {@link fromEulerAngles}).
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
export function getEulerAngles<V extends vec3>(out: V, m: ReadonlyMat3, sequence: EulerSequence): Out<V, vec3> {
  return eulerAnglesFromMatrix(out, m, 3, sequence);
}
