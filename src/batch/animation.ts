/**
 * Batch keyframe animation (issue 20): a whole clip sampled at one time, or a crowd of
 * instances at their own times, straight into the rotation, translation and scale buffers that
 * {@link composeMatrices} and {@link worldMatricesFromTRS} read; K poses blended with weights
 * (crossfades); an additive layer. The frame is then: sample → `worldMatricesFromTRS` →
 * `multiplyMatrices` (inverse binds) → `skinPoints`, with no per-bone JavaScript in the app.
 *
 * As ozz-animation splits it: sampling (a packed clip, with a cursor per channel so forward
 * playback finds each interval in O(1)), then blending (weighted layers, quaternions
 * sign-aligned then normalized once). The samplers follow glTF 2.0 exactly as
 * `glmx/animation` does (they run the same code: STEP, LINEAR with the accurate slerp for
 * rotations, CUBICSPLINE), so each channel is bit for bit `animation.sampleVec3` /
 * `sampleQuat` into a Float32Array.
 *
 * Backends: these run in JavaScript on both backends (float64 arithmetic, one rounding per
 * stored float); there is no wasm kernel for them yet.
 * @module
 */
import {
  type Interpolation,
  interpolationCode,
  LINEAR,
  sampleChannel,
  usableKeyframes,
} from "../animation/keyframes.js";

/** One channel of a clip: a glTF sampler and the node (bone) property it drives. */
export interface ClipChannel {
  /** The node the channel animates, as an index into the pose buffers (bone i: rotation at 4i, …). */
  target: number;
  /** glTF's target path. */
  path: "translation" | "rotation" | "scale";
  /** Keyframe times, strictly increasing (a glTF sampler's input). */
  times: ArrayLike<number>;
  /** Keyframe values (a glTF sampler's output; CUBICSPLINE: in-tangent, value, out-tangent). */
  values: ArrayLike<number>;
  /** glTF's interpolation string. */
  interpolation: Interpolation;
}

/**
 * A clip packed for batch sampling by {@link packClip}: every channel's keyframes in two flat
 * Float32Arrays, and per channel 6 integers in `header` (target, path 0/1/2 for
 * translation/rotation/scale, interpolation 0/1/2 for STEP/LINEAR/CUBICSPLINE, first time,
 * keyframe count, first value).
 */
export interface PackedClip {
  /** How many channels were packed. */
  readonly channels: number;
  /** 6 integers per channel: target, path, interpolation, first time, keyframe count, first value. */
  readonly header: Int32Array;
  /** Every channel's keyframe times, one channel after another. */
  readonly times: Float32Array;
  /** Every channel's keyframe values, one channel after another. */
  readonly values: Float32Array;
  /** The first keyframe time over all channels (seconds). */
  readonly start: number;
  /** The last keyframe time over all channels (seconds). */
  readonly end: number;
  /** One more than the largest target: the nodes a pose of this clip needs. */
  readonly nodes: number;
}

const PATHS = { translation: 0, rotation: 1, scale: 2 } as const;
/** Integers per channel in a packed clip's header. */
const HEADER = 6;

/**
 * Packs a clip's channels for {@link sampleClip} and {@link sampleClipInstances}: their times
 * and values copied (as float32) into one array each. A channel with an unknown interpolation
 * is packed as LINEAR, its keyframes cut to those its values hold (as `glmx/animation` does);
 * a channel with no keyframe, an unknown path or a target below 0 is left out.
 * @param channels the clip's channels (for example a glTF animation's, with targets mapped to joint indices)
 * @returns the packed clip
 */
export function packClip(channels: readonly ClipChannel[]): PackedClip {
  const kept: { c: ClipChannel; path: number; mode: number; n: number }[] = [];
  let timeCount = 0;
  let valueCount = 0;
  for (let i = 0; i < channels.length; i++) {
    const c = channels[i] as ClipChannel;
    const path = PATHS[c.path] ?? -1;
    let mode = interpolationCode(c.interpolation);
    if (mode < 0) mode = LINEAR;
    const width = path === 1 ? 4 : 3;
    const n = usableKeyframes(c.times.length, c.values.length, width, mode);
    if (path < 0 || n < 1 || !(c.target >= 0)) continue;
    kept.push({ c, path, mode, n });
    timeCount += n;
    valueCount += n * width * (mode === 2 ? 3 : 1);
  }
  const header = new Int32Array(HEADER * kept.length);
  const times = new Float32Array(timeCount);
  const values = new Float32Array(valueCount);
  let ts = 0;
  let vs = 0;
  let start = Number.POSITIVE_INFINITY;
  let end = Number.NEGATIVE_INFINITY;
  let nodes = 0;
  kept.forEach(({ c, path, mode, n }, i) => {
    const width = path === 1 ? 4 : 3;
    const nv = n * width * (mode === 2 ? 3 : 1);
    header.set([Math.floor(c.target), path, mode, ts, n, vs], HEADER * i);
    for (let k = 0; k < n; k++) times[ts + k] = c.times[k] as number;
    for (let k = 0; k < nv; k++) values[vs + k] = c.values[k] as number;
    start = Math.min(start, times[ts] as number);
    end = Math.max(end, times[ts + n - 1] as number);
    nodes = Math.max(nodes, Math.floor(c.target) + 1);
    ts += n;
    vs += nv;
  });
  return { channels: kept.length, header, times, values, start, end, nodes };
}

/**
 * A cursor array for a clip: one interval hint per channel (and instance, for a crowd), to
 * pass to every sample so that forward playback finds each keyframe interval in O(1).
 * @param clip the packed clip
 * @param instances how many instances play it (default 1)
 * @returns zeros, `clip.channels × instances` of them
 */
export function createClipCursors(clip: PackedClip, instances?: number): Int32Array {
  return new Int32Array(clip.channels * Math.max(1, Math.floor(instances ?? 1)));
}

/**
 * Samples every channel of a clip at time t into pose buffers: channel c with target j writes
 * `rotations[4j…]`, `translations[3j…]` or `scales[3j…]`, each as `animation.sampleQuat` /
 * `sampleVec3` would (glTF 2.0 rules, t clamped per channel). Nodes no channel drives keep
 * what the buffers held (fill them with the rest pose once). A channel whose target does not
 * fit in its buffer is skipped: nothing is written past a buffer's end.
 * @param clip the packed clip
 * @param t the time (seconds)
 * @param rotations the receiving quaternions, 4 floats per node
 * @param translations the receiving vec3s
 * @param scales the receiving vec3s
 * @param cursors optional: from {@link createClipCursors}, updated
 */
export function sampleClip(
  clip: PackedClip,
  t: number,
  rotations: Float32Array,
  translations: Float32Array,
  scales: Float32Array,
  cursors?: Int32Array,
): void {
  sampleInto(clip, t, 0, rotations, translations, scales, cursors, 0);
}

/**
 * Samples one clip for a crowd: instance i at time `times[i]`, into node `target + i·nodes`
 * of the pose buffers (instance i's bones are nodes `i·nodes … i·nodes + nodes − 1`), so the
 * buffers of all instances go to one `worldMatricesFromTRS` call (with the parents repeated
 * per instance, offset by i·nodes). The instances are `times.length`, fewer if the buffers
 * hold fewer; everything else as in {@link sampleClip}.
 * @param clip the packed clip
 * @param times each instance's time (seconds)
 * @param nodes nodes per instance (at least `clip.nodes`; fewer writes nothing)
 * @param rotations the receiving quaternions, 4 floats per node
 * @param translations the receiving vec3s
 * @param scales the receiving vec3s
 * @param cursors optional: from {@link createClipCursors} with the instance count, updated
 */
export function sampleClipInstances(
  clip: PackedClip,
  times: Float32Array,
  nodes: number,
  rotations: Float32Array,
  translations: Float32Array,
  scales: Float32Array,
  cursors?: Int32Array,
): void {
  const per = Math.floor(nodes);
  if (!(per >= clip.nodes) || per < 1) return;
  const n = Math.min(
    times.length,
    Math.floor(rotations.length / (4 * per)),
    Math.floor(translations.length / (3 * per)),
    Math.floor(scales.length / (3 * per)),
  );
  for (let i = 0; i < n; i++) {
    sampleInto(clip, times[i] as number, i * per, rotations, translations, scales, cursors, i * clip.channels);
  }
}

function sampleInto(
  clip: PackedClip,
  t: number,
  node0: number,
  rotations: Float32Array,
  translations: Float32Array,
  scales: Float32Array,
  cursors: Int32Array | undefined,
  cursor0: number,
): void {
  const h = clip.header;
  const times = clip.times;
  const values = clip.values;
  const hinted = cursors !== undefined && cursors.length >= cursor0 + clip.channels;
  for (let c = 0; c < clip.channels; c++) {
    const at = HEADER * c;
    const node = node0 + (h[at] as number);
    const path = h[at + 1] as number;
    const rotation = path === 1;
    const out = rotation ? rotations : path === 0 ? translations : scales;
    const width = rotation ? 4 : 3;
    if (width * node + width > out.length) continue;
    const hint = hinted ? (cursors[cursor0 + c] as number) : 0;
    const k = sampleChannel(
      out,
      width * node,
      times,
      h[at + 3] as number,
      h[at + 4] as number,
      values,
      h[at + 5] as number,
      width,
      t,
      h[at + 2] as number,
      rotation,
      hint,
    );
    if (hinted) cursors[cursor0 + c] = k;
  }
}

/**
 * Blends K poses with weights, node by node: translations and scales as `Σ wₖ·xₖ / Σ wₖ`;
 * rotations as `normalize(Σ wₖ·qₖ)` with each qₖ first sign-aligned to the first pose's
 * (so that all take the shorter way; the normalized weighted sum, as ozz-animation and game
 * engines blend). A crossfade is K = 2 with weights `[1 − α, α]`. Pose k is at node offset
 * `k·count` of each input buffer (K poses one after another). Weights that sum to 0 (or
 * less) give the first pose; a rotation sum of 0 gives the first pose's rotation.
 * @param outRotations the receiving quaternions, `count` of them
 * @param outTranslations the receiving vec3s
 * @param outScales the receiving vec3s
 * @param rotations K × count quaternions
 * @param translations K × count vec3s
 * @param scales K × count vec3s
 * @param weights K weights
 * @param count nodes per pose (default and maximum: as many as fit in every buffer)
 */
export function blendPoses(
  outRotations: Float32Array,
  outTranslations: Float32Array,
  outScales: Float32Array,
  rotations: Float32Array,
  translations: Float32Array,
  scales: Float32Array,
  weights: Float32Array,
  count?: number,
): void {
  const poses = weights.length;
  if (poses === 0) return;
  let n = Math.min(
    Math.floor(outRotations.length / 4),
    Math.floor(outTranslations.length / 3),
    Math.floor(outScales.length / 3),
    Math.floor(rotations.length / (4 * poses)),
    Math.floor(translations.length / (3 * poses)),
    Math.floor(scales.length / (3 * poses)),
  );
  if (count !== undefined) n = Math.min(n, Math.max(0, Math.floor(count)));
  let total = 0;
  for (let k = 0; k < poses; k++) total += weights[k] as number;
  const inv = total > 0 ? 1 / total : 0;
  for (let i = 0; i < n; i++) {
    const r0 = 4 * i;
    const ax = rotations[r0] as number;
    const ay = rotations[r0 + 1] as number;
    const az = rotations[r0 + 2] as number;
    const aw = rotations[r0 + 3] as number;
    let x = 0;
    let y = 0;
    let z = 0;
    let w = 0;
    let tx = 0;
    let ty = 0;
    let tz = 0;
    let sx = 0;
    let sy = 0;
    let sz = 0;
    for (let k = 0; k < poses; k++) {
      const wk = inv > 0 ? (weights[k] as number) : k === 0 ? 1 : 0;
      const r = 4 * (k * n + i);
      const qx = rotations[r] as number;
      const qy = rotations[r + 1] as number;
      const qz = rotations[r + 2] as number;
      const qw = rotations[r + 3] as number;
      const sw = ax * qx + ay * qy + az * qz + aw * qw < 0 ? -wk : wk;
      x += sw * qx;
      y += sw * qy;
      z += sw * qz;
      w += sw * qw;
      const v = 3 * (k * n + i);
      tx += wk * (translations[v] as number);
      ty += wk * (translations[v + 1] as number);
      tz += wk * (translations[v + 2] as number);
      sx += wk * (scales[v] as number);
      sy += wk * (scales[v + 1] as number);
      sz += wk * (scales[v + 2] as number);
    }
    const len = Math.sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) {
      outRotations[r0] = x / len;
      outRotations[r0 + 1] = y / len;
      outRotations[r0 + 2] = z / len;
      outRotations[r0 + 3] = w / len;
    } else {
      outRotations[r0] = ax;
      outRotations[r0 + 1] = ay;
      outRotations[r0 + 2] = az;
      outRotations[r0 + 3] = aw;
    }
    const norm = inv > 0 ? inv : 1;
    const o = 3 * i;
    outTranslations[o] = tx * norm;
    outTranslations[o + 1] = ty * norm;
    outTranslations[o + 2] = tz * norm;
    outScales[o] = sx * norm;
    outScales[o + 1] = sy * norm;
    outScales[o + 2] = sz * norm;
  }
}

/**
 * An additive layer on a pose, in place, node by node, with weight w (0: no change, 1: all of
 * it): `t += w·Δt`; `s *= 1 + w·(Δs − 1)`; `q = q · normalize((1 − w)·identity + w·Δq)` (Δq
 * sign-aligned to the identity first, so the layer takes the shorter way; the normalized lerp
 * from the identity, as ozz-animation applies additive layers; three.js slerps, which differs
 * by O(w(1−w)θ³) for a layer rotation θ). Δ is a pose relative to a reference pose (Δq =
 * ref⁻¹·q, Δt = t − ref_t, Δs = s / ref_s).
 * @param rotations the pose's quaternions, updated
 * @param translations the pose's vec3s, updated
 * @param scales the pose's vec3s, updated
 * @param deltaRotations the layer's quaternions
 * @param deltaTranslations the layer's vec3s
 * @param deltaScales the layer's vec3s
 * @param weight the layer's weight
 * @param count how many nodes (default and maximum: as many as fit in every buffer)
 */
export function addPoseLayer(
  rotations: Float32Array,
  translations: Float32Array,
  scales: Float32Array,
  deltaRotations: Float32Array,
  deltaTranslations: Float32Array,
  deltaScales: Float32Array,
  weight: number,
  count?: number,
): void {
  let n = Math.min(
    Math.floor(rotations.length / 4),
    Math.floor(translations.length / 3),
    Math.floor(scales.length / 3),
    Math.floor(deltaRotations.length / 4),
    Math.floor(deltaTranslations.length / 3),
    Math.floor(deltaScales.length / 3),
  );
  if (count !== undefined) n = Math.min(n, Math.max(0, Math.floor(count)));
  const u = 1 - weight;
  for (let i = 0; i < n; i++) {
    const r = 4 * i;
    const sign = (deltaRotations[r + 3] as number) < 0 ? -weight : weight;
    let dx = sign * (deltaRotations[r] as number);
    let dy = sign * (deltaRotations[r + 1] as number);
    let dz = sign * (deltaRotations[r + 2] as number);
    let dw = u + sign * (deltaRotations[r + 3] as number);
    const len = Math.sqrt(dx * dx + dy * dy + dz * dz + dw * dw);
    if (len > 0) {
      dx /= len;
      dy /= len;
      dz /= len;
      dw /= len;
    } else {
      dx = 0;
      dy = 0;
      dz = 0;
      dw = 1;
    }
    const ax = rotations[r] as number;
    const ay = rotations[r + 1] as number;
    const az = rotations[r + 2] as number;
    const aw = rotations[r + 3] as number;
    rotations[r] = ax * dw + aw * dx + ay * dz - az * dy;
    rotations[r + 1] = ay * dw + aw * dy + az * dx - ax * dz;
    rotations[r + 2] = az * dw + aw * dz + ax * dy - ay * dx;
    rotations[r + 3] = aw * dw - ax * dx - ay * dy - az * dz;
    const v = 3 * i;
    for (let j = 0; j < 3; j++) {
      translations[v + j] = (translations[v + j] as number) + weight * (deltaTranslations[v + j] as number);
      scales[v + j] = (scales[v + j] as number) * (1 + weight * ((deltaScales[v + j] as number) - 1));
    }
  }
}
