/**
 * The keyframe numerics shared by `glmx/animation`, the batch clip sampler and
 * `quat.slerpAccurate`: the interval search, glTF 2.0's interpolations (Appendix C) on flat
 * arrays at offsets, and the accurate slerp on components. Not exported from the package.
 * @internal
 * @module animation/keyframes
 */
import { productError } from "../internal.js";

/** The interpolation of a glTF 2.0 sampler, by its own strings. */
export type Interpolation = "STEP" | "LINEAR" | "CUBICSPLINE";

/** Interpolation codes of the packed (batch) clips. */
export const STEP = 0;
export const LINEAR = 1;
export const CUBICSPLINE = 2;

/** The code of a glTF interpolation string; −1 for any other value. */
export function interpolationCode(interpolation: string): number {
  return interpolation === "LINEAR"
    ? LINEAR
    : interpolation === "STEP"
      ? STEP
      : interpolation === "CUBICSPLINE"
        ? CUBICSPLINE
        : -1;
}

/** Read-only indexable numbers (typed arrays and arrays). */
type Numbers = ArrayLike<number>;
/** Writable indexable numbers. */
type Writable = { [i: number]: number };

/**
 * The interval k (0 ≤ k ≤ n − 2) with `times[start + k] ≤ t < times[start + k + 1]`, for
 * `times[start] < t < times[start + n − 1]` (the caller clamps before). Tries `hint` and the
 * interval after it first (sequential playback: O(1)), then binary search.
 */
export function findInterval(times: Numbers, start: number, n: number, t: number, hint: number): number {
  if (hint >= 0 && hint < n - 1 && (times[start + hint] as number) <= t) {
    if (t < (times[start + hint + 1] as number)) return hint;
    if (hint < n - 2 && t < (times[start + hint + 2] as number)) return hint + 1;
  }
  let lo = 0;
  let hi = n - 1; // times[lo] ≤ t < times[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if ((times[start + mid] as number) <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Below this angle (rad) the slerp weights equal 1 − t and t to within θ²/6 < 2^-56 relative. */
const LINEAR_BELOW = 1e-8;

/**
 * The accurate slerp (see `quat.slerpAccurate`) of `a[ai…ai+3]` and `b[bi…bi+3]`, written to
 * `out[o…o+3]` (all read before any write, so out may alias either): θ from the
 * 4D wedge's minors and atan2, the shorter arc by the sign of a·b (recomputed in doubled
 * precision within 1e-12 of zero), weights 1 − t and t below θ = 1e-8.
 */
export function slerpComponents(
  out: Writable,
  o: number,
  a: Numbers,
  ai: number,
  b: Numbers,
  bi: number,
  t: number,
): void {
  // read here, not passed in: a call that is not inlined would box each double argument
  const ax = a[ai] as number;
  const ay = a[ai + 1] as number;
  const az = a[ai + 2] as number;
  const aw = a[ai + 3] as number;
  let bx = b[bi] as number;
  let by = b[bi + 1] as number;
  let bz = b[bi + 2] as number;
  let bw = b[bi + 3] as number;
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
  out[o] = s0 * ax + s1 * bx;
  out[o + 1] = s0 * ay + s1 * by;
  out[o + 2] = s0 * az + s1 * bz;
  out[o + 3] = s0 * aw + s1 * bw;
}

/**
 * `a·b` in doubled precision (Ogita–Rump–Oishi Dot2): each product split exactly into its
 * rounded value and error (Dekker), the rounded values summed with their rounding errors kept.
 */
export function dotDoubled(
  ax: number,
  ay: number,
  az: number,
  aw: number,
  bx: number,
  by: number,
  bz: number,
  bw: number,
): number {
  const p = [ax * bx, ay * by, az * bz, aw * bw];
  let c = productError(ax, bx, p[0] as number) + productError(ay, by, p[1] as number);
  c += productError(az, bz, p[2] as number) + productError(aw, bw, p[3] as number);
  let s = 0;
  for (const x of p) {
    const sum = s + x;
    const z = sum - s;
    c += s - (sum - z) + (x - z);
    s = sum;
  }
  return s + c;
}

/**
 * How many keyframes of a channel can be read: `min(count, values that fit)`, so that no
 * sampler reads past `values` (a shorter `values` than `times` ignores the extra times).
 */
export function usableKeyframes(count: number, valueCount: number, width: number, mode: number): number {
  const per = mode === CUBICSPLINE ? 3 * width : width;
  return Math.min(count, Math.floor(valueCount / per));
}

/**
 * Samples one channel of `width` components at time t into `out[o…o+width−1]` by glTF 2.0's
 * rules: t clamped to the first and last keyframe (NaN gives the first), STEP, LINEAR
 * (component lerp, or the accurate slerp when `rotation`), CUBICSPLINE (Hermite with the
 * in-tangent, value, out-tangent triplets, tangents times the interval; a rotation normalized).
 * At a keyframe's own time its value is copied, bit for bit. `n` ≥ 1 keyframes at
 * `times[ts…]` and values at `values[vs…]`. Returns the interval used (the next hint).
 */
export function sampleChannel(
  out: Writable,
  o: number,
  times: Numbers,
  ts: number,
  n: number,
  values: Numbers,
  vs: number,
  width: number,
  t: number,
  mode: number,
  rotation: boolean,
  hint: number,
): number {
  const cubic = mode === CUBICSPLINE;
  const stride = cubic ? 3 * width : width;
  const at = cubic ? vs + width : vs; // the value of keyframe 0 (after its in-tangent)
  let k: number;
  if (n === 1 || !(t > (times[ts] as number))) k = 0;
  else if (t >= (times[ts + n - 1] as number)) k = n - 1;
  else {
    k = findInterval(times, ts, n, t, hint);
    const t0 = times[ts + k] as number;
    if (t !== t0 && mode !== STEP) {
      const td = (times[ts + k + 1] as number) - t0;
      const u = (t - t0) / td;
      const a = at + k * stride;
      const b = a + stride;
      if (cubic) hermiteSpline(out, o, values, a, b, width, u, td, rotation);
      else if (rotation) {
        slerpComponents(out, o, values, a, values, b, u);
      } else {
        const u0 = 1 - u;
        for (let i = 0; i < width; i++) out[o + i] = (values[a + i] as number) * u0 + (values[b + i] as number) * u;
      }
      return k;
    }
  }
  const a = at + k * stride;
  for (let i = 0; i < width; i++) out[o + i] = values[a + i] as number;
  return k === n - 1 ? k - 1 : k;
}

/**
 * glTF's cubic Hermite spline between the values at `a` and `b` (each after its in-tangent):
 * `h00·v_k + h10·td·out_k + h01·v_k+1 + h11·td·in_k+1`, with the basis in factored form
 * (`(1−s)²(1+2s)`, `s(1−s)²`, `s²(3−2s)`, `s²(s−1)`), each to a few ulps, none cancelling.
 */
function hermiteSpline(
  out: Writable,
  o: number,
  values: Numbers,
  a: number,
  b: number,
  width: number,
  s: number,
  td: number,
  rotation: boolean,
): void {
  const r = 1 - s;
  const ss = s * s;
  const h00 = r * r * (1 + 2 * s);
  const h10 = s * r * r * td;
  const h01 = ss * (3 - 2 * s);
  const h11 = -ss * r * td;
  if (rotation) {
    const x =
      h00 * (values[a] as number) +
      h10 * (values[a + 4] as number) +
      h01 * (values[b] as number) +
      h11 * (values[b - 4] as number);
    const y =
      h00 * (values[a + 1] as number) +
      h10 * (values[a + 5] as number) +
      h01 * (values[b + 1] as number) +
      h11 * (values[b - 3] as number);
    const z =
      h00 * (values[a + 2] as number) +
      h10 * (values[a + 6] as number) +
      h01 * (values[b + 2] as number) +
      h11 * (values[b - 2] as number);
    const w =
      h00 * (values[a + 3] as number) +
      h10 * (values[a + 7] as number) +
      h01 * (values[b + 3] as number) +
      h11 * (values[b - 1] as number);
    const len = Math.sqrt(x * x + y * y + z * z + w * w);
    // a spline through zero (opposite keyframes, zero tangents) has no direction: zero stays zero
    const inv = len > 0 ? 1 / len : 1;
    out[o] = x * inv;
    out[o + 1] = y * inv;
    out[o + 2] = z * inv;
    out[o + 3] = w * inv;
    return;
  }
  for (let i = 0; i < width; i++) {
    out[o + i] =
      h00 * (values[a + i] as number) +
      h10 * (values[a + width + i] as number) +
      h01 * (values[b + i] as number) +
      h11 * (values[b - width + i] as number);
  }
}
