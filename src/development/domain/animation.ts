/**
 * Domain checks of `glmx/animation` (and of `batch.packClip`, which takes the same channels) for the development build (the convention of issue 19:
 * keyed by public name, each returns a message or undefined). They reject only what production
 * samples meaninglessly: no keyframes, times that do not strictly increase (the interval search
 * assumes order), a `values` whose length does not match the times (production silently uses
 * the keyframes that fit), NaN keyframes, an unknown interpolation string (production takes
 * LINEAR), and a `width` that is not a positive integer.
 * @internal
 * @module development/domain/animation
 */

const INTERPOLATIONS = ["STEP", "LINEAR", "CUBICSPLINE"];

/** The message for a channel's times, values and interpolation; undefined when they are fine. */
function channel(times: unknown, values: unknown, width: number, interpolation: unknown): string | undefined {
  if (typeof interpolation !== "string" || !INTERPOLATIONS.includes(interpolation)) {
    return `interpolation ${JSON.stringify(interpolation)} is not "STEP", "LINEAR" or "CUBICSPLINE" (glTF's strings, in capitals)`;
  }
  const ts = times as ArrayLike<number>;
  const vs = values as ArrayLike<number>;
  if (ts.length === 0) return "times is empty: a channel needs at least one keyframe";
  for (let i = 1; i < ts.length; i++) {
    const a = ts[i - 1] as number;
    const b = ts[i] as number;
    if (!(b > a))
      return `times[${i}] = ${b} is not after times[${i - 1}] = ${a}: keyframe times must be strictly increasing`;
  }
  if (Number.isNaN(ts[0])) return "times[0] is NaN";
  const per = interpolation === "CUBICSPLINE" ? 3 * width : width;
  const layout = interpolation === "CUBICSPLINE" ? `3 × ${width} (in-tangent, value, out-tangent)` : `${width}`;
  if (vs.length !== ts.length * per) {
    return `values has ${vs.length} numbers for ${ts.length} keyframes: ${interpolation} needs ${layout} per keyframe, ${ts.length * per} in all`;
  }
  for (let i = 0; i < vs.length; i++) {
    if (Number.isNaN(vs[i])) return `values[${i}] (keyframe ${Math.floor(i / per)}) is NaN`;
  }
  return undefined;
}

export const domainChecks: Readonly<Record<string, (args: readonly unknown[]) => string | undefined>> = {
  "animation.sampleVec3": (args) => channel(args[1], args[2], 3, args[4]),
  "animation.sampleQuat": (args) => channel(args[1], args[2], 4, args[4]),
  "batch.packClip": (args) => {
    const channels = args[0] as ArrayLike<{
      target?: unknown;
      path?: unknown;
      times?: unknown;
      values?: unknown;
      interpolation?: unknown;
    }>;
    for (let i = 0; i < channels.length; i++) {
      const c = channels[i]!;
      const width = c.path === "rotation" ? 4 : c.path === "translation" || c.path === "scale" ? 3 : 0;
      if (width === 0)
        return `channels[${i}].path = ${JSON.stringify(c.path)} is not "translation", "rotation" or "scale"`;
      if (typeof c.target !== "number" || !Number.isInteger(c.target) || c.target < 0) {
        return `channels[${i}].target = ${String(c.target)} is not a node index (an integer ≥ 0)`;
      }
      const message = channel(c.times, c.values, width, c.interpolation);
      if (message !== undefined) return `channels[${i}]: ${message}`;
    }
    return undefined;
  },
  "animation.sampleScalars": (args) => {
    const width = args[3];
    if (typeof width !== "number" || !Number.isInteger(width) || width < 1) {
      return `width = ${String(width)} is not a positive integer (the number of scalars per keyframe)`;
    }
    return channel(args[1], args[2], width, args[5]);
  },
};
