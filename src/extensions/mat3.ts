/**
 * glmx extensions to `mat3` from the lecture (see docs/lecture.md): the Euler
 * heading–pitch–roll orientation matrix E(h, p, r) of eq. 29 and its extraction (eq. 31).
 * 3×3 here means a 3D linear map (as `mat3.fromQuat`), column-major, `p' = E · p`.
 * @module
 */
import type { mat3, Out, ReadonlyMat3, vec3 } from "../types.js";
import { headingPitchRollFromEntries } from "./euler.js";

/**
 * The heading–pitch–roll orientation matrix E(h, p, r) of eqs. 28–29 (camera looking down −z:
 * roll about −z, pitch about x, heading about y), entry for entry as matrix (29). In the
 * right-handed rotations of eqs. 4–7 it equals `Rz(roll) · Rx(−pitch) · Ry(−heading)`.
 * A rotation for every input: `E⁻¹ = Eᵀ`, det 1. At `pitch = ±π/2` it is the gimbal-lock
 * matrix of eq. 30 (which depends on `roll ± heading` only).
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
