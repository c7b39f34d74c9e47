/**
 * Accurate quaternion interpolation, re-exported from `quat` (issue 20). gl-matrix's
 * `quat.slerp` keeps its bits; {@link slerpAccurate} is the slerp without its two defects:
 * the unnormalized-lerp fallback below θ ≈ 1.4e-3 rad (off unit length by up to θ²/8) and
 * `acos`, which loses half the digits of small angles.
 * @module
 */
import type { Out, quat, ReadonlyQuat } from "../types.js";

/**
 * Below this angle (rad) the slerp weights `sin((1−t)θ)/sin θ` and `sin(tθ)/sin θ` equal
 * `1 − t` and `t` to within θ²/6 < 2^-56 relative (0.1 ulp), so they are taken as such:
 * the same value, no threshold jump, and no 0/0 at θ = 0.
 */
const LINEAR_BELOW = 1e-8;

/**
 * Spherical linear interpolation from `a` (t = 0) to `b` (t = 1) along the shorter arc,
 * accurate for every angle: `sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b'`, where `b' = ±b`
 * with `a·b' ≥ 0` and θ the angle between a and b'.
 *
 * - θ = atan2(|a ∧ b|, a·b), the 4D wedge product's norm from its six 2×2 minors: accurate
 *   to a few ε absolute for every θ (no acos, whose small angles lose half the digits) and
 *   independent of the inputs' lengths.
 * - The sign choice is exact: a dot product within 1e-12 of zero is recomputed in doubled
 *   precision (Dekker products, compensated sum), so the arc chosen is the shorter one of the
 *   given float inputs unless |a·b| < ~1e-30.
 * - No lerp fallback: below θ = 1e-8 rad the weights are `1 − t` and `t`, which the sine
 *   ratios equal there to 0.1 ulp, so the result stays unit length for unit inputs.
 *
 * Measured (test/interpolation.test.ts, against decimal.js at 60 digits, unit inputs, t in
 * [0, 1]; θ random, near 0, around 1.4e-3, near a half turn, b ≈ −a, float32 keyframes): into a
 * Float32Array every component is within 1 ulp32 of the exact value (0.500 seen: correctly
 * rounded); into a Float64Array within 3 ulp64 of `|s0·a_i| + |s1·b_i|` (2.7 seen; the terms'
 * scale, since a component that cancels to far below it carries their rounding, as with any
 * float64 formula); float64 unit inputs give `| |out| − 1 |` ≤ 2ε (4.4e-16).
 *
 * Degenerate input: a or b zero gives `(1 − t)·a + t·b`; NaN or ±Infinity gives NaN. Lengths
 * other than 1 are not normalized (the weights are those of the angle between the directions).
 * @param out the receiving quaternion
 * @param a the start quaternion (unit)
 * @param b the end quaternion (unit)
 * @param t interpolation amount in [0, 1]
 * @returns out
 * @group Animation
 */
export function slerpAccurate<T extends quat>(out: T, a: ReadonlyQuat, b: ReadonlyQuat, t: number): Out<T, quat> {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const aw = a[3];
  let bx = b[0];
  let by = b[1];
  let bz = b[2];
  let bw = b[3];
  let d = ax * bx + ay * by + az * bz + aw * bw;
  if (d < 1e-12 && d > -1e-12) d = dotDoubled(ax, ay, az, aw, bx, by, bz, bw);
  if (d < 0) {
    d = -d;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  const m0 = ax * by - ay * bx;
  const m1 = ax * bz - az * bx;
  const m2 = ax * bw - aw * bx;
  const m3 = ay * bz - az * by;
  const m4 = ay * bw - aw * by;
  const m5 = az * bw - aw * bz;
  const theta = Math.atan2(Math.sqrt(m0 * m0 + m1 * m1 + m2 * m2 + m3 * m3 + m4 * m4 + m5 * m5), d);
  let s0: number;
  let s1: number;
  if (theta < LINEAR_BELOW) {
    s0 = 1 - t;
    s1 = t;
  } else {
    const sin = Math.sin(theta);
    s0 = Math.sin((1 - t) * theta) / sin;
    s1 = Math.sin(t * theta) / sin;
  }
  out[0] = s0 * ax + s1 * bx;
  out[1] = s0 * ay + s1 * by;
  out[2] = s0 * az + s1 * bz;
  out[3] = s0 * aw + s1 * bw;
  return out;
}

/** `a·b` in doubled precision (Ogita–Rump–Oishi Dot2: Dekker's two-product, compensated sum). */
function dotDoubled(
  ax: number,
  ay: number,
  az: number,
  aw: number,
  bx: number,
  by: number,
  bz: number,
  bw: number,
): number {
  let s = 0;
  let c = 0;
  const terms = [ax, bx, ay, by, az, bz, aw, bw];
  for (let i = 0; i < 8; i += 2) {
    const x = terms[i] as number;
    const y = terms[i + 1] as number;
    const p = x * y;
    const sx = 134217729 * x;
    const xh = sx - (sx - x);
    const xl = x - xh;
    const sy = 134217729 * y;
    const yh = sy - (sy - y);
    const yl = y - yh;
    const pe = xh * yh - p + xh * yl + xl * yh + xl * yl;
    const sum = s + p;
    const z = sum - s;
    c += s - (sum - z) + (p - z) + pe;
    s = sum;
  }
  return s + c;
}
