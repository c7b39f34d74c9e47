/**
 * Internal kernel shared by `mat3`, `mat4` and `quat` `getHeadingPitchRoll`:
 * the extraction of eq. 31 from seven entries of E (not re-exported).
 * @module
 * @internal
 */
import type { Out, vec3 } from "../types.js";

/**
 * `|cot p|` at or below which the extraction applies the gimbal-lock rule of eq. 30: pitch
 * within about 1e-9 rad of ±π/2, which includes `p = ±Math.PI / 2` (whose float64 cosine is
 * 6e-17, not 0). Reporting the lock there changes the matrix of the returned angles by at most
 * about 1e-9, far below float32 resolution; relative to |e32|, so a uniform scale does not matter.
 */
const GIMBAL_LOCK_COT = 1e-9;

/**
 * Heading, pitch and roll of E = (eij) (eq. 31), written to `out` as `[h, p, r]`, from
 * seven of its entries (row i, column j; e12 and e22 enter through their cofactors).
 * `e32 = −sin p`, `e31/e33 = tan h`, and `r` from `−e12/e22 = tan r`, the latter computed
 * through the cofactors `e21·e33 − e23·e31 = −e12`, `e11·e33 − e13·e31 = e22`, which keep
 * h and r consistent near the lock. At the lock (`cos p ≈ 0`, eq. 30): `h = 0`,
 * `r = atan2(e21, e11)`, `p = ±π/2` (0 if `e32` is 0 too, as for a zero matrix).
 * Invariant under a uniform positive scale of E. Ranges: `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`.
 * @internal
 */
export function headingPitchRollFromEntries<V extends vec3>(
  out: V,
  e11: number,
  e21: number,
  e31: number,
  e32: number,
  e13: number,
  e23: number,
  e33: number,
): Out<V, vec3> {
  const cp = Math.sqrt(e31 * e31 + e33 * e33);
  let h: number;
  let p: number;
  let r: number;
  if (cp <= GIMBAL_LOCK_COT * Math.abs(e32)) {
    h = 0;
    p = e32 < 0 ? Math.PI / 2 : e32 > 0 ? -Math.PI / 2 : 0;
    r = Math.atan2(e21, e11);
  } else {
    h = Math.atan2(e31, e33);
    p = Math.atan2(-e32, cp);
    r = Math.atan2(e21 * e33 - e23 * e31, e11 * e33 - e13 * e31);
  }
  // atan2 gives −π only for a −0 numerator; the lecture's ranges are (−π, π].
  out[0] = h === -Math.PI ? Math.PI : h;
  out[1] = p;
  out[2] = r === -Math.PI ? Math.PI : r;
  return out;
}
