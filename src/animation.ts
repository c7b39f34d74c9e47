/**
 * Keyframe sampling by glTF 2.0's rules (`glmx/animation`, also `animation` from the root):
 * the step every app that plays a glTF animation writes by hand. A glTF sampler's fields pass
 * straight through: `times` is its input accessor (seconds, strictly increasing), `values` its
 * output accessor (for CUBICSPLINE, in-tangent, value, out-tangent per keyframe), and
 * `interpolation` its own string. See docs/animation.md.
 *
 * Semantics (glTF 2.0, Appendix C):
 * - t is clamped to the first and last keyframe (NaN gives the first); one keyframe is constant;
 * - STEP holds the keyframe at or before t; LINEAR lerps (`a·(1−u) + b·u`, as three.js does),
 *   rotations by `quat.slerpAccurate` along the shorter arc; CUBICSPLINE is the Hermite
 *   spline with tangents times the interval, a rotation normalized;
 * - at a keyframe's own time, its value comes back bit for bit (CUBICSPLINE rotations too: the
 *   value is copied, not normalized).
 *
 * Playback: pass a {@link Cursor} (`{ index: 0 }`), one per channel, and a call tries
 * the interval of the previous call and the one after it before a binary search, so sequential
 * playback finds its interval in O(1).
 *
 * Bad input (production): nothing is ever read past `times` or `values`: a `values` shorter than
 * `times` needs uses only the keyframes it holds, and no keyframes at all leaves `out` as it was.
 * Times that do not increase give the value of some keyframe near t (the search assumes order);
 * an unknown interpolation string is taken as LINEAR; NaN keyframes give NaN near them. The
 * development build rejects all four (src/development/domain/animation.ts).
 * @module animation
 */
import {
  type Interpolation,
  interpolationCode,
  LINEAR,
  sampleChannel,
  usableKeyframes,
} from "./animation/keyframes.js";
import type { IndexedCollection, Out, quat, vec3 } from "./types.js";

export type { Interpolation };

/**
 * Where the last sample of a channel was found, the hint for the next one: any object
 * `{ index: 0 }`, one per channel, passed to every sample of it (a seek costs one binary search).
 */
export interface Cursor {
  /** The interval of the previous sample (keyframe index before t); updated by each sample. */
  index: number;
}

/**
 * Samples a translation or scale channel (3 components per keyframe) at time t.
 * @param out the receiving vector
 * @param times keyframe times, strictly increasing
 * @param values keyframe values (for CUBICSPLINE, in-tangent, value, out-tangent per keyframe)
 * @param t the time, clamped to the first and last keyframe
 * @param interpolation glTF's "STEP", "LINEAR" or "CUBICSPLINE"
 * @param cursor optional: where the previous sample of this channel was, updated
 * @returns out (unchanged if there are no keyframes)
 */
export function sampleVec3<T extends vec3>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  t: number,
  interpolation: Interpolation,
  cursor?: Cursor,
): Out<T, vec3> {
  sample(out, times, values, 3, t, interpolation, false, cursor);
  return out;
}

/**
 * Samples a rotation channel (unit quaternions `[x, y, z, w]` per keyframe) at time t: LINEAR
 * is the accurate slerp along the shorter arc, CUBICSPLINE is normalized (a spline through
 * zero stays zero). The result is unit length when the keyframes are.
 * @param out the receiving quaternion
 * @param times keyframe times, strictly increasing
 * @param values keyframe quaternions (for CUBICSPLINE, in-tangent, value, out-tangent per keyframe)
 * @param t the time, clamped to the first and last keyframe
 * @param interpolation glTF's "STEP", "LINEAR" or "CUBICSPLINE"
 * @param cursor optional: where the previous sample of this channel was, updated
 * @returns out (unchanged if there are no keyframes)
 */
export function sampleQuat<T extends quat>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  t: number,
  interpolation: Interpolation,
  cursor?: Cursor,
): Out<T, quat> {
  sample(out, times, values, 4, t, interpolation, true, cursor);
  return out;
}

/**
 * Samples `width` scalars per keyframe (morph-target weights) at time t. Writes
 * `min(width, out.length)` values; a width below 1 writes nothing.
 * @param out the receiving array
 * @param times keyframe times, strictly increasing
 * @param values `width` values per keyframe (for CUBICSPLINE, in-tangents, values, out-tangents)
 * @param width the number of scalars per keyframe (the morph targets)
 * @param t the time, clamped to the first and last keyframe
 * @param interpolation glTF's "STEP", "LINEAR" or "CUBICSPLINE"
 * @param cursor optional: where the previous sample of this channel was, updated
 * @returns out (unchanged if there are no keyframes)
 */
export function sampleScalars<T extends IndexedCollection>(
  out: T,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  width: number,
  t: number,
  interpolation: Interpolation,
  cursor?: Cursor,
): Out<T, number[]> {
  const w = Math.floor(width);
  if (w >= 1) sample(out, times, values, w, t, interpolation, false, cursor, Math.min(w, out.length));
  return out as Out<T, number[]>;
}

/** The shared body: keyframes that fit, the interpolation code, the cursor's hint. */
function sample(
  out: { [i: number]: number },
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  width: number,
  t: number,
  interpolation: string,
  rotation: boolean,
  cursor: Cursor | undefined,
  written = width,
): void {
  let mode = interpolationCode(interpolation);
  if (mode < 0) mode = LINEAR;
  const n = usableKeyframes(times.length, values.length, width, mode);
  if (n < 1) return;
  const target = written < width ? new Float64Array(width) : out;
  const k = sampleChannel(target, 0, times, 0, n, values, 0, width, t, mode, rotation, cursor ? cursor.index : 0);
  if (cursor) cursor.index = k;
  if (target !== out) for (let i = 0; i < written; i++) out[i] = target[i] as number;
}
