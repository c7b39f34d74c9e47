/**
 * Accurate quaternion interpolation, re-exported from `quat` (issue 20). gl-matrix's
 * `quat.slerp` keeps its bits; {@link slerpAccurate} is the slerp without its two defects:
 * the unnormalized-lerp fallback below θ ≈ 1.4e-3 rad (off unit length by up to θ²/8) and
 * `acos`, which loses half the digits of small angles.
 * @module
 */
import { slerpComponents } from "../animation/keyframes.js";
import type { Out, quat, ReadonlyQuat } from "../types.js";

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
  slerpComponents(out, 0, a, 0, b, 0, t);
  return out;
}
